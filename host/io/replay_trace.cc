#include "host/io/replay_trace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/printf.h"

namespace codi {

void Correlation::Add(double x, double y) {
  n += 1;
  sx += x;
  sy += y;
  sxx += x * x;
  syy += y * y;
  sxy += x * y;
}

double Correlation::r() const {
  const double vx = n * sxx - sx * sx, vy = n * syy - sy * sy;
  if (!(vx > 1e-9 && vy > 1e-9)) return 0;
  return std::clamp((n * sxy - sx * sy) / std::sqrt(vx * vy), -1.0, 1.0);
}

ReplayTrace::ReplayTrace(std::FILE* csv, long first, long last, std::vector<long> snapshots)
    : file_(csv), first_(first), last_sample_(last), want_shots_(std::move(snapshots)) {}

void ReplayTrace::Grown(const std::vector<int>& neurons) {
  neurons_ = neurons;
  corr_.assign(neurons_.size(), {});
  std::string head = "sample,x,y,heading_deg,in0,in2,in3,in5";
  for (int cell : neurons_) head += ",acc" + std::to_string(cell);
  head += ",out_left,out_right,speed_left,speed_right\n";
  std::fputs(head.c_str(), file_);
}

void ReplayTrace::Sample(const SampleRecord& r) {
  std::string row = Printf("%ld,%.3f,%.3f,%.3f", written_++, r.pose.p.x(), r.pose.p.y(),
                           robot::HeadingDegrees(r.pose.heading));
  for (int v : r.scaled) row += "," + std::to_string(v);
  for (int v : r.acc) row += "," + std::to_string(v);
  row += Printf(",%d,%d,%d,%d\n", r.outputs[0], r.outputs[1], r.speeds[0], r.speeds[1]);
  std::fputs(row.c_str(), file_);
  const long i = written_ - 1;
  path_points_.Add(r.pose);
  for (long want : want_shots_) {
    if (want == i) shots_.push_back({i, r.pose});
  }
  if (in_approach_) {  // the heading change of the sample before
    approaches_.back().turn += std::remainder(r.pose.heading - last_heading_, 2 * M_PI);
  }
  last_heading_ = r.pose.heading;
  if (i < first_ || i > last_sample_) {
    in_approach_ = false;
    return;
  }
  samples_.Add(r);
  for (std::size_t k = 0; k < corr_.size(); ++k) {
    for (int j = 0; j < 4; ++j)
      corr_[k][static_cast<std::size_t>(j)].Add(r.acc[k], r.scaled[static_cast<std::size_t>(j)]);
    corr_[k][4].Add(r.acc[k], r.speeds[0]);
    corr_[k][5].Add(r.acc[k], r.speeds[1]);
  }
  int close = 0;
  for (int j = 0; j < 4; ++j)
    close |= (RegionLevel(r.scaled[static_cast<std::size_t>(j)]) == 1) << j;
  if (!close) {
    in_approach_ = false;
    return;
  }
  if (!in_approach_) {
    if (approaches_.size() == kMaxApproaches) return;
    approaches_.push_back({});
    approaches_.back().first = i;
    in_approach_ = true;
  }
  Approach& a = approaches_.back();
  a.last = i;
  a.slots |= close;
  a.out_sum[0] += r.outputs[0];
  a.out_sum[1] += r.outputs[1];
  const int l = r.speeds[0], rr = r.speeds[1];
  if (l > 0 && rr > 0) {
    ++a.forward;
  } else if (l < 0 && rr < 0) {
    ++a.back;
  } else if (l < rr) {
    ++a.left_turn;
  } else if (l > rr) {
    ++a.right_turn;
  } else {
    ++a.other;
  }
}

void ReplayTrace::Ended(const robot::Pose& pose) {
  if (in_approach_)
    approaches_.back().turn += std::remainder(pose.heading - last_heading_, 2 * M_PI);
  in_approach_ = false;
  last_ = pose;
}

std::vector<robot::Pose> ReplayTrace::Path() const {
  std::vector<robot::Pose> path = path_points_.kept();
  path.push_back(last_);
  return path;
}

}  // namespace codi
