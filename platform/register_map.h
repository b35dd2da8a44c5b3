// register_map.h: the machine's 32-bit register interface on the platform's bus, the way a
// board's CPU sees it. Byte offsets; every register is one aligned 32-bit word. The README's
// "SystemC virtual platform" section gives the same map as a table.
#ifndef CODI_PLATFORM_REGISTER_MAP_H_
#define CODI_PLATFORM_REGISTER_MAP_H_

#include <cstdint>

#include "format/cell.h"

namespace codi::platform {

// Fixed registers.
constexpr std::uint32_t kRegId = 0x0000;         // RO  kIdValue
constexpr std::uint32_t kRegGeometry = 0x0004;   // RO  X [7:0], Y [15:8], Z [23:16]
constexpr std::uint32_t kRegConfig = 0x0008;     // RW  threshold [2:0], dendrite OR [3]
constexpr std::uint32_t kRegSteps = 0x000C;      // RW  steps of the next GROW or SIGNAL run
constexpr std::uint32_t kRegControl = 0x0010;    // WO  starts a run (kControl*), reads 0
constexpr std::uint32_t kRegStatus = 0x0014;     // RO  kStatus* bits
constexpr std::uint32_t kRegIrqEnable = 0x0018;  // RW  kIrqDone: raise irq when DONE is set
constexpr std::uint32_t kRegIrqStatus = 0x001C;  // RW1C kIrqDone: a run ended, queue empty
constexpr std::uint32_t kRegGrowCount = 0x0020;  // RO  growth steps of the last GROW run
constexpr std::uint32_t kRegCycleLo = 0x0024;    // RO  clock cycles since reset, bits 31:0
constexpr std::uint32_t kRegCycleHi = 0x0028;    // RO  bits 63:32 (latched by reading LO)
constexpr std::uint32_t kRegGeneAddr = 0x0030;   // RW  cell of the next GENE_DATA write
constexpr std::uint32_t kRegGeneData = 0x0034;   // WO  gene byte [7:0]; GENE_ADDR += 1

// Windows of one entry per 64-cell word w (bit j is cell 64 w + j): LO at +0, HI at +4.
constexpr std::uint32_t kInjectBase = 0x10000;  // RW  inject bits, given to every SIGNAL step
constexpr std::uint32_t kClampBase = 0x20000;   // RW  clamp bits; writing HI sends the word
constexpr std::uint32_t kWordStride = 8;
// One entry per cell i at kCellBase + 4 i.
constexpr std::uint32_t kCellBase = 0x100000;  // RO  the cell's canonical word [9:0]

constexpr std::uint32_t kIdValue = 0x434F4449;  // "CODI"

// CONTROL: the run to start.
constexpr std::uint32_t kControlCommand = 0x3;       // field [1:0]
constexpr std::uint32_t kControlLoad = 0x1;          // step 0: every cell from its gene
constexpr std::uint32_t kControlGrow = 0x2;          // STEPS growth steps
constexpr std::uint32_t kControlSignal = 0x3;        // STEPS signaling steps with the inject bits
constexpr std::uint32_t kControlUntilStable = 0x10;  // GROW: stop after a step with no change

// STATUS.
constexpr std::uint32_t kStatusBusy = 0x1;     // a run or a queued command is not done
constexpr std::uint32_t kStatusChanged = 0x2;  // the last growth step changed some cell
constexpr std::uint32_t kStatusDone = 0x4;     // IRQ_STATUS.DONE

constexpr std::uint32_t kIrqDone = 0x1;

// Reset values of the RW registers.
// The default threshold, dendrite XOR.
constexpr std::uint32_t kResetConfig = static_cast<std::uint32_t>(kDefaultThreshold);
constexpr std::uint32_t kResetSteps = 0x1;

// Timing. The machine's clock, and the time each bus access adds (annotated in the
// transaction's delay; a CELL read also waits for the readout pipeline and for every command
// queued before it).
constexpr double kClockNs = 10.0;       // 100 MHz
constexpr double kAccessNs = 20.0;      // two cycles of a 100 MHz 32-bit bus
constexpr int kCommandQueueDepth = 64;  // commands waiting; a write to a full queue waits

}  // namespace codi::platform

#endif  // CODI_PLATFORM_REGISTER_MAP_H_
