// Random arenas: they parse, are closed loops a robot can drive round, repeat from their seed,
// and a hand-written wall follower laps them; the loop check rejects worlds without a loop.
#include "robot/random_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "robot/khepera.h"

namespace codi::robot {
namespace {

// Follows the wall on its right (the island, when driving clockwise): turns on the spot, away
// from the nearer side, when something is close ahead or beside; curves right when the wall is
// lost; else runs along it.
double FollowRightWall(const World& world, int max_steps, bool* crashed) {
  Pose pose = world.start();
  LapFitness fitness(world.centre(), pose.p);
  *crashed = false;
  for (int step = 0; step < max_steps && fitness.fitness() < 1.0; ++step) {
    int s[kSensorCount];
    const int all[kSensorCount] = {0, 1, 2, 3, 4, 5, 6, 7};
    ReadSensors(world, pose, all, kSensorCount, s, nullptr);
    const int on_left = s[0] + s[1] + s[2], on_right = s[3] + s[4] + s[5];
    int left = 6, right = 6;
    if (std::max(s[2], s[3]) >= 160 || s[1] >= 560 || s[4] >= 560 || s[0] >= 770 || s[5] >= 770) {
      left = on_left > on_right ? 3 : -3;
      right = -left;
    } else if (s[5] == 0 && s[4] == 0) {
      left = 7, right = 4;  // wall lost: curve right (radius 92 mm)
    } else if (s[5] >= 280) {
      left = 5, right = 6;  // a little too close
    }
    if (Move(world, &pose, left, right, nullptr)) {
      *crashed = true;
      break;
    }
    fitness.Update(pose.p);
  }
  return fitness.fitness();
}

TEST(RandomWorld, SameSeedSameWorldOtherSeedsDiffer) {
  const RandomWorldOptions o;
  EXPECT_EQ(RandomWorld(7, o).text, RandomWorld(7, o).text);
  std::set<std::string> texts;
  for (std::uint64_t seed = 0; seed < 20; ++seed) texts.insert(RandomWorld(seed, o).text);
  EXPECT_EQ(texts.size(), 20u);
}

TEST(RandomWorld, EveryShapeParsesIsALoopAndAWallFollowerLapsIt) {
  int shapes_seen[5] = {};
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RandomWorldOptions o;
    o.shape = static_cast<ArenaShape>(1 + seed % 4);
    const RandomArena arena = RandomWorld(seed, o);
    ++shapes_seen[static_cast<int>(arena.shape)];
    const World world = ParseWorld(arena.text, "random");
    EXPECT_TRUE(HasLoop(world));
    // The corridor is as wide as drawn: the centre line keeps half of it from every wall.
    const std::vector<Vec2>& line = arena.centre_line;
    for (std::size_t i = 0; i < line.size(); ++i) {
      for (double t = 0; t < 1; t += 0.05) {
        const Vec2 p = line[i] + t * (line[(i + 1) % line.size()] - line[i]);
        EXPECT_GT(world.Clearance(p), arena.width / 2 - 1) << "side " << i << " t " << t;
      }
    }
    EXPECT_GE(arena.width, o.width_lo);
    EXPECT_LE(arena.width, o.width_hi);
    EXPECT_GT(world.Clearance(world.start().p), kBodyRadius + 50);
    bool crashed = false;
    EXPECT_EQ(FollowRightWall(world, 20000, &crashed), 1.0);
    EXPECT_FALSE(crashed);
  }
  // Rectangles stay rectangles; the other shapes appear (an L or a notch can fall back to a
  // rectangle only when the arena is too small for it).
  EXPECT_EQ(shapes_seen[static_cast<int>(ArenaShape::kRect)], 10);
  EXPECT_EQ(shapes_seen[static_cast<int>(ArenaShape::kPolygon)], 10);
  EXPECT_GE(shapes_seen[static_cast<int>(ArenaShape::kLShape)], 8);
  EXPECT_GE(shapes_seen[static_cast<int>(ArenaShape::kNotch)], 8);
}

// Every seed makes an arena: an outline whose walls cannot be offset (a polygon side shorter
// than the corridor is wide) is drawn again, so no draw fails, even with the widest corridors.
// 500 seeds of each shape and width; the sanitizer builds (CODI_SANITIZED), which look for
// memory errors in the same code 15 times slower, take the first 100.
TEST(RandomWorld, EverySeedOfEveryShapeMakesAnArena) {
#ifdef CODI_SANITIZED
  constexpr std::uint64_t kSeeds = 100;
#else
  constexpr std::uint64_t kSeeds = 500;
#endif
  for (int shape = 1; shape <= 4; ++shape) {
    for (double width_lo : {180.0, 300.0}) {
      RandomWorldOptions o;
      o.shape = static_cast<ArenaShape>(shape);
      o.width_lo = width_lo;
      for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
        SCOPED_TRACE(std::string(ArenaShapeName(o.shape)) + " seed " + std::to_string(seed));
        RandomArena arena;
        ASSERT_NO_THROW(arena = RandomWorld(seed, o));
        EXPECT_EQ(arena.shape, o.shape);
        const World world = ParseWorld(arena.text, "random");
        if (seed % 50 == 0) {
          EXPECT_TRUE(HasLoop(world));
        }
      }
    }
  }
}

