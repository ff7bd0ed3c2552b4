// Placement of a shape: p_world = translation + rotation · p_local (Duriagina 2023's K(u) = v + M(θ)·K).
//
// Placement holds the evaluated rotation matrix and is what value-only phi-functions take.
// Pose holds the six variables u = (v, θ) of an NLP; DifferentiablePlacement adds ∂M/∂θk, so that
// gradients with respect to θ are exact and the trigonometry is paid once per object, not once
// per pair.
#pragma once

#include "phipack/core/rotation.hpp"

namespace phipack {

namespace detail {
/// Rotation matrices are accepted when orthonormal within max(√ε, 1e-6) (1e-6 in double, room
/// for a rotation built in float; 3.5e-4 in float) with determinant +1. A scaled, sheared or
/// reflecting matrix would silently measure another shape.
template <class S>
void require_rotation(const Mat3<S>& r, const char* what) {
  require_finite(r, what);
  using std::abs;
  using std::sqrt;
  const auto tolerance = std::max<detail::underlying_t<S>>(sqrt(epsilon<S>()), 1e-6);
  // RᵀR's entries are the columns' dot products: six of them, and det = c0 · (c1 × c2).
  const Vec3<S> c0 = r.col(0), c1 = r.col(1), c2 = r.col(2);
  const bool orthonormal = abs(c0.squaredNorm() - S(1)) <= tolerance && abs(c1.squaredNorm() - S(1)) <= tolerance &&
                           abs(c2.squaredNorm() - S(1)) <= tolerance && abs(c0.dot(c1)) <= tolerance &&
                           abs(c0.dot(c2)) <= tolerance && abs(c1.dot(c2)) <= tolerance;
  if (!orthonormal) throw invalid_input(std::string("phipack: ") + what + " is not a rotation (RᵀR ≠ I)");
  if (!(c0.dot(c1.cross(c2)) > S(0)))
    throw invalid_input(std::string("phipack: ") + what + " is a reflection (determinant −1), not a rotation");
}
}  // namespace detail

template <class S>
struct Placement {
  Vec3<S> translation = Vec3<S>::Zero();
  Mat3<S> rotation = Mat3<S>::Identity();

  [[nodiscard]] Vec3<S> to_world(const Vec3<S>& local) const { return translation + rotation * local; }
  [[nodiscard]] Vec3<S> direction_to_local(const Vec3<S>& world_dir) const { return rotation.transpose() * world_dir; }
  /// The placement of a part given in this placement's frame (composition this ∘ inner).
  [[nodiscard]] Placement compose(const Placement& inner) const {
    return {to_world(inner.translation), Mat3<S>(rotation * inner.rotation)};
  }

  static Placement identity() { return {}; }
  static Placement translated(const Vec3<S>& t) { return {t, Mat3<S>::Identity()}; }
};

/// Throws invalid_input unless the placement is finite and its rotation proper (orthonormal
/// within max(√ε, 1e-6), determinant +1). The signed distance, proven_apart and the scene
/// certificate check their placements so; the phi-functions, which sit in an optimiser's inner
/// loop, take them as given and leave this call to the caller whose input is not trusted.
template <class S>
void check_placement(const Placement<S>& p, const char* what = "placement") {
  detail::require_finite(p.translation, what);
  detail::require_rotation(p.rotation, what);
}

/// The six placement variables of Duriagina 2023: translation v and z-x-z Euler angles θ.
template <class S>
struct Pose {
  Vec3<S> translation = Vec3<S>::Zero();
  Vec3<S> euler = Vec3<S>::Zero();
};

template <class S>
struct DifferentiablePlacement {
  Placement<S> placement;
  std::array<Mat3<S>, 3> d_rotation;  ///< ∂M/∂θ1, ∂M/∂θ2, ∂M/∂θ3
};

template <class S>
Placement<S> to_placement(const Pose<S>& pose) {
  detail::require_finite(pose.translation, "translation");
  detail::require_finite(pose.euler, "Euler angles");
  return {pose.translation, euler_zxz(pose.euler)};
}

template <class S>
DifferentiablePlacement<S> differentiable(const Pose<S>& pose) {
  return {to_placement(pose), euler_zxz_derivatives(pose.euler)};
}

/// Gradient of a scalar with respect to one object's six pose variables (v, θ).
template <class S>
using PoseGradient = Eigen::Matrix<S, 6, 1>;

}  // namespace phipack
