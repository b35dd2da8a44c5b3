// The robot controller (spec 8): the I/O mapping, a hand-built genome whose behaviour is known,
// episodes that agree on every engine and the exact early end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "format/random_genome.h"
#include "format/text_format.h"
#include "host/episode/episodes.h"
#include "host/ga/evolution.h"
#include "host/ga/sweep.h"
#include "robot/random_world.h"
#include "sim/engine_factory.h"
#include "sim/single_machine_engine.h"

namespace codi {
namespace {

const Size k5 = kControllerSize;
const std::string kWorldFile = std::string(CODI_SOURCE_DIR) + "/worlds/default.world";
const std::string kOctagon = std::string(CODI_SOURCE_DIR) + "/worlds/octagon.world";

TEST(IoMapping, ScalingAndLevels) {
  EXPECT_EQ(ScaleSensor(0), 32);
  EXPECT_EQ(ScaleSensor(31), 32);
  EXPECT_EQ(ScaleSensor(32), 31);
  EXPECT_EQ(ScaleSensor(1023), 1);
  EXPECT_EQ(ScaleSensor(770), 8);
  EXPECT_EQ(RegionLevel(1), 1);
  EXPECT_EQ(RegionLevel(10), 1);
  EXPECT_EQ(RegionLevel(11), 2);
  EXPECT_EQ(RegionLevel(21), 2);
  EXPECT_EQ(RegionLevel(22), 3);
  EXPECT_EQ(RegionLevel(32), 3);
}

TEST(IoMapping, RegionsLieOnTheirFacesRoundTheCentre) {
  // Slots follow kInputSensors = {0, 2, 3, 5}: faces x = 0, y = 0, y = 4, x = 4.
  const int centre[4][3] = {{0, 2, 2}, {2, 0, 2}, {2, 4, 2}, {4, 2, 2}};
  for (int slot = 0; slot < 4; ++slot) {
    const int cx = centre[slot][0], cy = centre[slot][1], cz = centre[slot][2];
    EXPECT_EQ(InputCentre(slot), k5.index(cx, cy, cz));
    EXPECT_EQ(RegionCells(slot, 1), std::vector<int>{k5.index(cx, cy, cz)});
    for (int level = 2; level <= 3; ++level) {
      const std::vector<int> cells = RegionCells(slot, level);
      EXPECT_EQ(cells.size(), level == 2 ? 5u : 9u);
      for (int i : cells) {
        const int x = i % 5, y = i / 5 % 5, z = i / 25;
        const int dx = std::abs(x - cx), dy = std::abs(y - cy), dz = std::abs(z - cz);
        // on the face, within the 3x3 block, and for level 2 not on a diagonal
        EXPECT_EQ(slot == 0 || slot == 3 ? dx : dy, 0) << i;
        EXPECT_LE(std::max({dx, dy, dz}), 1) << i;
        if (level == 2) {
          EXPECT_LE(dx + dy + dz, 1) << i;
        }
      }
      EXPECT_EQ(std::set<int>(cells.begin(), cells.end()).size(), cells.size());
    }
  }
  EXPECT_EQ(LeftOutput(), k5.index(2, 2, 4));
  EXPECT_EQ(RightOutput(), k5.index(2, 2, 0));
}

TEST(IoMapping, FaceCentresAreForcedToNeuronsOnTheNormalAxis) {
  Genome g;
  g.size = k5;
  g.genes.assign(125, 0x2a);  // mask bits only, no seeds
  const Genome f = ForceIoNeurons(g);
  struct Expect {
    int x, y, z, k;
  };
  const Expect faces[] = {{0, 2, 2, 1}, {4, 2, 2, 1}, {2, 0, 2, 2},
                          {2, 4, 2, 2}, {2, 2, 0, 3}, {2, 2, 4, 3}};
  int changed = 0;
  for (const Expect& e : faces) {
    EXPECT_EQ(f.genes[static_cast<std::size_t>(k5.index(e.x, e.y, e.z))], (e.k << 6) | 0x2a);
  }
  for (std::size_t i = 0; i < 125; ++i) changed += f.genes[i] != g.genes[i];
  EXPECT_EQ(changed, 6);
  g.size = Size{4, 5, 5};
  EXPECT_THROW(ForceIoNeurons(g), std::invalid_argument);
}

TEST(IoMapping, MotorSpeedFollowsTheCounterSign) {
  EXPECT_EQ(MotorSpeed(PackCell(kNeuron, 4, 0, 3)), 5);
  EXPECT_EQ(MotorSpeed(PackCell(kNeuron, 4, 1, 0)), 0);
  EXPECT_EQ(MotorSpeed(PackCell(kNeuron, 4, 0, -1)), -5);
  EXPECT_EQ(MotorSpeed(PackCell(kNeuron, 4, 0, -8)), -5);
}

// An engine that records what the host injects and answers with fixed output counters.
class ScriptedEngine : public SingleMachineEngine {
 public:
  ScriptedEngine(int left_acc, int right_acc) : left_(left_acc), right_(right_acc) {
    params_.size = k5;
  }
  const MachineParams& params() const override { return params_; }
  std::string name() const override { return "scripted"; }
  void Load(const Genome&) override {}
  bool Grow() override { return false; }
  void Signal(const std::vector<int>&) override {}
  void SetClamp(const std::vector<int>&) override {}
  void SignalMasked(const CellLanes& inject, int steps) override {
    std::vector<int> cells;
    for (std::size_t k = 0; k < inject.cells.size(); ++k) {
      if (inject.masks[k] & 1) cells.push_back(inject.cells[k]);
    }
    std::sort(cells.begin(), cells.end());
    injected.push_back(cells);
    settle.push_back(steps);
  }
  CellWord Cell(int index) const override {
    if (index == LeftOutput()) return PackCell(kNeuron, 4, 0, left_);
    if (index == RightOutput()) return PackCell(kNeuron, 4, 0, right_);
    return 0;
  }
  std::vector<std::vector<int>> injected;
  std::vector<int> settle;

