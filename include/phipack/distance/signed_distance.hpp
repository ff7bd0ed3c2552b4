// Signed distance of two placed convex shapes — the certifier.
//
//   value > 0: the distance between A and B;  value < 0: minus the penetration depth (the
//   shortest translation that separates them);  value = 0: touching.
//
// Computed in stages, each in distance/detail/ and tested on its own: GJK on the Minkowski
// difference D = A − B (gjk.hpp), and when the origin is enclosed the EPA seed and expansion
// (epa.hpp), all written once against support functions, with no heap allocation on the GJK
// path; then the certificate (certificate.hpp). Shapes that are a core inflated by a ball
// (InflatedShape: a sphere is its centre so inflated) are walked as their cores and the radii
// subtracted exactly. The bounds lower ≤ true signed distance ≤ upper are then proven a posteriori, from
// facts that do not depend on how GJK or EPA got there, each evaluated with a bound on its
// round-off:
//   lower  = the gap of the best direction n seen, min_B n·p − max_A n·p (any unit n bounds the
//            signed distance from below), recomputed with every vertex of a polytope scanned;
//   upper  = |w| for a point w = a − b of D (a convex combination of support points) when the
//            origin is not proven inside D, and −(the radius of a ball about the origin proven
//            inside a closed polytope of support points ⊂ D) when it is.
// `status` is `converged` only when the sign is proven and upper − lower is within `tolerance`
// (the result says which tolerance it was judged by);
// otherwise it says what the proven interval shows: apart (lower > 0), overlapping (upper < 0)
// or uncertain (0 is inside [lower, upper]: touching, a kissing contact closer than the
// round-off, or a thin feature that this precision cannot resolve). A certificate must use `lower` and `upper`, never
// `value`.
//
// Tolerances scale with the pair's size (sum of bounding radii) and the scalar type. Polytopes
// converge to round-off in a few iterations. Round shapes converge linearly: when apart, to the
// tolerance; when overlapping, EPA stops at no less than ε^(2/3) of the size (3.7e-11 in double,
// 2.4e-5 in float), which is what it reaches in tens of iterations, once the depth is clear of
// that width (a shallower overlap goes on to the strict tolerance, so that its sign is proven).
//
// The computation runs in a frame centred on A's translation, so shapes far from the origin
// lose no more digits than their distance from each other requires.
//
// Input: placements must be finite and their rotations orthonormal within max(√ε, 1e-6) with
// determinant +1 (checked: phipack::invalid_input otherwise).
#pragma once

#include "phipack/distance/detail/epa.hpp"
#include "phipack/distance/detail/proven_bounds.hpp"
#include "phipack/shapes/convex_shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace phipack {

enum class DistanceStatus {
  converged,           ///< the sign is proven (lower > 0 or upper < 0) and upper − lower is within the tolerance
  proven_apart,        ///< lower > 0, but upper − lower is wider than the tolerance
  proven_overlapping,  ///< upper < 0, but upper − lower is wider than the tolerance
  uncertain,           ///< lower ≤ 0 ≤ upper: the sign is not known (touching, or closer than the round-off)
};

/// Default tolerance on upper − lower relative to the pair's size: 64 machine epsilons, but no
/// tighter than 1e-13 (GJK on round shapes converges linearly; tighter costs iterations for
/// digits that the placements' own round-off does not hold).
template <class S>
S default_relative_tolerance() {
  return std::max<S>(S(64) * S(epsilon<S>()), S(1e-13));
}

template <class S>
struct SignedDistanceOptions {
  /// Tolerance on upper − lower, relative to the size of the pair (sum of bounding radii);
  /// 0 means default_relative_tolerance<S>().
  S relative_tolerance = S(0);
  int max_iterations = 128;
  /// Warm start: a direction from A towards B to start from, e.g. the normal of a nearby earlier
  /// solve (an optimiser's previous iterate). Zero: start towards B's centre. Only speed changes.
  Vec3<S> hint = Vec3<S>::Zero();
};

template <class S>
struct SignedDistance {
  S value;          ///< the signed distance: the gap along `normal`, a value really attained
  S lower;          ///< proven lower bound (value less a bound on its round-off)
  S upper;          ///< proven upper bound
  Vec3<S> normal;   ///< unit direction from A towards B along which the gap is `value`
  Vec3<S> point_a;  ///< witness point on A (world frame)
  Vec3<S> point_b;  ///< witness point on B (world frame)
  DistanceStatus status;
  int iterations;  ///< GJK's iterations and EPA's expansions together
  GjkStop gjk_stop;
  int gjk_iterations;
  EpaStop epa_stop;  ///< not_run when GJK did not enclose the origin
  int epa_expansions;
  /// The absolute tolerance on upper − lower that `status` was judged by: `converged` holds only
  /// when upper − lower ≤ tolerance. It is the tolerance asked for (relative_tolerance × size),
  /// or ε^(2/3) × size when EPA resolved the pair, if that is larger (round shapes converge
  /// linearly), plus twice the bound on the round-off of evaluating the bounds.
  S tolerance;

