#include "host/regress/icarus.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "common/files.h"
#include "format/text_format.h"

namespace codi {

namespace {

// Where the testbenches and each run's files go: one folder per process, removed at its end.
class Scratch {
 public:
  Scratch()
      : dir_((std::filesystem::temp_directory_path() /
              ("codi-regress-" + std::to_string(::getpid())))
                 .string()) {}
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  const std::string& dir() {
    std::filesystem::create_directories(dir_);
    return dir_;
  }

 private:
  std::string dir_;
};

Scratch& TheScratch() {
  static Scratch scratch;
  return scratch;
}

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

// The testbench of the RTL at a size, compiled once.
std::string RtlTestbench(const Size& s) {
#ifdef CODI_IVERILOG
  static std::map<std::string, std::string> built;
  auto it = built.find(s.str());
  if (it != built.end()) return it->second;
  const std::string rtl = CODI_RTL_DIR;
  const std::string out = TheScratch().dir() + "/tb_" + s.str() + ".vvp";
  const std::string cmd =
      Quoted(CODI_IVERILOG) + " -g2012 -I " + Quoted(rtl) + " -P codi_tb.X=" + std::to_string(s.x) +
      " -P codi_tb.Y=" + std::to_string(s.y) + " -P codi_tb.Z=" + std::to_string(s.z) +
      " -s codi_tb -o " + Quoted(out) + " " + Quoted(rtl + "/sim/codi_tb.v") + " " +
      Quoted(rtl + "/codi_machine.v") + " " + Quoted(rtl + "/codi_tile.v") + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error("icarus: iverilog failed on the RTL at " + s.str() + ": " + cmd);
  }
  built[s.str()] = out;
  return out;
#else
  (void)s;
  throw std::invalid_argument("this codi was built without Icarus Verilog (iverilog, vvp)");
#endif
}

// The testbench of an engine for machine m, or std::invalid_argument.
std::string Testbench(const std::string& name, const MachineParams& m) {
  if (name == "icarus") return RtlTestbench(m.size);
#ifdef CODI_GATES_DIR
  const std::string flow = name == "icarus-synth" ? "synth" : "synth_ice40";
  if (m.size != Size{5, 5, 5}) {
    throw std::invalid_argument("the " + flow + " netlist is of 5x5x5, not " + m.size.str());
  }
  const std::string vvp = std::string(CODI_GATES_DIR) + "/" + flow + "_5x5x5.vvp";
  if (!std::filesystem::exists(vvp)) {
    throw std::invalid_argument("the " + flow + " netlist is not built (ctest -R rtl.gates." +
                                flow + ".5x5x5 builds it)");
  }
  return vvp;
#else
  throw std::invalid_argument("this codi was built without the gate-level netlists");
#endif
}

std::vector<std::vector<CellWord>> Trace(const std::string& name, const RegressCase& c) {
  const std::string vvp = Testbench(name, c.machine);
  const std::string base = TheScratch().dir() + "/case";
  std::string genes = FormatGenome(c.genome), pairs, clamps;
  // The testbench reads the genome without comments.
  for (std::size_t at; (at = genes.find('#')) != std::string::npos;) {
    genes.erase(at, genes.find('\n', at) - at);
  }
  for (int s = 0; s < c.signal_steps(); ++s) {
    for (int cell : c.inject[static_cast<std::size_t>(s)]) {
      pairs += std::to_string(s) + " " + std::to_string(cell) + "\n";
    }
  }
  for (int cell : c.clamp) clamps += "0 " + std::to_string(cell) + "\n";
  WriteFileAtomic(base + ".genome", genes);
  WriteFileAtomic(base + ".pairs", pairs);
  WriteFileAtomic(base + ".clamps", clamps);
#ifdef CODI_VVP_PATH
  const std::string vvp_bin = CODI_VVP_PATH;
#else
  const std::string vvp_bin = "vvp";
#endif
  const std::string cmd = Quoted(vvp_bin) + " -n " + Quoted(vvp) + " +genome=" + base +
                          ".genome +inject=" + base + ".pairs +clamp=" + base +
                          ".clamps +signal=" + std::to_string(c.signal_steps()) +
                          " +grow=" + std::to_string(c.growth_steps) +
                          " +threshold=" + std::to_string(c.machine.threshold) +
                          " +dendrite=" + (c.machine.dendrite == Dendrite::kOr ? "1" : "0") +
                          " +dump=" + base + ".state +trace=" + base + ".trace >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("icarus: vvp failed: " + cmd);
  const std::string text = ReadTextFile(base + ".trace");
  std::vector<std::vector<CellWord>> states;
  for (std::size_t at = text.find("codi-state"); at != std::string::npos;) {
    const std::size_t next = text.find("codi-state", at + 1);
    states.push_back(ParseStateDump(text.substr(at, next == std::string::npos ? next : next - at),
                                    base + ".trace")
                         .cells);
    at = next;
  }
  // Loading, one growth step at least, and every signaling step.
  if (static_cast<int>(states.size()) < 2 + c.signal_steps()) {
    throw std::runtime_error("icarus: " + vvp + " traced " + std::to_string(states.size()) +
                             " states, not one per step (a testbench from before +trace?)");
  }
  return states;
}

}  // namespace

bool IsIcarusEngine(const std::string& name) {
  return name == "icarus" || name == "icarus-synth" || name == "icarus-ice40";
}

RegressEngine IcarusEngine(const std::string& name) {
  RegressEngine e;
  e.name = name;
  e.trace = [name](const RegressCase& c) { return Trace(name, c); };
  e.check = [name](const MachineParams& m) { Testbench(name, m); };
  return e;
}

}  // namespace codi
