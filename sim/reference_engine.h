// reference_engine.h: the oracle. Plain C++ that follows spec sections 4-7 clause by clause,
// one cell at a time (each cell's rule in reference_rule.h), double-buffered; written to be
// read, not to be fast.
#ifndef CODI_SIM_REFERENCE_ENGINE_H_
#define CODI_SIM_REFERENCE_ENGINE_H_

#include <string>
#include <vector>

#include "sim/reference_rule.h"
#include "sim/single_machine_engine.h"

namespace codi {

class ReferenceEngine : public SingleMachineEngine {
 public:
  explicit ReferenceEngine(const MachineParams& params);

  const MachineParams& params() const override { return params_; }
  std::string name() const override { return "reference"; }
  void Load(const Genome& genome) override;
  bool Grow() override;
  void Signal(const std::vector<int>& inject) override;
  void SetClamp(const std::vector<int>& cells) override;
  CellWord Cell(int index) const override;

 protected:
  // A NEURON's next signal and counter (rule::NeuronStep): the one place a variant of the rule
  // changes a neuron (the regression tests plant a rule change here).
  virtual rule::NeuronNext StepNeuron(int gate, int mask, int acc, const int rx[kDirections],
                                      bool injected, bool clamped) const;

 private:
  struct CellState {
    int type = kBlank;
    int gate = 0;
    int sig = 0;
    int acc = 0;
    int mask = 0;  // the gene's M: growth mask, or a neuron's sign mask
  };

  // The neighbour of cell i in direction d, or -1 outside the grid.
  int Neighbour(int i, int d) const;
  // Spec section 6: what cell i receives from its neighbour in direction d.
  int Receive(int i, int d) const;

  MachineParams params_;
  std::vector<CellState> cells_;
  std::vector<bool> clamped_;    // the clamp bits (section 7), per cell
  std::vector<int> neighbours_;  // NeighbourOf(size, i, d) at [i * kDirections + d]
  // The next state (double buffering) and a step's inject bits, kept to reuse their storage.
  std::vector<CellState> next_;
  std::vector<char> injected_;
};

}  // namespace codi

#endif  // CODI_SIM_REFERENCE_ENGINE_H_
