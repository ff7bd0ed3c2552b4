// Solid fraction against the distance from each wall of a walled packing of convex polyhedra:
// where the layers a wall orders gain or lose density, and the interior's figure against the box.
//
// Each region's share is exact: every polyhedron is clipped by the region's walls that cut it
// (its faces clipped, closed by a cap on each plane) and its volume summed from the cones of its
// faces to a point inside.
#pragma once

#include "phipack/scene/packing.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace phipack {

namespace detail {

/// A convex solid as its faces, each a loop of world points: a placed polyhedron, clipped.
using FaceLoops = std::vector<std::vector<Vec3<double>>>;

template <class S>
FaceLoops face_loops(const ConvexPolyhedron<S>& shape, const Placement<double>& at) {
  FaceLoops out;
  for (const auto& face : shape.faces()) {
    auto& loop = out.emplace_back();
    for (int v : face)
      loop.push_back(at.rotation * shape.vertices()[std::size_t(v)].template cast<double>() + at.translation);
  }
  return out;
}

/// The solid's part on the side n·x ≤ c: each face clipped (Sutherland–Hodgman), and the cap on
/// the plane, its points ordered by angle about their mean (the cap is convex).
inline FaceLoops clipped(const FaceLoops& solid, const Vec3<double>& n, double c) {
  FaceLoops out;
  std::vector<Vec3<double>> cap;
  for (const auto& face : solid) {
    std::vector<Vec3<double>> kept;
    for (std::size_t k = 0; k < face.size(); ++k) {
      const Vec3<double>& p = face[k];
      const Vec3<double>& q = face[(k + 1) % face.size()];
      const double dp = n.dot(p) - c, dq = n.dot(q) - c;
      if (dp <= 0) kept.push_back(p);
      if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
        kept.push_back(p + (dp / (dp - dq)) * (q - p));
        cap.push_back(kept.back());
      }
    }
    if (kept.size() >= 3) out.push_back(std::move(kept));
  }
  if (cap.size() >= 3) {
    Vec3<double> mid = Vec3<double>::Zero();
    for (const auto& p : cap) mid += p / double(cap.size());
    const Vec3<double> u = (cap[0] - mid).normalized(), w = n.cross(u);
    std::sort(cap.begin(), cap.end(), [&](const Vec3<double>& a, const Vec3<double>& b) {
      return std::atan2(w.dot(a - mid), u.dot(a - mid)) < std::atan2(w.dot(b - mid), u.dot(b - mid));
    });
    out.push_back(std::move(cap));  // orientation does not matter to the volume: see volume()
  }
  return out;
}

/// The volume of a closed convex solid: ⅙ Σ |q_f · (2 a_f)| over its faces, each face's cone to
/// a point inside (the mean of its points) taken with its absolute value, so a face's
/// orientation does not matter.
inline double volume(const FaceLoops& solid) {
  Vec3<double> mid = Vec3<double>::Zero();
  long points = 0;
  for (const auto& face : solid)
    for (const auto& p : face) mid += p, ++points;
  if (points == 0) return 0;
  mid /= double(points);
  double six = 0;
  for (const auto& face : solid) {
    Vec3<double> twice_area = Vec3<double>::Zero();
    for (std::size_t k = 0; k < face.size(); ++k)
      twice_area += (face[k] - mid).cross(face[(k + 1) % face.size()] - mid);
    six += std::abs((face[0] - mid).dot(twice_area));
  }
  return six / 6;
}

}  // namespace detail

