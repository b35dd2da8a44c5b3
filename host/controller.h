// controller.h: the robot controller of spec section 8. The 5x5x5 module takes Khepera sensors
// 0, 2, 3 and 5 on its four side faces and drives the wheels from the neurons at the centres of
// its top (left wheel) and bottom (right wheel) faces. The host runs episodes of many lanes at
// once through the engine interface only, so they run unchanged, and give the same results, on
// every engine.
#ifndef CODI_HOST_CONTROLLER_H_
#define CODI_HOST_CONTROLLER_H_

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "robot/khepera.h"
#include "sim/engine.h"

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

// What an episode batch may do besides running: watch lane 0, clamp neurons (lesions), and
// record every lane's track.
struct EpisodeExtras {
  EpisodeObserver* observer = nullptr;  // watches lane 0
  const LaneInject* clamp = nullptr;    // clamp bits per lane (spec 7), set after growth
  std::vector<std::vector<TrackPoint>>* tracks = nullptr;  // per lane, one point per sample
  // Called now and then during the batch, from the threads that run it (one call at a time),
  // with the number of episodes ended so far: a long batch's progress.
  std::function<void(long ended)> progress = nullptr;
  // The exact early end (RunEpisodes): off, every episode runs sample by sample to its end.
  bool early_end = true;
  int* early_ends = nullptr;  // when not null, counts the episodes that ended early
};

// Loads genomes[i] (with the I/O neurons forced) into the engine's lanes, grows them to
// completion and runs one episode per genome from starts[i] in its world (starts[i].world, or
// world); results, tracks and clamp lists are per genome. With as many genomes as lanes,
// genome i drives lane i; with fewer, the genomes are spread evenly over the engine's lane
// groups, in order (genome 0 in lane 0), and the other lanes idle. Lanes whose episode has
// ended get no more input and are ignored. observer, when not null, watches genome 0.
//
// The exact early end: without noise, a lane is a deterministic system of its machine state
// and its robot's pose. When a lane's robot stands still (both wheels 0, so its pose, sensor
// readings and inject bits stay the same) and its whole machine state after a sample equals
// the state k <= 8 samples earlier, with the wheels 0 in between, the lane repeats those k
// samples for ever: its robot never moves, crashes or gains fitness again, so its result is
// known (the sample limit, the fitness it has) and the lane ends there. The check compares
// whole states (Dump), not hashes, at backed-off samples of a still robot; it is off with
// noise, an observer or tracks (whose records must run to the end), or extras.early_end off.
std::vector<EpisodeResult> RunEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                       const robot::World& world,
                                       const std::vector<LaneStart>& starts,
                                       const EpisodeParams& params, EpisodeObserver* observer);
std::vector<EpisodeResult> RunEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                       const robot::World& world,
                                       const std::vector<LaneStart>& starts,
                                       const EpisodeParams& params, const EpisodeExtras& extras);

// An engine for options.lanes episodes at once (RunEpisodes): when it steps its lanes in
// groups (Engine::GroupLanes), one with as many full groups as make every thread's share
// equal; RunEpisodes spreads the episodes evenly over them and leaves the other lanes idle.
// Threads run groups side by side without waiting for each other, so even shares keep both
// busy until the slowest episode: 100 episodes in 64-lane groups take two groups of 50, not
// one of 64 and one of 36.
std::unique_ptr<Engine> MakeEpisodeEngine(const std::string& name, const MachineParams& params,
                                          const EngineOptions& options);

}  // namespace codi

#endif  // CODI_HOST_CONTROLLER_H_
