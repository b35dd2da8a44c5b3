// engine_compare.h: comparing two engines' whole state, lane by lane, for the lock-step tests.
#ifndef CODI_TESTS_ENGINE_COMPARE_H_
#define CODI_TESTS_ENGINE_COMPARE_H_

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "sim/engine.h"

namespace codi {

inline std::string Describe(CellWord w) {
  std::ostringstream s;
  s << CellTypeName(CellTypeOf(w)) << " gate " << CellGateOf(w) << " sig " << CellSigOf(w)
    << " acc " << CellAccOf(w);
  return s.str();
}

// Success when every lane of a and b holds the same state; else names the first differing
// lane and cell.
inline ::testing::AssertionResult SameLanes(const Engine& a, const Engine& b,
                                            const std::string& when) {
  const Size& s = a.params().size;
  for (int lane = 0; lane < a.lanes(); ++lane) {
    const std::vector<CellWord> da = a.Dump(lane), db = b.Dump(lane);
    for (std::size_t i = 0; i < da.size(); ++i) {
      if (da[i] != db[i]) {
        const int c = static_cast<int>(i);
        return ::testing::AssertionFailure()
               << when << ": lane " << lane << ", first difference at cell " << c << " (" << c % s.x
               << "," << (c / s.x) % s.y << "," << c / (s.x * s.y) << "): " << a.name() << " "
               << Describe(da[i]) << ", " << b.name() << " " << Describe(db[i]);
      }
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

}  // namespace codi

#endif  // CODI_TESTS_ENGINE_COMPARE_H_
