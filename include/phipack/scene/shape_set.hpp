// "Model only what a scene requires": a scene names the shape types it holds as a compile-time
// list, ShapeSet<Sphere<>, Cylinder<>>, which is a std::variant of just those types. Calls on two
// members dispatch with std::visit to the overloads for the pair of concrete types — a closed
// jump table, no virtual functions, and no code for shape types the scene does not hold (a
// cylinder-only scene instantiates no polyhedron code at all).
#pragma once

#include "phipack/distance/separation.hpp"
#include "phipack/phi/phi.hpp"

#include <variant>

namespace phipack {

template <PackableObject... Shapes>
using ShapeSet = std::variant<Shapes...>;

namespace detail {
template <class T>
struct is_shape_set : std::false_type {};
template <class... Shapes>
struct is_shape_set<std::variant<Shapes...>> : std::true_type {};
}  // namespace detail

template <class T>
concept AnyShapeSet = detail::is_shape_set<std::remove_cvref_t<T>>::value;

/// Signed distance of two members of a scene's shape set (convex members only).
template <AnyShapeSet Set, class S>
SignedDistance<S> signed_distance(const Set& a, const Placement<S>& pa, const Set& b, const Placement<S>& pb,
                                  const SignedDistanceOptions<S>& options = {}) {
  return std::visit(
      [&](const auto& x, const auto& y) -> SignedDistance<S> {
        static_assert(ConvexShape<std::decay_t<decltype(x)>> && ConvexShape<std::decay_t<decltype(y)>>,
                      "signed_distance needs convex shapes; use phi() for unions");
        return signed_distance(x, pa, y, pb, options);
      },
      a, b);
}

/// Phi-function (closed form where one exists, else the signed distance; unions by parts).
template <AnyShapeSet Set, class S>
S phi(const Set& a, const Placement<S>& pa, const Set& b, const Placement<S>& pb, const S& rho = S(0)) {
  return std::visit([&](const auto& x, const auto& y) -> S { return phi(x, pa, y, pb, rho); }, a, b);
}

/// Quasi-phi value with a single plane (convex members only).
template <AnyShapeSet Set, class S>
S quasi_phi(const Set& a, const Placement<S>& pa, const Set& b, const Placement<S>& pb, const Plane<S>& plane,
            const S& rho = S(0)) {
  return std::visit(
      [&](const auto& x, const auto& y) -> S {
        static_assert(ConvexShape<std::decay_t<decltype(x)>> && ConvexShape<std::decay_t<decltype(y)>>,
                      "a single separating plane needs convex shapes; unions take one plane per part pair");
        return quasi_phi(x, pa, y, pb, plane, rho);
      },
      a, b);
}

/// Containment of a member in the cuboid of the given size.
template <AnyShapeSet Set, class S>
S containment_phi(const Set& shape, const Placement<S>& at, const Vec3<S>& size, const S& rho = S(0)) {
  return std::visit([&](const auto& x) -> S { return containment_phi(x, at, size, rho); }, shape);
}

/// Bounding radius of a member (for neighbour lists: only pairs that can touch are evaluated).
template <AnyShapeSet Set>
auto bounding_radius(const Set& shape) {
  return std::visit([](const auto& x) { return x.bounding_radius(); }, shape);
}

/// Volume of a member (a union's is the sum of its parts').
template <AnyShapeSet Set>
auto volume(const Set& shape) {
  return std::visit([](const auto& x) { return x.volume(); }, shape);
}

/// Mean width (mean Feret diameter) of a member.
template <AnyShapeSet Set>
auto mean_width(const Set& shape) {
  return std::visit([](const auto& x) { return x.mean_width(); }, shape);
}

/// A support point of a member in its local frame for the direction n (a union's: of its hull).
template <AnyShapeSet Set, class S>
Vec3<S> support(const Set& shape, const Vec3<S>& n) {
  return std::visit(
      [&](const auto& x) -> Vec3<S> {
        if constexpr (ConvexShape<std::decay_t<decltype(x)>>)
          return x.support(n);
        else
          return x.hull_support(n);
      },
      shape);
}

namespace detail {
/// proven_apart of two objects, convex or unions: a union is apart from another object when each
/// of its parts is. The pair's one cached axis is tried first for every pair of parts.
template <class A, class B, class S>
bool proven_apart_by_parts(const A& a, const Placement<S>& pa, const B& b, const Placement<S>& pb, S margin,
                           Vec3<S>& axis, int max_iterations) {
  if constexpr (ConvexShape<A> && ConvexShape<B>) {
    return proven_apart(a, pa, b, pb, margin, axis, max_iterations);
  } else if constexpr (!ConvexShape<A>) {
    bool apart = true;
    a.for_each_part([&](const auto& part) {
      apart =
          apart && proven_apart_by_parts(part.shape, pa.compose(part.placement), b, pb, margin, axis, max_iterations);
    });
    return apart;
  } else {
    bool apart = true;
    b.for_each_part([&](const auto& part) {
      apart =
          apart && proven_apart_by_parts(a, pa, part.shape, pb.compose(part.placement), margin, axis, max_iterations);
    });
    return apart;
  }
}
}  // namespace detail

/// Whether two members are proven apart by more than `margin` (proven_apart; a union member by its
/// parts). `axis` is the pair's cached direction, as for two convex shapes.
template <AnyShapeSet Set, class S>
bool proven_apart(const Set& a, const Placement<S>& pa, const Set& b, const Placement<S>& pb, S margin, Vec3<S>& axis,
                  int max_iterations = 64) {
  return std::visit(
      [&](const auto& x, const auto& y) {
        return detail::proven_apart_by_parts(x, pa, y, pb, margin, axis, max_iterations);
      },
      a, b);
}

}  // namespace phipack
