// icarus.h: the RTL, or a gate-level netlist of it, under Icarus Verilog as an engine of codi
// regress. rtl/sim/codi_tb.v drives the machine through its host interface only and traces the
// state after loading and after every growth and signaling step; a case is one vvp run.
#ifndef CODI_HOST_REGRESS_ICARUS_H_
#define CODI_HOST_REGRESS_ICARUS_H_

#include <string>
#include <vector>

#include "host/regress/regress.h"

namespace codi {

// Compiles rtl/sim/codi_tb.v with the RTL machine of size s (its TileWords tile_words; 0: one
// tile) into the vvp file out; throws std::runtime_error with iverilog's first error line, or
// std::invalid_argument in a build without Icarus.
void CompileRtlTestbench(const Size& s, int tile_words, const std::string& out);

// The names: "icarus" (the RTL, compiled by iverilog once per size) and "icarus-synth",
// "icarus-ice40" (the 5x5x5 netlists of Yosys' synth and synth_ice40 that the ctest fixtures
// rtl.gates.* build).
bool IsIcarusEngine(const std::string& name);
// The engine; throws std::invalid_argument naming what is missing (a build without Icarus, a
// netlist not built, a size the netlist is not) when it cannot run machine m.
RegressEngine IcarusEngine(const std::string& name);

}  // namespace codi

#endif  // CODI_HOST_REGRESS_ICARUS_H_
