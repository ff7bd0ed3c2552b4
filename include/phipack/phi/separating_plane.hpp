// The separating plane of a quasi-phi-function: ψ(p) = n·p + μ with the unit normal
// n(θ1, θ2) = (sin θ1 sin θ2, −cos θ1 sin θ2, cos θ2) of Duriagina 2023.
//
// Sign convention (Duriagina 2023, eq. 1): the first shape A must lie where ψ ≥ 0, the second shape B
// where ψ ≤ 0, so n points from B towards A.
#pragma once

#include "phipack/core/rotation.hpp"

namespace phipack {

/// A plane by its unit normal and offset; the fast form for value-only evaluation.
template <class S>
struct Plane {
  Vec3<S> normal;
  S offset;
  [[nodiscard]] S operator()(const Vec3<S>& p) const { return normal.dot(p) + offset; }
};

/// The three NLP variables u_P = (θ1, θ2, μ) of a separating plane.
template <class S>
struct SeparatingPlane {
  S theta1{};
  S theta2{};
  S mu{};

  [[nodiscard]] Plane<S> plane() const { return {plane_normal(theta1, theta2), mu}; }

  /// The plane with (not necessarily unit) normal n and passing at offset μ for that unit normal.
  static SeparatingPlane from_normal(const Vec3<S>& n, S mu) {
    const Vec2<S> angles = plane_angles(n);
    return {angles[0], angles[1], mu};
  }
};

/// Gradient of a scalar with respect to (θ1, θ2, μ).
template <class S>
using PlaneGradient = Vec3<S>;

}  // namespace phipack
