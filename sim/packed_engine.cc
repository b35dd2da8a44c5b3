#include "sim/packed_engine.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>

#include "sim/engine_checks.h"
#include "sim/packed_lanes.h"
#include "sim/packed_layout.h"
#include "sim/worker_pool.h"

namespace codi {
namespace {

using packed::Block;
using packed::CellGeometry;
using packed::KernelTable;

struct AlignedFree {
  void operator()(std::uint64_t* p) const { std::free(p); }
};

// Blocks of 64 lanes, one word per cell in every plane (packed_layout.h). Threads take whole
// blocks, or share one block's vectors in a growth step when there are fewer blocks than
// threads and its step is long enough to repay a barrier.
class PackedEngine : public Engine {
 public:
  PackedEngine(const MachineParams& params, const EngineOptions& options,
               const KernelTable& kernels)
      : params_(params),
        lanes_(options.lanes),
        cgeo_(params.size.x, params.size.y, params.size.z),
        kernels_(kernels),
        pool_(options.threads) {
    const int blocks = (lanes_ + 63) / 64;
    const std::size_t plane_words = static_cast<std::size_t>(cgeo_.stride);
    const std::size_t record_words = static_cast<std::size_t>(cgeo_.span());
    // After the records, a byte per vector, whether some lane grew in the last growth step, in
    // cache lines of the block's own (blocks on different threads write theirs every vector of
    // every step).
    const std::size_t grew_words = (static_cast<std::size_t>(cgeo_.vectors) + 63) / 64 * 8;
    const std::size_t block_words =
        plane_words * packed::kPlanes + record_words * packed::kRecord + grew_words;
    // aligned_alloc takes only sizes that are a multiple of the alignment.
    const std::size_t bytes =
        (block_words * sizeof(std::uint64_t) * static_cast<std::size_t>(blocks) + 63) / 64 * 64;
    storage_.reset(static_cast<std::uint64_t*>(std::aligned_alloc(64, bytes)));
    if (!storage_) throw std::bad_alloc();
    std::memset(storage_.get(), 0, bytes);
    blocks_.resize(static_cast<std::size_t>(blocks));
    built_.assign(static_cast<std::size_t>(blocks), 0);
    derived_.assign(static_cast<std::size_t>(blocks), 0);
    for (int bi = 0; bi < blocks; ++bi) {
      Block& b = blocks_[static_cast<std::size_t>(bi)];
      std::uint64_t* base = storage_.get() + block_words * static_cast<std::size_t>(bi);
      // The kernels find plane k at plane 0 + k * stride (but the signal planes, which swap).
      for (int k = 0; k < packed::kPlanes; ++k) {
        b.plane[k] = base + plane_words * static_cast<std::size_t>(k);
      }
      b.record = base + plane_words * packed::kPlanes;
      grew_.push_back(reinterpret_cast<std::uint8_t*>(b.record + record_words * packed::kRecord));
    }
    config_.threshold = params.threshold;
    config_.dendrite_or = params.dendrite == Dendrite::kOr;
    if (!packed::RecordsCached(cgeo_))
      lane_form_ = std::make_unique<packed::LaneForm>(cgeo_, blocks);
  }

  const MachineParams& params() const override { return params_; }
  std::string name() const override { return "packed"; }
  // The form of the signaling records: "lanes" or "cells".
  std::string records() const { return lane_form_ ? "lanes" : "cells"; }
  int lanes() const override { return lanes_; }
  std::string isa() const { return kernels_.isa; }

  void Load(const Genome& genome) override {
    CheckGenome(genome);
    LoadBlocks([&](int) -> const Genome& { return genome; });
  }

  void LoadLanes(const std::vector<Genome>& genomes) override {
    CheckLaneCount(genomes.size(), lanes_, "genomes");
    for (const Genome& g : genomes) CheckGenome(g);
    LoadBlocks([&](int l) -> const Genome& { return genomes[static_cast<std::size_t>(l)]; });
  }

