// A fixed team of worker threads that runs one loop after another. Compaction sweeps and the
// pour's parallel drops run thousands of short loops (a colour of a Monte Carlo sweep takes well
// under a millisecond); starting threads for each of them cost as much as the work on a virtual
// machine, so the crew starts them once and wakes them per loop.
//
// Loop indices are handed out from a shared counter, so the thread that runs index k is not fixed:
// a loop whose iterations write only their own outputs gives the same result on any number of
// threads.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace phipack {

class ThreadCrew {
 public:
  /// `threads` counts the calling thread, which takes part in every loop; 1 (or less) runs loops
  /// on the caller alone.
  explicit ThreadCrew(int threads) {
    for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
  }
  ThreadCrew(const ThreadCrew&) = delete;
  ThreadCrew& operator=(const ThreadCrew&) = delete;
  ~ThreadCrew() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
  }

  /// The number of threads a loop runs on, the caller's included.
  [[nodiscard]] int size() const { return int(workers_.size()) + 1; }

  /// f(k, worker) for every k in [0, n), worker in [0, size()) naming the thread (for per-thread
  /// scratch). Returns when all are done; the first exception thrown by any f is rethrown here.
  template <class F>
  void for_each(std::size_t n, F&& f) {
    if (n == 0) return;
    if (workers_.empty() || n == 1) {
      for (std::size_t k = 0; k < n; ++k) f(k, 0);
      return;
    }
    std::atomic<std::size_t> next{0};
    const std::function<void(int)> job = [&](int worker) {
      try {
        for (std::size_t k = next++; k < n; k = next++) f(k, worker);
      } catch (...) {
        next = n;  // the others stop at their next index
        throw;
      }
    };
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      busy_ = int(workers_.size());
      ++generation_;
      error_ = nullptr;
    }
    wake_.notify_all();
    std::exception_ptr mine;
    try {
      job(0);
    } catch (...) {
      mine = std::current_exception();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    job_ = nullptr;
    if (mine) std::rethrow_exception(mine);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void work(int worker) {
    unsigned long seen = 0;
    for (;;) {
      const std::function<void(int)>* job = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        job = job_;
      }
      std::exception_ptr failed;
      try {
        (*job)(worker);
      } catch (...) {
        failed = std::current_exception();
      }
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (failed && !error_) error_ = failed;
        --busy_;
      }
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  unsigned long generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace phipack
