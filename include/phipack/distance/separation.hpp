// Whether two placed convex shapes are proven apart by more than a margin: the yes/no question
// of hard-particle Monte Carlo, answered far more cheaply than by the signed distance.
//
// A direction n proves it when its gap −h_A(n) − h_B(−n) + n·(t_B − t_A), evaluated with every
// vertex of a polytope scanned and less a bound on its round-off, exceeds the margin (the same
// proof as the signed distance's lower bound). The test tries the pair's cached direction first:
// after a small move the last separating direction usually still separates, and one support
// evaluation per shape answers. Otherwise the yes/no form of GJK (separating_gjk.hpp) runs until
// a gap exceeds the margin (apart), or the origin is enclosed or its simplex comes within the
// margin (not apart); the few pairs it is unsure of go to the distance GJK, with the same ends.
// The cache is updated with the direction that proved it.
//
// `false` means "not proven apart by the margin": overlapping, closer than the margin, or closer
// than the round-off can decide. A Monte Carlo move it rejects is one it cannot certify.
#pragma once

#include "phipack/distance/detail/gjk.hpp"
#include "phipack/distance/detail/proven_bounds.hpp"
#include "phipack/distance/detail/separating_gjk.hpp"
#include "phipack/distance/signed_distance.hpp"

namespace phipack {

namespace detail {

/// `also`, when given, is a second direction to try after the cached one and before any search:
/// the one the pair's other object cached (in a Monte Carlo run each object keeps its own, and
/// the other's is the fresher when it moved last). A direction it proves becomes the cache's.
template <class A, class B, class S>
bool proven_apart_of_cores(const A& a, const Placement<S>& pa, const B& b, const Placement<S>& pb, S margin, S size,
                           S inflation, Vec3<S>& axis, int max_iterations, const Vec3<S>* also = nullptr) {
  const Vec3<S> tb = translation_between(pa, pb);
  const auto [noise, err] = round_off(size, S(tb.norm()), inflation);
  const S needed = margin + inflation + err;  // a gap of the cores beyond this proves it
  const auto proven_gap = [&](const Vec3<S>& n) { return scanned_gap(a, pa.rotation, b, pb.rotation, tb, n); };
  if (axis.squaredNorm() > S(0)) {
    const Vec3<S> n = axis.normalized();
    if (proven_gap(n) > needed) return true;
  }
  if (also != nullptr && also->squaredNorm() > S(0)) {
    const Vec3<S> n = also->normalized();
    if (proven_gap(n) > needed) {
      axis = n;
      return true;
    }
  }
  // The yes/no search settles nearly every pair; the distance GJK only those it is unsure of.
  // It runs in A's frame; its direction is turned back to prove it (round-off of a rotation is
  // far below `noise`, and the proof scans in the common frame).
  const RelativeDifference<A, B, S> relative(a, pa.rotation, b, pb.rotation, tb);
  const Vec3<S> from = axis.squaredNorm() > S(0) ? axis : tb.squaredNorm() > S(0) ? tb : Vec3<S>(Vec3<S>::UnitX());
  Vec3<S> n;
  const SeparationSearch search = separating_direction(relative, Vec3<S>(pa.rotation.transpose() * from), needed,
                                                       margin + inflation, noise, std::min(max_iterations, 32), n);
  if (search == SeparationSearch::enclosed) return false;
  if (search == SeparationSearch::separated) {
    n = (pa.rotation * n).normalized();
    if (proven_gap(n) > needed) {
      axis = n;
      return true;
    }
  }
  const MinkowskiDifference<A, B, S> support{{a}, pa.rotation, {b}, pb.rotation, tb};
  BestGap<S> gaps;
  const S tol = default_relative_tolerance<S>() * size;
  const auto g =
      gjk(support, axis.squaredNorm() > S(0) ? axis : tb, noise, tol, max_iterations, gaps, needed, margin + inflation);
  if (g.enclosed || !(gaps.gap > needed)) return false;
  // The climb found the direction; the proof scans every vertex.
  if (!(proven_gap(gaps.normal) > needed)) return false;
  axis = gaps.normal;
  return true;
}

/// proven_apart for placements and a margin its caller has already checked (a Monte Carlo
/// move made from checked ones): the same answer without the checks of every call.
template <ConvexShape A, ConvexShape B>
bool proven_apart_unchecked(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                            const Placement<scalar_of<A>>& pb, scalar_of<A> margin, Vec3<scalar_of<A>>& axis,
                            int max_iterations = 64, const Vec3<scalar_of<A>>* also = nullptr) {
  using S = scalar_of<A>;
  const S size = S(a.bounding_radius()) + S(b.bounding_radius());
  return proven_apart_of_cores(core_of(a), pa, core_of(b), pb, margin, size, S(inflation_of(a) + inflation_of(b)), axis,
                               max_iterations, also);
}

}  // namespace detail

/// Whether A at `pa` and B at `pb` are proven apart by more than `margin` ≥ 0 (an allowed overlap
/// is a question for signed_distance: GJK stops where the overlap begins). `axis` is the pair's cache: a direction from
/// A towards B that proved it last time (zero at first), tried first and updated when another one proves it. Throws
/// invalid_input for non-finite placements or rotations that are not proper (as signed_distance does).
template <ConvexShape A, ConvexShape B>
bool proven_apart(const A& a, const Placement<scalar_of<A>>& pa, const B& b, const Placement<scalar_of<A>>& pb,
                  scalar_of<A> margin, Vec3<scalar_of<A>>& axis, int max_iterations = 64) {
  using S = scalar_of<A>;
  check_placement(pa, "placement of A");
  check_placement(pb, "placement of B");
  if (!(margin >= S(0)) || !std::isfinite(double(margin)))
    throw invalid_input("phipack: proven_apart needs a finite margin >= 0");
  detail::require_finite(S(S(a.bounding_radius()) + S(b.bounding_radius())),
                         "the sum of the two shapes' bounding radii");
  return detail::proven_apart_unchecked(a, pa, b, pb, margin, axis, max_iterations);
}

}  // namespace phipack
