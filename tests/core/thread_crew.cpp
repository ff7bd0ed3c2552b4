#include <catch2/catch.hpp>
#include <phipack/core/thread_crew.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

TEST_CASE("a thread crew runs every index of every loop exactly once", "[core][threads]") {
  for (int threads : {1, 2, 4}) {
    phipack::ThreadCrew crew(threads);
    CHECK(crew.size() == threads);
    // Many short loops, as a Monte Carlo sweep runs them: the workers are woken for each.
    for (std::size_t n : {0UL, 1UL, 2UL, 7UL, 1000UL}) {
      for (int repeat = 0; repeat < 50; ++repeat) {
        std::vector<std::atomic<int>> hits(n);
        std::atomic<int> bad_worker{0};
        crew.for_each(n, [&](std::size_t k, int worker) {
          if (worker < 0 || worker >= threads) ++bad_worker;
          ++hits[k];
        });
        CHECK(bad_worker == 0);
        int wrong = 0;
        for (const auto& h : hits) wrong += h != 1;
        CHECK(wrong == 0);
      }
    }
  }
}

TEST_CASE("a thread crew passes on an exception and stays usable", "[core][threads]") {
  phipack::ThreadCrew crew(2);
  for (std::size_t bad : {0UL, 500UL, 999UL}) {
    CHECK_THROWS_AS(crew.for_each(1000,
                                  [&](std::size_t k, int) {
                                    if (k == bad) throw std::runtime_error("index " + std::to_string(k));
                                  }),
                    std::runtime_error);
    std::atomic<long> sum{0};
    crew.for_each(100, [&](std::size_t k, int) { sum += long(k); });
    CHECK(sum == 4950);
  }
}

TEST_CASE("a thread crew's workers that fell asleep between loops are woken for the next", "[core][threads]") {
  // Between loops a worker spins for ThreadCrew::spin, then sleeps; both ways must see the loop.
  phipack::ThreadCrew crew(3);
  std::vector<int> seen(3, 0);
  for (int loop = 0; loop < 12; ++loop) {
    if (loop % 2 == 1) std::this_thread::sleep_for(4 * phipack::ThreadCrew::spin);
    std::vector<std::atomic<int>> hits(64);
    crew.for_each(hits.size(), [&](std::size_t k, int worker) {
      ++hits[k];
      if (k == 0) ++seen[std::size_t(worker)];
    });
    int wrong = 0;
    for (const auto& h : hits) wrong += h != 1;
    CHECK(wrong == 0);
  }
  CHECK(seen[0] + seen[1] + seen[2] == 12);
}

TEST_CASE("a thread crew runs its loops alone when spreading them is slower, and spread when it is faster",
          "[core][threads]") {
  using namespace std::chrono_literals;
  phipack::ThreadCrew crew(2);
  CHECK(crew.spread());
  // The worker is slow (as one preempted by another process would be): the timing of the first
  // loops finds the caller alone faster, and the loops after it run alone, each index once.
  const auto slow_worker = [](std::size_t, int worker) { std::this_thread::sleep_for(worker == 0 ? 100us : 4ms); };
  for (unsigned long loop = 0; loop < phipack::ThreadCrew::probe_loops; ++loop) crew.for_each(16, slow_worker);
  CHECK_FALSE(crew.spread());
  std::vector<std::atomic<int>> hits(100);
  std::atomic<int> by_worker{0};
  crew.for_each_in_ranges(hits.size(), [&](std::size_t k, int worker) {
    ++hits[k];
    by_worker += worker != 0;
  });
  int wrong = 0;
  for (const auto& h : hits) wrong += h != 1;
  CHECK(wrong == 0);
  CHECK(by_worker == 0);
  // Every index takes a while on any thread: at the next timing spreading wins again. (The crew
  // has run probe_loops + 1 loops; the next timing starts at loop probe_every.)
  const unsigned long done = phipack::ThreadCrew::probe_loops + 1;
  for (unsigned long loop = done; loop < phipack::ThreadCrew::probe_every + phipack::ThreadCrew::probe_loops; ++loop) {
    const bool timing = loop % phipack::ThreadCrew::probe_every < phipack::ThreadCrew::probe_loops;
    crew.for_each(timing ? 8 : 2, [&](std::size_t, int) {
      if (timing) std::this_thread::sleep_for(1ms);
    });
  }
  CHECK(crew.spread());
}
