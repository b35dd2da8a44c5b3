#include "sim/worker_pool.h"

namespace codi {
namespace {

// Spins this many times on a new job before sleeping: a job follows the last within
// microseconds while the engine steps, and waking a sleeping thread costs more than that.
constexpr int kSpins = 1 << 16;

inline void Relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

void SpinBarrier::Wait() {
  const unsigned phase = phase_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == n_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);
    phase_.store(phase + 1, std::memory_order_release);
  } else {
    while (phase_.load(std::memory_order_acquire) == phase) Relax();
  }
}

WorkerPool::WorkerPool(int threads) : threads_(threads < 1 ? 1 : threads) {
  for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { Work(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::Share(int t) {
  for (int i = t; i < tasks_; i += threads_) (*task_)(i);
}

void WorkerPool::Run(int tasks, const std::function<void(int)>& task) {
  if (threads_ == 1 || tasks <= 1) {
    for (int i = 0; i < tasks; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_ = tasks;
    task_ = &task;
    pending_.store(threads_ - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  Share(0);
  while (pending_.load(std::memory_order_acquire) != 0) Relax();
}

// A job's fields (tasks_, task_, stop_) are written before its generation is published
// (release) and read after it is seen (acquire), and the next job waits until every worker has
// finished this one; so a worker that sees the new generation while spinning takes the job
// without the mutex, which the caller's next Run would otherwise meet (a futex sleep and wake
// per job). Only a worker that stopped spinning sleeps under it.
void WorkerPool::Work(int t) {
  unsigned seen = 0;
  for (;;) {
    int spins = 0;
    unsigned now = generation_.load(std::memory_order_acquire);
    while (now == seen && spins < kSpins) {
      Relax();
      ++spins;
      now = generation_.load(std::memory_order_acquire);
    }
    if (now == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
      now = generation_.load(std::memory_order_acquire);
    }
    seen = now;
    if (stop_) return;
    Share(t);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace codi
