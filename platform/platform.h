// platform.h: the virtual platform: a 100 MHz sc_clock, a reset, the machine behind its TLM
// target (machine_target.h), the host initiator that runs the controller (host_initiator.h)
// and the robot (robot_module.h), bound together.
#ifndef CODI_PLATFORM_PLATFORM_H_
#define CODI_PLATFORM_PLATFORM_H_

#include <cstdint>
#include <string>

#include "format/cell.h"
#include "format/genome.h"
#include "host/io/controller_io.h"
#include "robot/world.h"

namespace codi::platform {

struct EpisodeSetup {
  Genome genome;  // a kControllerSize controller; its I/O neurons are forced
  MachineParams machine;
  const robot::World* world = nullptr;
  LaneStart start;
  EpisodeParams episode;
  EpisodeObserver* observer = nullptr;  // watches the episode, as codi replay's lane 0
};

struct PlatformReport {
  EpisodeResult result;
  std::uint64_t samples = 0;
  std::uint64_t cycles = 0;                         // machine clock cycles simulated
  std::uint64_t commands = 0;                       // clocks that sent the machine a command
  std::uint64_t reads = 0, writes = 0, errors = 0;  // bus transactions at the target
  double sim_seconds = 0;                           // simulated time, power-up to the episode's end
  double grown_sim_seconds = 0;                     // simulated time, power-up to the end of growth
  double wall_seconds = 0;                          // host time in sc_start
};

// Elaborates the platform and simulates one episode to its end. SystemC elaborates one
// design per process: call this once. Throws std::runtime_error when the host stops early.
PlatformReport RunPlatformEpisode(const EpisodeSetup& setup);

// The main() of a program whose sc_main() runs the platform: SystemC's start-up banner and its
// "simulation stopped" note are left out (the program's output is its own), then SystemC
// calls sc_main(argc, argv).
int PlatformMain(int argc, char** argv);

}  // namespace codi::platform

#endif  // CODI_PLATFORM_PLATFORM_H_
