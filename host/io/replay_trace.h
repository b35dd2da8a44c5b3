// replay_trace.h: what codi replay keeps of an episode, in memory bounded whatever its length:
// every sample goes to steps.csv as it happens, and the pictures keep every k-th sample, k
// doubling whenever kMaxPoints would be passed.
#ifndef CODI_HOST_REPLAY_TRACE_H_
#define CODI_HOST_REPLAY_TRACE_H_

#include <array>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "host/io/controller_io.h"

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

// Running sums for a Pearson correlation of two signals.
struct Correlation {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  void Add(double x, double y);
  // r in -1..1; 0 when either signal is constant.
  double r() const;
};

// A wall approach: a run of samples in which some input sensor reads close (scaled value
// <= 10, region level 1: only the face-centre neuron is injected).
struct Approach {
  long first = 0, last = 0;    // samples
  int slots = 0;               // bit k: sensor kInputSensors[k] read close in the approach
  double out_sum[2] = {0, 0};  // summed counters of the left and right output neurons
  long forward = 0, back = 0, left_turn = 0, right_turn = 0, other = 0;  // wheel patterns
  double turn = 0;  // heading change over the approach, radians, counter-clockwise positive
};

// Writes steps.csv to a stream as the samples come (an OutputFile's, which the replay commits
// only when everything succeeded, so a replay that fails leaves no partial steps.csv). Keeps, in
// bounded memory, what the pictures and the report need: the path (decimated), the samples of the
// window [first, last] (decimated past Decimated::kMaxPoints), the poses of the snapshot samples,
// each neuron's correlation with the inputs and wheels over the window, and the wall
// approaches that start in the window (at most kMaxApproaches).
class ReplayTrace : public EpisodeObserver {
 public:
  static constexpr std::size_t kMaxApproaches = 1000;
  ReplayTrace(std::FILE* csv, long first, long last, std::vector<long> snapshots);

  void Grown(const std::vector<int>& neurons) override;
  void Sample(const SampleRecord& record) override;
  void Ended(const robot::Pose& pose) override;

  const std::vector<int>& neurons() const { return neurons_; }
  // The path through the poses kept, and the last pose.
  std::vector<robot::Pose> Path() const;
  // The window's samples, and the sample number of each kept one.
  const Decimated<SampleRecord>& samples() const { return samples_; }
  long first() const { return first_; }
  long count() const { return written_; }  // samples in the episode
  // The poses of the snapshot samples that the episode reached, in the order asked.
  const std::vector<std::pair<long, robot::Pose>>& snapshots() const { return shots_; }
  // corr[k][j]: neuron k's counter against the scaled input j (kInputSensors order), j < 4,
  // and the left (4) and right (5) wheel speeds.
  const std::vector<std::array<Correlation, 6>>& correlations() const { return corr_; }
  const std::vector<Approach>& approaches() const { return approaches_; }

 private:
  std::FILE* file_;
  std::vector<int> neurons_;
  long first_, last_sample_;
  std::vector<long> want_shots_;
  std::vector<std::pair<long, robot::Pose>> shots_;
  Decimated<robot::Pose> path_points_;
  Decimated<SampleRecord> samples_;
  std::vector<std::array<Correlation, 6>> corr_;
  std::vector<Approach> approaches_;
  bool in_approach_ = false;
  double last_heading_ = 0;
  robot::Pose last_;
  long written_ = 0;
};

}  // namespace codi

#endif  // CODI_HOST_REPLAY_TRACE_H_
