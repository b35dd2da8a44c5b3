// verilator_engine.h: the engine that runs the RTL (rtl/codi_machine.v) as a cycle-accurate
// Verilator model, driving it only through the machine's host interface. One model is built
// per grid size; the sizes built are fixed at configure time.
#ifndef CODI_SIM_VERILATOR_ENGINE_H_
#define CODI_SIM_VERILATOR_ENGINE_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/engine.h"

namespace codi {

// The sizes for which a model was built, and those with a random power-up model too.
std::vector<Size> VerilatorSizes();
std::vector<Size> VerilatorPowerUpSizes();

// power_up_seed 0: the model whose registers power up zero; otherwise the random power-up
// model, seeded (EngineOptions::power_up_seed). Throws std::invalid_argument listing the sizes
// built when there is no such model of params.size.
std::unique_ptr<Engine> MakeVerilatorEngine(const MachineParams& params,
                                            std::uint32_t power_up_seed = 0);

}  // namespace codi

#endif  // CODI_SIM_VERILATOR_ENGINE_H_
