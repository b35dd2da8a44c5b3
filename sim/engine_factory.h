// engine_factory.h: every engine by name.
#ifndef CODI_SIM_ENGINE_FACTORY_H_
#define CODI_SIM_ENGINE_FACTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "sim/engine.h"

namespace codi {

// Builds the named engine ("reference", "verilator" or "packed"). Reference and verilator
// serve batches by looping over one machine per lane. Throws std::invalid_argument with a
// one-line reason when the name is unknown or the engine cannot take these parameters.
std::unique_ptr<Engine> MakeEngine(const std::string& name, const MachineParams& params,
                                   const EngineOptions& options = {});

}  // namespace codi

#endif  // CODI_SIM_ENGINE_FACTORY_H_
