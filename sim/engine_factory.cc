#include "sim/engine_factory.h"

#include <stdexcept>

#include "sim/engine_checks.h"
#include "sim/lane_loop_engine.h"
#include "sim/packed_engine.h"
#include "sim/reference_engine.h"
#include "sim/verilator_engine.h"

namespace codi {
namespace {

std::unique_ptr<Engine> MakeSingle(const std::string& name, const MachineParams& params,
                                   const EngineOptions& options) {
  if (name == "reference") return std::make_unique<ReferenceEngine>(params);
  return MakeVerilatorEngine(params, options.power_up_seed);
}

}  // namespace

std::unique_ptr<Engine> MakeEngine(const std::string& name, const MachineParams& params,
                                   const EngineOptions& options) {
  CheckParams(params);
  CheckOptions(options);
  if (name == "packed") return MakePackedEngine(params, options);
  if (name != "reference" && name != "verilator") {
    throw std::invalid_argument("unknown engine '" + name +
                                "' (expected reference, verilator or packed)");
  }
  if (options.lanes == 1) return MakeSingle(name, params, options);
  std::vector<std::unique_ptr<Engine>> lanes;
  for (int l = 0; l < options.lanes; ++l) {
    EngineOptions lane = options;
    lane.power_up_seed =
        options.power_up_seed ? options.power_up_seed + static_cast<std::uint32_t>(l) : 0;
    lanes.push_back(MakeSingle(name, params, lane));
  }
  return MakeLaneLoopEngine(std::move(lanes));
}

}  // namespace codi
