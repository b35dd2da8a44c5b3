// Golden results: a short evolution pinned by a hash of its results, on every engine, and the
// bundled controller's lap. A change that alters results must change kGoldenRun on purpose,
// and its commit must say why.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "common/files.h"
#include "common/tokenizer.h"
#include "format/text_format.h"
#include "host/episode/episodes.h"
#include "host/ga/evolution.h"
#include "sim/engine_factory.h"

namespace codi {
namespace {

const std::string kSource = CODI_SOURCE_DIR;

std::uint64_t Hash(const std::string& text) { return Fnv1a(text.data(), text.size()); }

// Everything a run decides: per generation its fitness values (exact), the best genome, and the
// last population (the checkpoint's genomes). Not the timings.
std::string Results(const Evolution& ev) {
  std::string s;
  for (const GenerationLog& e : ev.log()) {
    s += std::to_string(e.generation) + " " + FormatReal(e.best) + " " + FormatReal(e.mean) + " " +
         FormatReal(e.spread) + " " + FormatReal(e.best_so_far) + "\n";
  }
  s += FormatGenome(ev.best());
  const std::string cp = ev.Checkpoint();
  return s + cp.substr(cp.find("genome "));
}

EvolutionParams Short(const std::string& engine) {
  EvolutionParams p;
  p.worlds = {kSource + "/worlds/default.world"};
  p.population = 16;
  p.generations = 4;
  p.seed = 2026;
  p.trials = 2;
  p.episode.max_samples = 1500;
  p.episode.noise = true;
  p.engine = engine;
  p.keep_going = true;
  return p;
}

// The hash of Results() for Short(): seed 2026, population 16 x 2 noisy trials, 4 generations
// of at most 1500 samples on the default world.
constexpr std::uint64_t kGoldenRun = 0x2faa3ff75ad0397b;

TEST(Golden, AShortEvolutionGivesThePinnedResultsOnEveryEngine) {
  for (const std::string& engine : EngineNames()) {
    Evolution ev(Short(engine));
    ev.Start();
    while (!ev.Done()) ev.Step();
    ASSERT_EQ(ev.log().size(), 4u);
    EXPECT_GT(ev.best_fitness(), 0.05) << engine;  // robots that move: the hash means something
    EXPECT_EQ(Hash(Results(ev)), kGoldenRun)
        << engine << ": results changed; if on purpose, set kGoldenRun to 0x" << std::hex
        << Hash(Results(ev)) << " and say why in the commit";
  }
}

TEST(Golden, TheBundledControllerLapsTheDefaultWorld) {
  const Genome g = ReadGenomeFile(kSource + "/examples/controller-seed1.genome");
  const robot::World w = robot::ReadWorldFile(kSource + "/worlds/default.world");
  MachineParams m;
  m.size = kControllerSize;
  for (const std::string& engine : EngineNames()) {
    auto e = MakeEngine(engine, m);
    const EpisodeResult r =
        RunEpisodes(*e, {g}, w, {{w.start(), TrialNoiseSeed(1, 0)}}, EpisodeParams(), nullptr)[0];
    EXPECT_EQ(r.end, EpisodeEnd::kLap) << engine << ": fitness " << r.fitness;
    EXPECT_EQ(r.fitness, 1.0) << engine;
    EXPECT_EQ(r.samples, 2515) << engine;
  }
}

}  // namespace
}  // namespace codi
