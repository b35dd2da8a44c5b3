#include "host/replay_trace.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/files.h"
#include "common/printf.h"

namespace codi {

ReplayTrace::ReplayTrace(std::string csv_path)
    : path_(std::move(csv_path)), tmp_(TempPathFor(path_)) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
}

ReplayTrace::~ReplayTrace() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_.c_str());
  }
}

void ReplayTrace::Grown(const std::vector<int>& neurons) {
  neurons_ = neurons;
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
  samples_.Add(r);
}

void ReplayTrace::Ended(const robot::Pose& pose) { last_ = pose; }

void ReplayTrace::Finish() {
  const bool ok = std::ferror(file_) == 0 && std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot write");
  }
}

std::vector<robot::Pose> ReplayTrace::Path() const {
  std::vector<robot::Pose> path;
  for (const SampleRecord& r : samples_.kept()) path.push_back(r.pose);
  path.push_back(last_);
  return path;
}

}  // namespace codi
