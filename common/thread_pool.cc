#include "common/thread_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fleet::common {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("thread pool size must be at least 1, got " + std::to_string(threads));
  workers_.reserve(static_cast<size_t>(threads - 1));
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::for_each(int n, const std::function<void(int, int)>& job) {
  if (n <= 0) return;
  if (workers_.empty()) {
    for (int i = 0; i < n; ++i) job(i, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    n_ = n;
    next_ = 0;
    // Several chunks per worker: a slow index does not hold the others up.
    chunk_ = std::max(1, n / (8 * size()));
    busy_ = static_cast<int>(workers_.size());
    ++round_;
  }
  wake_.notify_all();
  run_chunks(0);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
  job_ = nullptr;
}

void ThreadPool::run_chunks(int worker) {
  for (;;) {
    int first = 0;
    int last = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= n_) return;
      first = next_;
      last = std::min(n_, first + chunk_);
      next_ = last;
    }
    for (int i = first; i < last; ++i) (*job_)(i, worker);
  }
}

void ThreadPool::work(int worker) {
  uint64_t seen_round = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || round_ != seen_round; });
      if (stopping_) return;
      seen_round = round_;
    }
    run_chunks(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --busy_;
    }
    done_.notify_one();
  }
}

int default_thread_count() {
  const unsigned hardware = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hardware, 1u, 2u));
}

}  // namespace fleet::common