  // Whole blocks per task: each block runs its steps while it sits in the core's cache, with no
  // wait for the other blocks between steps.
  bool GrowUntilStable(int max_steps) override {
    if (ShareVectors()) return Engine::GrowUntilStable(max_steps);
    Unbuilt();
    std::vector<char> stable(blocks_.size(), 0);
    RunBlocks(kGrowSteps * kGrowPhaseSteps, [&](int i) {
      const std::size_t bi = static_cast<std::size_t>(i);
      Derived(bi);
      // Kept here and stored once: the flags share a cache line.
      const bool done = kernels_.grow_phase(blocks_[bi], cgeo_, max_steps, Grew(bi));
      stable[bi] = done ? 1 : 0;
    });
    return std::find(stable.begin(), stable.end(), 0) == stable.end();
  }

  bool Grow() override {
    Unbuilt();
    if (!ShareVectors()) {
      std::vector<char> changed(blocks_.size(), 0);
      RunBlocks(kGrowSteps, [&](int i) {
        const std::size_t bi = static_cast<std::size_t>(i);
        Derived(bi);
        bool c = false;
        kernels_.grow_block(blocks_[bi], cgeo_, Grew(bi), &c);
        changed[bi] = c ? 1 : 0;
      });
      return std::find(changed.begin(), changed.end(), 1) != changed.end();
    }
    // The threads share each block: each pass ends for every part before the next begins (a
    // part's vectors read what the neighbouring parts' vectors are).
    const std::vector<Part> parts = Parts();
    std::vector<char> changed(parts.size(), 0);
    if (std::find(derived_.begin(), derived_.end(), 0) != derived_.end()) {
      RunParts(parts, [&](const Part& pt, std::size_t) {
        kernels_.growth_sources(blocks_[pt.block], cgeo_, pt.v0, pt.v1);
      });
      std::fill(derived_.begin(), derived_.end(), 1);
    }
    RunParts(parts, [&](const Part& pt, std::size_t i) {
      bool c = false;
      kernels_.grow(blocks_[pt.block], cgeo_, pt.v0, pt.v1, Grew(pt.block), &c);
      changed[i] = c ? 1 : 0;
    });
    RunParts(parts, [&](const Part& pt, std::size_t) {
      kernels_.growth_seen(blocks_[pt.block], cgeo_, pt.v0, pt.v1, Grew(pt.block));
    });
    return std::find(changed.begin(), changed.end(), 1) != changed.end();
  }

  void Signal(const std::vector<int>& inject) override {
    for (int i : inject) CheckCell(i, params_.size.cells());
    for (Block& b : blocks_) {
      for (int i : inject) SetPlaneBits(b, packed::kInj, &b.injected, i, ~std::uint64_t{0});
    }
    Step(1);
  }

  void SignalLanes(const LaneInject& inject, int steps) override {
    CheckLaneCount(inject.size(), lanes_, "inject lists");
    for (const std::vector<int>& cells : inject) {
      for (int i : cells) CheckCell(i, params_.size.cells());
    }
    for (int l = 0; l < lanes_; ++l) {
      Block& b = blocks_[static_cast<std::size_t>(l / 64)];
      for (int i : inject[static_cast<std::size_t>(l)]) {
        SetPlaneBits(b, packed::kInj, &b.injected, i, std::uint64_t{1} << (l % 64));
      }
    }
    Step(steps);
  }

  void SignalMasked(const CellLanes& inject, int steps) override {
    CheckMasks(inject);
    for (std::size_t bi = 0; bi < blocks_.size(); ++bi) InjectMasks(inject, bi);
    Step(steps);
  }

  // A group is a block.
  int GroupLanes() const override { return 64; }

  void SignalGroup(int group, const CellLanes& inject, int steps) override {
    CheckMasks(inject);
    CheckGroup(group);
    const std::size_t bi = static_cast<std::size_t>(group);
    InjectMasks(inject, bi);
    if (!built_[bi]) {
      kernels_.build(blocks_[bi], cgeo_, 0, cgeo_.vectors);
      built_[bi] = 1;
    }
    SignalBlock(bi, steps);
  }

  void SignalSteps(int n) override { Step(n); }

