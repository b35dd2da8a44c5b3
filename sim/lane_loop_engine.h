// lane_loop_engine.h: a batch of lanes served by one single-machine engine per lane, stepped in
// turn (how the reference and verilator engines take batches).
#ifndef CODI_SIM_LANE_LOOP_ENGINE_H_
#define CODI_SIM_LANE_LOOP_ENGINE_H_

#include <memory>
#include <vector>

#include "sim/engine.h"

namespace codi {

// lanes: one engine of one lane per lane, all of the same parameters (at least one).
std::unique_ptr<Engine> MakeLaneLoopEngine(std::vector<std::unique_ptr<Engine>> lanes);

}  // namespace codi

#endif  // CODI_SIM_LANE_LOOP_ENGINE_H_
