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
namespace packed {

Geometry::Geometry(int gx, int gy, int gz) : x(gx), y(gy), z(gz) {
  px = x + 2;
  pxy = px * (y + 2);
  padded = pxy * (z + 2);
  const int off[6] = {1, -1, px, -px, pxy, -pxy};
  std::copy(off, off + 6, offset);
}

CellGeometry::CellGeometry(int gx, int gy, int gz) : x(gx), y(gy), z(gz) {
  cells = x * y * z;
  vectors = (cells + 7) / 8;
  halo = (x * y + 7) / 8 * 8;
  stride = 2 * halo + 8 * vectors;
  const int off[6] = {1, -1, x, -x, x * y, -(x * y)};
  std::copy(off, off + 6, offset);
  inside.assign(static_cast<std::size_t>(6 * span()), 0);
  for (int c = 0; c < cells; ++c) {
    const int cx = c % x, cy = (c / x) % y, cz = c / (x * y);
    const bool has[6] = {cx + 1 < x, cx > 0, cy + 1 < y, cy > 0, cz + 1 < z, cz > 0};
    for (int d = 0; d < 6; ++d) {
      inside[static_cast<std::size_t>(d * span() + c)] = has[d] ? ~std::uint64_t{0} : 0;
    }
  }
  inside_bits.assign(static_cast<std::size_t>(8 * vectors), 0);
  for (int c = 0; c < cells; ++c) {
    for (int d = 0; d < 6; ++d) {
      if (inside[static_cast<std::size_t>(d * span() + c)] != 0) {
        inside_bits[static_cast<std::size_t>(8 * (c / 8) + d)] |=
            static_cast<std::uint8_t>(1 << (c % 8));
      }
    }
  }
}

LaneGeometry::LaneGeometry(int gx, int gy, int gz) : x(gx), y(gy), z(gz) {
  cells = x * y * z;
  vectors = (cells + 511) / 512;
  // The farthest read of a neighbour: x * y bits before or after, and one byte beyond.
  halo = (x * y / 8 + 2 + 63) / 64;
  const int off[6] = {1, -1, x, -x, x * y, -(x * y)};
  std::copy(off, off + 6, offset);
}

}  // namespace packed

namespace {

// The cells layout's growth form for EngineOptions::growth; an unknown name is an error.
packed::GrowthForm GrowthFormNamed(const std::string& name) {
  if (name == "sent") return packed::GrowthForm::kSent;
  if (name == "sources" || name == "auto") return packed::GrowthForm::kSources;
  throw std::invalid_argument("unknown growth form '" + name +
                              "' (expected auto, sent or sources)");
}

// The signaling logics by their names in EngineOptions::signaling.
struct NamedLogic {
  const char* name;
  packed::SignalLogic logic;
};
constexpr NamedLogic kSignalLogics[] = {{"mux", packed::SignalLogic::kMux},
                                        {"tree", packed::SignalLogic::kTree},
                                        {"adders", packed::SignalLogic::kAdders}};
// The logic named name; an unknown name is an error.
packed::SignalLogic LogicNamed(const std::string& name) {
  for (const NamedLogic& l : kSignalLogics) {
    if (name == l.name) return l.logic;
  }
  throw std::invalid_argument("unknown signaling logic '" + name +
                              "' (expected mux, tree or adders)");
}

using packed::Block;
using packed::CellGeometry;
using packed::Geometry;
using packed::KernelTable;
using packed::LaneGeometry;

bool CpuHas(const std::string& isa) {
  if (isa == "generic") return true;
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (isa == "avx2") return __builtin_cpu_supports("avx2");
  if (isa == "avx512")
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
#endif
  return false;
}

const KernelTable& Kernels(const std::string& isa) {
#if defined(__x86_64__)
  if (isa == "avx512") return packed::Avx512Kernels();
  if (isa == "avx2") return packed::Avx2Kernels();
#endif
  return packed::GenericKernels();
}

struct AlignedFree {
  void operator()(std::uint64_t* p) const { std::free(p); }
};

class PackedEngine : public Engine {
 public:
  PackedEngine(const MachineParams& params, const EngineOptions& options,
               const KernelTable& kernels)
      : params_(params),
        lanes_(options.lanes),
        cells_(options.layout == "cells"),
        geo_(params.size.x, params.size.y, params.size.z),
        cgeo_(params.size.x, params.size.y, params.size.z),
        lgeo_(params.size.x, params.size.y, params.size.z),
        form_(GrowthFormNamed(options.growth)),
        kernels_(kernels),
        pool_(options.threads) {
    // Blocks as wide as the lanes allow, up to 8 words (512 lanes): wider vectors cost the same
    // instructions per cell for more lanes. Threads take whole blocks, or share one block's rows
    // when its steps are long enough to repay a barrier after each; when they are not, the
    // blocks are made narrower (but at least two words wide) so that every thread has one.
    // The cells layout has blocks of 64 lanes.
    const int words = (lanes_ + 63) / 64;
    const int threads = options.threads;
    words_ = 1;
    while (!cells_ && words_ < words && words_ < 8) words_ *= 2;
    if (!cells_ && (words + words_ - 1) / words_ < threads &&
        static_cast<long>(geo_.padded) * words_ < kMinSplitWork) {
      const int per_thread = std::max(std::min(words, 2), (words + threads - 1) / threads);
      words_ = 1;
      while (words_ < per_thread && words_ < 8) words_ *= 2;
    }
    level_ = words_ == 1 ? 0 : words_ == 2 ? 1 : words_ == 4 ? 2 : 3;
    const int blocks = (words + words_ - 1) / words_;
    const std::size_t plane_words =
        cells_ ? static_cast<std::size_t>(cgeo_.stride) : Index(geo_.padded, 0);
    const std::size_t record_words = cells_ ? static_cast<std::size_t>(cgeo_.span()) : plane_words;
    const int planes = cells_ ? packed::kCellPlanes : packed::kPlanes;
    // The cells layout: after the records, a byte per vector, whether some lane grew in the
    // last growth step, in cache lines of the block's own (blocks on different threads write
    // theirs every vector of every step).
    const std::size_t grew_words =
        cells_ ? (static_cast<std::size_t>(cgeo_.vectors) + 63) / 64 * 8 : 0;
    const std::size_t block_words = plane_words * static_cast<std::size_t>(planes) +
                                    record_words * packed::kRecord + grew_words;
    // aligned_alloc takes only sizes that are a multiple of the alignment.
    const std::size_t bytes =
        (block_words * sizeof(std::uint64_t) * static_cast<std::size_t>(blocks) + 63) / 64 * 64;
    storage_.reset(static_cast<std::uint64_t*>(std::aligned_alloc(64, bytes)));
    if (!storage_) throw std::bad_alloc();
    std::memset(storage_.get(), 0, bytes);
    blocks_.resize(static_cast<std::size_t>(blocks));
    built_.assign(static_cast<std::size_t>(blocks), 0);
    if (cells_) {
      sent_.assign(static_cast<std::size_t>(blocks), 0);
    }
    for (int bi = 0; bi < blocks; ++bi) {
      Block& b = blocks_[static_cast<std::size_t>(bi)];
      std::uint64_t* base = storage_.get() + block_words * static_cast<std::size_t>(bi);
      b.words = words_;
      for (int k = 0; k < planes; ++k) {
        // The cells kernels find plane k at plane 0 + k * stride (but the signal planes).
        b.plane[k] = base + plane_words * static_cast<std::size_t>(k);
      }
      b.record = base + plane_words * static_cast<std::size_t>(planes);
      grew_.push_back(reinterpret_cast<std::uint8_t*>(b.record + record_words * packed::kRecord));
    }
    config_.threshold = params.threshold;
    config_.dendrite_or = params.dendrite == Dendrite::kOr;
    config_.logic = LogicNamed(options.signaling);
    lanes_form_ = cells_ && (options.records == "lanes" ||
                             (options.records == "auto" && !packed::RecordsCached(cgeo_)));
    if (lanes_form_) {
      const std::size_t lane_bytes =
          static_cast<std::size_t>(lgeo_.Words()) * 8 * 64 * blocks_.size();
      lane_store_.reset(static_cast<std::uint64_t*>(std::aligned_alloc(64, lane_bytes)));
      if (!lane_store_) throw std::bad_alloc();
      std::memset(lane_store_.get(), 0, lane_bytes);
      lane_live_.assign(blocks_.size(), 0);
      lane_plane_.assign(blocks_.size(), 0);
    }
  }

