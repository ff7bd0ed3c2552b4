// What a step of the LP compaction knows of a block before its LP is written: the points of a
// part near a plane, the pairs within reach with their signed distances and the lower bound each
// must keep, the walls' slacks, and the moves the LP gives back.
#pragma once

#include "phipack/compact/compaction_scene.hpp"
#include "phipack/distance/signed_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

namespace phipack::detail {

/// The world points of a convex part with n·p ≥ h(n) − depth: every such vertex of a
/// polyhedron; for other shapes the support point along n and along eight directions tilted
/// 0.3 rad about it (round shapes have no finite set of contact points, and the certificate after
/// the step catches what the sample misses).
template <ConvexShape C>
void near_points(const C& c, const Placement<double>& at, const Vec3<double>& n, double depth,
                 std::vector<Vec3<double>>& out) {
  out.clear();
  const Vec3<double> local = at.direction_to_local(n);
  if constexpr (requires { c.vertices(); }) {
    double h = -std::numeric_limits<double>::infinity();
    for (const auto& v : c.vertices()) h = std::max(h, local.dot(v));
    for (const auto& v : c.vertices())
      if (local.dot(v) >= h - depth) out.push_back(at.to_world(v));
  } else {
    const Vec3<double> s = c.support(local);
    const double h = local.dot(s);
    out.push_back(at.to_world(s));
    const Vec3<double> u = local.unitOrthogonal(), w = local.cross(u);
    constexpr double tilt = 0.3;
    for (int k = 0; k < 8; ++k) {
      const double phi = k * std::numbers::pi / 4;
      const Vec3<double> d = std::cos(tilt) * local + std::sin(tilt) * (std::cos(phi) * u + std::sin(phi) * w);
      const Vec3<double> p = c.support(d);
      if (local.dot(p) >= h - depth && (p - s).squaredNorm() > 0) out.push_back(at.to_world(p));
    }
  }
}

/// The least proven lower bound of the signed distance over all pairs of convex parts.
template <class Shape>
double pair_lower(const Shape& a, const Placement<double>& pa, const Shape& b, const Placement<double>& pb) {
  double lower = std::numeric_limits<double>::infinity();
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      lower = std::min(lower, double(signed_distance(ca, wa, cb, wb).lower));
    });
  });
  return lower;
}

/// A lower bound kept ≥ 0 stays ≥ half of itself or of the margin (round-off and the LP's
/// tolerance must not undo a step); one already below 0 (a packing given so) must not fall.
inline double kept_lower(double lower, double kept_margin) {
  return lower >= 0 ? 0.5 * std::min(kept_margin, lower) : lower;
}

/// A pair of a block's step: its objects, the lower bound it must keep, and its pairs of convex
/// parts within reach with their signed distances (in the order for_each_convex visits them).
struct StepPair {
  struct PartContact {
    int part;
    SignedDistance<double> d;
  };
  std::size_t i = 0, j = 0;
  double required = 0;
  std::vector<PartContact> contacts;
};

/// A block's objects against the walls: the slack each has now and the slack it must keep.
struct BlockWalls {
  std::vector<double> slack, required;
};

/// The moves the LP gave a block, per object of the block.
struct BlockMoves {
  std::vector<Vec3<double>> dx, dw;
};

}  // namespace phipack::detail
