// Signed distance against FCL (fcl::distance, signed, GST_LIBCCD: on objects made per call, on
// persistent objects, and its narrowphase solver directly) and libccd (ccdGJKPenetration,
// ccdMPRPenetration) on the same random pairs in the same run. Each benchmark reports the time
// per pair and, as counters, the median and largest error against the brute-force reference.
//   ./build/benchmarks/phipack-bench --benchmark_filter=peers
#include <benchmark/benchmark.h>
#include <ccd/ccd.h>
#include <fcl/fcl.h>

#include "pair_timing.hpp"

namespace {
using namespace bench;

// ---- phipack
void phipack_sd(benchmark::State& state) { time_signed_distance(state); }

// ---- FCL
std::shared_ptr<fcl::Convex<double>> fcl_convex(const ConvexPolyhedron<double>& p) {
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& v : p.vertices()) verts->push_back(v);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& f : p.faces()) {
    faces->push_back(int(f.size()));
    faces->insert(faces->end(), f.begin(), f.end());
  }
  return std::make_shared<fcl::Convex<double>>(verts, int(p.faces().size()), faces);
}

fcl::Transform3d fcl_pose(const Placement<double>& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.rotation;
  t.translation() = p.translation;
  return t;
}

double fcl_signed_distance(const std::shared_ptr<fcl::CollisionGeometryd>& g, const PlacedPair& p) {
  fcl::CollisionObjectd a(g, fcl_pose(p.pa)), b(g, fcl_pose(p.pb));
  fcl::DistanceRequestd request(true, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&a, &b, request, result);
  return result.min_distance;
}

void fcl_sd(benchmark::State& state) {
  const auto& shape = cube_or_poly20(state.range(0));
  const auto& set = distance_pairs(shape, state.range(1));
  const std::shared_ptr<fcl::CollisionGeometryd> g = fcl_convex(shape);
  time_pairs(state, set, [&](std::size_t i) { return fcl_signed_distance(g, set.pairs[i]); });
}

// FCL the way its users call it on shapes they keep: CollisionObjects made once and reused
// (fcl::distance on persistent objects), and the narrowphase solver on the shapes directly.
void fcl_persistent_sd(benchmark::State& state) {
  const auto& shape = cube_or_poly20(state.range(0));
  const auto& set = distance_pairs(shape, state.range(1));
  const std::shared_ptr<fcl::CollisionGeometryd> g = fcl_convex(shape);
  std::vector<std::pair<fcl::CollisionObjectd, fcl::CollisionObjectd>> objects;
  objects.reserve(set.pairs.size());
  for (const auto& p : set.pairs)
    objects.emplace_back(fcl::CollisionObjectd(g, fcl_pose(p.pa)), fcl::CollisionObjectd(g, fcl_pose(p.pb)));
  fcl::DistanceRequestd request(true, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  const auto call = [&](std::size_t i) {
    fcl::DistanceResultd result;
    fcl::distance(&objects[i].first, &objects[i].second, request, result);
    return result.min_distance;
  };
  time_pairs(state, set, call);
}

void fcl_narrowphase_sd(benchmark::State& state) {
  const auto& shape = cube_or_poly20(state.range(0));
  const auto& set = distance_pairs(shape, state.range(1));
  const auto g = fcl_convex(shape);
  std::vector<std::pair<fcl::Transform3d, fcl::Transform3d>> poses;
  for (const auto& p : set.pairs) poses.emplace_back(fcl_pose(p.pa), fcl_pose(p.pb));
  const fcl::detail::GJKSolver_libccd<double> solver;
  const auto call = [&](std::size_t i) {
    double d = 0;
    solver.shapeSignedDistance(*g, poses[i].first, *g, poses[i].second, &d);
    return d;
  };
  time_pairs(state, set, call);
}

// ---- libccd (penetration only: it has no distance for separated pairs)
struct CcdObject {
  const ConvexPolyhedron<double>* shape;
  Placement<double> at;
};

void ccd_support(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& o = *static_cast<const CcdObject*>(obj);
  const Vec3<double> p = support_point(*o.shape, o.at, Vec3<double>(dir->v[0], dir->v[1], dir->v[2]));
  ccdVec3Set(out, p[0], p[1], p[2]);
}

void ccd_center(const void* obj, ccd_vec3_t* out) {
  const auto& o = *static_cast<const CcdObject*>(obj);
  const Vec3<double> c = o.at.to_world(o.shape->centroid());
  ccdVec3Set(out, c[0], c[1], c[2]);
}

template <bool mpr>
double ccd_signed_distance(const ConvexPolyhedron<double>& shape, const PlacedPair& p) {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccd_support;
  ccd.support2 = ccd_support;
  ccd.center1 = ccd_center;
  ccd.center2 = ccd_center;
  ccd.max_iterations = 500;
  ccd.epa_tolerance = 1e-12;
  ccd.mpr_tolerance = 1e-12;
  const CcdObject a{&shape, p.pa}, b{&shape, p.pb};
  ccd_real_t depth = 0;
  ccd_vec3_t dir, pos;
  const int r =
      mpr ? ccdMPRPenetration(&a, &b, &ccd, &depth, &dir, &pos) : ccdGJKPenetration(&a, &b, &ccd, &depth, &dir, &pos);
  return r == 0 ? -double(depth) : 0.0;
}

template <bool mpr>
void ccd_sd(benchmark::State& state) {
  const auto& shape = cube_or_poly20(state.range(0));
  const auto& set = distance_pairs(shape, 1);
  time_pairs(state, set, [&](std::size_t i) { return ccd_signed_distance<mpr>(shape, set.pairs[i]); });
}

// Arguments: {shape (0 cube, 1 poly20), overlapping only}
void pair_args(benchmark::internal::Benchmark* b) {
  for (int shape : {0, 1})
    for (int overlapping : {0, 1}) b->Args({shape, overlapping});
}
BENCHMARK(phipack_sd)->Name("peers/phipack")->Apply(pair_args);
BENCHMARK(fcl_sd)->Name("peers/fcl_gst_libccd")->Apply(pair_args);
BENCHMARK(fcl_persistent_sd)->Name("peers/fcl_persistent_objects")->Apply(pair_args);
BENCHMARK(fcl_narrowphase_sd)->Name("peers/fcl_narrowphase")->Apply(pair_args);
BENCHMARK(ccd_sd<false>)->Name("peers/libccd_gjk_epa")->Args({0, 1})->Args({1, 1});
BENCHMARK(ccd_sd<true>)->Name("peers/libccd_mpr")->Args({0, 1})->Args({1, 1});

}  // namespace
