// The Minkowski difference D = A − B that GJK and EPA walk, as a support function in A's centred
// frame, and the record of the best separating direction seen, which the certificate starts from.
// A shape that is a core inflated by a ball (a sphere is a point so inflated) is walked as its
// core: the ball's radius is subtracted at the end, exactly, instead of being approximated by the
// facets that a round surface costs GJK and EPA.
#pragma once

#include "phipack/shapes/convex_shape.hpp"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace phipack::detail {

/// One support point of D with the points of A and B it came from.
template <class S>
struct SupportPair {
  Vec3<S> w;  ///< a − b
  Vec3<S> a;  ///< on A, A-centred frame
  Vec3<S> b;  ///< on B, A-centred frame
};

template <class Shape, class S>
concept ClimbableSupport = requires(const Shape& shape, const Vec3<S>& n, std::size_t i) {
  { shape.support_index(n, i) } -> std::convertible_to<std::size_t>;
  { shape.start_index(n) } -> std::convertible_to<std::size_t>;
  { shape.vertex(i) } -> std::convertible_to<Vec3<S>>;
};

/// Local support point of one shape; shapes that can climb their vertex graph start from the
/// previous answer (successive GJK/EPA directions are close).
template <class Shape, class S>
struct LocalSupport {
  const Shape& shape;
  mutable std::size_t hint = 0;
  mutable Vec3<S> last = Vec3<S>::Zero();
  Vec3<S> operator()(const Vec3<S>& d) const {
    if constexpr (ClimbableSupport<Shape, S>) {
      // Climb from the last answer when the direction moved little, else from the shape's own
      // start for that direction: successive queries of GJK and EPA make climbs short.
      const S along = d.dot(last);  // cos(angle) > 0.9, without square roots
      const bool near = along > S(0) && along * along > S(0.81) * d.squaredNorm() * last.squaredNorm();
      last = d;
      hint = shape.support_index(d, near ? hint : shape.start_index(d));
      return shape.vertex(hint);
    } else {
      return shape.support(d);
    }
  }
};

/// Local support point of one shape, exact: the shape's own support (a polytope's full scan, or
/// its climb past ties). For algorithms whose answer rests on every support point being one, as
/// the ray cast's travel does: the plain climb can stop at a vertex that only ties a neighbour in
/// round-off, on a face Qhull left convex only to its tolerance, far short of the true support.
template <class Shape, class S>
struct ExactSupport {
  const Shape& shape;
  Vec3<S> operator()(const Vec3<S>& d) const { return shape.support(d); }
};

/// Minkowski difference of A and B in A's centred frame, its points multiplied by `scale`.
template <class SA, class SB, class S, template <class, class> class Support = LocalSupport>
struct MinkowskiDifference {
  Support<SA, S> a;
  const Mat3<S>& ra;
  Support<SB, S> b;
  const Mat3<S>& rb;
  Vec3<S> tb;      ///< B's translation relative to A's (already scaled)
  S scale = S(1);  ///< a power of two (exact): see frame_scale

  SupportPair<S> operator()(const Vec3<S>& d) const {
    Vec3<S> pa = ra * a(Vec3<S>(ra.transpose() * d));
    Vec3<S> pb = rb * b(Vec3<S>(-(rb.transpose() * d)));
    if (scale != S(1)) {  // rare: only pairs far from size 1 (a well-predicted branch)
      pa *= scale;
      pb *= scale;
    }
    pb += tb;
    return {Vec3<S>(pa - pb), pa, pb};
  }
};

/// D = A − B in A's own frame (B's rotation taken relative to A's), its points alone: the yes/no
/// search of every Monte Carlo pair test reads no witness points, and a support point costs two
/// rotations instead of four. Directions in and points out are in A's body frame.
template <class SA, class SB, class S>
struct RelativeDifference {
  struct Point {
    Vec3<S> w;  ///< a − b
  };
  LocalSupport<SA, S> a;
  LocalSupport<SB, S> b;
  Mat3<S> r;  ///< B's rotation in A's frame, R_Aᵀ R_B
  Vec3<S> t;  ///< B's translation in A's frame, R_Aᵀ (t_B − t_A)

  RelativeDifference(const SA& sa, const Mat3<S>& ra, const SB& sb, const Mat3<S>& rb, const Vec3<S>& tb)
      : a{sa}, b{sb}, r(ra.transpose() * rb), t(ra.transpose() * tb) {}

  Point operator()(const Vec3<S>& d) const {
    const Vec3<S> pb = r * b(Vec3<S>(-(r.transpose() * d))) + t;
    return {Vec3<S>(a(d) - pb)};
  }
};

/// B's translation relative to A's. Throws invalid_input when the difference overflows: the
/// pair is too far apart for the scalar type to say anything about it.
template <class S>
Vec3<S> translation_between(const Placement<S>& pa, const Placement<S>& pb) {
  const Vec3<S> tb = pb.translation - pa.translation;
  if (!all_finite(tb))
    throw invalid_input("phipack: the two placements are too far apart for this scalar type (t_B - t_A overflows)");
  return tb;
}

/// The power of two that brings a pair of size `size` at relative translation `tb` to a frame
/// of size about 1, when it lies outside 2^±64: the certificate squares and cubes lengths, which
/// overflow beyond 1e102 and lose all digits below 1e-102 in double. Multiplying by a power of
/// two is exact (but where it underflows, below the round-off of the pair's larger part), so the
/// scaled pair has the same signed distance times the factor. 1 in between, and for scalars that
/// are not plain floating point.
template <class S>
S frame_scale(S size, const Vec3<S>& tb) {
  if constexpr (std::is_floating_point_v<S>) {
    const S extent = std::max(size, tb.cwiseAbs().maxCoeff());
    if (!(extent > S(0))) return S(1);
    const int e = std::ilogb(extent);
    if (e > 64 || e < -64) return std::ldexp(S(1), -e);
  }
  return S(1);
}

/// The best direction seen: any unit n gives gap(n) = −h_D(n) ≤ the signed distance, so the
/// largest gap is the best lower bound, whichever stage found it.
template <class S>
struct BestGap {
  S gap = -std::numeric_limits<underlying_t<S>>::max();
  Vec3<S> normal = Vec3<S>::UnitX();
  SupportPair<S> support{Vec3<S>::Zero(), Vec3<S>::Zero(), Vec3<S>::Zero()};

  /// `w` is D's support point in the unit direction `n`.
  void record(const Vec3<S>& n, const SupportPair<S>& w) {
    const S g = -n.dot(w.w);
    if (g > gap) {
      gap = g;
      normal = n;
      support = w;
    }
  }
};

template <class Shape>
decltype(auto) core_of(const Shape& shape) {
  if constexpr (InflatedShape<Shape>) {
    return shape.core();
  } else {
    return (shape);
  }
}

template <class Shape>
scalar_of<Shape> inflation_of(const Shape& shape) {
  if constexpr (InflatedShape<Shape>) {
    return shape.inflation();
  } else {
    return scalar_of<Shape>(0);
  }
}

}  // namespace phipack::detail
