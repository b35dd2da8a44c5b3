// The only file that includes Verilator headers.
#include "sim/verilator_engine.h"

#include <verilated.h>
#include <verilated_vcd_c.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "format/rtl_host_interface.h"
#include "sim/engine_checks.h"
#include "sim/single_machine_engine.h"
#include "sim/verilator_models.inc"  // generated: #include of every model's header

namespace codi {
namespace {

// Assigns v to a model port of whatever width Verilator gave it.
template <class Port, class V>
void SetPort(Port& port, V v) {
  port = static_cast<std::decay_t<Port>>(v);
}

using namespace rtl;  // the RTL's command codes

template <class Model>
class VerilatorEngine : public SingleMachineEngine {
 public:
  VerilatorEngine(const MachineParams& params, std::uint32_t power_up_seed)
      : params_(params), context_(std::make_unique<VerilatedContext>()) {
    // The models are single-threaded: a context left at its default would start a pool of
    // (cores - 1) idle worker threads per lane.
    context_->threads(1);
    if (power_up_seed != 0) {  // every register random at power-up (--x-initial unique)
      context_->randReset(2);
      context_->randSeed(static_cast<int>(power_up_seed & 0x7fffffff));
    }
    context_->traceEverOn(true);
    model_ = std::make_unique<Model>(context_.get(), "codi");
    model_->clk_i = 0;
    model_->rst_i = 1;
    model_->op_i = kOpNop;
    Tick();
    model_->rst_i = 0;
    Issue(kOpConfig, 0, ConfigWord(params_.threshold, params_.dendrite == Dendrite::kOr));
    Flush();
  }

  ~VerilatorEngine() override {
    if (trace_) trace_->close();
    model_->final();
  }

  const MachineParams& params() const override { return params_; }
  std::string name() const override { return "verilator"; }

  void Load(const Genome& genome) override {
    if (genome.size != params_.size) {
      throw std::invalid_argument("genome size " + genome.size.str() +
                                  " does not match the machine size " + params_.size.str());
    }
    for (std::size_t i = 0; i < genome.genes.size(); ++i) {
      Issue(kOpGene, static_cast<std::uint32_t>(i), genome.genes[i]);
    }
    Issue(kOpLoad, 0, 0);
    Flush();
  }

  bool Grow() override {
    Issue(kOpGrow, 0, 0);
    Flush();
    return model_->changed_o != 0;
  }

  void Signal(const std::vector<int>& inject) override {
    const int n = params_.size.cells();
    std::vector<std::uint64_t> words(static_cast<std::size_t>((n + 63) / 64), 0);
    for (int i : inject) {
      if (i < 0 || i >= n) {
        throw std::out_of_range("inject cell " + std::to_string(i) + " is outside the grid");
      }
      words[static_cast<std::size_t>(i) / 64] |= std::uint64_t{1} << (i % 64);
    }
    for (std::size_t w = 0; w < words.size(); ++w) {
      if (words[w] != 0) Issue(kOpInject, static_cast<std::uint32_t>(w), words[w]);
    }
    Issue(kOpSignal, 0, 0);
    Flush();
  }

  void SetClamp(const std::vector<int>& cells) override {
    const int n = params_.size.cells();
    std::vector<std::uint64_t> words(static_cast<std::size_t>((n + 63) / 64), 0);
    for (int i : cells) {
      CheckCell(i, n);
      words[static_cast<std::size_t>(i) / 64] |= std::uint64_t{1} << (i % 64);
    }
    for (std::size_t w = 0; w < words.size(); ++w) {
      Issue(kOpClamp, static_cast<std::uint32_t>(w), words[w]);
    }
    Flush();
  }

  // Back to back, one step per clock, as the hardware runs.
  void SignalSteps(int n) override {
    for (int i = 0; i < n; ++i) Issue(kOpSignal, 0, 0);
    Flush();
  }

  CellWord Cell(int index) const override {
    if (index < 0 || index >= params_.size.cells()) {
      throw std::out_of_range("cell " + std::to_string(index) + " is outside the grid");
    }
    model_->op_i = kOpNop;
    SetPort(model_->rd_addr_i, index);
    for (int i = 0; i < kReadLatency; ++i) Tick();
    return static_cast<CellWord>(model_->rd_word_o);
  }

