// Sphere (ball) of a given radius, centred at its local origin.
#pragma once

#include "phipack/shapes/pieces.hpp"

#include <numbers>

namespace phipack {

namespace detail {
/// A point at the local origin: a sphere's core.
template <class S>
struct PointCore {
  using scalar_type = S;
  [[nodiscard]] Vec3<S> support(const Vec3<S>&) const { return Vec3<S>::Zero(); }
  [[nodiscard]] S support_value(const Vec3<S>&) const { return S(0); }
  [[nodiscard]] S volume() const { return S(0); }
  [[nodiscard]] S mean_width() const { return S(0); }
  [[nodiscard]] S bounding_radius() const { return S(0); }
};
}  // namespace detail

template <class S = double>
class Sphere {
 public:
  using scalar_type = S;

  explicit Sphere(S radius) : radius_(radius) { detail::require_positive(radius_, "sphere radius"); }

  [[nodiscard]] S radius() const { return radius_; }

  [[nodiscard]] Vec3<S> support(const Vec3<S>& n) const { return BallPiece<S>{Vec3<S>::Zero(), radius_}.support(n); }
  [[nodiscard]] S support_value(const Vec3<S>& n) const { return radius_ * n.norm(); }
  [[nodiscard]] S volume() const {
    return S(4) / S(3) * std::numbers::pi_v<detail::underlying_t<S>> * radius_ * radius_ * radius_;
  }
  [[nodiscard]] S mean_width() const { return S(2) * radius_; }
  [[nodiscard]] S bounding_radius() const { return radius_; }

  template <class F>
  void for_each_piece(F&& f) const {
    f(BallPiece<S>{Vec3<S>::Zero(), radius_});
  }
  [[nodiscard]] static constexpr std::size_t piece_count() { return 1; }

  /// The sphere as its centre inflated by its radius (see InflatedShape).
  [[nodiscard]] S inflation() const { return radius_; }
  [[nodiscard]] detail::PointCore<S> core() const { return {}; }

 private:
  S radius_;
};

}  // namespace phipack
