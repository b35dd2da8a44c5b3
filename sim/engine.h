// engine.h: the one interface every CoDi-1Bit engine implements.
//
// An engine holds lanes() independent machines (a batch; one lane by default) of one size and
// rule parameters: grids of cells with the rule of spec sections 4-7. The host loads genomes
// (step 0), runs growth steps until nothing changes, then signaling steps with the inject bits
// of each step, and reads any lane's cells. Engines agree bit for bit: after the same calls,
// Dump(lane) is equal on every engine for every lane.
#ifndef CODI_SIM_ENGINE_H_
#define CODI_SIM_ENGINE_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/cell.h"
#include "sim/genome.h"

namespace codi {

enum class Dendrite { kXor, kOr };

// The machine's parameters (spec section 6).
struct MachineParams {
  Size size;
  int threshold = 2;  // T, 0..6
  Dendrite dendrite = Dendrite::kXor;
};

// How an engine is built; none of these change results.
struct EngineOptions {
  int lanes = 1;             // machines in the batch, 1..kMaxLanes
  int threads = 1;           // worker threads (packed engine), 1..kMaxThreads
  std::string isa = "auto";  // packed engine kernel: auto, avx512, avx2 or generic
};
inline constexpr int kMaxLanes = 65536;
inline constexpr int kMaxThreads = 64;

// Cells to inject in each lane: inject[lane] lists cell indices (any order, repeats allowed).
using LaneInject = std::vector<std::vector<int>>;

// Cells to inject as lane masks: cells[k] is injected in lane l when bit l % 64 of
// masks[k * words + l / 64] is set, words = (lanes + 63) / 64.
struct CellLanes {
  std::vector<int> cells;
  std::vector<std::uint64_t> masks;
};

class Engine {
 public:
  virtual ~Engine() = default;

  virtual const MachineParams& params() const = 0;
  virtual std::string name() const = 0;
  virtual int lanes() const { return 1; }

  // Step 0: every lane's state from the genome, whose size must equal params().size.
  virtual void Load(const Genome& genome) = 0;
  // Step 0 with one genome per lane (genomes.size() == lanes()).
  virtual void LoadLanes(const std::vector<Genome>& genomes);
  // One growth step of every lane; true when some cell of some lane changed.
  virtual bool Grow() = 0;
  // One signaling step. inject lists the cells whose inject bit is set this step in every lane
  // (any order; repeats allowed); it acts on NEURON cells only.
  virtual void Signal(const std::vector<int>& inject) = 0;
  // steps signaling steps, each with the same inject bits: inject[lane] for each lane
  // (inject.size() == lanes()).
  virtual void SignalLanes(const LaneInject& inject, int steps);
  // The same with the inject bits given per cell as lane masks.
  virtual void SignalMasked(const CellLanes& inject, int steps);
  // n signaling steps without inject.
  virtual void SignalSteps(int n);

  // The word of a cell of lane 0, or of the given lane.
  virtual CellWord Cell(int index) const = 0;
  virtual CellWord LaneCell(int lane, int index) const;
  // The word of one cell in every lane: out->at(lane).
  virtual void CellInLanes(int index, std::vector<CellWord>* out) const;
  // Every cell's word of a lane, in index order.
  std::vector<CellWord> Dump(int lane = 0) const;

  // Writes a VCD waveform of everything the engine does from now on to path. Engines without
  // signals to trace throw std::invalid_argument.
  virtual void StartTrace(const std::string& path);
};

// Engine names accepted by MakeEngine.
std::vector<std::string> EngineNames();

// Builds the named engine ("reference", "verilator" or "packed"). Reference and verilator
// serve batches by looping over one machine per lane. Throws std::invalid_argument with a
// one-line reason when the name is unknown or the engine cannot take these parameters.
std::unique_ptr<Engine> MakeEngine(const std::string& name, const MachineParams& params,
                                   const EngineOptions& options = {});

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

#endif  // CODI_SIM_ENGINE_H_