  const MachineParams& params() const override { return params_; }
  std::string name() const override { return "packed"; }
  std::string layout() const { return cells_ ? "cells" : "planes"; }
  // The cells layout's growth form, "" for the planes layout.
  std::string growth() const {
    if (!cells_) return "";
    return form_ == packed::GrowthForm::kSent ? "sent" : "sources";
  }
  std::string signaling() const {
    for (const NamedLogic& l : kSignalLogics) {
      if (l.logic == config_.logic) return l.name;
    }
    return "";
  }
  // The form of the signaling records: "lanes" or "cells"; "" for the planes layout.
  std::string records() const {
    if (!cells_) return "";
    return lanes_form_ ? "lanes" : "cells";
  }
  int lanes() const override { return lanes_; }
  std::string isa() const { return kernels_.isa; }
  int block_lanes() const { return 64 * words_; }

  void Load(const Genome& genome) override {
    CheckGenome(genome);
    LoadBlocks([&](int) -> const Genome& { return genome; });
  }

  void LoadLanes(const std::vector<Genome>& genomes) override {
    CheckLaneCount(genomes.size(), lanes_, "genomes");
    for (const Genome& g : genomes) CheckGenome(g);
    LoadBlocks([&](int l) -> const Genome& { return genomes[static_cast<std::size_t>(l)]; });
  }

  // The cells layout with whole blocks per task: each block runs its steps while it sits in
  // the core's cache, with no wait for the other blocks between steps.
  bool GrowUntilStable(int max_steps) override {
    if (!cells_ || ShareRows(1)) return Engine::GrowUntilStable(max_steps);
    Unbuilt();
    std::vector<char> stable(blocks_.size(), 0);
    RunBlocks(kGrowSteps * kGrowPhaseSteps, [&](int i) {
      const std::size_t bi = static_cast<std::size_t>(i);
      bool done = false;  // kept here and stored once: the flags share a cache line
      if (form_ == packed::GrowthForm::kSources) {
        Derived(bi);
        done = kernels_.cell_grow_phase(blocks_[bi], cgeo_, max_steps, Grew(bi));
      } else {
        for (int step = 0; step < max_steps && !done; ++step) done = !GrowBlock(bi);
      }
      stable[bi] = done ? 1 : 0;
    });
    return std::find(stable.begin(), stable.end(), 0) == stable.end();
  }

