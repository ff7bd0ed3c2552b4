// First contact along a straight line: how far shape A (or B) can travel along a direction u
// before the two come within a gap. A particle falling onto a pile, a part slid along a lattice row
// until it is ρ from its neighbour: both are this one question.
//
// For convex A and B, g(t) = signed_distance(A moved by t·u, B) is convex in t (the distance of
// the origin to a translated convex set). Newton's method on g(t) = target started where
// g > target therefore never passes the first root: every iterate is a feasible position, and a
// caller may stop early and still hold a placement that keeps the gap.
//
// Contract: `pa` and `pb` are the placements at t = 0 (world frame); the moving shape is at
// p + t·u; u need not be unit (travel is in units of |u|); at t = options.start the gap must be at
// least options.target (not checked: it costs a signed distance, and callers know it). Works for convex shapes and for
// members of a ShapeSet (anything `signed_distance` accepts).
#pragma once

#include "phipack/distance/signed_distance.hpp"

#include <limits>

namespace phipack {

/// Which of the two shapes travels (the signed distance is always taken from A to B, so the
/// choice changes nothing but which placement moves).
enum class MovingShape { a, b };

template <class S>
struct ContactAlongOptions {
  S target = S(0);  ///< Newton aims at this gap (a minimum distance ρ, or a fraction of it)
  S slack = S(0);   ///< done as soon as gap − target is at most this (the head-room allowed)
  MovingShape moving = MovingShape::a;
  S start = S(0);                                ///< travel to start from
  S limit = std::numeric_limits<S>::infinity();  ///< the longest travel asked about
  int max_iterations = 60;
  /// Below this rate of approach, −dg/dt per unit of |u| (dimensionless for unit u), A is taken
  /// never to get closer: by convexity g then never decreases again.
  S min_approach_rate = S(1e-12);
};

enum class ContactStatus {
  contact,            ///< at `travel` the gap is at most target + slack
  none_before_limit,  ///< the gap never comes down to that before the limit; travel = limit
  iteration_limit,    ///< stopped early: travel is feasible (gap above target), contact lies further on
};

template <class S>
struct ContactAlong {
  S travel;
  ContactStatus status;  ///< contact: the gap is at most target + slack
  int iterations;        ///< signed distances evaluated
};

/// The travel t ≥ options.start at which the moving shape, travelling along u, first comes
/// within target + slack of the other.
template <class SA, class SB, class S>
ContactAlong<S> contact_along(const SA& a, const Placement<S>& pa, const SB& b, const Placement<S>& pb,
                              const Vec3<S>& u, const ContactAlongOptions<S>& options = {}) {
  const bool a_moves = options.moving == MovingShape::a;
  Placement<S> at = a_moves ? pa : pb;
  S t = options.start;
  for (int it = 0; it < options.max_iterations; ++it) {
    at.translation = (a_moves ? pa : pb).translation + t * u;
    const auto d = a_moves ? signed_distance(a, at, b, pb) : signed_distance(a, pa, b, at);
    if (d.value - options.target <= options.slack) return {t, ContactStatus::contact, it + 1};
    // dg/dt = −n·u when A moves and n·u when B does, n the unit normal from A towards B.
    const S rate = a_moves ? S(-d.normal.dot(u)) : S(d.normal.dot(u));
    if (!(rate < -options.min_approach_rate)) return {options.limit, ContactStatus::none_before_limit, it + 1};
    t += (d.value - options.target) / -rate;
    if (t >= options.limit) return {options.limit, ContactStatus::none_before_limit, it + 1};
  }
  return {t, ContactStatus::iteration_limit, options.max_iterations};
}

}  // namespace phipack
