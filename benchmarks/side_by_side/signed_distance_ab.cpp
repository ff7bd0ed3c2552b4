// One side of a side-by-side run (side_by_side.sh): signed_distance on the pair sets of
// peers/phipack, compiled once against each of two include trees with their namespaces renamed
// (-Dphipack=…), so that both builds run in one process, interleaved, on the same machine state.
#include <benchmark/benchmark.h>

#include "scenes.hpp"

#include <map>

#ifndef SIDE
#error "SIDE names the build: compile with -DSIDE='\"old\"' or '\"new\"'"
#endif

namespace {
using namespace bench;

/// 256 random pairs (`set` 0), the overlapping ones of 600 (1), the separated ones of the 256 (2).
const std::vector<PlacedPair>& pair_set(const ConvexPolyhedron<double>& shape, long set) {
  static std::map<std::pair<const void*, long>, std::vector<PlacedPair>> cache;
  auto [it, fresh] = cache.try_emplace({&shape, set});
  if (fresh) {
    for (const auto& p : random_pairs(set == 1 ? 600 : 256, 0.7, 99)) {
      const double r = static_cast<double>(ref::polyhedron_signed_distance(shape, p.pa, shape, p.pb));
      if ((set == 1 && !(r < 0)) || (set == 2 && !(r > 0))) continue;
      it->second.push_back(p);
    }
  }
  return it->second;
}

void signed_distance_pairs(benchmark::State& state) {
  const auto& shape = state.range(0) == 0 ? shapes().cube : shapes().poly20;
  const auto& pairs = pair_set(shape, state.range(1));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(signed_distance(shape, pairs[i].pa, shape, pairs[i].pb));
    if (++i == pairs.size()) i = 0;
  }
}

// Arguments: {shape (0 cube, 1 poly20), set}
BENCHMARK(signed_distance_pairs)->Name(SIDE "/signed_distance")->ArgsProduct({{0, 1}, {0, 1, 2}});

}  // namespace
