// Signed distance of two placed convex shapes — the certifier.
//
//   value > 0: the distance between A and B;  value < 0: minus the penetration depth (the
//   shortest translation that separates them);  value = 0: touching.
//
// Computed by GJK on the Minkowski difference D = A − B when apart, and by EPA when the
// interiors overlap, both written once against support functions, with no heap allocation on the
// GJK path. The bounds lower ≤ true signed distance ≤ upper are then proven a posteriori, from
// facts that do not depend on how GJK or EPA got there, each evaluated with a bound on its
// round-off:
//   lower  = the gap of the best direction n seen, min_B n·p − max_A n·p (any unit n bounds the
//            signed distance from below), recomputed with every vertex of a polytope scanned;
//   upper  = |w| for a point w = a − b of D (a convex combination of support points) when the
//            origin is not proven inside D, and −(the radius of a ball about the origin proven
//            inside a closed polytope of support points ⊂ D) when it is.
// `status` is `converged` only when upper − lower is within the tolerance; otherwise it says what
// the proven interval shows: apart (lower > 0), overlapping (upper < 0) or uncertain (the sign
// is not known: a kissing contact closer than the round-off, or a thin feature that this
// precision cannot resolve). A certificate must use `lower` and `upper`, never `value`.
//
// Tolerances scale with the pair's size (sum of bounding radii) and the scalar type. Polytopes
// converge to round-off in a few iterations. Round shapes converge linearly: when apart, to the
// tolerance; when overlapping, EPA stops at no less than ε^(2/3) of the size (3.7e-11 in double,
// 2.4e-5 in float), which is what it reaches in tens of iterations.
//
// The computation runs in a frame centred on A's translation, so shapes far from the origin
// lose no more digits than their distance from each other requires.
//
// Input: placements must be finite and their rotations orthonormal within √ε with determinant +1
// (checked: phipack::invalid_input otherwise).
#pragma once

#include "phipack/distance/detail/certificate.hpp"
#include "phipack/phi/separating_plane.hpp"
#include "phipack/shapes/convex_shape.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace phipack {

enum class DistanceStatus {
  converged,           ///< proven lower ≤ true ≤ upper, and upper − lower within the tolerance
  proven_apart,        ///< the bounds are proven but wider than the tolerance; lower > 0: apart
  proven_overlapping,  ///< the bounds are proven but wider than the tolerance; upper < 0: overlapping
  uncertain,           ///< proven lower ≤ 0 ≤ upper, wider than the tolerance: the sign is not known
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
  int iterations;
  S tolerance;  ///< the absolute tolerance on upper − lower that was asked for

  [[nodiscard]] bool separated() const { return lower > S(0); }
  [[nodiscard]] bool overlapping() const { return upper < S(0); }
  [[nodiscard]] S error_bound() const { return upper - lower; }
};

namespace detail {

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
      if (near) {
        hint = shape.support_index(d, hint);
        return shape.vertex(hint);
      }
      hint = shape.support_index(d, shape.start_index(d));
      return shape.vertex(hint);
    } else {
      return shape.support(d);
    }
  }
};

/// Minkowski difference of A and B in A's centred frame.
template <class SA, class SB, class S>
struct MinkowskiDifference {
  LocalSupport<SA, S> a;
  const Mat3<S>& ra;
  LocalSupport<SB, S> b;
  const Mat3<S>& rb;
  Vec3<S> tb;  // B's translation relative to A's

  SupportPair<S> operator()(const Vec3<S>& d) const {
    const Vec3<S> pa = ra * a(Vec3<S>(ra.transpose() * d));
    const Vec3<S> pb = tb + rb * b(Vec3<S>(-(rb.transpose() * d)));
    return {Vec3<S>(pa - pb), pa, pb};
  }
};

/// Up to four support points, with the barycentric weights of the closest point.
template <class S>
struct Simplex {
  std::array<SupportPair<S>, 4> p;
  std::array<S, 4> weight{};
  int size = 0;
};