  bool Grow() override {
    Unbuilt();
    const std::vector<Part> parts = Parts(1);
    std::vector<char> changed(parts.size(), 0);
    if (!cells_) {
      RunParts(parts, 1, [&](const Part& pt, std::size_t i) {
        bool c = false;
        kernels_.grow[level_](blocks_[pt.block], geo_, pt.row0, pt.row1, &c);
        changed[i] = c ? 1 : 0;
      });
      for (Block& b : blocks_) {
        std::swap(b.plane[packed::kT0], b.plane[packed::kNextT0]);
        std::swap(b.plane[packed::kT1], b.plane[packed::kNextT1]);
        std::swap(b.plane[packed::kG0], b.plane[packed::kNextG0]);
        std::swap(b.plane[packed::kG1], b.plane[packed::kNextG1]);
        std::swap(b.plane[packed::kG2], b.plane[packed::kNextG2]);
      }
    } else if (!Split(parts)) {
      RunBlocks(kGrowSteps, [&](int i) {
        const std::size_t bi = static_cast<std::size_t>(i);
        changed[bi] = GrowBlock(bi) ? 1 : 0;
      });
    } else {
      // The threads share a block: each pass ends for every part before the next begins (a
      // part's vectors receive what the neighbouring parts' vectors sent).
      if (std::find(sent_.begin(), sent_.end(), 0) != sent_.end()) {
        RunParts(parts, kGrowSteps, [&](const Part& pt, std::size_t) {
          kernels_.cell_growth_sent(blocks_[pt.block], cgeo_, form_, pt.row0, pt.row1);
        });
        std::fill(sent_.begin(), sent_.end(), 1);
      }
      RunParts(parts, kGrowSteps, [&](const Part& pt, std::size_t i) {
        bool c = false;
        kernels_.cell_grow(blocks_[pt.block], cgeo_, form_, pt.row0, pt.row1, Grew(pt.block), &c);
        changed[i] = c ? 1 : 0;
      });
      RunParts(parts, kGrowSteps, [&](const Part& pt, std::size_t) {
        kernels_.cell_growth_resend(blocks_[pt.block], cgeo_, form_, pt.row0, pt.row1,
                                    Grew(pt.block));
      });
    }
    return std::find(changed.begin(), changed.end(), 1) != changed.end();
  }

  void Signal(const std::vector<int>& inject) override {
    for (int i : inject) CheckCell(i, params_.size.cells());
    for (Block& b : blocks_) {
      for (int i : inject) SetInjectWord(b, i, ~std::uint64_t{0}, -1);
    }
    Step(1);
  }

