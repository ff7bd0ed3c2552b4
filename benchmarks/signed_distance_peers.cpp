// Signed distance against FCL (fcl::distance, signed, GST_LIBCCD: on objects made per call, on
// persistent objects, and its narrowphase solver directly) and libccd (ccdGJKPenetration,
// ccdMPRPenetration) on the same random pairs in the same run. Each benchmark reports the time
// per pair and, as counters, the median and largest error against the brute-force reference.
//   ./build/benchmarks/phipack-bench --benchmark_filter=peers
#include <benchmark/benchmark.h>
#include <ccd/ccd.h>
#include <fcl/fcl.h>

#include "scenes.hpp"

namespace {
using namespace bench;

struct PairSet {
  std::vector<PlacedPair> pairs;
  std::vector<double> reference;
};

/// 256 random pairs of the polyhedron (about half overlapping), and the subset that overlaps.
const PairSet& pair_set(const ConvexPolyhedron<double>& shape, bool overlapping_only) {
  static std::map<std::pair<const void*, bool>, PairSet> cache;
  auto [it, fresh] = cache.try_emplace({&shape, overlapping_only});
  if (fresh) {
    for (const auto& p : random_pairs(overlapping_only ? 600 : 256, 0.7, 99)) {
      const double r = static_cast<double>(ref::polyhedron_signed_distance(shape, p.pa, shape, p.pb));
      if (overlapping_only && !(r < 0)) continue;
      it->second.pairs.push_back(p);
      it->second.reference.push_back(r);
    }
  }
  return it->second;
}

const ConvexPolyhedron<double>& pick(int which) { return which == 0 ? shapes().cube : shapes().poly20; }

void report(benchmark::State& state, const PairSet& set, const std::vector<double>& values) {
  std::vector<double> err;
  for (std::size_t i = 0; i < values.size(); ++i) err.push_back(std::abs(values[i] - set.reference[i]));
  state.counters["median_err"] = median(err);
  state.counters["max_err"] = *std::max_element(err.begin(), err.end());
  state.counters["pairs"] = double(set.pairs.size());
}

// ---- phipack
void phipack_sd(benchmark::State& state) {
  const auto& shape = pick(int(state.range(0)));
  const auto& set = pair_set(shape, state.range(1) != 0);
  std::vector<double> values;
  for (const auto& p : set.pairs) values.push_back(signed_distance(shape, p.pa, shape, p.pb).value);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(signed_distance(shape, set.pairs[i].pa, shape, set.pairs[i].pb));
    if (++i == set.pairs.size()) i = 0;  // no division in the timed loop
  }
  report(state, set, values);
}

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
  const auto& shape = pick(int(state.range(0)));
  const auto& set = pair_set(shape, state.range(1) != 0);
  const std::shared_ptr<fcl::CollisionGeometryd> g = fcl_convex(shape);
  std::vector<double> values;
  for (const auto& p : set.pairs) values.push_back(fcl_signed_distance(g, p));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fcl_signed_distance(g, set.pairs[i]));
    if (++i == set.pairs.size()) i = 0;  // no division in the timed loop
  }
  report(state, set, values);
}

/// Times call(i) over the pair set in turn, after one untimed pass for the errors.
template <class Call>
void time_pairs(benchmark::State& state, const PairSet& set, Call&& call) {
  std::vector<double> values;
  for (std::size_t i = 0; i < set.pairs.size(); ++i) values.push_back(call(i));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(call(i));
    if (++i == set.pairs.size()) i = 0;  // no division in the timed loop
  }
  report(state, set, values);
}

// FCL the way its users call it on shapes they keep: CollisionObjects made once and reused
// (fcl::distance on persistent objects), and the narrowphase solver on the shapes directly.
void fcl_persistent_sd(benchmark::State& state) {
  const auto& shape = pick(int(state.range(0)));
  const auto& set = pair_set(shape, state.range(1) != 0);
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
  const auto& shape = pick(int(state.range(0)));
  const auto& set = pair_set(shape, state.range(1) != 0);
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
  const auto& shape = pick(int(state.range(0)));
  const auto& set = pair_set(shape, true);
  std::vector<double> values;
  for (const auto& p : set.pairs) values.push_back(ccd_signed_distance<mpr>(shape, p));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ccd_signed_distance<mpr>(shape, set.pairs[i]));
    if (++i == set.pairs.size()) i = 0;  // no division in the timed loop
  }
  report(state, set, values);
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
