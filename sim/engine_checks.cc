#include "sim/engine_checks.h"

#include <stdexcept>
#include <string>

namespace codi {

void CheckLane(int lane, int lanes) {
  if (lane < 0 || lane >= lanes) {
    throw std::out_of_range("lane " + std::to_string(lane) + " is outside the batch (0.." +
                            std::to_string(lanes - 1) + ")");
  }
}

void CheckCell(int index, int cells) {
  if (index < 0 || index >= cells) {
    throw std::out_of_range("cell " + std::to_string(index) + " is outside the grid");
  }
}

void CheckLaneCount(std::size_t count, int lanes, const char* what) {
  if (count != static_cast<std::size_t>(lanes)) {
    throw std::invalid_argument(std::to_string(count) + " " + what + " for " +
                                std::to_string(lanes) + " lanes");
  }
}

void CheckLaneMasks(const CellLanes& inject, int lanes) {
  const std::size_t words = static_cast<std::size_t>((lanes + 63) / 64);
  if (inject.masks.size() != inject.cells.size() * words) {
    throw std::invalid_argument("inject masks: expected " + std::to_string(words) +
                                " words per cell");
  }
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

void CheckOptions(const EngineOptions& o) {
  if (o.lanes < 1 || o.lanes > kMaxLanes) {
    throw std::invalid_argument("lanes " + std::to_string(o.lanes) + " is out of range (1.." +
                                std::to_string(kMaxLanes) + ")");
  }
  if (o.threads < 1 || o.threads > kMaxThreads) {
    throw std::invalid_argument("threads " + std::to_string(o.threads) + " is out of range (1.." +
                                std::to_string(kMaxThreads) + ")");
  }
}

}  // namespace codi
