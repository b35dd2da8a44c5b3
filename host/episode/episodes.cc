#include "host/episode/episodes.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "host/episode/episode.h"
#include "sim/engine_factory.h"

namespace codi {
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
//
// The lanes are independent (each its own robot, world and noise stream). Each 64-lane word of
// the inject masks is moved by the last sample's outputs (after the first sample), then its
// sensors are read for the next sample. When the engine steps its lanes in groups
// (Engine::GroupLanes), each group runs its samples as one task on the engine's threads, from
// the first to the end of its last episode, with no handoff between samples; with one group,
// the words of a sample are tasks.
class LaneEpisodes {
 public:
  LaneEpisodes(Engine& engine, const std::vector<Genome>& genomes, const robot::World& world,
               const std::vector<LaneStart>& starts, const EpisodeParams& params,
               const EpisodeExtras& extras, const std::vector<char>& idle);
  std::vector<EpisodeResult> Run();

 private:
  // What a 64-lane word's task writes every sample, a cache line per word, so that words of
  // different threads share no line: its lanes still driving (a bit per lane; the idle lanes'
  // bits are never set), how many ended in this sample and how many of those early, and its
  // error.
  struct alignas(64) Word {
    std::uint64_t driving = 0;
    int ended = 0, early = 0;
    std::exception_ptr error;
  };
  // A group's inject masks, its lanes' output neuron words and whether its robots have outputs
  // to move by: its own (the words in a vector of every lane, of which it writes its own), and
  // in a cache line of its own, so that groups on different threads share no line.
  struct alignas(64) Group {
    CellLanes plan;
    std::vector<CellWord> left, right;
    bool moving = false;
  };
  // One lane's sensors read into the inject masks of this sample: regions[slot][level] is the
  // word of the lane's 64 lanes whose input slot injects the region of that level.
  using RegionMasks = std::array<std::array<std::uint64_t, 4>, 4>;

  void Sense(std::size_t l, RegionMasks* regions);
  void Advance(std::size_t wi, Group& group);
  void RunGroup(std::size_t gi);
  void ReadOutputs(std::size_t gi, std::size_t running);
  void Observe(const Group& group);

  // With one group, when one word is left, or a few lanes (whose sensors and moves cost less
  // than waking the other thread and waiting for it), the words run on this thread; when few
  // lanes still drive, each reads its outputs alone (ten planes gathered per lane).
  static constexpr std::size_t kSerialLanes = 16;
  static constexpr std::size_t kLaneReads = 8;

  Engine& engine_;
  const EpisodeParams& params_;
  const EpisodeExtras& extras_;
  EpisodeObserver* const observer_;
  const InputCells& inputs_ = Inputs();
  const std::size_t n_, words_;
  std::vector<Episode> episodes_;
  std::vector<int> neurons_;      // for the observer
  std::array<int, 4> scaled0_{};  // lane 0's scaled inputs (for the observer)
  std::vector<Word> word_;
  bool grouped_ = false;
  std::size_t group_words_ = 0;
  std::vector<Group> groups_;
  std::vector<int> group_early_;
  std::vector<std::exception_ptr> group_error_;
  std::atomic<long> ended_total_{0};
  std::mutex progress_mutex_;
};

LaneEpisodes::LaneEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                           const robot::World& world, const std::vector<LaneStart>& starts,
                           const EpisodeParams& params, const EpisodeExtras& extras,
                           const std::vector<char>& idle)
    : engine_(engine),
      params_(params),
      extras_(extras),
      observer_(extras.observer),
      n_(static_cast<std::size_t>(engine.lanes())),
      words_((n_ + 63) / 64),
      word_(words_) {
  std::vector<Genome> forced;
  forced.reserve(genomes.size());
  for (const Genome& g : genomes) forced.push_back(ForceIoNeurons(g));
  engine.LoadLanes(forced);
  // Every step but the last turns some BLANK cell into another type.
  if (!engine.GrowUntilStable(kControllerSize.cells() + 1)) {
    throw std::logic_error("growth did not complete");
  }
  if (extras.clamp) engine.SetClampLanes(*extras.clamp);
  if (extras.tracks) extras.tracks->assign(n_, {});
  const bool early_end = extras.early_end && !params.noise && !observer_ && !extras.tracks;
  episodes_.reserve(n_);
  for (std::size_t l = 0; l < n_; ++l) {
    episodes_.emplace_back(starts[l], world, params, early_end, static_cast<int>(l));
    const bool drives = l >= idle.size() || !idle[l];
    word_[l / 64].driving |= std::uint64_t{drives} << (l % 64);
  }
  if (observer_) {
    for (int i = 0; i < kControllerSize.cells(); ++i) {
      if (CellTypeOf(engine.LaneCell(0, i)) == kNeuron) neurons_.push_back(i);
    }
    observer_->Grown(neurons_);
  }
  const int group_lanes = engine.GroupLanes();
  grouped_ = group_lanes < engine.lanes() && group_lanes % 64 == 0 && group_lanes > 0;
  group_words_ = grouped_ ? static_cast<std::size_t>(group_lanes / 64) : words_;
  groups_.resize((words_ + group_words_ - 1) / group_words_);
  for (Group& g : groups_) {
    g.plan.cells = inputs_.cells;
    g.plan.masks.assign(kInputCells * words_, 0);
    g.left.assign(n_, 0);
    g.right.assign(n_, 0);
  }
  group_early_.assign(groups_.size(), 0);
  group_error_.resize(groups_.size());
}

