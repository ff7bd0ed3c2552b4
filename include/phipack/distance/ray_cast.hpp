// How far a convex shape can travel along a line before it comes within a gap of another, by one
// GJK ray cast (van den Bergen, "Ray casting against general convex objects with application to
// continuous collision detection", 2004) on their Minkowski difference inflated by the gap. Each
// iteration costs one exact support point of each shape (a polytope is scanned, not climbed);
// contact_along instead runs Newton's method on full signed distances, several of them.
//
// A travelling along u meets B at the least t with −t·u in D = A − B (A-centred frame). The cast
// keeps a point x = −t·u outside D ⊕ ball(gap) and advances t to the plane of a support point
// of that set each time the plane separates x from it, so every travel it reports keeps the gap;
// it stops when x is within `tolerance` of the set (a contact: the gap is then at most gap +
// tolerance), when a plane shows the line passes the set by (none), or at an iteration limit
// (the travel reached is feasible, the contact lies beyond it). A cast that stalls before any
// plane has separated the start from the set says so (undecided): near contact at the start,
// round-off can leave GJK unable to tell inside from a hair outside.
#pragma once

#include "phipack/distance/detail/minkowski.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace phipack {

enum class RayCastStatus {
  contact,          ///< at `travel` the gap is within [gap, gap + tolerance]
  none,             ///< the shapes never come within the gap along the line (travel = limit)
  beyond_limit,     ///< they would, but after the limit (travel = limit)
  iteration_limit,  ///< travel keeps the gap; the contact lies further on
  start_within,     ///< already within gap + tolerance at the start (travel = 0)
  undecided,        ///< stalled at the start in round-off: the start is not proven either way (travel = 0)
};

template <class S>
struct RayCast {
  S travel = S(0);
  RayCastStatus status = RayCastStatus::none;
  Vec3<S> normal = Vec3<S>::Zero();  ///< at a contact: the unit normal of B's side, from A towards B
  int iterations = 0;
};

namespace detail {

/// The point of the hull of `y[0..count)` nearest the origin, and the mask of the points that
/// carry it (0 when no subset's projection lies inside it: round-off, the caller stops). Every
/// subset is tried, since the points all shift when the ray's point moves and the last one added
/// need not be on the nearest face.
template <class S>
unsigned nearest_of_hull(const std::array<Vec3<S>, 4>& y, int count, Vec3<S>& nearest) {
  S best = std::numeric_limits<S>::infinity();
  unsigned best_mask = 0;
  const auto keep = [&](unsigned mask, const Vec3<S>& point, S norm2) {
    if (norm2 < best) best = norm2, best_mask = mask, nearest = point;
  };
  for (unsigned mask = 1; mask < (1u << count); ++mask) {
    std::array<std::size_t, 4> idx{};
    int m = 0;
    for (int k = 0; k < count; ++k)
      if (mask & (1u << k)) idx[std::size_t(m++)] = std::size_t(k);
    const Vec3<S>& o = y[idx[0]];
    if (m == 1) {
      keep(mask, o, o.squaredNorm());
    } else if (m == 2) {  // the segment o + μ d
      const Vec3<S> d = y[idx[1]] - o;
      const S mu = -d.dot(o) / d.squaredNorm();
      if (mu > S(0) && mu < S(1)) keep(mask, Vec3<S>(o + mu * d), (o + mu * d).squaredNorm());
    } else if (m == 3) {  // the triangle o + μ1 d1 + μ2 d2, by the 2×2 normal equations
      const Vec3<S> d1 = y[idx[1]] - o, d2 = y[idx[2]] - o;
      const S g11 = d1.dot(d1), g12 = d1.dot(d2), g22 = d2.dot(d2), b1 = -d1.dot(o), b2 = -d2.dot(o);
      const S det = g11 * g22 - g12 * g12;
      if (!(det > S(0))) continue;
      const S mu1 = (b1 * g22 - b2 * g12) / det, mu2 = (g11 * b2 - g12 * b1) / det;
      if (mu1 > S(0) && mu2 > S(0) && mu1 + mu2 < S(1)) {
        const Vec3<S> point = o + mu1 * d1 + mu2 * d2;
        keep(mask, point, point.squaredNorm());
      }
    } else {  // the origin inside the tetrahedron: barycentric weights by triple products
      const Vec3<S> d1 = y[idx[1]] - o, d2 = y[idx[2]] - o, d3 = y[idx[3]] - o;
      const S det = d1.dot(d2.cross(d3));
      if (det == S(0)) continue;
      const S mu1 = -o.dot(d2.cross(d3)) / det, mu2 = -d1.dot(o.cross(d3)) / det, mu3 = -d1.dot(d2.cross(o)) / det;
      // The point those weights give, not the origin: on a flat tetrahedron (a needle's support
      // points, 1e6 long and 1e-5 thick) the triple products' round-off can place an origin that
      // lies outside it inside, and a contact would be claimed short of it. Any weights give a
      // point of the hull, so its distance bounds the set's from above whatever their error.
      if (mu1 > S(0) && mu2 > S(0) && mu3 > S(0) && mu1 + mu2 + mu3 < S(1)) {
        const Vec3<S> point = o + mu1 * d1 + mu2 * d2 + mu3 * d3;
        keep(mask, point, point.squaredNorm());
      }
    }
  }
  return best_mask;
}

}  // namespace detail

