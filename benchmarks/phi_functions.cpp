// Time per evaluation of each phi-function, value only and value with gradient, for each shape.
//   ./build/benchmarks/phipack-bench --benchmark_filter='quasi_phi|containment|phi_'
#include <benchmark/benchmark.h>

#include "scenes.hpp"

namespace {
using namespace bench;

constexpr int pair_count = 64;

template <class Get>
void quasi_phi_value(benchmark::State& state, Get get) {
  const auto& shape = get(shapes());
  const auto pairs = random_pairs(pair_count, 0.8, 7);
  std::vector<Plane<double>> planes;
  for (const auto& p : pairs) {
    const Vec3<double> n = plane_normal(p.a.euler[0], p.a.euler[1]);
    planes.push_back({n, 0.1});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = pairs[i];
    benchmark::DoNotOptimize(quasi_phi(shape, p.pa, shape, p.pb, planes[i]));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

template <class Get>
void quasi_phi_angles(benchmark::State& state, Get get) {
  const auto& shape = get(shapes());
  const auto pairs = random_pairs(pair_count, 0.8, 7);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = pairs[i];
    const SeparatingPlane<double> plane{p.a.euler[0], p.a.euler[1], 0.1};
    benchmark::DoNotOptimize(quasi_phi(shape, p.pa, shape, p.pb, plane.plane()));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

template <class Get>
void quasi_phi_grad(benchmark::State& state, Get get) {
  const auto& shape = get(shapes());
  const auto pairs = random_pairs(pair_count, 0.8, 7);
  std::vector<DifferentiablePlacement<double>> da, db;
  for (const auto& p : pairs) {
    da.push_back(differentiable(p.a));
    db.push_back(differentiable(p.b));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const SeparatingPlane<double> plane{pairs[i].a.euler[0], pairs[i].a.euler[1], 0.1};
    benchmark::DoNotOptimize(quasi_phi_gradient(shape, da[i], shape, db[i], plane));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

template <class Get>
void containment_value(benchmark::State& state, Get get) {
  const auto& shape = get(shapes());
  const auto pairs = random_pairs(pair_count, 0.8, 8);
  const Vec3<double> size(3, 3, 3);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(containment_phi(shape, pairs[i].pa, size));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

template <class Get>
void containment_grad(benchmark::State& state, Get get) {
  const auto& shape = get(shapes());
  const auto pairs = random_pairs(pair_count, 0.8, 8);
  std::vector<DifferentiablePlacement<double>> da;
  for (const auto& p : pairs) da.push_back(differentiable(p.a));
  const Vec3<double> size(3, 3, 3);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(containment_phi_gradient(shape, da[i], size));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

template <class Get>
void phi_exact(benchmark::State& state, Get get) {
  const auto& shape = get(shapes());
  const auto pairs = random_pairs(pair_count, 0.8, 9);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(phi(shape, pairs[i].pa, shape, pairs[i].pb));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

void union_quasi_phi(benchmark::State& state) {
  const auto& u = shapes().dumbbell;
  const auto pairs = random_pairs(pair_count, 0.8, 10);
  std::array<Plane<double>, 9> planes;
  for (std::size_t k = 0; k < planes.size(); ++k) planes[k] = {plane_normal(0.3 * double(k), 1.0), 0.1};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(quasi_phi(u, pairs[i].pa, u, pairs[i].pb, std::span<const Plane<double>>(planes)));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

void union_quasi_phi_grad(benchmark::State& state) {
  const auto& u = shapes().dumbbell;
  const auto pairs = random_pairs(pair_count, 0.8, 10);
  std::vector<DifferentiablePlacement<double>> da, db;
  for (const auto& p : pairs) {
    da.push_back(differentiable(p.a));
    db.push_back(differentiable(p.b));
  }
  std::array<SeparatingPlane<double>, 9> planes;
  for (std::size_t k = 0; k < planes.size(); ++k) planes[k] = {0.3 * double(k), 1.0, 0.1};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(quasi_phi_gradient(u, da[i], u, db[i], std::span<const SeparatingPlane<double>>(planes)));
    if (++i == pairs.size()) i = 0;  // no division in the timed loop
  }
}

const auto cube = [](const Shapes& s) -> const auto& { return s.cube; };
const auto poly20 = [](const Shapes& s) -> const auto& { return s.poly20; };
const auto poly100 = [](const Shapes& s) -> const auto& { return s.poly100; };
const auto cylinder = [](const Shapes& s) -> const auto& { return s.cylinder; };
const auto oblique = [](const Shapes& s) -> const auto& { return s.oblique; };
const auto sphere = [](const Shapes& s) -> const auto& { return s.sphere; };

// Registers fn once per shape of the zoo (Google Benchmark's programmatic registration).
template <class Fn>
void per_shape(const char* name, Fn fn) {
  const auto add = [&](const char* shape, auto get) {
    benchmark::RegisterBenchmark((std::string(name) + "/" + shape).c_str(),
                                 [fn, get](benchmark::State& st) { fn(st, get); });
  };
  add("cube", cube);
  add("poly20", poly20);
  add("poly100", poly100);
  add("cylinder", cylinder);
  add("oblique_cylinder", oblique);
}

const bool registered = [] {
  per_shape("quasi_phi_value", [](benchmark::State& st, auto get) { quasi_phi_value(st, get); });
  per_shape("quasi_phi_angles", [](benchmark::State& st, auto get) { quasi_phi_angles(st, get); });
  per_shape("quasi_phi_grad", [](benchmark::State& st, auto get) { quasi_phi_grad(st, get); });
  per_shape("containment_value", [](benchmark::State& st, auto get) { containment_value(st, get); });
  per_shape("containment_grad", [](benchmark::State& st, auto get) { containment_grad(st, get); });
  per_shape("phi_signed_distance", [](benchmark::State& st, auto get) { phi_exact(st, get); });
  benchmark::RegisterBenchmark("phi_closed_form/sphere", [](benchmark::State& st) { phi_exact(st, sphere); });
  benchmark::RegisterBenchmark("quasi_phi_value/union", union_quasi_phi);
  benchmark::RegisterBenchmark("quasi_phi_grad/union", union_quasi_phi_grad);
  return true;
}();

}  // namespace
