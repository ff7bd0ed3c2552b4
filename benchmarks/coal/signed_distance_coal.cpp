// Signed distance against coal's fastest path, coal::ComputeDistance (GJK + EPA, tolerance 1e-12),
// on the same pairs as peers/phipack (benchmarks/signed_distance_peers.cpp), in one binary and one
// run. coal is compiled from its sources for this measurement only (benchmarks/coal/build.sh); it
// is never a dependency of phipack.
//   bash benchmarks/coal/build.sh && /tmp/phipack-coal/phipack-vs-coal --benchmark_filter=coal
#include <benchmark/benchmark.h>

#include <coal/distance.h>
#include <coal/shape/convex.h>

#include "pair_timing.hpp"

namespace {
using namespace bench;

void phipack_sd(benchmark::State& state) { time_signed_distance(state); }

/// The polyhedron as coal's Convex<Triangle>, its polygons fan-triangulated.
std::shared_ptr<coal::Convex<coal::Triangle>> coal_convex(const ConvexPolyhedron<double>& p) {
  auto points = std::make_shared<std::vector<coal::Vec3s>>();
  for (const auto& v : p.vertices()) points->push_back(v);
  auto triangles = std::make_shared<std::vector<coal::Triangle>>();
  for (const auto& f : p.faces()) {
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      triangles->emplace_back(coal::Triangle::index_type(f[0]), coal::Triangle::index_type(f[k]),
                              coal::Triangle::index_type(f[k + 1]));
  }
  auto out = std::make_shared<coal::Convex<coal::Triangle>>(points, unsigned(points->size()), triangles,
                                                            unsigned(triangles->size()));
  out->computeLocalAABB();
  return out;
}

coal::Transform3s coal_pose(const Placement<double>& p) { return {p.rotation, p.translation}; }

void coal_sd(benchmark::State& state) {
  const auto& shape = cube_or_poly20(state.range(0));
  const auto& set = distance_pairs(shape, state.range(1));
  const auto g = coal_convex(shape);
  std::vector<std::pair<coal::Transform3s, coal::Transform3s>> poses;
  for (const auto& p : set.pairs) poses.emplace_back(coal_pose(p.pa), coal_pose(p.pb));
  const coal::ComputeDistance compute(g.get(), g.get());
  coal::DistanceRequest request(true, true);
  request.gjk_tolerance = 1e-12;
  request.epa_tolerance = 1e-12;
  time_pairs(state, set, [&](std::size_t i) {
    coal::DistanceResult result;
    return compute(poses[i].first, poses[i].second, request, result);
  });
}

// Arguments: {shape (0 cube, 1 poly20), set (0 random, 1 overlapping only, 2 separated only)}
void pair_args(benchmark::internal::Benchmark* b) {
  for (int shape : {0, 1})
    for (int set : {0, 1, 2}) b->Args({shape, set});
}
BENCHMARK(phipack_sd)->Name("coal_peer/phipack")->Apply(pair_args);
BENCHMARK(coal_sd)->Name("coal_peer/coal")->Apply(pair_args);

}  // namespace
