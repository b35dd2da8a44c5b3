// process_counters.h: event counts over a region of a program, summed over all its threads
// (Linux perf_event_open), for the benchmarks' instructions and cache misses per cell update.
#ifndef CODI_COMMON_PROCESS_COUNTERS_H_
#define CODI_COMMON_PROCESS_COUNTERS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace codi {

// One event as perf_event_open takes it: its type (PERF_TYPE_*), its config, and the name the
// results give it.
struct CounterEvent {
  std::uint32_t type = 0;
  std::uint64_t config = 0;
  std::string name;
};

// The hardware events the benchmarks report, with perf's names: instructions, cycles,
// L1-dcache-load-misses, and cache-misses (on AMD Zen the second-level cache's misses, on
// Intel the last level's).
std::vector<CounterEvent> HardwareEvents();
// The CPU time of each thread (task-clock, in ns): a software event that every Linux kernel
// with perf_event_open has, also where the hardware's counters are not exposed.
CounterEvent TaskClockEvent();

// Counts events over the threads the process has when the counters are opened (one counter
// per thread and event; threads started later are not counted). Counting runs between Start
// and Stop, and may run several times; Read gives the sums since opening, each scaled to the
// time it was enabled where the kernel shared the hardware's counters among more events than it
// has.
class ProcessCounters {
 public:
  // Opens every event on every thread. If any event cannot be opened, none is, and error()
  // says which and why.
  explicit ProcessCounters(const std::vector<CounterEvent>& events);
  ~ProcessCounters();
  ProcessCounters(const ProcessCounters&) = delete;
  ProcessCounters& operator=(const ProcessCounters&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  int threads() const { return threads_; }

  void Start();
  void Stop();
  // The counts in the order of the events; std::nullopt if not ok().
  std::optional<std::vector<double>> Read() const;

 private:
  std::vector<CounterEvent> events_;
  std::vector<int> fds_;  // thread-major: fds_[t * events_.size() + e]
  int threads_ = 0;
  std::string error_;
};

}  // namespace codi

#endif  // CODI_COMMON_PROCESS_COUNTERS_H_
