#include "host/io/episode_robot.h"

namespace codi {

EpisodeRobot::EpisodeRobot(const LaneStart& start, const robot::World& world,
                           const EpisodeParams& params)
    : params_(&params),
      world_(start.world ? start.world : &world),
      pose_(start.pose),
      fitness_(world_->centre(), start.pose.p),
      noise_(start.noise_seed) {}

std::array<int, 4> EpisodeRobot::Sense() {
  std::array<int, 4> v{};
  robot::ReadSensors(*world_, pose_, kInputSensors.data(), 4, v.data(),
                     params_->noise ? &noise_ : nullptr, &trig_);
  return v;
}

bool EpisodeRobot::Drive(int left, int right) {
  EpisodeResult& r = result_;
  ++r.samples;
  const bool crashed =
      robot::Move(*world_, &pose_, left, right, params_->noise ? &noise_ : nullptr, &trig_);
  bool done = false;
  if (crashed) {
    r.end = EpisodeEnd::kCrash;
    done = true;
  } else {
    fitness_.Update(pose_.p);
    if (fitness_.lapped()) {
      r.end = EpisodeEnd::kLap;
      done = true;
    }
  }
  if (!done && r.samples >= params_->max_samples) {
    r.end = EpisodeEnd::kSampleLimit;
    done = true;
  }
  if (!done && stall_.Stalls(params_->stall_samples, fitness_.angle(), r.samples)) {
    r.end = EpisodeEnd::kStall;
    done = true;
  }
  r.fitness = fitness_.fitness();  // it changes only with the angle
  return done;
}

}  // namespace codi
