// Stage 1 of Scheithauer 2023's regular-sectional arrangement: lattices of identically oriented
// components, the first basis vector parallel to a platform side. Spacings come from the 3D
// signed distance (an adjusted phi-function: dist ≥ ρ), so inclined parts may overhang one
// another: the least spacing p along a row, then for every row shift q (step Scene::shift_step)
// the least row distance s keeping all near lattice neighbours ρ apart; the q with the least
// cell p·s wins. Each distance along a line is phipack::contact_along (Newton on a convex function),
// for a union the first over its members' pairs.
#pragma once

#include "phipack/platform/scheithauer2023.hpp"

#include <phipack/distance/contact_along.hpp>
#include <phipack/scene/shape_set.hpp>
#include <phipack/shapes/convex_polyhedron.hpp>
#include <phipack/shapes/cylinder.hpp>
#include <phipack/shapes/oblique_cylinder.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

namespace phipack::platform {

/// The shapes a platform holds; a cylinder-only scene evaluates no polyhedron code (the variant
/// dispatches on the part).
using Shape = ShapeSet<Cylinder<double>, ObliqueCylinder<double>, ConvexPolyhedron<double>>;

/// A convex member of a part, placed in the part's frame (a convex part is one member at the
/// identity; a union has one per member).
struct Member {
  Shape shape = Cylinder<double>(1, 1);
  Placement<double> local = Placement<double>::identity();
};

/// A component in one orientation: its members and rotation, and its exact extents.
struct Oriented {
  int geometry = 0;
  bool across = false;  ///< inclination across the rows (else along them)
  int orientation = 0;  ///< which of the geometry's allowed orientations (prisms, polyhedra, unions)
  std::vector<Member> members{Member{}};
  Pose<double> rotation;   ///< translation zero
  Vec3<double> low, high;  ///< support in ∓e_i plus wall_headroom: the part lies in centre − low .. centre + high
};

/// The placement of a part of `o` whose centre is at `position`.
inline Placement<double> placement_of(const Oriented& o, const Vec3<double>& position) {
  auto at = to_placement(o.rotation);
  at.translation = position;
  return at;
}

/// The support function of the part (the greatest over its members) at placement `at`.
inline double support(const Oriented& o, const Placement<double>& at, const Vec3<double>& d) {
  double h = -std::numeric_limits<double>::infinity();
  for (const auto& member : o.members)
    h = std::max(
        h, std::visit([&](const auto& s) { return support_value(s, at.compose(member.local), d); }, member.shape));
  return h;
}

/// The shape of a convex geometry (a cylinder, prism or polyhedron), inclined towards +x (its
/// rotation turns it afterwards).
inline Shape make_shape(const Geometry& g) {
  const double a = g.inclination_deg * std::numbers::pi / 180;
  if (g.shape == PartShape::prism) {
    std::vector<Vec3<double>> v;
    for (int k = 0; k < g.sides; ++k) {
      const double t = 2 * std::numbers::pi * k / g.sides;
      for (const double z : {-g.length / 2, g.length / 2})
        v.push_back({g.diameter / 2 * std::cos(t), g.diameter / 2 * std::sin(t), z});
    }
    return ConvexPolyhedron<double>::from_points(v);
  }
  if (g.shape == PartShape::polyhedron) {
    std::vector<Vec3<double>> v;
    for (const auto& p : g.points) v.push_back({p[0], p[1], p[2]});
    return ConvexPolyhedron<double>::from_points(v);
  }
  if (g.model == CylinderModel::oblique || a == 0) {
    if (a == 0) return Cylinder<double>(g.diameter / 2, g.length);
    return ObliqueCylinder<double>::inclined(g.diameter / 2, g.length, a);
  }
  return Cylinder<double>(g.diameter / 2, g.length);
}

/// The members of a geometry: one convex shape, or a union's members at their places.
inline std::vector<Member> make_members(const Geometry& g) {
  if (g.shape != PartShape::composed) return {Member{make_shape(g), Placement<double>::identity()}};
  std::vector<Member> out;
  const double deg = std::numbers::pi / 180;
  for (const auto& m : g.members) {
    const Vec3<double> e(m.rotation_deg[0] * deg, m.rotation_deg[1] * deg, m.rotation_deg[2] * deg);
    out.push_back(
        {make_shape(m), Placement<double>{Vec3<double>(m.position[0], m.position[1], m.position[2]), euler_zxz(e)}});
  }
  return out;
}

/// How far every part keeps from the faces of the building space, mm (it stands this far above
/// the platform): the certificate proves containment with no tolerance, and a face lying exactly
/// on a wall cannot be proven inside through the round-off of its placement (about 4e-13 mm here).
inline constexpr double wall_headroom = 1e-9;

/// Rows run along the lattice's first axis (local x of the section). `across`: the inclination
/// points across the rows. For a tilted right cylinder the tilt is a rotation about y by the angle.
/// A prism or polyhedron is first turned by its allowed orientation `orientation` (z-x-z Euler
/// angles in the scene), then tilted, then turned about z.
inline Oriented orient(const Scene& scene, int geometry, bool across, int orientation = 0) {
  const auto& g = scene.geometries[std::size_t(geometry)];
  Oriented o;
  o.geometry = geometry;
  o.across = across;
  o.orientation = orientation;
  o.members = make_members(g);
  const double a = g.inclination_deg * std::numbers::pi / 180;
  const double turn = across ? std::numbers::pi / 2 : 0;  // about z
  // z-x-z Euler angles: a tilt about y is Rz(π/2)·Rx(a)·Rz(−π/2); the turn adds to the first angle.
  const bool tilt = g.shape != PartShape::cylinder || g.model == CylinderModel::tilted;  // prisms, polyhedra, unions
  o.rotation.euler =
      (tilt && a != 0) ? Vec3<double>(turn + std::numbers::pi / 2, a, -std::numbers::pi / 2) : Vec3<double>(turn, 0, 0);
  if (g.shape != PartShape::cylinder && orientation < int(g.orientations.size())) {
    const auto& e = g.orientations[std::size_t(orientation)];
    const double deg = std::numbers::pi / 180;
    const Mat3<double> r = euler_zxz(o.rotation.euler) * euler_zxz(Vec3<double>(e[0] * deg, e[1] * deg, e[2] * deg));
    o.rotation.euler = euler_zxz_from_matrix(r);
  }
  const auto at = placement_of(o, Vec3<double>::Zero());
  for (int i = 0; i < 3; ++i) {
    Vec3<double> e = Vec3<double>::Zero();
    e[i] = 1;
    // The extents carry the head-room, so every layout built on them keeps it at every wall.
    o.high[i] = support(o, at, e) + wall_headroom;
    o.low[i] = support(o, at, Vec3<double>(-e)) + wall_headroom;
  }
  return o;
}

/// The signed distance of two parts: the least over their members' pairs.
inline double distance(const Oriented& a, const Vec3<double>& pa, const Oriented& b, const Vec3<double>& pb) {
  const auto A = placement_of(a, pa), B = placement_of(b, pb);
  double d = std::numeric_limits<double>::infinity();
  for (const auto& x : a.members)
    for (const auto& y : b.members)
      d = std::min(d, signed_distance(x.shape, A.compose(x.local), y.shape, B.compose(y.local)).value);
  return d;
}

/// The smallest t ≥ 0 such that member j of b, at start − t·u, is still ρ from member i of a, start
/// being ρ-feasible: Newton on the convex t ↦ dist from the feasible side never passes the root.
/// +∞ if never closer than ρ.
inline double approach(const Oriented& a, std::size_t i, const Oriented& b, std::size_t j, const Vec3<double>& start,
                       const Vec3<double>& u, double rho) {
  const auto A = placement_of(a, Vec3<double>::Zero()), B = placement_of(b, start);
  ContactAlongOptions<double> o;
  o.target = rho;
  o.slack = 1e-12;
  o.max_iterations = 80;
  o.moving = MovingShape::b;
  return contact_along(a.members[i].shape, A.compose(a.members[i].local), b.members[j].shape,
                       B.compose(b.members[j].local), Vec3<double>(-u), o)
      .travel;
}

/// The same for whole parts: the first pair of members to come within ρ stops b (for a union, the
/// least over the pairs; b at any start − t·u with t below it keeps ρ from a).
inline double approach(const Oriented& a, const Oriented& b, const Vec3<double>& start, const Vec3<double>& u,
                       double rho) {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.members.size(); ++i)
    for (std::size_t j = 0; j < b.members.size(); ++j) t = std::min(t, approach(a, i, b, j, start, u, rho));
  return t;
}

