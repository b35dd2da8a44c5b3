#include "sim/single_machine_engine.h"

#include "sim/engine_checks.h"

namespace codi {

void SingleMachineEngine::LoadLanes(const std::vector<Genome>& genomes) {
  CheckLaneCount(genomes.size(), 1, "genomes");
  Load(genomes[0]);
}

void SingleMachineEngine::SignalLanes(const LaneInject& inject, int steps) {
  CheckLaneCount(inject.size(), 1, "inject lists");
  for (int i = 0; i < steps; ++i) Signal(inject[0]);
}

void SingleMachineEngine::SetClampLanes(const LaneInject& clamp) {
  CheckLaneCount(clamp.size(), 1, "clamp lists");
  SetClamp(clamp[0]);
}

CellWord SingleMachineEngine::LaneCell(int lane, int index) const {
  CheckLane(lane, 1);
  return Cell(index);
}

}  // namespace codi
