// The robots of an episode batch on the engine's threads (RunEpisodes, Engine::RunTasks): the
// episodes of two threads are those of one, in every lane, with noise and tracks and with the
// exact early end. scripts/sanitize.sh also runs this program under ThreadSanitizer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "format/random_genome.h"
#include "host/controller.h"
#include "host/evolution.h"
#include "robot/world.h"
#include "sim/engine_factory.h"

namespace codi {
namespace {

struct Batch {
  std::vector<EpisodeResult> results;
  std::vector<std::vector<TrackPoint>> tracks;
  int early_ends = 0;
};

Batch RunBatch(int threads, const robot::World& w, const std::vector<Genome>& genomes,
               const std::vector<LaneStart>& starts, const EpisodeParams& p, bool tracks) {
  MachineParams m;
  m.size = kControllerSize;
  EngineOptions o;
  o.lanes = static_cast<int>(genomes.size());
  o.threads = threads;
  auto e = MakeEngine("packed", m, o);
  Batch b;
  EpisodeExtras extras;
  extras.early_ends = &b.early_ends;
  if (tracks) extras.tracks = &b.tracks;
  b.results = RunEpisodes(*e, genomes, w, starts, p, extras);
  return b;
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
    int crashed = 0, survived = 0;
    for (std::size_t l = 0; l < static_cast<std::size_t>(lanes); ++l) {
      const EpisodeResult& a = one.results[l];
      const EpisodeResult& b = two.results[l];
      EXPECT_EQ(b.fitness, a.fitness) << "noise " << noise << " lane " << l;
      EXPECT_EQ(b.end, a.end) << "noise " << noise << " lane " << l;
      EXPECT_EQ(b.samples, a.samples) << "noise " << noise << " lane " << l;
      crashed += a.end == EpisodeEnd::kCrash;
      survived += a.end != EpisodeEnd::kCrash;
      if (!noise) continue;
      ASSERT_EQ(two.tracks[l].size(), one.tracks[l].size()) << "lane " << l;
      ASSERT_EQ(one.tracks[l].size(), static_cast<std::size_t>(a.samples)) << "lane " << l;
      for (std::size_t s = 0; s < one.tracks[l].size(); ++s) {
        const TrackPoint& x = one.tracks[l][s];
        const TrackPoint& y = two.tracks[l][s];
        ASSERT_TRUE(x.pose.p == y.pose.p && x.pose.heading == y.pose.heading &&
                    x.speeds == y.speeds)
            << "lane " << l << " sample " << s;
      }
    }
    EXPECT_EQ(two.early_ends, one.early_ends) << "noise " << noise;
    // The batch has robots that crash and robots that drive on, in several words.
    EXPECT_GE(crashed, 20) << "noise " << noise;
    EXPECT_GE(survived, 20) << "noise " << noise;
    if (!noise) {
      EXPECT_GE(one.early_ends, 5);
    }
  }
}

}  // namespace
}  // namespace codi
