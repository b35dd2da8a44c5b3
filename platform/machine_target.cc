// The platform's only file that includes Verilator headers.
#include "platform/machine_target.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "format/rtl_host_interface.h"
#include "platform/register_map.h"
#include "platform/sc_models.inc"  // generated: the SystemC model's header and its size

namespace codi::platform {
namespace {

using namespace rtl;  // the RTL's command codes and read latency

// Clocks between presenting a command and presenting a readout address that sees its effect.
constexpr std::uint64_t kReadAfterCommand = 2;

bool InWindow(std::uint32_t addr, std::uint32_t base, std::uint32_t entries, std::uint32_t stride,
              std::uint32_t* index) {
  if (addr < base || (addr - base) / stride >= entries) return false;
  *index = (addr - base) / stride;
  return true;
}

}  // namespace

struct MachineTarget::Model {
  explicit Model(sc_core::sc_in<bool>& clk)
      : rtl("rtl"),
        rst_i("rst_i"),
        op_i("op_i"),
        addr_i("addr_i"),
        data_i("data_i"),
        changed_o("changed_o"),
        rd_addr_i("rd_addr_i"),
        rd_word_o("rd_word_o") {
    rtl.clk_i(clk);
    rtl.rst_i(rst_i);
    rtl.op_i(op_i);
    rtl.addr_i(addr_i);
    rtl.data_i(data_i);
    rtl.changed_o(changed_o);
    rtl.rd_addr_i(rd_addr_i);
    rtl.rd_word_o(rd_word_o);
  }
  CODI_SC_MODEL rtl;
  sc_core::sc_signal<bool> rst_i;
  sc_core::sc_signal<std::uint32_t> op_i, addr_i;
  sc_core::sc_signal<std::uint64_t> data_i;
  sc_core::sc_signal<bool> changed_o;
  sc_core::sc_signal<std::uint32_t> rd_addr_i, rd_word_o;
};

std::vector<Size> PlatformSizes() { return {Size{CODI_SC_X, CODI_SC_Y, CODI_SC_Z}}; }

MachineTarget::MachineTarget(sc_core::sc_module_name name, const Size& size)
    : sc_core::sc_module(name),
      socket("socket"),
      clk("clk"),
      rst("rst"),
      irq("irq"),
      size_(size),
      words_((size.cells() + 63) / 64) {
  if (size != PlatformSizes().front()) {
    throw std::invalid_argument("the platform has a model of " + PlatformSizes().front().str() +
                                " machines, not " + size.str());
  }
  model_ = std::make_unique<Model>(clk);
  socket.register_b_transport(this, &MachineTarget::b_transport);
  ResetRegisters();
  SC_HAS_PROCESS(MachineTarget);
  SC_THREAD(Sequencer);
  sensitive << clk.neg();
  dont_initialize();
  SC_METHOD(UpdateIrq);
  sensitive << irq_changed_;
}

MachineTarget::~MachineTarget() = default;

void MachineTarget::ResetRegisters() {
  config_ = kResetConfig;
  steps_ = kResetSteps;
  gene_addr_ = 0;
  irq_enable_ = 0;
  cycle_hi_latch_ = 0;
  inject_shadow_.assign(static_cast<std::size_t>(words_), 0);
  clamp_shadow_.assign(static_cast<std::size_t>(words_), 0);
  inject_.assign(static_cast<std::size_t>(words_), 0);
  running_ = done_ = changed_ = false;
  grow_count_ = 0;
  irq_changed_.notify(sc_core::SC_ZERO_TIME);
}

void MachineTarget::UpdateIrq() { irq.write(done_ && (irq_enable_ & kIrqDone) != 0); }

// ---- bus side ----

void MachineTarget::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  delay += sc_core::sc_time(kAccessNs, sc_core::SC_NS);
  tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  const std::uint64_t addr64 = trans.get_address();
  const tlm::tlm_command cmd = trans.get_command();
  if (trans.get_byte_enable_ptr() != nullptr) {
    status = tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  } else if (trans.get_data_length() != 4 || trans.get_streaming_width() != 4) {
    status = tlm::TLM_BURST_ERROR_RESPONSE;
  } else if (addr64 % 4 != 0 || addr64 > 0xffffffffu) {
    status = tlm::TLM_ADDRESS_ERROR_RESPONSE;
  } else if (cmd == tlm::TLM_READ_COMMAND) {
    std::uint32_t v = 0;
    status = Read(static_cast<std::uint32_t>(addr64), &v, delay);
    if (status == tlm::TLM_OK_RESPONSE) std::memcpy(trans.get_data_ptr(), &v, 4);
  } else if (cmd == tlm::TLM_WRITE_COMMAND) {
    std::uint32_t v = 0;
    std::memcpy(&v, trans.get_data_ptr(), 4);
    status = Write(static_cast<std::uint32_t>(addr64), v, delay);
  }
  if (cmd == tlm::TLM_READ_COMMAND) ++stats_.reads;
  if (cmd == tlm::TLM_WRITE_COMMAND) ++stats_.writes;
  if (status != tlm::TLM_OK_RESPONSE) ++stats_.errors;
  trans.set_response_status(status);
}

