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

WorkerPool::WorkerPool(int threads)
    : threads_(threads < 1 ? 1 : threads), done_(new Done[static_cast<std::size_t>(threads_)]) {
  for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { Work(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_.stop = true;
    job_.generation.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::Share(int t) const {
  if (job_.descending) {
    if (t >= job_.tasks) return;
    // The last i = t + k * threads below tasks, then down.
    for (int i = t + (job_.tasks - 1 - t) / threads_ * threads_; i >= t; i -= threads_) {
      job_.call(job_.ctx, i);
    }
    return;
  }
  for (int i = t; i < job_.tasks; i += threads_) job_.call(job_.ctx, i);
}

void WorkerPool::Start(int tasks) {
  job_.tasks = tasks;
  const unsigned generation = job_.generation.load(std::memory_order_relaxed) + 1;
  {
    // Under the mutex, so that a worker about to sleep either sees the new generation or is
    // woken by the notification.
    std::lock_guard<std::mutex> lock(mutex_);
    job_.generation.store(generation, std::memory_order_release);
  }
  wake_.notify_all();
  Share(0);
  for (std::size_t t = 1; t < static_cast<std::size_t>(threads_); ++t) {
    while (done_[t].generation.load(std::memory_order_acquire) != generation) Relax();
  }
}

// A worker that sees a new generation while spinning takes the job without the mutex; only a
// worker that stopped spinning sleeps under it. It reads the job's fields only between seeing
// its generation (acquire) and reporting it done (release), and the caller changes them only
// after every worker has reported.
void WorkerPool::Work(int t) {
  unsigned seen = 0;
  for (;;) {
    int spins = 0;
    unsigned now = job_.generation.load(std::memory_order_acquire);
    while (now == seen && spins < kSpins) {
      Relax();
      ++spins;
      now = job_.generation.load(std::memory_order_acquire);
    }
    if (now == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return job_.generation.load(std::memory_order_acquire) != seen; });
      now = job_.generation.load(std::memory_order_acquire);
    }
    seen = now;
    if (job_.stop) return;
    Share(t);
    done_[static_cast<std::size_t>(t)].generation.store(seen, std::memory_order_release);
  }
}

}  // namespace codi
