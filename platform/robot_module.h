// robot_module.h: the simulated Khepera of robot/ as a SystemC module. The host reads its
// four input IR sensors and sets its wheels through RobotIf; the module keeps the pose, the
// noise stream and the lap fitness, and says when the episode is over (spec section 8), as
// codi replay's episode does, draw for draw.
#ifndef CODI_PLATFORM_ROBOT_MODULE_H_
#define CODI_PLATFORM_ROBOT_MODULE_H_

#include <array>
#include <systemc>

#include "host/io/controller_io.h"
#include "host/io/episode_robot.h"
#include "robot/khepera.h"
#include "robot/world.h"

namespace codi::platform {

class RobotIf : public virtual sc_core::sc_interface {
 public:
  // The readings 0..1023 of the sensors kInputSensors, in that order.
  virtual std::array<int, 4> Sense() = 0;
  // One sample's move with these wheel speeds; true when the episode is over.
  virtual bool Drive(int left, int right) = 0;
  virtual robot::Pose pose() const = 0;
};

class RobotModule : public sc_core::sc_module, public RobotIf {
 public:
  RobotModule(sc_core::sc_module_name name, const robot::World& world, const LaneStart& start,
              const EpisodeParams& params);

  std::array<int, 4> Sense() override { return robot_.Sense(); }
  bool Drive(int left, int right) override { return robot_.Drive(left, right); }
  robot::Pose pose() const override { return robot_.pose(); }

  const EpisodeResult& result() const { return robot_.result(); }

 private:
  const EpisodeParams params_;
  EpisodeRobot robot_;
};

}  // namespace codi::platform

#endif  // CODI_PLATFORM_ROBOT_MODULE_H_
