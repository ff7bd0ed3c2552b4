// Smooth pieces of a convex shape: the shape is the convex hull of its pieces, and each piece has
// a support function that is smooth in the direction (except on a set of measure zero).
//
//   PointPiece  a point (vertex of a polyhedron),
//   DiscPiece   a flat disc with a unit normal (end cap of a cylinder),
//   BallPiece   a ball (a sphere).
//
// The split forms of the phi-functions write one inequality per piece instead of a minimum over
// a non-smooth support function, so NLP backends see only smooth constraints. A shape tells its
// pieces by a member `for_each_piece(f)`; a shape without one is its own single piece.
#pragma once

#include "phipack/shapes/convex_shape.hpp"

namespace phipack {

template <class S>
struct PointPiece {
  using scalar_type = S;
  Vec3<S> point;
  [[nodiscard]] Vec3<S> support(const Vec3<S>& /*n*/) const { return point; }
};

template <class S>
struct DiscPiece {
  using scalar_type = S;
  Vec3<S> center;
  Vec3<S> normal;  ///< unit
  S radius;
  /// Rim point furthest along n. When n is parallel to the normal every rim point is a support
  /// point; the centre's projection is returned then, so the value is still exact.
  [[nodiscard]] Vec3<S> support(const Vec3<S>& n) const {
    using std::sqrt;
    const Vec3<S> in_plane = n - n.dot(normal) * normal;
    const S len = in_plane.norm();
    if (!(len > S(0))) {
      return center;
    }
    return center + (radius / len) * in_plane;
  }
  [[nodiscard]] S support_value(const Vec3<S>& n) const {
    const Vec3<S> in_plane = n - n.dot(normal) * normal;
    return n.dot(center) + radius * in_plane.norm();
  }
};

template <class S>
struct BallPiece {
  using scalar_type = S;
  Vec3<S> center;
  S radius;
  [[nodiscard]] Vec3<S> support(const Vec3<S>& n) const {
    const S len = n.norm();
    if (!(len > S(0))) {
      return center;
    }
    return center + (radius / len) * n;
  }
  [[nodiscard]] S support_value(const Vec3<S>& n) const { return n.dot(center) + radius * n.norm(); }
};

template <class Shape>
concept HasPieces = requires(const Shape& shape) {
  shape.for_each_piece([](const auto&) {});
};

/// Calls f(piece) for every smooth piece of the shape (the shape itself if it declares none).
template <ConvexShape Shape, class F>
void for_each_piece(const Shape& shape, F&& f) {
  if constexpr (HasPieces<Shape>) {
    shape.for_each_piece(f);
  } else {
    f(shape);
  }
}

template <ConvexShape Shape>
std::size_t piece_count(const Shape& shape) {
  if constexpr (requires {
                  { shape.piece_count() } -> std::convertible_to<std::size_t>;
                }) {
    return shape.piece_count();
  } else {
    std::size_t n = 0;
    for_each_piece(shape, [&](const auto&) { ++n; });
    return n;
  }
}

}  // namespace phipack