/// The travel t in [0, limit] at which convex A (at pa), travelling along u, first comes within
/// `gap` of convex B (at pb); u need not be unit (travel is in units of |u|). See the top of the
/// file for the statuses. `tolerance` > 0 is the head-room a contact may leave above the gap.
/// Throws invalid_input for a zero or non-finite direction, a negative or non-finite gap, a
/// tolerance that is not finite and positive, a negative or NaN limit, or placements too far
/// apart for the scalar type.
template <ConvexShape A, ConvexShape B, class S>
RayCast<S> ray_cast(const A& a, const Placement<S>& pa, const B& b, const Placement<S>& pb, const Vec3<S>& u, S gap,
                    S tolerance, S limit = std::numeric_limits<S>::infinity(), int max_iterations = 64) {
  if (!detail::all_finite(u) || !(u.squaredNorm() > S(0)))
    throw invalid_input("phipack: ray_cast needs a finite, non-zero direction");
  if (!(gap >= S(0)) || !(tolerance > S(0)) || !std::isfinite(gap) || !std::isfinite(tolerance) || !(limit >= S(0)))
    throw invalid_input("phipack: ray_cast needs a finite gap ≥ 0, a finite tolerance > 0 and a limit ≥ 0");
  using detail::core_of;
  using detail::inflation_of;
  const auto& ca = core_of(a);
  const auto& cb = core_of(b);
  using CA = std::decay_t<decltype(ca)>;
  using CB = std::decay_t<decltype(cb)>;
  // Exact supports: the travel keeps the gap only if each plane it advances to supports the set.
  const detail::MinkowskiDifference<CA, CB, S, detail::ExactSupport> d{
      {ca}, pa.rotation, {cb}, pb.rotation, detail::translation_between(pa, pb)};
  const S radius = gap + inflation_of(a) + inflation_of(b);  // D's inflation
  const auto support = [&](const Vec3<S>& v) {               // of D ⊕ ball(radius), along v ≠ 0
    return Vec3<S>(d(v).w + (radius / v.norm()) * v);
  };
  const Vec3<S> r = -u;  // x = t·r
  RayCast<S> out;
  std::array<Vec3<S>, 4> p{};  // support points of the inflated D that carry v
  std::array<Vec3<S>, 4> y{};  // x − p
  // The first point: the set's support towards the origin from D's centre (at −t_B).
  p[0] = support(d.tb.squaredNorm() > S(0) ? d.tb : Vec3<S>(Vec3<S>::UnitX()));
  int count = 1;
  S t = S(0);
  Vec3<S> x = Vec3<S>::Zero();
  Vec3<S> v = x - p[0];
  Vec3<S> plane = Vec3<S>::Zero();  // the last separating plane's normal
  bool separated = false;           // whether a plane has separated x from the set: then x keeps the gap
  for (int it = 0; it < max_iterations; ++it) {
    out.iterations = it + 1;
    if (v.squaredNorm() <= tolerance * tolerance) {
      out.travel = t;
      out.status = t > S(0) ? RayCastStatus::contact : RayCastStatus::start_within;
      if (plane.squaredNorm() > S(0)) out.normal = plane.normalized();
      return out;
    }
    const Vec3<S> w = support(v);
    const S vw = v.dot(x - w);
    bool advanced = false;
    if (vw > S(0)) {  // the plane through w normal to v separates x from the set
      const S vr = v.dot(r);
      if (!(vr < S(0))) return {limit, RayCastStatus::none, Vec3<S>::Zero(), it + 1};
      t -= vw / vr;
      if (!(t <= limit)) return {limit, RayCastStatus::beyond_limit, Vec3<S>::Zero(), it + 1};
      x = t * r;
      plane = v;
      advanced = true;
      separated = true;
    }
    bool known = false;
    for (int k = 0; k < count; ++k) known = known || p[std::size_t(k)] == w;
    if (!known) p[std::size_t(count++)] = w;
    if (known && !advanced) break;  // nothing new: round-off has won
    for (int k = 0; k < count; ++k) y[std::size_t(k)] = x - p[std::size_t(k)];
    Vec3<S> nearest;
    const unsigned carry = detail::nearest_of_hull(y, count, nearest);
    if (carry == 0) break;
    int kept = 0;
    for (int k = 0; k < count; ++k)
      if (carry & (1u << k)) p[std::size_t(kept++)] = p[std::size_t(k)];
    count = kept;
    // Four points carrying a point away from x: a tetrahedron flat in round-off, with no room for
    // a fifth. The travel reached stands; the contact is not decided.
    if (count == 4 && !(nearest.squaredNorm() <= tolerance * tolerance)) break;
    if (!advanced && !(nearest.squaredNorm() < v.squaredNorm())) break;  // no progress
    v = nearest;
  }
  out.travel = t;
  out.status = separated ? RayCastStatus::iteration_limit : RayCastStatus::undecided;
  return out;
}

}  // namespace phipack
