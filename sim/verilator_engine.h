// verilator_engine.h: the engine that runs the RTL (rtl/codi_machine.v) as a cycle-accurate
// Verilator model, driving it only through the machine's host interface. One model is built
// per grid size; the sizes built are fixed at configure time.
#ifndef CODI_SIM_VERILATOR_ENGINE_H_
#define CODI_SIM_VERILATOR_ENGINE_H_

#include <memory>
#include <vector>

#include "sim/engine.h"

namespace codi {

// The sizes for which a model was built.
std::vector<Size> VerilatorSizes();

// Throws std::invalid_argument listing the sizes built when params.size is not one of them.
std::unique_ptr<Engine> MakeVerilatorEngine(const MachineParams& params);

}  // namespace codi

#endif  // CODI_SIM_VERILATOR_ENGINE_H_
