// host_initiator.h: the software a board's CPU would run, as a TLM-2.0 initiator: the
// controller loop of spec section 8 over the machine's registers (register_map.h), with the
// robot behind RobotIf. Every access is a blocking transport; the host waits out each
// transaction's annotated delay before the next (loosely timed, no quantum), and waits for
// the end of each run on the irq line.
#ifndef CODI_PLATFORM_HOST_INITIATOR_H_
#define CODI_PLATFORM_HOST_INITIATOR_H_

#include <tlm_utils/simple_initiator_socket.h>

#include <cstdint>
#include <string>
#include <systemc>
#include <tlm>

#include "format/cell.h"
#include "format/genome.h"
#include "host/io/controller_io.h"
#include "platform/robot_module.h"

namespace codi::platform {

// Register access over an initiator socket; an error response throws std::runtime_error.
class Bus {
 public:
  explicit Bus(tlm::tlm_initiator_socket<32>& socket) : socket_(socket) {}
  std::uint32_t Read(std::uint32_t addr);
  void Write(std::uint32_t addr, std::uint32_t value);
  // One access of any shape: the response status, the value read or written in *value.
  tlm::tlm_response_status Access(tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t* value,
                                  unsigned length = 4, unsigned char* byte_enable = nullptr);
  std::uint64_t transactions() const { return transactions_; }

 private:
  tlm::tlm_initiator_socket<32>& socket_;
  std::uint64_t transactions_ = 0;
};

class HostInitiator : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<HostInitiator, 32> socket;
  sc_core::sc_port<RobotIf> robot;
  sc_core::sc_in<bool> irq;
  sc_core::sc_in<bool> rst;  // the host starts when the platform's reset ends

  // Runs genome (the I/O neurons forced) as the controller of one episode with these rule
  // parameters; observer, when not null, watches it as codi replay's observer does.
  HostInitiator(sc_core::sc_module_name name, const Genome& genome, const MachineParams& machine,
                const EpisodeParams& params, EpisodeObserver* observer);

  bool finished() const { return finished_; }
  std::uint64_t samples() const { return samples_; }
  const Bus& bus() const { return bus_; }
  // Simulated time from the end of reset to the end of growth, and to the episode's end.
  sc_core::sc_time grown_at() const { return grown_at_; }
  sc_core::sc_time ended_at() const { return ended_at_; }
  const std::string& error() const { return error_; }  // what stopped the host early

 private:
  void Main();  // SC_THREAD
  void Episode();
  void RunAndWait(std::uint32_t control);
  CellWord ReadCell(int cell);

  const Genome genome_;
  const MachineParams machine_;
  const EpisodeParams params_;
  EpisodeObserver* const observer_;
  Bus bus_;
  bool finished_ = false;
  std::uint64_t samples_ = 0;
  sc_core::sc_time grown_at_, ended_at_;
  std::string error_;
};

}  // namespace codi::platform

#endif  // CODI_PLATFORM_HOST_INITIATOR_H_
