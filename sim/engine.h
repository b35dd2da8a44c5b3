// engine.h: the one interface every CoDi-1Bit engine implements.
//
// An engine holds one machine: a grid of cells with the rule of spec sections 4-7. The host
// loads a genome (step 0), runs growth steps until nothing changes, then signaling steps with
// the inject bits of each step, and reads any cell's word. Engines agree bit for bit: after
// the same calls, Dump() is equal on every engine.
#ifndef CODI_SIM_ENGINE_H_
#define CODI_SIM_ENGINE_H_

#include <memory>
#include <string>
#include <vector>

#include "sim/cell.h"
#include "sim/genome.h"

namespace codi {

enum class Dendrite { kXor, kOr };

// The machine's parameters (spec section 6).
struct MachineParams {
  Size size;
  int threshold = 2;  // T, 0..6
  Dendrite dendrite = Dendrite::kXor;
};

class Engine {
 public:
  virtual ~Engine() = default;

  virtual const MachineParams& params() const = 0;
  virtual std::string name() const = 0;

  // Step 0: every cell's state from the genome, whose size must equal params().size.
  virtual void Load(const Genome& genome) = 0;
  // One growth step; true when some cell changed.
  virtual bool Grow() = 0;
  // One signaling step. inject lists the cells whose inject bit is set this step (any order;
  // repeats allowed); it acts on NEURON cells only.
  virtual void Signal(const std::vector<int>& inject) = 0;
  // n signaling steps without inject.
  virtual void SignalSteps(int n);

  virtual CellWord Cell(int index) const = 0;
  // Every cell's word in index order.
  virtual std::vector<CellWord> Dump() const;

  // Writes a VCD waveform of everything the engine does from now on to path. Engines without
  // signals to trace throw std::invalid_argument.
  virtual void StartTrace(const std::string& path);
};

// Engine names accepted by MakeEngine.
std::vector<std::string> EngineNames();

// Builds the named engine ("reference" or "verilator"). Throws std::invalid_argument with a
// one-line reason when the name is unknown or the engine cannot take these parameters.
std::unique_ptr<Engine> MakeEngine(const std::string& name, const MachineParams& params);

// Throws std::invalid_argument unless the parameters are in range.
void CheckParams(const MachineParams& params);

}  // namespace codi

#endif  // CODI_SIM_ENGINE_H_
