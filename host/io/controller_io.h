// controller_io.h: the robot controller's input and output of spec section 8. The 5x5x5 module
// takes Khepera sensors 0, 2, 3 and 5 on its four side faces and drives the wheels from the
// neurons at the centres of its top (left wheel) and bottom (right wheel) faces; an episode
// drives one robot from one machine until it crashes, laps, stalls or reaches its sample
// limit. The host's episodes (host/episode/) and the SystemC platform (platform/) both use it.
#ifndef CODI_HOST_IO_CONTROLLER_IO_H_
#define CODI_HOST_IO_CONTROLLER_IO_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "format/cell.h"
#include "format/genome.h"
#include "robot/khepera.h"

namespace codi {

inline constexpr Size kControllerSize{5, 5, 5};
// The Khepera sensors the controller reads, and the face each feeds: 0 -> x = 0,
// 5 -> x = X-1, 2 -> y = 0, 3 -> y = Y-1.
inline constexpr std::array<int, 4> kInputSensors = {0, 2, 3, 5};

// 32 - (v >> 5): 1 (near) .. 32 (far) for a reading v in 0..1023.
int ScaleSensor(int v);
// The input region level of a scaled value: <= 10 -> 1, 11..21 -> 2, >= 22 -> 3.
int RegionLevel(int scaled);
// The cells of the input face of kInputSensors[slot] injected at a level: 1 the face centre,
// 2 the centre and its four in-face neighbours, 3 the 3x3 block round the centre.
std::vector<int> RegionCells(int slot, int level);
// The face centre cells: inputs (in kInputSensors order) and the two outputs.
int InputCentre(int slot);
int LeftOutput();
int RightOutput();
// The genome with the six face centres forced to neuron seeds on the face's normal axis.
Genome ForceIoNeurons(const Genome& genome);
// Wheel speed from an output neuron's counter: +5 if > 0, -5 if < 0, 0 if 0.
int MotorSpeed(CellWord output);

// kStall: EpisodeParams::stall_samples samples without a new furthest point round the loop.
enum class EpisodeEnd { kCrash, kLap, kSampleLimit, kStall };
const char* EpisodeEndName(EpisodeEnd end);

// How a scaled sensor value s (1 near .. 32 far) becomes inject bits on its input face:
// kRange, the seed paper's "dividing input range" (spec section 8: the region of level
// RegionLevel(s)); kBinary, its original model: the face-centre neuron alone, injected only
// when s exceeds the binary threshold.
enum class InputCoding { kRange, kBinary };

struct EpisodeParams {
  int settle = 4;           // signaling steps per sensor sample
  int max_samples = 30000;  // samples (robot steps) before the episode ends
  bool noise = false;       // sensor and motor noise
  InputCoding coding = InputCoding::kRange;
  int binary_threshold = 16;  // kBinary: inject when s > this
  // When > 0: an episode also ends (EpisodeEnd::kStall, with the fitness it has) once its
  // robot has gone this many samples without getting further clockwise round the loop than
  // ever before (LapFitness::angle). It keeps a robot that circles in place or dithers from
  // holding a batch until max_samples; a robot that still gains any angle runs on.
  int stall_samples = 0;
};

// The stall end's bookkeeping for one episode: the furthest angle round the loop so far and
// the sample that reached it.
class StallWatch {
 public:
  // After sample `samples`, with the robot at `angle` round the loop: whether the episode ends
  // there, stall_samples samples after its furthest point (never for stall_samples 0).
  bool Stalls(int stall_samples, double angle, int samples) {
    if (stall_samples <= 0) return false;
    if (angle > furthest_) {
      furthest_ = angle;
      furthest_at_ = samples;
      return false;
    }
    return samples - furthest_at_ >= stall_samples;
  }
  int furthest_at() const { return furthest_at_; }

 private:
  double furthest_ = 0;
  int furthest_at_ = 0;
};

struct LaneStart {
  robot::Pose pose;
  std::uint64_t noise_seed = 0;
  // The lane's world; null: the world RunEpisodes is given. Lanes of one batch may drive in
  // different worlds.
  const robot::World* world = nullptr;
};

struct EpisodeResult {
  double fitness = 0;
  EpisodeEnd end = EpisodeEnd::kSampleLimit;
  int samples = 0;
};

// What lane 0 did at one sample.
struct SampleRecord {
  robot::Pose pose;              // before the sample's move
  std::array<int, 4> scaled{};   // scaled inputs, kInputSensors order
  std::vector<int> acc;          // counter of every neuron, after the settle steps
  std::array<int, 2> outputs{};  // counters of the left and right output neurons
  std::array<int, 2> speeds{};   // wheel speeds left, right
};

// Watches lane 0 of an episode as it runs.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  // After growth: the neuron cells, in index order (the order of SampleRecord::acc).
  virtual void Grown(const std::vector<int>& neurons) = 0;
  virtual void Sample(const SampleRecord& record) = 0;
  // The episode of lane 0 ended with the robot at pose.
  virtual void Ended(const robot::Pose& pose) = 0;
};

// An observer that keeps every sample (memory grows with the episode).
struct EpisodeTrace : EpisodeObserver {
  std::vector<int> neurons;                 // neuron cells after growth (index order)
  std::vector<robot::Pose> poses;           // before each sample's move; then the last pose
  std::vector<std::array<int, 4>> scaled;   // scaled inputs, kInputSensors order
  std::vector<std::vector<int>> acc;        // counter of every neuron, after the settle steps
  std::vector<std::array<int, 2>> outputs;  // counters of the left and right output neurons
  std::vector<std::array<int, 2>> speeds;   // wheel speeds left, right

  void Grown(const std::vector<int>& cells) override;
  void Sample(const SampleRecord& record) override;
  void Ended(const robot::Pose& pose) override;
};

// A lane's robot at one sample: its pose before the move and the wheel speeds chosen.
struct TrackPoint {
  robot::Pose pose;
  std::array<int, 2> speeds{};
};

// The kInputCells cells of the input faces (3 x 3 each) in ascending order (the order the
// engines sort their inject lists in), and each region's indices into them: region[slot][level]
// (levels 1..3).
inline constexpr std::size_t kInputCells = 4 * 9;
struct InputCells {
  std::vector<int> cells;
  std::vector<int> region[4][4];
};
const InputCells& Inputs();

}  // namespace codi

#endif  // CODI_HOST_IO_CONTROLLER_IO_H_
