// fuzz_targets.h: one entry point per input the program reads, for libFuzzer harnesses and for
// the regression test that replays the files under tests/regressions/. Each takes any bytes:
// a clean rejection (InputError, UsageError) is a pass; a crash, a sanitizer report, a hang or
// a broken round trip (abort) is a finding.
#ifndef CODI_TESTS_FUZZ_FUZZ_TARGETS_H_
#define CODI_TESTS_FUZZ_FUZZ_TARGETS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace codi {

struct FuzzTarget {
  const char* name;  // also the folder of its seeds and regression files
  void (*run)(const std::uint8_t* data, std::size_t size);
};

// genome, state, inject, world, params, checkpoint, sweep, cli.
const std::vector<FuzzTarget>& FuzzTargets();

void FuzzGenome(const std::uint8_t* data, std::size_t size);
void FuzzState(const std::uint8_t* data, std::size_t size);
void FuzzInject(const std::uint8_t* data, std::size_t size);
void FuzzClamp(const std::uint8_t* data, std::size_t size);
void FuzzWorld(const std::uint8_t* data, std::size_t size);
void FuzzParams(const std::uint8_t* data, std::size_t size);
void FuzzCheckpoint(const std::uint8_t* data, std::size_t size);
// A sweep folder's sweep.txt.
void FuzzSweep(const std::uint8_t* data, std::size_t size);
// The command line of every subcommand: one word per line, the first the subcommand.
void FuzzCli(const std::uint8_t* data, std::size_t size);

}  // namespace codi

#endif  // CODI_TESTS_FUZZ_FUZZ_TARGETS_H_