  // Each thread takes the next task not yet taken: tasks of uneven length (robots whose
  // episodes have ended take none) keep both threads busy.
  void RunTasks(int tasks, const std::function<void(int)>& task) override {
    struct Job {
      std::atomic<int> next{0};
      int tasks;
      const std::function<void(int)>& task;
    } job{{0}, tasks, task};
    // One captured pointer, so that the pool's job line holds the task itself.
    pool_.Run(std::min(tasks, pool_.threads()), [j = &job](int) {
      for (int i = j->next.fetch_add(1, std::memory_order_relaxed); i < j->tasks;
           i = j->next.fetch_add(1, std::memory_order_relaxed)) {
        j->task(i);
      }
    });
  }

  void SetClamp(const std::vector<int>& cells) override {
    for (int i : cells) CheckCell(i, params_.size.cells());
    for (Block& b : blocks_) {
      ClearPlane(b, packed::kClamp, &b.clamped);
      for (int i : cells) SetPlaneBits(b, packed::kClamp, &b.clamped, i, ~std::uint64_t{0});
    }
  }

  void SetClampLanes(const LaneInject& clamp) override {
    CheckLaneCount(clamp.size(), lanes_, "clamp lists");
    for (const std::vector<int>& cells : clamp) {
      for (int i : cells) CheckCell(i, params_.size.cells());
    }
    for (Block& b : blocks_) ClearPlane(b, packed::kClamp, &b.clamped);
    for (int l = 0; l < lanes_; ++l) {
      Block& b = blocks_[static_cast<std::size_t>(l / 64)];
      for (int i : clamp[static_cast<std::size_t>(l)]) {
        SetPlaneBits(b, packed::kClamp, &b.clamped, i, std::uint64_t{1} << (l % 64));
      }
    }
  }

  void CellInLanes(int index, std::vector<CellWord>* out) const override {
    CheckCell(index, params_.size.cells());
    out->resize(static_cast<std::size_t>(lanes_));
    for (int l0 = 0; l0 < lanes_; l0 += 64) {
      std::uint64_t words[10];
      Gather(index, l0 / 64, words);
      packed::WordsOfLanes(words, std::min(64, lanes_ - l0), out->data() + l0);
    }
  }

  void CellInGroup(int group, int index, std::vector<CellWord>* out) const override {
    CheckCell(index, params_.size.cells());
    CheckGroup(group);
    if (out->size() != static_cast<std::size_t>(lanes_)) {
      throw std::invalid_argument("CellInGroup: expected a word for each of the " +
                                  std::to_string(lanes_) + " lanes");
    }
    std::uint64_t words[10];
    Gather(index, group, words);
    const int l0 = 64 * group;
    packed::WordsOfLanes(words, std::min(64, lanes_ - l0), out->data() + l0);
  }

  CellWord Cell(int index) const override { return LaneCell(0, index); }

  CellWord LaneCell(int lane, int index) const override {
    CheckLane(lane, lanes_);
    CheckCell(index, params_.size.cells());
    std::uint64_t words[10];
    Gather(index, lane / 64, words);
    return packed::WordOfLane(words, lane % 64);
  }

 private:
  void CheckGroup(int group) const {
    if (group < 0 || group >= static_cast<int>(blocks_.size())) {
      throw std::invalid_argument("lane group " + std::to_string(group) + " out of range (0.." +
                                  std::to_string(blocks_.size() - 1) + ")");
    }
  }
  // The ten state planes of cell c for the lanes of block bi, in the order of the canonical
  // cell word's bits: t0 t1 g0 g1 g2 sig a0 a1 a2 a3.
  void Gather(int c, int bi, std::uint64_t out[10]) const {
    const Block& b = blocks_[static_cast<std::size_t>(bi)];
    const std::size_t word = static_cast<std::size_t>(cgeo_.halo + c);
    const int planes[6] = {packed::kT0, packed::kT1, packed::kG0,
                           packed::kG1, packed::kG2, packed::kSig};
    for (int k = 0; k < 6; ++k) out[k] = b.plane[planes[k]][word];
    if (lane_form_ && lane_form_->live(static_cast<std::size_t>(bi))) {
      std::uint64_t x[5];
      lane_form_->CellWords(static_cast<std::size_t>(bi), c, x);
      out[5] = x[0];
      for (int k = 0; k < 4; ++k) out[6 + k] = x[1 + k];
      return;
    }
    const std::uint64_t* acc = Acc(b, c);
    for (int k = 0; k < 4; ++k) out[6 + k] = acc[8 * k];
  }
  // Counter bit 0 of cell c in block b; bit k is 8 k words further.
  static std::uint64_t* Acc(const Block& b, int c) {
    return b.record + ((c >> 3) * packed::kRecord + packed::kAcc) * 8 + (c & 7);
  }

