#include "host/regress/icarus.h"

#include <stdlib.h>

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
  ~Scratch() {
    if (dir_.empty()) return;
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  const std::string& dir() {
    if (dir_.empty()) {
      std::string pattern =
          (std::filesystem::temp_directory_path() / "codi-regress-XXXXXX").string();
      if (::mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("icarus: cannot make a scratch folder in " +
                                 std::filesystem::temp_directory_path().string());
      }
      dir_ = pattern;
    }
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

// Runs a simulator's command line; on failure, throws with its first line of errors.
void Run(const std::string& cmd, const std::string& what) {
  const std::string err = TheScratch().dir() + "/stderr";
  if (std::system((cmd + " >/dev/null 2>" + Quoted(err)).c_str()) == 0) return;
  std::string first;
  try {
    first = ReadTextFile(err);
  } catch (const std::exception&) {
  }
  first = first.substr(0, first.find('\n'));
  throw std::runtime_error("icarus: " + what + " failed" + (first.empty() ? "" : ": " + first));
}

// The testbench of the RTL at a size, compiled once.
std::string RtlTestbench(const Size& s) {
  static std::map<std::string, std::string> built;
  auto it = built.find(s.str());
  if (it != built.end()) return it->second;
  const std::string out = TheScratch().dir() + "/tb_" + s.str() + ".vvp";
  CompileRtlTestbench(s, 0, out);
  built[s.str()] = out;
  return out;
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

// The testbench reads at most this many inject bits and clamp bits (its MaxPairs).
constexpr std::size_t kMaxPairs = 65536;

std::vector<std::vector<CellWord>> Trace(const std::string& name, const RegressCase& c) {
  const std::string vvp = Testbench(name, c.machine);
  std::size_t bits = 0;
  for (const std::vector<int>& s : c.inject) bits += s.size();
  if (bits > kMaxPairs || c.clamp.size() > kMaxPairs) {
    throw std::invalid_argument(
        "the testbench takes at most 65536 inject bits and 65536 clamp bits");
  }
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
  const std::string cmd =
      Quoted(vvp_bin) + " -n " + Quoted(vvp) + " " + Quoted("+genome=" + base + ".genome") + " " +
      Quoted("+inject=" + base + ".pairs") + " " + Quoted("+clamp=" + base + ".clamps") +
      " +signal=" + std::to_string(c.signal_steps()) + " +grow=" + std::to_string(c.growth_steps) +
      " +threshold=" + std::to_string(c.machine.threshold) +
      " +dendrite=" + (c.machine.dendrite == Dendrite::kOr ? "1" : "0") + " " +
      Quoted("+dump=" + base + ".state") + " " + Quoted("+trace=" + base + ".trace");
  Run(cmd, "vvp " + vvp);
  const std::string text = ReadTextFile(base + ".trace");
  std::vector<std::vector<CellWord>> states;
  for (std::size_t at = text.find("codi-state"); at != std::string::npos;) {
    const std::size_t next = text.find("codi-state", at + 1);
    states.push_back(ParseStateDump(text.substr(at, next == std::string::npos ? next : next - at),
                                    base + ".trace")
                         .cells);
    at = next;
  }
  // Loading, one growth step at least (when any may run), and every signaling step.
  const int least = 1 + (c.growth_steps > 0 ? 1 : 0) + c.signal_steps();
  if (static_cast<int>(states.size()) < least) {
    throw std::runtime_error("icarus: " + vvp + " traced " + std::to_string(states.size()) +
                             " states, fewer than the case's steps (the testbench takes +trace)");
  }
  return states;
}

}  // namespace

void CompileRtlTestbench(const Size& s, int tile_words, const std::string& out) {
#ifdef CODI_IVERILOG
  const std::string rtl = CODI_RTL_DIR;
  const std::string cmd =
      Quoted(CODI_IVERILOG) + " -g2012 -I " + Quoted(rtl) + " -P codi_tb.X=" + std::to_string(s.x) +
      " -P codi_tb.Y=" + std::to_string(s.y) + " -P codi_tb.Z=" + std::to_string(s.z) +
      " -P codi_tb.TileWords=" + std::to_string(tile_words) + " -s codi_tb -o " + Quoted(out) +
      " " + Quoted(rtl + "/sim/codi_tb.v") + " " + Quoted(rtl + "/codi_machine.v") + " " +
      Quoted(rtl + "/codi_tile.v");
  Run(cmd, "iverilog on the RTL at " + s.str());
#else
  (void)s;
  (void)tile_words;
  (void)out;
  throw std::invalid_argument("this codi was built without Icarus Verilog (iverilog, vvp)");
#endif
}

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