  void SignalLanes(const LaneInject& inject, int steps) override {
    CheckLaneCount(inject.size(), lanes_, "inject lists");
    for (const std::vector<int>& cells : inject) {
      for (int i : cells) CheckCell(i, params_.size.cells());
    }
    const int lanes_per_block = 64 * words_;
    for (int l = 0; l < lanes_; ++l) {
      Block& b = blocks_[static_cast<std::size_t>(l / lanes_per_block)];
      const int in_block = l % lanes_per_block;
      for (int i : inject[static_cast<std::size_t>(l)]) {
        SetInjectWord(b, i, std::uint64_t{1} << (in_block % 64), in_block / 64);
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
  int GroupLanes() const override { return 64 * words_; }

  void SignalGroup(int group, const CellLanes& inject, int steps) override {
    CheckMasks(inject);
    if (group < 0 || group >= static_cast<int>(blocks_.size())) {
      throw std::invalid_argument("lane group " + std::to_string(group) + " out of range (0.." +
                                  std::to_string(blocks_.size() - 1) + ")");
    }
    const std::size_t bi = static_cast<std::size_t>(group);
    InjectMasks(inject, bi);
    Block& b = blocks_[bi];
    if (!built_[bi]) {
      if (cells_) {
        kernels_.cell_build(b, cgeo_, 0, cgeo_.vectors);
      } else {
        kernels_.build[level_](b, geo_, 0, geo_.y * geo_.z);
      }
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
      ClearClamp(b);
      for (int i : cells) SetClampWord(b, i, ~std::uint64_t{0}, -1);
    }
  }

  void SetClampLanes(const LaneInject& clamp) override {
    CheckLaneCount(clamp.size(), lanes_, "clamp lists");
    for (const std::vector<int>& cells : clamp) {
      for (int i : cells) CheckCell(i, params_.size.cells());
    }
    for (Block& b : blocks_) ClearClamp(b);
    const int lanes_per_block = 64 * words_;
    for (int l = 0; l < lanes_; ++l) {
      Block& b = blocks_[static_cast<std::size_t>(l / lanes_per_block)];
      const int in_block = l % lanes_per_block;
      for (int i : clamp[static_cast<std::size_t>(l)]) {
        SetClampWord(b, i, std::uint64_t{1} << (in_block % 64), in_block / 64);
      }
    }
  }

  void CellInLanes(int index, std::vector<CellWord>* out) const override {
    CheckCell(index, params_.size.cells());
    out->resize(static_cast<std::size_t>(lanes_));
    const int p = Padded(index);
    for (int l0 = 0; l0 < lanes_; l0 += 64) {
      std::uint64_t words[10];
      Gather(p, l0 / 64, words);
      WordsOfLanes(words, std::min(64, lanes_ - l0), out->data() + l0);
    }
  }

  void CellInGroup(int group, int index, std::vector<CellWord>* out) const override {
    CheckCell(index, params_.size.cells());
    if (group < 0 || group >= static_cast<int>(blocks_.size())) {
      throw std::invalid_argument("lane group " + std::to_string(group) + " out of range (0.." +
                                  std::to_string(blocks_.size() - 1) + ")");
    }
    if (out->size() != static_cast<std::size_t>(lanes_)) {
      throw std::invalid_argument("CellInGroup: expected a word for each of the " +
                                  std::to_string(lanes_) + " lanes");
    }
    const int p = Padded(index);
    const int end = std::min(lanes_, (group + 1) * 64 * words_);
    for (int l0 = group * 64 * words_; l0 < end; l0 += 64) {
      std::uint64_t words[10];
      Gather(p, l0 / 64, words);
      WordsOfLanes(words, std::min(64, end - l0), out->data() + l0);
    }
  }

  CellWord Cell(int index) const override { return LaneCell(0, index); }

  CellWord LaneCell(int lane, int index) const override {
    CheckLane(lane, lanes_);
    CheckCell(index, params_.size.cells());
    std::uint64_t words[10];
    Gather(Padded(index), lane / 64, words);
    return WordOfLane(words, lane % 64);
  }

 private:
  // The ten state planes of padded cell p for lanes 64*w .. 64*w+63 of the batch, in the order
  // of the canonical cell word's bits: t0 t1 g0 g1 g2 sig a0 a1 a2 a3.
  void Gather(int p, int w, std::uint64_t out[10]) const {
    const int words_per_block = words_;
    const Block& b = blocks_[static_cast<std::size_t>(w / words_per_block)];
    const int in_block = w % words_per_block;
    const std::size_t word = Index(p, in_block);
    const int planes[6] = {packed::kT0, packed::kT1, packed::kG0,
                           packed::kG1, packed::kG2, packed::kSig};
    for (int k = 0; k < 6; ++k) out[k] = b.plane[planes[k]][word];
    const std::size_t bi = static_cast<std::size_t>(w / words_per_block);
    if (lanes_form_ && lane_live_[bi]) {
      std::uint64_t x[5];
      packed::LaneCellWords(lgeo_, LaneStore(bi), lane_plane_[bi], p - cgeo_.halo, x);
      out[5] = x[0];
      for (int k = 0; k < 4; ++k) out[6 + k] = x[1 + k];
      return;
    }
    const std::uint64_t* acc = Acc(b, p, in_block);
    for (int k = 0; k < 4; ++k) out[6 + k] = acc[k * AccStep()];
  }
  // Lane j's canonical cell word from Gather's planes.
  static CellWord WordOfLane(const std::uint64_t words[10], int j) {
    int v = 0;
    for (int k = 0; k < 10; ++k) v |= static_cast<int>((words[k] >> j) & 1) << k;
    return static_cast<CellWord>(v);
  }
  // Lanes 0..n-1's canonical cell words from Gather's planes, eight lanes at a time: a byte
  // of each plane (eight lanes' bits) spread to bit 0 of eight bytes, shifted to the plane's
  // bit of the word, gives eight lanes' words at once (bits 0-7 in lo, 8-9 in hi).
  static void WordsOfLanes(const std::uint64_t words[10], int n, CellWord* out) {
    constexpr std::uint64_t kOnes = 0x0101010101010101, kDiagonal = 0x8040201008040201,
                            kLow7 = 0x7F7F7F7F7F7F7F7F;
    for (int j0 = 0; j0 < n; j0 += 8) {
      std::uint64_t lo = 0, hi = 0;
      for (int k = 0; k < 10; ++k) {
        // Byte i of the product holds the byte; the mask keeps its bit i there; adding 0x7F
        // carries a set bit to bit 7 of its byte (never beyond), which the shift takes to bit 0.
        const std::uint64_t byte = (words[k] >> j0) & 0xFF;
        const std::uint64_t spread = ((((byte * kOnes) & kDiagonal) + kLow7) >> 7) & kOnes;
        if (k < 8) {
          lo |= spread << k;
        } else {
          hi |= spread << (k - 8);
        }
      }
      const int m = std::min(8, n - j0);
      for (int i = 0; i < m; ++i) {
        out[j0 + i] = static_cast<CellWord>(((lo >> (8 * i)) & 0xFF) | ((hi >> (8 * i)) & 3) << 8);
      }
    }
  }
  // Word w of padded cell p in a plane.
  std::size_t Index(int p, int w) const {
    return static_cast<std::size_t>(p) * static_cast<std::size_t>(words_) +
           static_cast<std::size_t>(w);
  }
  // Word w of counter bit 0 of padded cell p; bit k is AccStep() words further.
  std::uint64_t* Acc(const Block& b, int p, int w) const {
    if (cells_) {
      const int c = p - cgeo_.halo;
      return b.record + ((c >> 3) * packed::kRecord + packed::kAcc) * 8 + (c & 7);
    }
    return b.record + Index(p * packed::kRecord + packed::kAcc, w);
  }
  std::ptrdiff_t AccStep() const { return cells_ ? 8 : words_; }
  // Where a cell's words are in a plane (in K-word vectors).
  int Padded(int index) const {
    if (cells_) return cgeo_.halo + index;
    const Size& s = params_.size;
    return geo_.Padded(index % s.x, (index / s.x) % s.y, index / (s.x * s.y));
  }

  void CheckGenome(const Genome& genome) const {
    if (genome.size != params_.size) {
      throw std::invalid_argument("genome size " + genome.size.str() +
                                  " does not match the machine size " + params_.size.str());
    }
  }

  // Spec 4: loads genome_of(l) into every lane l (neurons from seeds, everything else BLANK,
  // signals and counters 0) on the engine's threads, a task per block, or per
  // share of its cells when there are fewer blocks than threads (so that tasks write different
  // cache lines): each word of a cell's planes made from its 64 lanes' genes at once and stored
  // whole (the bits of lanes beyond the batch stay zero, as they are from the start).
  template <class GenomeOf>
  void LoadBlocks(GenomeOf genome_of) {
    // The lanes' signaling state is replaced, not moved back.
    if (lanes_form_) std::fill(lane_live_.begin(), lane_live_.end(), 0);
    const int n = params_.size.cells();
    const int blocks = static_cast<int>(blocks_.size());
    const int shares = blocks < pool_.threads() ? pool_.threads() : 1;
    RunTasks(blocks * shares, [&](int task) {
      const int bi = task / shares, share = task % shares;
      Block& b = blocks_[static_cast<std::size_t>(bi)];
      const int i0 = n * share / shares, i1 = n * (share + 1) / shares;
      for (int w = 0; w < words_; ++w) {
        const int l0 = (bi * words_ + w) * 64;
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
          const std::size_t word = Index(Padded(i), w);
          for (int d = 0; d < 6; ++d) {
            // The cells layout keeps only the mask bits toward a neighbour (GrowthResendVector).
            const bool inside =
                !cells_ || cgeo_.inside[static_cast<std::size_t>(d * cgeo_.span() + i)];
            b.plane[packed::kM0 + d][word] = inside ? m[d] : 0;
          }
          b.plane[packed::kT0][word] = t0;
          b.plane[packed::kT1][word] = 0;
          b.plane[packed::kG0][word] = 0;
          b.plane[packed::kG1][word] = g1;
          b.plane[packed::kG2][word] = g2;
          b.plane[packed::kSig][word] = 0;
          std::uint64_t* acc = Acc(b, Padded(i), w);
          for (int a = 0; a < 4; ++a) acc[a * AccStep()] = 0;
        }
      }
    });
    Loaded();
  }

  // Derives a block's growth data once after loading (not every step: the flags share a cache
  // line).
  void Derived(std::size_t block) {
    if (sent_[block]) return;
    kernels_.cell_growth_sent(blocks_[block], cgeo_, form_, 0, cgeo_.vectors);
    sent_[block] = 1;
  }

  // One growth step of a whole block in the cells layout, in place: the growth signals its
  // cells send derived first after loading, then again for the vectors that grew. True when a
  // lane grew.
  bool GrowBlock(std::size_t block) {
    Block& b = blocks_[block];
    Derived(block);
    bool c = false;
    kernels_.cell_grow_block(b, cgeo_, form_, Grew(block), &c);
    return c;
  }

  void Loaded() {
    Unbuilt();
    std::fill(sent_.begin(), sent_.end(), 0);
    for (Block& b : blocks_) {
      ClearInject(b);
      ClearClamp(b);
    }
  }

  // Sets bits (every word when word < 0) of cell index in plane k of b, listing the cell in
  // cells (the cells whose vectors of that plane may be non-zero).
  void SetPlaneBits(Block& b, int k, std::vector<int>* cells, int index, std::uint64_t bits,
                    int word) {
    const int p = Padded(index);
    std::uint64_t* v = b.plane[k] + Index(p, 0);
    if (word < 0) {
      for (int w = 0; w < words_; ++w) v[w] |= bits;
    } else {
      v[word] |= bits;
    }
    cells->push_back(p);
  }
  void SetInjectWord(Block& b, int index, std::uint64_t bits, int word) {
    SetPlaneBits(b, packed::kInj, &b.injected, index, bits, word);
  }
  void SetClampWord(Block& b, int index, std::uint64_t bits, int word) {
    SetPlaneBits(b, packed::kClamp, &b.clamped, index, bits, word);
  }
  // Zeroes the listed cells of plane k and empties the list.
  void ClearPlane(Block& b, int k, std::vector<int>* cells) {
    std::uint64_t* plane = b.plane[k];
    if (words_ == 1) {
      for (int p : *cells) plane[Index(p, 0)] = 0;
    } else {
      for (int p : *cells) std::fill_n(plane + Index(p, 0), words_, 0);
    }
    cells->clear();
  }
  void ClearInject(Block& b) { ClearPlane(b, packed::kInj, &b.injected); }
  void ClearClamp(Block& b) { ClearPlane(b, packed::kClamp, &b.clamped); }

  // A share of a job: rows [row0, row1) of one block.
  struct Part {
    std::size_t block;
    int row0, row1;
  };

  // The shares of a job of `steps` steps: a block each, or, when ShareRows, a block's rows
  // split between the threads. Parts are block-major, one per thread.
  std::vector<Part> Parts(int steps) const {
    const int rows = cells_ ? cgeo_.vectors : geo_.y * geo_.z;
    const int threads = pool_.threads();
    const bool share = ShareRows(steps);
    std::vector<Part> parts;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      if (share) {
        for (int t = 0; t < threads; ++t)
          parts.push_back({b, rows * t / threads, rows * (t + 1) / threads});
      } else {
        parts.push_back({b, 0, rows});
      }
    }
    return parts;
  }
  // Whether the threads share each block's rows in a job of `steps` steps: when there are
  // fewer blocks than threads and a step of a block is long enough to repay a barrier. The
  // cells layout shares every block's rows when a block's step is long enough and the blocks
  // do not divide evenly between the threads: then each thread keeps its share of the block's
  // records in its own cache (a 24x24x24 block's 1.9 MB does not fit one core's second-level
  // cache, half of it does), the blocks one after another. When they divide, each thread runs
  // whole blocks, a large block in waves of several steps per pass (packed_kernel.h,
  // CellSignal).
  bool ShareRows(int steps) const {
    const int threads = pool_.threads();
    const long split_work = cells_ ? kMinSplitCells : kMinSplitWork;
    const bool uneven = blocks_.size() % static_cast<std::size_t>(threads) != 0;
    return (cells_ ? uneven : blocks_.size() == 1) && threads > 1 && Work(1) >= split_work &&
           Work(steps) >= kMinParallelWork;
  }
  bool Split(const std::vector<Part>& parts) const { return parts.size() > blocks_.size(); }
  // Words of one block's planes x steps: the work of a job of `steps` steps on one block.
  long Work(int steps) const {
    return static_cast<long>(steps) * (cells_ ? cgeo_.stride : geo_.padded) * words_;
  }

  // Runs task(part, index) on every part (a job of `steps` steps): on the worker threads when
  // there is enough work to repay waking them, else on this thread.
  template <class Task>
  void RunParts(const std::vector<Part>& parts, int steps, const Task& task) {
    if (Split(parts) || (parts.size() > 1 && Parallel(steps, parts.size()))) {
      pool_.Run(static_cast<int>(parts.size()), [&parts, &task](int i) {
        task(parts[static_cast<std::size_t>(i)], static_cast<std::size_t>(i));
      });
    } else {
      for (std::size_t i = 0; i < parts.size(); ++i) task(parts[i], i);
    }
  }
  // Runs task(i) for every block i, a job of `steps` steps on each: on the worker threads when
  // there is enough work to repay waking them, thread t taking blocks t, t + threads, ... (the
  // same blocks every job, so that a block's lines stay in one core's cache), else on this
  // thread.
  // With `reverse`, each thread takes the same blocks in the opposite order: a thread's last
  // blocks of one job, still in its first-level cache, are then its first of the next.
  template <class Task>
  void RunBlocks(int steps, const Task& task, bool reverse = false) {
    const int n = static_cast<int>(blocks_.size());
    if (n > 1 && Parallel(steps, blocks_.size())) {
      pool_.Run(n, task, reverse);
    } else {
      for (int k = 0; k < n; ++k) task(reverse ? n - 1 - k : k);
    }
  }
  // Whether a job of `steps` steps on `parts` whole blocks repays waking the workers. The
  // planes layout's threshold is per part; the cells layout's blocks are small, so the whole
  // job counts.
  bool Parallel(int steps, std::size_t parts) const {
    return cells_ ? Work(steps) * static_cast<long>(parts) >= kMinParallelCells
                  : Work(steps) >= kMinParallelWork;
  }
  // Padded cells x words x steps of a job below which threads cost more than they save: a
  // handoff to a spinning worker takes about a microsecond (bench/README.md).
  static constexpr long kMinParallelWork = 32768;
  // The same for the cells layout, summed over the job's blocks: 4,096 words take about 2 us
  // for a signaling step. A growth step counts as kGrowSteps signaling steps, its cost per
  // word (1.7 ns against 0.8 ns on a Zen 5, bench/README.md).
  static constexpr long kMinParallelCells = 4096;
  static constexpr int kGrowSteps = 2;
  // A whole growth phase (GrowUntilStable) counts as this many growth steps: random modules
  // grow in 10 to 20.
  static constexpr int kGrowPhaseSteps = 16;
  // Padded cells x words of one step below which sharing a block's rows costs more than it
  // saves: the barrier after each step takes one to several microseconds on this machine's
  // shared cores, as long as a whole 5x5x5 step (bench/README.md).
  static constexpr long kMinSplitWork = 16384;
  // The same for the cells layout, whose step of a word costs about half as much: a 20x20x20
  // block's step (8,800 words) is the smallest shared.
  static constexpr long kMinSplitCells = 8192;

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
    if (cells_ && words_ == 1 && b.injected.empty() && b.clamped.empty()) {
      InjectCellMasks(inject, bi, words);
      return;
    }
    for (std::size_t k = 0; k < inject.cells.size(); ++k) {
      std::uint64_t* v = b.plane[packed::kInj] + Index(Padded(inject.cells[k]), 0);
      bool any = false;
      for (int w = 0; w < words_; ++w) {
        const std::size_t src = bi * static_cast<std::size_t>(words_) + static_cast<std::size_t>(w);
        if (src < words && inject.masks[k * words + src] != 0) {
          v[w] |= inject.masks[k * words + src];
          any = true;
        }
      }
      if (any) b.injected.push_back(Padded(inject.cells[k]));
    }
  }
  // InjectMasks for a 64-lane block of the cells layout with no inject or clamp bits set yet:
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
  // The injected and clamped cells of a block sorted once, and (cells layout) the vectors that
  // hold them.
  void Sorted(Block& b) const {
    if (b.fixed_ready) {  // InjectCellMasks listed them
      b.fixed_ready = false;
      return;
    }
    for (std::vector<int>* cells : {&b.injected, &b.clamped}) {
      if (!std::is_sorted(cells->begin(), cells->end())) std::sort(cells->begin(), cells->end());
      cells->erase(std::unique(cells->begin(), cells->end()), cells->end());
    }
    if (cells_) {
      b.fixed.clear();
      for (const std::vector<int>* cells : {&b.injected, &b.clamped}) {
        for (int p : *cells) b.fixed.push_back((p - cgeo_.halo) / 8);
      }
      if (!b.clamped.empty()) std::sort(b.fixed.begin(), b.fixed.end());
      b.fixed.erase(std::unique(b.fixed.begin(), b.fixed.end()), b.fixed.end());
    }
  }
  // The blocks' static records (which cells take which neighbour's signal) are built from
  // their grown state before their first signaling step.
  // In the lanes form the signals and counters come back to the blocks' planes then (growth
  // reads and keeps them there).
  void Unbuilt() {
    std::fill(built_.begin(), built_.end(), 0);
    if (!lanes_form_ || std::find(lane_live_.begin(), lane_live_.end(), 1) == lane_live_.end()) {
      return;
    }
    RunBlocks(kLaneMoveSteps, [this](int i) {
      const std::size_t bi = static_cast<std::size_t>(i);
      if (!lane_live_[bi]) return;
      packed::BlockFromLanes(blocks_[bi], cgeo_, lgeo_, LaneStore(bi), lane_plane_[bi]);
      lane_live_[bi] = 0;
    });
  }
  // The lanes form: block bi's records and signals moved to its lanes once it is built.
  void ToLanes(std::size_t bi) {
    if (!lanes_form_ || lane_live_[bi]) return;
    packed::BlockToLanes(blocks_[bi], cgeo_, lgeo_, LaneStore(bi));
    lane_plane_[bi] = 0;
    lane_live_[bi] = 1;
  }
  std::uint64_t* LaneStore(std::size_t bi) const {
    return lane_store_.get() + static_cast<std::ptrdiff_t>(bi) * 64 * lgeo_.Words();
  }
  // steps signaling steps of lanes [j0, j1) of block bi (whose lists are Sorted) in the lanes
  // form: each lane's inject and clamp bits set from the block's planes, its steps, its bits
  // cleared. The caller flips the block's plane when steps is odd.
  void LaneSteps(std::size_t bi, int j0, int j1, int steps) {
    Block& b = blocks_[bi];
    j1 = std::min(j1, lanes_ - static_cast<int>(bi) * 64);
    const std::pair<int, long> kinds[2] = {{packed::kInj, lgeo_.Inject()},
                                           {packed::kClamp, lgeo_.Clamp()}};
    std::vector<int> fixed;
    for (int j = j0; j < j1; ++j) {
      std::uint64_t* lane = LaneStore(bi) + static_cast<std::ptrdiff_t>(j) * lgeo_.Words();
      fixed.clear();
      for (const auto& [k, at] : kinds) {
        for (int p : k == packed::kInj ? b.injected : b.clamped) {
          if (((b.plane[k][p] >> j) & 1) == 0) continue;
          const int c = p - cgeo_.halo;
          lane[at + lgeo_.Word(c)] |= std::uint64_t{1} << (c & 63);
          fixed.push_back(c >> 9);
        }
      }
      std::sort(fixed.begin(), fixed.end());
      fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
      kernels_.lane_signal(lane, lgeo_, config_, lane_plane_[bi], steps, fixed.data(),
                           static_cast<int>(fixed.size()));
      for (int v : fixed) {
        std::fill_n(lane + lgeo_.Inject() + 8 * v, 8, 0);
        std::fill_n(lane + lgeo_.Clamp() + 8 * v, 8, 0);
      }
    }
  }

