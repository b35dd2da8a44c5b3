// khepera.h: a 2-D kinematic Khepera I (khepera.md): its 8 IR proximity sensors, two wheels,
// collisions with walls, and the clockwise-lap fitness of spec section 8.
#ifndef CODI_ROBOT_KHEPERA_H_
#define CODI_ROBOT_KHEPERA_H_

#include <array>
#include <cmath>
#include <cstdint>

#include "common/random.h"
#include "robot/body.h"
#include "robot/world.h"

namespace codi::robot {

inline constexpr int kSensorCount = 8;
inline constexpr int kMaxMotor = 10;

// A sensor's place on the body: position (mm, robot frame: x forward, y left) and facing
// (radians from the heading), indexed as the Khepera protocol numbers them: 0 left 90,
// 1 left 45, 2 front left, 3 front right, 4 right 45, 5 right 90, 6 back right, 7 back left.
struct SensorMount {
  double x, y, facing;
};
extern const std::array<SensorMount, kSensorCount> kSensorMounts;

// The response of one ray: the ray's value when its nearest wall hit is at distance t is
// value[k] for the first k with t <= reach[k], and 0 when t > reach[4].
struct RayResponse {
  double angle;  // from the sensor's facing, radians
  double reach[5];
  int value[5];
};
// The three rays of every sensor: left, centre, right.
extern const std::array<RayResponse, 3> kRays;

// Reads sensor `index` (0..1023; 0 nothing seen, 1023 touching) at pose. With noise (not
// null): +-10 % on the value, and readings under 7 become a uniform 0..6.
int ReadSensor(const World& world, const Pose& pose, int index, SplitMix64* noise);
// The cosine and sine of the last angle it was given, so that a robot whose heading stays the
// same from one step to the next (driving straight or standing) does not compute them again.
// Exact: Get gives std::cos and std::sin of its angle bit for bit, since an angle counts as the
// last one only with the same bits (so 0 and -0, whose sines differ, are two angles). It starts
// with those of +0: 1 and +0.
class HeadingTrig {
 public:
  void Get(double angle, double* c, double* s);

 private:
  std::uint64_t bits_ = 0;  // +0's
  double c_ = 1, s_ = 0;
};

// out[i] = the reading of sensor indices[i], i < count, drawing noise in that order. trig (if
// not null) keeps the heading's cosine and sine for the next call or Move.
void ReadSensors(const World& world, const Pose& pose, const int* indices, int count, int* out,
                 SplitMix64* noise, HeadingTrig* trig = nullptr);

// One simulation step with motor values left, right in -10..10: forward travel (L+R)/4 mm
// and rotation (R-L)/100 rad, half the rotation before the translation and half after. With
// noise (not null): the travel is scaled by U[0.9, 1.1) and the rotation by U[0.95, 1.05).
// A step that would make the body touch a wall leaves the pose unchanged and returns true
// (crashed). trig as for ReadSensors (the heading halfway through the step's rotation).
bool Move(const World& world, Pose* pose, int left, int right, SplitMix64* noise,
          HeadingTrig* trig = nullptr);

// A heading in degrees, 0 <= d < 360 (counter-clockwise from +x).
double HeadingDegrees(double radians);

// The clockwise angle S -> N around O, accumulated step by step (spec 8).
class LapFitness {
 public:
  LapFitness(const Vec2& centre, const Vec2& start);
  // The robot moved to p.
  void Update(const Vec2& p);
  double angle() const { return angle_; }  // radians, clockwise positive
  double fitness() const;                  // clamp(angle / 2 pi, 0, 1)
  // fitness() == 1, without the division.
  bool lapped() const { return Laps(angle_); }
  // Whether a clockwise angle is a lap: angle / 2 pi rounds to 1 or more exactly when angle
  // >= 2 pi (below it the quotient is at least 2^-50 / 2 pi under 1, 2^-50 being the spacing of
  // doubles at 2 pi, which is more than 2^-54, half their spacing just below 1).
  static bool Laps(double angle) { return angle >= 2 * M_PI; }

 private:
  Vec2 centre_;
  double last_;  // bearing of the last position from O
  double angle_ = 0;
};

}  // namespace codi::robot

#endif  // CODI_ROBOT_KHEPERA_H_