 private:
  MachineParams params_;
  int left_, right_;
};

std::vector<int> Sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Episode, SensorValuesChooseTheInjectedRegionsAndOutputsDriveTheWheels) {
  // A room with one wall 30 mm in front of sensor 0 (left 90): it reads 770 -> scaled 8 ->
  // level 1; the other three see nothing -> scaled 32 -> level 3.
  const robot::World w = robot::ParseWorld(
      "codi-world 1\nsize 1000 1000\nwall 100 551 900 551\nstart 500 500 0\n", "w");
  // Sensor 0 sits at (9.5, 23) facing +y: the wall at y = 551 is 551 - 523 = 28 mm away.
  ScriptedEngine e(1, -1);  // left +5, right -5: a clockwise spin in place
  EpisodeParams p;
  p.settle = 3;
  p.max_samples = 4;
  Genome g;
  g.size = k5;
  g.genes.assign(125, 0);
  const auto r = RunEpisodes(e, {g}, w, {{w.start(), 0}}, p, nullptr);
  ASSERT_EQ(e.injected.size(), 4u);
  std::vector<int> expect = RegionCells(0, 1);
  for (int slot = 1; slot < 4; ++slot) {
    for (int c : RegionCells(slot, 3)) expect.push_back(c);
  }
  EXPECT_EQ(e.injected[0], Sorted(expect));
  EXPECT_EQ(e.settle[0], 3);
  EXPECT_EQ(r[0].end, EpisodeEnd::kSampleLimit);
  EXPECT_EQ(r[0].samples, 4);
  // The spin turns the robot clockwise in place; after 4 samples the left sensor no longer
  // faces the wall squarely but still sees it at a slant.
  EXPECT_NE(e.injected[3], e.injected[0]);
}

// A hand-built genome: the left input neuron (0,2,2) grows an axon along +x into (1,2,2),
// which passes it up (+z) to (1,2,3); the top output neuron (2,2,4) grows a dendrite into
// (1,2,4), which takes the axon's signal and passes it to the neuron's -x face, excitatory.
// Sensor 0's face centre is injected on every step, so the left output counts up and fires in
// turn; nothing reaches the right output.
Genome Wired() {
  Genome g;
  g.size = k5;
  g.genes.assign(125, 0);
  g.genes[static_cast<std::size_t>(k5.index(1, 2, 2))] = 1 << 4;  // AXON: pass growth to +z
  g.genes[static_cast<std::size_t>(k5.index(2, 2, 4))] = 1 << 1;  // the -x input excites
  return g;
}

TEST(Episode, HandBuiltGenomeTurnsClockwiseOnEveryEngine) {
  const robot::World w = robot::ReadWorldFile(kWorldFile);
  EpisodeParams p;
  p.settle = 4;
  p.max_samples = 300;
  MachineParams m;
  m.size = k5;
  std::vector<EpisodeTrace> traces;
  std::vector<EpisodeResult> results;
  for (const char* name : {"reference", "packed", "verilator"}) {
    auto e = MakeEngine(name, m);
    EpisodeTrace t;
    results.push_back(RunEpisodes(*e, {Wired()}, w, {{w.start(), 0}}, p, &t)[0]);
    traces.push_back(t);
    // Grown as designed.
    EXPECT_EQ(CellTypeOf(e->Cell(k5.index(1, 2, 2))), kAxon) << name;
    EXPECT_EQ(CellTypeOf(e->Cell(k5.index(1, 2, 3))), kAxon) << name;
    EXPECT_EQ(CellTypeOf(e->Cell(k5.index(1, 2, 4))), kDendrite) << name;
  }
  const EpisodeTrace& t = traces[0];
  ASSERT_FALSE(t.speeds.empty());
  int left_on = 0;
  for (const auto& s : t.speeds) {
    EXPECT_EQ(s[1], 0);
    EXPECT_TRUE(s[0] == 0 || s[0] == 5);
    left_on += s[0] == 5;
  }
  EXPECT_GT(left_on, 0);
  // Left wheel only: the heading falls (clockwise).
  EXPECT_LT(t.poses.back().heading, t.poses.front().heading);
  for (std::size_t i = 1; i < traces.size(); ++i) {
    EXPECT_EQ(results[i].fitness, results[0].fitness);
    EXPECT_EQ(results[i].samples, results[0].samples);
    EXPECT_EQ(traces[i].speeds, traces[0].speeds);
    EXPECT_EQ(traces[i].acc, traces[0].acc);
  }
}

// The exact early end (controller.h) gives every lane the result it gets when run to the end:
// random genomes, some of whose robots stand still for good, some for a while, on the packed
// engine (150 lanes) and the reference engine (50 of them, shorter episodes).
TEST(Episode, ExactEarlyEndGivesTheResultsOfTheFullRun) {
  const robot::World w = robot::ReadWorldFile(kWorldFile);
  MachineParams m;
  m.size = k5;
  for (const char* name : {"packed", "reference"}) {
    const bool packed = std::string(name) == "packed";
    EpisodeParams p;
    p.max_samples = packed ? 2000 : 500;
    const int first = packed ? 0 : 100, lanes = packed ? 150 : 50;
    std::vector<Genome> genomes;
    std::vector<LaneStart> starts;
    for (int l = first; l < first + lanes; ++l) {
      genomes.push_back(RandomGenome(k5, 7000 + static_cast<std::uint64_t>(l), 0.02 + 0.002 * l));
      starts.push_back({w.start(), 0});
    }
    EngineOptions o;
    o.lanes = lanes;
    auto e = MakeEngine(name, m, o);
    // Without and with the stall end (an early-ended lane may stall before the sample limit;
    // on the packed engine, the faster one: the end is the host's, the same for every engine).
    for (int stall : packed ? std::vector<int>{0, 700} : std::vector<int>{0}) {
      p.stall_samples = stall;
      EpisodeExtras full;
      full.early_end = false;
      const std::vector<EpisodeResult> want = RunEpisodes(*e, genomes, w, starts, p, full);
      int early = 0;
      EpisodeExtras fast;
      fast.early_ends = &early;
      const std::vector<EpisodeResult> got = RunEpisodes(*e, genomes, w, starts, p, fast);
      int limit = 0, stalled = 0;
      for (int l = 0; l < lanes; ++l) {
        const EpisodeResult& a = want[static_cast<std::size_t>(l)];
        const EpisodeResult& b = got[static_cast<std::size_t>(l)];
        EXPECT_EQ(b.fitness, a.fitness) << name << " lane " << l;
        EXPECT_EQ(b.end, a.end) << name << " lane " << l;
        EXPECT_EQ(b.samples, a.samples) << name << " lane " << l;
        limit += a.end == EpisodeEnd::kSampleLimit || a.end == EpisodeEnd::kStall;
        stalled += a.end == EpisodeEnd::kStall;
      }
      EXPECT_GE(early, 5) << name;  // the early end was taken
      EXPECT_LE(early, limit) << name;
      EXPECT_EQ(stalled > 0, stall > 0) << name;
    }
    p.stall_samples = 0;
    int early = 0;
    EpisodeExtras fast;
    fast.early_ends = &early;
    // Noise on: no early end.
    early = 0;
    EpisodeParams noisy = p;
    noisy.noise = true;
    noisy.max_samples = 100;
    RunEpisodes(*e, genomes, w, starts, noisy, fast);
    EXPECT_EQ(early, 0) << name;
  }
}

}  // namespace
}  // namespace codi
