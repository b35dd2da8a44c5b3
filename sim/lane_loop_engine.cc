#include "sim/lane_loop_engine.h"

#include <stdexcept>
#include <string>

#include "sim/engine_checks.h"

namespace codi {
namespace {

// A batch served by one single-machine engine per lane, stepped in turn.
class LaneLoopEngine : public Engine {
 public:
  explicit LaneLoopEngine(std::vector<std::unique_ptr<Engine>> lanes) : lanes_(std::move(lanes)) {}

  const MachineParams& params() const override { return lanes_[0]->params(); }
  std::string name() const override { return lanes_[0]->name(); }
  int lanes() const override { return static_cast<int>(lanes_.size()); }

  void Load(const Genome& genome) override {
    for (auto& e : lanes_) e->Load(genome);
  }
  void LoadLanes(const std::vector<Genome>& genomes) override {
    CheckLaneCount(genomes.size(), lanes(), "genomes");
    for (std::size_t l = 0; l < lanes_.size(); ++l) lanes_[l]->Load(genomes[l]);
  }
  bool Grow() override {
    bool changed = false;
    for (auto& e : lanes_) changed = e->Grow() || changed;
    return changed;
  }
  void Signal(const std::vector<int>& inject) override {
    for (auto& e : lanes_) e->Signal(inject);
  }
  void SignalLanes(const LaneInject& inject, int steps) override {
    CheckLaneCount(inject.size(), lanes(), "inject lists");
    for (std::size_t l = 0; l < lanes_.size(); ++l) {
      for (int i = 0; i < steps; ++i) lanes_[l]->Signal(inject[l]);
    }
  }
  void SetClamp(const std::vector<int>& cells) override {
    for (auto& e : lanes_) e->SetClamp(cells);
  }
  void SetClampLanes(const LaneInject& clamp) override {
    CheckLaneCount(clamp.size(), lanes(), "clamp lists");
    for (std::size_t l = 0; l < lanes_.size(); ++l) lanes_[l]->SetClamp(clamp[l]);
  }
  void SignalSteps(int n) override {
    for (auto& e : lanes_) e->SignalSteps(n);
  }
  CellWord Cell(int index) const override { return lanes_[0]->Cell(index); }
  CellWord LaneCell(int lane, int index) const override {
    CheckLane(lane, lanes());
    return lanes_[static_cast<std::size_t>(lane)]->Cell(index);
  }
  void StartTrace(const std::string& path) override {
    if (lanes_.size() != 1) {
      throw std::invalid_argument("waveforms are written for one lane only");
    }
    lanes_[0]->StartTrace(path);
  }

 private:
  std::vector<std::unique_ptr<Engine>> lanes_;
};

}  // namespace

std::unique_ptr<Engine> MakeLaneLoopEngine(std::vector<std::unique_ptr<Engine>> lanes) {
  if (lanes.empty()) throw std::invalid_argument("a batch needs at least one lane");
  for (const auto& e : lanes) {
    if (e->lanes() != 1) throw std::invalid_argument("a lane loop takes engines of one lane");
  }
  return std::make_unique<LaneLoopEngine>(std::move(lanes));
}

}  // namespace codi