  void Step(int steps) {
    if (std::find(built_.begin(), built_.end(), 0) != built_.end()) {
      RunParts(Parts(1), 1, [&](const Part& pt, std::size_t) {
        if (built_[pt.block]) return;
        if (cells_) {
          kernels_.cell_build(blocks_[pt.block], cgeo_, pt.row0, pt.row1);
        } else {
          kernels_.build[level_](blocks_[pt.block], geo_, pt.row0, pt.row1);
        }
      });
      std::fill(built_.begin(), built_.end(), 1);
    }
    if (lanes_form_ && SplitLanes(steps)) {
      StepSplitLanes(steps);
      return;
    }
    if (!lanes_form_ && steps > 0 && ShareRows(steps)) {
      for (Block& b : blocks_) Sorted(b);
      const std::vector<Part> parts = Parts(steps);
      // The threads share each block's rows, meeting at a barrier after every step; thread t
      // takes part t of every block.
      const int threads = pool_.threads();
      SpinBarrier barrier(threads);
      pool_.Run(threads, [&](int t) {
        for (std::size_t i = static_cast<std::size_t>(t); i < parts.size();
             i += static_cast<std::size_t>(threads)) {
          const Part& pt = parts[i];
          Block& b = blocks_[pt.block];
          std::uint64_t* sig = b.plane[packed::kSig];
          std::uint64_t* out = b.plane[packed::kSigNext];
          for (int step = 0; step < steps; ++step) {
            if (cells_) {
              kernels_.cell_signal_range(b, cgeo_, config_, pt.row0, pt.row1, sig, out);
            } else {
              kernels_.signal_rows[level_](b, geo_, config_, pt.row0, pt.row1, sig, out);
            }
            barrier.Wait();
            std::swap(sig, out);
          }
        }
      });
      if (steps % 2 == 1) {
        for (Block& b : blocks_) std::swap(b.plane[packed::kSig], b.plane[packed::kSigNext]);
      }
      for (Block& b : blocks_) ClearInject(b);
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
      ToLanes(static_cast<std::size_t>(bi));
      Sorted(blocks_[static_cast<std::size_t>(bi)]);
    }
    pool_.Run(threads, [this, steps, threads, n](int t) {
      for (int bi = 0; bi < n; ++bi) {
        LaneSteps(static_cast<std::size_t>(bi), 64 * t / threads, 64 * (t + 1) / threads, steps);
      }
    });
    for (int bi = 0; bi < n; ++bi) {
      lane_plane_[static_cast<std::size_t>(bi)] ^= steps & 1;
      ClearInject(blocks_[static_cast<std::size_t>(bi)]);
    }
  }

