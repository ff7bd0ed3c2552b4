// Whether a dense packing stayed random: the order measures a jammed state is reported with.
//
// Q6 is Steinhardt's global bond-orientational order of the bonds between neighbours (pairs
// whose surfaces come within a reach): √(4π/13 · Σ_m |⟨Y_6m⟩|²) over all bonds. It is about
// 1/√bonds for a random packing and 0.575 for a face-centred cubic crystal (0.511 body-centred).
// The share of face-to-face contacts counts, among the bonds of two polyhedra, those whose
// closest features are a face of each: at least three vertices of each within a tolerance of the
// plane through its closest point normal to the pair's direction. Jammed packings of Platonic
// solids have few; a packing that crystallises, or columns of stacked faces, has many.
#pragma once

#include "phipack/distance/signed_distance.hpp"
#include "phipack/scene/certificate.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

namespace phipack {

struct OrderMeasures {
  long bonds = 0;  ///< pairs (of images, in a periodic cell) whose surfaces are within the reach
  double q6 = std::numeric_limits<double>::quiet_NaN();  ///< global bond order; NaN without bonds
  /// Share of bonds that are face-to-face; NaN unless the objects are polyhedra and have bonds.
  double face_to_face = std::numeric_limits<double>::quiet_NaN();
};

namespace detail {

/// How many vertices of the polyhedron at `at` lie within `tolerance` of its support plane
/// normal to the world direction n.
template <class S>
int vertices_on_support_plane(const ConvexPolyhedron<S>& p, const Placement<S>& at, const Vec3<S>& n, S tolerance) {
  const Vec3<S> local = at.direction_to_local(n);
  S top = -std::numeric_limits<S>::infinity();
  for (const auto& v : p.vertices()) top = std::max(top, local.dot(v));
  int count = 0;
  for (const auto& v : p.vertices()) count += local.dot(v) >= top - tolerance ? 1 : 0;
  return count;
}

}  // namespace detail

/// The order measures of a packing whose objects are convex shapes: bonds are pairs whose proven
/// upper bound of the signed distance is at most `reach`; a face counts when its vertices are
/// within `face_tolerance` of the contact plane (both in the packing's length unit).
template <class Shape>
OrderMeasures order_measures(const Packing<Shape>& packing, double reach, double face_tolerance) {
  static_assert(ConvexShape<Shape>, "order_measures takes packings of convex shapes");
  OrderMeasures m;
  std::array<std::complex<double>, 7> q{};  // m = 0 … 6; negative m mirror them for real bonds
  long faces = 0;
  detail::for_each_close_pair(packing, reach, [&](int ii, int jj, const ImageShift&, const Placement<double>& at_j) {
    const auto i = std::size_t(ii), j = std::size_t(jj);
    const auto& a = packing.shape(i);
    const auto& pa = packing.placement(i);
    const auto d = signed_distance(a, pa, packing.shape(j), at_j);
    if (!(d.upper <= reach)) return;
    ++m.bonds;
    const Vec3<double> bond = at_j.translation - pa.translation;
    const double theta = std::acos(std::clamp(bond.z() / std::max(bond.norm(), 1e-300), -1.0, 1.0));
    const double azimuth = std::atan2(bond.y(), bond.x());
    for (int k = 0; k <= 6; ++k) q[std::size_t(k)] += std::sph_legendre(6, k, theta) * std::polar(1.0, k * azimuth);
    if constexpr (std::is_same_v<Shape, ConvexPolyhedron<double>>) {
      const bool face_a = detail::vertices_on_support_plane(a, pa, d.normal, face_tolerance) >= 3;
      const bool face_b =
          detail::vertices_on_support_plane(packing.shape(j), at_j, Vec3<double>(-d.normal), face_tolerance) >= 3;
      faces += face_a && face_b ? 1 : 0;
    }
  });
  if (m.bonds == 0) return m;
  double sum = std::norm(q[0]);
  for (int k = 1; k <= 6; ++k) sum += 2 * std::norm(q[std::size_t(k)]);
  m.q6 = std::sqrt(4 * std::numbers::pi / 13 * sum) / double(m.bonds);
  if constexpr (std::is_same_v<Shape, ConvexPolyhedron<double>>) m.face_to_face = double(faces) / double(m.bonds);
  return m;
}

}  // namespace phipack
