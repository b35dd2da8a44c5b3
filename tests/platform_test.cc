// The SystemC platform's register interface: reset values, read-only registers, error
// responses, the irq, and the machine behind it in lock-step with the reference engine.
// SystemC elaborates one design per process, so the tests run inside one SC_THREAD of one
// bench (sc_main below); each test starts from a reset of the bench.
#include "platform/platform.h"

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "common/random.h"
#include "format/random_genome.h"
#include "platform/host_initiator.h"
#include "platform/machine_target.h"
#include "platform/register_map.h"
#include "sim/engine_factory.h"
#include "sim/single_machine_engine.h"
#include "tests/engine_compare.h"

namespace codi::platform {
namespace {

constexpr Size kSize{5, 5, 5};

class Bench : public sc_core::sc_module {
 public:
  explicit Bench(sc_core::sc_module_name name)
      : sc_core::sc_module(name),
        clk("clk", sc_core::sc_time(kClockNs, sc_core::SC_NS)),
        rst("rst", true),
        irq("irq"),
        machine("machine", kSize),
        socket("socket"),
        bus(socket) {
    machine.clk(clk);
    machine.rst(rst);
    machine.irq(irq);
    socket.bind(machine.socket);
    SC_HAS_PROCESS(Bench);
    SC_THREAD(Main);
    set_stack_size(64 << 20);
  }

  // Three cycles of reset, then the first cycle after it.
  void Reset() {
    rst.write(true);
    for (int i = 0; i < 3; ++i) wait(clk.negedge_event());
    rst.write(false);
    wait(clk.negedge_event());
  }

  sc_core::sc_clock clk;
  sc_core::sc_signal<bool> rst, irq;
  MachineTarget machine;
  tlm_utils::simple_initiator_socket<Bench, 32> socket;
  Bus bus;
  int result = 1;

 private:
  void Main() {
    result = RUN_ALL_TESTS();
    sc_core::sc_stop();
  }
};

Bench* bench = nullptr;

class Platform : public ::testing::Test {
 protected:
  void SetUp() override { bench->Reset(); }
  Bus& bus() { return bench->bus; }
  tlm::tlm_response_status Write(std::uint64_t addr, std::uint32_t v) {
    return bus().Access(tlm::TLM_WRITE_COMMAND, addr, &v);
  }
  tlm::tlm_response_status Read(std::uint64_t addr, std::uint32_t* v) {
    return bus().Access(tlm::TLM_READ_COMMAND, addr, v);
  }
};

// The machine as an Engine, over the bus: so the lock-step helpers of the engine tests apply.
class BusEngine : public SingleMachineEngine {
 public:
  BusEngine(Bus* bus, const MachineParams& p) : bus_(bus), params_(p) {
    bus_->Write(kRegConfig,
                static_cast<std::uint32_t>(p.threshold) | (p.dendrite == Dendrite::kOr ? 8u : 0u));
  }
  const MachineParams& params() const override { return params_; }
  std::string name() const override { return "platform"; }
  void Load(const Genome& genome) override {
    bus_->Write(kRegGeneAddr, 0);
    for (std::uint8_t g : genome.genes) bus_->Write(kRegGeneData, g);
    Run(kControlLoad, 0);
  }
  bool Grow() override {
    Run(kControlGrow, 1);
    return (bus_->Read(kRegStatus) & kStatusChanged) != 0;
  }
  void Signal(const std::vector<int>& inject) override { SignalRun(inject, 1); }
  void SignalSteps(int n) override { SignalRun({}, n); }
  // n steps in one run, every one with the inject bits of these cells.
  void SignalRun(const std::vector<int>& inject, int n) {
    std::vector<std::uint64_t> words(2, 0);
    for (int c : inject) words[static_cast<std::size_t>(c / 64)] |= std::uint64_t{1} << (c % 64);
    WriteWords(kInjectBase, words);
    Run(kControlSignal, static_cast<std::uint32_t>(n));
  }
  void SetClamp(const std::vector<int>& cells) override {
    std::vector<std::uint64_t> words(2, 0);
    for (int c : cells) words[static_cast<std::size_t>(c / 64)] |= std::uint64_t{1} << (c % 64);
    WriteWords(kClampBase, words);
  }
  CellWord Cell(int index) const override {
    return static_cast<CellWord>(bus_->Read(kCellBase + 4 * static_cast<std::uint32_t>(index)));
  }

