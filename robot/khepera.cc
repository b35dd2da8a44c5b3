#include "robot/khepera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace codi::robot {

namespace {
constexpr double kDeg = M_PI / 180;
// The side rays, 30 degrees off the axis. A side ray's reach is the along-axis distance of
// Michel's side probes (4, 8, 16, 26, 40 mm) over cos 30, so that a wall square to the sensor
// reads his curve.
constexpr double kSide = 30 * kDeg;
const double kCosSide = std::cos(kSide);
}  // namespace

const std::array<SensorMount, kSensorCount> kSensorMounts = {{
    {9.5, 23.0, 90 * kDeg},
    {18.0, 17.5, 45 * kDeg},
    {24.5, 5.5, 0},
    {24.5, -5.5, 0},
    {18.0, -17.5, -45 * kDeg},
    {9.5, -23.0, -90 * kDeg},
    {-23.0, -9.5, 180 * kDeg},
    {-23.0, 9.5, 180 * kDeg},
}};

const std::array<RayResponse, 3> kRays = {{
    {kSide,
     {4 / kCosSide, 8 / kCosSide, 16 / kCosSide, 26 / kCosSide, 40 / kCosSide},
     {1023, 800, 600, 400, 60}},
    {0, {12, 20, 32, 44, 58}, {900, 750, 650, 160, 40}},
    {-kSide,
     {4 / kCosSide, 8 / kCosSide, 16 / kCosSide, 26 / kCosSide, 40 / kCosSide},
     {1023, 800, 600, 400, 60}},
}};

namespace {

// Unit vectors of every sensor's rays in the robot frame.
struct RayDirs {
  Vec2 dir[kSensorCount][3];
  RayDirs() {
    for (int i = 0; i < kSensorCount; ++i) {
      for (int r = 0; r < 3; ++r) {
        const double a = kSensorMounts[static_cast<std::size_t>(i)].facing +
                         kRays[static_cast<std::size_t>(r)].angle;
        dir[i][r] = Vec2(std::cos(a), std::sin(a));
      }
    }
  }
};
const RayDirs& Dirs() {
  static const RayDirs dirs;
  return dirs;
}

// A sensor's reading from the sum of its rays' values, with noise when not null.
int Noisy(int sum, SplitMix64* noise) {
  if (noise == nullptr) return std::min(sum, 1023);
  if (sum < 7) return static_cast<int>(noise->below(7));
  if (sum > 1022) return 1023;
  return std::min(1023, static_cast<int>(sum * (0.9 + 0.2 * noise->uniform())));
}

// The sum of a sensor's three ray values, from their nearest hits t[0..3).
int Sum(const double* t) {
  int sum = 0;
  for (int k = 0; k < 3; ++k) {
    const RayResponse& r = kRays[static_cast<std::size_t>(k)];
    for (int j = 0; j < 5; ++j) {
      if (t[k] <= r.reach[j]) {
        sum += r.value[j];
        break;
      }
    }
  }
  return sum;
}

// One sensor's reading, its rays cast over the walls near the sensor.
int Read(const World& world, const Pose& pose, double c, double s, int index, SplitMix64* noise) {
  const RayDirs& dirs = Dirs();
  const SensorMount& m = kSensorMounts[static_cast<std::size_t>(index)];
  const Vec2 at = pose.p + Vec2(c * m.x - s * m.y, s * m.x + c * m.y);
  Vec2 u[3];
  double reach[3], t[3];
  for (int k = 0; k < 3; ++k) {
    const Vec2& d = dirs.dir[index][k];
    u[k] = Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    reach[k] = kRays[static_cast<std::size_t>(k)].reach[4];
  }
  world.Cast3(at, u, reach, t);
  return Noisy(Sum(t), noise);
}

// Sensors indices[0..count) (count <= kSensorCount) read at once: every ray of every one of
// them cast together over the walls near the robot's centre (World::CastRays), which hold every
// wall a ray meets within its reach, as the walls near each sensor (Read) do. The arithmetic
// per ray is Read's, so the readings are the same; the noise is drawn in index order.
void ReadBatch(const World& world, const Pose& pose, double c, double s, const int* indices,
               int count, int* out, SplitMix64* noise) {
  constexpr int kMaxRays = 3 * kSensorCount;
  alignas(64) double ox[kMaxRays], oy[kMaxRays], ux[kMaxRays], uy[kMaxRays], t[kMaxRays];
  const RayDirs& dirs = Dirs();
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const int index = indices[i];
    const SensorMount& m = kSensorMounts[static_cast<std::size_t>(index)];
    const Vec2 at = pose.p + Vec2(c * m.x - s * m.y, s * m.x + c * m.y);
    for (int k = 0; k < 3; ++k, ++n) {
      const Vec2& d = dirs.dir[index][k];
      ox[n] = at.x();
      oy[n] = at.y();
      ux[n] = c * d.x() - s * d.y();
      uy[n] = s * d.x() + c * d.y();
      t[n] = kRays[static_cast<std::size_t>(k)].reach[4] + 1;
    }
  }
  world.CastRays(pose.p, n, ox, oy, ux, uy, t);
  for (int i = 0; i < count; ++i) out[i] = Noisy(Sum(t + 3 * i), noise);
}

}  // namespace