/// Closest point to the origin of the hull of the simplex whose last point w was just added, and
/// the simplex shrunk to the points that carry it. In exact arithmetic that point lies on a face
/// containing w (else w would not have been added), so only those faces are tried: each is
/// w + Σ μ_j (p_j − w), with μ from normal equations built once from the differences
/// d_j = p_j − w (differences, not raw dot products, so nothing cancels when the simplex is far
/// from the origin). The nearest projection that falls inside its face wins; {w} always does.
template <class S>
bool reduce_to_closest(Simplex<S>& s, Vec3<S>& closest) {
  const int others = s.size - 1;
  const Vec3<S> w = s.p[static_cast<std::size_t>(others)].w;
  std::array<Vec3<S>, 3> d;
  std::array<S, 3> b{};
  std::array<std::array<S, 3>, 3> g{};
  for (int j = 0; j < others; ++j) {
    d[static_cast<std::size_t>(j)] = s.p[static_cast<std::size_t>(j)].w - w;
    b[static_cast<std::size_t>(j)] = w.dot(d[static_cast<std::size_t>(j)]);
  }
  for (int j = 0; j < others; ++j) {
    for (int k = j; k < others; ++k) {
      g[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] =
          g[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] =
              d[static_cast<std::size_t>(j)].dot(d[static_cast<std::size_t>(k)]);
    }
  }
  const S tiny = S(64) * S(epsilon<S>());
  S best = w.squaredNorm();
  unsigned best_mask = 0;  // subset of the other points, with w always in
  std::array<S, 3> best_mu{};
  closest = w;
  const unsigned full = (1u << others) - 1;
  // The whole simplex first: when its projection is inside, no face can be nearer.
  for (unsigned step = 0; step <= full; ++step) {
    const unsigned mask = step == 0 ? full : step;
    if (mask == 0 || (step != 0 && mask == full)) continue;
    std::array<int, 3> idx{};
    int m = 0;
    for (int j = 0; j < others; ++j) {
      if (mask & (1u << j)) idx[static_cast<std::size_t>(m++)] = j;
    }
    const auto G = [&](int r, int c) {
      return g[static_cast<std::size_t>(idx[static_cast<std::size_t>(r)])]
              [static_cast<std::size_t>(idx[static_cast<std::size_t>(c)])];
    };
    const auto B = [&](int r) { return -b[static_cast<std::size_t>(idx[static_cast<std::size_t>(r)])]; };
    std::array<S, 3> mu{};
    if (m == 1) {
      if (!(G(0, 0) > S(0))) continue;
      mu[0] = B(0) / G(0, 0);
    } else if (m == 2) {
      const S det = G(0, 0) * G(1, 1) - G(0, 1) * G(0, 1);
      if (!(det > tiny * G(0, 0) * G(1, 1))) continue;
      mu[0] = (G(1, 1) * B(0) - G(0, 1) * B(1)) / det;
      mu[1] = (G(0, 0) * B(1) - G(0, 1) * B(0)) / det;
    } else {
      // Cramer's rule on the symmetric 3×3 system.
      const S c00 = G(1, 1) * G(2, 2) - G(1, 2) * G(1, 2), c01 = G(0, 2) * G(1, 2) - G(0, 1) * G(2, 2),
              c02 = G(0, 1) * G(1, 2) - G(0, 2) * G(1, 1), c11 = G(0, 0) * G(2, 2) - G(0, 2) * G(0, 2),
              c12 = G(0, 1) * G(0, 2) - G(0, 0) * G(1, 2), c22 = G(0, 0) * G(1, 1) - G(0, 1) * G(0, 1);
      const S det = G(0, 0) * c00 + G(0, 1) * c01 + G(0, 2) * c02;
      if (!(det > tiny * G(0, 0) * G(1, 1) * G(2, 2))) continue;
      mu[0] = (c00 * B(0) + c01 * B(1) + c02 * B(2)) / det;
      mu[1] = (c01 * B(0) + c11 * B(1) + c12 * B(2)) / det;
      mu[2] = (c02 * B(0) + c12 * B(1) + c22 * B(2)) / det;
    }
    S sum = S(0);
    bool inside = true;
    Vec3<S> point = w;
    for (int r = 0; r < m; ++r) {
      inside = inside && mu[static_cast<std::size_t>(r)] > S(0);
      sum += mu[static_cast<std::size_t>(r)];
      point += mu[static_cast<std::size_t>(r)] * d[static_cast<std::size_t>(idx[static_cast<std::size_t>(r)])];
    }
    if (!inside || !(sum < S(1))) continue;
    const S norm2 = point.squaredNorm();
    if (norm2 < best || (step == 0)) {
      best = norm2;
      best_mask = mask;
      closest = point;
      for (int r = 0; r < 3; ++r) best_mu[static_cast<std::size_t>(r)] = S(0);
      for (int r = 0; r < m; ++r)
        best_mu[static_cast<std::size_t>(idx[static_cast<std::size_t>(r)])] = mu[static_cast<std::size_t>(r)];
      if (step == 0) break;
    }
  }
  // Compact in place: kept points only move down; w goes last.
  int kept = 0;
  S sum = S(0);
  for (int j = 0; j < others; ++j) {
    if (best_mask & (1u << j)) {
      if (kept != j) s.p[static_cast<std::size_t>(kept)] = s.p[static_cast<std::size_t>(j)];
      s.weight[static_cast<std::size_t>(kept++)] = best_mu[static_cast<std::size_t>(j)];
      sum += best_mu[static_cast<std::size_t>(j)];
    }
  }
  if (kept != others) s.p[static_cast<std::size_t>(kept)] = s.p[static_cast<std::size_t>(others)];
  s.weight[static_cast<std::size_t>(kept++)] = S(1) - sum;
  s.size = kept;
  return true;
}

