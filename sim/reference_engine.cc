#include "sim/reference_engine.h"

#include <stdexcept>

#include "sim/engine_checks.h"
#include "sim/reference_rule.h"

namespace codi {

ReferenceEngine::ReferenceEngine(const MachineParams& params) : params_(params) {
  CheckParams(params_);
  const int n = params_.size.cells();
  cells_.resize(static_cast<std::size_t>(n));
  clamped_.assign(cells_.size(), false);
  neighbours_.resize(cells_.size() * kDirections);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < kDirections; ++d) {
      neighbours_[static_cast<std::size_t>(i * kDirections + d)] = NeighbourOf(params_.size, i, d);
    }
  }
}

int ReferenceEngine::Neighbour(int i, int d) const {
  return neighbours_[static_cast<std::size_t>(i * kDirections + d)];
}

// Section 4: neurons from seeds, everything else BLANK; signals and counters cleared.
void ReferenceEngine::Load(const Genome& genome) {
  if (genome.size != params_.size) {
    throw std::invalid_argument("genome size " + genome.size.str() +
                                " does not match the machine size " + params_.size.str());
  }
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const std::uint8_t gene = genome.genes[i];
    CellState& c = cells_[i];
    const int k = GeneSeed(gene);
    c.type = k != 0 ? kNeuron : kBlank;
    c.gate = k != 0 ? 2 * (k - 1) : 0;
    c.sig = 0;
    c.acc = 0;
    c.mask = GeneMask(gene);
  }
  clamped_.assign(cells_.size(), false);
}

void ReferenceEngine::SetClamp(const std::vector<int>& cells) {
  std::vector<bool> clamped(cells_.size(), false);
  for (int i : cells) {
    CheckCell(i, static_cast<int>(cells_.size()));
    clamped[static_cast<std::size_t>(i)] = true;
  }
  clamped_ = std::move(clamped);
}

// Section 5: a BLANK cell takes the single axon signal it receives, else the single dendrite
// signal; collisions of one kind annihilate. Nothing else changes.
bool ReferenceEngine::Grow() {
  next_ = cells_;
  std::vector<CellState>& next = next_;
  bool changed = false;
  for (int i = 0; i < static_cast<int>(cells_.size()); ++i) {
    if (cells_[static_cast<std::size_t>(i)].type != kBlank) continue;
    int axon_count = 0, axon_dir = 0, dend_count = 0, dend_dir = 0;
    for (int d = 0; d < kDirections; ++d) {
      const int n = Neighbour(i, d);
      if (n < 0) continue;
      const CellState& nc = cells_[static_cast<std::size_t>(n)];
      const int e = Opp(d);  // where this cell lies, seen from n
      if (rule::SendsAxonGrowth(nc, e)) {
        ++axon_count;
        axon_dir = d;
      }
      if (rule::SendsDendriteGrowth(nc, e)) {
        ++dend_count;
        dend_dir = d;
      }
    }
    CellState& c = next[static_cast<std::size_t>(i)];
    if (axon_count == 1) {
      c.type = kAxon;
      c.gate = axon_dir;
      changed = true;
    } else if (axon_count == 0 && dend_count == 1) {
      c.type = kDendrite;
      c.gate = dend_dir;
      changed = true;
    }
  }
  cells_.swap(next);
  return changed;
}

int ReferenceEngine::Receive(int i, int d) const {
  const int n = Neighbour(i, d);
  if (n < 0) return 0;
  const CellState& nc = cells_[static_cast<std::size_t>(n)];
  return nc.sig != 0 && rule::PassesSignal(nc.type, nc.gate, Opp(d)) ? 1 : 0;
}

// Sections 6 and 7.
void ReferenceEngine::Signal(const std::vector<int>& inject) {
  std::vector<char>& injected = injected_;
  injected.assign(cells_.size(), 0);
  for (int i : inject) {
    if (i < 0 || i >= static_cast<int>(cells_.size())) {
      throw std::out_of_range("inject cell " + std::to_string(i) + " is outside the grid");
    }
    injected[static_cast<std::size_t>(i)] = 1;
  }
  next_ = cells_;
  std::vector<CellState>& next = next_;
  for (int i = 0; i < static_cast<int>(cells_.size()); ++i) {
    const CellState& c = cells_[static_cast<std::size_t>(i)];
    CellState& out = next[static_cast<std::size_t>(i)];
    int rx[kDirections];
    for (int d = 0; d < kDirections; ++d) rx[d] = Receive(i, d);
    switch (c.type) {
      case kAxon:
        out.sig = rule::AxonSignal(c.gate, rx);
        break;
      case kDendrite:
        out.sig = rule::DendriteSignal(c.gate, rx, params_.dendrite);
        break;
      case kNeuron: {
        const rule::NeuronNext n =
            StepNeuron(c.gate, c.mask, c.acc, rx, injected[static_cast<std::size_t>(i)] != 0,
                       clamped_[static_cast<std::size_t>(i)]);
        out.sig = n.sig;
        out.acc = n.acc;
        break;
      }
      default:
        break;  // BLANK: sig stays 0
    }
  }
  cells_.swap(next);
}

rule::NeuronNext ReferenceEngine::StepNeuron(int gate, int mask, int acc, const int rx[kDirections],
                                             bool injected, bool clamped) const {
  return rule::NeuronStep(gate, mask, acc, rx, params_.threshold, injected, clamped);
}

CellWord ReferenceEngine::Cell(int index) const {
  const CellState& c = cells_.at(static_cast<std::size_t>(index));
  return PackCell(c.type, c.gate, c.sig, c.acc);
}

}  // namespace codi
