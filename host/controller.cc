#include "host/controller.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "sim/engine_factory.h"

namespace codi {

namespace {

constexpr int kC = 2;                       // face centre coordinate
constexpr std::size_t kInputCells = 4 * 9;  // 3 x 3 cells of each input face

// Cell of the input face of slot at in-face offsets (u, v) from its centre.
int FaceCell(int slot, int u, int v) {
  const Size& s = kControllerSize;
  switch (kInputSensors[static_cast<std::size_t>(slot)]) {
    case 0:
      return s.index(0, kC + u, kC + v);
    case 5:
      return s.index(s.x - 1, kC + u, kC + v);
    case 2:
      return s.index(kC + u, 0, kC + v);
    default:  // 3
      return s.index(kC + u, s.y - 1, kC + v);
  }
}

// The kInputCells input cells: slot * 9 + (u + 1) * 3 + (v + 1).
// The input faces' cells in ascending order (the order the engines sort their inject lists
// in), and each region's indices into them.
struct InputCells {
  std::vector<int> cells;
  std::vector<int> region[4][4];  // [slot][level]: indices into cells
  InputCells() {
    struct Face {
      int cell, slot, dist;
    };
    std::vector<Face> faces;
    for (int slot = 0; slot < 4; ++slot) {
      for (int u = -1; u <= 1; ++u) {
        for (int v = -1; v <= 1; ++v)
          faces.push_back({FaceCell(slot, u, v), slot, (u != 0) + (v != 0)});
      }
    }
    std::sort(faces.begin(), faces.end(),
              [](const Face& a, const Face& b) { return a.cell < b.cell; });
    for (const Face& f : faces) {
      const int k = static_cast<int>(cells.size());
      cells.push_back(f.cell);
      for (int level = 1; level <= 3; ++level) {
        if (f.dist < level) region[f.slot][level].push_back(k);
      }
    }
  }
};

const InputCells& Inputs() {
  static const InputCells inputs;
  return inputs;
}

}  // namespace

int ScaleSensor(int v) { return 32 - (v >> 5); }

int RegionLevel(int scaled) { return scaled <= 10 ? 1 : (scaled <= 21 ? 2 : 3); }

std::vector<int> RegionCells(int slot, int level) {
  std::vector<int> out;
  for (int k : Inputs().region[slot][level])
    out.push_back(Inputs().cells[static_cast<std::size_t>(k)]);
  return out;
}

int InputCentre(int slot) { return FaceCell(slot, 0, 0); }
int LeftOutput() { return kControllerSize.index(kC, kC, kControllerSize.z - 1); }
int RightOutput() { return kControllerSize.index(kC, kC, 0); }

Genome ForceIoNeurons(const Genome& genome) {
  if (genome.size != kControllerSize) {
    throw std::invalid_argument("the controller module is " + kControllerSize.str() +
                                ", the genome is " + genome.size.str());
  }
  Genome g = genome;
  auto force = [&g](int cell, int axis) {
    std::uint8_t& gene = g.genes[static_cast<std::size_t>(cell)];
    gene = static_cast<std::uint8_t>((gene & 63) | ((axis + 1) << 6));
  };
  for (int slot = 0; slot < 4; ++slot) {
    const int sensor = kInputSensors[static_cast<std::size_t>(slot)];
    force(InputCentre(slot), sensor == 0 || sensor == 5 ? 0 : 1);
  }
  force(LeftOutput(), 2);
  force(RightOutput(), 2);
  return g;
}

int MotorSpeed(CellWord output) {
  const int acc = CellAccOf(output);
  return acc > 0 ? 5 : (acc < 0 ? -5 : 0);
}

const char* EpisodeEndName(EpisodeEnd end) {
  switch (end) {
    case EpisodeEnd::kCrash:
      return "crash";
    case EpisodeEnd::kLap:
      return "lap";
    case EpisodeEnd::kStall:
      return "stall";
    default:
      return "sample-limit";
  }
}

std::vector<EpisodeResult> RunEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                       const robot::World& world,
                                       const std::vector<LaneStart>& starts,
                                       const EpisodeParams& params, EpisodeObserver* observer) {
  EpisodeExtras extras;
  extras.observer = observer;
  return RunEpisodes(engine, genomes, world, starts, params, extras);
}

