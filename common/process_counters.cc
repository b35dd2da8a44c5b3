#include "common/process_counters.h"

#include <dirent.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#endif

namespace codi {

std::vector<CounterEvent> HardwareEvents() {
#if defined(__linux__)
  const std::uint64_t l1_read_miss = PERF_COUNT_HW_CACHE_L1D | (PERF_COUNT_HW_CACHE_OP_READ << 8) |
                                     (PERF_COUNT_HW_CACHE_RESULT_MISS << 16);
  return {{PERF_TYPE_HARDWARE, PERF_COUNT_HW_INSTRUCTIONS, "instructions"},
          {PERF_TYPE_HARDWARE, PERF_COUNT_HW_CPU_CYCLES, "cycles"},
          {PERF_TYPE_HW_CACHE, l1_read_miss, "L1-dcache-load-misses"},
          {PERF_TYPE_HARDWARE, PERF_COUNT_HW_CACHE_MISSES, "cache-misses"}};
#else
  return {};
#endif
}

CounterEvent TaskClockEvent() {
#if defined(__linux__)
  return {PERF_TYPE_SOFTWARE, PERF_COUNT_SW_TASK_CLOCK, "task-clock"};
#else
  return {0, 0, "task-clock"};
#endif
}

namespace {

// The ids of the process's threads (/proc/self/task).
std::vector<int> ThreadIds() {
  std::vector<int> ids;
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return ids;
  while (const dirent* entry = readdir(dir)) {
    char* end = nullptr;
    const long id = std::strtol(entry->d_name, &end, 10);
    if (end != entry->d_name && *end == '\0' && id > 0) ids.push_back(static_cast<int>(id));
  }
  closedir(dir);
  return ids;
}

}  // namespace

ProcessCounters::ProcessCounters(const std::vector<CounterEvent>& events) : events_(events) {
#if defined(__linux__)
  if (events_.empty()) {
    error_ = "no events";
    return;
  }
  const std::vector<int> ids = ThreadIds();
  if (ids.empty()) {
    error_ = "/proc/self/task: no threads listed";
    return;
  }
  for (int id : ids) {
    const std::size_t before = fds_.size();
    for (const CounterEvent& e : events_) {
      perf_event_attr attr;
      std::memset(&attr, 0, sizeof attr);
      attr.size = sizeof attr;
      attr.type = e.type;
      attr.config = e.config;
      attr.disabled = 1;
      attr.exclude_kernel = 1;  // what a user may count (perf_event_paranoid 2)
      attr.exclude_hv = 1;
      attr.read_format = PERF_FORMAT_TOTAL_TIME_ENABLED | PERF_FORMAT_TOTAL_TIME_RUNNING;
      const long fd = syscall(SYS_perf_event_open, &attr, id, -1, -1, 0);
      if (fd < 0) {
        // A thread that ended since it was listed is not an error; any other failure is.
        if (errno == ESRCH) continue;
        error_ = e.name + ": perf_event_open: " + std::strerror(errno);
        for (int open : fds_) close(open);
        fds_.clear();
        threads_ = 0;
        return;
      }
      fds_.push_back(static_cast<int>(fd));
    }
    if (fds_.size() != before + events_.size()) {
      // The thread ended while its events were opened: drop the ones it got.
      while (fds_.size() > before) {
        close(fds_.back());
        fds_.pop_back();
      }
      continue;
    }
    ++threads_;
  }
  if (threads_ == 0) error_ = "no thread could be counted";
#else
  error_ = "counters need Linux's perf_event_open";
#endif
}

ProcessCounters::~ProcessCounters() {
  for (int fd : fds_) close(fd);
}

void ProcessCounters::Start() {
#if defined(__linux__)
  for (int fd : fds_) ioctl(fd, PERF_EVENT_IOC_ENABLE, 0);
#endif
}

void ProcessCounters::Stop() {
#if defined(__linux__)
  for (int fd : fds_) ioctl(fd, PERF_EVENT_IOC_DISABLE, 0);
#endif
}

std::optional<std::vector<double>> ProcessCounters::Read() const {
  if (!ok()) return std::nullopt;
  std::vector<double> sums(events_.size(), 0.0);
  for (std::size_t i = 0; i < fds_.size(); ++i) {
    std::uint64_t v[3] = {};  // value, time enabled, time running
    if (read(fds_[i], v, sizeof v) != static_cast<ssize_t>(sizeof v)) return std::nullopt;
    double value = static_cast<double>(v[0]);
    if (v[2] > 0 && v[2] < v[1]) value *= static_cast<double>(v[1]) / static_cast<double>(v[2]);
    sums[i % events_.size()] += value;
  }
  return sums;
}

}  // namespace codi