  void CheckGenome(const Genome& genome) const {
    if (genome.size != params_.size) {
      throw std::invalid_argument("genome size " + genome.size.str() +
                                  " does not match the machine size " + params_.size.str());
    }
  }

  // Spec 4: loads genome_of(l) into every lane l (neurons from seeds, everything else BLANK,
  // signals and counters 0) on the engine's threads, a task per block, or per share of its cells
  // when there are fewer blocks than threads (so that tasks write different cache lines): each
  // word of a cell's planes made from its 64 lanes' genes at once and stored whole (the bits of
  // lanes beyond the batch stay zero, as they are from the start).
  template <class GenomeOf>
  void LoadBlocks(GenomeOf genome_of) {
    // The lanes' signaling state is replaced, not moved back.
    if (lane_form_) lane_form_->Drop();
    const int n = params_.size.cells();
    const int blocks = static_cast<int>(blocks_.size());
    const int shares = blocks < pool_.threads() ? pool_.threads() : 1;
    RunTasks(blocks * shares, [&](int task) {
      const int bi = task / shares, share = task % shares;
      Block& b = blocks_[static_cast<std::size_t>(bi)];
      const int i0 = n * share / shares, i1 = n * (share + 1) / shares;
      const int l0 = bi * 64;
      const int count = std::min(64, lanes_ - l0);
      for (int i = i0; i < i1; ++i) {
        std::uint64_t m[6] = {}, t0 = 0, g1 = 0, g2 = 0;
        for (int j = 0; j < count; ++j) {
          const std::uint8_t gene = genome_of(l0 + j).genes[static_cast<std::size_t>(i)];
          const int k = GeneSeed(gene);
          for (int d = 0; d < 6; ++d) {
            m[d] |= static_cast<std::uint64_t>((GeneMask(gene) >> d) & 1) << j;
          }
          t0 |= std::uint64_t{k != 0} << j;
          g1 |= std::uint64_t{k == 2} << j;
          g2 |= std::uint64_t{k == 3} << j;
        }
        const std::size_t word = static_cast<std::size_t>(cgeo_.halo + i);
        for (int d = 0; d < 6; ++d) {
          // Only the mask bits toward a neighbour are kept (the growth data reads no other).
          const bool inside = cgeo_.inside[static_cast<std::size_t>(d * cgeo_.span() + i)];
          b.plane[packed::kM0 + d][word] = inside ? m[d] : 0;
        }
        b.plane[packed::kT0][word] = t0;
        b.plane[packed::kT1][word] = 0;
        b.plane[packed::kG0][word] = 0;
        b.plane[packed::kG1][word] = g1;
        b.plane[packed::kG2][word] = g2;
        b.plane[packed::kSig][word] = 0;
        std::uint64_t* acc = Acc(b, i);
        for (int a = 0; a < 4; ++a) acc[8 * a] = 0;
      }
    });
    Unbuilt();
    std::fill(derived_.begin(), derived_.end(), 0);
    for (Block& b : blocks_) {
      ClearPlane(b, packed::kInj, &b.injected);
      ClearPlane(b, packed::kClamp, &b.clamped);
    }
  }

  // Derives a block's growth data once after loading (not every step: the flags share a cache
  // line).
  void Derived(std::size_t block) {
    if (derived_[block]) return;
    kernels_.growth_sources(blocks_[block], cgeo_, 0, cgeo_.vectors);
    derived_[block] = 1;
  }