/// A lattice {i·(p, 0) + j·(q, s)} of one oriented component (rows along local x).
struct Lattice {
  double p = 0, q = 0, s = 0;
  [[nodiscard]] double cell() const { return p * s; }
};

/// Stage 1: the densest lattice with first vector along the rows: p the least spacing in a row,
/// then for every shift q (step `step`) the least row distance s keeping all near lattice
/// neighbours ρ apart; the q with the least cell area wins.
inline Lattice best_lattice(const Oriented& o, double rho, double step) {
  // Spacings are found on the signed distance's value; the certificate takes its proven lower
  // bound, which lay up to 2e-8 under the value for a cylinder beside an oblique one. Every
  // spacing keeps this much more than ρ by the value.
  constexpr double headroom = 1e-7;
  const double far = o.high[0] + o.low[0] + rho + 1;
  Lattice L;
  L.p = far - approach(o, o, {far, 0, 0}, {1, 0, 0}, rho) + headroom;
  // Copies further apart along x than this are ρ apart whatever their y; so are copies further
  // apart along y than `yreach`. A union's members may interleave with those of copies several
  // places along (thin members far apart), so every lattice neighbour within reach is checked,
  // not only the nearest ones.
  const double xreach = o.high[0] + o.low[0] + rho, yreach = o.high[1] + o.low[1] + rho;
  const double fy = yreach + 1;
  // The least y offset at which a copy x along keeps ρ from this one, coming from far along y
  // (for a union, the first contact over its members' pairs: further is free, nearer may not be).
  const auto least_y = [&](double x) {
    const double t = approach(o, o, {x, fy, 0}, {0, 1, 0}, rho);
    return std::isfinite(t) ? fy - t : 0.0;
  };
  const auto neighbours = [&](double x0, auto&& f) {
    for (long m = long(std::floor((-xreach - x0) / L.p)); m <= long(std::ceil((xreach - x0) / L.p)); ++m)
      f(x0 + double(m) * L.p);
  };
  const auto rows = [&](double q) {
    double s = 0;
    neighbours(q, [&](double x) { s = std::max(s, least_y(x)); });
    return s + headroom;
  };
  L.q = 0;
  L.s = rows(0);
  for (double q = step; q < L.p; q += step) {
    const double s = rows(q);
    if (s < L.s - 1e-12) L.s = s, L.q = q;
  }
  // Rows j apart (j ≥ 2) must be ρ apart as well: they are unless the parts are long across the
  // rows. s only grows here, so the rows already checked stay checked.
  for (int j = 2; j * L.s < yreach; ++j)
    neighbours(j * L.q, [&](double x) { L.s = std::max(L.s, least_y(x) / j + headroom); });
  return L;
}

}  // namespace phipack::platform
