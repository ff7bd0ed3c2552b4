// Solid fraction in any box of a walled packing, and against the distance from each wall: where
// the layers a wall orders gain or lose density, a layer's or a pile's density below its top, and
// the interior's figure against the box. Any scene: polyhedra, round shapes, unions, shape sets.
//
// A polyhedron's share of a region is exact: it is clipped by the region's walls that cut it (its
// faces clipped, closed by a cap on each plane) and its volume summed from the cones of its faces
// to a point inside. A round shape is clipped so as its inscribed mesh of `round_segments` around
// (shapes/mesh.hpp), the share scaled by the shape's exact volume over the mesh's: the whole shape
// counts exactly, a cut one to about (2π / segments)² of its volume (1e-3 at the default 96).
// A union counts as the sum of its parts (exact for parts that do not overlap, as its volume()).
#pragma once

#include "phipack/scene/objects.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"
#include "phipack/shapes/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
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

inline FaceLoops face_loops(const Mesh& local, const Placement<double>& at) {
  FaceLoops out;
  for (const auto& t : local.triangles)
    out.push_back({at.to_world(local.vertices[std::size_t(t[0])]), at.to_world(local.vertices[std::size_t(t[1])]),
                   at.to_world(local.vertices[std::size_t(t[2])])});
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

namespace detail {
/// A convex shape's solid (world face loops) and the factor that turns the solid's clipped volume
/// into the shape's: 1 for a polyhedron, exact volume over mesh volume for a round shape.
template <ConvexShape Shape>
std::pair<FaceLoops, double> solid_of(const Shape& shape, const Placement<double>& at, int round_segments) {
  if constexpr (std::is_same_v<Shape, ConvexPolyhedron<scalar_of<Shape>>>) {
    return {face_loops(shape, at), 1.0};
  } else {
    FaceLoops solid;
    if constexpr (requires { local_mesh(shape, round_segments); }) {
      solid = face_loops(local_mesh(shape, round_segments), at);
    } else {  // a user's shape: the hull of its support points in round_segments² directions
      std::vector<Vec3<double>> points;
      const int count = round_segments * round_segments;
      for (int i = 0; i < count; ++i) {
        const double z = 1 - (2 * i + 1.0) / count, r = std::sqrt(1 - z * z);
        const double a = std::numbers::pi * (3 - std::sqrt(5.0)) * i;
        const Vec3<scalar_of<Shape>> n(r * std::cos(a), r * std::sin(a), z);
        points.push_back(shape.support(n).template cast<double>());
      }
      solid = face_loops(ConvexPolyhedron<double>::from_points(points), at);
    }
    return {solid, double(shape.volume()) / volume(solid)};
  }
}

/// The volume of the convex shape at `at` inside the box [lo, hi].
template <ConvexShape Shape>
double convex_volume_in_box(const Shape& shape, const Placement<double>& at, const Vec3<double>& lo,
                            const Vec3<double>& hi, int round_segments) {
  const double r = shape.bounding_radius();
  const Vec3<double>& c = at.translation;
  if (((c - lo).array() >= r).all() && ((hi - c).array() >= r).all()) return double(shape.volume());
  if (((c - lo).array() <= -r).any() || ((hi - c).array() <= -r).any()) return 0;
  auto [solid, factor] = solid_of(shape, at, round_segments);
  for (int axis = 0; axis < 3 && !solid.empty(); ++axis) {
    Vec3<double> e = Vec3<double>::Zero();
    e[axis] = 1;
    if (c[axis] - lo[axis] < r) solid = clipped(solid, -e, -lo[axis]);
    if (!solid.empty() && hi[axis] - c[axis] < r) solid = clipped(solid, e, hi[axis]);
  }
  return factor * volume(solid);
}

template <ConvexShape Shape>
double convex_volume_below(const Shape& shape, const Placement<double>& at, const Vec3<double>& n, double c,
                           int round_segments) {
  const double centre = n.dot(at.translation), r = shape.bounding_radius();
  if (c <= centre - r) return 0;
  if (c >= centre + r) return double(shape.volume());
  auto [solid, factor] = solid_of(shape, at, round_segments);
  return factor * volume(clipped(solid, n, c));
}

/// Σ f(part, its world placement) over the object's convex parts.
template <class Shape, class F>
double sum_over_parts(const Shape& shape, const Placement<double>& at, F&& f) {
  double sum = 0;
  for_each_convex(shape, at, [&](const auto& part, const Placement<double>& w) { sum += f(part, w); });
  return sum;
}
}  // namespace detail

/// The volume of the object at `at` inside the box [lo, hi] (a convex shape, a union by its parts,
/// a shape set's member): exact for polyhedra, to ~(2π / round_segments)² for a cut round shape.
template <class Shape>
double volume_in_box(const Shape& shape, const Placement<double>& at, const Vec3<double>& lo, const Vec3<double>& hi,
                     int round_segments = 96) {
  return detail::sum_over_parts(shape, at, [&](const auto& part, const Placement<double>& w) {
    return detail::convex_volume_in_box(part, w, lo, hi, round_segments);
  });
}

/// The volume of the object at `at` on the side n·x ≤ c of a plane (n a unit vector).
template <class Shape>
double volume_below(const Shape& shape, const Placement<double>& at, const Vec3<double>& n, double c,
                    int round_segments = 96) {
  return detail::sum_over_parts(shape, at, [&](const auto& part, const Placement<double>& w) {
    return detail::convex_volume_below(part, w, n, c, round_segments);
  });
}

/// The solid fraction of the box [lo, hi] (inside the packing's container): the objects' volume in
/// it over its volume. A layer is the container's footprint between two heights; a pile's density
/// below its top is the box from the floor to a height under its highest objects.
template <class Shape>
double density_in_box(const Packing<Shape>& packing, const Vec3<double>& lo, const Vec3<double>& hi,
                      int round_segments = 96) {
  static_cast<void>(packing.require_container("density_in_box"));
  if (!lo.allFinite() || !hi.allFinite() || !((hi - lo).array() > 0).all())
    throw invalid_input("phipack: density_in_box needs a box of finite corners lo < hi");
  double v = 0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    v += volume_in_box(packing.shape(i), packing.placement(i), lo, hi, round_segments);
  return v / (hi - lo).prod();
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

/// The profiles of a walled packing: `slabs` slabs of width `bin` from each wall, each over the
/// cross-section that keeps `skin` from the other four walls (so one wall's layers are not mixed
/// into another's profile), and the box's and the interior's fractions. Every object clipped to
/// each region (volume_in_box).
template <class Shape>
PackingProfile packing_profile(const Packing<Shape>& packing, double bin, int slabs, double skin,
                               int round_segments = 96) {
  const Container& box = packing.require_container("packing_profile");
  if (!(bin > 0) || !std::isfinite(bin)) throw invalid_input("phipack: packing_profile needs a bin > 0");
  if (slabs < 1) throw invalid_input("phipack: packing_profile needs at least one slab");
  if (!(skin >= 0) || !(2 * std::max(skin, bin * slabs) < box.size.minCoeff()))
    throw invalid_input("phipack: packing_profile's slabs and skin must stay short of the box's middle");
  PackingProfile out;
  out.bin = bin;
  out.skin = skin;
  const auto region = [&](const Vec3<double>& lo, const Vec3<double>& hi) {
    return density_in_box(packing, lo, hi, round_segments);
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
