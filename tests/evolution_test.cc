// The GA (host/ga/): runs that repeat with their seed and resume, agree on every engine and
// alone or in a sweep; several worlds, validation, random arenas; the stall end of episodes.
#include "host/ga/evolution.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "format/random_genome.h"
#include "format/text_format.h"
#include "host/episode/episodes.h"
#include "host/ga/sweep.h"
#include "robot/random_world.h"
#include "sim/engine_factory.h"
#include "sim/single_machine_engine.h"

namespace codi {
namespace {

const Size k5 = kControllerSize;
const std::string kWorldFile = std::string(CODI_SOURCE_DIR) + "/worlds/default.world";
const std::string kOctagon = std::string(CODI_SOURCE_DIR) + "/worlds/octagon.world";

EvolutionParams Small(const std::string& engine) {
  EvolutionParams p;
  p.worlds = {kWorldFile};
  p.population = 10;
  p.generations = 4;
  p.seed = 42;
  p.episode.max_samples = 400;
  p.engine = engine;
  p.density = 0.1;
  p.mutation = 0.01;
  return p;
}

// The run's results without the timings.
std::string Results(const Evolution& ev) {
  std::string s;
  for (const GenerationLog& e : ev.log()) {
    s += std::to_string(e.generation) + " " + std::to_string(e.best) + " " +
         std::to_string(e.mean) + " " + std::to_string(e.spread);
    for (double w : e.worlds) s += " " + std::to_string(w);
    s += " " + std::to_string(e.validation) + " " + std::to_string(e.best_validation) + "\n";
  }
  s += "best " + FormatGenome(ev.best()) + "\n";
  const std::string cp = ev.Checkpoint();
  for (std::size_t at = cp.find("genome "); at != std::string::npos;
       at = cp.find("genome ", at + 1)) {
    s += cp.substr(at, cp.find('\n', at) - at) + "\n";
  }
  return s;
}

std::string RunAll(const EvolutionParams& p) {
  Evolution ev(p);
  ev.Start();
  while (!ev.Done()) ev.Step();
  return Results(ev);
}

// The stall end: a lane ends (kStall) at the first sample that is stall_samples after the one
// where it got furthest round the loop, with the fitness it has there; until then it is the
// run without the stall end, and lanes that keep getting further, crash or lap run as there.
TEST(Episode, StallEndsOnlyEpisodesThatStopGettingFurther) {
  EXPECT_STREQ(EpisodeEndName(EpisodeEnd::kStall), "stall");
  const robot::World w = robot::ReadWorldFile(kWorldFile);
  MachineParams m;
  m.size = k5;
  const int lanes = 120;
  std::vector<Genome> genomes;
  std::vector<LaneStart> starts;
  for (int l = 0; l < lanes; ++l) {
    genomes.push_back(RandomGenome(k5, 9100 + static_cast<std::uint64_t>(l), 0.02 + 0.002 * l));
    starts.push_back({TrialStart(w, 3, l % 4), 50 + static_cast<std::uint64_t>(l)});
  }
  EngineOptions o;
  o.lanes = lanes;
  auto e = MakeEngine("packed", m, o);
  EpisodeParams p;
  p.max_samples = 1500;
  p.noise = true;
  std::vector<std::vector<TrackPoint>> tracks;
  EpisodeExtras full;
  full.tracks = &tracks;
  const std::vector<EpisodeResult> want = RunEpisodes(*e, genomes, w, starts, p, full);
  p.stall_samples = 200;
  const std::vector<EpisodeResult> got = RunEpisodes(*e, genomes, w, starts, p, nullptr);
  int stalled = 0, long_runs = 0;
  for (int l = 0; l < lanes; ++l) {
    const EpisodeResult& a = want[static_cast<std::size_t>(l)];
    const EpisodeResult& b = got[static_cast<std::size_t>(l)];
    const std::vector<TrackPoint>& track = tracks[static_cast<std::size_t>(l)];
    // The full run's angle round the loop after each sample but its last (the pose before the
    // next sample); the sample of the stall end by the rule.
    robot::LapFitness f(w.centre(), starts[static_cast<std::size_t>(l)].pose.p);
    double furthest = 0;
    int furthest_at = 0, stall_at = 0;
    for (int s = 1; s < a.samples && !stall_at; ++s) {
      f.Update(track[static_cast<std::size_t>(s)].pose.p);
      if (f.angle() > furthest) {
        furthest = f.angle();
        furthest_at = s;
      } else if (s - furthest_at >= p.stall_samples) {
        stall_at = s;
      }
    }
    if (stall_at) {
      ++stalled;
      EXPECT_EQ(b.end, EpisodeEnd::kStall) << "lane " << l;
      EXPECT_EQ(b.samples, stall_at) << "lane " << l;
      EXPECT_EQ(b.fitness, f.fitness()) << "lane " << l;
    } else {
      long_runs += a.samples > 2 * p.stall_samples;
      EXPECT_EQ(b.end, a.end) << "lane " << l;
      EXPECT_EQ(b.samples, a.samples) << "lane " << l;
      EXPECT_EQ(b.fitness, a.fitness) << "lane " << l;
    }
  }
  EXPECT_GE(stalled, 5);
  EXPECT_GE(long_runs, 1);
}

// A run stopped after `steps` generations and resumed from its checkpoint (kept in *checkpoint)
// in a new Evolution: its results at the end.
std::string Resumed(const EvolutionParams& p, int steps, std::string* checkpoint) {
  Evolution first(p);
  first.Start();
  for (int g = 0; g < steps; ++g) first.Step();
  *checkpoint = first.Checkpoint();
  Evolution second(p);
  second.Restore(*checkpoint, "checkpoint");
  while (!second.Done()) second.Step();
  return Results(second);
}

// p's run is the same on one thread and after a resume at generation `steps`, and its
// checkpoint does not restore into a run of `other`.
void ExpectRepeatsAndResumes(const EvolutionParams& p, int steps, const EvolutionParams& other) {
  const std::string straight = RunAll(p);
  EvolutionParams one = p;
  one.threads = 1;
  EXPECT_EQ(RunAll(one), straight);
  std::string checkpoint;
  EXPECT_EQ(Resumed(p, steps, &checkpoint), straight);
  Evolution differs(other);
  EXPECT_THROW(differs.Restore(checkpoint, "checkpoint"), std::invalid_argument);
}

TEST(Evolution, SameSeedSameRunDifferentSeedDifferentRun) {
  Evolution ev(Small("packed"));
  ev.Start();
  while (!ev.Done()) ev.Step();
  EXPECT_GT(ev.best_fitness(), 0.01);  // the robots do move: the comparisons below mean something
  const std::string a = Results(ev);
  EXPECT_EQ(RunAll(Small("packed")), a);
  EvolutionParams other = Small("packed");
  other.seed = 43;
  EXPECT_NE(RunAll(other), a);
  // Threads and kernel do not matter.
  EvolutionParams one = Small("packed");
  one.threads = 1;
  EXPECT_EQ(RunAll(one), a);
}

TEST(Evolution, EveryEngineGivesTheSameRun) {
  EvolutionParams p = Small("packed");
  p.generations = 2;
  p.population = 6;
  p.trials = 2;
  Evolution ev(p);
  ev.Start();
  while (!ev.Done()) ev.Step();
  EXPECT_GT(ev.best_fitness(), 0.01);
  const std::string packed = Results(ev);
  p.engine = "reference";
  EXPECT_EQ(RunAll(p), packed);
  p.engine = "verilator";
  EXPECT_EQ(RunAll(p), packed);
}

// A sweep's runs share one batch per generation and end at different generations (seed 1
// laps at generation 7 and leaves the batch); each gives the results it gives alone.
TEST(Sweep, EachRunEqualsTheSameRunAlone) {
  EvolutionParams p = Small("packed");
  p.population = 30;
  p.generations = 8;
  p.episode.max_samples = 3000;
  p.mutation = 0.02;
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  std::vector<int> going;
  const std::vector<SweepRun> runs =
      RunSweep(p, seeds, [&](int, int running) { going.push_back(running); });
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(going.front(), 3);
  EXPECT_EQ(going.back(), 2);  // seed 1 left after its lap
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    EvolutionParams alone = p;
    alone.seed = seeds[i];
    Evolution ev(alone);
    ev.Start();
    while (!ev.Done()) ev.Step();
    EXPECT_EQ(runs[i].seed, seeds[i]);
    ASSERT_EQ(runs[i].log.size(), ev.log().size()) << seeds[i];
    for (std::size_t g = 0; g < ev.log().size(); ++g) {
      EXPECT_EQ(runs[i].log[g].best, ev.log()[g].best) << seeds[i] << " " << g;
      EXPECT_EQ(runs[i].log[g].mean, ev.log()[g].mean) << seeds[i] << " " << g;
      EXPECT_EQ(runs[i].log[g].spread, ev.log()[g].spread) << seeds[i] << " " << g;
    }
    EXPECT_EQ(runs[i].best.genes, ev.best().genes) << seeds[i];
    EXPECT_EQ(runs[i].best_fitness, ev.best_fitness());
    EXPECT_EQ(runs[i].lap_generation,
              ev.best_fitness() >= 1.0 ? static_cast<int>(ev.log().size()) : 0);
  }
  EXPECT_EQ(runs[0].lap_generation, 7);
  EXPECT_THROW(RunSweep(p, {}), std::invalid_argument);
}

TEST(Evolution, ResumeEqualsAnUninterruptedRun) {
  const EvolutionParams p = Small("packed");
  const std::string straight = RunAll(p);
  Evolution first(p);
  first.Start();
  first.Step();
  first.Step();
  const std::string cp = first.Checkpoint();
  Evolution second(p);
  second.Restore(cp, "checkpoint");
  EXPECT_EQ(second.generation(), 2);
  while (!second.Done()) second.Step();
  EXPECT_EQ(Results(second), straight);
  EXPECT_THROW(second.Restore("codi-checkpoint 1\ngeneration 3\n", "cp"), std::invalid_argument);
  EXPECT_THROW(second.Restore("nonsense\n", "cp"), std::invalid_argument);
}

TEST(Evolution, ParamsRoundTripAndBadValuesAreRejected) {
  EvolutionParams p = Small("reference");
  p.episode.noise = true;
  p.dendrite = Dendrite::kOr;
  const EvolutionParams q = ParseParams(FormatParams(p), "params");
  EXPECT_EQ(FormatParams(q), FormatParams(p));
  p.population = 1;
  EXPECT_THROW(CheckParams(p), std::invalid_argument);
  EXPECT_THROW(ParseParams("codi-evolve 1\nworld x\n", "params"), std::invalid_argument);
  // A value outside its choices, or a seed that is not a number, names the key.
  const std::string good = FormatParams(q);
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"dendrite or", "dendrite OR"},
                                                        {"noise on", "noise yes"},
                                                        {"engine reference", "engine fast"},
                                                        {"keep-going off", "keep-going maybe"},
                                                        {"seed ", "seed x"}}) {
    std::string bad = good;
    const std::size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    try {
      ParseParams(bad, "params");
      ADD_FAILURE() << "accepted " << to;
    } catch (const std::invalid_argument& e) {
      const std::string key = to.substr(0, to.find(' '));
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(Evolution, TrialStartsAreSeededAndClearOfWalls) {
  const robot::World w = robot::ReadWorldFile(kWorldFile);
  EXPECT_EQ(TrialStart(w, 1, 0).p, w.start().p);
  for (int t = 1; t < 10; ++t) {
    const robot::Pose a = TrialStart(w, 5, t), b = TrialStart(w, 5, t);
    EXPECT_EQ(a.p, b.p);
    EXPECT_GT(w.Clearance(a.p), robot::kBodyRadius);
    EXPECT_LE((a.p - w.start().p).norm(), 30);
  }
}

// A genome's mean fitness over the trials of one world, run alone (its own batch), with the
// trials of `trial_seed` (the run's seed unless given).
double AloneOnWorld(const EvolutionParams& p, const Genome& g, const robot::World& world,
                    std::uint64_t trial_seed = 0) {
  EngineOptions o;
  o.lanes = p.trials;
  auto engine = MakeEngine("reference", ControllerMachine(p), o);
  const std::vector<EpisodeResult> r = RunEpisodes(
      *engine, std::vector<Genome>(static_cast<std::size_t>(p.trials), g), world,
      TrialStarts(world, trial_seed ? trial_seed : p.seed, p.trials), p.episode, nullptr);
  double sum = 0;
  for (const EpisodeResult& e : r) sum += e.fitness;
  return sum / p.trials;
}

EvolutionParams SeveralWorlds() {
  EvolutionParams p = Small("packed");
  p.worlds = {kWorldFile, kOctagon};
  p.random_worlds = 1;
  p.random_every = 1;
  p.trials = 2;
  p.episode.noise = true;
  p.generations = 3;
  return p;
}

// The fitness over several worlds (two files and a random arena, noisy trials) is the mean,
// or the minimum, of what the best genome scores on each world alone; the log keeps each.
TEST(Evolution, SeveralWorldsFitnessIsTheAggregateOfEachWorldAlone) {
  for (Aggregate aggregate : {Aggregate::kMean, Aggregate::kMin}) {
    EvolutionParams p = SeveralWorlds();
    p.aggregate = aggregate;
    p.generations = 1;
    Evolution ev(p);
    ev.Start();
    const GenerationLog& e = ev.Step();
    ASSERT_EQ(e.worlds.size(), 3u);
    EXPECT_EQ(ev.world_names(), (std::vector<std::string>{"default", "octagon", "random1"}));
    robot::RandomWorldOptions rect;
    rect.shape = robot::ArenaShape::kRect;  // arena 0 of a set is a rectangle
    const robot::World random =
        robot::ParseWorld(robot::RandomWorld(RandomWorldSeed(p.seed, 0, 0), rect).text, "random1");
    const std::vector<robot::World> worlds = {robot::ReadWorldFile(kWorldFile),
                                              robot::ReadWorldFile(kOctagon), random};
    std::vector<double> alone;
    for (std::size_t w = 0; w < worlds.size(); ++w) {
      alone.push_back(AloneOnWorld(p, ev.best(), worlds[w]));
      EXPECT_EQ(alone.back(), e.worlds[w]) << "world " << w;
    }
    EXPECT_GT(*std::max_element(alone.begin(), alone.end()), 0.01);  // the robots move
    EXPECT_EQ(e.best, AggregateFitness(alone, aggregate));
    const double mean = (alone[0] + alone[1] + alone[2]) / 3;
    EXPECT_NEAR(e.best,
                aggregate == Aggregate::kMean ? mean : std::min({alone[0], alone[1], alone[2]}),
                1e-12);
  }
}

// Several worlds with noise, a new random arena every generation: the same seed gives the same
// run on any number of threads, and a run resumed from a checkpoint (across a change of random
// arenas) ends as the uninterrupted one.
TEST(Evolution, SeveralNoisyWorldsAreDeterministicAndResume) {
  const EvolutionParams p = SeveralWorlds();
  const std::string straight = RunAll(p);
  EXPECT_EQ(RunAll(p), straight);
  EvolutionParams fixed = p;
  fixed.random_every = 0;  // one random arena for the whole run: another run
  EXPECT_NE(RunAll(fixed), straight);
  // The checkpoint of a run of three worlds keeps three values per log line.
  EvolutionParams two = p;
  two.random_worlds = 0;
  ExpectRepeatsAndResumes(p, 2, two);
}

// A new set (--random-every) brings new trials: start poses and noise from TrialSetSeed, the
// run's own seed in the first set only.
TEST(Evolution, NewSetsBringNewStartPosesAndNoise) {
  EvolutionParams p = SeveralWorlds();
  p.random_every = 2;
  EXPECT_EQ(TrialSetSeed(p.seed, 0), p.seed);
  EXPECT_NE(TrialSetSeed(p.seed, 1), p.seed);
  EXPECT_NE(TrialSetSeed(p.seed, 1), TrialSetSeed(p.seed, 2));
  Evolution ev(p);
  ev.Start();
  std::vector<std::vector<LaneStart>> seen;
  for (int g = 0; g < 3; ++g) {
    std::vector<Genome> lanes;
    std::vector<LaneStart> starts;
    ev.GenerationLanes(&lanes, &starts);
    ASSERT_EQ(starts.size(), static_cast<std::size_t>(p.population * 3 * p.trials));
    const std::uint64_t seed = TrialSetSeed(p.seed, RandomSetOf(p, g));
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const int t = static_cast<int>(k % static_cast<std::size_t>(p.trials));
      ASSERT_EQ(starts[k].noise_seed, TrialNoiseSeed(seed, t)) << "generation " << g;
      if (k / static_cast<std::size_t>(p.trials) % 3 == 0) {  // world 0: default.world
        const robot::Pose want = TrialStart(*starts[k].world, seed, t);
        ASSERT_EQ(starts[k].pose.p.x(), want.p.x());
        ASSERT_EQ(starts[k].pose.heading, want.heading);
      }
    }
    seen.push_back(starts);
    EngineOptions o;
    o.lanes = static_cast<int>(lanes.size());
    auto engine = MakeEngine("packed", ControllerMachine(p), o);
    ev.Consume(RunEpisodes(*engine, lanes, *starts[0].world, starts, p.episode, nullptr));
  }
  EXPECT_EQ(seen[0][1].noise_seed, seen[1][1].noise_seed);  // generations 0 and 1: set 0
  EXPECT_NE(seen[1][1].noise_seed, seen[2][1].noise_seed);  // generation 2: set 1
  EXPECT_NE(seen[1][1].pose.p.x(), seen[2][1].pose.p.x());  // trial 1 jitters its start
}

EvolutionParams Validated() {
  EvolutionParams p = Small("packed");
  p.population = 30;
  p.generations = 14;
  p.episode.max_samples = 3000;
  p.mutation = 0.02;
  p.seed = 1;
  p.validation_worlds = 1;
  return p;
}

// With a validation set the best genome is the elite genome of the best validation fitness,
// which is the aggregate of what it scores alone on the files and the validation arena with
// the validation trials; and the run stops at validation 1.0, not training 1.0: seed 1 laps
// the training world at generation 6 and stops after 7 generations without validation, and
// its lapping genome is validated (with 1.0) as generation 7's elite.
TEST(Evolution, ValidationChoosesTheBestGenomeAndTheStop) {
  const EvolutionParams p = Validated();
  Evolution ev(p);
  ev.Start();
  while (!ev.Done()) ev.Step();
  const std::vector<GenerationLog>& log = ev.log();
  ASSERT_EQ(log.size(), 8u);
  EXPECT_EQ(log[6].best_so_far, 1.0);
  EXPECT_LT(log[6].best_validation, 1.0);
  EXPECT_EQ(ev.best_validation(), 1.0);
  double running = -1;
  for (const GenerationLog& e : log) {
    EXPECT_GE(e.validation, 0);
    running = std::max(running, e.validation);
    EXPECT_EQ(e.best_validation, running);
  }
  EvolutionParams plain = p;
  plain.validation_worlds = 0;
  Evolution without(plain);
  without.Start();
  while (!without.Done()) without.Step();
  EXPECT_EQ(without.log().size(), 7u);
  EXPECT_EQ(without.log().back().best_validation, -1);

  // Generation 3's best validation (below 1) is what its best genome scores alone.
  Evolution three(p);
  three.Start();
  for (int g = 0; g < 4; ++g) three.Step();
  ASSERT_EQ(three.validation_worlds().size(), 2u);
  const robot::World arena = ValidationWorld(p.seed, 0, "validation1");
  // Not the run's first training arena (the same shape, a rectangle).
  const robot::World training = RunRandomWorld(p.seed, 0, 0, "random1");
  EXPECT_FALSE(arena.walls().size() == training.walls().size() &&
               arena.start().p == training.start().p);
  const std::vector<robot::World> worlds = {robot::ReadWorldFile(kWorldFile), arena};
  std::vector<double> alone;
  for (const robot::World& w : worlds) {
    alone.push_back(AloneOnWorld(p, three.best(), w, ValidationTrialSeed(p.seed)));
  }
  EXPECT_GT(three.best_validation(), 0.01);
  EXPECT_LT(three.best_validation(), 1.0);
  EXPECT_EQ(three.best_validation(), AggregateFitness(alone, p.aggregate));
}

// --random-width-range and --random-size-range draw the training and the validation arenas.
TEST(Evolution, ArenaRangesDrawTheTrainingAndValidationArenas) {
  EvolutionParams p = Small("packed");
  p.random_worlds = 2;
  p.validation_worlds = 2;
  p.arenas.width_lo = 150;
  p.arenas.width_hi = 160;
  p.arenas.size_lo = 500;
  p.arenas.size_hi = 520;
  const Evolution ev(p);
  ASSERT_EQ(ev.worlds().size(), 3u);
  ASSERT_EQ(ev.validation_worlds().size(), 3u);
  for (int k = 0; k < 2; ++k) {
    const robot::World& training = ev.worlds()[static_cast<std::size_t>(1 + k)];
    const robot::World& validation = ev.validation_worlds()[static_cast<std::size_t>(1 + k)];
    const robot::World want = RunRandomWorld(p.seed, 0, k, "random", p.arenas);
    const robot::World want_validation = ValidationWorld(p.seed, k, "validation", p.arenas);
    const robot::World wide = RunRandomWorld(p.seed, 0, k, "random");
    EXPECT_EQ(training.start().p, want.start().p) << k;
    EXPECT_EQ(validation.start().p, want_validation.start().p) << k;
    EXPECT_NE(training.start().p, wide.start().p) << k;
    // A loop of at most 520 mm a side, turned: within its diagonal, 736 mm.
    for (const robot::World* w : {&training, &validation}) {
      for (const robot::Segment& s : w->walls()) {
        EXPECT_LE((s.a - s.b).norm(), 736) << k;
      }
    }
  }
}

// Validation with noise, two trials and new training sets every generation: the same run on
// any number of threads, after a resume, and in a sweep; a validating run's checkpoint does
// not restore into a run without validation.
TEST(Evolution, ValidatedNoisyRunsAreDeterministicAndResume) {
  EvolutionParams p = SeveralWorlds();
  p.validation_worlds = 2;
  EvolutionParams plain = p;
  plain.validation_worlds = 0;
  ExpectRepeatsAndResumes(p, 1, plain);
  Evolution whole(p);
  whole.Start();
  while (!whole.Done()) whole.Step();
  const std::vector<SweepRun> sweep = RunSweep(p, {p.seed});
  ASSERT_EQ(sweep.size(), 1u);
  EXPECT_EQ(sweep[0].best.genes, whole.best().genes);
  EXPECT_EQ(sweep[0].best_fitness, whole.best_validation());
  // The elite is what is validated: none, no validation.
  p.elite = 0;
  EXPECT_THROW(CheckParams(p), std::invalid_argument);
}

TEST(Evolution, BadWorldSetsAreRejected) {
  EvolutionParams p = Small("packed");
  p.worlds = {kWorldFile, std::string(CODI_SOURCE_DIR) + "/worlds/../worlds/default.world"};
  EXPECT_THROW(CheckParams(p), std::invalid_argument);
  p.worlds = {};
  EXPECT_THROW(CheckParams(p), std::invalid_argument);
  p.worlds = {kWorldFile};
  p.population = 1000;
  p.trials = 10;
  p.random_worlds = 6;  // 70,000 lanes
  EXPECT_THROW(CheckParams(p), std::invalid_argument);
  // A params.txt naming one world twice names the line.
  EvolutionParams q = Small("packed");
  q.worlds = {kWorldFile, kWorldFile};
  std::string text = FormatParams(Small("packed"));
  text.insert(text.find("population"), "world \"" + kWorldFile + "\"\n");
  try {
    ParseParams(text, "params.txt");
    ADD_FAILURE() << "accepted a world twice";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("given twice"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("params.txt:", 0), 0u) << e.what();
  }
  // A world without a loop round its centre: a wall across the corridor.
  const std::string blocked = std::filesystem::temp_directory_path().string() + "/codi-blocked-" +
                              std::to_string(::getpid()) + ".world";
  {
    std::ofstream f(blocked);
    f << "codi-world 1\nsize 1000 1000\nbox 250 250 500 500\nwall 0 500 250 500\n"
         "start 500 125 180\ncentre 500 500\n";
  }
  try {
    ReadRunWorld(blocked);
    ADD_FAILURE() << "accepted a world without a loop";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(blocked + ": no loop"), std::string::npos) << e.what();
  }
  std::filesystem::remove(blocked);
}

}  // namespace
}  // namespace codi