void LaneEpisodes::Sense(std::size_t l, RegionMasks* regions) {
  int scaled[4];
  episodes_[l].Sense(scaled);
  for (int slot = 0; slot < 4; ++slot) {
    const int s = scaled[slot];
    if (l == 0) scaled0_[static_cast<std::size_t>(slot)] = s;
    if (params_.coding == InputCoding::kBinary && s <= params_.binary_threshold) continue;
    const int level = params_.coding == InputCoding::kBinary ? 1 : RegionLevel(s);
    (*regions)[static_cast<std::size_t>(slot)][static_cast<std::size_t>(level)] |= std::uint64_t{1}
                                                                                   << (l % 64);
  }
}

// Word wi's lanes moved by the group's outputs, then their sensors read into its masks.
void LaneEpisodes::Advance(std::size_t wi, Group& group) {
  try {
    // The word's masks are gathered here, a word per region (not per cell) and lane, and stored
    // once: words of neighbouring tasks share cache lines.
    RegionMasks regions{};
    Word& wd = word_[wi];
    for (std::uint64_t bits = wd.driving; bits != 0; bits &= bits - 1) {
      const std::size_t l = 64 * wi + static_cast<std::size_t>(__builtin_ctzll(bits));
      if (group.moving) {
        bool early = false;
        std::vector<TrackPoint>* track = extras_.tracks ? &(*extras_.tracks)[l] : nullptr;
        if (episodes_[l].Move(group.left[l], group.right[l], engine_, track, &early)) {
          wd.driving &= ~(std::uint64_t{1} << (l % 64));
          ++wd.ended;
          wd.early += early ? 1 : 0;
          continue;
        }
      }
      Sense(l, &regions);
    }
    std::array<std::uint64_t, kInputCells> mask{};
    const InputCells& in = inputs_;
    for (int slot = 0; slot < 4; ++slot) {
      for (int level = 1; level <= 3; ++level) {
        const std::uint64_t in_region =
            regions[static_cast<std::size_t>(slot)][static_cast<std::size_t>(level)];
        if (in_region == 0) continue;
        for (int k : in.region[slot][level]) mask[static_cast<std::size_t>(k)] |= in_region;
      }
    }
    for (std::size_t k = 0; k < kInputCells; ++k) group.plan.masks[k * words_ + wi] = mask[k];
  } catch (...) {
    word_[wi].error = std::current_exception();
  }
}

