#include "platform/robot_module.h"

namespace codi::platform {

RobotModule::RobotModule(sc_core::sc_module_name name, const robot::World& world,
                         const LaneStart& start, const EpisodeParams& params)
    : sc_core::sc_module(name), params_(params), robot_(start, world, params_) {}

}  // namespace codi::platform
