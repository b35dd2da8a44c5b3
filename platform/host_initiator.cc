#include "platform/host_initiator.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "format/cell.h"
#include "format/rtl_host_interface.h"
#include "platform/register_map.h"

namespace codi::platform {

tlm::tlm_response_status Bus::Access(tlm::tlm_command cmd, std::uint64_t addr, std::uint32_t* value,
                                     unsigned length, unsigned char* byte_enable) {
  std::array<unsigned char, 16> data{};
  std::memcpy(data.data(), value, std::min<std::size_t>(length, 4));
  tlm::tlm_generic_payload t;
  t.set_command(cmd);
  t.set_address(addr);
  t.set_data_ptr(data.data());
  t.set_data_length(std::min<unsigned>(length, 16));
  t.set_streaming_width(std::min<unsigned>(length, 16));
  t.set_byte_enable_ptr(byte_enable);
  t.set_byte_enable_length(byte_enable ? length : 0);
  t.set_dmi_allowed(false);
  t.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  socket_->b_transport(t, delay);
  ++transactions_;
  sc_core::wait(delay);
  if (cmd == tlm::TLM_READ_COMMAND && t.is_response_ok()) std::memcpy(value, data.data(), 4);
  return t.get_response_status();
}

// Throws "bus read at 0x000010: TLM_ADDRESS_ERROR_RESPONSE" unless status is OK.
void Check(tlm::tlm_response_status status, const char* access, std::uint32_t addr) {
  if (status == tlm::TLM_OK_RESPONSE) return;
  tlm::tlm_generic_payload t;
  t.set_response_status(status);
  char where[16];
  std::snprintf(where, sizeof where, "0x%06x", addr);
  throw std::runtime_error(std::string("bus ") + access + " at " + where + ": " +
                           t.get_response_string());
}

std::uint32_t Bus::Read(std::uint32_t addr) {
  std::uint32_t v = 0;
  Check(Access(tlm::TLM_READ_COMMAND, addr, &v), "read", addr);
  return v;
}

void Bus::Write(std::uint32_t addr, std::uint32_t value) {
  Check(Access(tlm::TLM_WRITE_COMMAND, addr, &value), "write", addr);
}

HostInitiator::HostInitiator(sc_core::sc_module_name name, const Genome& genome,
                             const MachineParams& machine, const EpisodeParams& params,
                             EpisodeObserver* observer)
    : sc_core::sc_module(name),
      socket("socket"),
      robot("robot"),
      irq("irq"),
      rst("rst"),
      genome_(genome),
      machine_(machine),
      params_(params),
      observer_(observer),
      bus_(socket) {
  SC_HAS_PROCESS(HostInitiator);
  SC_THREAD(Main);
  // The observer writes files and keeps records on this thread's stack.
  set_stack_size(16 << 20);
}

void HostInitiator::Main() {
  while (rst.read()) wait(rst.negedge_event());
  try {
    Episode();
  } catch (const std::exception& e) {
    error_ = e.what();
  }
  finished_ = true;
  ended_at_ = sc_core::sc_time_stamp();
  sc_core::sc_stop();
}

void HostInitiator::RunAndWait(std::uint32_t control) {
  bus_.Write(kRegControl, control);
  while (!irq.read()) wait(irq.posedge_event());
  bus_.Write(kRegIrqStatus, kIrqDone);
}

CellWord HostInitiator::ReadCell(int cell) {
  return static_cast<CellWord>(bus_.Read(kCellBase + 4 * static_cast<std::uint32_t>(cell)));
}

void HostInitiator::Episode() {
  const Size size = kControllerSize;
  if (bus_.Read(kRegId) != kIdValue) throw std::runtime_error("no CoDi machine on the bus");
  const std::uint32_t geometry = bus_.Read(kRegGeometry);
  if (Size{static_cast<int>(geometry & 0xff), static_cast<int>(geometry >> 8 & 0xff),
           static_cast<int>(geometry >> 16 & 0xff)} != size) {
    throw std::runtime_error("the machine on the bus is not " + size.str());
  }
  bus_.Write(kRegIrqEnable, kIrqDone);
  bus_.Write(kRegConfig, static_cast<std::uint32_t>(rtl::ConfigWord(
                             machine_.threshold, machine_.dendrite == Dendrite::kOr)));
  const Genome forced = ForceIoNeurons(genome_);
  bus_.Write(kRegGeneAddr, 0);
  for (std::uint8_t gene : forced.genes) bus_.Write(kRegGeneData, gene);
  RunAndWait(kControlLoad);
  bus_.Write(kRegSteps, static_cast<std::uint32_t>(size.cells() + 2));
  RunAndWait(kControlGrow | kControlUntilStable);
  if (bus_.Read(kRegStatus) & kStatusChanged) throw std::logic_error("growth did not complete");
  grown_at_ = sc_core::sc_time_stamp();

  std::vector<int> neurons;
  if (observer_) {
    for (int i = 0; i < size.cells(); ++i) {
      if (CellTypeOf(ReadCell(i)) == kNeuron) neurons.push_back(i);
    }
    observer_->Grown(neurons);
  }
  bus_.Write(kRegSteps, static_cast<std::uint32_t>(params_.settle));
  const std::size_t words = static_cast<std::size_t>((size.cells() + 63) / 64);
  std::vector<std::uint64_t> inject(words, 0), written(words, 0);  // LOAD cleared the words
  SampleRecord record;
  for (;;) {
    const robot::Pose pose = robot->pose();
    const std::array<int, 4> v = robot->Sense();
    std::fill(inject.begin(), inject.end(), 0);
    for (int slot = 0; slot < 4; ++slot) {
      const int s = ScaleSensor(v[static_cast<std::size_t>(slot)]);
      record.scaled[static_cast<std::size_t>(slot)] = s;
      if (params_.coding == InputCoding::kBinary && s <= params_.binary_threshold) continue;
      const int level = params_.coding == InputCoding::kBinary ? 1 : RegionLevel(s);
      for (int k : RegionCells(slot, level)) {
        inject[static_cast<std::size_t>(k / 64)] |= std::uint64_t{1} << (k % 64);
      }
    }
    // Only the halves that changed since the last sample.
    for (std::size_t w = 0; w < words; ++w) {
      const std::uint32_t base = kInjectBase + kWordStride * static_cast<std::uint32_t>(w);
      if (static_cast<std::uint32_t>(inject[w]) != static_cast<std::uint32_t>(written[w])) {
        bus_.Write(base, static_cast<std::uint32_t>(inject[w]));
      }
      if (inject[w] >> 32 != written[w] >> 32) {
        bus_.Write(base + 4, static_cast<std::uint32_t>(inject[w] >> 32));
      }
      written[w] = inject[w];
    }
    RunAndWait(kControlSignal);
    CellWord left = 0, right = 0;
    if (observer_) {  // every neuron; the outputs are neurons (ForceIoNeurons)
      record.acc.clear();
      for (int cell : neurons) {
        const CellWord w = ReadCell(cell);
        record.acc.push_back(CellAccOf(w));
        if (cell == LeftOutput()) left = w;
        if (cell == RightOutput()) right = w;
      }
    } else {
      left = ReadCell(LeftOutput());
      right = ReadCell(RightOutput());
    }
    if (observer_) {
      record.pose = pose;
      record.outputs = {CellAccOf(left), CellAccOf(right)};
      record.speeds = {MotorSpeed(left), MotorSpeed(right)};
      observer_->Sample(record);
    }
    ++samples_;
    if (robot->Drive(MotorSpeed(left), MotorSpeed(right))) break;
  }
  if (observer_) observer_->Ended(robot->pose());
}

}  // namespace codi::platform
