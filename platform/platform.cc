#include "platform/platform.h"

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <systemc>

#include "platform/host_initiator.h"
#include "platform/machine_target.h"
#include "platform/register_map.h"
#include "platform/robot_module.h"

namespace codi::platform {
namespace {

// Reset cycles at power-up.
constexpr int kResetCycles = 2;

class Top : public sc_core::sc_module {
 public:
  Top(sc_core::sc_module_name name, const EpisodeSetup& s)
      : sc_core::sc_module(name),
        clk("clk", sc_core::sc_time(kClockNs, sc_core::SC_NS)),
        rst("rst", true),
        irq("irq"),
        machine("machine", s.machine.size),
        robot("robot", *s.world, s.start, s.episode),
        host("host", s.genome, s.machine, s.episode, s.observer) {
    machine.clk(clk);
    machine.rst(rst);
    machine.irq(irq);
    host.socket.bind(machine.socket);
    host.robot(robot);
    host.irq(irq);
    host.rst(rst);
    SC_HAS_PROCESS(Top);
    SC_THREAD(PowerUp);
  }

  sc_core::sc_clock clk;
  sc_core::sc_signal<bool> rst, irq;
  MachineTarget machine;
  RobotModule robot;
  HostInitiator host;

 private:
  void PowerUp() {
    for (int i = 0; i < kResetCycles; ++i) wait(clk.negedge_event());
    wait(clk.posedge_event());
    rst.write(false);
  }
};

}  // namespace

int PlatformMain(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  // SystemC's own notes (sc_stop's "Simulation stopped by user"); its warnings and errors stay.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  return sc_core::sc_elab_and_sim(argc, argv);
}

PlatformReport RunPlatformEpisode(const EpisodeSetup& setup) {
  if (setup.world == nullptr) throw std::invalid_argument("RunPlatformEpisode: no world");
  Top top("platform", setup);
  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_start();
  const auto t1 = std::chrono::steady_clock::now();
  if (!top.host.error().empty()) throw std::runtime_error(top.host.error());
  if (!top.host.finished()) throw std::runtime_error("the simulation stopped before the host");
  PlatformReport r;
  r.result = top.robot.result();
  r.samples = top.host.samples();
  const TargetStats& t = top.machine.stats();
  r.cycles = t.cycles;
  r.commands = t.commands;
  r.reads = t.reads;
  r.writes = t.writes;
  r.errors = t.errors;
  r.sim_seconds = top.host.ended_at().to_seconds();
  r.grown_sim_seconds = top.host.grown_at().to_seconds();
  r.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
  return r;
}

}  // namespace codi::platform
