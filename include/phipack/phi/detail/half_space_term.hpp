// One side of a quasi-phi-function, σ·(n·p + μ) − ρ/2 at the support point p of a placed convex
// body, with its exact gradient. Written once for every shape and every piece: by the envelope
// theorem the derivative of a support function in its direction is the support point, so the
// gradient needs nothing but that point.
#pragma once

#include "phipack/phi/separating_plane.hpp"
#include "phipack/shapes/convex_shape.hpp"

namespace phipack::detail {

template <class S>
struct TermGradient {
  S value;
  PoseGradient<S> d_pose;
  PlaneGradient<S> d_plane;
};

/// σ = +1: min over the body of ψ (body on the positive side); σ = −1: min of −ψ.
/// `local_support(d)` returns the support point, in the object's frame, for an object-frame
/// direction d.
template <class S, class LocalSupport>
TermGradient<S> half_space_term(const LocalSupport& local_support, const DifferentiablePlacement<S>& at,
                                const Vec3<S>& n, const std::array<Vec3<S>, 2>& dn, const S& mu, int sigma,
                                const S& rho) {
  const S sg = S(sigma);
  const Vec3<S> q = local_support(at.placement.direction_to_local(Vec3<S>(-sg * n)));
  const Vec3<S> p = at.placement.to_world(q);
  TermGradient<S> g;
  g.value = sg * (n.dot(p) + mu) - rho / S(2);
  g.d_pose.template head<3>() = sg * n;
  for (int k = 0; k < 3; ++k) g.d_pose[3 + k] = sg * n.dot(at.d_rotation[static_cast<std::size_t>(k)] * q);
  g.d_plane = Vec3<S>(sg * dn[0].dot(p), sg * dn[1].dot(p), sg);
  return g;
}

}  // namespace phipack::detail
