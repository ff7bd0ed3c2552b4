// The broad phase: time of close_pairs against the double loop as the scene grows (a powder at
// about 55 % filling, radii 0.9–1.1, reach 0.2), to show it grows with N and not N².
//   ./build/benchmarks/phipack-bench --benchmark_filter=close_pairs
#include <benchmark/benchmark.h>
#include <phipack/scene/close_pairs.hpp>

#include <cmath>
#include <random>

namespace {
using phipack::Vec3;

struct Scene {
  std::vector<Vec3<double>> centres;
  std::vector<double> radii;
};

Scene powder(int n) {
  // A cube holding n unit spheres at ~55 % filling: side (n · 4.19 / 0.55)^(1/3).
  const double side = std::cbrt(n * 4.19 / 0.55);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> at(0, side), size(0.9, 1.1);
  Scene s;
  for (int i = 0; i < n; ++i) {
    s.centres.emplace_back(at(rng), at(rng), at(rng));
    s.radii.push_back(size(rng));
  }
  return s;
}

void close_pairs_grid(benchmark::State& state) {
  const Scene s = powder(int(state.range(0)));
  std::size_t pairs = 0;
  for (auto _ : state) {
    const auto found = phipack::close_pairs(s.centres, s.radii, 0.2);
    pairs = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["pairs"] = double(pairs);
  state.counters["ns_per_object"] = benchmark::Counter(
      double(state.range(0)), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void close_pairs_double_loop(benchmark::State& state) {
  const Scene s = powder(int(state.range(0)));
  std::size_t pairs = 0;
  for (auto _ : state) {
    pairs = 0;
    for (std::size_t i = 0; i < s.centres.size(); ++i)
      for (std::size_t j = i + 1; j < s.centres.size(); ++j)
        pairs += (s.centres[i] - s.centres[j]).norm() - s.radii[i] - s.radii[j] <= 0.2;
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["pairs"] = double(pairs);
}

BENCHMARK(close_pairs_grid)
    ->Name("close_pairs/grid")
    ->RangeMultiplier(10)
    ->Range(100, 100000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(close_pairs_double_loop)
    ->Name("close_pairs/double_loop")
    ->RangeMultiplier(10)
    ->Range(100, 10000)
    ->Unit(benchmark::kMicrosecond);
}  // namespace
