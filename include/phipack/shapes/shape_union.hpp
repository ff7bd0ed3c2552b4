// A composed object: the union of a few convex parts, each with its own placement in the union's
// frame (Scheithauer 2023, Appendix A.4). The parts' types are a compile-time list, so a union of
// cylinders pulls in no polyhedron code.
//
// A union is not convex, so it deliberately does not model ConvexShape: phi-functions take the
// minimum over pairs of parts instead (phi/union.hpp). What it offers:
//   volume()       sum of the parts' volumes — WARNING: exact only if the parts' interiors are
//                  disjoint, which the constructor cannot check;
//   mean_width()   mean width of the union's convex hull (equal to the union's average Feret
//                  diameter, since calipers only touch the hull), integrated numerically over
//                  directions to a relative accuracy of about 1e-6;
//   bounding_radius() of a ball about the union's origin that holds every part;
//   hull_support(n)  support point of the convex hull.
#pragma once

#include "phipack/shapes/convex_shape.hpp"

#include <numbers>
#include <tuple>

namespace phipack {

template <ConvexShape Shape>
struct Part {
  Shape shape;
  Placement<scalar_of<Shape>> placement;
};

template <ConvexShape First, ConvexShape... Rest>
class Union {
 public:
  using scalar_type = scalar_of<First>;
  static_assert((std::is_same_v<scalar_type, scalar_of<Rest>> && ...),
                "all parts of a union need the same scalar type");
  static constexpr std::size_t size = 1 + sizeof...(Rest);

  explicit Union(Part<First> first, Part<Rest>... rest) : parts_(std::move(first), std::move(rest)...) {
    for_each_part([](const auto& part) {
      detail::require_finite(part.placement.translation, "union part translation");
      detail::require_finite(part.placement.rotation, "union part rotation");
    });
    volume_ = scalar_type(0);
    bounding_radius_ = scalar_type(0);
    for_each_part([&](const auto& part) {
      volume_ += part.shape.volume();
      bounding_radius_ =
          std::max<scalar_type>(bounding_radius_, part.placement.translation.norm() + part.shape.bounding_radius());
    });
    mean_width_ = integrate_mean_width();
  }

  [[nodiscard]] const auto& parts() const { return parts_; }
  template <std::size_t I>
  [[nodiscard]] const auto& part() const {
    return std::get<I>(parts_);
  }

  /// Calls f(part) for each part, in order.
  template <class F>
  void for_each_part(F&& f) const {
    std::apply([&](const auto&... part) { (f(part), ...); }, parts_);
  }

  [[nodiscard]] Vec3<scalar_type> hull_support(const Vec3<scalar_type>& n) const {
    Vec3<scalar_type> best = Vec3<scalar_type>::Zero();
    bool first = true;
    scalar_type best_value(0);
    for_each_part([&](const auto& part) {
      const Vec3<scalar_type> p = support_point(part.shape, part.placement, n);
      const scalar_type value = n.dot(p);
      if (first || value > best_value) {
        best = p;
        best_value = value;
        first = false;
      }
    });
    return best;
  }

  [[nodiscard]] scalar_type volume() const { return volume_; }
  [[nodiscard]] scalar_type mean_width() const { return mean_width_; }
  [[nodiscard]] scalar_type bounding_radius() const { return bounding_radius_; }

 private:
  // b = (1/2π) ∫_{S²} h(u) dA on a Fibonacci sphere; h is Lipschitz, so the error falls fast enough
  // with the number of directions for a figure that is only ever used to scale and report.
  scalar_type integrate_mean_width() const {
    using U = detail::underlying_t<scalar_type>;
    constexpr int count = 20000;
    const U golden = std::numbers::pi_v<U> * (U(3) - std::sqrt(U(5)));
    scalar_type sum(0);
    for (int i = 0; i < count; ++i) {
      const U z = U(1) - (U(2) * U(i) + U(1)) / U(count);
      const U r = std::sqrt(U(1) - z * z);
      const Vec3<scalar_type> u(scalar_type(r * std::cos(golden * U(i))), scalar_type(r * std::sin(golden * U(i))),
                                scalar_type(z));
      sum += u.dot(hull_support(u));
    }
    return scalar_type(2) * sum / scalar_type(count);  // (1/2π)·(4π/count)·Σh
  }

  std::tuple<Part<First>, Part<Rest>...> parts_;
  scalar_type volume_;
  scalar_type mean_width_;
  scalar_type bounding_radius_;
};

template <class T>
struct is_union : std::false_type {};
template <class... P>
struct is_union<Union<P...>> : std::true_type {};
template <class T>
concept ComposedShape = is_union<std::remove_cvref_t<T>>::value;

}  // namespace phipack
