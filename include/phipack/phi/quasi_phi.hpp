// Quasi-phi-function of two placed convex shapes with a separating plane (Duriagina 2023, eq. 1),
// through support functions:
//   Φ'(u_A, u_B, u_P) = min{ μ − h_A(−n), −μ − h_B(n) } − ρ/2.
// Φ' ≥ 0 for some plane ⇔ dist(A, B) ≥ ρ (ρ = 0: interiors do not overlap). Its maximum over the
// plane is half the signed distance minus ρ/2.
//
// Three forms:
//   quasi_phi(...)            the value, for a plane given by normal and offset (no trigonometry);
//   quasi_phi_gradient(...)   value and exact gradient in (v_A, θ_A), (v_B, θ_B) and (θ1, θ2, μ);
//   quasi_phi_split(...)      one smooth inequality per piece of A and of B (per vertex for
//                             polyhedra, per end cap for cylinders), each with its gradient: the
//                             non-smooth minimum above written as the constraints an NLP needs.
// The gradient is that of the active branch; at ties (where Φ' is not differentiable) it is one
// of the one-sided gradients.
//
// Input: non-finite values throw invalid_input. Rotations are taken as given (they must be proper:
// check_placement() checks one), and a plane's normal must be unit.
#pragma once

#include "phipack/phi/detail/half_space_term.hpp"
#include "phipack/shapes/pieces.hpp"

#include <algorithm>

namespace phipack {

template <ConvexShape A, ConvexShape B>
scalar_of<A> quasi_phi(const A& a, const Placement<scalar_of<A>>& pa, const B& b, const Placement<scalar_of<A>>& pb,
                       const Plane<scalar_of<A>>& plane, const scalar_of<A>& rho = scalar_of<A>(0)) {
  using S = scalar_of<A>;
  const S fa = plane.offset - support_value(a, pa, Vec3<S>(-plane.normal));
  const S fb = -plane.offset - support_value(b, pb, plane.normal);
  // std::min drops a NaN; the sum keeps it, at the cost of one addition and one test.
  if (!detail::all_finite(S(fa + fb - rho)))
    throw invalid_input("phipack: quasi_phi of a non-finite placement, plane or rho");
  return std::min<S>(fa, fb) - rho / S(2);
}

template <class S>
struct QuasiPhiGradient {
  S value;
  PoseGradient<S> d_a;       ///< ∂/∂(v_A, θ_A)
  PoseGradient<S> d_b;       ///< ∂/∂(v_B, θ_B)
  PlaneGradient<S> d_plane;  ///< ∂/∂(θ1, θ2, μ)
};

namespace detail {
/// Both sides of Φ' from the bodies' object-frame support maps; the active side's gradient.
template <class S, class SupportA, class SupportB>
QuasiPhiGradient<S> quasi_phi_gradient_from(const SupportA& sa, const DifferentiablePlacement<S>& pa,
                                            const SupportB& sb, const DifferentiablePlacement<S>& pb,
                                            const SeparatingPlane<S>& plane, const S& rho) {
  const Vec3<S> n = plane_normal(plane.theta1, plane.theta2);
  const auto dn = plane_normal_derivatives(plane.theta1, plane.theta2);
  const auto ta = half_space_term<S>(sa, pa, n, dn, plane.mu, +1, rho);
  const auto tb = half_space_term<S>(sb, pb, n, dn, plane.mu, -1, rho);
  if (ta.value <= tb.value) {
    return {ta.value, ta.d_pose, PoseGradient<S>::Zero(), ta.d_plane};
  }
  return {tb.value, PoseGradient<S>::Zero(), tb.d_pose, tb.d_plane};
}

/// Object-frame support map of a convex shape, optionally placed inside the object (a part).
template <ConvexShape Shape>
auto local_support_of(const Shape& shape) {
  using S = scalar_of<Shape>;
  return [&shape](const Vec3<S>& d) { return Vec3<S>(shape.support(d)); };
}
template <ConvexShape Shape>
auto local_support_of(const Shape& shape, const Placement<scalar_of<Shape>>& inner) {
  using S = scalar_of<Shape>;
  return [&shape, &inner](const Vec3<S>& d) {
    return inner.to_world(Vec3<S>(shape.support(inner.direction_to_local(d))));
  };
}
}  // namespace detail

template <ConvexShape A, ConvexShape B>
QuasiPhiGradient<scalar_of<A>> quasi_phi_gradient(const A& a, const DifferentiablePlacement<scalar_of<A>>& pa,
                                                  const B& b, const DifferentiablePlacement<scalar_of<A>>& pb,
                                                  const SeparatingPlane<scalar_of<A>>& plane,
                                                  const scalar_of<A>& rho = scalar_of<A>(0)) {
  return detail::quasi_phi_gradient_from(detail::local_support_of(a), pa, detail::local_support_of(b), pb, plane, rho);
}

/// One inequality of the split form: which body it belongs to (0 = A, 1 = B), its value (≥ 0
/// wanted) and its gradient with respect to that body's pose and the plane.
template <class S>
struct SplitTerm {
  int body;
  S value;
  PoseGradient<S> d_pose;
  PlaneGradient<S> d_plane;
};

/// Calls out(SplitTerm) once per piece of A, then once per piece of B. The minimum of the values
/// is quasi_phi(); the count is piece_count(a) + piece_count(b) and does not depend on the pose.
template <ConvexShape A, ConvexShape B, class Out>
void quasi_phi_split(const A& a, const DifferentiablePlacement<scalar_of<A>>& pa, const B& b,
                     const DifferentiablePlacement<scalar_of<A>>& pb, const SeparatingPlane<scalar_of<A>>& plane,
                     const scalar_of<A>& rho, Out&& out) {
  using S = scalar_of<A>;
  const Vec3<S> n = plane_normal(plane.theta1, plane.theta2);
  const auto dn = plane_normal_derivatives(plane.theta1, plane.theta2);
  const auto emit = [&](int body, const auto& piece, const DifferentiablePlacement<S>& at, int sigma) {
    const auto t = detail::half_space_term<S>([&](const Vec3<S>& d) { return Vec3<S>(piece.support(d)); }, at, n, dn,
                                              plane.mu, sigma, rho);
    out(SplitTerm<S>{body, t.value, t.d_pose, t.d_plane});
  };
  for_each_piece(a, [&](const auto& piece) { emit(0, piece, pa, +1); });
  for_each_piece(b, [&](const auto& piece) { emit(1, piece, pb, -1); });
}

/// The plane that maximises Φ' for a given unit normal n (pointing from B to A): μ halfway between
/// the two bodies' support values, so both branches are equal.
template <ConvexShape A, ConvexShape B>
scalar_of<A> best_plane_offset(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                               const Placement<scalar_of<A>>& pb, const Vec3<scalar_of<A>>& n) {
  using S = scalar_of<A>;
  return (support_value(a, pa, Vec3<S>(-n)) - support_value(b, pb, n)) / S(2);
}

}  // namespace phipack
