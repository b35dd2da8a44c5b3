// replay_trace.h: what codi replay keeps of an episode, in memory bounded whatever its length:
// every sample goes to steps.csv as it happens, and the pictures keep every k-th sample, k
// doubling whenever kMaxPoints would be passed.
#ifndef CODI_HOST_REPLAY_TRACE_H_
#define CODI_HOST_REPLAY_TRACE_H_

#include <cstdio>
#include <string>
#include <vector>

#include "host/controller.h"

namespace codi {

// Every k-th of a sequence of values, k a power of two, at most kMaxPoints of them.
template <class T>
class Decimated {
 public:
  static constexpr std::size_t kMaxPoints = 4096;
  void Add(const T& v) {
    if (count_++ % stride_ != 0) return;
    kept_.push_back(v);
    if (kept_.size() > kMaxPoints) {
      for (std::size_t i = 0; 2 * i < kept_.size(); ++i) kept_[i] = kept_[2 * i];
      kept_.resize((kept_.size() + 1) / 2);
      stride_ *= 2;
    }
  }
  const std::vector<T>& kept() const { return kept_; }  // values 0, k, 2k, ...
  long stride() const { return stride_; }               // k
  long count() const { return count_; }                 // values added

 private:
  std::vector<T> kept_;
  long stride_ = 1, count_ = 0;
};

// Writes steps.csv to a temporary file beside path as the samples come, and renames it to
// path in Finish(); a replay that fails leaves no partial steps.csv.
class ReplayTrace : public EpisodeObserver {
 public:
  explicit ReplayTrace(std::string csv_path);
  ~ReplayTrace() override;
  ReplayTrace(const ReplayTrace&) = delete;
  ReplayTrace& operator=(const ReplayTrace&) = delete;

  void Grown(const std::vector<int>& neurons) override;
  void Sample(const SampleRecord& record) override;
  void Ended(const robot::Pose& pose) override;
  void Finish();

  const std::vector<int>& neurons() const { return neurons_; }
  // The path through the poses kept, and the last pose.
  std::vector<robot::Pose> Path() const;
  const Decimated<SampleRecord>& samples() const { return samples_; }

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  std::vector<int> neurons_;
  Decimated<SampleRecord> samples_;
  robot::Pose last_;
  long written_ = 0;
};

}  // namespace codi

#endif  // CODI_HOST_REPLAY_TRACE_H_