  [[nodiscard]] bool separated() const { return lower > S(0); }
  [[nodiscard]] bool overlapping() const { return upper < S(0); }
  [[nodiscard]] S error_bound() const { return upper - lower; }
};

namespace detail {

/// A result computed in a frame scaled by `scale` (frame_scale) back in world units, with its
/// witness points moved to A's translation; and never NaN: a bound that could not be evaluated
/// is left infinite (so the status says at most what the other bound proves).
template <class S>
SignedDistance<S> in_world(SignedDistance<S> r, S scale, const Vec3<S>& origin_a) {
  if (scale != S(1)) {
    r.value /= scale;
    r.lower /= scale;
    r.upper /= scale;
    r.tolerance /= scale;
    r.point_a = origin_a + r.point_a / scale;
    r.point_b = origin_a + r.point_b / scale;
  }
  if constexpr (std::is_floating_point_v<S>) {
    using std::isnan;
    if (isnan(r.lower) || isnan(r.upper) || isnan(r.value)) {
      constexpr S inf = std::numeric_limits<S>::infinity();
      if (isnan(r.lower)) r.lower = -inf;
      if (isnan(r.upper)) r.upper = inf;
      if (isnan(r.value)) r.value = std::isfinite(r.lower) ? r.lower : std::isfinite(r.upper) ? r.upper : S(0);
      r.status = r.lower > S(0)   ? DistanceStatus::proven_apart
                 : r.upper < S(0) ? DistanceStatus::proven_overlapping
                                  : DistanceStatus::uncertain;
    }
  }
  return r;
}

/// The signed distance of the cores of A and B (the shapes themselves unless InflatedShape),
/// less `inflation` (the sum of their inflation radii): GJK, then the EPA seed and expansion when
/// the origin is enclosed, then the certificate. `size` is the pair's size (sum of the bounding
/// radii of the shapes, not of their cores), which the tolerances scale with.
template <ConvexShape A, ConvexShape B, class S>
SignedDistance<S> signed_distance_of_cores(const A& a, const Placement<S>& pa, const B& b, const Placement<S>& pb,
                                           const SignedDistanceOptions<S>& options, S size, S inflation_a,
                                           S inflation_b) {
  using U = underlying_t<S>;
  const Vec3<S> between = translation_between(pa, pb);
  // Pairs far larger or smaller than 1 are walked in a frame scaled by a power of two (exact),
  // and every length is scaled back at the end (in_world below).
  const S scale = frame_scale(size, between);
  size *= scale;
  inflation_a *= scale;
  inflation_b *= scale;
  const Vec3<S> origin_a = scale == S(1) ? pa.translation : Vec3<S>::Zero();
  const MinkowskiDifference<A, B, S> support{{a}, pa.rotation, {b}, pb.rotation, Vec3<S>(scale * between), scale};
  const S inflation = inflation_a + inflation_b;
  const S rel = options.relative_tolerance > S(0) ? options.relative_tolerance : default_relative_tolerance<S>();
  const S tol = rel * size;
  // (Not a structured binding: lambdas below use err, which Clang before 16 cannot capture.)
  const auto round = round_off(size, S(support.tb.norm()), inflation);
  const S noise = round.noise, err = round.err;

  SignedDistance<S> out{};
  BestGap<S> gaps;
  // ---- The certificate, a posteriori: whatever GJK and EPA concluded, the bounds returned are
  // re-derived from facts that hold for any convex A and B and are evaluated with a bound on
  // their round-off.
  //   lower: for any unit n, gap(n) = −h_A(n) − h_B(−n) + n·tb ≤ signed distance, with the
  //          support values recomputed (every vertex of a polytope scanned);
  //   upper: any point w of D = A − B bounds the distance from above (signed distance ≤ |w|);
  //          a negative upper needs a ball about the origin inside D, proven from a closed
  //          polytope of points of D (EPA's) whose every face sees the origin on its inner side.
  // Inflation by balls subtracts their radii from both. `converged` only when both are within
  // the tolerance; otherwise the status says what the proven interval shows.
  const auto conclude = [&](S upper, S width_tolerance) {
    const Vec3<S>& n = gaps.normal;
    const S recomputed = scanned_gap(a, pa.rotation, b, pb.rotation, support.tb, n, scale);
    // The value is the gap along the normal found. Only a real disagreement (beyond round-off)
    // with the recomputed gap replaces it: the climb missed a vertex.
    out.value = (recomputed < gaps.gap - err ? recomputed : gaps.gap) - inflation;
    out.lower = std::min<S>(gaps.gap, recomputed) - inflation - err;
    out.upper = std::max<S>(upper - inflation, out.lower);
    out.normal = n;
    out.point_a += inflation_a * n;
    out.point_b -= inflation_b * n;
    // `converged` needs the sign proven as well: a pair whose interval holds 0 is uncertain, however
    // narrow the interval (a contact closer than the round-off, or touching).
    out.tolerance = width_tolerance + S(2) * err;
    const bool within = out.upper - out.lower <= out.tolerance;
    if (out.lower > S(0)) {
      out.status = within ? DistanceStatus::converged : DistanceStatus::proven_apart;
    } else if (out.upper < S(0)) {
      out.status = within ? DistanceStatus::converged : DistanceStatus::proven_overlapping;
    } else {
      out.status = DistanceStatus::uncertain;
    }
    return in_world(out, scale, pa.translation);
  };

  // ---- GJK. Start from D's extreme point towards B's centre, a point of D usually close to the
  // origin; with a hint n (the last normal), D's support along n is the last closest point.
  const auto g = gjk(support, options.hint.squaredNorm() > S(0) ? options.hint : support.tb, noise, tol,
                     options.max_iterations, gaps);
  out.iterations = out.gjk_iterations = g.iterations;
  out.gjk_stop = g.stop;
  out.epa_stop = EpaStop::not_run;
  if (!g.enclosed) {
    if (!g.converged) complete_face(support, g, noise, gaps);
    Vec3<S> wa = Vec3<S>::Zero(), wb = Vec3<S>::Zero();
    for (int i = 0; i < g.simplex.size; ++i) {
      wa += g.simplex.weight[static_cast<std::size_t>(i)] * g.simplex.p[static_cast<std::size_t>(i)].a;
      wb += g.simplex.weight[static_cast<std::size_t>(i)] * g.simplex.p[static_cast<std::size_t>(i)].b;
    }
    out.point_a = origin_a + wa;
    out.point_b = origin_a + wb;
    // wa − wb and v are convex combinations of support points: points of D.
    return conclude(std::min<S>((wa - wb).norm(), g.v.norm()) + err, tol);
  }

  // ---- EPA: the origin is in D (or within round-off of its boundary). Round shapes converge
  // linearly, so EPA stops at no less than ε^(2/3) of the size once the depth is clear of it.
  const S loose_tol = std::max<S>(tol, S(std::cbrt(U(epsilon<S>())) * std::cbrt(U(epsilon<S>()))) * size);
  // The polytope is kept per thread, so repeated calls allocate nothing and calls on different
  // threads share nothing.
  thread_local EpaPolytope<S> poly;
  if (epa_seed(support, g.simplex, noise, size, poly)) {
    const auto e = epa_expand(support, poly, noise, tol, loose_tol, options.max_iterations * 4, gaps);
    out.epa_expansions = e.expansions;
    out.iterations += e.expansions;
    out.epa_stop = e.stop;
  } else {
    // D is flat in this precision around the origin: a contact with no measurable depth.
    out.epa_stop = EpaStop::flat;
    for (const auto& d : axis_directions<S>()) gaps.record(d, support(d));
  }
  // The upper bound of the overlap: the depth of a ball about the origin proven inside EPA's
  // polytope, or else the distance to the nearest face that does not prove it (faces are
  // triangles of points of D) or to GJK's last closest point, which are points of D too.
  out.point_a = origin_a + gaps.support.a;
  out.point_b = origin_a + gaps.support.b;
  const auto proof = prove_overlap(poly.verts, poly.faces);
  return conclude(proof.proven ? -proof.depth + err : std::min<S>(g.v.norm(), proof.outside) + err, loose_tol);
}

}  // namespace detail

