#include "sim/engine.h"

#include <stdexcept>

#include "sim/packed_engine.h"
#include "sim/reference_engine.h"
#include "sim/verilator_engine.h"

namespace codi {

void CheckLane(int lane, int lanes) {
  if (lane < 0 || lane >= lanes) {
    throw std::out_of_range("lane " + std::to_string(lane) + " is outside the batch (0.." +
                            std::to_string(lanes - 1) + ")");
  }
}

void CheckCell(int index, int cells) {
  if (index < 0 || index >= cells) {
    throw std::out_of_range("cell " + std::to_string(index) + " is outside the grid");
  }
}

void CheckLaneCount(std::size_t count, int lanes, const char* what) {
  if (count != static_cast<std::size_t>(lanes)) {
    throw std::invalid_argument(std::to_string(count) + " " + what + " for " +
                                std::to_string(lanes) + " lanes");
  }
}

void CheckLaneMasks(const CellLanes& inject, int lanes) {
  const std::size_t words = static_cast<std::size_t>((lanes + 63) / 64);
  if (inject.masks.size() != inject.cells.size() * words) {
    throw std::invalid_argument("inject masks: expected " + std::to_string(words) +
                                " words per cell");
  }
}

void Engine::LoadLanes(const std::vector<Genome>& genomes) {
  CheckLaneCount(genomes.size(), lanes(), "genomes");
  Load(genomes[0]);
}

void Engine::SignalLanes(const LaneInject& inject, int steps) {
  CheckLaneCount(inject.size(), lanes(), "inject lists");
  for (int i = 0; i < steps; ++i) Signal(inject[0]);
}

void Engine::SignalMasked(const CellLanes& inject, int steps) {
  CheckLaneMasks(inject, lanes());
  const std::size_t words = static_cast<std::size_t>((lanes() + 63) / 64);
  LaneInject lists(static_cast<std::size_t>(lanes()));
  for (std::size_t k = 0; k < inject.cells.size(); ++k) {
    for (int l = 0; l < lanes(); ++l) {
      const std::uint64_t w = inject.masks[k * words + static_cast<std::size_t>(l / 64)];
      if ((w >> (l % 64)) & 1) lists[static_cast<std::size_t>(l)].push_back(inject.cells[k]);
    }
  }
  SignalLanes(lists, steps);
}

void Engine::CellInLanes(int index, std::vector<CellWord>* out) const {
  out->resize(static_cast<std::size_t>(lanes()));
  for (int l = 0; l < lanes(); ++l) (*out)[static_cast<std::size_t>(l)] = LaneCell(l, index);
}

void Engine::SignalSteps(int n) {
  const std::vector<int> none;
  for (int i = 0; i < n; ++i) Signal(none);
}

CellWord Engine::LaneCell(int lane, int index) const {
  CheckLane(lane, lanes());
  return Cell(index);
}

std::vector<CellWord> Engine::Dump(int lane) const {
  const int n = params().size.cells();
  std::vector<CellWord> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = LaneCell(lane, i);
  return out;
}

void Engine::StartTrace(const std::string& /*path*/) {
  throw std::invalid_argument("the " + name() +
                              " engine cannot write waveforms (use --engine verilator)");
}

void CheckParams(const MachineParams& p) {
  if (!SizeIsValid(p.size)) {
    throw std::invalid_argument("size " + p.size.str() +
                                " is out of range (each of X Y Z must be 1..64)");
  }
  if (p.threshold < 0 || p.threshold > 6) {
    throw std::invalid_argument("threshold " + std::to_string(p.threshold) +
                                " is out of range (0..6)");
  }
}

void CheckOptions(const EngineOptions& o) {
  if (o.lanes < 1 || o.lanes > kMaxLanes) {
    throw std::invalid_argument("lanes " + std::to_string(o.lanes) + " is out of range (1.." +
                                std::to_string(kMaxLanes) + ")");
  }
  if (o.threads < 1 || o.threads > kMaxThreads) {
    throw std::invalid_argument("threads " + std::to_string(o.threads) + " is out of range (1.." +
                                std::to_string(kMaxThreads) + ")");
  }
}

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

std::unique_ptr<Engine> MakeSingle(const std::string& name, const MachineParams& params) {
  if (name == "reference") return std::make_unique<ReferenceEngine>(params);
  return MakeVerilatorEngine(params);
}

}  // namespace

std::vector<std::string> EngineNames() { return {"reference", "verilator", "packed"}; }

std::unique_ptr<Engine> MakeEngine(const std::string& name, const MachineParams& params,
                                   const EngineOptions& options) {
  CheckParams(params);
  CheckOptions(options);
  if (name == "packed") return MakePackedEngine(params, options);
  if (name != "reference" && name != "verilator") {
    throw std::invalid_argument("unknown engine '" + name +
                                "' (expected reference, verilator or packed)");
  }
  if (options.lanes == 1) return MakeSingle(name, params);
  std::vector<std::unique_ptr<Engine>> lanes;
  for (int l = 0; l < options.lanes; ++l) lanes.push_back(MakeSingle(name, params));
  return std::make_unique<LaneLoopEngine>(std::move(lanes));
}

}  // namespace codi