TEST(RandomWorld, WidthAndSizeRangesAreKept) {
  RandomWorldOptions o;
  o.width_lo = o.width_hi = 200;
  o.size_lo = 900;
  o.size_hi = 1000;
  o.shape = ArenaShape::kRect;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const RandomArena arena = RandomWorld(seed, o);
    EXPECT_DOUBLE_EQ(arena.width, 200);
    const World world = ParseWorld(arena.text, "random");
    // A turned rectangle's box is at least its longer side and at most its diagonal.
    EXPECT_GE(std::max(world.width(), world.height()), 900);
    EXPECT_LE(std::max(world.width(), world.height()), 1000 * std::sqrt(2.0) + 41);
  }
}

TEST(RandomWorld, BadOptionsAreRejected) {
  RandomWorldOptions o;
  o.width_lo = 300;
  o.width_hi = 200;
  EXPECT_THROW(RandomWorld(1, o), std::invalid_argument);
  o = RandomWorldOptions();
  o.size_lo = 500;  // under 2.5 x 300
  EXPECT_THROW(RandomWorld(1, o), std::invalid_argument);
  o = RandomWorldOptions();
  o.width_lo = 10;
  EXPECT_THROW(CheckRandomWorldOptions(o), std::invalid_argument);
}

TEST(HasLoop, BundledAndHeldOutWorldsHaveOneAndAWorldWithoutAnIslandOrWithAWallAcrossHasNot) {
  const std::string dir = CODI_SOURCE_DIR;
  for (const auto& folder : {dir + "/worlds", dir + "/worlds/held-out"}) {
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      if (entry.path().extension() != ".world") continue;
      SCOPED_TRACE(entry.path().string());
      EXPECT_TRUE(HasLoop(ReadWorldFile(entry.path().string())));
    }
  }
  // A ring round a box: a loop.
  const std::string head = "codi-world 1\nsize 1000 1000\nbox 250 250 500 500\n";
  EXPECT_TRUE(HasLoop(ParseWorld(head + "start 500 125 180\ncentre 500 500\n", "ring")));
  // A wall across the corridor: no way round.
  EXPECT_FALSE(HasLoop(
      ParseWorld(head + "wall 0 500 250 500\nstart 500 125 180\ncentre 500 500\n", "blocked")));
  // A dead end: the start sealed in a pocket.
  EXPECT_FALSE(HasLoop(ParseWorld(
      head + "wall 400 0 400 250\nwall 600 0 600 250\nstart 500 125 180\ncentre 500 500\n",
      "pocket")));
  // The centre outside the loop (in the corridor's outer side): the loop does not wind round it.
  EXPECT_FALSE(
      HasLoop(ParseWorld("codi-world 1\nsize 1000 1000\nbox 100 100 200 200\nbox 400 0 600 1000\n"
                         "start 350 500 90\ncentre 700 500\n",
                         "outside")));
}

}  // namespace
}  // namespace codi::robot
