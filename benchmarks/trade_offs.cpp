// The speed–accuracy trade: float against double, and an analytic cylinder against its k-gon
// prism (k = 8 … 256). Time per pair, and the error as counters.
//   ./build/benchmarks/phipack-bench --benchmark_filter=trade
#include <benchmark/benchmark.h>

#include "scenes.hpp"

namespace {
using namespace bench;

template <class S>
Placement<S> cast(const Placement<double>& p) {
  return {p.translation.cast<S>(), p.rotation.cast<S>()};
}

template <class S>
ConvexPolyhedron<S> cast(const ConvexPolyhedron<double>& p) {
  std::vector<Vec3<S>> v;
  for (const auto& x : p.vertices()) v.push_back(x.cast<S>());
  return ConvexPolyhedron<S>::from_vertices_faces(v, p.faces());
}

const std::vector<PlacedPair>& pairs() {
  static const auto p = random_pairs(256, 0.7, 123);
  return p;
}

template <class S>
void sd_poly(benchmark::State& state) {
  const auto shape = cast<S>(shapes().poly20);
  std::vector<Placement<S>> pa, pb;
  std::vector<double> err;
  for (const auto& p : pairs()) {
    pa.push_back(cast<S>(p.pa));
    pb.push_back(cast<S>(p.pb));
    err.push_back(std::abs(double(signed_distance(shape, pa.back(), shape, pb.back()).value) -
                           double(ref::polyhedron_signed_distance(shapes().poly20, p.pa, shapes().poly20, p.pb))));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(signed_distance(shape, pa[i], shape, pb[i]));
    if (++i == pa.size()) i = 0;  // no division in the timed loop
  }
  state.counters["median_err"] = median(err);
  state.counters["max_err"] = *std::max_element(err.begin(), err.end());
}

template <class S>
void sd_cylinder(benchmark::State& state) {
  const Cylinder<S> c(S(0.4), S(1.3));
  std::vector<Placement<S>> pa, pb;
  std::vector<double> err;
  for (const auto& p : pairs()) {
    pa.push_back(cast<S>(p.pa));
    pb.push_back(cast<S>(p.pb));
    err.push_back(std::abs(double(signed_distance(c, pa.back(), c, pb.back()).value) -
                           signed_distance(shapes().cylinder, p.pa, shapes().cylinder, p.pb).value));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(signed_distance(c, pa[i], c, pb[i]));
    if (++i == pa.size()) i = 0;  // no division in the timed loop
  }
  state.counters["median_err"] = median(err);
  state.counters["max_err"] = *std::max_element(err.begin(), err.end());
}

template <class S>
void quasi_cube(benchmark::State& state) {
  const auto cube = cast<S>(shapes().cube);
  std::vector<Placement<S>> pa, pb;
  std::vector<Plane<S>> planes;
  for (const auto& p : pairs()) {
    pa.push_back(cast<S>(p.pa));
    pb.push_back(cast<S>(p.pb));
    planes.push_back({plane_normal(S(p.a.euler[0]), S(p.a.euler[1])), S(0.1)});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(quasi_phi(cube, pa[i], cube, pb[i], planes[i]));
    if (++i == pa.size()) i = 0;  // no division in the timed loop
  }
}

/// Signed distance of two k-gon prisms inscribed in the cylinder, against the analytic cylinder.
void sd_prism(benchmark::State& state) {
  const int k = int(state.range(0));
  const auto& c = shapes().cylinder;
  std::vector<Vec3<double>> pts;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * 3.141592653589793 * i / k;
    for (double z : {-c.length() / 2, c.length() / 2})
      pts.emplace_back(c.radius() * std::cos(a), c.radius() * std::sin(a), z);
  }
  const auto prism = ConvexPolyhedron<double>::from_points(pts);
  std::vector<double> err;
  for (const auto& p : pairs()) {
    err.push_back(std::abs(signed_distance(prism, p.pa, prism, p.pb).value - signed_distance(c, p.pa, c, p.pb).value));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(signed_distance(prism, pairs()[i].pa, prism, pairs()[i].pb));
    if (++i == pairs().size()) i = 0;  // no division in the timed loop
  }
  state.counters["median_err"] = median(err);
  state.counters["max_err"] = *std::max_element(err.begin(), err.end());
}

void sd_analytic_cylinder(benchmark::State& state) { sd_cylinder<double>(state); }

BENCHMARK(sd_poly<float>)->Name("trade/signed_distance_poly20/float");
BENCHMARK(sd_poly<double>)->Name("trade/signed_distance_poly20/double");
BENCHMARK(sd_cylinder<float>)->Name("trade/signed_distance_cylinder/float");
BENCHMARK(sd_analytic_cylinder)->Name("trade/signed_distance_cylinder/double");
BENCHMARK(quasi_cube<float>)->Name("trade/quasi_phi_cube/float");
BENCHMARK(quasi_cube<double>)->Name("trade/quasi_phi_cube/double");
BENCHMARK(sd_prism)->Name("trade/signed_distance_prism")->RangeMultiplier(2)->Range(8, 256);

}  // namespace
