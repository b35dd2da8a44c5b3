// ranks_test.cc: the ranks a command runs on, in a build without MPI (host/mpi/ranks.cc compiled
// without it): balanced contiguous shares, the one process's gather and agreement, and a launch
// on several ranks refused with one line from rank 0.
#include "host/mpi/ranks.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "common/input_error.h"

namespace codi {
namespace {

// Run before any test below calls Launched (gtest forks for it).
TEST(Ranks, WithoutMpiARankOtherThanZeroOfALaunchStopsQuietly) {
  EXPECT_EXIT(
      {
        setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
        setenv("OMPI_COMM_WORLD_RANK", "1", 1);
        try {
          Ranks::Launched();
        } catch (const QuietExit& q) {
          std::exit(q.status);
        }
        std::exit(0);
      },
      testing::ExitedWithCode(2), "");
}

TEST(Ranks, SharesAreContiguousBalancedAndCoverEveryItem) {
  for (int ranks = 1; ranks <= 7; ++ranks) {
    for (std::size_t n = 0; n <= 40; ++n) {
      std::size_t next = 0;
      for (int r = 0; r < ranks; ++r) {
        const Ranks::Range s = Ranks::ShareOf(n, r, ranks);
        EXPECT_EQ(s.first, next) << n << " items, rank " << r << " of " << ranks;
        EXPECT_GE(s.size(), n / static_cast<std::size_t>(ranks));
        EXPECT_LE(s.size(),
                  (n + static_cast<std::size_t>(ranks) - 1) / static_cast<std::size_t>(ranks));
        next = s.last;
      }
      EXPECT_EQ(next, n);
    }
  }
  EXPECT_EQ(Ranks::ShareOf(110, 2, 3).first, 74u);
  EXPECT_EQ(Ranks::ShareOf(110, 2, 3).last, 110u);
}

TEST(Ranks, OneProcessGathersItsOwnAndRethrowsItsSetupError) {
  Ranks& one = Ranks::One();
  EXPECT_EQ(one.size(), 1);
  EXPECT_TRUE(one.root());
  EXPECT_EQ(one.AllGather(std::vector<int>{1, 2, 3}, 3), (std::vector<int>{1, 2, 3}));
  EXPECT_THROW(one.AllGather(std::vector<int>{1, 2}, 3), std::invalid_argument);
  EXPECT_FALSE(one.agreed_failure());
  EXPECT_THROW(one.Agreed([] { throw UsageError("--x: bad"); }), UsageError);
  EXPECT_TRUE(one.agreed_failure());
  one.CheckSame(42, "anything");  // one rank agrees with itself
  EXPECT_EQ(ExitStatus(std::make_exception_ptr(UsageError("u"))), 2);
  EXPECT_EQ(ExitStatus(std::make_exception_ptr(InputError("f:1: x"))), 1);
  EXPECT_EQ(ExitStatus(std::make_exception_ptr(QuietExit{7})), 7);
}

TEST(Ranks, WithoutMpiALaunchOnSeveralRanksIsRefusedOnRankZero) {
  setenv("OMPI_COMM_WORLD_SIZE", "3", 1);
  setenv("OMPI_COMM_WORLD_RANK", "0", 1);
  try {
    Ranks::Launched();
    FAIL() << "a 3-rank launch of a build without MPI ran";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("built without MPI"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Ranks::Launched().size(), 1);  // what runs is the one process
}

}  // namespace
}  // namespace codi
