// stream-bench: how fast the second-level cache feeds the first in the orders the packed
// engine's schedules read cell records (bench/README.md, "Narrow tiles measured again"). The
// records of a 24x24x8 block of 64 lanes (576 vectors of 18 cache lines, 663 KB: in the second
// level of a core with 1 MB) are read
// - BM_Runs: in runs of `run` vectors with `gap` vectors skipped after each (gap 0: in order),
//   every vector's 18 lines by 512-bit loads into independent XOR chains, bytes per second;
// - BM_TileOrder: with the data movement of one signaling step (18 record loads, 4 of them
//   stored back, the signals at -1, 0, +1, +-a row and +-a slice, one store) in slice order
//   (0), in 6-vector tiles each stepped through the slices with the records in the cells' order
//   (1), with the records in bands, a tile's records one run (2), and with the signals in bands
//   as well (3); cell updates per second (a vector is eight cells x 64 lanes).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace {

constexpr int kLines = 18;  // a vector's record, in cache lines
constexpr int kSlice = 72;  // vectors of a 24x24 slice
constexpr int kRow = 3;     // vectors of a row
constexpr int kSlices = 8;
constexpr long kVectors = static_cast<long>(kSlice) * kSlices;
constexpr long kRecordBytes = kVectors * kLines * 64;

struct Aligned {
  void operator()(void* p) const { std::free(p); }
};
using Buffer = std::unique_ptr<char, Aligned>;

Buffer Zeroed(long bytes) {
  Buffer b(static_cast<char*>(std::aligned_alloc(4096, static_cast<std::size_t>(bytes))));
  std::memset(b.get(), 0, static_cast<std::size_t>(bytes));
  return b;
}

// Whether this machine lacks AVX-512, which the readers use; then the benchmark says so.
bool WithoutAvx512(benchmark::State& state) {
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return false;
#endif
  state.SkipWithError("needs AVX-512");
  return true;
}

#if defined(__x86_64__)
// Reads n vectors' records from p, into six independent chains so that latency never limits.
__attribute__((target("avx512f"), noinline)) void ReadRecords(const char* p, int n,
                                                              __m512i* chains) {
  __m512i a[6];
  for (int k = 0; k < 6; ++k) a[k] = chains[k];
  for (int v = 0; v < n; ++v) {
    const __m512i* q = reinterpret_cast<const __m512i*>(p + static_cast<long>(v) * kLines * 64);
    for (int i = 0; i < kLines; i += 3) {
      a[i / 3] = _mm512_ternarylogic_epi64(
          a[i / 3], _mm512_load_si512(q + i),
          _mm512_and_si512(_mm512_load_si512(q + i + 1), _mm512_load_si512(q + i + 2)), 0x96);
    }
  }
  for (int k = 0; k < 6; ++k) chains[k] = a[k];
}

// One signaling step's data movement over n vectors: records from slot0 on, the signals of
// vectors v0.. of sig, the outputs into out.
__attribute__((target("avx512f"), noinline)) void StepData(char* rec, long slot0,
                                                           const __m512i* sig, __m512i* out,
                                                           long v0, int n) {
  for (int v = 0; v < n; ++v) {
    __m512i* p = reinterpret_cast<__m512i*>(rec + (slot0 + v) * kLines * 64);
    const __m512i* s = sig + v0 + v;
    __m512i x = _mm512_ternarylogic_epi64(s[-1], s[0], s[1], 0x96);
    x = _mm512_ternarylogic_epi64(x, s[-kRow], s[kRow], 0x96);
    x = _mm512_ternarylogic_epi64(x, s[-kSlice], s[kSlice], 0x96);
    __m512i a0 = _mm512_setzero_si512();
    for (int i = 0; i < 14; i += 2) a0 = _mm512_ternarylogic_epi64(a0, p[i], p[i + 1], 0x96);
    const __m512i a1 = _mm512_ternarylogic_epi64(x, p[14], p[15], 0x96);
    const __m512i c2 = _mm512_ternarylogic_epi64(a1, p[16], p[17], 0x96);
    p[14] = _mm512_xor_si512(a0, c2);
    p[15] = a1;
    p[16] = c2;
    p[17] = _mm512_and_si512(a0, a1);
    out[v0 + v] = _mm512_xor_si512(x, a0);
  }
}
#endif

void BM_Runs(benchmark::State& state) {
  if (WithoutAvx512(state)) return;
#if defined(__x86_64__)
  const int run = static_cast<int>(state.range(0)), gap = static_cast<int>(state.range(1));
  Buffer rec = Zeroed(kRecordBytes);
  alignas(64) __m512i chains[6] = {};
  long bytes = 0;
  int pass = 0;
  for (auto _ : state) {
    // Each pass starts a run further on, so that the passes read the whole buffer.
    const long phase = static_cast<long>(pass++ % ((run + gap) / run + 1)) * run % (run + gap);
    for (long v = phase; v + run <= kVectors; v += run + gap) {
      ReadRecords(rec.get() + v * kLines * 64, run, chains);
      bytes += static_cast<long>(run) * kLines * 64;
    }
  }
  benchmark::DoNotOptimize(chains);
  state.SetBytesProcessed(bytes);
#endif
}

void BM_TileOrder(benchmark::State& state) {
  if (WithoutAvx512(state)) return;
#if defined(__x86_64__)
  const int mode = static_cast<int>(state.range(0));
  constexpr int kTile = 6, kTiles = kSlice / kTile;
  constexpr long kHalo = 2 * kSlice;
  Buffer rec = Zeroed(kRecordBytes);
  Buffer sig_buffer = Zeroed((kVectors + 2 * kHalo) * 64);
  Buffer out_buffer = Zeroed((kVectors + 2 * kHalo) * 64);
  const __m512i* sig = reinterpret_cast<const __m512i*>(sig_buffer.get()) + kHalo;
  __m512i* out = reinterpret_cast<__m512i*>(out_buffer.get()) + kHalo;
  for (auto _ : state) {
    if (mode == 0) {
      for (int z = 0; z < kSlices; ++z) {
        StepData(rec.get(), static_cast<long>(z) * kSlice, sig, out, static_cast<long>(z) * kSlice,
                 kSlice);
      }
      continue;
    }
    for (int t = 0; t < kTiles; ++t) {
      for (int z = 0; z < kSlices; ++z) {
        const long cells_order = static_cast<long>(z) * kSlice + t * kTile;
        const long bands = (static_cast<long>(t) * kSlices + z) * kTile;
        StepData(rec.get(), mode == 1 ? cells_order : bands, sig, out,
                 mode == 3 ? bands : cells_order, kTile);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kVectors * 512);
#endif
}

BENCHMARK(BM_Runs)->ArgNames({"run", "gap"})->ArgsProduct({{6, 36}, {0, 2, 4, 6, 8, 12, 36}});
BENCHMARK(BM_TileOrder)->ArgName("order")->DenseRange(0, 3);

}  // namespace

BENCHMARK_MAIN();