/// Unit direction from the simplex's closest point v towards the origin. For a triangle it is the
/// triangle's normal, whose round-off does not grow as |v| → 0 the way that of −v/|v| does (at
/// |v| = 1e-9 of the size, −v/|v| is off by ~1e-7 rad; the normal keeps ~1e-16). For an edge it
/// is kept exactly perpendicular to the edge: an error along the edge would move the support
/// point to an end of it and cost (error) × (half the edge) in the gap.
template <class S>
Vec3<S> towards_origin(const Simplex<S>& s, const Vec3<S>& v) {
  if (s.size == 3) {
    Vec3<S> n = (s.p[1].w - s.p[0].w).cross(s.p[2].w - s.p[0].w);
    const S len = n.norm();
    if (len > S(0)) {
      n /= len;
      return n.dot(s.p[0].w) > S(0) ? Vec3<S>(-n) : n;
    }
  }
  if (s.size == 2) {
    const Vec3<S> e = (s.p[1].w - s.p[0].w).normalized();
    Vec3<S> n = -v;
    n -= e * e.dot(n);
    if (n.norm() > S(0)) return n.normalized();
  }
  return -v.normalized();
}

template <class S>
struct EpaFace {
  std::array<int, 3> v;    // vertices, counter-clockwise seen from outside
  std::array<int, 3> adj;  // face across edge (v[k], v[k+1])
  Vec3<S> normal;
  S distance;
  bool alive;
};

struct HorizonEdge {
  int from, to, outside;
};

template <class S>
struct EpaScratch {
  std::vector<SupportPair<S>> verts;
  std::vector<EpaFace<S>> faces;
  std::vector<int> stack;
  std::vector<HorizonEdge> horizon;
  std::vector<S> reach;          // each face's distance from the origin, the largest value once removed
  std::vector<int> starting_at;  // new face starting at each vertex, within one expansion
};

}  // namespace detail