 private:
  void WriteWords(std::uint32_t base, const std::vector<std::uint64_t>& words) {
    for (std::size_t w = 0; w < words.size(); ++w) {
      bus_->Write(base + kWordStride * static_cast<std::uint32_t>(w),
                  static_cast<std::uint32_t>(words[w]));
      bus_->Write(base + kWordStride * static_cast<std::uint32_t>(w) + 4,
                  static_cast<std::uint32_t>(words[w] >> 32));
    }
  }
  // Starts a run and polls STATUS until it is no longer busy.
  void Run(std::uint32_t control, std::uint32_t steps) {
    if (control != kControlLoad) bus_->Write(kRegSteps, steps);
    bus_->Write(kRegControl, control);
    while (bus_->Read(kRegStatus) & kStatusBusy) {
    }
  }
  Bus* bus_;
  MachineParams params_;
};

TEST_F(Platform, RegistersHoldTheirResetValues) {
  EXPECT_EQ(bus().Read(kRegId), kIdValue);
  EXPECT_EQ(bus().Read(kRegGeometry), 0x050505u);
  EXPECT_EQ(bus().Read(kRegConfig), kResetConfig);
  EXPECT_EQ(bus().Read(kRegSteps), kResetSteps);
  EXPECT_EQ(bus().Read(kRegControl), 0u);
  EXPECT_EQ(bus().Read(kRegStatus), 0u);
  EXPECT_EQ(bus().Read(kRegIrqEnable), 0u);
  EXPECT_EQ(bus().Read(kRegIrqStatus), 0u);
  EXPECT_EQ(bus().Read(kRegGrowCount), 0u);
  EXPECT_EQ(bus().Read(kRegGeneAddr), 0u);
  for (std::uint32_t a : {kInjectBase, kInjectBase + 4, kInjectBase + 8, kInjectBase + 12,
                          kClampBase, kClampBase + 12}) {
    EXPECT_EQ(bus().Read(a), 0u) << a;
  }
  EXPECT_FALSE(bench->irq.read());
  // Changed registers return to them on reset.
  bus().Write(kRegConfig, 0xD);
  bus().Write(kRegSteps, 77);
  bus().Write(kRegIrqEnable, kIrqDone);
  bus().Write(kRegGeneAddr, 100);
  bus().Write(kInjectBase + 4, 0x1234);
  bus().Write(kClampBase, 0x55);
  EXPECT_EQ(bus().Read(kRegConfig), 0xDu);
  EXPECT_EQ(bus().Read(kRegSteps), 77u);
  EXPECT_EQ(bus().Read(kInjectBase + 4), 0x1234u);
  bench->Reset();
  EXPECT_EQ(bus().Read(kRegConfig), kResetConfig);
  EXPECT_EQ(bus().Read(kRegSteps), kResetSteps);
  EXPECT_EQ(bus().Read(kRegIrqEnable), 0u);
  EXPECT_EQ(bus().Read(kRegGeneAddr), 0u);
  EXPECT_EQ(bus().Read(kInjectBase + 4), 0u);
  EXPECT_EQ(bus().Read(kClampBase), 0u);
}

TEST_F(Platform, TheCycleCounterCountsClocksSinceReset) {
  const std::uint32_t a = bus().Read(kRegCycleLo);
  EXPECT_EQ(bus().Read(kRegCycleHi), 0u);
  wait(sc_core::sc_time(1000 * kClockNs, sc_core::SC_NS));
  const std::uint32_t b = bus().Read(kRegCycleLo);
  // 1000 clocks and the two reads' bus time (kAccessNs each), within a clock.
  const double expect = 1000 + kAccessNs / kClockNs;
  EXPECT_NEAR(static_cast<double>(b - a), expect, 1.0);
  EXPECT_LT(a, 10u);
}

TEST_F(Platform, ReadOnlyRegistersRefuseWritesAndKeepTheirValue) {
  for (std::uint32_t a : {kRegId, kRegGeometry, kRegStatus, kRegGrowCount, kRegCycleLo, kRegCycleHi,
                          kCellBase, kCellBase + 4 * 124}) {
    EXPECT_EQ(Write(a, 0xffffffffu), tlm::TLM_COMMAND_ERROR_RESPONSE) << a;
  }
  EXPECT_EQ(bus().Read(kRegId), kIdValue);
  EXPECT_EQ(bus().Read(kRegGeometry), 0x050505u);
  EXPECT_EQ(bus().Read(kRegStatus), 0u);
  EXPECT_EQ(bus().Read(kRegGrowCount), 0u);
}

TEST_F(Platform, BadAccessesGetAnErrorResponseAndChangeNothing) {
  const std::uint64_t errors = bench->machine.stats().errors;
  std::uint32_t v = 0;
  // Outside the map: between registers, past the last word and cell, above 32 bits.
  for (std::uint64_t a : {std::uint64_t{0x2c}, std::uint64_t{0x40}, std::uint64_t{kInjectBase + 16},
                          std::uint64_t{kClampBase + 16}, std::uint64_t{kCellBase + 4 * 125},
                          std::uint64_t{0xfffffffc}, std::uint64_t{0x100000000}}) {
    EXPECT_EQ(Read(a, &v), tlm::TLM_ADDRESS_ERROR_RESPONSE) << a;
    EXPECT_EQ(Write(a, 1), tlm::TLM_ADDRESS_ERROR_RESPONSE) << a;
  }
  EXPECT_EQ(Read(kRegConfig + 2, &v), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(Write(kRegSteps + 1, 5), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  // Accesses of the wrong size.
  for (unsigned length : {1u, 2u, 8u, 16u}) {
    EXPECT_EQ(bus().Access(tlm::TLM_READ_COMMAND, kRegId, &v, length),
              tlm::TLM_BURST_ERROR_RESPONSE)
        << length;
    EXPECT_EQ(bus().Access(tlm::TLM_WRITE_COMMAND, kRegSteps, &v, length),
              tlm::TLM_BURST_ERROR_RESPONSE)
        << length;
  }
  unsigned char enables[4] = {0xff, 0xff, 0, 0};
  v = 9;
  EXPECT_EQ(bus().Access(tlm::TLM_WRITE_COMMAND, kRegSteps, &v, 4, enables),
            tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  // Values out of range.
  for (auto [addr, value] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
           {kRegConfig, 7},                                      // threshold 7
           {kRegConfig, 0x12},                                   // a reserved bit
           {kRegControl, 0},                                     // no command
           {kRegControl, kControlSignal | kControlUntilStable},  // until-stable is for GROW
           {kRegControl, 0x100},
           {kRegIrqEnable, 2},
           {kRegIrqStatus, 4},
           {kRegGeneAddr, 125},
           {kRegGeneData, 0x100}}) {
    EXPECT_EQ(Write(addr, value), tlm::TLM_GENERIC_ERROR_RESPONSE) << addr << " " << value;
  }
  // A gene written past the last cell.
  bus().Write(kRegGeneAddr, 124);
  bus().Write(kRegGeneData, 3);
  EXPECT_EQ(bus().Read(kRegGeneAddr), 125u);
  EXPECT_EQ(Write(kRegGeneData, 3), tlm::TLM_GENERIC_ERROR_RESPONSE);
  // Nothing changed, and the bench answers as before.
  EXPECT_EQ(bus().Read(kRegConfig), kResetConfig);
  EXPECT_EQ(bus().Read(kRegSteps), kResetSteps);
  EXPECT_EQ(bus().Read(kRegStatus), 0u);
  EXPECT_EQ(bus().Read(kRegIrqEnable), 0u);
  // 14 outside the map, 2 unaligned, 8 sizes, 1 byte enable, 9 values, 1 gene: each counted.
  EXPECT_EQ(bench->machine.stats().errors - errors, 35u);
  // TLM_IGNORE_COMMAND is answered, and does nothing.
  EXPECT_EQ(bus().Access(tlm::TLM_IGNORE_COMMAND, kRegControl, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(bus().Read(kRegStatus), 0u);
}

TEST_F(Platform, InjectAndClampBitsPastTheLastCellReadAsZero) {
  bus().Write(kInjectBase + 8, 0xffffffffu);
  bus().Write(kInjectBase + 12, 0xffffffffu);
  bus().Write(kClampBase + 12, 0xffffffffu);
  EXPECT_EQ(bus().Read(kInjectBase + 8), 0xffffffffu);
  EXPECT_EQ(bus().Read(kInjectBase + 12), (1u << (125 - 96)) - 1);  // cells 96..124
  EXPECT_EQ(bus().Read(kClampBase + 12), (1u << (125 - 96)) - 1);
}

TEST_F(Platform, TheIrqRisesWhenARunEndsAndAWriteOfOneClearsIt) {
  bus().Write(kRegSteps, 200);
  bus().Write(kRegControl, kControlSignal);  // no irq: not enabled
  EXPECT_TRUE(bus().Read(kRegStatus) & kStatusBusy);
  while (bus().Read(kRegStatus) & kStatusBusy) {
  }
  EXPECT_EQ(bus().Read(kRegIrqStatus), kIrqDone);
  EXPECT_TRUE(bus().Read(kRegStatus) & kStatusDone);
  EXPECT_FALSE(bench->irq.read());
  bus().Write(kRegIrqEnable, kIrqDone);
  wait(sc_core::SC_ZERO_TIME);
  EXPECT_TRUE(bench->irq.read());  // DONE was pending
  bus().Write(kRegIrqStatus, kIrqDone);
  EXPECT_FALSE(bench->irq.read());
  EXPECT_EQ(bus().Read(kRegIrqStatus), 0u);

  const sc_core::sc_time start = sc_core::sc_time_stamp();
  bus().Write(kRegControl, kControlSignal);
  EXPECT_FALSE(bench->irq.read());
  wait(bench->irq.posedge_event());
  // 200 steps without inject bits: 200 clocks.
  const double clocks = (sc_core::sc_time_stamp() - start).to_seconds() * 1e9 / kClockNs;
  EXPECT_GE(clocks, 200);
  EXPECT_LE(clocks, 206);
  EXPECT_EQ(bus().Read(kRegStatus) & kStatusBusy, 0u);
  bus().Write(kRegIrqStatus, kIrqDone);
  EXPECT_FALSE(bench->irq.read());
}

TEST_F(Platform, AResetDuringARunStopsIt) {
  bus().Write(kRegSteps, 1000000);
  bus().Write(kRegControl, kControlSignal);
  wait(sc_core::sc_time(100 * kClockNs, sc_core::SC_NS));
  EXPECT_TRUE(bus().Read(kRegStatus) & kStatusBusy);
  bench->Reset();
  EXPECT_EQ(bus().Read(kRegStatus), 0u);
  EXPECT_EQ(bus().Read(kRegSteps), kResetSteps);
}

// Random genomes, both dendrite modes and several thresholds: growth step by step (GROW runs
// of one step), then signaling runs of 1..9 steps with inject bits held over the run, clamp
// words, and every cell read through the CELL window after each run, against the reference
// engine.
TEST_F(Platform, TheMachineBehindTheBusRunsInLockStepWithTheReferenceEngine) {
  int runs = 0;
  for (int threshold : {1, 2, 4}) {
    for (Dendrite dendrite : {Dendrite::kXor, Dendrite::kOr}) {
      const std::uint64_t seed =
          static_cast<std::uint64_t>(threshold * 10) + (dendrite == Dendrite::kOr ? 1 : 0);
      const MachineParams p{kSize, threshold, dendrite};
      const Genome g = RandomGenome(kSize, seed, 0.3);
      BusEngine bus_engine(&bus(), p);
      auto ref = MakeEngine("reference", p);
      bus_engine.Load(g);
      ref->Load(g);
      ASSERT_TRUE(SameLanes(bus_engine, *ref, "after load"));
      ASSERT_TRUE(GrowInLockstep(bus_engine, *ref));
      SplitMix64 rng(seed);
      for (int run = 0; run < 12; ++run) {
        std::vector<int> inject;
        for (int c = 0; c < kSize.cells(); ++c) {
          if (rng.below(4) == 0) inject.push_back(c);
        }
        if (run % 5 == 4) {
          std::vector<int> clamp;
          for (int c = 0; c < kSize.cells(); ++c) {
            if (rng.below(8) == 0) clamp.push_back(c);
          }
          bus_engine.SetClamp(clamp);
          ref->SetClamp(clamp);
        }
        const int steps = 1 + static_cast<int>(rng.below(9));
        bus_engine.SignalRun(inject, steps);
        for (int s = 0; s < steps; ++s) ref->Signal(inject);
        ASSERT_TRUE(
            SameLanes(bus_engine, *ref,
                      "threshold " + std::to_string(threshold) + ", run " + std::to_string(run)));
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 72);
}

TEST_F(Platform, GrowUntilStableCountsTheStepsOfTheReferenceEngine) {
  const MachineParams p{kSize, 2, Dendrite::kXor};
  const Genome g = RandomGenome(kSize, 99, 0.2);
  BusEngine bus_engine(&bus(), p);
  bus_engine.Load(g);
  bus().Write(kRegSteps, 1000);
  bus().Write(kRegControl, kControlGrow | kControlUntilStable);
  while (bus().Read(kRegStatus) & kStatusBusy) {
  }
  auto ref = MakeEngine("reference", p);
  ref->Load(g);
  std::uint32_t steps = 1;
  while (ref->Grow()) ++steps;
  EXPECT_GT(steps, 3u);
  EXPECT_EQ(bus().Read(kRegGrowCount), steps);
  EXPECT_EQ(bus().Read(kRegStatus) & kStatusChanged, 0u);
  EXPECT_TRUE(SameLanes(bus_engine, *ref, "after growth"));
  // A run cut short by STEPS leaves CHANGED set.
  bus_engine.Load(g);
  bus().Write(kRegSteps, 2);
  bus().Write(kRegControl, kControlGrow | kControlUntilStable);
  while (bus().Read(kRegStatus) & kStatusBusy) {
  }
  EXPECT_EQ(bus().Read(kRegGrowCount), 2u);
  EXPECT_NE(bus().Read(kRegStatus) & kStatusChanged, 0u);
}

}  // namespace
}  // namespace codi::platform

int sc_main(int argc, char* argv[]) {
  ::testing::InitGoogleTest(&argc, argv);
  codi::platform::Bench bench("bench");
  codi::platform::bench = &bench;
  sc_core::sc_start();
  return bench.result;
}

int main(int argc, char** argv) { return codi::platform::PlatformMain(argc, argv); }
