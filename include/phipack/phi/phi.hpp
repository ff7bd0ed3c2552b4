// Phi-functions proper (no auxiliary variables): Φ > 0 apart, = 0 touching, < 0 overlapping,
// adjusted by a minimum distance ρ (Φ_ρ ≥ 0 ⇔ dist ≥ ρ).
//
// Dispatch by overload, most specific first:
//   sphere–sphere   closed form |c_A − c_B| − r_A − r_B − ρ, with its gradient;
//   any convex pair the signed distance minus ρ (a normalised phi-function: its value is the
//                   Euclidean distance, or minus the penetration depth);
//   unions          the minimum over pairs of parts.
// Containment in the cuboid (containment.hpp) is already exact for every convex shape.
//
// Input: non-finite values throw invalid_input. Rotations are taken as given (they must be proper:
// check_placement() checks one).
#pragma once

#include "phipack/distance/signed_distance.hpp"
#include "phipack/phi/separating_plane.hpp"
#include "phipack/phi/union.hpp"
#include "phipack/shapes/sphere.hpp"

namespace phipack {

template <class S>
S phi(const Sphere<S>& a, const Placement<S>& pa, const Sphere<S>& b, const Placement<S>& pb, const S& rho = S(0)) {
  const S value = (pb.translation - pa.translation).norm() - a.radius() - b.radius() - rho;
  if (!detail::all_finite(value)) throw invalid_input("phipack: phi of spheres at a non-finite placement or rho");
  return value;
}

template <class S>
struct CentreGradient {
  S value;
  Vec3<S> d_a;  ///< ∂/∂ centre of A
  Vec3<S> d_b;  ///< ∂/∂ centre of B
};

/// Sphere–sphere phi with its gradient in the two centres (rotations do not matter). At
/// coincident centres the gradient is set to zero (any unit vector is a subgradient).
template <class S>
CentreGradient<S> phi_gradient(const Sphere<S>& a, const Vec3<S>& ca, const Sphere<S>& b, const Vec3<S>& cb,
                               const S& rho = S(0)) {
  const Vec3<S> d = cb - ca;
  const S len = d.norm();
  const Vec3<S> u = len > S(0) ? Vec3<S>(d / len) : Vec3<S>::Zero();
  return {len - a.radius() - b.radius() - rho, Vec3<S>(-u), u};
}

template <ConvexShape A, ConvexShape B>
scalar_of<A> phi(const A& a, const Placement<scalar_of<A>>& pa, const B& b, const Placement<scalar_of<A>>& pb,
                 const scalar_of<A>& rho = scalar_of<A>(0)) {
  return signed_distance(a, pa, b, pb).value - rho;
}

template <class A, class B>
requires InvolvesUnion<A, B>
typename A::scalar_type phi(const A& a, const Placement<typename A::scalar_type>& pa, const B& b,
                            const Placement<typename A::scalar_type>& pb,
                            const typename A::scalar_type& rho = typename A::scalar_type(0)) {
  using S = typename A::scalar_type;
  S result = std::numeric_limits<detail::underlying_t<S>>::max();
  detail::for_each_convex_part(a, [&](const auto& sa, const Placement<S>& la) {
    detail::for_each_convex_part(b, [&](const auto& sb, const Placement<S>& lb) {
      result = std::min<S>(result, phi(sa, pa.compose(la), sb, pb.compose(lb), rho));
    });
  });
  return result;
}

/// The separating plane of a signed-distance result in quasi-phi convention (A on ψ ≥ 0), with
/// μ midway between the bodies: quasi_phi with it equals the signed distance / 2.
template <ConvexShape A, ConvexShape B>
SeparatingPlane<scalar_of<A>> separating_plane(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                                               const Placement<scalar_of<A>>& pb,
                                               const SignedDistance<scalar_of<A>>& d) {
  using S = scalar_of<A>;
  const Vec3<S> n = -d.normal;  // from B towards A
  const S mu = (support_value(a, pa, Vec3<S>(-n)) - support_value(b, pb, n)) / S(2);
  return SeparatingPlane<S>::from_normal(n, mu);
}

}  // namespace phipack
