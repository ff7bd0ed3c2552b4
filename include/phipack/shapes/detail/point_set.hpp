// Checks and measures of a point set before a convex hull is built of it: its extent, the power
// of two that brings it near unit size, and whether it has a volume at all (not too few points,
// not coincident, collinear or coplanar within what the precision can resolve).
#pragma once

#include "phipack/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace phipack {

namespace detail {

/// Size of a point set (largest extent of its bounding box), for relative tolerances.
template <class S>
S extent(const std::vector<Vec3<S>>& points) {
  Vec3<S> lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

/// 0 when a size is within 2^±60, else the exponent of a power of two that brings it to about 1.
template <class S>
int scale_exponent(const S& size) {
  using std::frexp;
  int e = 0;
  frexp(size, &e);
  return (e > 60 || e < -60) ? e : 0;
}

/// Rejects point sets that span no volume: fewer than four points, or all of them (to a relative
/// tolerance) on one line or in one plane.
template <class S>
void require_solid(const std::vector<Vec3<S>>& points) {
  using std::abs;
  if (points.size() < 4) {
    throw invalid_input("phipack: a convex polyhedron needs at least four points");
  }
  for (const auto& p : points) {
    require_finite(p, "polyhedron point");
  }
  const S size = extent(points);
  if (!(size > S(0))) {
    throw invalid_input("phipack: all polyhedron points coincide");
  }
  if (const int k = scale_exponent(size); k != 0) {  // exactly, by a power of two: see finish()
    using std::ldexp;
    std::vector<Vec3<S>> scaled = points;
    for (auto& p : scaled)
      for (int c = 0; c < 3; ++c) p[c] = ldexp(p[c], -k);
    require_solid(scaled);
    return;
  }
  // Farthest pair along the largest axis, farthest point from that line, farthest from the plane.
  const Vec3<S>& a = points.front();
  std::size_t ib = 0, ic = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((points[i] - a).squaredNorm() > (points[ib] - a).squaredNorm()) ib = i;
  }
  const Vec3<S> ab = points[ib] - a;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ab.cross(points[i] - a).squaredNorm() > ab.cross(points[ic] - a).squaredNorm()) ic = i;
  }
  const Vec3<S> normal = ab.cross(points[ic] - a);
  // Thinner than √ε of the size (1.5e-8 in double) along a second or third axis, a hull's facet
  // normals lose their digits: Qhull then drops points that stand out of it by far more than
  // round-off (seen at 2e-10). Such a set is refused as collinear or coplanar.
  using std::sqrt;
  const S tol = S(sqrt(epsilon<S>())) * size;
  if (!(normal.norm() > tol * ab.norm())) {
    throw invalid_input("phipack: polyhedron points are collinear (no volume)");
  }
  S height = 0;
  for (const auto& p : points) {
    height = std::max<S>(height, abs(normal.normalized().dot(p - a)));
  }
  if (!(height > tol)) {
    throw invalid_input("phipack: polyhedron points are coplanar (no volume)");
  }
}

}  // namespace detail

}  // namespace phipack
