// episodes.h: episodes of spec section 8 run in batches on an engine, one machine lane per
// robot (episode.h), through the engine interface only, so that they run unchanged, and give
// the same results, on every engine.
#ifndef CODI_HOST_EPISODE_EPISODES_H_
#define CODI_HOST_EPISODE_EPISODES_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "host/io/controller_io.h"
#include "robot/world.h"
#include "sim/engine.h"

namespace codi {

// What an episode batch may do besides running: watch lane 0, clamp neurons (lesions), and
// record every lane's track.
struct EpisodeExtras {
  EpisodeObserver* observer = nullptr;  // watches lane 0
  const LaneInject* clamp = nullptr;    // clamp bits per lane (spec 7), set after growth
  std::vector<std::vector<TrackPoint>>* tracks = nullptr;  // per lane, one point per sample
  // Called now and then during the batch, from the threads that run it (one call at a time),
  // with the number of episodes ended so far: a long batch's progress.
  std::function<void(long ended)> progress = nullptr;
  // The exact early end (RunEpisodes): off, every episode runs sample by sample to its end.
  bool early_end = true;
  int* early_ends = nullptr;  // when not null, counts the episodes that ended early
};

// Loads genomes[i] (with the I/O neurons forced) into the engine's lanes, grows them to
// completion and runs one episode per genome from starts[i] in its world (starts[i].world, or
// world); results, tracks and clamp lists are per genome. With as many genomes as lanes,
// genome i drives lane i; with fewer, the genomes are spread evenly over the engine's lane
// groups, in order (genome 0 in lane 0), and the other lanes idle. Lanes whose episode has
// ended get no more input and are ignored. observer, when not null, watches genome 0.
//
// The exact early end: without noise, a lane is a deterministic system of its machine state
// and its robot's pose. When a lane's robot stands still (both wheels 0, so its pose, sensor
// readings and inject bits stay the same) and its whole machine state after a sample equals
// the state k <= 8 samples earlier, with the wheels 0 in between, the lane repeats those k
// samples for ever: its robot never moves, crashes or gains fitness again, so its result is
// known (the sample limit, the fitness it has) and the lane ends there. The check compares
// whole states (Dump), not hashes, at backed-off samples of a still robot; it is off with
// noise, an observer or tracks (whose records must run to the end), or extras.early_end off.
std::vector<EpisodeResult> RunEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                       const robot::World& world,
                                       const std::vector<LaneStart>& starts,
                                       const EpisodeParams& params, EpisodeObserver* observer);
std::vector<EpisodeResult> RunEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                       const robot::World& world,
                                       const std::vector<LaneStart>& starts,
                                       const EpisodeParams& params, const EpisodeExtras& extras);

// An engine for options.lanes episodes at once (RunEpisodes): when it steps its lanes in
// groups (Engine::GroupLanes), one with as many full groups as make every thread's share
// equal; RunEpisodes spreads the episodes evenly over them and leaves the other lanes idle.
// Threads run groups side by side without waiting for each other, so even shares keep both
// busy until the slowest episode: 100 episodes in 64-lane groups take two groups of 50, not
// one of 64 and one of 36.
std::unique_ptr<Engine> MakeEpisodeEngine(const std::string& name, const MachineParams& params,
                                          const EngineOptions& options);

}  // namespace codi

#endif  // CODI_HOST_EPISODE_EPISODES_H_
