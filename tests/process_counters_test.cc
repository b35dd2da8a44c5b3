// ProcessCounters: counts only between Start and Stop, sums over the threads the process has
// when they are opened, and reports an event it cannot open instead of counting without it.
#include "common/process_counters.h"

#include <gtest/gtest.h>
#include <linux/perf_event.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace codi {
namespace {

// Spins until this thread has used `ms` of CPU time.
void Spin(double ms) {
  timespec t0{}, t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  volatile unsigned sink = 0;
  do {
    for (int i = 0; i < 10000; ++i) sink = sink + static_cast<unsigned>(i);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  } while (static_cast<double>(t.tv_sec - t0.tv_sec) * 1e3 +
               static_cast<double>(t.tv_nsec - t0.tv_nsec) / 1e6 <
           ms);
}

// Whether the kernel refuses a program every counter (no perf_event_open, or not allowed):
// then there is nothing to test. Any other failure, such as an event it rejects, fails.
bool Refused(const ProcessCounters& c) {
  for (const char* why :
       {"Function not implemented", "Permission denied", "Operation not permitted"}) {
    if (c.error().find(why) != std::string::npos) return true;
  }
  return false;
}

TEST(ProcessCounters, CountsOnlyBetweenStartAndStop) {
  ProcessCounters c({TaskClockEvent()});
  if (Refused(c)) GTEST_SKIP() << "this kernel gives a program no counters: " << c.error();
  ASSERT_TRUE(c.ok()) << c.error();
  Spin(20);  // opened disabled: not counted
  auto before = c.Read();
  ASSERT_TRUE(before.has_value());
  EXPECT_LT((*before)[0], 1e6);  // ns
  c.Start();
  Spin(30);
  c.Stop();
  auto during = c.Read();
  ASSERT_TRUE(during.has_value());
  EXPECT_GE((*during)[0], 25e6);
  Spin(30);  // stopped: not counted
  auto after = c.Read();
  ASSERT_TRUE(after.has_value());
  EXPECT_LT((*after)[0] - (*during)[0], 1e6);
  c.Start();  // and again: the counts add up
  Spin(30);
  c.Stop();
  EXPECT_GE((*c.Read())[0], (*during)[0] + 25e6);
}

TEST(ProcessCounters, SumsOverTheThreadsThatExistWhenOpened) {
  std::atomic<int> stage{0};
  std::thread worker([&stage] {
    while (stage.load() == 0) std::this_thread::yield();
    Spin(40);
    stage.store(2);
  });
  {
    ProcessCounters c({TaskClockEvent()});
    if (!c.ok()) {
      stage.store(1);
      worker.join();
      if (Refused(c)) GTEST_SKIP() << "this kernel gives a program no counters: " << c.error();
      FAIL() << c.error();
    }
    EXPECT_GE(c.threads(), 2);
    c.Start();
    stage.store(1);
    // This thread sleeps while the worker spins: the sum is the worker's time.
    while (stage.load() != 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    c.Stop();
    worker.join();
    auto counts = c.Read();
    ASSERT_TRUE(counts.has_value());
    EXPECT_GE((*counts)[0], 35e6);
  }
}

TEST(ProcessCounters, AnEventItCannotOpenIsAnErrorNotAZero) {
  ProcessCounters c({TaskClockEvent(), {PERF_TYPE_MAX + 7, 0, "no-such-event"}});
  EXPECT_FALSE(c.ok());
  EXPECT_NE(c.error().find("no-such-event: perf_event_open: "), std::string::npos) << c.error();
  EXPECT_EQ(c.threads(), 0);
  EXPECT_FALSE(c.Read().has_value());
  c.Start();  // harmless on nothing
  c.Stop();
}

// The hardware's counters, where this machine exposes them; where it does not, the error names
// the first event that failed.
TEST(ProcessCounters, HardwareEventsCountOrSayWhyNot) {
  const std::vector<CounterEvent> events = HardwareEvents();
  ASSERT_EQ(events.size(), 4u);
  ProcessCounters c(events);
  if (!c.ok()) {
    bool named = false;
    for (const CounterEvent& e : events) named |= c.error().rfind(e.name + ": ", 0) == 0;
    EXPECT_TRUE(named) << c.error();
    return;
  }
  c.Start();
  Spin(20);
  c.Stop();
  auto counts = c.Read();
  ASSERT_TRUE(counts.has_value());
  EXPECT_GT((*counts)[0], 1e6);  // instructions in 20 ms of a loop
  EXPECT_GT((*counts)[1], 1e6);  // cycles
}

}  // namespace
}  // namespace codi