  // Sets bits of cell index in plane k of b, listing the cell in cells (the cells whose words
  // of that plane may be non-zero).
  void SetPlaneBits(Block& b, int k, std::vector<int>* cells, int index, std::uint64_t bits) {
    const int p = cgeo_.halo + index;
    b.plane[k][p] |= bits;
    cells->push_back(p);
  }
  // Zeroes the listed cells of plane k and empties the list.
  static void ClearPlane(Block& b, int k, std::vector<int>* cells) {
    for (int p : *cells) b.plane[k][p] = 0;
    cells->clear();
  }

  // A share of a growth step: vectors [v0, v1) of one block.
  struct Part {
    std::size_t block;
    int v0, v1;
  };
  // Each block's vectors split between the threads, block-major.
  std::vector<Part> Parts() const {
    const int vectors = cgeo_.vectors;
    const int threads = pool_.threads();
    std::vector<Part> parts;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      for (int t = 0; t < threads; ++t) {
        parts.push_back({b, vectors * t / threads, vectors * (t + 1) / threads});
      }
    }
    return parts;
  }
  // Whether the threads share each block's vectors in a growth step: when a block's step is
  // long enough to repay a barrier and the blocks do not divide evenly between the threads; then
  // each thread keeps its share of the block's growth data in its own cache.
  bool ShareVectors() const {
    const int threads = pool_.threads();
    const bool uneven = blocks_.size() % static_cast<std::size_t>(threads) != 0;
    return uneven && threads > 1 && Work(1) >= kMinSplitCells;
  }
  // Words of one block's plane x steps: the work of a job of `steps` steps on one block.
  long Work(int steps) const { return static_cast<long>(steps) * cgeo_.stride; }

  // Runs task(part, index) on every part, on the worker threads.
  template <class Task>
  void RunParts(const std::vector<Part>& parts, const Task& task) {
    pool_.Run(static_cast<int>(parts.size()), [&parts, &task](int i) {
      task(parts[static_cast<std::size_t>(i)], static_cast<std::size_t>(i));
    });
  }
  // Runs task(i) for every block i, a job of `steps` steps on each: on the worker threads when
  // there is enough work to repay waking them, thread t taking blocks t, t + threads, ... (the
  // same blocks every job, so that a block's lines stay in one core's cache), else on this
  // thread. With `reverse`, each thread takes the same blocks in the opposite order: a thread's
  // last blocks of one job, still in its first-level cache, are then its first of the next.
  template <class Task>
  void RunBlocks(int steps, const Task& task, bool reverse = false) {
    const int n = static_cast<int>(blocks_.size());
    if (n > 1 && Parallel(steps, blocks_.size())) {
      pool_.Run(n, task, reverse);
    } else {
      for (int k = 0; k < n; ++k) task(reverse ? n - 1 - k : k);
    }
  }
  // Whether a job of `steps` steps on `parts` whole blocks repays waking the workers.
  bool Parallel(int steps, std::size_t parts) const {
    return Work(steps) * static_cast<long>(parts) >= kMinParallelCells;
  }
  // Words x steps of a job, summed over its blocks, below which threads cost more than they
  // save: 4,096 words take about 2 us for a signaling step, about what a handoff to the workers
  // costs. A growth step counts as kGrowSteps signaling steps (its cost per word).
  static constexpr long kMinParallelCells = 4096;
  static constexpr int kGrowSteps = 2;
  // A whole growth phase (GrowUntilStable) counts as this many growth steps: random modules
  // grow in 10 to 20.
  static constexpr int kGrowPhaseSteps = 16;
  // Words of a block's plane below which sharing its vectors in a growth step costs more than
  // it saves (the barrier after each pass takes one to several microseconds on shared cores): a
  // 32x32x32 block's (34,816 words) is the smallest shared.
  static constexpr long kMinSplitCells = 32768;