  // A whole block's signaling job: its inject and clamp lists prepared, its steps, its inject
  // bits cleared.
  void SignalBlock(std::size_t bi, int steps) {
    Block& b = blocks_[bi];
    Sorted(b);
    if (lanes_form_) {
      ToLanes(bi);
      LaneSteps(bi, 0, 64, steps);
      lane_plane_[bi] ^= steps & 1;
    } else if (steps > 0) {
      if (cells_) {
        kernels_.cell_signal(b, cgeo_, config_, steps);
      } else {
        kernels_.signal[level_](b, geo_, config_, steps);
      }
    }
    ClearInject(b);
  }

  MachineParams params_;
  int lanes_;
  bool cells_;  // the cells layout, else the planes layout
  Geometry geo_;
  CellGeometry cgeo_;
  LaneGeometry lgeo_;
  packed::GrowthForm form_;  // the cells layout's growth data
  const KernelTable& kernels_;
  WorkerPool pool_;
  packed::SignalConfig config_;
  int words_ = 1;
  int level_ = 0;
  std::unique_ptr<std::uint64_t, AlignedFree> storage_;
  std::vector<Block> blocks_;
  std::vector<char> built_;      // per block: its static records are built
  bool reverse_blocks_ = false;  // the last signaling job ran each thread's blocks in reverse
  // The cells layout, per block: its sent growth signals are those of the current types, and
  // the vectors that grew in the last growth step.
  std::vector<char> sent_;
  std::vector<std::uint8_t*> grew_;  // in the block's storage
  std::uint8_t* Grew(std::size_t block) { return grew_[block]; }
  // The lanes form of the signaling records: each block's 64 lanes' storage, whether it holds
  // the block's signals and counters (else the block's planes do), and its current signal
  // plane.
  bool lanes_form_ = false;
  std::unique_ptr<std::uint64_t, AlignedFree> lane_store_;
  std::vector<char> lane_live_;
  std::vector<int> lane_plane_;
  // Moving a block's signaling state to or from its lanes counts as this many steps.
  static constexpr int kLaneMoveSteps = 8;
};

}  // namespace