tlm::tlm_response_status MachineTarget::Read(std::uint32_t addr, std::uint32_t* value,
                                             sc_core::sc_time& delay) {
  std::uint32_t w = 0;
  const bool busy = running_ || !queue_.empty();
  switch (addr) {
    case kRegId:
      *value = kIdValue;
      return tlm::TLM_OK_RESPONSE;
    case kRegGeometry:
      *value = static_cast<std::uint32_t>(size_.x) | static_cast<std::uint32_t>(size_.y) << 8 |
               static_cast<std::uint32_t>(size_.z) << 16;
      return tlm::TLM_OK_RESPONSE;
    case kRegConfig:
      *value = config_;
      return tlm::TLM_OK_RESPONSE;
    case kRegSteps:
      *value = steps_;
      return tlm::TLM_OK_RESPONSE;
    case kRegControl:
      *value = 0;
      return tlm::TLM_OK_RESPONSE;
    case kRegStatus:
      *value =
          (busy ? kStatusBusy : 0) | (changed_ ? kStatusChanged : 0) | (done_ ? kStatusDone : 0);
      return tlm::TLM_OK_RESPONSE;
    case kRegIrqEnable:
      *value = irq_enable_;
      return tlm::TLM_OK_RESPONSE;
    case kRegIrqStatus:
      *value = done_ ? kIrqDone : 0;
      return tlm::TLM_OK_RESPONSE;
    case kRegGrowCount:
      *value = grow_count_;
      return tlm::TLM_OK_RESPONSE;
    case kRegCycleLo:
      *value = static_cast<std::uint32_t>(stats_.cycles - reset_cycle_);
      cycle_hi_latch_ = static_cast<std::uint32_t>((stats_.cycles - reset_cycle_) >> 32);
      return tlm::TLM_OK_RESPONSE;
    case kRegCycleHi:
      *value = cycle_hi_latch_;
      return tlm::TLM_OK_RESPONSE;
    case kRegGeneAddr:
      *value = gene_addr_;
      return tlm::TLM_OK_RESPONSE;
    case kRegGeneData:
      *value = 0;
      return tlm::TLM_OK_RESPONSE;
    default:
      break;
  }
  const std::uint32_t words = static_cast<std::uint32_t>(words_);
  if (InWindow(addr, kInjectBase, words, kWordStride, &w)) {
    const std::uint64_t v = inject_shadow_[w];
    *value = static_cast<std::uint32_t>((addr - kInjectBase) % kWordStride ? v >> 32 : v);
    return tlm::TLM_OK_RESPONSE;
  }
  if (InWindow(addr, kClampBase, words, kWordStride, &w)) {
    const std::uint64_t v = clamp_shadow_[w];
    *value = static_cast<std::uint32_t>((addr - kClampBase) % kWordStride ? v >> 32 : v);
    return tlm::TLM_OK_RESPONSE;
  }
  if (InWindow(addr, kCellBase, static_cast<std::uint32_t>(size_.cells()), 4, &w)) {
    Command c;
    c.kind = Command::kRead;
    c.addr = w;
    read_waiting_ = true;
    Enqueue(c, delay);
    wait(read_done_);
    *value = read_result_;
    return tlm::TLM_OK_RESPONSE;
  }
  return tlm::TLM_ADDRESS_ERROR_RESPONSE;
}