template <ConvexShape A, ConvexShape B>
SignedDistance<scalar_of<A>> signed_distance(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                                             const Placement<scalar_of<A>>& pb,
                                             const SignedDistanceOptions<scalar_of<A>>& options = {}) {
  using S = scalar_of<A>;
  using U = detail::underlying_t<S>;
  using std::abs;
  using std::sqrt;
  detail::require_finite(pa.translation, "placement of A");
  detail::require_finite(pb.translation, "placement of B");
  detail::require_rotation(pa.rotation, "rotation of A");
  detail::require_rotation(pb.rotation, "rotation of B");

  const Vec3<S> origin_a = pa.translation;
  const detail::MinkowskiDifference<A, B, S> support{
      {a}, pa.rotation, {b}, pb.rotation, Vec3<S>(pb.translation - pa.translation)};
  const S size = S(a.bounding_radius()) + S(b.bounding_radius());
  const S rel = options.relative_tolerance > S(0) ? options.relative_tolerance : default_relative_tolerance<S>();
  const S tol = rel * size;
  // Round-off floor of one support evaluation in this frame: below it no test is meaningful.
  const S noise = S(16) * S(epsilon<S>()) * (size + support.tb.norm());

  SignedDistance<S> out{};
  out.tolerance = tol;
  S best_gap = -std::numeric_limits<U>::max();
  Vec3<S> best_normal = Vec3<S>::UnitX();
  detail::SupportPair<S> best_support{Vec3<S>::Zero(), Vec3<S>::Zero(), Vec3<S>::Zero()};
  const auto record_gap = [&](const Vec3<S>& n_unit, const detail::SupportPair<S>& w) {
    // gap(n) = −h_D(n) for D = A − B; w is D's support point in direction n.
    const S gap = -n_unit.dot(w.w);
    if (gap > best_gap) {
      best_gap = gap;
      best_normal = n_unit;
      best_support = w;
    }
  };
  // ---- The certificate, a posteriori: whatever GJK and EPA concluded, the bounds returned are
  // re-derived from facts that hold for any convex A and B and are evaluated with a bound on
  // their round-off (err: 2× a bound on the error of one support value or one point of D in
  // this frame).
  //   lower: for any unit n, gap(n) = −h_A(n) − h_B(−n) + n·tb ≤ signed distance, with the
  //          support values recomputed (every vertex of a polytope scanned).
  //   upper: any point w of D = A − B bounds the distance from above (signed distance ≤ |w|);
  //          a negative upper needs a ball about the origin inside D, proven from a closed
  //          polytope of points of D (EPA's) whose every face sees the origin on its inner side.
  // `converged` only when both are within the tolerance; otherwise the status says what the
  // proven interval shows.
  const S err = S(2) * noise;
  const auto finish = [&](S upper, S width_tolerance) {
    const Vec3<S>& n = best_normal;
    const S recomputed = -(detail::local_support_value(a, Vec3<S>(pa.rotation.transpose() * n)) +
                           detail::local_support_value(b, Vec3<S>(-(pb.rotation.transpose() * n))) - n.dot(support.tb));
    // The value is the gap along the normal found. Only a real disagreement (beyond round-off)
    // with the recomputed gap replaces it: the climb missed a vertex.
    out.value = recomputed < best_gap - err ? recomputed : best_gap;
    out.lower = std::min<S>(best_gap, recomputed) - err;
    out.upper = std::max<S>(upper, out.lower);
    out.normal = best_normal;
    // A sign left open counts as converged only within the strict tolerance: EPA's looser one
    // (round shapes) would otherwise call a kissing pair of unknown sign converged.
    const bool sign_known = out.lower > S(0) || out.upper < S(0);
    if (out.upper - out.lower <= (sign_known ? width_tolerance : tol) + S(2) * err) {
      out.status = DistanceStatus::converged;
    } else if (out.lower > S(0)) {
      out.status = DistanceStatus::proven_apart;
    } else if (out.upper < S(0)) {
      out.status = DistanceStatus::proven_overlapping;
    } else {
      out.status = DistanceStatus::uncertain;
    }
    return out;
  };

  // ---- GJK: distance of the origin to D.
  detail::Simplex<S> simplex;
  // Start from D's extreme point towards B's centre: a point of D usually close to the origin.
  // With a hint n (the last normal), D's support along n is the last closest point.
  const Vec3<S> start_dir = options.hint.squaredNorm() > S(0) ? options.hint : support.tb;
  simplex.p[0] = support(start_dir.squaredNorm() > S(0) ? start_dir : Vec3<S>(Vec3<S>::UnitX()));
  simplex.weight[0] = S(1);
  simplex.size = 1;
  Vec3<S> v = simplex.p[0].w;
  bool overlap = false, gjk_converged = false;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    const S vnorm = v.norm();
    if (!(vnorm > noise)) {
      overlap = true;
      break;
    }
    const Vec3<S> dir = detail::towards_origin(simplex, v);  // as a normal from A to B: −v̂
    const auto w = support(dir);
    record_gap(dir, w);
    if (vnorm - best_gap <= tol) {  // |v| − gap is the duality gap
      gjk_converged = true;
      break;
    }
    bool repeated = false;
    for (int i = 0; i < simplex.size; ++i) {
      repeated = repeated || (simplex.p[static_cast<std::size_t>(i)].w - w.w).squaredNorm() <= noise * noise;
    }
    if (repeated) break;  // no new support point in this precision
    detail::Simplex<S> grown = simplex;
    grown.p[static_cast<std::size_t>(grown.size++)] = w;
    Vec3<S> closest;
    if (!detail::reduce_to_closest(grown, closest)) break;
    if (grown.size == 4) {  // the origin is inside the tetrahedron
      simplex = grown;
      overlap = true;
      break;
    }
    if (!(closest.squaredNorm() < v.squaredNorm())) break;  // no progress: round-off has won
    simplex = grown;
    v = closest;
  }
  out.iterations = it + 1;

  if (!overlap) {
    if (!gjk_converged) {  // the dual bound at the final closest point
      const Vec3<S> dir = detail::towards_origin(simplex, v);
      record_gap(dir, support(dir));
      // GJK stops without a triangle when the support points repeat: at a face-to-face contact
      // (cubes, caps) the ties on the face hand back a vertex it already has. Its direction is
      // then −v̂, whose round-off grows as 1/|v| (1e-4 rad at |v| = 1e-12), and the gap along it
      // is off by that much times the face's width. Support points along slightly tilted
      // directions lie on the same face of D; any three of them give the face's normal to
      // round-off, and the gap along it is the distance.
      if (simplex.size < 3) {
        std::array<Vec3<S>, 3> corner;
        int have = 0;
        for (int i = 0; i < simplex.size; ++i)
          corner[static_cast<std::size_t>(have++)] = simplex.p[static_cast<std::size_t>(i)].w;
        const Vec3<S> t1 = dir.unitOrthogonal(), t2 = dir.cross(t1);
        const S tilt = S(1e-3);
        const std::array<Vec3<S>, 4> tilts{t1, Vec3<S>(-t1), t2, Vec3<S>(-t2)};
        for (std::size_t k = 0; k < tilts.size() && have < 3; ++k) {
          const Vec3<S> w = support(Vec3<S>((dir + tilt * tilts[k]).normalized())).w;
          bool fresh = true;
          for (int i = 0; i < have; ++i) fresh = fresh && (w - corner[static_cast<std::size_t>(i)]).norm() > noise;
          if (fresh && have == 2 &&
              !((corner[1] - corner[0]).cross(w - corner[0]).norm() > noise * (corner[1] - corner[0]).norm()))
            fresh = false;  // on the line of the first two: no normal from it
          if (fresh) corner[static_cast<std::size_t>(have++)] = w;
        }
        if (have == 3) {
          Vec3<S> n = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
          if (n.norm() > S(0)) {
            n.normalize();
            if (n.dot(dir) < S(0)) n = -n;  // the side the origin is on
            record_gap(n, support(n));
          }
        }
      }
    }
    Vec3<S> wa = Vec3<S>::Zero(), wb = Vec3<S>::Zero();
    for (int i = 0; i < simplex.size; ++i) {
      wa += simplex.weight[static_cast<std::size_t>(i)] * simplex.p[static_cast<std::size_t>(i)].a;
      wb += simplex.weight[static_cast<std::size_t>(i)] * simplex.p[static_cast<std::size_t>(i)].b;
    }
    out.point_a = origin_a + wa;
    out.point_b = origin_a + wb;
    // wa − wb and v are convex combinations of support points: points of D.
    return finish(std::min<S>((wa - wb).norm(), v.norm()) + err, tol);
  }

  // ---- EPA: the origin is in D (or within round-off of its boundary).
  const S epa_tol = std::max<S>(tol, S(std::cbrt(U(epsilon<S>())) * std::cbrt(U(epsilon<S>()))) * size);
  // Scratch buffers are kept per thread, so repeated calls allocate nothing and calls on
  // different threads share nothing.
  thread_local detail::EpaScratch<S> scratch;
  auto& verts = scratch.verts;
  auto& faces = scratch.faces;
  auto& stack = scratch.stack;
  auto& horizon = scratch.horizon;
  auto& reach = scratch.reach;
  reach.clear();
  auto& starting_at = scratch.starting_at;
  verts.assign(simplex.p.begin(), simplex.p.begin() + simplex.size);
  faces.clear();
  // Grow a lower-dimensional simplex into a tetrahedron with support points in fresh directions.
  const auto add_if_new = [&](const Vec3<S>& d) {
    const auto w = support(d);
    for (const auto& s : verts) {
      if ((s.w - w.w).squaredNorm() <= noise * noise) return false;
    }
    verts.push_back(w);
    return true;
  };
  const std::array<Vec3<S>, 6> axes{Vec3<S>::UnitX(),           Vec3<S>(-Vec3<S>::UnitX()), Vec3<S>::UnitY(),
                                    Vec3<S>(-Vec3<S>::UnitY()), Vec3<S>::UnitZ(),           Vec3<S>(-Vec3<S>::UnitZ())};
  for (std::size_t k = 0; verts.size() == 1 && k < axes.size(); ++k) add_if_new(axes[k]);
  if (verts.size() == 2) {
    const Vec3<S> d = (verts[1].w - verts[0].w).normalized();
    const Vec3<S> perp = d.unitOrthogonal();
    for (int k = 0; k < 6 && verts.size() == 2; ++k) {
      const Eigen::AngleAxis<S> turn(S(k) * S(std::numbers::pi_v<U>) / S(3), d);
      const Vec3<S> dir = turn * perp;
      if (d.cross(support(dir).w - verts[0].w).norm() > noise) add_if_new(dir);
    }
  }
  if (verts.size() == 3) {
    const Vec3<S> n = (verts[1].w - verts[0].w).cross(verts[2].w - verts[0].w).normalized();
    if (!add_if_new(n) || abs(n.dot(verts[3].w - verts[0].w)) <= noise) {
      if (verts.size() == 4) verts.pop_back();
      add_if_new(Vec3<S>(-n));
    }
  }
  // The upper bound of the overlap: the depth of a ball about the origin proven inside EPA's
  // polytope, or else the distance to the nearest face that does not prove it (faces are
  // triangles of points of D) or to GJK's last closest point, which are points of D too.
  const auto epa_witness = [&]() {
    out.point_a = origin_a + best_support.a;
    out.point_b = origin_a + best_support.b;
    const auto proof = detail::prove_overlap(verts, faces);
    const bool proven = proof.proven;
    const S depth = proof.depth, outside = std::min<S>(v.norm(), proof.outside);
    // Every face sees the origin inside, so the closed surface winds once around it and the
    // ball of radius `depth` lies within the polytope, hence within D (less D's round-off).
    return finish(proven ? -depth + err : outside + err, epa_tol);
  };
  if (verts.size() < 4 ||
      !(abs((verts[1].w - verts[0].w).dot((verts[2].w - verts[0].w).cross(verts[3].w - verts[0].w))) >
        noise * noise * size)) {
    // D is flat in this precision around the origin: a contact with no measurable depth.
    for (const auto& d : axes) record_gap(d, support(d));
    faces.clear();
    return epa_witness();
  }
  if ((verts[1].w - verts[0].w).dot((verts[2].w - verts[0].w).cross(verts[3].w - verts[0].w)) < S(0)) {
    std::swap(verts[1], verts[2]);
  }

  const auto make_face = [&](int i, int j, int k) {
    const Vec3<S>& p0 = verts[static_cast<std::size_t>(i)].w;
    const Vec3<S> n_raw = (verts[static_cast<std::size_t>(j)].w - p0).cross(verts[static_cast<std::size_t>(k)].w - p0);
    const S len = n_raw.norm();
    detail::EpaFace<S> f{{i, j, k}, {-1, -1, -1}, Vec3<S>::Zero(), std::numeric_limits<U>::max(), true};
    if (len > S(0)) {
      f.normal = n_raw / len;
      f.distance = f.normal.dot(p0);
    }
    faces.push_back(f);
    reach.push_back(f.distance);
    return static_cast<int>(faces.size()) - 1;
  };
  // Outward faces of the positively oriented tetrahedron (0,1,2,3), and who is across each edge.
  make_face(0, 2, 1);
  make_face(0, 1, 3);
  make_face(0, 3, 2);
  make_face(1, 2, 3);
  // Who is across each edge of those four faces (edge k joins v[k] and v[k+1]).
  constexpr int tetra_adjacency[4][3] = {{2, 3, 1}, {0, 3, 2}, {1, 3, 0}, {0, 2, 1}};
  for (std::size_t f = 0; f < 4; ++f) {
    for (std::size_t k = 0; k < 3; ++k) faces[f].adj[k] = tetra_adjacency[f][k];
  }

  S depth_lower = S(0);  // distance from the origin to the polytope's boundary (polytope ⊂ D)
  constexpr std::size_t max_faces = 1 << 14;
  for (int e = 0; e < options.max_iterations * 4 && faces.size() < max_faces; ++e) {
    // Nearest live face: a plain scan of every face's distance (a removed face's is the largest
    // value). EPA's polytope has about twice as many faces as vertices, a few dozen for polytopes,
    // and the scan took 8–17 % off the whole signed distance against a binary heap of faces
    // (measured on cubes, 20-vertex polyhedra and cylinders).
    int best = -1;
    S nearest = std::numeric_limits<U>::max();
    for (std::size_t f = 0; f < reach.size(); ++f) {
      if (reach[f] < nearest) {
        nearest = reach[f];
        best = static_cast<int>(f);
      }
    }
    if (best < 0 || !(faces[static_cast<std::size_t>(best)].distance < std::numeric_limits<U>::max())) break;
    const detail::EpaFace<S> face = faces[static_cast<std::size_t>(best)];
    depth_lower = std::max<S>(S(0), face.distance);
    const auto w = support(face.normal);
    record_gap(face.normal, w);  // gap(n) = −h_D(n): minus an upper bound on the depth
    if (-best_gap - depth_lower <= epa_tol) break;
    if (face.normal.dot(w.w) - face.distance <= noise) break;  // nothing beyond the face in this precision
    // Flood from the nearest face over the faces that see the new point, so that the removed
    // region stays connected and the surface a closed manifold even where round-off makes it
    // slightly non-convex; its boundary is the horizon, walked in order.
    const int wi = static_cast<int>(verts.size());
    verts.push_back(w);
    const auto sees = [&](const detail::EpaFace<S>& f) {
      return f.normal.dot(w.w - verts[static_cast<std::size_t>(f.v[0])].w) > noise;
    };
    horizon.clear();
    faces[static_cast<std::size_t>(best)].alive = false;
    reach[static_cast<std::size_t>(best)] = std::numeric_limits<U>::max();
    stack.assign(1, best);
    while (!stack.empty()) {
      const int fi = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto& f = faces[static_cast<std::size_t>(fi)];
        const int gi = f.adj[static_cast<std::size_t>(k)];
        auto& g = faces[static_cast<std::size_t>(gi)];
        if (!g.alive) continue;  // removed too: an inner edge of the region
        if (sees(g)) {
          g.alive = false;
          reach[static_cast<std::size_t>(gi)] = std::numeric_limits<U>::max();
          stack.push_back(gi);
        } else {
          horizon.push_back({f.v[static_cast<std::size_t>(k)], f.v[static_cast<std::size_t>((k + 1) % 3)], gi});
        }
      }
    }
    const std::size_t first_new = faces.size();
    for (const auto& h : horizon) {
      const int nf = make_face(h.from, h.to, wi);
      auto& created = faces[static_cast<std::size_t>(nf)];
      created.adj[0] = h.outside;
      auto& outside = faces[static_cast<std::size_t>(h.outside)];
      for (int l = 0; l < 3; ++l) {
        if (outside.v[static_cast<std::size_t>(l)] == h.to &&
            outside.v[static_cast<std::size_t>((l + 1) % 3)] == h.from) {
          outside.adj[static_cast<std::size_t>(l)] = nf;
        }
      }
    }
    // New faces (from, to, w): across (to, w) is the new face starting at `to`, across (w, from)
    // the one ending at `from`. The horizon is a closed loop, so every `to` starts one new face.
    starting_at.resize(verts.size());
    for (std::size_t g = first_new; g < faces.size(); ++g)
      starting_at[static_cast<std::size_t>(faces[g].v[0])] = static_cast<int>(g);
    for (std::size_t f = first_new; f < faces.size(); ++f) {
      const int g = starting_at[static_cast<std::size_t>(faces[f].v[1])];
      faces[f].adj[1] = g;
      faces[static_cast<std::size_t>(g)].adj[2] = static_cast<int>(f);
    }
    ++out.iterations;
  }
  return epa_witness();
}

/// The separating plane of a signed-distance result in quasi-phi convention (A on ψ ≥ 0), with
/// μ midway between the bodies: quasi_phi with it equals the signed distance / 2.
template <ConvexShape A, ConvexShape B>
SeparatingPlane<scalar_of<A>> separating_plane(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                                               const Placement<scalar_of<A>>& pb,
                                               const SignedDistance<scalar_of<A>>& d) {
  using S = scalar_of<A>;
  const Vec3<S> n = -d.normal;  // from B towards A
  const S mu = (support_value(a, pa, Vec3<S>(-n)) - support_value(b, pb, n)) / S(2);
  return SeparatingPlane<S>::from_normal(n, mu);
}

}  // namespace phipack
