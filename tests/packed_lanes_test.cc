// The lanes form's pieces on their own: the bit-matrix transpose that moves a block's planes to
// its lanes, and the storage a lane's geometry lays out.
#include "sim/packed_lanes.h"

#include <gtest/gtest.h>

#include <cstdint>

#include "common/random.h"

namespace codi::packed {
namespace {

TEST(Transpose64, BitJOfRowIBecomesBitIOfRowJ) {
  SplitMix64 rng(11);
  for (int round = 0; round < 20; ++round) {
    std::uint64_t m[64], t[64];
    for (int i = 0; i < 64; ++i) {
      // Sparse, dense and random rows, so that a swap of the wrong bits shows.
      m[i] = round % 3 == 0 ? rng.next() & rng.next() : rng.next();
      t[i] = m[i];
    }
    Transpose64(t);
    for (int i = 0; i < 64; ++i) {
      for (int j = 0; j < 64; ++j) {
        ASSERT_EQ((t[j] >> i) & 1, (m[i] >> j) & 1) << "row " << i << " bit " << j;
      }
    }
    Transpose64(t);
    for (int i = 0; i < 64; ++i) ASSERT_EQ(t[i], m[i]);
  }
}

TEST(LaneGeometry, HoldsEveryNeighbourReadOfEveryCell) {
  const LaneGeometry cbm(24, 24, 24);
  EXPECT_EQ(cbm.cells, 13824);
  EXPECT_EQ(cbm.vectors, 27);
  // A read reaches x * y = 576 cells (72 bytes) and one byte more beyond a vector: two vectors.
  EXPECT_EQ(cbm.halo, 2);
  EXPECT_EQ(cbm.offset[4], 576);
  EXPECT_EQ(cbm.offset[5], -576);
  for (const LaneGeometry& g : {cbm, LaneGeometry(1, 1, 1), LaneGeometry(5, 5, 5),
                                LaneGeometry(7, 3, 5), LaneGeometry(64, 64, 2)}) {
    // The farthest byte a read of the last vector's +z neighbours takes, and of the first's -z,
    // lie in the plane's halo.
    const long reach = g.x * g.y / 8 + 1 + 64;
    EXPECT_LE(reach, 64L * (g.halo + 1)) << g.x << "x" << g.y;
    EXPECT_GE(g.vectors * 512, g.cells);
    // The parts follow one another without overlap, in whole vectors.
    EXPECT_EQ(g.Plane(0), 8L * g.halo);
    EXPECT_EQ(g.Plane(1) - g.Plane(0), 8L * (2 * g.halo + g.vectors));
    EXPECT_EQ(g.Record(), g.Plane(1) + 8L * (g.vectors + g.halo));
    EXPECT_EQ(g.Inject() - g.Record(), 8L * kRecord * g.vectors);
    EXPECT_EQ(g.Words() % 8, 0);
    // Cell c's word in a plane and in a record vector.
    const int c = g.cells - 1;
    EXPECT_EQ(g.Word(c), c / 64);
    EXPECT_EQ(g.RecordWord(c, 3), 8L * (kRecord * (c / 512) + 3) + (c % 512) / 64);
  }
}

}  // namespace
}  // namespace codi::packed
