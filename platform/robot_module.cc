#include "platform/robot_module.h"

namespace codi::platform {

RobotModule::RobotModule(sc_core::sc_module_name name, const robot::World& world,
                         const LaneStart& start, const EpisodeParams& params)
    : sc_core::sc_module(name),
      world_(world),
      params_(params),
      pose_(start.pose),
      fitness_(world.centre(), start.pose.p),
      noise_(start.noise_seed) {}

std::array<int, 4> RobotModule::Sense() {
  std::array<int, 4> v{};
  robot::ReadSensors(world_, pose_, kInputSensors.data(), 4, v.data(),
                     params_.noise ? &noise_ : nullptr);
  return v;
}

bool RobotModule::Drive(int left, int right) {
  ++result_.samples;
  const bool crashed = robot::Move(world_, &pose_, left, right, params_.noise ? &noise_ : nullptr);
  bool done = false;
  if (crashed) {
    result_.end = EpisodeEnd::kCrash;
    done = true;
  } else {
    fitness_.Update(pose_.p);
    if (fitness_.fitness() >= 1.0) {
      result_.end = EpisodeEnd::kLap;
      done = true;
    }
  }
  result_.fitness = fitness_.fitness();
  if (!done && result_.samples >= params_.max_samples) {
    result_.end = EpisodeEnd::kSampleLimit;
    done = true;
  }
  if (!done && stall_.Stalls(params_.stall_samples, fitness_.angle(), result_.samples)) {
    result_.end = EpisodeEnd::kStall;
    done = true;
  }
  return done;
}

}  // namespace codi::platform