std::vector<std::string> PackedIsas() {
  std::vector<std::string> out;
  for (const char* isa : {"avx512", "avx2", "generic"}) {
    if (CpuHas(isa)) out.push_back(isa);
  }
  return out;
}

std::unique_ptr<Engine> MakePackedEngine(const MachineParams& params,
                                         const EngineOptions& options) {
  CheckParams(params);
  CheckOptions(options);
  std::string isa = options.isa;
  if (isa == "auto") isa = PackedIsas().front();
  if (isa != "avx512" && isa != "avx2" && isa != "generic") {
    throw std::invalid_argument("unknown kernel '" + options.isa +
                                "' (expected auto, avx512, avx2 or generic)");
  }
  if (!CpuHas(isa)) throw std::invalid_argument("this CPU cannot run the " + isa + " kernel");
  if (options.layout != "cells" && options.layout != "planes") {
    throw std::invalid_argument("unknown layout '" + options.layout +
                                "' (expected cells or planes)");
  }
  if (options.records != "auto" && options.records != "cells" && options.records != "lanes") {
    throw std::invalid_argument("unknown signaling records '" + options.records +
                                "' (expected auto, cells or lanes)");
  }
  if (options.records == "lanes" && options.layout != "cells") {
    throw std::invalid_argument("the lanes records need the cells layout");
  }
  LogicNamed(options.signaling);    // throws for an unknown name
  GrowthFormNamed(options.growth);  // throws for an unknown name
  return std::make_unique<PackedEngine>(params, options, Kernels(isa));
}

std::string PackedIsaOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->isa() : std::string();
}

std::string PackedLayoutOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->layout() : std::string();
}

std::string PackedGrowthOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->growth() : std::string();
}

std::string PackedSignalingOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->signaling() : std::string();
}

std::string PackedRecordsOf(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->records() : std::string();
}

int PackedBlockLanes(const Engine& engine) {
  const auto* p = dynamic_cast<const PackedEngine*>(&engine);
  return p ? p->block_lanes() : 0;
}

}  // namespace codi
