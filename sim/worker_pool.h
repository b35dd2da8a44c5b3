// worker_pool.h: a fixed set of threads that run one job at a time, split into tasks.
#ifndef CODI_SIM_WORKER_POOL_H_
#define CODI_SIM_WORKER_POOL_H_

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace codi {

// n threads wait at Wait() until all n have arrived; reusable.
class SpinBarrier {
 public:
  explicit SpinBarrier(int n) : n_(n) {}
  void Wait();

 private:
  int n_;
  std::atomic<int> arrived_{0};
  std::atomic<unsigned> phase_{0};
};

class WorkerPool {
 public:
  // threads >= 1; the calling thread is one of them.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  // Runs task(i) for i in 0..tasks-1, thread t taking i = t, t + threads, ...; returns when
  // all are done. Tasks must not throw.
  void Run(int tasks, const std::function<void(int)>& task);

 private:
  void Work(int t);
  void Share(int t);

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<unsigned> generation_{0};
  std::atomic<int> pending_{0};
  bool stop_ = false;
  int tasks_ = 0;
  const std::function<void(int)>* task_ = nullptr;
};

}  // namespace codi

#endif  // CODI_SIM_WORKER_POOL_H_