namespace {

// RunEpisodes with one genome and start per lane; the lanes marked in idle (when not empty)
// have no episode: their genomes are loaded and grown, and they never drive.
std::vector<EpisodeResult> RunLaneEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                           const robot::World& world,
                                           const std::vector<LaneStart>& starts,
                                           const EpisodeParams& params, const EpisodeExtras& extras,
                                           const std::vector<char>& idle) {
  EpisodeObserver* const observer = extras.observer;
  const int lanes = engine.lanes();
  std::vector<Genome> forced;
  forced.reserve(genomes.size());
  for (const Genome& g : genomes) forced.push_back(ForceIoNeurons(g));
  engine.LoadLanes(forced);
  // Every step but the last turns some BLANK cell into another type.
  if (!engine.GrowUntilStable(kControllerSize.cells() + 1)) {
    throw std::logic_error("growth did not complete");
  }
  if (extras.clamp) engine.SetClampLanes(*extras.clamp);
  if (extras.tracks) extras.tracks->assign(static_cast<std::size_t>(lanes), {});

  const std::size_t n = static_cast<std::size_t>(lanes);
  const std::size_t words = (n + 63) / 64;
  std::vector<robot::Pose> pose(n);
  // Each robot's heading's cosine and sine, kept from its sensors to its move and on while it
  // drives straight.
  std::vector<robot::HeadingTrig> trig(n);
  std::vector<const robot::World*> lane_world(n);
  std::vector<robot::LapFitness> fitness;
  std::vector<SplitMix64> noise;
  for (std::size_t l = 0; l < n; ++l) {
    pose[l] = starts[l].pose;
    lane_world[l] = starts[l].world ? starts[l].world : &world;
    fitness.emplace_back(lane_world[l]->centre(), pose[l].p);
    noise.emplace_back(starts[l].noise_seed);
  }
  std::vector<EpisodeResult> result(n);
  // The exact early end (controller.h): samples a robot has stood still, the sample of the next
  // check, the state kept for it and the samples left to compare with it.
  const bool early_end = extras.early_end && !params.noise && !observer && !extras.tracks;
  constexpr int kMaxPeriod = 64;
  std::vector<int> still(n, 0), check_at(n, 2), compare_left(n, 0);
  std::vector<StallWatch> stall(n);
  std::vector<std::vector<CellWord>> kept(n);
  const InputCells& in = Inputs();
  std::vector<int> neurons;
  if (observer) {
    for (int i = 0; i < kControllerSize.cells(); ++i) {
      if (CellTypeOf(engine.LaneCell(0, i)) == kNeuron) neurons.push_back(i);
    }
    observer->Grown(neurons);
  }
  std::array<int, 4> scaled0{};  // lane 0's scaled inputs (for the observer)
  // One lane's sensors read into the inject masks of this sample: regions[slot][level] is the
  // word of the lane's 64 lanes whose input slot injects the region of that level.
  using RegionMasks = std::array<std::array<std::uint64_t, 4>, 4>;
  auto sense = [&](std::size_t l, RegionMasks* regions) {
    int v[4];
    robot::ReadSensors(*lane_world[l], pose[l], kInputSensors.data(), 4, v,
                       params.noise ? &noise[l] : nullptr, &trig[l]);
    for (int slot = 0; slot < 4; ++slot) {
      const int s = ScaleSensor(v[slot]);
      if (l == 0) scaled0[static_cast<std::size_t>(slot)] = s;
      if (params.coding == InputCoding::kBinary && s <= params.binary_threshold) continue;
      const int level = params.coding == InputCoding::kBinary ? 1 : RegionLevel(s);
      (*regions)[static_cast<std::size_t>(slot)][static_cast<std::size_t>(level)] |=
          std::uint64_t{1} << (l % 64);
    }
  };
  // The exact early end's check after a sample of lane l whose robot stands (or not): true when
  // the lane repeats a state it had while standing, so its result is known (set in r).
  auto repeats = [&](std::size_t l, bool stands, EpisodeResult& r) {
    still[l] = stands ? still[l] + 1 : 0;
    if (!stands) {
      if (!kept[l].empty()) {  // moved before a cycle showed: look again later
        kept[l].clear();
        check_at[l] = 2 * r.samples;
      }
    } else if (!kept[l].empty()) {
      if (engine.Dump(static_cast<int>(l)) == kept[l]) {
        // It never gets further round the loop again: it ends at the sample limit, or stalls
        // first.
        const long stall_at = params.stall_samples > 0
                                  ? static_cast<long>(stall[l].furthest_at()) + params.stall_samples
                                  : static_cast<long>(params.max_samples);
        r.samples = static_cast<int>(std::min<long>(stall_at, params.max_samples));
        r.end = stall_at < params.max_samples ? EpisodeEnd::kStall : EpisodeEnd::kSampleLimit;
        return true;
      }
      if (--compare_left[l] == 0) {  // no short cycle yet: look again later
        kept[l].clear();
        check_at[l] = 2 * r.samples;
      }
    } else if (still[l] >= 2 && r.samples >= check_at[l]) {
      kept[l] = engine.Dump(static_cast<int>(l));
      compare_left[l] = kMaxPeriod;
    }
    return false;
  };
  // One lane's move by the wheel speeds of its output neurons' words; true when its episode
  // ends.
  auto move = [&](std::size_t l, CellWord left_out, CellWord right_out, int* early) {
    EpisodeResult& r = result[l];
    ++r.samples;
    const int speed_left = MotorSpeed(left_out), speed_right = MotorSpeed(right_out);
    if (extras.tracks) (*extras.tracks)[l].push_back({pose[l], {speed_left, speed_right}});
    const bool crashed = robot::Move(*lane_world[l], &pose[l], speed_left, speed_right,
                                     params.noise ? &noise[l] : nullptr, &trig[l]);
    bool done = false;
    if (crashed) {
      r.end = EpisodeEnd::kCrash;
      done = true;
    } else {
      fitness[l].Update(pose[l].p);
    }
    if (!crashed && fitness[l].lapped()) {
      r.end = EpisodeEnd::kLap;
      done = true;
    }
    if (!done && r.samples >= params.max_samples) {
      r.end = EpisodeEnd::kSampleLimit;
      done = true;
    }
    if (!done && stall[l].Stalls(params.stall_samples, fitness[l].angle(), r.samples)) {
      r.end = EpisodeEnd::kStall;
      done = true;
    }
    if (!done && early_end && repeats(l, speed_left == 0 && speed_right == 0, r)) {
      done = true;
      ++*early;
    }
    if (done) r.fitness = fitness[l].fitness();  // it changes only with the angle
    return done;
  };
  // The lanes are independent (each its own robot, world and noise stream). Each 64-lane word
  // of the inject masks is moved by the last sample's outputs (after the first sample), then its
  // sensors are read for the next sample. When the engine steps its lanes in groups
  // (Engine::GroupLanes), each group runs its samples as one task on the engine's threads, from
  // the first to the end of its last episode, with no handoff between samples; with one group,
  // the words of a sample are tasks.
  // What a 64-lane word's task writes every sample, a cache line per word, so that words of
  // different threads share no line: its lanes still driving (a bit per lane; the idle lanes'
  // bits are never set), how many ended in this sample and how many of those early, and its
  // error.
  struct alignas(64) Word {
    std::uint64_t driving = 0;
    int ended = 0, early = 0;
    std::exception_ptr error;
  };
  std::vector<Word> word(words);
  for (std::size_t l = 0; l < n; ++l) {
    const bool drives = l >= idle.size() || !idle[l];
    word[l / 64].driving |= std::uint64_t{drives} << (l % 64);
  }
  // A group's inject masks, its lanes' output neuron words and whether its robots have outputs
  // to move by: its own (the words in a vector of every lane, of which it writes its own), and
  // in a cache line of its own, so that groups on different threads share no line.
  struct alignas(64) Group {
    CellLanes plan;
    std::vector<CellWord> left, right;
    bool moving = false;
  };
  auto advance = [&](std::size_t wi, Group& group) {
    try {
      // The word's masks are gathered here, a word per region (not per cell) and lane, and
      // stored once: words of neighbouring tasks share cache lines.
      RegionMasks regions{};
      Word& wd = word[wi];
      for (std::uint64_t bits = wd.driving; bits != 0; bits &= bits - 1) {
        const std::size_t l = 64 * wi + static_cast<std::size_t>(__builtin_ctzll(bits));
        if (group.moving && move(l, group.left[l], group.right[l], &wd.early)) {
          wd.driving &= ~(std::uint64_t{1} << (l % 64));
          ++wd.ended;
          continue;
        }
        sense(l, &regions);
      }
      std::array<std::uint64_t, kInputCells> mask{};
      for (int slot = 0; slot < 4; ++slot) {
        for (int level = 1; level <= 3; ++level) {
          const std::uint64_t in_region =
              regions[static_cast<std::size_t>(slot)][static_cast<std::size_t>(level)];
          if (in_region == 0) continue;
          for (int k : in.region[slot][level]) mask[static_cast<std::size_t>(k)] |= in_region;
        }
      }
      for (std::size_t k = 0; k < kInputCells; ++k) group.plan.masks[k * words + wi] = mask[k];
    } catch (...) {
      word[wi].error = std::current_exception();
    }
  };
  const int group_lanes = engine.GroupLanes();
  const bool grouped = group_lanes < lanes && group_lanes % 64 == 0 && group_lanes > 0;
  const std::size_t group_words = grouped ? static_cast<std::size_t>(group_lanes / 64) : words;
  const std::size_t groups = (words + group_words - 1) / group_words;
  std::vector<Group> group_state(groups);
  for (Group& g : group_state) {
    g.plan.cells = in.cells;
    g.plan.masks.assign(kInputCells * words, 0);
    g.left.assign(n, 0);
    g.right.assign(n, 0);
  }
  // Only the words with a lane still driving are advanced: a word whose lanes have all ended
  // wrote zero masks in its last advance (an ending lane reads no sensors), and keeps them.
  // With one group, when one word is left, or a few lanes (whose sensors and moves cost less
  // than waking the other thread and waiting for it), the words run on this thread.
  constexpr std::size_t kSerialLanes = 16;
  constexpr std::size_t kLaneReads = 8;
  std::vector<int> group_early(groups, 0);
  std::vector<std::exception_ptr> group_error(groups);
  std::atomic<long> ended_total{0};
  std::mutex progress_mutex;
  auto run_group = [&](std::size_t gi) {
    Group& group = group_state[gi];
    const std::size_t w0 = gi * group_words, w1 = std::min(words, w0 + group_words);
    const std::size_t l0 = 64 * w0;
    std::size_t running_here = 0;
    int early_here = 0;
    for (std::size_t w = w0; w < w1; ++w) {
      running_here += static_cast<std::size_t>(__builtin_popcountll(word[w].driving));
    }
    std::vector<int> busy;
    busy.reserve(w1 - w0);
    const std::function<void(int)> advance_task = [&](int i) {  // built once, not every sample
      advance(static_cast<std::size_t>(busy[static_cast<std::size_t>(i)]), group);
    };
    const int left_cell = LeftOutput(), right_cell = RightOutput();
    SampleRecord record;
    for (long sample = 0;; ++sample) {
      busy.clear();
      for (std::size_t w = w0; w < w1; ++w) {
        if (word[w].driving != 0) busy.push_back(static_cast<int>(w));
      }
      if (grouped || running_here <= kSerialLanes) {
        for (int w : busy) advance(static_cast<std::size_t>(w), group);
      } else {
        engine.RunTasks(static_cast<int>(busy.size()), advance_task);
      }
      for (std::size_t w = w0; w < w1; ++w) {
        Word& wd = word[w];
        if (wd.error) std::rethrow_exception(wd.error);
        running_here -= static_cast<std::size_t>(wd.ended);
        if (extras.progress) ended_total += wd.ended;
        early_here += wd.early;
        wd.ended = wd.early = 0;
      }
      if (extras.progress && (sample % 16 == 0 || running_here == 0)) {
        const std::lock_guard<std::mutex> hold(progress_mutex);
        extras.progress(ended_total.load());
      }
      if (running_here == 0) break;
      if (grouped) {
        engine.SignalGroup(static_cast<int>(gi), group.plan, params.settle);
      } else {
        engine.SignalMasked(group.plan, params.settle);
      }
      // The outputs: a group's planes read once for all its lanes, or, when few still drive,
      // each of theirs alone (ten planes gathered per lane).
      if (running_here > kLaneReads && grouped) {
        engine.CellInGroup(static_cast<int>(gi), left_cell, &group.left);
        engine.CellInGroup(static_cast<int>(gi), right_cell, &group.right);
      } else if (running_here > kLaneReads) {
        engine.CellInLanes(left_cell, &group.left);
        engine.CellInLanes(right_cell, &group.right);
      } else {
        for (std::size_t w = w0; w < w1; ++w) {
          for (std::uint64_t bits = word[w].driving; bits != 0; bits &= bits - 1) {
            const int l = static_cast<int>(64 * w) + __builtin_ctzll(bits);
            group.left[static_cast<std::size_t>(l)] = engine.LaneCell(l, left_cell);
            group.right[static_cast<std::size_t>(l)] = engine.LaneCell(l, right_cell);
          }
        }
      }
      if (observer && l0 == 0 && (word[0].driving & 1) != 0) {
        record.pose = pose[0];
        record.scaled = scaled0;
        record.acc.clear();
        for (int i : neurons) record.acc.push_back(CellAccOf(engine.LaneCell(0, i)));
        record.outputs = {CellAccOf(group.left[0]), CellAccOf(group.right[0])};
        record.speeds = {MotorSpeed(group.left[0]), MotorSpeed(group.right[0])};
        observer->Sample(record);
      }
      group.moving = true;
    }
    group_early[gi] = early_here;
  };
  if (groups == 1) {
    run_group(0);
  } else {
    const std::function<void(int)> group_task = [&](int g) {
      try {
        run_group(static_cast<std::size_t>(g));
      } catch (...) {
        group_error[static_cast<std::size_t>(g)] = std::current_exception();
      }
    };
    engine.RunTasks(static_cast<int>(groups), group_task);
    for (const std::exception_ptr& e : group_error) {
      if (e) std::rethrow_exception(e);
    }
  }
  if (extras.early_ends) {
    for (int e : group_early) *extras.early_ends += e;
  }
  if (observer) observer->Ended(pose[0]);
  return result;
}

}  // namespace

