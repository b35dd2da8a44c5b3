// single_machine_engine.h: the base of engines that hold one machine (a batch of one lane):
// the per-lane operations take exactly one entry and lane 0, and anything else is an error.
#ifndef CODI_SIM_SINGLE_MACHINE_ENGINE_H_
#define CODI_SIM_SINGLE_MACHINE_ENGINE_H_

#include <vector>

#include "sim/engine.h"

namespace codi {

class SingleMachineEngine : public Engine {
 public:
  int lanes() const final { return 1; }
  void LoadLanes(const std::vector<Genome>& genomes) final;
  void SignalLanes(const LaneInject& inject, int steps) final;
  void SetClampLanes(const LaneInject& clamp) final;
  CellWord LaneCell(int lane, int index) const final;
};

}  // namespace codi

#endif  // CODI_SIM_SINGLE_MACHINE_ENGINE_H_
