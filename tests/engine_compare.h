// engine_compare.h: comparing two engines' whole state, lane by lane, for the lock-step tests.
#ifndef CODI_TESTS_ENGINE_COMPARE_H_
#define CODI_TESTS_ENGINE_COMPARE_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "format/random_genome.h"
#include "sim/engine.h"
#include "sim/packed_engine.h"

namespace codi {

inline std::string Describe(CellWord w) {
  std::ostringstream s;
  s << CellTypeName(CellTypeOf(w)) << " gate " << CellGateOf(w) << " sig " << CellSigOf(w)
    << " acc " << CellAccOf(w);
  return s.str();
}

// Every lane's state, cell c of lane l at [c * lanes + l], read the way the engine reads it
// fastest: a packed engine one cell of 64 lanes at a time (CellInLanes), the others lane by
// lane (Dump; the Verilator model's readout is pipelined, one cell per clock).
inline std::vector<CellWord> CellsOfAllLanes(const Engine& e) {
  const int cells = e.params().size.cells();
  const auto lanes = static_cast<std::size_t>(e.lanes());
  std::vector<CellWord> out(static_cast<std::size_t>(cells) * lanes);
  if (!PackedIsaOf(e).empty()) {
    std::vector<CellWord> v;
    for (int c = 0; c < cells; ++c) {
      e.CellInLanes(c, &v);
      std::copy(v.begin(), v.end(),
                out.begin() + static_cast<std::ptrdiff_t>(c) * static_cast<std::ptrdiff_t>(lanes));
    }
  } else {
    for (std::size_t l = 0; l < lanes; ++l) {
      const std::vector<CellWord> d = e.Dump(static_cast<int>(l));
      for (std::size_t c = 0; c < d.size(); ++c) out[c * lanes + l] = d[c];
    }
  }
  return out;
}

// Success when every lane of a and b holds the same state; else names the first cell that
// differs in some lane, and the first such lane.
inline ::testing::AssertionResult SameLanes(const Engine& a, const Engine& b,
                                            const std::string& when) {
  const Size& s = a.params().size;
  if (a.lanes() != b.lanes() || b.params().size.cells() != s.cells()) {
    return ::testing::AssertionFailure()
           << when << ": " << a.name() << " and " << b.name() << " differ in lanes or size";
  }
  const std::vector<CellWord> va = CellsOfAllLanes(a), vb = CellsOfAllLanes(b);
  const auto lanes = static_cast<std::size_t>(a.lanes());
  for (std::size_t k = 0; k < va.size(); ++k) {
    if (va[k] != vb[k]) {
      const auto c = static_cast<int>(k / lanes);
      return ::testing::AssertionFailure()
             << when << ": lane " << k % lanes << ", first difference at cell " << c << " ("
             << c % s.x << "," << (c / s.x) % s.y << "," << c / (s.x * s.y) << "): " << a.name()
             << " " << Describe(va[k]) << ", " << b.name() << " " << Describe(vb[k]);
    }
  }
  return ::testing::AssertionSuccess();
}

// Grows a and b to completion in lock-step: equal "changed" flags and equal state after every
// step, and completion within cells + 1 steps.
inline ::testing::AssertionResult GrowInLockstep(Engine& a, Engine& b) {
  const int limit = a.params().size.cells() + 1;
  for (int step = 0; step <= limit; ++step) {
    const bool changed = a.Grow();
    if (b.Grow() != changed) {
      return ::testing::AssertionFailure()
             << "growth step " << step << ": " << a.name() << " changed " << changed << ", "
             << b.name() << " changed " << !changed;
    }
    auto same = SameLanes(a, b, "after growth step " + std::to_string(step));
    if (!same) return same;
    if (!changed) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "growth did not complete in " << limit << " steps";
}

// A batch of random genomes, lane l's from seed + l.
inline std::vector<Genome> RandomBatch(const Size& size, int lanes, std::uint64_t seed,
                                       double density) {
  std::vector<Genome> genomes;
  for (int l = 0; l < lanes; ++l) {
    genomes.push_back(RandomGenome(size, seed + static_cast<std::uint64_t>(l), density));
  }
  return genomes;
}

}  // namespace codi

#endif  // CODI_TESTS_ENGINE_COMPARE_H_
