// Right circular cylinder: radius r, length L, axis along the local z axis, centred at the local
// origin (end caps in the planes z = ±L/2).
#pragma once

#include "phipack/shapes/pieces.hpp"

#include <numbers>

namespace phipack {

template <class S = double>
class Cylinder {
 public:
  using scalar_type = S;

  Cylinder(S radius, S length) : radius_(radius), length_(length) {
    detail::require_positive(radius_, "cylinder radius");
    detail::require_positive(length_, "cylinder length");
  }

  [[nodiscard]] S radius() const { return radius_; }
  [[nodiscard]] S length() const { return length_; }

  [[nodiscard]] Vec3<S> support(const Vec3<S>& n) const {
    using std::sqrt;
    const S rho = sqrt(n[0] * n[0] + n[1] * n[1]);
    const S z = n[2] >= S(0) ? length_ / S(2) : -length_ / S(2);
    if (!(rho > S(0))) {
      return {S(0), S(0), z};
    }
    return {radius_ * n[0] / rho, radius_ * n[1] / rho, z};
  }
  [[nodiscard]] S support_value(const Vec3<S>& n) const {
    using std::abs;
    using std::sqrt;
    return radius_ * sqrt(n[0] * n[0] + n[1] * n[1]) + abs(n[2]) * length_ / S(2);
  }
  [[nodiscard]] S volume() const { return pi() * radius_ * radius_ * length_; }
  /// Mean width is Minkowski-additive: a cylinder is a disc (πr/2) plus a segment (L/2).
  [[nodiscard]] S mean_width() const { return (length_ + pi() * radius_) / S(2); }
  [[nodiscard]] S bounding_radius() const {
    using std::sqrt;
    return sqrt(radius_ * radius_ + length_ * length_ / S(4));
  }

  /// The two end caps.
  template <class F>
  void for_each_piece(F&& f) const {
    const Vec3<S> ez(S(0), S(0), S(1));
    f(DiscPiece<S>{Vec3<S>(S(0), S(0), -length_ / S(2)), ez, radius_});
    f(DiscPiece<S>{Vec3<S>(S(0), S(0), length_ / S(2)), ez, radius_});
  }
  [[nodiscard]] static constexpr std::size_t piece_count() { return 2; }

 private:
  static S pi() { return S(std::numbers::pi_v<detail::underlying_t<S>>); }
  S radius_;
  S length_;
};

}  // namespace phipack
