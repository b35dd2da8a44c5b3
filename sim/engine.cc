#include "sim/engine.h"

#include <stdexcept>

#include "sim/reference_engine.h"
#include "sim/verilator_engine.h"

namespace codi {

void Engine::SignalSteps(int n) {
  const std::vector<int> none;
  for (int i = 0; i < n; ++i) Signal(none);
}

std::vector<CellWord> Engine::Dump() const {
  const int n = params().size.cells();
  std::vector<CellWord> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = Cell(i);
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

std::vector<std::string> EngineNames() { return {"reference", "verilator"}; }

std::unique_ptr<Engine> MakeEngine(const std::string& name, const MachineParams& params) {
  CheckParams(params);
  if (name == "reference") return std::make_unique<ReferenceEngine>(params);
  if (name == "verilator") return MakeVerilatorEngine(params);
  throw std::invalid_argument("unknown engine '" + name + "' (expected reference or verilator)");
}

}  // namespace codi