  void CheckMasks(const CellLanes& inject) const {
    CheckLaneMasks(inject, lanes_);
    const int cells = params_.size.cells();
    for (int i : inject.cells) {
      if (i < 0 || i >= cells) CheckCell(i, cells);
    }
  }
  // Sets the inject bits of block bi's lanes from their masks in inject.
  void InjectMasks(const CellLanes& inject, std::size_t bi) {
    const std::size_t words = static_cast<std::size_t>((lanes_ + 63) / 64);
    Block& b = blocks_[bi];
    if (b.injected.empty() && b.clamped.empty()) {
      InjectCellMasks(inject, bi, words);
      return;
    }
    for (std::size_t k = 0; k < inject.cells.size(); ++k) {
      const std::uint64_t m = inject.masks[k * words + bi];
      if (m == 0) continue;
      const int p = cgeo_.halo + inject.cells[k];
      b.plane[packed::kInj][p] |= m;
      b.injected.push_back(p);
    }
  }
  // InjectMasks for a block with no inject or clamp bits set yet:
  // one pass, without branches on the masks, which also lists the vectors that hold an
  // injected cell when the cells come in ascending order (Sorted then has nothing to do).
  void InjectCellMasks(const CellLanes& inject, std::size_t bi, std::size_t words) {
    Block& b = blocks_[bi];
    const std::size_t count = inject.cells.size();
    std::uint64_t* plane = b.plane[packed::kInj];
    const std::uint64_t* masks = inject.masks.data() + bi;
    b.injected.resize(count);
    b.fixed.resize(count);
    std::size_t ni = 0, nf = 0;
    bool ascending = true;
    int last = -1, last_vector = -1;  // in registers: no chain through the lists' stores
    for (std::size_t k = 0; k < count; ++k) {
      const int c = inject.cells[k];
      const std::uint64_t m = masks[k * words];
      const int p = cgeo_.halo + c;
      plane[static_cast<std::size_t>(p)] |= m;
      b.injected[ni] = p;
      ni += m != 0 ? 1u : 0u;
      ascending &= c > last;
      last = c;
      const int v = c / 8;
      const bool new_vector = (m != 0) & (v != last_vector);
      b.fixed[nf] = v;
      nf += new_vector ? 1u : 0u;
      last_vector = new_vector ? v : last_vector;
    }
    b.injected.resize(ni);
    b.fixed.resize(nf);
    b.fixed_ready = ascending;
  }
  // The injected and clamped cells of a block sorted once, and the vectors that hold them.
  void Sorted(Block& b) const {
    if (b.fixed_ready) {  // InjectCellMasks listed them
      b.fixed_ready = false;
      return;
    }
    for (std::vector<int>* cells : {&b.injected, &b.clamped}) {
      if (!std::is_sorted(cells->begin(), cells->end())) std::sort(cells->begin(), cells->end());
      cells->erase(std::unique(cells->begin(), cells->end()), cells->end());
    }
    b.fixed.clear();
    for (const std::vector<int>* cells : {&b.injected, &b.clamped}) {
      for (int p : *cells) b.fixed.push_back((p - cgeo_.halo) / 8);
    }
    if (!b.clamped.empty()) std::sort(b.fixed.begin(), b.fixed.end());
    b.fixed.erase(std::unique(b.fixed.begin(), b.fixed.end()), b.fixed.end());
  }
  // The blocks' static records (which cells take which neighbour's signal) are built from their
  // grown state before their first signaling step. In the lanes form the signals and counters
  // come back to the blocks' planes then (growth reads and keeps them there).
  void Unbuilt() {
    std::fill(built_.begin(), built_.end(), 0);
    if (!lane_form_ || !lane_form_->any_live()) return;
    RunBlocks(kLaneMoveSteps, [this](int i) {
      const std::size_t bi = static_cast<std::size_t>(i);
      lane_form_->From(bi, blocks_[bi]);
    });
  }
  // steps signaling steps of lanes [j0, j1) of block bi in the lanes form.
  void LaneSteps(std::size_t bi, int j0, int j1, int steps) {
    j1 = std::min(j1, lanes_ - static_cast<int>(bi) * 64);
    lane_form_->Steps(bi, blocks_[bi], j0, j1, steps, kernels_, config_);
  }

