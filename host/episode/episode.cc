#include "host/episode/episode.h"

#include <algorithm>

namespace codi {

namespace {
// The samples a standing robot's lane state is compared over before the check backs off.
constexpr int kMaxPeriod = 64;
}  // namespace

Episode::Episode(const LaneStart& start, const robot::World& world, const EpisodeParams& params,
                 bool early_end, int lane)
    : params_(&params), robot_(start, world, params), lane_(lane), early_end_(early_end) {}

void Episode::Sense(int scaled[4]) {
  const std::array<int, 4> v = robot_.Sense();
  for (int slot = 0; slot < 4; ++slot)
    scaled[slot] = ScaleSensor(v[static_cast<std::size_t>(slot)]);
}

bool Episode::Move(CellWord left, CellWord right, const Engine& engine,
                   std::vector<TrackPoint>* track, bool* early) {
  const int speed_left = MotorSpeed(left), speed_right = MotorSpeed(right);
  if (track) track->push_back({robot_.pose(), {speed_left, speed_right}});
  if (robot_.Drive(speed_left, speed_right)) return true;
  if (early_end_ && Repeats(speed_left == 0 && speed_right == 0, engine)) {
    *early = true;
    return true;
  }
  return false;
}

bool Episode::Repeats(bool stands, const Engine& engine) {
  EpisodeResult& r = robot_.result();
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
                                ? static_cast<long>(robot_.furthest_at()) + params_->stall_samples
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