/// The volume of the polyhedron at `at` inside the box [lo, hi] (exact: the polyhedron clipped by
/// each wall that cuts it).
template <class S>
double volume_in_box(const ConvexPolyhedron<S>& shape, const Placement<double>& at, const Vec3<double>& lo,
                     const Vec3<double>& hi) {
  const double r = shape.bounding_radius();
  const Vec3<double>& c = at.translation;
  if (((c - lo).array() >= r).all() && ((hi - c).array() >= r).all()) return double(shape.volume());
  if (((c - lo).array() <= -r).any() || ((hi - c).array() <= -r).any()) return 0;
  detail::FaceLoops solid = detail::face_loops(shape, at);
  for (int axis = 0; axis < 3 && !solid.empty(); ++axis) {
    Vec3<double> e = Vec3<double>::Zero();
    e[axis] = 1;
    if (c[axis] - lo[axis] < r) solid = detail::clipped(solid, -e, -lo[axis]);
    if (!solid.empty() && hi[axis] - c[axis] < r) solid = detail::clipped(solid, e, hi[axis]);
  }
  return detail::volume(solid);
}

/// The volume of the polyhedron at `at` on the side n·x ≤ c of a plane (n a unit vector).
template <class S>
double volume_below(const ConvexPolyhedron<S>& shape, const Placement<double>& at, const Vec3<double>& n, double c) {
  const double centre = n.dot(at.translation), r = shape.bounding_radius();
  if (c <= centre - r) return 0;
  if (c >= centre + r) return double(shape.volume());
  return detail::volume(detail::clipped(detail::face_loops(shape, at), n, c));
}

/// The solid fraction in slabs parallel to one wall, from the wall inwards.
struct WallProfile {
  std::string wall;              ///< "x low", "x high", "y low", "y high", "floor", "lid"
  std::vector<double> fraction;  ///< slab k: distances [k·bin, (k + 1)·bin) from the wall
};

struct PackingProfile {
  double bin = 0, skin = 0;
  std::vector<WallProfile> walls;  ///< the six walls
  double box = 0;                  ///< the solid fraction of the whole box
  double interior = 0;             ///< of the box less `skin` at every wall
};

/// The profiles of a packing of polyhedra in a box with a lid: `slabs` slabs of width `bin` from
/// each wall, each over the cross-section that keeps `skin` from the other four walls (so one
/// wall's layers are not mixed into another's profile), and the box's and the interior's
/// fractions. Exact: every object clipped to each region.
template <class S>
PackingProfile packing_profile(const Packing<ConvexPolyhedron<S>>& packing, double bin, int slabs, double skin) {
  const Container& box = packing.require_container("packing_profile");
  if (!(bin > 0) || !std::isfinite(bin)) throw invalid_input("phipack: packing_profile needs a bin > 0");
  if (slabs < 1) throw invalid_input("phipack: packing_profile needs at least one slab");
  if (!(skin >= 0) || !(2 * std::max(skin, bin * slabs) < box.size.minCoeff()))
    throw invalid_input("phipack: packing_profile's slabs and skin must stay short of the box's middle");
  PackingProfile out;
  out.bin = bin;
  out.skin = skin;
  const auto region = [&](const Vec3<double>& lo, const Vec3<double>& hi) {
    double v = 0;
    for (std::size_t i = 0; i < packing.size(); ++i) v += volume_in_box(packing.shape(i), packing.placement(i), lo, hi);
    return v / (hi - lo).prod();
  };
  const char* names[3][2] = {{"x low", "x high"}, {"y low", "y high"}, {"floor", "lid"}};
  const Vec3<double> inner_lo = Vec3<double>::Constant(skin), inner_hi = box.size - inner_lo;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      WallProfile w{names[axis][side], {}};
      for (int k = 0; k < slabs; ++k) {
        Vec3<double> lo = inner_lo, hi = inner_hi;
        lo[axis] = side == 0 ? k * bin : box.size[axis] - (k + 1) * bin;
        hi[axis] = lo[axis] + bin;
        w.fraction.push_back(region(lo, hi));
      }
      out.walls.push_back(std::move(w));
    }
  out.box = region(Vec3<double>::Zero(), box.size);
  out.interior = region(inner_lo, inner_hi);
  return out;
}

}  // namespace phipack
