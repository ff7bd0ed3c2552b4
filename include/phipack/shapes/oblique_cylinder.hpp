// Oblique circular cylinder: two congruent discs of radius r in the parallel planes z = ±H/2,
// their centres at ∓(s_x, s_y, 0)/2 ± (0, 0, H/2). The axis joins the two centres and is oblique
// to the bases; the solid is the convex hull of the two discs (a disc swept along the axis).
//
// These are the inclined components of Scheithauer 2023 printed with their bases parallel to the build
// platform. Its cross-section perpendicular to the axis is an ellipse, not a circle: it is not a
// tilted right cylinder (use Cylinder with a rotated Placement for that).
#pragma once

#include "phipack/shapes/pieces.hpp"

#include <numbers>

namespace phipack {

template <class S = double>
class ObliqueCylinder {
 public:
  using scalar_type = S;

  /// Radius r of the bases, height H between the base planes, horizontal offset (shear) of the
  /// top centre from the bottom centre.
  ObliqueCylinder(S radius, S height, Vec2<S> shear) : radius_(radius), height_(height), shear_(shear) {
    detail::require_positive(radius_, "oblique cylinder radius");
    detail::require_positive(height_, "oblique cylinder height");
    detail::require_finite(shear_, "oblique cylinder shear");
  }

  /// The axis, of length axis_length, inclined by `inclination` (radians, in [0, π/2)) from the
  /// z axis towards +x.
  static ObliqueCylinder inclined(S radius, S axis_length, S inclination) {
    using std::cos;
    using std::sin;
    detail::require_positive(axis_length, "oblique cylinder axis length");
    detail::require_finite(inclination, "oblique cylinder inclination");
    if (!(inclination >= S(0) && inclination < S(std::numbers::pi_v<detail::underlying_t<S>> / 2))) {
      throw invalid_input("phipack: oblique cylinder inclination must lie in [0, pi/2)");
    }
    return ObliqueCylinder(radius, axis_length * cos(inclination), Vec2<S>(axis_length * sin(inclination), S(0)));
  }

  [[nodiscard]] S radius() const { return radius_; }
  [[nodiscard]] S height() const { return height_; }
  [[nodiscard]] const Vec2<S>& shear() const { return shear_; }
  /// Centre of the top base; the bottom one is its negative.
  [[nodiscard]] Vec3<S> top_center() const { return {shear_[0] / S(2), shear_[1] / S(2), height_ / S(2)}; }
  [[nodiscard]] S axis_length() const { return top_center().norm() * S(2); }

  [[nodiscard]] Vec3<S> support(const Vec3<S>& n) const {
    using std::sqrt;
    const Vec3<S> c = top_center();
    const Vec3<S> base = n.dot(c) >= S(0) ? c : Vec3<S>(-c);
    const S rho = sqrt(n[0] * n[0] + n[1] * n[1]);
    if (!(rho > S(0))) {
      return base;
    }
    return base + Vec3<S>(radius_ * n[0] / rho, radius_ * n[1] / rho, S(0));
  }
  [[nodiscard]] S support_value(const Vec3<S>& n) const {
    using std::abs;
    using std::sqrt;
    return abs(n.dot(top_center())) + radius_ * sqrt(n[0] * n[0] + n[1] * n[1]);
  }
  /// Cavalieri: every horizontal section is a disc of radius r.
  [[nodiscard]] S volume() const { return pi() * radius_ * radius_ * height_; }
  /// Disc (πr/2) plus the axis segment (|axis|/2), by Minkowski additivity of the mean width.
  [[nodiscard]] S mean_width() const { return (axis_length() + pi() * radius_) / S(2); }
  [[nodiscard]] S bounding_radius() const {
    using std::sqrt;
    const S half_shear = shear_.norm() / S(2);
    return sqrt(height_ * height_ / S(4) + (half_shear + radius_) * (half_shear + radius_));
  }

  template <class F>
  void for_each_piece(F&& f) const {
    const Vec3<S> ez(S(0), S(0), S(1));
    f(DiscPiece<S>{Vec3<S>(-top_center()), ez, radius_});
    f(DiscPiece<S>{top_center(), ez, radius_});
  }
  [[nodiscard]] static constexpr std::size_t piece_count() { return 2; }

 private:
  static S pi() { return S(std::numbers::pi_v<detail::underlying_t<S>>); }
  S radius_;
  S height_;
  Vec2<S> shear_;
};

}  // namespace phipack
