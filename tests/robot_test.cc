// The Khepera arena: sensor response, rays at a corner, kinematics in closed form, collisions,
// lap fitness and world files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "common/random.h"
#include "robot/khepera.h"
#include "robot/svg.h"
#include "robot/world.h"

namespace codi::robot {
namespace {

constexpr double kDeg = M_PI / 180;

World Room() { return ParseWorld("codi-world 1\nsize 1000 1000\nstart 500 500 0\n", "room"); }

// The robot faces +x with sensor `index` looking at the east wall from distance d.
Pose FacingEastWall(int index, double d) {
  const SensorMount& m = kSensorMounts[static_cast<std::size_t>(index)];
  // Turn the robot so that the sensor faces +x, then place the sensor d from x = 1000.
  Pose pose;
  pose.heading = -m.facing;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const double sx = c * m.x - s * m.y, sy = s * m.x + c * m.y;
  pose.p = Vec2(1000 - d - sx, 500 - sy);
  return pose;
}

TEST(Sensors, FlatWallReadsMichelsCurve) {
  const World w = Room();
  struct Point {
    double d;
    int value;
  };
  const Point curve[] = {{2, 1023}, {10, 1023}, {20, 1023}, {25, 1023}, {28, 770}, {30, 770},
                         {32, 770}, {34, 280},  {37, 280},  {40, 280},  {42, 160}, {44, 160},
                         {46, 40},  {50, 40},   {58, 40},   {60, 0},    {80, 0},   {200, 0}};
  for (int sensor : {0, 2, 3, 5, 6}) {
    for (const Point& pt : curve) {
      EXPECT_EQ(ReadSensor(w, FacingEastWall(sensor, pt.d), sensor, nullptr), pt.value)
          << "sensor " << sensor << " at " << pt.d << " mm";
    }
  }
}

// The robot pose that puts sensor `index` at s, facing the world direction `facing`.
Pose SensorAt(int index, const Vec2& s, double facing) {
  const SensorMount& m = kSensorMounts[static_cast<std::size_t>(index)];
  Pose pose;
  pose.heading = facing - m.facing;
  const double c = std::cos(pose.heading), sn = std::sin(pose.heading);
  pose.p = s - Vec2(c * m.x - sn * m.y, sn * m.x + c * m.y);
  return pose;
}

TEST(Sensors, SlantedWallReachesOnlyTheNearSideRay) {
  // 30 mm from the east wall, the axis turned 60 degrees off square: the centre ray meets the
  // wall at 60 mm (beyond its reach), the left ray runs parallel to it, and the right ray, 30
  // degrees off square, meets it at 34.6 mm, inside its last probe (40 / cos 30): 60.
  const World w = Room();
  for (int sensor = 0; sensor < kSensorCount; ++sensor) {
    EXPECT_EQ(ReadSensor(w, SensorAt(sensor, Vec2(970, 500), 60 * kDeg), sensor, nullptr), 60);
    EXPECT_EQ(ReadSensor(w, SensorAt(sensor, Vec2(970, 500), -60 * kDeg), sensor, nullptr), 60);
  }
}

TEST(Sensors, ThreeRaysSeeAWallCorner) {
  // The end of a wall lies across one side ray only: that ray alone counts.
  // Sensor 2 at the origin of its rays, facing +x; the wall from (sx + 20, sy + 5) up to
  // (sx + 20, sy + 100) is crossed by the left ray (30 degrees left, y = x tan 30 = 11.5 at
  // x = 20) but not by the centre ray (y = 0) or the right ray (y < 0).
  const Pose base = FacingEastWall(2, 300);
  const SensorMount& m = kSensorMounts[2];
  const Vec2 sensor = base.p + Vec2(m.x, m.y);  // heading 0: the robot frame is the world's
  const double x = sensor.x() + 20, y = sensor.y();
  auto world_with = [&](double y1, double y2) {
    return ParseWorld("codi-world 1\nsize 1000 1000\nwall " + std::to_string(x) + " " +
                          std::to_string(y + y1) + " " + std::to_string(x) + " " +
                          std::to_string(y + y2) + "\nstart 100 500 0\n",
                      "corner");
  };
  // Left ray: hit at 20 / cos 30 = 23.1 mm, within the reach of its 4th probe (26 / cos 30).
  EXPECT_EQ(ReadSensor(world_with(5, 100), base, 2, nullptr), 400);
  // The mirror image: only the right ray.
  EXPECT_EQ(ReadSensor(world_with(-100, -5), base, 2, nullptr), 400);
  // Across the centre ray only (|y| < 11.5 at x = 20 but the side rays pass beyond its ends).
  EXPECT_EQ(ReadSensor(world_with(-3, 3), base, 2, nullptr), 750);
  // Across all three, farther out (36 mm): 160 on the centre ray, 60 on each side ray.
  const World wide =
      ParseWorld("codi-world 1\nsize 1000 1000\nwall " + std::to_string(sensor.x() + 36) + " 400 " +
                     std::to_string(sensor.x() + 36) + " 600\nstart 100 500 0\n",
                 "wide");
  EXPECT_EQ(ReadSensor(wide, base, 2, nullptr), 60 + 160 + 60);
}

TEST(Sensors, NoiseStaysNearTheValueAndFloorsSmallReadings) {
  const World w = Room();
  SplitMix64 rng(7);
  const Pose near = FacingEastWall(2, 30), far = FacingEastWall(2, 300);
  for (int i = 0; i < 200; ++i) {
    const int v = ReadSensor(w, near, 2, &rng);
    EXPECT_GE(v, 693);
    EXPECT_LE(v, 847);
    const int f = ReadSensor(w, far, 2, &rng);
    EXPECT_GE(f, 0);
    EXPECT_LE(f, 6);
  }
}

// Worlds with walls at many angles: the bundled ones, and a room with slanted walls and boxes.
std::vector<World> ManyWalls() {
  std::vector<World> worlds;
  for (const char* name : {"default", "octagon", "narrow", "held-out/diamond"}) {
    worlds.push_back(ReadWorldFile(std::string(CODI_SOURCE_DIR) + "/worlds/" + name + ".world"));
  }
  worlds.push_back(
      ParseWorld("codi-world 1\nsize 900 700\nwall 100 100 400 350\nwall 500 80 520 600\n"
                 "wall 600 650 880 300\nbox 150 450 60 90\nbox 700 100 30 30\nstart 300 600 0\n",
                 "slanted"));
  return worlds;
}

// A pose anywhere in or just outside the world, or, every other draw, close to a wall.
Pose RandomPose(const World& w, SplitMix64* rng) {
  Pose pose;
  pose.heading = (2 * rng->uniform() - 1) * M_PI;
  if (rng->below(2) == 0) {
    pose.p =
        Vec2(-40 + (w.width() + 80) * rng->uniform(), -40 + (w.height() + 80) * rng->uniform());
    return pose;
  }
  const Segment& s = w.segments()[rng->below(static_cast<std::uint32_t>(w.segments().size()))];
  const double a = 2 * M_PI * rng->uniform(), d = 90 * rng->uniform();
  pose.p = s.a + rng->uniform() * (s.b - s.a) + d * Vec2(std::cos(a), std::sin(a));
  return pose;
}

TEST(Sensors, EveryRayLiesWithinTheReachOfTheBodysQueries) {
  for (const SensorMount& m : kSensorMounts) {
    for (const RayResponse& r : kRays) EXPECT_LE(std::hypot(m.x, m.y) + r.reach[4], kReach);
  }
}

// ReadSensors casts every ray at once over the walls near the robot's centre; ReadSensor casts
// one sensor's over the walls near the sensor. The readings and the noise drawn are the same.
TEST(Sensors, ReadingManyAtOnceEqualsReadingEachAlone) {
  const int all[] = {0, 1, 2, 3, 4, 5, 6, 7};
  const int four[] = {0, 2, 3, 5};
  const int ten[] = {7, 0, 1, 2, 3, 4, 5, 6, 3, 2};  // more than eight: in two batches
  const int one[] = {4};
  struct Set {
    const int* indices;
    int count;
  };
  const Set sets[] = {{all, 8}, {four, 4}, {ten, 10}, {one, 1}};
  SplitMix64 rng(7);
  long seen = 0;
  for (const World& w : ManyWalls()) {
    for (int trial = 0; trial < 4000; ++trial) {
      const Pose pose = RandomPose(w, &rng);
      for (const Set& set : sets) {
        for (bool noisy : {false, true}) {
          SplitMix64 batch_noise(static_cast<std::uint64_t>(trial)), each_noise = batch_noise;
          int got[10];
          ReadSensors(w, pose, set.indices, set.count, got, noisy ? &batch_noise : nullptr);
          for (int i = 0; i < set.count; ++i) {
            const int want = ReadSensor(w, pose, set.indices[i], noisy ? &each_noise : nullptr);
            ASSERT_EQ(got[i], want) << "sensor " << set.indices[i] << " at (" << pose.p.x() << ", "
                                    << pose.p.y() << ") heading " << pose.heading;
            seen += got[i] > 0 && !noisy ? 1 : 0;
          }
          EXPECT_EQ(batch_noise.next(), each_noise.next());
        }
      }
    }
  }
  EXPECT_GT(seen, 20000);  // most draws near a wall see it
}

// CastRays against Cast3 from each ray's own origin: the same nearest hit within the bound, and
// none when Cast3 finds none that near; any number of rays (in twos, an odd last one, or one).
TEST(Rays, CastingManyAtOnceFindsCast3sHits) {
  SplitMix64 rng(11);
  long hits = 0;
  for (const World& w : ManyWalls()) {
    for (int trial = 0; trial < 3000; ++trial) {
      const Pose pose = RandomPose(w, &rng);
      const int n = 1 + static_cast<int>(rng.below(9));
      double ox[9], oy[9], ux[9], uy[9], t[9], bound[9];
      for (int k = 0; k < n; ++k) {
        // An origin within 30 mm of the centre, a ray of up to 60 mm: within kReach.
        const double a = 2 * M_PI * rng.uniform(), r = 30 * rng.uniform();
        ox[k] = pose.p.x() + r * std::cos(a);
        oy[k] = pose.p.y() + r * std::sin(a);
        const double h = 2 * M_PI * rng.uniform();
        ux[k] = std::cos(h);
        uy[k] = std::sin(h);
        bound[k] = 60 * rng.uniform();
        t[k] = bound[k] + 1;
      }
      w.CastRays(pose.p, n, ox, oy, ux, uy, t);
      for (int k = 0; k < n; ++k) {
        const Vec2 u[3] = {Vec2(ux[k], uy[k]), Vec2(ux[k], uy[k]), Vec2(ux[k], uy[k])};
        const double max_t[3] = {bound[k], bound[k], bound[k]};
        double want[3];
        w.Cast3(Vec2(ox[k], oy[k]), u, max_t, want);
        if (want[0] <= bound[k]) {
          ASSERT_EQ(t[k], want[0]) << "ray " << k << " of " << n;
          ++hits;
        } else {
          ASSERT_GT(t[k], bound[k]) << "ray " << k << " of " << n;
        }
      }
    }
  }
  EXPECT_GT(hits, 5000);
}

TEST(Kinematics, StraightRunSpinAndArcMatchClosedForm) {
  const World w = Room();
  Pose p;
  p.p = Vec2(300, 400);
  p.heading = 30 * kDeg;
  Pose straight = p;
  for (int i = 0; i < 40; ++i) ASSERT_FALSE(Move(w, &straight, 5, 5, nullptr));
  EXPECT_NEAR(straight.p.x(), 300 + 100 * std::cos(30 * kDeg), 1e-9);
  EXPECT_NEAR(straight.p.y(), 400 + 100 * std::sin(30 * kDeg), 1e-9);
  EXPECT_NEAR(straight.heading, p.heading, 1e-12);

  Pose spin = p;
  for (int i = 0; i < 10; ++i) ASSERT_FALSE(Move(w, &spin, 5, -5, nullptr));
  EXPECT_NEAR((spin.p - p.p).norm(), 0, 1e-12);
  EXPECT_NEAR(spin.heading, p.heading - 1.0, 1e-12);  // (R - L)/100 = -0.1 rad per step

  // One wheel at 5: 1.25 mm per step at the mid heading, turning -0.05 rad per step. After n
  // steps the sum of cos(a + (k + 1/2) q) is sin(n q / 2) / sin(q / 2) cos(a + n q / 2).
  Pose arc = p;
  const int n = 60;
  for (int i = 0; i < n; ++i) ASSERT_FALSE(Move(w, &arc, 5, 0, nullptr));
  const double q = -0.05, a = p.heading, k = std::sin(n * q / 2) / std::sin(q / 2);
  EXPECT_NEAR(arc.p.x(), 300 + 1.25 * k * std::cos(a + n * q / 2), 1e-9);
  EXPECT_NEAR(arc.p.y(), 400 + 1.25 * k * std::sin(a + n * q / 2), 1e-9);
  EXPECT_NEAR(arc.heading, a + n * q, 1e-12);
}

// The same bits, not just equal values (0 and -0 compare equal; their sines do not have the
// same bits).
bool SameBits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

// HeadingTrig gives std::cos and std::sin of every angle it is given, whether it is the last one
// again, one equal to it with other bits, or a new one.
TEST(Kinematics, HeadingTrigGivesTheCosineAndSineOfEveryAngle) {
  const double kInf = std::numeric_limits<double>::infinity();
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double angles[] = {0.3,  0.3,    -0.0, 0.0,   0.0,  -0.0, 1e-300, -7.5,
                           -7.5, 1234.5, M_PI, -M_PI, 2.4,  2.4,  1e17,   -1e17,
                           0.3,  kInf,   0.3,  -kInf, kNaN, kNaN, 0.3};
  HeadingTrig trig;
  for (const double a : angles) {
    double c = 0, s = 0;
    trig.Get(a, &c, &s);
    const double want_c = std::cos(a), want_s = std::sin(a);
    if (std::isnan(want_c)) {
      EXPECT_TRUE(std::isnan(c) && std::isnan(s)) << a;
    } else {
      EXPECT_TRUE(SameBits(c, want_c) && SameBits(s, want_s)) << "angle " << a;
    }
  }
}

// Sensors and moves with a HeadingTrig kept from step to step give the poses and readings they
// give without one, driving straight (the heading kept), turning, standing and crashing, with and
// without noise.
TEST(Kinematics, KeepingTheHeadingsTrigChangesNoStep) {
  const int four[] = {0, 2, 3, 5};
  const int speeds[] = {-5, 0, 5};
  SplitMix64 rng(11);
  long kept = 0;
  for (const World& w : ManyWalls()) {
    for (int run = 0; run < 40; ++run) {
      const Pose start = RandomPose(w, &rng);
      for (bool noisy : {false, true}) {
        Pose a = start, b = start;
        SplitMix64 na(static_cast<std::uint64_t>(run)), nb = na;
        HeadingTrig trig;
        int left = 5, right = 5;
        for (int step = 0; step < 300; ++step) {
          if (rng.below(4) == 0) {  // runs of the same wheel speeds, some of them straight
            left = speeds[rng.below(3)];
            right = rng.below(2) == 0 ? left : speeds[rng.below(3)];
          }
          int ra[4], rb[4];
          ReadSensors(w, a, four, 4, ra, noisy ? &na : nullptr, &trig);
          ReadSensors(w, b, four, 4, rb, noisy ? &nb : nullptr);
          for (int i = 0; i < 4; ++i) ASSERT_EQ(ra[i], rb[i]) << "step " << step;
          const double heading = a.heading;
          const bool ca = Move(w, &a, left, right, noisy ? &na : nullptr, &trig);
          const bool cb = Move(w, &b, left, right, noisy ? &nb : nullptr);
          ASSERT_EQ(ca, cb) << "step " << step;
          ASSERT_TRUE(SameBits(a.p.x(), b.p.x()) && SameBits(a.p.y(), b.p.y()) &&
                      SameBits(a.heading, b.heading))
              << "step " << step;
          kept += SameBits(heading, a.heading) ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(kept, 10000);  // many steps keep the heading, so the kept values are used
}

TEST(Kinematics, MotorNoiseIsSeededAndBounded) {
  const World w = Room();
  Pose a, b;
  a.p = b.p = Vec2(500, 500);
  SplitMix64 ra(3), rb(3);
  for (int i = 0; i < 50; ++i) {
    Move(w, &a, 5, 5, &ra);
    Move(w, &b, 5, 5, &rb);
  }
  EXPECT_EQ(a.p, b.p);
  EXPECT_GT(a.p.x(), 500 + 50 * 2.5 * 0.9);
  EXPECT_LT(a.p.x(), 500 + 50 * 2.5 * 1.1);
}

// Drives until a crash; returns the steps taken (-1 if none within max).
int StepsToCrash(const World& w, Pose* p, int left, int right, int max = 1000) {
  for (int i = 0; i < max; ++i) {
    const Pose before = *p;
    if (Move(w, p, left, right, nullptr)) {
      EXPECT_EQ(p->p, before.p);  // a crashing step leaves the robot where it was
      return i;
    }
  }
  return -1;
}

TEST(Collisions, FrontSideAndBack) {
  const World w = Room();
  Pose front;
  front.p = Vec2(900, 500);                      // 100 mm from the east wall, heading east
  EXPECT_EQ(StepsToCrash(w, &front, 5, 5), 28);  // stops at x = 970 (27.5 + 2.5 would touch)
  EXPECT_NEAR(front.p.x(), 970, 1e-9);

  Pose back;
  back.p = Vec2(100, 500);  // heading east, reversing toward the west wall
  EXPECT_EQ(StepsToCrash(w, &back, -5, -5), 28);
  EXPECT_NEAR(back.p.x(), 30, 1e-9);

  // A wall end beside the path: the left side of the body hits it, not the front.
  const World post =
      ParseWorld("codi-world 1\nsize 1000 1000\nwall 400 520 400 900\nstart 100 500 0\n", "post");
  Pose side;
  side.p = Vec2(100, 500);
  const int steps = StepsToCrash(post, &side, 5, 5);
  ASSERT_GT(steps, 0);
  // Contact when the distance to (400, 520) reaches 27.5: x = 400 - sqrt(27.5^2 - 20^2).
  EXPECT_GT(side.p.x() + 2.5, 400 - std::sqrt(27.5 * 27.5 - 400.0));
  EXPECT_LE(side.p.x(), 400 - std::sqrt(27.5 * 27.5 - 400.0));
  // Spinning in place never crashes.
  Pose spin;
  spin.p = Vec2(31, 500);
  EXPECT_EQ(StepsToCrash(w, &spin, 5, -5, 200), -1);
}

// Move looks for walls in the grid's lists of those within the body's reach: it crashes exactly
// when a step would bring some segment of the world within kBodyRadius.
TEST(Collisions, TheBodysListsHoldEveryWallItCanTouch) {
  SplitMix64 rng(5);
  long crashes = 0, moves = 0;
  for (const World& w : ManyWalls()) {
    for (int trial = 0; trial < 20000; ++trial) {
      Pose pose = RandomPose(w, &rng);
      const int left = static_cast<int>(rng.below(21)) - 10;
      const int right = static_cast<int>(rng.below(21)) - 10;
      Pose expect = pose;
      const double turn = (right - left) / 200.0, mid = pose.heading + turn;
      const Vec2 p = pose.p + (left + right) / 4.0 * Vec2(std::cos(mid), std::sin(mid));
      bool touches = false;
      for (const Segment& sg : w.segments()) touches |= SegmentDistance(p, sg) <= kBodyRadius;
      if (!touches) {
        expect.p = p;
        expect.heading = mid + turn;
      }
      ASSERT_EQ(Move(w, &pose, left, right, nullptr), touches)
          << "at (" << p.x() << ", " << p.y() << ")";
      EXPECT_EQ(pose.p, expect.p);
      EXPECT_EQ(pose.heading, expect.heading);
      crashes += touches ? 1 : 0;
      moves += touches ? 0 : 1;
    }
  }
  EXPECT_GT(crashes, 10000);
  EXPECT_GT(moves, 10000);
}

// lapped() is fitness() == 1 without the division: the quotient by 2 pi of every double near
// 2 pi rounds to 1 or more exactly when it is 2 pi or more, and along random walks round the
// centre the two agree at every step.
TEST(Fitness, LappedIsAFitnessOfOne) {
  double a = 2 * M_PI;
  for (int i = 0; i < 40; ++i) a = std::nextafter(a, 0.0);
  for (int i = 0; i < 80; ++i, a = std::nextafter(a, 10.0)) {
    EXPECT_EQ(LapFitness::Laps(a), std::clamp(a / (2 * M_PI), 0.0, 1.0) >= 1.0) << i;
  }
  SplitMix64 rng(5);
  long laps = 0;
  for (int walk = 0; walk < 50; ++walk) {
    const Vec2 centre(500, 500);
    Vec2 p(500 + 200 * rng.uniform() - 100, 800);
    LapFitness f(centre, p);
    for (int step = 0; step < 4200; ++step) {
      // Mostly clockwise round the centre, with random steps back and forth.
      const double bearing =
          std::atan2(p.y() - 500, p.x() - 500) - 0.005 * rng.uniform() + 0.002 * rng.uniform();
      const double r = 200 + 20 * rng.uniform();
      p = centre + r * Vec2(std::cos(bearing), std::sin(bearing));
      f.Update(p);
      ASSERT_EQ(f.lapped(), f.fitness() >= 1.0) << "walk " << walk << " step " << step;
    }
    laps += f.lapped() ? 1 : 0;
  }
  EXPECT_GT(laps, 10);
  EXPECT_LT(laps, 50);
}

TEST(Fitness, ClockwiseLapAcrossTheWrapAndCounterClockwiseScoresZero) {
  const Vec2 o(500, 500);
  auto at = [&](double deg) {
    return Vec2(500 + 300 * std::cos(deg * kDeg), 500 + 300 * std::sin(deg * kDeg));
  };
  // Clockwise from 170 degrees through 180 (the atan2 wrap) down to -190 = one full lap.
  LapFitness cw(o, at(170));
  for (int deg = 169; deg >= -190; --deg) cw.Update(at(deg));
  EXPECT_NEAR(cw.angle(), 2 * M_PI, 1e-9);
  EXPECT_NEAR(cw.fitness(), 1.0, 1e-9);
  cw.Update(at(-191));
  EXPECT_EQ(cw.fitness(), 1.0);  // clamped
  LapFitness half(o, at(-170));
  for (int deg = -171; deg >= -350; --deg) half.Update(at(deg));
  EXPECT_NEAR(half.fitness(), 0.5, 1e-9);
  LapFitness ccw(o, at(170));
  for (int deg = 171; deg <= 400; ++deg) ccw.Update(at(deg));
  EXPECT_LT(ccw.angle(), 0);
  EXPECT_DOUBLE_EQ(ccw.fitness(), 0.0);
}

TEST(Worlds, BundledWorldsLoadAndStartClear) {
  for (const char* name :
       {"default", "narrow", "wide", "rect", "octagon", "held-out/long", "held-out/lshape",
        "held-out/diamond", "held-out/wide-rect", "held-out/narrow-long"}) {
    const World w = ReadWorldFile(std::string(CODI_SOURCE_DIR) + "/worlds/" + name + ".world");
    EXPECT_GT(w.Clearance(w.start().p), kBodyRadius + 50) << name;
    // Clockwise round the centre: the heading's direction turns the bearing from O down.
    const Vec2 r = w.start().p - w.centre();
    const Vec2 h(std::cos(w.start().heading), std::sin(w.start().heading));
    EXPECT_LT(r.x() * h.y() - r.y() * h.x(), 0) << name;
  }
}

TEST(Worlds, MalformedFilesAreRejectedNamingTheLine) {
  struct Bad {
    const char* text;
    const char* where;
    const char* what;
  };
  const Bad cases[] = {
      {"", "w:1", "header"},
      {"codi-world 2\n", "w:1", "header"},
      {"codi-world 1\nstart 1 1 0\n", "w:2", "'size W H' before"},
      {"codi-world 1\nsize 1000\n", "w:2", "takes 2 numbers"},
      {"codi-world 1\nsize 1000 1000\nsize 1000 1000\n", "w:3", "twice"},
      {"codi-world 1\nsize 10 1000\n", "w:2", "100..20000"},
      {"codi-world 1\nsize 1000 1000\nwall 0 0 1 x\n", "w:3", "expected a number"},
      {"codi-world 1\nsize 1000 1000\nwall 0 0 1\n", "w:3", "takes 4 numbers"},
      {"codi-world 1\nsize 1000 1000\nwall 5 5 5 5\n", "w:3", "zero length"},
      {"codi-world 1\nsize 1000 1000\nwall 0 0 2000 5\n", "w:3", "leaves the world"},
      {"codi-world 1\nsize 1000 1000\nbox 10 10 -5 5\n", "w:3", "w > 0"},
      {"codi-world 1\nsize 1000 1000\nbox 900 900 200 50\n", "w:3", "leaves the world"},
      {"codi-world 1\nsize 1000 1000\ndoor 1 2\n", "w:3", "unknown keyword 'door'"},
      {"codi-world 1\nsize 1000 1000\nstart 1 2 nan\n", "w:3", "expected a number"},
      {"codi-world 1\nsize 1000 1000\n", "w:2", "missing 'start"},
      {"codi-world 1\nsize 1000 1000\nstart 500 500 0\nstart 500 500 0\n", "w:4", "twice"},
      {"codi-world 1\nsize 1000 1000\nbox 400 400 200 200\nstart 500 500 0\n", "w:4",
       "inside or against"},
      {"codi-world 1\nsize 1000 1000\nstart 20 500 0\n", "w:3", "inside or against"},
      {"codi-world 1\nsize 1000 1000\nwall 500 400 500 600\nstart 510 500 0\n", "w:4",
       "inside or against"},
      {"codi-world 1\nsize 1000 1000\nstart 2000 500 0\n", "w:3", "inside or against"},
      {"codi-world 1\nsize 1000 1000\ncentre 5000 5\nstart 500 500 0\n", "w:3", "centre"},
  };
  for (const Bad& b : cases) {
    try {
      ParseWorld(b.text, "w");
      ADD_FAILURE() << "accepted: " << b.text;
    } catch (const WorldError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(std::string(b.where) + ":", 0), 0u) << msg;
      EXPECT_NE(msg.find(b.what), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
  EXPECT_THROW(ReadWorldFile("/nonexistent/x.world"), WorldError);
}

TEST(Pictures, TrajectoryAndPlotsAreSvg) {
  const World w = ReadWorldFile(std::string(CODI_SOURCE_DIR) + "/worlds/default.world");
  std::vector<Pose> path{w.start()};
  Pose p = w.start();
  while (!Move(w, &p, 5, 5, nullptr)) path.push_back(p);
  const std::string svg = TrajectorySvg(w, path, true);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("#d62728"), std::string::npos);  // the crash mark
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const std::string plot =
      LinePlotSvg("wheels", {{"left", {0, 5, -5}}, {"right", {5, 5, 0}}}, false);
  EXPECT_NE(plot.find("left"), std::string::npos);
  EXPECT_NE(plot.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace codi::robot
