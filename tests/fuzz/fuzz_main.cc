// A libFuzzer harness: CODI_FUZZ_TARGET names one entry point of fuzz_targets.h.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  codi::CODI_FUZZ_TARGET(data, size);
  return 0;
}
