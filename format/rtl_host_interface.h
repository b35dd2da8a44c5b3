// rtl_host_interface.h: the host interface of rtl/codi_machine.v as C++ constants, for the
// programs that drive the RTL (the verilator engine, the SystemC platform's bridge).
#ifndef CODI_FORMAT_RTL_HOST_INTERFACE_H_
#define CODI_FORMAT_RTL_HOST_INTERFACE_H_

#include <cstdint>

namespace codi::rtl {

// Command codes on op_i (rtl/codi_defs.vh).
enum Op : std::uint8_t {
  kOpNop = 0,
  kOpGene = 1,
  kOpInject = 2,
  kOpConfig = 3,
  kOpLoad = 4,
  kOpGrow = 5,
  kOpSignal = 6,
  kOpClamp = 7,
};

// Rising edges from an address on rd_addr_i to its word on rd_word_o.
constexpr int kReadLatency = 3;

// OP_CONFIG's data: threshold [2:0], dendrite OR [3].
constexpr std::uint64_t ConfigWord(int threshold, bool dendrite_or) {
  return static_cast<std::uint64_t>(threshold) | (dendrite_or ? 8u : 0u);
}

}  // namespace codi::rtl

#endif  // CODI_FORMAT_RTL_HOST_INTERFACE_H_