// Group gi's samples, from the first to the end of its last episode. Only the words with a lane
// still driving are advanced: a word whose lanes have all ended wrote zero masks in its last
// advance (an ending lane reads no sensors), and keeps them.
void LaneEpisodes::RunGroup(std::size_t gi) {
  Group& group = groups_[gi];
  const std::size_t w0 = gi * group_words_, w1 = std::min(words_, w0 + group_words_);
  std::size_t running = 0;
  int early = 0;
  for (std::size_t w = w0; w < w1; ++w) {
    running += static_cast<std::size_t>(__builtin_popcountll(word_[w].driving));
  }
  std::vector<int> busy;
  busy.reserve(w1 - w0);
  const std::function<void(int)> advance_task = [&](int i) {  // built once, not every sample
    Advance(static_cast<std::size_t>(busy[static_cast<std::size_t>(i)]), group);
  };
  for (long sample = 0;; ++sample) {
    busy.clear();
    for (std::size_t w = w0; w < w1; ++w) {
      if (word_[w].driving != 0) busy.push_back(static_cast<int>(w));
    }
    if (grouped_ || running <= kSerialLanes) {
      for (int w : busy) Advance(static_cast<std::size_t>(w), group);
    } else {
      engine_.RunTasks(static_cast<int>(busy.size()), advance_task);
    }
    for (std::size_t w = w0; w < w1; ++w) {
      Word& wd = word_[w];
      if (wd.error) std::rethrow_exception(wd.error);
      running -= static_cast<std::size_t>(wd.ended);
      if (extras_.progress) ended_total_ += wd.ended;
      early += wd.early;
      wd.ended = wd.early = 0;
    }
    if (extras_.progress && (sample % 16 == 0 || running == 0)) {
      const std::lock_guard<std::mutex> hold(progress_mutex_);
      extras_.progress(ended_total_.load());
    }
    if (running == 0) break;
    if (grouped_) {
      engine_.SignalGroup(static_cast<int>(gi), group.plan, params_.settle);
    } else {
      engine_.SignalMasked(group.plan, params_.settle);
    }
    ReadOutputs(gi, running);
    if (observer_ && w0 == 0 && (word_[0].driving & 1) != 0) Observe(group);
    group.moving = true;
  }
  group_early_[gi] = early;
}

// The outputs of group gi's lanes: its planes read once for all its lanes, or, when few still
// drive, each of theirs alone.
void LaneEpisodes::ReadOutputs(std::size_t gi, std::size_t running) {
  Group& group = groups_[gi];
  const int left_cell = LeftOutput(), right_cell = RightOutput();
  if (running > kLaneReads && grouped_) {
    engine_.CellInGroup(static_cast<int>(gi), left_cell, &group.left);
    engine_.CellInGroup(static_cast<int>(gi), right_cell, &group.right);
    return;
  }
  if (running > kLaneReads) {
    engine_.CellInLanes(left_cell, &group.left);
    engine_.CellInLanes(right_cell, &group.right);
    return;
  }
  const std::size_t w0 = gi * group_words_, w1 = std::min(words_, w0 + group_words_);
  for (std::size_t w = w0; w < w1; ++w) {
    for (std::uint64_t bits = word_[w].driving; bits != 0; bits &= bits - 1) {
      const int l = static_cast<int>(64 * w) + __builtin_ctzll(bits);
      group.left[static_cast<std::size_t>(l)] = engine_.LaneCell(l, left_cell);
      group.right[static_cast<std::size_t>(l)] = engine_.LaneCell(l, right_cell);
    }
  }
}

// Lane 0's sample for the observer.
void LaneEpisodes::Observe(const Group& group) {
  SampleRecord record;
  record.pose = episodes_[0].pose();
  record.scaled = scaled0_;
  for (int i : neurons_) record.acc.push_back(CellAccOf(engine_.LaneCell(0, i)));
  record.outputs = {CellAccOf(group.left[0]), CellAccOf(group.right[0])};
  record.speeds = {MotorSpeed(group.left[0]), MotorSpeed(group.right[0])};
  observer_->Sample(record);
}

std::vector<EpisodeResult> LaneEpisodes::Run() {
  if (groups_.size() == 1) {
    RunGroup(0);
  } else {
    const std::function<void(int)> group_task = [&](int g) {
      try {
        RunGroup(static_cast<std::size_t>(g));
      } catch (...) {
        group_error_[static_cast<std::size_t>(g)] = std::current_exception();
      }
    };
    engine_.RunTasks(static_cast<int>(groups_.size()), group_task);
    for (const std::exception_ptr& e : group_error_) {
      if (e) std::rethrow_exception(e);
    }
  }
  if (extras_.early_ends) {
    for (int e : group_early_) *extras_.early_ends += e;
  }
  if (observer_) observer_->Ended(episodes_[0].pose());
  std::vector<EpisodeResult> results;
  results.reserve(n_);
  for (const Episode& e : episodes_) results.push_back(e.result());
  return results;
}

std::vector<EpisodeResult> RunLaneEpisodes(Engine& engine, const std::vector<Genome>& genomes,
                                           const robot::World& world,
                                           const std::vector<LaneStart>& starts,
                                           const EpisodeParams& params, const EpisodeExtras& extras,
                                           const std::vector<char>& idle) {
  return LaneEpisodes(engine, genomes, world, starts, params, extras, idle).Run();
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

}  // namespace codi
