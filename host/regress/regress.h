// regress.h: differential runs of engines (codi regress): cases run as lanes on every engine,
// the whole state compared after loading and after every growth and signaling step; the first
// divergence explained cell by cell in the spec's terms, and a diverging case shrunk to a small
// one that still diverges.
#ifndef CODI_HOST_REGRESS_REGRESS_H_
#define CODI_HOST_REGRESS_REGRESS_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/regress/regress_case.h"
#include "sim/engine.h"

namespace codi {

// An engine under comparison: its name and how to make it for a machine and a number of lanes
// (throws std::invalid_argument when it cannot take that machine).
struct RegressEngine {
  std::string name;
  std::function<std::unique_ptr<Engine>(const MachineParams&, int lanes)> make;
  // An engine that runs a whole case at a time (a simulator run) instead: the states after
  // loading, after each growth step (until one changes nothing, at most growth_steps) and
  // after each signaling step. check(m) throws std::invalid_argument when it cannot take m.
  std::function<std::vector<std::vector<CellWord>>(const RegressCase&)> trace;
  std::function<void(const MachineParams&)> check;
};
// The engine of that name from the engine factory.
RegressEngine FactoryEngine(const std::string& name);

// The first difference between engines: where, and each engine's word of the cell.
struct Divergence {
  long case_index = 0;
  int lane = 0;
  // "load" (step 0), "growth" (step: the growth step, from 1) or "signal" (step: the
  // signaling step, from 0, after growth_steps growth steps).
  std::string phase;
  int step = 0;
  int growth_steps = 0;          // growth steps run before a signaling step
  int cell = 0;                  // the lowest cell that differs
  int cells = 0;                 // how many differ
  std::vector<CellWord> values;  // each engine's word of the cell after the step
  std::vector<CellWord> before;  // the first engine's state of the lane before the step
};

struct RegressStats {
  long cases = 0;
  long steps = 0;  // steps compared (each lane's load, growth and signaling steps)
};

// Runs cases of one machine (cases[k].machine all equal) as lanes of each engine, in step (an
// engine with a trace runs each case whole, its states compared step by step; one engine at
// least must step), and
// returns the first divergence (the earliest step; in it the lowest lane, then cell), or none.
// growth stops at the first step that changes nothing (or the cases' growth_steps); every case
// then has the signaling steps of its inject list.
std::optional<Divergence> RunCases(const std::vector<RegressEngine>& engines,
                                   const std::vector<RegressCase>& cases, RegressStats* stats);

// The divergence in words a reader of the spec can check by hand: the case, the step, the
// cell and its fields on each engine, and its neighbourhood before the step (each neighbour's
// state and what it sent the cell).
std::string Explain(const Divergence& d, const RegressCase& c,
                    const std::vector<RegressEngine>& engines);

// A smaller case that still diverges: the steps cut after the divergence, then planes of the
// grid, inject steps and bits, clamp bits, genes and then gene bits removed one at a time while
// it still diverges (until nothing more can go). d is updated to the small case's divergence; tries
// counts the runs.
RegressCase Shrink(const std::vector<RegressEngine>& engines, RegressCase c, Divergence* d,
                   int* tries);

// Runs the case on the Verilator engine with its waveform written to path (Engine::StartTrace).
void TraceCase(const RegressCase& c, const std::string& path);

}  // namespace codi

#endif  // CODI_HOST_REGRESS_REGRESS_H_
