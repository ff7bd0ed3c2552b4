// A call timed over one of scenes.hpp's pair sets in turn, its errors against the reference
// distances reported as the benchmark's counters (median_err, max_err) beside the pair count.
#pragma once

#include <benchmark/benchmark.h>

#include "scenes.hpp"

#include <algorithm>
#include <cmath>

namespace bench {

/// The polyhedra of the signed-distance sets: 0 the cube, 1 the 20-vertex hull.
inline const ConvexPolyhedron<double>& cube_or_poly20(long which) {
  return which == 0 ? shapes().cube : shapes().poly20;
}

/// Times call(i) over the pairs in turn, after one untimed pass for the errors of value(call(i)).
/// The whole result of the call is kept from the optimiser, not only its value.
template <class Call, class Value>
void time_pairs(benchmark::State& state, const PairSet& set, Call&& call, Value&& value) {
  std::vector<double> err;
  for (std::size_t i = 0; i < set.pairs.size(); ++i) err.push_back(std::abs(value(call(i)) - set.reference[i]));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(call(i));
    if (++i == set.pairs.size()) i = 0;  // no division in the timed loop
  }
  state.counters["median_err"] = median(err);
  state.counters["max_err"] = *std::max_element(err.begin(), err.end());
  state.counters["pairs"] = double(set.pairs.size());
}

/// time_pairs for calls that return the distance itself.
template <class Call>
void time_pairs(benchmark::State& state, const PairSet& set, Call&& call) {
  time_pairs(state, set, call, [](double d) { return d; });
}

/// phipack's signed_distance on the set of `state.range(0)` (shape) and `state.range(1)` (set).
inline void time_signed_distance(benchmark::State& state) {
  const auto& shape = cube_or_poly20(state.range(0));
  const auto& set = distance_pairs(shape, state.range(1));
  time_pairs(
      state, set, [&](std::size_t i) { return signed_distance(shape, set.pairs[i].pa, shape, set.pairs[i].pb); },
      [](const SignedDistance<double>& d) { return d.value; });
}

}  // namespace bench
