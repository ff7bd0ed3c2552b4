// Shared inputs of the benchmarks: the shapes, and fixed sets of random placed pairs with their
// reference signed distances (brute force in long double, from tests/support/reference.hpp).
#pragma once

#include <phipack/phipack.hpp>

#include "support/reference.hpp"

#include <map>
#include <utility>
#include <vector>

namespace bench {

using namespace phipack;

inline ConvexPolyhedron<double> random_poly(int points, std::uint64_t seed) {
  RandomPolyhedronOptions<double> o;
  o.points = points;
  o.aspect = {1.0, 0.8, 0.6};
  o.mean_width = 1.0;
  return random_convex_polyhedron<double>(seed, o);
}

struct Shapes {
  ConvexPolyhedron<double> cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  ConvexPolyhedron<double> poly20 = random_poly(20, 1);
  ConvexPolyhedron<double> poly100 = random_poly(100, 2);
  Cylinder<double> cylinder{0.4, 1.3};
  ObliqueCylinder<double> oblique = ObliqueCylinder<double>::inclined(0.35, 1.2, 0.26);
  Sphere<double> sphere{0.5};
  Union<Cylinder<double>, Sphere<double>, Sphere<double>> dumbbell{
      Part<Cylinder<double>>{Cylinder<double>(0.1, 1.2), {}},
      Part<Sphere<double>>{Sphere<double>(0.3), Placement<double>::translated({0, 0, 0.6})},
      Part<Sphere<double>>{Sphere<double>(0.3), Placement<double>::translated({0, 0, -0.6})}};
};

inline const Shapes& shapes() {
  static const Shapes s;
  return s;
}

struct PlacedPair {
  Pose<double> a, b;
  Placement<double> pa, pb;
};

/// `count` random pairs within `spread` of each other (about half of them overlapping).
inline std::vector<PlacedPair> random_pairs(int count, double spread, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<PlacedPair> out;
  for (int i = 0; i < count; ++i) {
    PlacedPair p{ref::random_pose(rng, spread), ref::random_pose(rng, spread), {}, {}};
    p.pa = to_placement(p.a);
    p.pb = to_placement(p.b);
    out.push_back(p);
  }
  return out;
}

struct PairSet {
  std::vector<PlacedPair> pairs;
  std::vector<double> reference;  ///< each pair's signed distance, brute force in long double
};

/// The signed distance's pair sets of one shape: 256 random pairs within 0.7 (`set` 0: most
/// overlapping for cubes, about half for 20-vertex hulls), the overlapping ones among 600 such
/// pairs (1), and the separated ones among the 256 (2). Made once per shape and set.
inline const PairSet& distance_pairs(const ConvexPolyhedron<double>& shape, long set) {
  static std::map<std::pair<const void*, long>, PairSet> cache;
  auto [it, fresh] = cache.try_emplace({&shape, set});
  if (fresh) {
    for (const auto& p : random_pairs(set == 1 ? 600 : 256, 0.7, 99)) {
      const double r = static_cast<double>(ref::polyhedron_signed_distance(shape, p.pa, shape, p.pb));
      if ((set == 1 && !(r < 0)) || (set == 2 && !(r > 0))) continue;
      it->second.pairs.push_back(p);
      it->second.reference.push_back(r);
    }
  }
  return it->second;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace bench