tlm::tlm_response_status MachineTarget::Write(std::uint32_t addr, std::uint32_t value,
                                              sc_core::sc_time& delay) {
  Command c;
  switch (addr) {
    case kRegId:
    case kRegGeometry:
    case kRegStatus:
    case kRegGrowCount:
    case kRegCycleLo:
    case kRegCycleHi:
      return tlm::TLM_COMMAND_ERROR_RESPONSE;
    case kRegConfig:
      if ((value & ~0xfu) != 0 || (value & 7u) > 6) return tlm::TLM_GENERIC_ERROR_RESPONSE;
      config_ = value;
      c.op = kOpConfig;
      c.data = value;
      Enqueue(c, delay);
      return tlm::TLM_OK_RESPONSE;
    case kRegSteps:
      steps_ = value;
      return tlm::TLM_OK_RESPONSE;
    case kRegControl: {
      const std::uint32_t run = value & kControlCommand;
      if ((value & ~(kControlCommand | kControlUntilStable)) != 0 || run == 0 ||
          ((value & kControlUntilStable) != 0 && run != kControlGrow)) {
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
      }
      c.kind = run == kControlLoad   ? Command::kLoad
               : run == kControlGrow ? Command::kGrow
                                     : Command::kSignal;
      c.steps = steps_;
      c.until_stable = (value & kControlUntilStable) != 0;
      if (c.kind == Command::kLoad) {
        inject_shadow_.assign(inject_shadow_.size(), 0);
        clamp_shadow_.assign(clamp_shadow_.size(), 0);
      }
      done_ = false;
      irq_changed_.notify(sc_core::SC_ZERO_TIME);
      Enqueue(c, delay);
      return tlm::TLM_OK_RESPONSE;
    }
    case kRegIrqEnable:
      if ((value & ~kIrqDone) != 0) return tlm::TLM_GENERIC_ERROR_RESPONSE;
      irq_enable_ = value;
      irq_changed_.notify(sc_core::SC_ZERO_TIME);
      return tlm::TLM_OK_RESPONSE;
    case kRegIrqStatus:
      if ((value & ~kIrqDone) != 0) return tlm::TLM_GENERIC_ERROR_RESPONSE;
      if ((value & kIrqDone) != 0) done_ = false;
      irq_changed_.notify(sc_core::SC_ZERO_TIME);
      return tlm::TLM_OK_RESPONSE;
    case kRegGeneAddr:
      if (value >= static_cast<std::uint32_t>(size_.cells())) {
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
      }
      gene_addr_ = value;
      return tlm::TLM_OK_RESPONSE;
    case kRegGeneData:
      if ((value & ~0xffu) != 0 || gene_addr_ >= static_cast<std::uint32_t>(size_.cells())) {
        return tlm::TLM_GENERIC_ERROR_RESPONSE;
      }
      c.op = kOpGene;
      c.addr = gene_addr_++;
      c.data = value;
      Enqueue(c, delay);
      return tlm::TLM_OK_RESPONSE;
    default:
      break;
  }
  std::uint32_t w = 0;
  const std::uint32_t words = static_cast<std::uint32_t>(words_);
  const bool inject = InWindow(addr, kInjectBase, words, kWordStride, &w);
  const bool clamp = !inject && InWindow(addr, kClampBase, words, kWordStride, &w);
  if (inject || clamp) {
    // Bits past the grid's last cell read as 0.
    const int used = size_.cells() - 64 * static_cast<int>(w);
    const std::uint64_t mask = used >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << used) - 1;
    const bool high = (addr - (inject ? kInjectBase : kClampBase)) % kWordStride != 0;
    std::uint64_t& shadow = (inject ? inject_shadow_ : clamp_shadow_)[w];
    shadow = high ? (shadow & 0xffffffffu) | std::uint64_t{value} << 32
                  : (shadow & ~std::uint64_t{0xffffffffu}) | value;
    shadow &= mask;
    if (inject) {
      c.kind = Command::kInjectWord;
      c.addr = w;
      c.data = shadow;
      Enqueue(c, delay);
    } else if (high) {
      c.op = kOpClamp;
      c.addr = w;
      c.data = shadow;
      Enqueue(c, delay);
    }
    return tlm::TLM_OK_RESPONSE;
  }
  if (InWindow(addr, kCellBase, static_cast<std::uint32_t>(size_.cells()), 4, &w)) {
    return tlm::TLM_COMMAND_ERROR_RESPONSE;
  }
  return tlm::TLM_ADDRESS_ERROR_RESPONSE;
}

