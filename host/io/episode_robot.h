// episode_robot.h: the robot of one episode of spec section 8: its pose in its world, its noise
// stream, its lap fitness and the ends an episode has (a crash, a lap, the sample limit, a
// stall). The host's episodes (host/episode/) and the SystemC platform's robot both drive one.
#ifndef CODI_HOST_IO_EPISODE_ROBOT_H_
#define CODI_HOST_IO_EPISODE_ROBOT_H_

#include <array>

#include "common/random.h"
#include "host/io/controller_io.h"
#include "robot/khepera.h"
#include "robot/world.h"

namespace codi {

class EpisodeRobot {
 public:
  // The robot at start.pose in start.world, or else in world.
  EpisodeRobot(const LaneStart& start, const robot::World& world, const EpisodeParams& params);

  // The readings 0..1023 of the sensors kInputSensors, in that order.
  std::array<int, 4> Sense();
  // One sample's move with these wheel speeds: true when the episode ends there (result().end
  // says how). result().fitness is the lap fitness so far.
  bool Drive(int left, int right);

  const robot::Pose& pose() const { return pose_; }
  EpisodeResult& result() { return result_; }
  const EpisodeResult& result() const { return result_; }
  // The sample that reached the furthest point round the loop so far.
  int furthest_at() const { return stall_.furthest_at(); }

 private:
  const EpisodeParams* params_;
  const robot::World* world_;
  robot::Pose pose_;
  // The heading's cosine and sine, kept from the sensors to the move and on while it drives
  // straight.
  robot::HeadingTrig trig_;
  robot::LapFitness fitness_;
  SplitMix64 noise_;
  EpisodeResult result_;
  StallWatch stall_;
};

}  // namespace codi

#endif  // CODI_HOST_IO_EPISODE_ROBOT_H_
