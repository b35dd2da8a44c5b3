// regress_case.h: one differential case of codi regress: a machine, a genome, how long it grows
// and signals, and what is injected and clamped; drawn from a seed, read from files, written as
// files, and made smaller (for shrinking a diverging case).
#ifndef CODI_HOST_REGRESS_REGRESS_CASE_H_
#define CODI_HOST_REGRESS_REGRESS_CASE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "format/cell.h"
#include "format/genome.h"

namespace codi {

struct RegressCase {
  std::uint64_t seed = 0;  // the run's seed
  long index = 0;          // the case's number in the run (-1: read from files)
  MachineParams machine;
  Genome genome;
  int growth_steps = 0;  // growth steps at most (growth stops at the first that changes nothing)
  // Signaling steps: inject[s] lists the cells injected at step s (signal_steps entries).
  std::vector<std::vector<int>> inject;
  std::vector<int> clamp;  // cells clamped through the signaling steps (empty: none)
  int signal_steps() const { return static_cast<int>(inject.size()); }
};

// What the cases are drawn from (codi regress's options).
struct RegressRanges {
  std::vector<Size> sizes = {{5, 5, 5}};
  int threshold_lo = 0, threshold_hi = kMaxThreshold;
  std::vector<Dendrite> dendrites = {Dendrite::kXor, Dendrite::kOr};
  int growth_steps = 200;  // at most; growth ends earlier when stable
  int signal_steps = 24;
  double density = 0.15;      // neuron seeds per cell of the random genomes
  double inject_rate = 0.05;  // probability per cell and signaling step of an inject bit
  double clamp_rate = 0.02;   // probability per cell of a clamp bit
};

// Cases come in batches of kRegressBatch that share one machine (size, threshold, dendrite
// mode), so that an engine runs a batch as lanes; case k is lane k % kRegressBatch of batch
// k / kRegressBatch, and depends only on the seed, k and the ranges.
inline constexpr int kRegressBatch = 64;
RegressCase DrawCase(const RegressRanges& ranges, std::uint64_t seed, long index);

// The case with the grid cut to the cells x0 <= x < x0 + size.x (and so on), the genes, injects
// and clamps outside dropped and the rest renumbered.
RegressCase Cropped(const RegressCase& c, int x0, int y0, int z0, const Size& size);

// The case's files in dir: case.genome, case.inject (codi-inject 1) and case.clamp
// (codi-clamp 1), written atomically, and the codi run command line (without --engine) that
// replays it.
std::string WriteCaseFiles(const RegressCase& c, const std::string& dir);

}  // namespace codi

#endif  // CODI_HOST_REGRESS_REGRESS_CASE_H_
