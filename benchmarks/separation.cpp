// The yes/no test of hard-particle Monte Carlo against the signed distance, the way a Monte Carlo
// sweep asks it: near-contact pairs (gaps of 1e-3 … 1e-2 of the size), B moved by a small trial
// step before each question. `cached` keeps each pair's last separating direction across the
// questions, `cold` starts from none, `signed_distance` answers with the full computation.
//   ./build/benchmarks/phipack-bench --benchmark_filter=separation
#include <benchmark/benchmark.h>

#include "scenes.hpp"

namespace {
using namespace bench;

struct Trial {
  Placement<double> pa, pb;
};

/// 256 pairs moved to gaps of 1e-3 … 1e-2 of their size, each with 8 trial steps of B (0.5 % of
/// the size, turns of 0.01 rad), in a fixed order.
const std::vector<std::vector<Trial>>& trials(const ConvexPolyhedron<double>& shape) {
  static std::map<const void*, std::vector<std::vector<Trial>>> cache;
  auto [it, fresh] = cache.try_emplace(&shape);
  if (fresh) {
    std::mt19937_64 rng(7);
    const double size = 2 * shape.bounding_radius();
    for (auto p : random_pairs(256, 0.7, 5)) {
      const auto d = signed_distance(shape, p.pa, shape, p.pb);
      p.pb.translation += (size * std::pow(10.0, -3 + phipack::unit_uniform(rng)) - d.value) * d.normal;
      std::vector<Trial> steps;
      for (int k = 0; k < 8; ++k) {
        Placement<double> moved = p.pb;
        for (int i = 0; i < 3; ++i) moved.translation[i] += 0.005 * size * (2 * phipack::unit_uniform(rng) - 1);
        const Vec3<double> turn(0.01 * (2 * phipack::unit_uniform(rng) - 1),
                                0.01 * (2 * phipack::unit_uniform(rng) - 1),
                                0.01 * (2 * phipack::unit_uniform(rng) - 1));
        moved.rotation = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() * moved.rotation;
        steps.push_back({p.pa, moved});
      }
      it->second.push_back(steps);
    }
  }
  return it->second;
}

const ConvexPolyhedron<double>& pick(int which) { return which == 0 ? shapes().cube : shapes().poly20; }

template <int Mode>  // 0 cached, 1 cold, 2 signed distance
void separation(benchmark::State& state) {
  const auto& shape = pick(int(state.range(0)));
  const auto& set = trials(shape);
  std::vector<Vec3<double>> axes(set.size(), Vec3<double>::Zero());
  std::size_t pair = 0, step = 0;
  long apart = 0, asked = 0;
  for (auto _ : state) {
    const auto& t = set[pair][step];
    bool yes;
    if constexpr (Mode == 2) {
      yes = signed_distance(shape, t.pa, shape, t.pb).lower > 0;
    } else {
      Vec3<double> none = Vec3<double>::Zero();
      yes = phipack::proven_apart(shape, t.pa, shape, t.pb, 0.0, Mode == 0 ? axes[pair] : none);
    }
    benchmark::DoNotOptimize(yes);
    apart += yes;
    ++asked;
    if (++pair == set.size()) {  // every pair once per step, so that a cached direction is a step old
      pair = 0;
      if (++step == 8) step = 0;
    }
  }
  state.counters["apart"] = double(apart) / double(asked);
}

}  // namespace

BENCHMARK(separation<0>)->Name("separation/proven_apart_cached")->Arg(0)->Arg(1);
BENCHMARK(separation<1>)->Name("separation/proven_apart_cold")->Arg(0)->Arg(1);
BENCHMARK(separation<2>)->Name("separation/signed_distance")->Arg(0)->Arg(1);