int ReadSensor(const World& world, const Pose& pose, int index, SplitMix64* noise) {
  return Read(world, pose, std::cos(pose.heading), std::sin(pose.heading), index, noise);
}

void HeadingTrig::Get(double angle, double* c, double* s) {
  std::uint64_t bits;
  std::memcpy(&bits, &angle, sizeof bits);
  if (bits != bits_) {
    bits_ = bits;
    sincos(angle, &s_, &c_);  // glibc's, as GCC calls for std::cos and std::sin of one angle
  }
  *c = c_;
  *s = s_;
}

void ReadSensors(const World& world, const Pose& pose, const int* indices, int count, int* out,
                 SplitMix64* noise, HeadingTrig* trig) {
  HeadingTrig fresh;
  double c, s;
  (trig != nullptr ? *trig : fresh).Get(pose.heading, &c, &s);
  for (int i0 = 0; i0 < count; i0 += kSensorCount) {
    ReadBatch(world, pose, c, s, indices + i0, std::min(kSensorCount, count - i0), out + i0, noise);
  }
}

// kBodyRadius squared, exactly (27.5^2 = 756.25 needs 12 bits of mantissa).
constexpr double kBodyRadiusSquared = kBodyRadius * kBodyRadius;
static_assert(kBodyRadiusSquared == 756.25);

bool Move(const World& world, Pose* pose, int left, int right, SplitMix64* noise,
          HeadingTrig* trig) {
  double travel = (left + right) / 4.0;
  double turn = (right - left) / 200.0;  // half the step's rotation
  if (noise != nullptr) {
    travel *= 0.9 + 0.2 * noise->uniform();
    turn *= 0.95 + 0.1 * noise->uniform();
  }
  const double mid = pose->heading + turn;
  HeadingTrig fresh;
  double c, s;
  (trig != nullptr ? *trig : fresh).Get(mid, &c, &s);
  const Vec2 p = pose->p + travel * Vec2(c, s);
  for (int i : world.NearBody(p)) {
    if (SegmentDistanceSquared(p, world.segments()[static_cast<std::size_t>(i)]) <=
        kBodyRadiusSquared) {
      return true;
    }
  }
  pose->p = p;
  pose->heading = mid + turn;
  return false;
}

double HeadingDegrees(double radians) {
  double d = std::fmod(radians * 180 / M_PI, 360.0);
  if (d < 0) d += 360;
  return d;
}

LapFitness::LapFitness(const Vec2& centre, const Vec2& start)
    : centre_(centre), last_(std::atan2(start.y() - centre.y(), start.x() - centre.x())) {}

void LapFitness::Update(const Vec2& p) {
  const double now = std::atan2(p.y() - centre_.y(), p.x() - centre_.x());
  double d = last_ - now;  // clockwise is a falling bearing
  if (d > M_PI) d -= 2 * M_PI;
  if (d <= -M_PI) d += 2 * M_PI;
  angle_ += d;
  last_ = now;
}

double LapFitness::fitness() const { return std::clamp(angle_ / (2 * M_PI), 0.0, 1.0); }

}  // namespace codi::robot
