// The ConvexShape concept: what a convex body must offer so that every phi-function, the
// containment test and the signed distance work with it.
//
// A convex shape is described by its support function, in its own local frame:
//   support(n)       a point p of the shape with n·p = max over the shape (n need not be unit;
//                    for n = 0 any point of the shape may be returned),
//   volume()         its volume,
//   mean_width()     its mean width = average Feret (caliper) diameter,
//   bounding_radius() the radius of a ball about the local origin that contains the shape.
// A user's own type that provides these (and `using scalar_type = S;`) works with every
// phi-function without further code; nothing has to be inherited.
//
// Optionally a shape may say how it is the convex hull of a few smooth "pieces" (points, discs,
// balls; see pieces.hpp). The split forms of the phi-functions use that to write one smooth
// inequality per piece, which is what NLP backends need.
//
// Optionally a shape may say that it is a core inflated by a ball, shape = core() ⊕ ball(inflation())
// (a sphere is a point so inflated; a capsule a segment; a rounded box a box). The signed distance
// then works on the cores and subtracts the radii exactly, instead of approximating a round
// surface by the facets of its support points.
#pragma once

#include "phipack/core/placement.hpp"

#include <concepts>

namespace phipack {

template <class T>
concept ConvexShape = requires(const T& shape, const Vec3<typename T::scalar_type>& n) {
  typename T::scalar_type;
  { shape.support(n) } -> std::convertible_to<Vec3<typename T::scalar_type>>;
  { shape.volume() } -> std::convertible_to<typename T::scalar_type>;
  { shape.mean_width() } -> std::convertible_to<typename T::scalar_type>;
  { shape.bounding_radius() } -> std::convertible_to<typename T::scalar_type>;
};

template <ConvexShape Shape>
using scalar_of = typename Shape::scalar_type;

/// A shape that is its core() inflated by a ball of radius inflation() ≥ 0.
template <class Shape>
concept InflatedShape = ConvexShape<Shape> && requires(const Shape& shape) {
  { shape.inflation() } -> std::convertible_to<typename Shape::scalar_type>;
  { shape.core() } -> ConvexShape;
};

/// h_K(n) = max_{p ∈ K} n·p in the shape's local frame. Uses the shape's own support_value()
/// when it has a cheaper one.
template <ConvexShape Shape>
scalar_of<Shape> support_value(const Shape& shape, const Vec3<scalar_of<Shape>>& n) {
  if constexpr (requires {
                  { shape.support_value(n) } -> std::convertible_to<scalar_of<Shape>>;
                }) {
    return shape.support_value(n);
  } else {
    return n.dot(shape.support(n));
  }
}

/// Support point of a placed shape in world coordinates, for a world direction n.
template <ConvexShape Shape>
Vec3<scalar_of<Shape>> support_point(const Shape& shape, const Placement<scalar_of<Shape>>& at,
                                     const Vec3<scalar_of<Shape>>& n) {
  return at.to_world(shape.support(at.direction_to_local(n)));
}

/// Support value of a placed shape for a world direction n: n·v + h_K(Mᵀ n).
template <ConvexShape Shape>
scalar_of<Shape> support_value(const Shape& shape, const Placement<scalar_of<Shape>>& at,
                               const Vec3<scalar_of<Shape>>& n) {
  return n.dot(at.translation) + support_value(shape, at.direction_to_local(n));
}

}  // namespace phipack
