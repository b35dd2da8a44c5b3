// islands_test.cc: the island model of the GA (EvolutionParams::islands): one island is the plain
// GA, each island breeds from its own stream, and at a migration each island's best replace the
// last children of the next island in the ring (mpi_test runs islands on several ranks).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host/ga/evolution.h"

namespace codi {
namespace {

EvolutionParams Islands(int islands, int migrants) {
  EvolutionParams p;
  p.worlds = {std::string(CODI_SOURCE_DIR) + "/worlds/default.world"};
  p.population = 8;
  p.elite = 2;
  p.islands = islands;
  p.migrate_every = 2;
  p.migrants = migrants;
  p.generations = 4;
  p.seed = 17;
  p.threads = 1;
  p.keep_going = true;
  return p;
}

// The genomes of the next generation (one world, one trial: one lane per genome).
std::vector<Genome> Population(Evolution& ev) {
  std::vector<Genome> lanes;
  std::vector<LaneStart> starts;
  ev.GenerationLanes(&lanes, &starts);
  return lanes;
}

// A generation consumed with made-up results: lane k's fitness fitness(k).
template <class F>
void Consume(Evolution& ev, F fitness) {
  const std::vector<Genome> lanes = Population(ev);
  std::vector<EpisodeResult> results(lanes.size());
  for (std::size_t k = 0; k < lanes.size(); ++k) results[k].fitness = fitness(k);
  ev.Consume(results);
}

TEST(Islands, IslandZeroWithoutMigrantsIsThePlainGaAndTheOthersDiffer) {
  Evolution plain(Islands(1, 0)), three(Islands(3, 0));
  plain.Start();
  three.Start();
  auto fit = [](std::size_t k) { return static_cast<double>((k * 37) % 11) / 11; };
  for (int g = 0; g < 3; ++g) {
    const std::vector<Genome> one = Population(plain), all = Population(three);
    ASSERT_EQ(all.size(), 3 * one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(all[i].genes, one[i].genes) << "generation " << g << ", genome " << i;
    }
    int same = 0;
    for (std::size_t i = 0; i < one.size(); ++i) same += all[8 + i].genes == all[16 + i].genes;
    EXPECT_LT(same, 2) << "islands 1 and 2 breed alike";
    Consume(plain, fit);
    Consume(three, [&](std::size_t k) { return fit(k % 8); });
  }
}

TEST(Islands, AMigrationCopiesEachIslandsBestIntoTheNextIslandsLastChildren) {
  Evolution ev(Islands(3, 2));
  ev.Start();
  // Generation 0: no migration (every 2); generation 1 migrates.
  Consume(ev, [](std::size_t k) { return static_cast<double>(k % 8) / 8; });
  const std::vector<Genome> before = Population(ev);
  // Island i's best are its genomes 5 and 3 (fitness 0.9 and 0.8).
  Consume(ev, [](std::size_t k) { return k % 8 == 5 ? 0.9 : k % 8 == 3 ? 0.8 : 0.1; });
  const std::vector<Genome> after = Population(ev);
  for (int island = 0; island < 3; ++island) {
    const int to = (island + 1) % 3;
    EXPECT_EQ(after[static_cast<std::size_t>(to * 8 + 7)].genes,
              before[static_cast<std::size_t>(island * 8 + 5)].genes)
        << "island " << island;
    EXPECT_EQ(after[static_cast<std::size_t>(to * 8 + 6)].genes,
              before[static_cast<std::size_t>(island * 8 + 3)].genes)
        << "island " << island;
    // The elite of each island stays its own.
    EXPECT_EQ(after[static_cast<std::size_t>(to * 8)].genes,
              before[static_cast<std::size_t>(to * 8 + 5)].genes);
  }
}

TEST(Islands, TooManyMigrantsAreRefused) {
  EvolutionParams p = Islands(2, 7);  // 8 genomes less 2 elite: 6 children
  EXPECT_THROW(CheckParams(p), std::invalid_argument);
  p.migrants = 6;
  EXPECT_NO_THROW(CheckParams(p));
  p.islands = 1;
  p.migrants = 7;
  EXPECT_NO_THROW(CheckParams(p));  // one island: no migration
}

}  // namespace
}  // namespace codi
