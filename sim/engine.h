// engine.h: the one interface every CoDi-1Bit engine implements.
//
// An engine holds lanes() independent machines (a batch) of one size and
// rule parameters: grids of cells with the rule of spec sections 4-7. The host loads genomes
// (step 0), runs growth steps until nothing changes, then signaling steps with the inject bits
// of each step, and reads any lane's cells. Engines agree bit for bit: after the same calls,
// Dump(lane) is equal on every engine for every lane. Every per-lane operation is pure virtual,
// so no engine can serve a batch by silently using lane 0's input for every lane; engines of
// one machine derive from SingleMachineEngine (single_machine_engine.h). engine_factory.h
// builds them by name; engine_checks.h holds the argument checks they share.
#ifndef CODI_SIM_ENGINE_H_
#define CODI_SIM_ENGINE_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "format/cell.h"
#include "format/genome.h"
#include "sim/engine_types.h"

namespace codi {

class Engine {
 public:
  virtual ~Engine() = default;

  virtual const MachineParams& params() const = 0;
  virtual std::string name() const = 0;
  virtual int lanes() const = 0;

  // Step 0: every lane's state from the genome, whose size must equal params().size.
  virtual void Load(const Genome& genome) = 0;
  // Step 0 with one genome per lane (genomes.size() == lanes()).
  virtual void LoadLanes(const std::vector<Genome>& genomes) = 0;
  // One growth step of every lane; true when some cell of some lane changed.
  virtual bool Grow() = 0;
  // Growth steps until one changes nothing (true) or max_steps steps have run (false); the
  // state is that of calling Grow() until it returns false, at most max_steps times. Lanes are
  // independent, so an engine may run each group of lanes through its own steps.
  virtual bool GrowUntilStable(int max_steps);
  // One signaling step. inject lists the cells whose inject bit is set this step in every lane
  // (any order; repeats allowed); it acts on NEURON cells only.
  virtual void Signal(const std::vector<int>& inject) = 0;
  // steps signaling steps, each with the same inject bits: inject[lane] for each lane
  // (inject.size() == lanes()).
  virtual void SignalLanes(const LaneInject& inject, int steps) = 0;
  // The same with the inject bits given per cell as lane masks.
  virtual void SignalMasked(const CellLanes& inject, int steps);
  // n signaling steps without inject.
  virtual void SignalSteps(int n);
  // Lane groups: the lanes in groups of GroupLanes() lanes from lane 0 (the last group holds
  // what is left), GroupLanes() a multiple of 64 or lanes(). SignalGroup(group, inject, steps)
  // is SignalMasked for the lanes of one group: they take steps steps with their masks of
  // inject, and the other lanes are left as they are. Calls for different groups may run at
  // the same time, from the tasks of one RunTasks call. The default: one group (SignalMasked).
  virtual int GroupLanes() const { return lanes(); }
  virtual void SignalGroup(int group, const CellLanes& inject, int steps);

  // Clamp bits (spec section 7): every signaling step from now on ends with sig = 0, acc = 0 in
  // each listed NEURON cell (clamp wins over inject; other cells ignore it), until the clamp
  // bits are set again; Load clears them. SetClamp gives every lane the same cells;
  // SetClampLanes gives clamp[lane] to each lane (clamp.size() == lanes()). An empty list
  // clears the lane's clamp bits.
  virtual void SetClamp(const std::vector<int>& cells) = 0;
  virtual void SetClampLanes(const LaneInject& clamp) = 0;

  // The word of a cell of lane 0, or of the given lane.
  virtual CellWord Cell(int index) const = 0;
  virtual CellWord LaneCell(int lane, int index) const = 0;
  // The word of one cell in every lane: out->at(lane).
  virtual void CellInLanes(int index, std::vector<CellWord>* out) const;
  // The word of one cell in the lanes of one group (see GroupLanes): out->at(lane) for those
  // lanes, out->size() == lanes(), the other words left as they are; may run while other
  // groups step.
  virtual void CellInGroup(int group, int index, std::vector<CellWord>* out) const;
  // Every cell's word of a lane, in index order.
  virtual std::vector<CellWord> Dump(int lane = 0) const;

  // Runs task(i) for i in 0..tasks-1 on the engine's threads and returns when all are done:
  // host work between the engine's steps (the robots of a batch) shares the cores the engine
  // steps on. Tasks may run at the same time, must not call the engine's non-const members
  // (but SignalGroup, each task its own groups) and must not throw. The default (an engine of one
  // thread) runs them in order on this thread.
  virtual void RunTasks(int tasks, const std::function<void(int)>& task);

  // Writes a VCD waveform of everything the engine does from now on to path. Engines without
  // signals to trace throw std::invalid_argument.
  virtual void StartTrace(const std::string& path);
};

}  // namespace codi

#endif  // CODI_SIM_ENGINE_H_