void MachineTarget::Enqueue(const Command& c, sc_core::sc_time& delay) {
  if (queue_.size() >= static_cast<std::size_t>(kCommandQueueDepth) || c.kind == Command::kRead) {
    // The bus stalls: take the time annotated so far, then wait.
    wait(delay);
    delay = sc_core::SC_ZERO_TIME;
    while (queue_.size() >= static_cast<std::size_t>(kCommandQueueDepth)) wait(space_);
  }
  queue_.push_back(c);
}

// ---- sequencer ----

void MachineTarget::WaitCycle() {
  wait();  // the next falling edge
  ++stats_.cycles;
  if (rst.read()) throw Reset{};
}

void MachineTarget::Present(std::uint8_t op, std::uint32_t addr, std::uint64_t data) {
  model_->op_i.write(op);
  model_->addr_i.write(addr);
  model_->data_i.write(data);
  if (op != kOpNop) {
    last_command_cycle_ = stats_.cycles;
    ++stats_.commands;
  }
}

void MachineTarget::Sequencer() {
  for (;;) {
    try {
      ++stats_.cycles;  // the falling edge that started this process, or ended the reset
      if (rst.read()) throw Reset{};
      model_->rst_i.write(false);
      RunQueue();
    } catch (const Reset&) {
      // Commands not yet run are dropped; a read waiting for one answers 0.
      queue_.clear();
      ResetRegisters();
      space_.notify(sc_core::SC_ZERO_TIME);
      read_result_ = 0;
      if (read_waiting_) read_done_.notify(sc_core::SC_ZERO_TIME);
      read_waiting_ = false;
      reset_cycle_ = stats_.cycles;
      model_->rst_i.write(true);
      Present(kOpNop);
      do {
        wait();
      } while (rst.read());
    }
  }
}

void MachineTarget::RunQueue() {
  for (;;) {
    if (queue_.empty()) {
      if (running_) {
        running_ = false;
        done_ = true;
        irq_changed_.notify(sc_core::SC_ZERO_TIME);
      }
      Present(kOpNop);
      WaitCycle();
      continue;
    }
    const Command c = queue_.front();
    queue_.pop_front();
    space_.notify(sc_core::SC_ZERO_TIME);
    switch (c.kind) {
      case Command::kInjectWord:
        inject_[c.addr] = c.data;
        break;  // takes no clock
      case Command::kRaw:
        Present(c.op, c.addr, c.data);
        WaitCycle();
        break;
      case Command::kLoad:
        running_ = true;
        inject_.assign(inject_.size(), 0);
        Present(kOpLoad);
        WaitCycle();
        changed_ = false;
        break;
      case Command::kGrow:
        running_ = true;
        grow_count_ = 0;
        for (std::uint32_t k = 0; k < c.steps; ++k) {
          Present(kOpGrow);
          WaitCycle();
          Present(kOpNop);
          WaitCycle();
          changed_ = model_->changed_o.read();  // the step ran at the rising edge just past
          ++grow_count_;
          if (c.until_stable && !changed_) break;
        }
        break;
      case Command::kSignal:
        running_ = true;
        for (std::uint32_t k = 0; k < c.steps; ++k) {
          for (std::size_t w = 0; w < inject_.size(); ++w) {
            if (inject_[w] == 0) continue;
            Present(kOpInject, static_cast<std::uint32_t>(w), inject_[w]);
            WaitCycle();
          }
          Present(kOpSignal);
          WaitCycle();
        }
        break;
      case Command::kRead:
        Present(kOpNop);
        while (stats_.cycles < last_command_cycle_ + kReadAfterCommand) WaitCycle();
        model_->rd_addr_i.write(c.addr);
        for (int i = 0; i < kReadLatency; ++i) WaitCycle();
        read_result_ = model_->rd_word_o.read();
        read_waiting_ = false;
        read_done_.notify(sc_core::SC_ZERO_TIME);
        break;
    }
  }
}

}  // namespace codi::platform