  // Addresses back to back, one per clock, as the readout pipeline allows.
  std::vector<CellWord> Dump(int lane) const override {
    CheckLane(lane, 1);
    const int n = params_.size.cells();
    std::vector<CellWord> out(static_cast<std::size_t>(n));
    model_->op_i = kOpNop;
    for (int i = 0; i < n + kReadLatency - 1; ++i) {
      if (i < n) SetPort(model_->rd_addr_i, i);
      Tick();
      const int ready = i - (kReadLatency - 1);
      if (ready >= 0)
        out[static_cast<std::size_t>(ready)] = static_cast<CellWord>(model_->rd_word_o);
    }
    return out;
  }

  void StartTrace(const std::string& path) override {
    if (trace_) throw std::invalid_argument("a waveform is already being written");
    trace_ = std::make_unique<VerilatedVcdC>();
    model_->trace(trace_.get(), 99);
    trace_->open(path.c_str());
    if (!trace_->isOpen()) {
      trace_.reset();
      throw std::invalid_argument(path + ": cannot open for writing");
    }
    trace_->dump(context_->time());
  }

 private:
  // One clock: falling edge, then rising edge. Const: the model sits behind pointers, and a
  // readout clocks only the readout pipeline (every command register holds OP_NOP then).
  void Tick() const {
    model_->clk_i = 0;
    model_->eval();
    context_->timeInc(1);
    if (trace_) trace_->dump(context_->time());
    model_->clk_i = 1;
    model_->eval();
    context_->timeInc(1);
    if (trace_) trace_->dump(context_->time());
  }
  // Presents a command for one clock; it executes at the following rising edge.
  void Issue(std::uint8_t op, std::uint32_t addr, std::uint64_t data) {
    model_->op_i = op;
    SetPort(model_->addr_i, addr);
    model_->data_i = data;
    Tick();
  }
  // One idle clock, so the last command issued has executed.
  void Flush() {
    model_->op_i = kOpNop;
    Tick();
  }

  MachineParams params_;
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<VerilatedVcdC> trace_;
};

struct ModelEntry {
  Size size;
  std::unique_ptr<Engine> (*make)(const MachineParams&, std::uint32_t);
};

template <class Model>
std::unique_ptr<Engine> MakeModel(const MachineParams& p, std::uint32_t power_up_seed) {
  return std::make_unique<VerilatorEngine<Model>>(p, power_up_seed);
}

#define CODI_MODEL(X, Y, Z) {Size{X, Y, Z}, &MakeModel<Vcodi_##X##x##Y##x##Z>},
const std::vector<ModelEntry> kModels = {CODI_MODEL_LIST};
#undef CODI_MODEL
#define CODI_XMODEL(X, Y, Z) {Size{X, Y, Z}, &MakeModel<Vcodi_xinit_##X##x##Y##x##Z>},
const std::vector<ModelEntry> kPowerUpModels = {CODI_XMODEL_LIST};
#undef CODI_XMODEL

std::vector<Size> SizesOf(const std::vector<ModelEntry>& models) {
  std::vector<Size> out;
  for (const ModelEntry& m : models) out.push_back(m.size);
  return out;
}

}  // namespace

std::vector<Size> VerilatorSizes() { return SizesOf(kModels); }
std::vector<Size> VerilatorPowerUpSizes() { return SizesOf(kPowerUpModels); }

std::unique_ptr<Engine> MakeVerilatorEngine(const MachineParams& params,
                                            std::uint32_t power_up_seed) {
  const auto find = [&](const auto& models) -> std::unique_ptr<Engine> {
    for (const ModelEntry& m : models) {
      if (m.size == params.size) return m.make(params, power_up_seed);
    }
    std::string sizes;
    for (const ModelEntry& m : models) sizes += (sizes.empty() ? "" : ", ") + m.size.str();
    throw std::invalid_argument(
        std::string("the verilator engine has no ") +
        (power_up_seed ? "random power-up model" : "model") + " of size " + params.size.str() +
        " (built: " + sizes + "; add the size to " +
        (power_up_seed ? "CODI_VERILATOR_XINIT_SIZES)" : "CODI_VERILATOR_SIZES)"));
  };
  return power_up_seed ? find(kPowerUpModels) : find(kModels);
}

}  // namespace codi