std::vector<EpisodeResult> RunEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                       const robot::World& world,
                                       const std::vector<LaneStart>& starts,
                                       const EpisodeParams& params, const EpisodeExtras& extras) {
  const int lanes = engine.lanes();
  const std::size_t count = genomes.size();
  if (count == 0 || starts.size() != count || count > static_cast<std::size_t>(lanes)) {
    throw std::invalid_argument("RunEpisodes: one start per genome, and 1 to " +
                                std::to_string(lanes) + " genomes (the engine's lanes)");
  }
  if (engine.params().size != kControllerSize) {
    throw std::invalid_argument("the controller needs a " + kControllerSize.str() + " engine");
  }
  if (extras.clamp && extras.clamp->size() != count) {
    throw std::invalid_argument("RunEpisodes: one clamp list per genome");
  }
  if (count == static_cast<std::size_t>(lanes)) {
    return RunLaneEpisodes(engine, genomes, world, starts, params, extras, {});
  }
  // Fewer episodes than lanes: spread over the engine's lane groups as evenly as their sizes
  // allow (the last group may be smaller: it is filled first), in order, episode 0 in lane 0.
  const std::size_t g_lanes = static_cast<std::size_t>(std::max(1, engine.GroupLanes()));
  const std::size_t all = static_cast<std::size_t>(lanes);
  const std::size_t groups = (all + g_lanes - 1) / g_lanes;
  std::vector<std::size_t> take(groups);
  std::size_t left = count;
  for (std::size_t g = groups; g-- > 0;) {
    const std::size_t room = std::min(g_lanes, all - g * g_lanes);
    take[g] = std::min(room, (left + g) / (g + 1));
    left -= take[g];
  }
  std::vector<std::size_t> lane_of(count);
  for (std::size_t g = 0, i = 0; g < groups; ++g) {
    for (std::size_t k = 0; k < take[g]; ++k) lane_of[i++] = g * g_lanes + k;
  }
  std::vector<Genome> lane_genomes(all, Genome(kControllerSize));
  std::vector<LaneStart> lane_starts(all, starts[0]);
  std::vector<char> idle(all, 1);
  LaneInject lane_clamp;
  if (extras.clamp) lane_clamp.assign(all, {});
  for (std::size_t i = 0; i < count; ++i) {
    lane_genomes[lane_of[i]] = genomes[i];
    lane_starts[lane_of[i]] = starts[i];
    idle[lane_of[i]] = 0;
    if (extras.clamp) lane_clamp[lane_of[i]] = (*extras.clamp)[i];
  }
  EpisodeExtras lane_extras = extras;
  if (extras.clamp) lane_extras.clamp = &lane_clamp;
  std::vector<std::vector<TrackPoint>> lane_tracks;
  if (extras.tracks) lane_extras.tracks = &lane_tracks;
  const std::vector<EpisodeResult> lane_results =
      RunLaneEpisodes(engine, lane_genomes, world, lane_starts, params, lane_extras, idle);
  std::vector<EpisodeResult> out(count);
  if (extras.tracks) extras.tracks->assign(count, {});
  for (std::size_t i = 0; i < count; ++i) {
    out[i] = lane_results[lane_of[i]];
    if (extras.tracks) (*extras.tracks)[i] = std::move(lane_tracks[lane_of[i]]);
  }
  return out;
}

std::unique_ptr<Engine> MakeEpisodeEngine(const std::string& name, const MachineParams& params,
                                          const EngineOptions& options) {
  std::unique_ptr<Engine> engine = MakeEngine(name, params, options);
  const int g_lanes = engine->GroupLanes(), threads = options.threads;
  if (threads <= 1 || g_lanes <= 0 || g_lanes >= options.lanes) return engine;  // one group
  const int unit = g_lanes * threads;  // a full group on every thread
  if (options.lanes % unit == 0) return engine;
  EngineOptions more = options;
  more.lanes = (options.lanes + unit - 1) / unit * unit;
  if (more.lanes > kMaxLanes) return engine;
  return MakeEngine(name, params, more);
}

void EpisodeTrace::Grown(const std::vector<int>& cells) {
  *this = EpisodeTrace();
  neurons = cells;
}

void EpisodeTrace::Sample(const SampleRecord& r) {
  poses.push_back(r.pose);
  scaled.push_back(r.scaled);
  acc.push_back(r.acc);
  outputs.push_back(r.outputs);
  speeds.push_back(r.speeds);
}

void EpisodeTrace::Ended(const robot::Pose& pose) { poses.push_back(pose); }

}  // namespace codi
