// machine_target.h: the CoDi-1Bit machine (the RTL, verilated as a SystemC module) behind a
// TLM-2.0 target: the bus bridge a board would put between its CPU and the machine.
//
// Register accesses (register_map.h) are blocking transports, loosely timed: each adds
// kAccessNs to the transaction's delay. Writes that act on the machine (config, genes, clamp
// words, runs) go into a command queue of kCommandQueueDepth entries, which a sequencer
// drains one machine command per clock, in order; a write to a full queue waits for space. A
// CELL read waits until every command before it has run, then reads through the RTL's
// readout pipeline. The inject words are held here, not in the RTL: each step of a SIGNAL
// run first sends every non-zero inject word (OP_INJECT, one clock each), then OP_SIGNAL.
// When a run ends with the queue empty, IRQ_STATUS.DONE is set, and irq is high while DONE
// and IRQ_ENABLE.DONE are.
// The bridge serves one initiator (the board's CPU): one CELL read is in flight at a time.
//
// Errors, answered in the transaction's response status, with nothing changed: an address
// outside the map (TLM_ADDRESS_ERROR_RESPONSE), an unaligned address (the same), a length or
// streaming width other than 4 (TLM_BURST_ERROR_RESPONSE), byte enables
// (TLM_BYTE_ENABLE_ERROR_RESPONSE), a write to a read-only register
// (TLM_COMMAND_ERROR_RESPONSE), a value out of range (TLM_GENERIC_ERROR_RESPONSE).
#ifndef CODI_PLATFORM_MACHINE_TARGET_H_
#define CODI_PLATFORM_MACHINE_TARGET_H_

#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <systemc>
#include <tlm>
#include <vector>

#include "format/genome.h"

namespace codi::platform {

// What the bridge counted since the start of the simulation.
struct TargetStats {
  std::uint64_t reads = 0, writes = 0, errors = 0;  // bus transactions
  std::uint64_t cycles = 0;                         // machine clock cycles
  std::uint64_t commands = 0;                       // clocks that sent a machine command
};

class MachineTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<MachineTarget, 32> socket;
  sc_core::sc_in<bool> clk;
  sc_core::sc_in<bool> rst;  // synchronous, active high: registers to their reset values
  sc_core::sc_out<bool> irq;

  // The machine's size must be one the platform was built for (PlatformSize()).
  MachineTarget(sc_core::sc_module_name name, const Size& size);
  ~MachineTarget() override;
  MachineTarget(const MachineTarget&) = delete;
  MachineTarget& operator=(const MachineTarget&) = delete;

  const TargetStats& stats() const { return stats_; }

 private:
  struct Model;  // the verilated RTL and its signals
  struct Command {
    enum Kind { kRaw, kInjectWord, kLoad, kGrow, kSignal, kRead } kind = kRaw;
    std::uint8_t op = 0;
    std::uint32_t addr = 0;  // kRaw: machine address; kInjectWord: word; kRead: cell
    std::uint64_t data = 0;
    std::uint32_t steps = 0;
    bool until_stable = false;
  };
  struct Reset {};  // thrown out of the sequencer when rst is high

  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  tlm::tlm_response_status Read(std::uint32_t addr, std::uint32_t* value, sc_core::sc_time& delay);
  tlm::tlm_response_status Write(std::uint32_t addr, std::uint32_t value, sc_core::sc_time& delay);
  void Enqueue(const Command& c, sc_core::sc_time& delay);
  void ResetRegisters();

  void Sequencer();  // SC_THREAD: one iteration per falling clock edge
  void RunQueue();
  void WaitCycle();
  void Present(std::uint8_t op, std::uint32_t addr = 0, std::uint64_t data = 0);
  void UpdateIrq();  // SC_METHOD: the only writer of irq

  const Size size_;
  const int words_;
  std::unique_ptr<Model> model_;
  TargetStats stats_;

  // Bus side.
  std::uint32_t config_, steps_, gene_addr_, irq_enable_, cycle_hi_latch_;
  std::vector<std::uint64_t> inject_shadow_, clamp_shadow_;
  // Shared by the bus side and the sequencer.
  std::deque<Command> queue_;
  bool running_ = false, done_ = false, changed_ = false;
  std::uint32_t grow_count_ = 0;
  sc_core::sc_event space_, read_done_, irq_changed_;
  std::uint32_t read_result_ = 0;
  bool read_waiting_ = false;
  std::uint64_t reset_cycle_ = 0;  // stats_.cycles when the last reset ended
  // Sequencer side.
  std::vector<std::uint64_t> inject_;
  std::uint64_t last_command_cycle_ = 0;
};

// The machine sizes the platform has a verilated model of.
std::vector<Size> PlatformSizes();

}  // namespace codi::platform

#endif  // CODI_PLATFORM_MACHINE_TARGET_H_
