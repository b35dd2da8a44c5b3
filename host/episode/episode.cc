#include "host/episode/episode.h"

#include <algorithm>

namespace codi {

namespace {
// The samples a standing robot's lane state is compared over before the check backs off.
constexpr int kMaxPeriod = 64;
}  // namespace

Episode::Episode(const LaneStart& start, const robot::World& world, const EpisodeParams& params,
                 bool early_end, int lane)
    : params_(&params),
      world_(start.world ? start.world : &world),
      lane_(lane),
      early_end_(early_end),
      pose_(start.pose),
      fitness_(world_->centre(), start.pose.p),
      noise_(start.noise_seed) {}

void Episode::Sense(int scaled[4]) {
  int v[4];
  robot::ReadSensors(*world_, pose_, kInputSensors.data(), 4, v, params_->noise ? &noise_ : nullptr,
                     &trig_);
  for (int slot = 0; slot < 4; ++slot) scaled[slot] = ScaleSensor(v[slot]);
}

bool Episode::Move(CellWord left, CellWord right, const Engine& engine,
                   std::vector<TrackPoint>* track, bool* early) {
  EpisodeResult& r = result_;
  ++r.samples;
  const int speed_left = MotorSpeed(left), speed_right = MotorSpeed(right);
  if (track) track->push_back({pose_, {speed_left, speed_right}});
  const bool crashed = robot::Move(*world_, &pose_, speed_left, speed_right,
                                   params_->noise ? &noise_ : nullptr, &trig_);
  bool done = false;
  if (crashed) {
    r.end = EpisodeEnd::kCrash;
    done = true;
  } else {
    fitness_.Update(pose_.p);
  }
  if (!crashed && fitness_.lapped()) {
    r.end = EpisodeEnd::kLap;
    done = true;
  }
  if (!done && r.samples >= params_->max_samples) {
    r.end = EpisodeEnd::kSampleLimit;
    done = true;
  }
  if (!done && stall_.Stalls(params_->stall_samples, fitness_.angle(), r.samples)) {
    r.end = EpisodeEnd::kStall;
    done = true;
  }
  if (!done && early_end_ && Repeats(speed_left == 0 && speed_right == 0, engine)) {
    done = true;
    *early = true;
  }
  if (done) r.fitness = fitness_.fitness();  // it changes only with the angle
  return done;
}

bool Episode::Repeats(bool stands, const Engine& engine) {
  EpisodeResult& r = result_;
  still_ = stands ? still_ + 1 : 0;
  if (!stands) {
    if (!kept_.empty()) {  // moved before a cycle showed: look again later
      kept_.clear();
      check_at_ = 2 * r.samples;
    }
  } else if (!kept_.empty()) {
    if (engine.Dump(lane_) == kept_) {
      // It never gets further round the loop again: it ends at the sample limit, or stalls
      // first.
      const long stall_at = params_->stall_samples > 0
                                ? static_cast<long>(stall_.furthest_at()) + params_->stall_samples
                                : static_cast<long>(params_->max_samples);
      r.samples = static_cast<int>(std::min<long>(stall_at, params_->max_samples));
      r.end = stall_at < params_->max_samples ? EpisodeEnd::kStall : EpisodeEnd::kSampleLimit;
      return true;
    }
    if (--compare_left_ == 0) {  // no short cycle yet: look again later
      kept_.clear();
      check_at_ = 2 * r.samples;
    }
  } else if (still_ >= 2 && r.samples >= check_at_) {
    kept_ = engine.Dump(lane_);
    compare_left_ = kMaxPeriod;
  }
  return false;
}

}  // namespace codi
