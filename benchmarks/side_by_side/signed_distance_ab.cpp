// One side of a side-by-side run (side_by_side.sh): signed_distance on the pair sets of
// peers/phipack, compiled once against each of two include trees with their namespaces renamed
// (-Dphipack=…), so that both builds run in one process, interleaved, on the same machine state.
#include <benchmark/benchmark.h>

#include "pair_timing.hpp"

#ifndef SIDE
#error "SIDE names the build: compile with -DSIDE='\"old\"' or '\"new\"'"
#endif

namespace {
using namespace bench;

void signed_distance_pairs(benchmark::State& state) { time_signed_distance(state); }

// Arguments: {shape (0 cube, 1 poly20), set}
BENCHMARK(signed_distance_pairs)->Name(SIDE "/signed_distance")->ArgsProduct({{0, 1}, {0, 1, 2}});

}  // namespace
