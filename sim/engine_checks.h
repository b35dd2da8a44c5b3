// engine_checks.h: the argument checks every engine shares, each throwing a one-line reason.
#ifndef CODI_SIM_ENGINE_CHECKS_H_
#define CODI_SIM_ENGINE_CHECKS_H_

#include <cstddef>

#include "sim/engine_types.h"

namespace codi {

// Throw std::invalid_argument unless the parameters (options) are in range.
void CheckParams(const MachineParams& params);
void CheckOptions(const EngineOptions& options);

// Throw std::invalid_argument unless a per-lane list has one entry per lane (what: "genomes",
// ...), or inject masks have (lanes + 63) / 64 words per cell.
void CheckLaneCount(std::size_t count, int lanes, const char* what);
void CheckLaneMasks(const CellLanes& inject, int lanes);

// Throws std::out_of_range unless 0 <= lane < lanes (index < cells).
void CheckLane(int lane, int lanes);
void CheckCell(int index, int cells);

}  // namespace codi

#endif  // CODI_SIM_ENGINE_CHECKS_H_
