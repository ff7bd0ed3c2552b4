// Rotations: Duriagina 2023's z-x-z Euler matrix M(θ), its partial derivatives, conversions to and
// from rotation matrices and quaternions, and the two-angle unit normal of a separating plane.
//
// M(θ) = Rz(θ1) · Rx(θ2) · Rz(θ3), written out entry by entry exactly as printed in Duriagina 2023.
//
// WARNING (gimbal lock at θ2 = 0 and θ2 = π): there M depends only on θ1 + θ3 (resp. θ1 − θ3),
// so ∂M/∂θ1 = ±∂M/∂θ3, the Jacobian of the parametrisation loses rank, and θ1, θ3 cannot be
// recovered separately. euler_zxz_from_matrix() then returns θ3 = 0 and puts the whole turn into
// θ1. Values and gradients stay exact and finite there; only a gradient-based optimiser can
// stall, because no combination of dθ moves the body about the x axis of the rotated frame at
// first order beyond what dθ2 does. Rotate the reference orientation of the shape if an
// optimisation is to start near θ2 = 0.
#pragma once

#include "phipack/core/types.hpp"

#include <array>

namespace phipack {

/// M(θ) = Rz(θ1) Rx(θ2) Rz(θ3), Duriagina 2023's rotation matrix.
template <class S>
Mat3<S> euler_zxz(const S& t1, const S& t2, const S& t3) {
  using std::cos;
  using std::sin;
  const S c1 = cos(t1), s1 = sin(t1), c2 = cos(t2), s2 = sin(t2), c3 = cos(t3), s3 = sin(t3);
  Mat3<S> m;
  m << c1 * c3 - s1 * c2 * s3, -c1 * s3 - s1 * c2 * c3, s1 * s2,  //
      s1 * c3 + c1 * c2 * s3, -s1 * s3 + c1 * c2 * c3, -c1 * s2,  //
      s2 * s3, s2 * c3, c2;
  return m;
}

template <class S>
Mat3<S> euler_zxz(const Vec3<S>& theta) {
  return euler_zxz(theta[0], theta[1], theta[2]);
}

/// ∂M/∂θ1, ∂M/∂θ2, ∂M/∂θ3.
template <class S>
std::array<Mat3<S>, 3> euler_zxz_derivatives(const Vec3<S>& theta) {
  using std::cos;
  using std::sin;
  const auto rz = [](const S& t) {
    Mat3<S> r;
    r << cos(t), -sin(t), S(0), sin(t), cos(t), S(0), S(0), S(0), S(1);
    return r;
  };
  const auto rx = [](const S& t) {
    Mat3<S> r;
    r << S(1), S(0), S(0), S(0), cos(t), -sin(t), S(0), sin(t), cos(t);
    return r;
  };
  const auto drz = [](const S& t) {
    Mat3<S> r;
    r << -sin(t), -cos(t), S(0), cos(t), -sin(t), S(0), S(0), S(0), S(0);
    return r;
  };
  const auto drx = [](const S& t) {
    Mat3<S> r;
    r << S(0), S(0), S(0), S(0), -sin(t), -cos(t), S(0), cos(t), -sin(t);
    return r;
  };
  const Mat3<S> a = rz(theta[0]), b = rx(theta[1]), c = rz(theta[2]);
  return {Mat3<S>(drz(theta[0]) * b * c), Mat3<S>(a * drx(theta[1]) * c), Mat3<S>(a * b * drz(theta[2]))};
}

/// Euler angles (θ1, θ2, θ3) with θ2 ∈ [0, π] such that euler_zxz(θ) == r (r orthonormal).
/// At the gimbal-lock points θ3 is set to 0 (see the warning above).
template <class S>
Vec3<S> euler_zxz_from_matrix(const Mat3<S>& r) {
  using std::atan2;
  using std::sqrt;
  const S s2 = sqrt(r(0, 2) * r(0, 2) + r(1, 2) * r(1, 2));
  const S t2 = atan2(s2, r(2, 2));
  if (s2 > S(16) * S(epsilon<S>())) {
    return {atan2(r(0, 2), -r(1, 2)), t2, atan2(r(2, 0), r(2, 1))};
  }
  return {atan2(r(1, 0), r(0, 0)), t2, S(0)};
}

/// Rotation matrix of a quaternion (normalised first; a zero quaternion is an error).
template <class S>
Mat3<S> rotation_from_quaternion(const Eigen::Quaternion<S>& q) {
  detail::require_finite(q.coeffs(), "quaternion");
  if (!(q.norm() > S(0))) {
    throw invalid_input("phipack: quaternion has zero norm");
  }
  return q.normalized().toRotationMatrix();
}

/// Unit normal of Duriagina 2023's separating plane: (sin θ1 sin θ2, −cos θ1 sin θ2, cos θ2), i.e. the
/// third column of M(θ1, θ2, ·). Two angles give a unit vector with no normalisation constraint.
template <class S>
Vec3<S> plane_normal(const S& t1, const S& t2) {
  using std::cos;
  using std::sin;
  return {sin(t1) * sin(t2), -cos(t1) * sin(t2), cos(t2)};
}

/// ∂n/∂θ1 and ∂n/∂θ2 of plane_normal. At θ2 = 0 the first one vanishes (the pole of the
/// parametrisation).
template <class S>
std::array<Vec3<S>, 2> plane_normal_derivatives(const S& t1, const S& t2) {
  using std::cos;
  using std::sin;
  return {Vec3<S>(cos(t1) * sin(t2), sin(t1) * sin(t2), S(0)),
          Vec3<S>(sin(t1) * cos(t2), -cos(t1) * cos(t2), -sin(t2))};
}

/// Angles (θ1, θ2) of a non-zero direction, inverse of plane_normal (θ1 = 0 at the poles).
template <class S>
Vec2<S> plane_angles(const Vec3<S>& n) {
  using std::atan2;
  using std::sqrt;
  detail::require_finite(n, "plane normal");
  const S len = n.norm();
  if (!(len > S(0))) {
    throw invalid_input("phipack: plane normal has zero length");
  }
  const Vec3<S> u = n / len;
  const S s2 = sqrt(u[0] * u[0] + u[1] * u[1]);
  const S t2 = atan2(s2, u[2]);
  const S t1 = s2 > S(0) ? atan2(u[0], -u[1]) : S(0);
  return {t1, t2};
}

}  // namespace phipack
