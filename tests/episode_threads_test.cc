// The robots of an episode batch on the engine's threads (RunEpisodes, Engine::RunTasks): the
// episodes of two threads are those of one, in every lane, with noise and tracks and with the
// exact early end; so are those of an engine with more lanes than episodes (MakeEpisodeEngine:
// the episodes spread over its lane groups, with per-episode clamp lists, tracks and results).
// scripts/sanitize.sh also runs this program under ThreadSanitizer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "format/random_genome.h"
#include "host/episode/episodes.h"
#include "host/ga/evolution.h"
#include "robot/world.h"
#include "sim/engine_factory.h"

namespace codi {
namespace {

struct Batch {
  std::vector<EpisodeResult> results;
  std::vector<std::vector<TrackPoint>> tracks;
  int early_ends = 0;
  std::vector<long> progress;  // what EpisodeExtras::progress was told, call by call
};

// spread: the engine from MakeEpisodeEngine (more lanes than episodes), else one lane each.
Batch RunBatch(int threads, const robot::World& w, const std::vector<Genome>& genomes,
               const std::vector<LaneStart>& starts, const EpisodeParams& p, bool tracks,
               bool spread = false, const LaneInject* clamp = nullptr) {
  MachineParams m;
  m.size = kControllerSize;
  EngineOptions o;
  o.lanes = static_cast<int>(genomes.size());
  o.threads = threads;
  auto e = spread ? MakeEpisodeEngine("packed", m, o) : MakeEngine("packed", m, o);
  if (spread) {
    EXPECT_GT(e->lanes(), o.lanes);
  }
  Batch b;
  EpisodeExtras extras;
  extras.early_ends = &b.early_ends;
  extras.clamp = clamp;
  if (tracks) extras.tracks = &b.tracks;
  extras.progress = [&b](long ended) { b.progress.push_back(ended); };
  b.results = RunEpisodes(*e, genomes, w, starts, p, extras);
  // The progress callback, called from every thread one at a time, counts up to the batch.
  EXPECT_FALSE(b.progress.empty());
  for (std::size_t k = 1; k < b.progress.size(); ++k) EXPECT_LE(b.progress[k - 1], b.progress[k]);
  if (!b.progress.empty()) {
    EXPECT_EQ(b.progress.back(), static_cast<long>(genomes.size()));
  }
  return b;
}

void ExpectSameBatch(const Batch& one, const Batch& two, bool tracks, const std::string& what) {
  ASSERT_EQ(two.results.size(), one.results.size()) << what;
  for (std::size_t l = 0; l < one.results.size(); ++l) {
    const EpisodeResult& a = one.results[l];
    const EpisodeResult& b = two.results[l];
    EXPECT_EQ(b.fitness, a.fitness) << what << " lane " << l;
    EXPECT_EQ(b.end, a.end) << what << " lane " << l;
    EXPECT_EQ(b.samples, a.samples) << what << " lane " << l;
    if (!tracks) continue;
    ASSERT_EQ(two.tracks[l].size(), one.tracks[l].size()) << what << " lane " << l;
    ASSERT_EQ(one.tracks[l].size(), static_cast<std::size_t>(a.samples)) << what << " lane " << l;
    for (std::size_t s = 0; s < one.tracks[l].size(); ++s) {
      const TrackPoint& x = one.tracks[l][s];
      const TrackPoint& y = two.tracks[l][s];
      ASSERT_TRUE(x.pose.p == y.pose.p && x.pose.heading == y.pose.heading && x.speeds == y.speeds)
          << what << " lane " << l << " sample " << s;
    }
  }
  EXPECT_EQ(two.early_ends, one.early_ends) << what;
}

// 300 lanes: four full 64-lane words of inject masks and a part-filled fifth, each lane its own
// genome, start pose and noise stream.
TEST(EpisodeThreads, TwoThreadsGiveTheEpisodesOfOne) {
  const robot::World w =
      robot::ReadWorldFile(std::string(CODI_SOURCE_DIR) + "/worlds/octagon.world");
  const int lanes = 300;
  std::vector<Genome> genomes;
  std::vector<LaneStart> starts;
  for (int l = 0; l < lanes; ++l) {
    genomes.push_back(
        RandomGenome(kControllerSize, 5200 + static_cast<std::uint64_t>(l), 0.02 + 0.001 * l));
    starts.push_back({TrialStart(w, 11, l % 7), 900 + static_cast<std::uint64_t>(l)});
  }
  for (bool noise : {true, false}) {
    EpisodeParams p;
    p.noise = noise;
    p.max_samples = 600;
    p.stall_samples = noise ? 250 : 0;
    // With noise: every lane's track; without: the exact early end (off with tracks).
    const Batch one = RunBatch(1, w, genomes, starts, p, noise);
    const Batch two = RunBatch(2, w, genomes, starts, p, noise);
    const Batch spread = RunBatch(2, w, genomes, starts, p, noise, true);
    ExpectSameBatch(one, two, noise, "two threads, noise " + std::to_string(noise));
    ExpectSameBatch(one, spread, noise, "spread, noise " + std::to_string(noise));
    int crashed = 0, survived = 0;
    for (const EpisodeResult& a : one.results) {
      crashed += a.end == EpisodeEnd::kCrash;
      survived += a.end != EpisodeEnd::kCrash;
    }
    // The batch has robots that crash and robots that drive on, in several words.
    EXPECT_GE(crashed, 20) << "noise " << noise;
    EXPECT_GE(survived, 20) << "noise " << noise;
    if (!noise) {
      EXPECT_GE(one.early_ends, 5);
    }
  }
  // Clamp lists per episode follow their episodes into the lanes they are spread to: a
  // different neuron clamped in each (a face centre, or none).
  LaneInject clamp(static_cast<std::size_t>(lanes));
  for (int l = 0; l < lanes; ++l) {
    if (l % 3 != 0) clamp[static_cast<std::size_t>(l)] = {InputCentre(l % 4)};
  }
  EpisodeParams p;
  p.max_samples = 400;
  const Batch one = RunBatch(1, w, genomes, starts, p, true, false, &clamp);
  const Batch spread = RunBatch(2, w, genomes, starts, p, true, true, &clamp);
  ExpectSameBatch(one, spread, true, "spread with clamps");
  const Batch unclamped = RunBatch(1, w, genomes, starts, p, true);
  int changed = 0;
  for (int l = 0; l < lanes; ++l) {
    changed += unclamped.results[static_cast<std::size_t>(l)].samples !=
               one.results[static_cast<std::size_t>(l)].samples;
  }
  EXPECT_GT(changed, 0);  // the clamps matter, so their lanes are checked
}

// The engines MakeEpisodeEngine makes: a packed engine's 64-lane groups in a number both
// threads share evenly, no more lanes on one thread or in one group, the reference engine's
// one group as asked; RunEpisodes takes up to that many genomes, and not more.
TEST(EpisodeThreads, EpisodeEnginesHaveGroupsForEveryThread) {
  MachineParams m;
  m.size = kControllerSize;
  auto lanes_of = [&](const std::string& name, int lanes, int threads) {
    EngineOptions o;
    o.lanes = lanes;
    o.threads = threads;
    return MakeEpisodeEngine(name, m, o)->lanes();
  };
  EXPECT_EQ(lanes_of("packed", 100, 2), 128);
  EXPECT_EQ(lanes_of("packed", 130, 2), 256);
  EXPECT_EQ(lanes_of("packed", 256, 2), 256);
  EXPECT_EQ(lanes_of("packed", 100, 1), 100);
  EXPECT_EQ(lanes_of("packed", 60, 2), 60);
  EXPECT_EQ(lanes_of("packed", kMaxLanes - 1, 3), kMaxLanes - 1);  // no room to round up
  EXPECT_EQ(lanes_of("reference", 100, 2), 100);
  EngineOptions o;
  o.lanes = 3;
  auto e = MakeEngine("reference", m, o);
  const robot::World w =
      robot::ReadWorldFile(std::string(CODI_SOURCE_DIR) + "/worlds/default.world");
  const std::vector<Genome> four(4, RandomGenome(kControllerSize, 1, 0.1));
  const std::vector<LaneStart> starts(4, LaneStart{w.start(), 1});
  EpisodeParams p;
  p.max_samples = 10;
  EXPECT_THROW(RunEpisodes(*e, four, w, starts, p, nullptr), std::invalid_argument);
  const std::vector<Genome> two(four.begin(), four.begin() + 2);
  const std::vector<LaneStart> two_starts(starts.begin(), starts.begin() + 2);
  EXPECT_EQ(RunEpisodes(*e, two, w, two_starts, p, nullptr).size(), 2u);
  EXPECT_THROW(RunEpisodes(*e, two, w, starts, p, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace codi
