// The worker pool: every task runs once, on the thread the contract names, for small tasks held
// in the job's own line and for large ones held by the caller, while the workers spin and after
// they have gone to sleep. scripts/sanitize.sh also runs this program under ThreadSanitizer.
#include "sim/worker_pool.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace codi {
namespace {

// Runs `tasks` tasks on `pool` and checks that task i ran once, on thread i % threads (thread 0
// being the caller's).
template <class MakeTask>
void ExpectEachTaskOnce(WorkerPool& pool, int tasks, MakeTask make_task) {
  std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
  std::vector<std::thread::id> ran_on(static_cast<std::size_t>(tasks));
  pool.Run(tasks, make_task(runs, ran_on));
  const std::thread::id caller = std::this_thread::get_id();
  for (int i = 0; i < tasks; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    ASSERT_EQ(runs[u].load(), 1) << "task " << i << " of " << tasks;
    const std::size_t first = static_cast<std::size_t>(i % pool.threads());
    EXPECT_EQ(ran_on[u], ran_on[first]) << "task " << i << " moved thread";
    if (pool.threads() == 1 || i % pool.threads() == 0 || tasks == 1) {
      EXPECT_EQ(ran_on[u], caller) << "task " << i;
    } else {
      EXPECT_NE(ran_on[u], caller) << "task " << i;
    }
  }
}

// A task of two captured references: small enough to travel in the job itself.
auto SmallTask = [](std::vector<std::atomic<int>>& runs, std::vector<std::thread::id>& ran_on) {
  return [&runs, &ran_on](int i) {
    runs[static_cast<std::size_t>(i)].fetch_add(1);
    ran_on[static_cast<std::size_t>(i)] = std::this_thread::get_id();
  };
};

// A task that is not trivially copyable (it owns a string) and larger than the job's store:
// the pool runs it where the caller keeps it.
auto LargeTask = [](std::vector<std::atomic<int>>& runs, std::vector<std::thread::id>& ran_on) {
  std::array<long, 8> pad{};
  pad[7] = 1;
  return [&runs, &ran_on, name = std::string(40, 'x'), pad](int i) {
    if (name.size() == 40 && pad[7] == 1) runs[static_cast<std::size_t>(i)].fetch_add(1);
    ran_on[static_cast<std::size_t>(i)] = std::this_thread::get_id();
  };
};

TEST(WorkerPool, EachTaskRunsOnceOnItsThread) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int tasks : {0, 1, 2, 3, 7, 64}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", tasks " + std::to_string(tasks));
      ExpectEachTaskOnce(pool, tasks, SmallTask);
      ExpectEachTaskOnce(pool, tasks, LargeTask);
    }
  }
}

// Descending: the same tasks on the same threads, each thread's last first.
TEST(WorkerPool, DescendingRunsEachThreadsTasksLastFirst) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    for (int tasks : {1, 2, 3, 7, 64}) {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", tasks " + std::to_string(tasks));
      // order[t]: the tasks of thread t as they ran (each thread writes only its own).
      std::vector<std::vector<int>> order(static_cast<std::size_t>(threads));
      std::vector<std::thread::id> ran_on(static_cast<std::size_t>(tasks));
      const int spread = pool.threads();
      pool.Run(
          tasks,
          [&order, &ran_on, spread](int i) {
            order[static_cast<std::size_t>(i % spread)].push_back(i);
            ran_on[static_cast<std::size_t>(i)] = std::this_thread::get_id();
          },
          true);
      for (int t = 0; t < threads; ++t) {
        std::vector<int> want;
        for (int i = t; i < tasks; i += threads) want.insert(want.begin(), i);
        EXPECT_EQ(order[static_cast<std::size_t>(t)], want) << "thread " << t;
      }
      for (int i = 0; i < tasks; ++i) {
        EXPECT_EQ(ran_on[static_cast<std::size_t>(i)],
                  ran_on[static_cast<std::size_t>(i % threads)])
            << "task " << i << " moved thread";
      }
    }
  }
}

TEST(WorkerPool, FewerThanOneThreadMeansTheCallerAlone) {
  WorkerPool pool(0);
  EXPECT_EQ(pool.threads(), 1);
  ExpectEachTaskOnce(pool, 5, SmallTask);
}

// Jobs back to back, as the engine's steps come: each sees the results of the one before
// (every task adds to the sums the last job left), with no task lost or run twice.
TEST(WorkerPool, JobsBackToBackSeeEachOthersResults) {
  WorkerPool pool(2);
  std::vector<long> sums(4, 0);
  const int jobs = 20000;
  for (int j = 0; j < jobs; ++j) {
    pool.Run(4, [&sums, j](int i) { sums[static_cast<std::size_t>(i)] += j % 7 + i; });
  }
  long expected = 0;
  for (int j = 0; j < jobs; ++j) expected += j % 7;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(sums[static_cast<std::size_t>(i)], expected + jobs * i);
}

// A job that comes after the workers have stopped spinning and gone to sleep wakes them.
TEST(WorkerPool, WakesSleepingWorkers) {
  WorkerPool pool(3);
  for (int round = 0; round < 3; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    ExpectEachTaskOnce(pool, 6, SmallTask);
  }
}

// Destroying a pool stops its workers whether they spin or sleep.
TEST(WorkerPool, StopsSpinningAndSleepingWorkers) {
  {
    WorkerPool pool(2);
    ExpectEachTaskOnce(pool, 2, SmallTask);
  }
  {
    WorkerPool pool(2);
    ExpectEachTaskOnce(pool, 2, SmallTask);
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  WorkerPool idle(4);
  SUCCEED();
}

}  // namespace
}  // namespace codi