  void Step(int steps) {
    if (std::find(built_.begin(), built_.end(), 0) != built_.end()) {
      RunBlocks(1, [&](int i) {
        const std::size_t bi = static_cast<std::size_t>(i);
        if (!built_[bi]) kernels_.build(blocks_[bi], cgeo_, 0, cgeo_.vectors);
      });
      std::fill(built_.begin(), built_.end(), 1);
    }
    if (lane_form_ && SplitLanes(steps)) {
      StepSplitLanes(steps);
      return;
    }
    // Whole blocks, each prepared, stepped and cleared by the thread that runs it (the same
    // thread every call), so that no line of a block moves between the cores between calls;
    // in the opposite order every other call, so that the blocks a thread ran last start it.
    reverse_blocks_ = !reverse_blocks_;
    RunBlocks(
        steps, [this, steps](int i) { SignalBlock(static_cast<std::size_t>(i), steps); },
        reverse_blocks_);
  }

  // The lanes form steps whole blocks per thread when they divide evenly between the threads,
  // else each block's lanes split between them (lanes step alone: no barrier).
  bool SplitLanes(int steps) const {
    return blocks_.size() % static_cast<std::size_t>(pool_.threads()) != 0 &&
           Parallel(steps, blocks_.size());
  }
  void StepSplitLanes(int steps) {
    const int threads = pool_.threads();
    const int n = static_cast<int>(blocks_.size());
    for (int bi = 0; bi < n; ++bi) {
      lane_form_->To(static_cast<std::size_t>(bi), blocks_[static_cast<std::size_t>(bi)]);
      Sorted(blocks_[static_cast<std::size_t>(bi)]);
    }
    pool_.Run(threads, [this, steps, threads, n](int t) {
      for (int bi = 0; bi < n; ++bi) {
        LaneSteps(static_cast<std::size_t>(bi), 64 * t / threads, 64 * (t + 1) / threads, steps);
      }
    });
    for (int bi = 0; bi < n; ++bi) {
      lane_form_->Flip(static_cast<std::size_t>(bi), steps);
      Block& b = blocks_[static_cast<std::size_t>(bi)];
      ClearPlane(b, packed::kInj, &b.injected);
    }
  }

  // A whole block's signaling job: its inject and clamp lists prepared, its steps, its inject
  // bits cleared.
  void SignalBlock(std::size_t bi, int steps) {
    Block& b = blocks_[bi];
    Sorted(b);
    if (lane_form_) {
      lane_form_->To(bi, b);
      LaneSteps(bi, 0, 64, steps);
      lane_form_->Flip(bi, steps);
    } else if (steps > 0) {
      kernels_.signal(b, cgeo_, config_, steps);
    }
    ClearPlane(b, packed::kInj, &b.injected);
  }

  MachineParams params_;
  int lanes_;
  CellGeometry cgeo_;
  const KernelTable& kernels_;
  WorkerPool pool_;
  packed::SignalConfig config_;
  std::unique_ptr<std::uint64_t, AlignedFree> storage_;
  std::vector<Block> blocks_;
  std::vector<char> built_;      // per block: its static records are built
  bool reverse_blocks_ = false;  // the last signaling job ran each thread's blocks in reverse
  // Per block: its growth data is that of the current types, and the vectors that grew in the
  // last growth step.
  std::vector<char> derived_;
  std::vector<std::uint8_t*> grew_;  // in the block's storage
  std::uint8_t* Grew(std::size_t block) { return grew_[block]; }
  // The lanes form of the signaling records, where a block's cell records exceed
  // kCachedRecordBytes; null otherwise.
  std::unique_ptr<packed::LaneForm> lane_form_;
  // Moving a block's signaling state to or from its lanes counts as this many steps.
  static constexpr int kLaneMoveSteps = 8;
};

}  // namespace

std::unique_ptr<Engine> MakePackedEngine(const MachineParams& params,
                                         const EngineOptions& options) {
  CheckParams(params);
  CheckOptions(options);
  const Isa isa = options.isa == Isa::kAuto ? PackedIsas().front() : options.isa;
  if (!packed::CpuRuns(isa)) {
    throw std::invalid_argument(std::string("this CPU cannot run the ") + IsaName(isa) + " kernel");
  }
  return std::make_unique<PackedEngine>(params, options, packed::KernelsOf(isa));
}

std::string PackedIsaOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->isa() : std::string();
}

std::string PackedRecordsOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->records() : std::string();
}

}  // namespace codi
