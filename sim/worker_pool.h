// worker_pool.h: a fixed set of threads that run one job at a time, split into tasks.
#ifndef CODI_SIM_WORKER_POOL_H_
#define CODI_SIM_WORKER_POOL_H_

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <new>
#include <thread>
#include <type_traits>
#include <vector>

namespace codi {

// A job's handoff costs what the cache lines it moves between cores cost: on a machine whose
// cores are a quarter of a microsecond apart, each line a worker must fetch before it can start
// (and each pointer it must follow to find the next) delays it by as much. So a job is one
// cache line that only the caller writes, which holds a small task itself (a lambda of a few
// captured pointers or numbers), and each worker reports the end in a line that only it
// writes.
class WorkerPool {
 public:
  // threads >= 1; the calling thread is one of them.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  // Runs task(i) for i in 0..tasks-1, thread t taking i = t, t + threads, ... in that order,
  // or with `descending` the same tasks in the opposite order; returns when all are done. Tasks
  // must not throw.
  template <class Task>
  void Run(int tasks, const Task& task, bool descending = false) {
    if (threads_ == 1 || tasks <= 1) {
      for (int k = 0; k < tasks; ++k) task(descending ? tasks - 1 - k : k);
      return;
    }
    if constexpr (std::is_trivially_copyable_v<Task> && sizeof(Task) <= kInline &&
                  alignof(Task) <= alignof(std::max_align_t)) {
      // Every worker has finished the last job, so nothing reads the line while it changes.
      job_.ctx = ::new (static_cast<void*>(job_.store)) Task(task);
    } else {
      job_.ctx = &task;
    }
    job_.call = [](const void* ctx, int i) { (*static_cast<const Task*>(ctx))(i); };
    job_.descending = descending;
    Start(tasks);
  }

 private:
  static constexpr std::size_t kInline = 32;
  using Call = void (*)(const void* ctx, int i);
  // Written by the caller only, before each job's generation is published (release).
  struct alignas(64) Job {
    std::atomic<unsigned> generation{0};
    int tasks = 0;
    Call call = nullptr;
    const void* ctx = nullptr;
    bool stop = false;
    bool descending = false;  // each thread takes its tasks last first
    alignas(std::max_align_t) unsigned char store[kInline];
  };
  static_assert(sizeof(Job) == 64, "a job is one cache line");
  // The generation of the last job a worker finished, written by that worker only.
  struct alignas(64) Done {
    std::atomic<unsigned> generation{0};
  };

  void Start(int tasks);  // publishes the job, takes thread 0's share, waits for the rest
  void Work(int t);
  void Share(int t) const;

  int threads_;
  Job job_;
  std::unique_ptr<Done[]> done_;
  // In a line of its own: the caller locks it for every job, and the workers read done_.
  alignas(64) std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> workers_;
};

}  // namespace codi

#endif  // CODI_SIM_WORKER_POOL_H_
