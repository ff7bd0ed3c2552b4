#include <catch2/catch.hpp>
#include <phipack/core/thread_crew.hpp>

#include <atomic>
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