/// The signed distance of A at `pa` and B at `pb`, with proven bounds (see the top of this file).
///
/// Runs GJK on the Minkowski difference of the shapes (of their cores for InflatedShape: a
/// sphere is its centre, its radius subtracted exactly), then EPA when the origin is enclosed,
/// then proves `lower` and `upper` from the directions and points found. Cost: a few support
/// evaluations per GJK iteration; polytopes converge in a handful, round shapes in tens. The
/// EPA polytope lives in a per-thread buffer, so calls allocate nothing after the first and are
/// safe on several threads.
///
/// Throws invalid_input for a non-finite translation or a rotation that is not orthonormal
/// within max(√ε, 1e-6) with determinant +1.
template <ConvexShape A, ConvexShape B>
SignedDistance<scalar_of<A>> signed_distance(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                                             const Placement<scalar_of<A>>& pb,
                                             const SignedDistanceOptions<scalar_of<A>>& options = {}) {
  using S = scalar_of<A>;
  check_placement(pa, "placement of A");
  check_placement(pb, "placement of B");
  const S size = S(a.bounding_radius()) + S(b.bounding_radius());
  detail::require_finite(size, "the sum of the two shapes' bounding radii");
  return detail::signed_distance_of_cores(detail::core_of(a), pa, detail::core_of(b), pb, options, size,
                                          detail::inflation_of(a), detail::inflation_of(b));
}

}  // namespace phipack
