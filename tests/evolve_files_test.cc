// The files of an evolution run, read back strictly: params.txt and the checkpoint. Each case
// here is a file the readers once accepted (or crashed on).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "host/ga/checkpoint.h"
#include "host/ga/evolution.h"
#include "host/ga/evolve_options.h"
#include "sim/engine_factory.h"

namespace codi {
namespace {

const std::string kWorldFile = std::string(CODI_SOURCE_DIR) + "/worlds/default.world";

EvolutionParams Small() {
  EvolutionParams p;
  p.worlds = {kWorldFile};
  p.population = 4;
  p.generations = 3;
  p.seed = 9;
  p.episode.max_samples = 200;
  return p;
}

// The error a reader gives, "" when it accepts.
template <class F>
std::string ErrorOf(F read) {
  try {
    read();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(Params, RoundTripAndEveryOptionIsWritten) {
  EvolutionParams p = Small();
  p.worlds = {"/a folder/with \"quotes\".world"};
  p.episode.noise = true;
  p.keep_going = true;
  p.density = 0.123456789;
  p.seed = 18446744073709551615ull;
  const std::string text = FormatParams(p);
  EXPECT_EQ(FormatParams(ParseParams(text, "params.txt")), text);
  for (const ParamOption& o : ParamOptions()) {
    EXPECT_NE(text.find("\n" + o.name + " "), std::string::npos) << o.name;
  }
}

TEST(Params, MalformedFilesNameTheLineAndKey) {
  const std::string good = FormatParams(Small());
  const std::pair<std::string, std::string> cases[] = {
      // An integer that overflowed to 2 was once accepted.
      {Replace(good, "population 4", "population 4294967298"),
       "params.txt:3: 'population': expected an integer (2..4096), found '4294967298'"},
      {Replace(good, "population 4", "population 4\npopulation 5"),
       "params.txt:4: 'population' given twice (first on line 3)"},
      {Replace(good, "trials 1", "trials 1\ncolour red"), "params.txt:12: unknown key 'colour'"},
      {"\n" + Replace(good, "codi-evolve 1\n", ""),
       "params.txt:2: expected the header 'codi-evolve 1'"},
      {Replace(good, "seed 9", "seed 9 10"), "params.txt:5: expected 'key value', found 3 tokens"},
      {Replace(good, "density 0.1", "density 0x1p-3"),
       "params.txt:6: 'density': expected a number (0..1), found '0x1p-3'"},
      {Replace(good, "max-samples 200", ""), "missing 'max-samples'"},
      {Replace(good, "tournament 3", "tournament 9"),
       "tournament 9 is larger than the population 4"},
      {std::string("codi-evolve 1\nworld a\0b\n", 22), "control byte 0x00"},
      {Replace(good, "random-size-range 800:1500", "random-size-range 1500:800"),
       "'random-size-range': expected LO:HI with LO <= HI, found '1500:800'"},
      {Replace(good, "random-width-range 180:300", "random-width-range 180"),
       "'random-width-range': expected LO:HI, found '180'"},
      {Replace(good, "random-size-range 800:1500", "random-size-range 700:1500"),
       "the smallest size must be at least 2.5 x the widest corridor (750)"},
  };
  for (const auto& c : cases) {
    const std::string &text = c.first, &message = c.second;
    const std::string err = ErrorOf([&] { ParseParams(text, "params.txt"); });
    EXPECT_NE(err.find(message), std::string::npos) << "got: " << err << "\nwant: " << message;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

TEST(Params, CheckUsesTheTablesRanges) {
  EvolutionParams p = Small();
  EXPECT_EQ(ErrorOf([&] { CheckParams(p); }), "");
  p.episode.settle = 0;
  EXPECT_EQ(ErrorOf([&] { CheckParams(p); }), "settle: expected an integer (1..1000), found '0'");
  p = Small();
  p.population = 4096;
  p.trials = 64;
  EXPECT_NE(ErrorOf([&] { CheckParams(p); }).find("262144 lanes"), std::string::npos);
}

// A checkpoint without its "run" lines (the identity, which a parse does not require), so that
// the line numbers below are the GA state's.
std::string WithoutIdentity(const std::string& cp) {
  std::string out;
  std::size_t at = 0;
  while (at < cp.size()) {
    const std::size_t end = cp.find('\n', at);
    const std::string line = cp.substr(at, end - at + 1);
    if (line.rfind("run ", 0) != 0) out += line;
    at = end + 1;
  }
  return out;
}

std::string CheckpointAfter(int generations) {
  Evolution ev(Small());
  ev.Start();
  for (int g = 0; g < generations; ++g) ev.Step();
  return WithoutIdentity(ev.Checkpoint());
}

TEST(Checkpoint, RoundTripAtEveryGeneration) {
  for (int g = 0; g <= 2; ++g) {
    const std::string cp = CheckpointAfter(g);
    const RunState s = ParseCheckpoint(cp, "cp", 4);
    EXPECT_EQ(s.generation, g);
    EXPECT_EQ(FormatCheckpoint(s), cp);
  }
}

TEST(Checkpoint, InconsistentFilesAreRejected) {
  const std::string g0 = CheckpointAfter(0), g2 = CheckpointAfter(2);
  const std::pair<std::string, std::string> cases[] = {
      // Generation 0 claiming fitness 1 once made --resume read an empty log (segfault).
      {Replace(g0, "best-fitness -1", "best-fitness 1"),
       "cp:3: the best fitness 1 is not the log's best so far -1"},
      {Replace(g2, "best ", "bust "), "cp:4: expected 'best', found 'bust'"},
      {g2 + "junk 1\n", "cp:11: expected end of file after 4 genomes, found 'junk'"},
      {Replace(g2, "log 1 ", "log 1 5 0 0 5 0 0 #"), "cp:6: expected a fitness (0..1), found '5'"},
      {Replace(g2, "generation 2", "generation 3"), "expected 'log', found 'genome'"},
      {Replace(g2, "log 1 ", "log 0 "), "expected the log entry's generation (1..1)"},
      {Replace(g2, g2.substr(g2.find("\nbest ") + 1, 10), "best 00"), "expected 125 genes"},
      {Replace(g0, "best none", "best 00"), "cp:4: expected 'best none' at generation 0"},
      {g2.substr(0, g2.rfind("genome ")), "expected 4 genomes, found 3"},
  };
  for (const auto& c : cases) {
    const std::string &text = c.first, &message = c.second;
    const std::string err = ErrorOf([&] { ParseCheckpoint(text, "cp", 4); });
    EXPECT_NE(err.find(message), std::string::npos) << "got: " << err << "\nwant: " << message;
  }
  // An elapsed time of 1e308 once overflowed the log writer's buffers.
  std::string big = g2;
  const std::size_t at = big.find("log 1 ");
  const std::size_t end = big.find('\n', at);
  std::string line = big.substr(at, end - at);
  const std::size_t sixth = [&] {
    std::size_t p = 0;
    for (int k = 0; k < 6; ++k) p = line.find(' ', p + 1);
    return p;
  }();
  const std::size_t seventh = line.find(' ', sixth + 1);
  line.replace(sixth + 1, seventh - sixth - 1, "1e308");
  big.replace(at, end - at, line);
  EXPECT_NE(ErrorOf([&] { ParseCheckpoint(big, "cp", 4); }).find("an elapsed time"),
            std::string::npos);
}

// A validating run's checkpoint keeps the validation and its running maximum on every log line.
TEST(Checkpoint, ValidationRoundTripsAndMustBeTheRunningMaximum) {
  EvolutionParams p = Small();
  p.validation_worlds = 1;
  Evolution ev(p);
  ev.Start();
  for (int g = 0; g < 2; ++g) ev.Step();
  const std::string cp = WithoutIdentity(ev.Checkpoint());
  const RunState s = ParseCheckpoint(cp, "cp", 4, 1, true);
  EXPECT_EQ(FormatCheckpoint(s), cp);
  ASSERT_EQ(s.log.size(), 2u);
  EXPECT_GE(s.log[1].best_validation, s.log[1].validation);
  EXPECT_NE(ErrorOf([&] { ParseCheckpoint(cp, "cp", 4); }).find("'log' takes 7 values"),
            std::string::npos);
  // Generation 0's best validation above its validation.
  const std::size_t at = cp.find("log 0 ");
  const std::size_t end = cp.find('\n', at);
  std::string bad = cp;
  bad.replace(bad.rfind(' ', end) + 1, end - bad.rfind(' ', end) - 1, "1");
  EXPECT_NE(ErrorOf([&] {
              ParseCheckpoint(bad, "cp", 4, 1, true);
            }).find("cp:5: expected the best validation so far"),
            std::string::npos)
      << ErrorOf([&] { ParseCheckpoint(bad, "cp", 4, 1, true); });
}

TEST(Evolution, NoisyTrialsAreTheSameEveryGenerationAndReplayExactly) {
  EvolutionParams p = Small();
  p.episode.noise = true;
  p.trials = 2;
  p.generations = 2;
  Evolution ev(p);
  ev.Start();
  while (!ev.Done()) ev.Step();
  // The best genome, replayed alone from params and trial starts, gives the logged fitness.
  const robot::World world = robot::ReadWorldFile(p.worlds.front());
  MachineParams m;
  m.size = kControllerSize;
  EngineOptions o;
  o.lanes = p.trials;
  auto engine = MakeEngine("reference", m, o);
  const auto results = RunEpisodes(*engine, {ev.best(), ev.best()}, world,
                                   TrialStarts(world, p.seed, 2), p.episode, nullptr);
  EXPECT_EQ((results[0].fitness + results[1].fitness) / 2, ev.best_fitness());
  EXPECT_NE(TrialNoiseSeed(p.seed, 0), TrialNoiseSeed(p.seed, 1));
}

}  // namespace
}  // namespace codi
