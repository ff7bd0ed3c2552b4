// GJK (Gilbert, Johnson and Keerthi 1988) on the Minkowski difference D = A − B: the distance of
// the origin to D, as a shrinking simplex of D's support points whose closest point to the origin
// v falls towards D's nearest point. The stage ends on one of
//   converged   |v| − best gap ≤ tol (the duality gap: |v| bounds the distance from above, the
//               gap along the last direction from below);
//   enclosed    the origin is within round-off of D or inside the simplex (EPA takes over);
//   stalled     no new support point, or no progress, in this precision.
// A stalled face contact is then completed to a triangle (complete_face), since the direction
// −v̂ is poorly conditioned as |v| → 0 and a face's normal is not.
#pragma once

#include "phipack/distance/detail/minkowski.hpp"
#include "phipack/distance/stages.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace phipack::detail {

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
/// w + Σ μ_j (p_j − w), with μ from the differences d_j = p_j − w (differences, not raw dot
/// products, so nothing cancels when the simplex is far from the origin): a projection on an edge,
/// cross products on a triangle, Cramer's rule on the tetrahedron; the |d_j|² only scale the tests
/// for degenerate faces. The nearest projection that falls inside its face wins; {w} always does.
template <class S>
void reduce_to_closest(Simplex<S>& s, Vec3<S>& closest) {
  using std::abs;
  using std::sqrt;
  using Index = std::size_t;
  const Index others = Index(s.size - 1);
  const Vec3<S> w = s.p[others].w;
  std::array<Vec3<S>, 3> d;
  std::array<S, 3> b{};
  std::array<S, 3> dd{};  // |d_j|²: the scale that the degeneracy tests compare against
  for (Index j = 0; j < others; ++j) {
    d[j] = s.p[j].w - w;
    b[j] = w.dot(d[j]);
    dd[j] = d[j].dot(d[j]);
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
    std::array<Index, 3> idx{};
    Index m = 0;
    for (Index j = 0; j < others; ++j)
      if (mask & (1u << j)) idx[m++] = j;
    const auto G = [&](Index r) { return dd[idx[r]]; };
    const auto D = [&](Index r) -> const Vec3<S>& { return d[idx[r]]; };
    std::array<S, 3> mu{};
    if (m == 1) {
      if (!(G(0) > S(0))) continue;
      mu[0] = -b[idx[0]] / G(0);
    } else if (m == 2) {
      // The origin's projection onto the triangle's plane, by cross products rather than normal
      // equations: those square the conditioning, and a sliver (two close support points of a
      // round shape) would look degenerate long before it is.
      const Vec3<S>& d0 = D(0);
      const Vec3<S>& d1 = D(1);
      const Vec3<S> n = d0.cross(d1);
      const S nn = n.squaredNorm();
      if (!(nn > tiny * tiny * G(0) * G(1))) continue;
      mu[0] = (-w).cross(d1).dot(n) / nn;
      mu[1] = d0.cross(-w).dot(n) / nn;
    } else {
      // Cramer's rule on the 3×3 system itself (not its normal equations): the tetrahedron that a
      // support point beyond a triangle makes is thin when the contact is close, and the normal
      // equations' determinant is the square of its volume.
      const Vec3<S>& d0 = D(0);
      const Vec3<S>& d1 = D(1);
      const Vec3<S>& d2 = D(2);
      const S det = d0.dot(d1.cross(d2));
      if (!(abs(det) > tiny * sqrt(G(0) * G(1) * G(2)))) continue;
      const Vec3<S> q = -w;
      mu[0] = q.dot(d1.cross(d2)) / det;
      mu[1] = d0.dot(q.cross(d2)) / det;
      mu[2] = d0.dot(d1.cross(q)) / det;
    }
    S sum = S(0);
    bool inside = true;
    Vec3<S> point = w;
    for (Index r = 0; r < m; ++r) {
      inside = inside && mu[r] > S(0);
      sum += mu[r];
      point += mu[r] * d[idx[r]];
    }
    if (!inside || !(sum < S(1))) continue;
    const S norm2 = point.squaredNorm();
    if (norm2 < best || (step == 0)) {
      best = norm2;
      best_mask = mask;
      closest = point;
      best_mu = {};
      for (Index r = 0; r < m; ++r) best_mu[idx[r]] = mu[r];
      if (step == 0) break;
    }
  }
  // Compact in place: kept points only move down; w goes last.
  Index kept = 0;
  S sum = S(0);
  for (Index j = 0; j < others; ++j) {
    if (best_mask & (1u << j)) {
      if (kept != j) s.p[kept] = s.p[j];
      s.weight[kept++] = best_mu[j];
      sum += best_mu[j];
    }
  }
  if (kept != others) s.p[kept] = s.p[others];
  s.weight[kept++] = S(1) - sum;
  s.size = int(kept);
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
struct GjkResult {
  Simplex<S> simplex;  ///< the final simplex, with the weights of its closest point
  Vec3<S> v;           ///< closest point of the simplex to the origin: a point of D
  bool enclosed = false;
  bool converged = false;
  int iterations = 0;
  GjkStop stop = GjkStop::iteration_limit;
};

/// GJK from D's support point along `start`. Every direction tried is recorded in `gaps`.
/// `noise` is the round-off floor of one support evaluation; `tol` the tolerance on the duality gap.
/// A yes/no question stops early: once a gap exceeds `stop_above` (apart by that much), or once
/// |v| falls below `stop_below` (no farther apart than that).
template <class Support, class S>
GjkResult<S> gjk(const Support& support, const Vec3<S>& start, S noise, S tol, int max_iterations, BestGap<S>& gaps,
                 S stop_above = std::numeric_limits<underlying_t<S>>::max(),
                 S stop_below = -std::numeric_limits<underlying_t<S>>::max()) {
  GjkResult<S> out;
  // Two simplices in turn: the next is grown from the current one's points alone (not all four
  // slots), and the current one stays for a step that makes no progress.
  std::array<Simplex<S>, 2> simplices;
  std::size_t now = 0;
  simplices[0].p[0] = support(start.squaredNorm() > S(0) ? start : Vec3<S>(Vec3<S>::UnitX()));
  simplices[0].weight[0] = S(1);
  simplices[0].size = 1;
  Vec3<S>& v = out.v;
  v = simplices[0].p[0].w;
  int it = 0;
  for (; it < max_iterations; ++it) {
    const Simplex<S>& simplex = simplices[now];
    const S vnorm = v.norm();
    if (!(vnorm > noise)) {
      out.enclosed = true;
      out.stop = GjkStop::enclosed;
      break;
    }
    if (vnorm < stop_below) {
      out.stop = GjkStop::answered;
      break;
    }
    const Vec3<S> dir = towards_origin(simplex, v);  // as a normal from A to B: −v̂
    const auto w = support(dir);
    gaps.record(dir, w);
    if (gaps.gap > stop_above) {
      out.stop = GjkStop::answered;
      break;
    }
    if (vnorm - gaps.gap <= tol) {  // |v| − gap is the duality gap
      out.converged = true;
      out.stop = GjkStop::converged;
      break;
    }
    bool repeated = false;
    for (std::size_t i = 0; i < std::size_t(simplex.size); ++i)
      repeated = repeated || (simplex.p[i].w - w.w).squaredNorm() <= noise * noise;
    if (repeated) {  // no new support point in this precision
      out.stop = GjkStop::repeated_support;
      break;
    }
    Simplex<S>& grown = simplices[1 - now];
    for (std::size_t i = 0; i < std::size_t(simplex.size); ++i) grown.p[i] = simplex.p[i];
    grown.size = simplex.size;
    grown.p[std::size_t(grown.size++)] = w;
    Vec3<S> closest;
    reduce_to_closest(grown, closest);
    if (grown.size == 4) {  // the origin is inside the tetrahedron
      now = 1 - now;
      out.enclosed = true;
      out.stop = GjkStop::enclosed;
      break;
    }
    if (!(closest.squaredNorm() < v.squaredNorm())) {  // no progress: round-off has won
      out.stop = GjkStop::no_progress;
      break;
    }
    now = 1 - now;
    v = closest;
  }
  out.simplex = simplices[now];
  out.iterations = it + 1;
  return out;
}

/// After a stalled GJK: the dual bound at the final closest point, and, when the simplex is less
/// than a triangle, the normal of the face of D that it stalled on. GJK stalls without a triangle
/// when the support points repeat: at a face-to-face contact (cubes, caps) the ties on the face
/// hand back a vertex it already has. Its direction is then −v̂, whose round-off grows as 1/|v|
/// (1e-4 rad at |v| = 1e-12), and the gap along it is off by that much times the face's width.
/// Support points along slightly tilted directions lie on the same face of D; any three of them
/// give the face's normal to round-off, and the gap along it is the distance.
template <class Support, class S>
void complete_face(const Support& support, const GjkResult<S>& g, S noise, BestGap<S>& gaps) {
  const auto& simplex = g.simplex;
  const Vec3<S> dir = towards_origin(simplex, g.v);
  gaps.record(dir, support(dir));
  if (simplex.size >= 3) return;
  std::array<Vec3<S>, 3> corner;
  std::size_t have = 0;
  for (std::size_t i = 0; i < std::size_t(simplex.size); ++i) corner[have++] = simplex.p[i].w;
  const Vec3<S> t1 = dir.unitOrthogonal(), t2 = dir.cross(t1);
  const S tilt = S(1e-3);
  const std::array<Vec3<S>, 4> tilts{t1, Vec3<S>(-t1), t2, Vec3<S>(-t2)};
  for (std::size_t k = 0; k < tilts.size() && have < 3; ++k) {
    const Vec3<S> w = support(Vec3<S>((dir + tilt * tilts[k]).normalized())).w;
    bool fresh = true;
    for (std::size_t i = 0; i < have; ++i) fresh = fresh && (w - corner[i]).norm() > noise;
    if (fresh && have == 2 &&
        !((corner[1] - corner[0]).cross(w - corner[0]).norm() > noise * (corner[1] - corner[0]).norm()))
      fresh = false;  // on the line of the first two: no normal from it
    if (fresh) corner[have++] = w;
  }
  if (have < 3) return;
  Vec3<S> n = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
  if (!(n.norm() > S(0))) return;
  n.normalize();
  if (n.dot(dir) < S(0)) n = -n;  // the side the origin is on
  gaps.record(n, support(n));
}

}  // namespace phipack::detail
