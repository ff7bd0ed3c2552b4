// Containment of a placed convex shape in the cuboid Ω = [0, l] × [0, w] × [0, h] (Duriagina 2023,
// eq. 2), for a fixed container or with l, w, h as variables:
//   Φ = min over the six faces of the slack of the shape's extreme point towards that face − ρ.
// Φ ≥ 0 ⇔ the shape lies in Ω at distance ≥ ρ from every wall. For convex shapes this is an
// exact phi-function of the shape and the complement of Ω, in the same units as the shape.
//
// Forms as in quasi_phi.hpp: value; value and gradient (pose and container size); split form (one
// inequality per piece and face, 6 per vertex for polyhedra, which is eq. 2 term by term).
//
// Input: non-finite values throw invalid_input. Rotations are taken as given (they must be proper:
// check_placement() checks one).
#pragma once

#include "phipack/distance/detail/proven_bounds.hpp"
#include "phipack/shapes/cuboid.hpp"
#include "phipack/shapes/pieces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace phipack {

template <ConvexShape Shape>
scalar_of<Shape> containment_phi(const Shape& shape, const Placement<scalar_of<Shape>>& at,
                                 const Vec3<scalar_of<Shape>>& size,
                                 const scalar_of<Shape>& rho = scalar_of<Shape>(0)) {
  using S = scalar_of<Shape>;
  S result = std::numeric_limits<detail::underlying_t<S>>::max();
  S guard = S(0);  // std::min drops a NaN; the sum of every slack keeps it
  for (int i = 0; i < 3; ++i) {
    // h_K(±e_i) in the local frame is the support value along ± row i of the rotation.
    const Vec3<S> row = at.rotation.row(i).transpose();
    const S low = at.translation[i] - support_value(shape, Vec3<S>(-row));
    const S high = size[i] - at.translation[i] - support_value(shape, row);
    result = std::min<S>(result, std::min<S>(low, high));
    guard += low + high;
  }
  if (!detail::all_finite(S(guard - rho)))
    throw invalid_input("phipack: containment_phi of a non-finite placement, container size or rho");
  return result - rho;
}

template <ConvexShape Shape>
scalar_of<Shape> containment_phi(const Shape& shape, const Placement<scalar_of<Shape>>& at,
                                 const Cuboid<scalar_of<Shape>>& box,
                                 const scalar_of<Shape>& rho = scalar_of<Shape>(0)) {
  return containment_phi(shape, at, box.size(), rho);
}

/// Proven lower bounds on the slacks of a placed convex shape to the six faces of the cuboid
/// [0, size], in the order (x at 0, x at size[0], y at 0, …); negative: it may cross that face.
/// Each face's support value is taken over every vertex of a polytope (a climb is a local
/// search, and a proof may not rest on it) and lowered by its round-off: the dot products with a
/// row of the rotation, below 4 ε r for a shape of bounding radius r, and the two additions,
/// below 2 ε (|t| + size) each; 16 ε (r + |t| + size) covers them and the closed forms of round
/// shapes. So a slack ≥ 0 proves the shape on the inner side of that face, for the placement as
/// stored; the least of the six ≥ 0 proves it inside (what a certificate needs; containment_phi is
/// the value an optimiser needs).
template <ConvexShape Shape>
std::array<scalar_of<Shape>, 6> proven_face_slacks(const Shape& shape, const Placement<scalar_of<Shape>>& at,
                                                   const Vec3<scalar_of<Shape>>& size) {
  using S = scalar_of<Shape>;
  using std::abs;
  const S eps = S(epsilon<S>());
  const S r = S(shape.bounding_radius());
  std::array<S, 6> slack{};
  for (int axis = 0; axis < 3; ++axis) {
    // h(±e_axis) of the placed shape is ±t[axis] + h_K(± row `axis` of the rotation).
    const Vec3<S> row = at.rotation.row(axis).transpose();
    const S t = at.translation[axis];
    const S error = S(16) * eps * (r + abs(t) + abs(size[axis]));
    slack[std::size_t(2 * axis)] = t - detail::local_support_value(shape, Vec3<S>(-row)) - error;
    slack[std::size_t(2 * axis + 1)] = size[axis] - t - detail::local_support_value(shape, row) - error;
  }
  return slack;
}

template <class S>
struct ContainmentGradient {
  S value;
  PoseGradient<S> d_pose;  ///< ∂/∂(v, θ)
  Vec3<S> d_size;          ///< ∂/∂(l, w, h)
  int face;                ///< active face: 2·axis + (0 lower, 1 upper)
};

namespace detail {
template <class S, class LocalSupport>
ContainmentGradient<S> containment_face(const LocalSupport& local_support, const DifferentiablePlacement<S>& at,
                                        const Vec3<S>& size, int face, const S& rho) {
  const int axis = face / 2;
  const bool upper = face % 2 == 1;
  const S sg = upper ? S(1) : S(-1);  // direction of the wall's outward normal along the axis
  const Vec3<S> q = local_support(Vec3<S>(sg * at.placement.rotation.row(axis).transpose()));
  const S coordinate = at.placement.translation[axis] + at.placement.rotation.row(axis).dot(q);
  ContainmentGradient<S> g;
  g.face = face;
  g.value = (upper ? size[axis] - coordinate : coordinate) - rho;
  g.d_pose.setZero();
  g.d_pose[axis] = -sg;
  for (int k = 0; k < 3; ++k) g.d_pose[3 + k] = -sg * at.d_rotation[static_cast<std::size_t>(k)].row(axis).dot(q);
  g.d_size.setZero();
  if (upper) g.d_size[axis] = S(1);
  return g;
}
}  // namespace detail

template <ConvexShape Shape>
ContainmentGradient<scalar_of<Shape>> containment_phi_gradient(const Shape& shape,
                                                               const DifferentiablePlacement<scalar_of<Shape>>& at,
                                                               const Vec3<scalar_of<Shape>>& size,
                                                               const scalar_of<Shape>& rho = scalar_of<Shape>(0)) {
  using S = scalar_of<Shape>;
  const auto local = [&](const Vec3<S>& d) { return Vec3<S>(shape.support(d)); };
  ContainmentGradient<S> best = detail::containment_face<S>(local, at, size, 0, rho);
  for (int face = 1; face < 6; ++face) {
    auto g = detail::containment_face<S>(local, at, size, face, rho);
    if (g.value < best.value) best = g;
  }
  return best;
}

/// Every face of the container as a bit mask for containment_phi_split: bit 2·axis is the wall at
/// 0, bit 2·axis + 1 the wall at size[axis].
inline constexpr unsigned all_walls = 0x3fu;

/// Calls out(ContainmentGradient) for every piece and each face in `walls` (all six by default:
/// 6 · piece_count calls). Leaving out walls an object cannot reach keeps an NLP small.
template <ConvexShape Shape, class Out>
void containment_phi_split(const Shape& shape, const DifferentiablePlacement<scalar_of<Shape>>& at,
                           const Vec3<scalar_of<Shape>>& size, const scalar_of<Shape>& rho, Out&& out,
                           unsigned walls = all_walls) {
  using S = scalar_of<Shape>;
  for_each_piece(shape, [&](const auto& piece) {
    const auto local = [&](const Vec3<S>& d) { return Vec3<S>(piece.support(d)); };
    for (int face = 0; face < 6; ++face) {
      if (walls & (1u << face)) out(detail::containment_face<S>(local, at, size, face, rho));
    }
  });
}

}  // namespace phipack
