// A small fixed pool of worker threads for per-index work: for_each(n, job)
// calls job(i, worker) once for every i in [0, n), spread over the calling
// thread (worker 0) and the pool's threads (workers 1 .. size() - 1), and
// returns when every call has returned. Which worker runs which index varies
// from run to run, so a job must write only its own index's results (and use
// per-worker scratch): then the outcome is the same as a serial loop's.
// A pool of size 1 starts no thread and runs the loop inline, in index order.
// No globals: the owner holds the pool; its destructor joins the threads.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fleet::common {

class ThreadPool {
 public:
  // `threads` >= 1 (counting the caller); std::invalid_argument otherwise.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Not reentrant: a job must not call for_each of the same pool.
  void for_each(int n, const std::function<void(int index, int worker)>& job);

 private:
  void work(int worker);
  void run_chunks(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* job_{nullptr};
  int n_{0};
  int next_{0};      // next index to hand out (under mutex_)
  int chunk_{1};
  int busy_{0};      // workers still inside the current round
  uint64_t round_{0};
  bool stopping_{false};
};

// The --threads default: min(2, the hardware's threads), at least 1.
int default_thread_count();

}  // namespace fleet::common
