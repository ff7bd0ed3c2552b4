// A fixed team of worker threads that runs one loop after another. Compaction sweeps and the
// pour's parallel drops run thousands of short loops (a colour of a Monte Carlo sweep takes well
// under a millisecond); starting threads for each of them cost as much as the work on a virtual
// machine, so the crew starts them once and wakes them per loop. Waking a sleeping thread costs
// tens of microseconds there too, so between loops a worker first spins for a short while
// (`spin`) on the loop counter, and sleeps only when no loop came.
//
// Loop indices are handed out from a shared counter, so the thread that runs index k is not fixed:
// a loop whose iterations write only their own outputs gives the same result on any number of
// threads.
//
// The same freedom lets the crew run a loop on the caller alone when that is faster: on a machine
// where another process holds a core, a worker is preempted for a time slice (milliseconds) in the
// middle of loops that take a tenth of that, and every loop then waits for it. Every
// `probe_every` loops the crew times `probe_loops` loops, alternately spread and on the caller
// alone, and runs the loops that follow the faster way.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace phipack {

namespace detail {

/// A hint to the core that this thread is spinning (x86's pause), else a yield.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

/// Spins until `done()` or `limit` has passed; returns done().
template <class Done>
bool spin_until(Done&& done, std::chrono::microseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  for (;;) {
    for (int k = 0; k < 64; ++k) {
      if (done()) return true;
      cpu_relax();
    }
    if (std::chrono::steady_clock::now() >= until) return done();
  }
}

}  // namespace detail

class ThreadCrew {
 public:
  /// How long a worker spins for the next loop, and the caller for the workers to finish, before
  /// sleeping.
  static constexpr std::chrono::microseconds spin{200};
  /// Loops between two timings of spread against alone, and the loops each timing takes (half
  /// of them alone).
  static constexpr unsigned long probe_every = 1024, probe_loops = 16;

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
  /// Whether loops are spread over the threads now (else the caller runs them alone: see the top).
  [[nodiscard]] bool spread() const { return spread_; }

  /// f(k, worker) for every k in [0, n), worker in [0, size()) naming the thread (for per-thread
  /// scratch). Returns when all are done; the first exception thrown by any f is rethrown here.
  template <class F>
  void for_each(std::size_t n, F&& f) {
    if (n == 0) return;
    if (workers_.empty() || n == 1) {
      for (std::size_t k = 0; k < n; ++k) f(k, 0);
      return;
    }
    const Timed timed(*this, n);
    if (!timed.spread) {
      for (std::size_t k = 0; k < n; ++k) f(k, 0);
      return;
    }
    std::atomic<std::size_t> next{0};
    run_on_every_thread([&](int worker) {
      try {
        for (std::size_t k = next++; k < n; k = next++) f(k, worker);
      } catch (...) {
        next = n;  // the others stop at their next index
        throw;
      }
    });
  }

  /// for_each where thread w first runs its own share of the indices, the w-th of size() equal
  /// ranges in order, and then helps the others with theirs from where they are. Loop after loop
  /// a thread then mostly runs the same indices: where an index stands for a region of space (a
  /// cell of a grid), its data stays in that core's cache.
  template <class F>
  void for_each_in_ranges(std::size_t n, F&& f) {
    if (workers_.empty() || n <= 1) {
      for (std::size_t k = 0; k < n; ++k) f(k, 0);
      return;
    }
    const Timed timed(*this, n);
    if (!timed.spread) {
      for (std::size_t k = 0; k < n; ++k) f(k, 0);
      return;
    }
    struct alignas(64) Range {
      std::atomic<std::size_t> next;
      std::size_t end;
    };
    const auto threads = std::size_t(size());
    std::vector<Range> ranges(threads);
    for (std::size_t w = 0; w < threads; ++w) {
      ranges[w].next = w * n / threads;
      ranges[w].end = (w + 1) * n / threads;
    }
    run_on_every_thread([&](int worker) {
      try {
        for (std::size_t v = 0; v < threads; ++v) {
          Range& r = ranges[(std::size_t(worker) + v) % threads];
          for (std::size_t k = r.next++; k < r.end; k = r.next++) f(k, worker);
        }
      } catch (...) {
        for (auto& r : ranges) r.next = r.end;  // the others stop at their next index
        throw;
      }
    });
  }

  /// for_each over blocks of `block` consecutive indices, each block on one thread: outputs per
  /// index that lie side by side in memory are then not written by two cores in turn.
  template <class F>
  void for_each_block(std::size_t n, std::size_t block, F&& f) {
    for_each((n + block - 1) / block, [&](std::size_t b, int worker) {
      const std::size_t end = std::min(n, (b + 1) * block);
      for (std::size_t k = b * block; k < end; ++k) f(k, worker);
    });
  }

 private:
  /// One loop's choice of spread or alone, and its timing while the crew compares the two (from
  /// construction to destruction: the loop's run).
  struct Timed {
    ThreadCrew& crew;
    bool spread, timing;
    std::chrono::steady_clock::time_point start;
    std::size_t n;
    Timed(ThreadCrew& c, std::size_t indices) : crew(c), n(indices) {
      const unsigned long k = crew.loops_++ % probe_every;
      timing = k < probe_loops;
      spread = timing ? k % 2 == 0 : crew.spread_;
      if (timing) start = std::chrono::steady_clock::now();
    }
    Timed(const Timed&) = delete;
    Timed& operator=(const Timed&) = delete;
    ~Timed() {
      if (!timing) return;
      crew.probe_[spread ? 0 : 1] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / double(n);
      if (crew.loops_ % probe_every != probe_loops) return;
      // The timing is over: per index, spread against alone over the same sequence of loops.
      crew.spread_ = crew.probe_[0] <= crew.probe_[1];
      crew.probe_[0] = crew.probe_[1] = 0;
    }
  };

  /// job(worker) once on every thread, the caller's as worker 0; returns when all are done and
  /// rethrows the first exception.
  void run_on_every_thread(const std::function<void(int)>& job) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      error_ = nullptr;
      busy_.store(int(workers_.size()));
      generation_.fetch_add(1, std::memory_order_release);  // publishes job_ to the spinning workers
    }
    wake_.notify_all();
    std::exception_ptr mine;
    try {
      job(0);
    } catch (...) {
      mine = std::current_exception();
    }
    const auto finished = [&] { return busy_.load(std::memory_order_acquire) == 0; };
    if (!detail::spin_until(finished, spin)) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, finished);
    }
    std::exception_ptr theirs;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = nullptr;
      theirs = error_;
    }
    if (mine) std::rethrow_exception(mine);
    if (theirs) std::rethrow_exception(theirs);
  }

  void work(int worker) {
    unsigned long seen = 0;
    for (;;) {
      const auto next_loop = [&] {
        return stop_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen;
      };
      const std::function<void(int)>* job = nullptr;
      detail::spin_until(next_loop, spin);
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, next_loop);
        if (stop_) return;
        seen = generation_.load();
        job = job_;
      }
      std::exception_ptr failed;
      try {
        (*job)(worker);
      } catch (...) {
        failed = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex_);
      if (failed && !error_) error_ = failed;
      busy_.fetch_sub(1, std::memory_order_release);
      done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<unsigned long> generation_{0};
  std::atomic<int> busy_{0};
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
  // Loops run, whether they are spread now, and the seconds per index spread and alone in the
  // present timing (the caller's thread alone touches these).
  unsigned long loops_ = 0;
  bool spread_ = true;
  double probe_[2] = {0, 0};
};

}  // namespace phipack
