// Signed distance of two placed convex shapes — the certifier.
//
//   value > 0: the distance between A and B;  value < 0: minus the penetration depth (the
//   shortest translation that separates them);  value = 0: touching.
//
// Computed by GJK on the Minkowski difference D = A − B when apart, and by EPA when the
// interiors overlap, both written once against support functions. Every result carries bounds
// lower ≤ true signed distance ≤ upper that are proven by the computation itself, not estimated:
//   lower  = the gap of the best direction seen, min_B n·p − max_A n·p, which any unit n bounds
//            the signed distance from below;
//   upper  = |a − b| for the witness points when apart (a real pair of points), and −(distance
//            of the origin to the boundary of the EPA polytope ⊂ D) when overlapping.
// Up to round-off in evaluating the support functions, so a bound is trustworthy to a few ulps
// of the shapes' size. The status says whether the gap upper − lower reached the tolerance.
//
// The computation runs in a frame centred on A's translation, so shapes far from the origin
// lose no more digits than their distance from each other requires.
#pragma once

#include "phipack/phi/separating_plane.hpp"
#include "phipack/shapes/convex_shape.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace phipack {

enum class DistanceStatus {
  converged,        ///< upper − lower ≤ tolerance
  iteration_limit,  ///< stopped early; the bounds still hold
  degenerate,       ///< the iteration could not make progress in this precision; bounds hold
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
};

template <class S>
struct SignedDistance {
  S value;          ///< best estimate: the lower bound of the best direction seen (a value it really attains)
  S lower;          ///< proven: value ≥ lower
  S upper;          ///< proven: value ≤ upper
  Vec3<S> normal;   ///< unit direction from A towards B that attains `lower`
  Vec3<S> point_a;  ///< witness point on A (world frame)
  Vec3<S> point_b;  ///< witness point on B (world frame)
  DistanceStatus status;
  int iterations;
  S tolerance;  ///< absolute tolerance that was asked for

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

/// Minkowski difference of A and B in A's centred frame.
template <class SA, class SB, class S>
struct MinkowskiDifference {
  const SA& a;
  const Mat3<S>& ra;
  const SB& b;
  const Mat3<S>& rb;
  Vec3<S> tb;  // B's translation relative to A's

  SupportPair<S> operator()(const Vec3<S>& d) const {
    const Vec3<S> pa = ra * Vec3<S>(a.support(Vec3<S>(ra.transpose() * d)));
    const Vec3<S> pb = tb + rb * Vec3<S>(b.support(Vec3<S>(-(rb.transpose() * d))));
    return {Vec3<S>(pa - pb), pa, pb};
  }
};

/// Closest point to the origin of the hull of up to four points, by trying every face of the
/// simplex (at most 15) and keeping the nearest projection that falls inside its face. Slower
/// than Johnson's region tests but has no case analysis to get wrong. Returns the weights.
template <class S>
bool closest_on_simplex(const std::vector<SupportPair<S>>& simplex, Vec3<S>& closest, std::array<S, 4>& weights,
                        unsigned& used_mask) {
  const auto count = static_cast<unsigned>(simplex.size());
  bool found = false;
  S best = S(0);
  for (unsigned mask = 1; mask < (1u << count); ++mask) {
    std::array<int, 4> idx{};
    int m = 0;
    for (unsigned i = 0; i < count; ++i) {
      if (mask & (1u << i)) idx[static_cast<std::size_t>(m++)] = static_cast<int>(i);
    }
    const Vec3<S>& x0 = simplex[static_cast<std::size_t>(idx[0])].w;
    std::array<S, 4> lambda{};
    Vec3<S> v = x0;
    if (m == 1) {
      lambda[0] = S(1);
    } else {
      Eigen::Matrix<S, 3, Eigen::Dynamic> e(3, m - 1);
      for (int j = 1; j < m; ++j)
        e.col(j - 1) = simplex[static_cast<std::size_t>(idx[static_cast<std::size_t>(j)])].w - x0;
      const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> g = e.transpose() * e;
      const Eigen::Matrix<S, Eigen::Dynamic, 1> rhs = -(e.transpose() * x0);
      // A face whose points are (nearly) affinely dependent has no well-defined projection.
      S scale = S(1);
      for (int j = 0; j < m - 1; ++j) scale *= g(j, j);
      const S det = g.determinant();
      if (!(det > S(64) * S(epsilon<S>()) * scale)) continue;
      const Eigen::Matrix<S, Eigen::Dynamic, 1> mu = g.ldlt().solve(rhs);
      S sum = S(0);
      bool inside = true;
      for (int j = 0; j < m - 1; ++j) {
        lambda[static_cast<std::size_t>(j + 1)] = mu[j];
        sum += mu[j];
        inside = inside && mu[j] > S(0);
      }
      lambda[0] = S(1) - sum;
      if (!inside || !(lambda[0] > S(0))) continue;
      v = x0 + e * mu;
    }
    const S norm2 = v.squaredNorm();
    if (!found || norm2 < best) {
      found = true;
      best = norm2;
      closest = v;
      used_mask = mask;
      weights = {};
      for (int j = 0; j < m; ++j)
        weights[static_cast<std::size_t>(idx[static_cast<std::size_t>(j)])] = lambda[static_cast<std::size_t>(j)];
    }
  }
  return found;
}

/// Unit direction from the simplex's closest point v towards the origin. For a triangle it is the
/// triangle's normal, whose round-off does not grow as |v| → 0 the way that of −v/|v| does
/// (at |v| = 1e-9 of the size, −v/|v| is off by ~1e-7 rad; the normal keeps ~1e-16).
template <class S>
Vec3<S> towards_origin(const std::vector<SupportPair<S>>& simplex, const Vec3<S>& v) {
  if (simplex.size() == 3) {
    Vec3<S> n = (simplex[1].w - simplex[0].w).cross(simplex[2].w - simplex[0].w);
    const S len = n.norm();
    if (len > S(0)) {
      n /= len;
      return n.dot(simplex[0].w) > S(0) ? Vec3<S>(-n) : n;
    }
  }
  if (simplex.size() == 2) {
    // Keep the direction exactly perpendicular to the edge: its error along the edge would move
    // the support point to an end of the edge and cost (error) × (half the edge) in the gap.
    const Vec3<S> e = (simplex[1].w - simplex[0].w).normalized();
    Vec3<S> n = -v;
    n -= e * e.dot(n);
    if (n.norm() > S(0)) return n.normalized();
  }
  return -v.normalized();
}

template <class S>
struct EpaFace {
  std::array<int, 3> v;
  Vec3<S> normal;
  S distance;
  bool alive;
};

}  // namespace detail

template <ConvexShape A, ConvexShape B>
SignedDistance<scalar_of<A>> signed_distance(const A& a, const Placement<scalar_of<A>>& pa, const B& b,
                                             const Placement<scalar_of<A>>& pb,
                                             const SignedDistanceOptions<scalar_of<A>>& options = {}) {
  using S = scalar_of<A>;
  using std::abs;
  using std::sqrt;
  detail::require_finite(pa.translation, "placement of A");
  detail::require_finite(pb.translation, "placement of B");
  detail::require_finite(pa.rotation, "rotation of A");
  detail::require_finite(pb.rotation, "rotation of B");

  const Vec3<S> origin_a = pa.translation;
  const detail::MinkowskiDifference<A, B, S> support{a, pa.rotation, b, pb.rotation,
                                                     Vec3<S>(pb.translation - pa.translation)};
  const S size = S(a.bounding_radius()) + S(b.bounding_radius());
  const S rel = options.relative_tolerance > S(0) ? options.relative_tolerance : default_relative_tolerance<S>();
  const S tol = rel * size;
  // Round-off floor of one support evaluation in this frame: below it no test is meaningful.
  const S noise = S(16) * S(epsilon<S>()) * (size + support.tb.norm());

  SignedDistance<S> out{};
  out.tolerance = tol;
  out.status = DistanceStatus::iteration_limit;
  S best_gap = -std::numeric_limits<detail::underlying_t<S>>::max();
  Vec3<S> best_normal = Vec3<S>::UnitX();
  const auto record_gap = [&](const Vec3<S>& n_unit, const detail::SupportPair<S>& w) {
    // gap(n) = −h_D(n) for D = A − B; w is D's support point in direction n.
    const S gap = -n_unit.dot(w.w);
    if (gap > best_gap) {
      best_gap = gap;
      best_normal = n_unit;
    }
  };

  // ---- GJK: distance of the origin to D.
  std::vector<detail::SupportPair<S>> simplex;
  simplex.reserve(4);
  // Start from D's extreme point towards B's centre: a point of D usually close to the origin.
  simplex.push_back(support(support.tb.squaredNorm() > S(0) ? support.tb : Vec3<S>(Vec3<S>::UnitX())));
  Vec3<S> v = simplex.front().w;
  std::array<S, 4> weights{S(1)};
  bool overlap = false;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    const S vnorm = v.norm();
    if (!(vnorm > noise)) {
      overlap = true;
      break;
    }
    const Vec3<S> dir = detail::towards_origin(simplex, v);  // as a normal from A to B it is −v̂
    const auto w = support(dir);
    record_gap(dir, w);
    // |v| − (v̂·w) is the duality gap of this step.
    if (vnorm - best_gap <= tol) {
      out.status = DistanceStatus::converged;
      break;
    }
    bool repeated = false;
    for (const auto& s : simplex) repeated = repeated || (s.w - w.w).squaredNorm() <= noise * noise;
    if (repeated) {
      out.status = vnorm - best_gap <= S(4) * tol ? DistanceStatus::converged : DistanceStatus::degenerate;
      break;
    }
    simplex.push_back(w);
    Vec3<S> closest;
    unsigned mask = 0;
    if (!detail::closest_on_simplex(simplex, closest, weights, mask)) {
      simplex.pop_back();
      out.status = DistanceStatus::degenerate;
      break;
    }
    std::vector<detail::SupportPair<S>> kept;
    std::array<S, 4> kept_weights{};
    for (std::size_t i = 0; i < simplex.size(); ++i) {
      if (mask & (1u << i)) {
        kept_weights[kept.size()] = weights[i];
        kept.push_back(simplex[i]);
      }
    }
    simplex = std::move(kept);
    weights = kept_weights;
    if (simplex.size() == 4) {  // the origin is inside the tetrahedron
      overlap = true;
      v = closest;
      break;
    }
    if (!(closest.squaredNorm() < v.squaredNorm())) {  // no progress: round-off has won
      v = closest;
      out.status = DistanceStatus::degenerate;
      break;
    }
    v = closest;
  }

  if (!overlap) {
    // The dual bound at the final closest point, whatever ended the iteration.
    if (v.norm() > S(0)) {
      const Vec3<S> dir = detail::towards_origin(simplex, v);
      record_gap(dir, support(dir));
    }
    Vec3<S> wa = Vec3<S>::Zero(), wb = Vec3<S>::Zero();
    if (simplex.empty()) {
      const auto w = support(Vec3<S>(-v));
      wa = w.a;
      wb = w.b;
    }
    for (std::size_t i = 0; i < simplex.size(); ++i) {
      wa += weights[i] * simplex[i].a;
      wb += weights[i] * simplex[i].b;
    }
    out.point_a = origin_a + wa;
    out.point_b = origin_a + wb;
    out.upper = (wa - wb).norm();
    out.lower = best_gap;
    out.value = best_gap;
    out.normal = best_normal;
    out.iterations = it + 1;
    return out;
  }

  // ---- EPA: the origin is in D (or within round-off of its boundary).
  std::vector<detail::SupportPair<S>> verts(simplex.begin(), simplex.end());
  // Grow a lower-dimensional simplex into a tetrahedron with support points in fresh directions.
  const auto add_if_new = [&](const Vec3<S>& d) {
    const auto w = support(d);
    for (const auto& s : verts) {
      if ((s.w - w.w).squaredNorm() <= noise * noise) return false;
    }
    verts.push_back(w);
    return true;
  };
  if (verts.empty()) add_if_new(Vec3<S>::UnitX());
  const std::array<Vec3<S>, 6> axes{Vec3<S>::UnitX(),           Vec3<S>(-Vec3<S>::UnitX()), Vec3<S>::UnitY(),
                                    Vec3<S>(-Vec3<S>::UnitY()), Vec3<S>::UnitZ(),           Vec3<S>(-Vec3<S>::UnitZ())};
  for (std::size_t k = 0; verts.size() == 1 && k < axes.size(); ++k) add_if_new(axes[k]);
  if (verts.size() == 2) {
    const Vec3<S> d = (verts[1].w - verts[0].w).normalized();
    Vec3<S> perp = d.unitOrthogonal();
    for (int k = 0; k < 6 && verts.size() == 2; ++k) {
      const Eigen::AngleAxis<S> turn(S(k) * S(std::numbers::pi_v<detail::underlying_t<S>>) / S(3), d);
      const Vec3<S> dir = turn * perp;
      const Vec3<S> cand = support(dir).w;
      if (d.cross(cand - verts[0].w).norm() > noise) add_if_new(dir);
    }
  }
  if (verts.size() == 3) {
    const Vec3<S> n = (verts[1].w - verts[0].w).cross(verts[2].w - verts[0].w).normalized();
    if (!add_if_new(n) || abs(n.dot(verts[3].w - verts[0].w)) <= noise) {
      if (verts.size() == 4) verts.pop_back();
      add_if_new(Vec3<S>(-n));
    }
  }
  out.iterations = it + 1;
  const auto witness_from = [&](const Vec3<S>& n_unit, S depth_lower) {
    out.lower = best_gap;
    out.upper = -depth_lower;
    out.value = best_gap;
    out.normal = best_normal;
    const auto w = support(Vec3<S>(n_unit));
    out.point_a = origin_a + w.a;
    out.point_b = origin_a + w.b;
  };
  if (verts.size() < 4) {  // D is flat in this precision: a contact with no measurable depth
    record_gap(Vec3<S>::UnitX(), support(Vec3<S>::UnitX()));
    witness_from(best_normal, S(0));
    out.upper = std::max<S>(out.upper, noise);
    out.status = DistanceStatus::degenerate;
    return out;
  }
  if ((verts[1].w - verts[0].w).dot((verts[2].w - verts[0].w).cross(verts[3].w - verts[0].w)) < S(0))
    std::swap(verts[1], verts[2]);

  // The polytope's faces with a map from each directed edge to its face, so that the faces a new
  // point sees are found by flooding from the nearest face: the removed region stays connected and
  // the surface stays a closed manifold even where round-off makes it slightly non-convex.
  std::vector<detail::EpaFace<S>> faces;
  std::unordered_map<std::uint64_t, int> edge_face;
  const auto edge_key = [](int i, int j) { return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(j); };
  const auto make_face = [&](int i, int j, int k) {
    const Vec3<S>& p0 = verts[static_cast<std::size_t>(i)].w;
    const Vec3<S> n_raw = (verts[static_cast<std::size_t>(j)].w - p0).cross(verts[static_cast<std::size_t>(k)].w - p0);
    const S len = n_raw.norm();
    detail::EpaFace<S> f{{i, j, k}, Vec3<S>::Zero(), std::numeric_limits<detail::underlying_t<S>>::max(), true};
    if (len > S(0)) {
      f.normal = n_raw / len;
      f.distance = f.normal.dot(p0);
    }
    const int index = static_cast<int>(faces.size());
    faces.push_back(f);
    edge_face[edge_key(i, j)] = index;
    edge_face[edge_key(j, k)] = index;
    edge_face[edge_key(k, i)] = index;
  };
  // Outward orientation for a positively oriented tetrahedron (0,1,2,3).
  make_face(0, 2, 1);
  make_face(0, 1, 3);
  make_face(0, 3, 2);
  make_face(1, 2, 3);

  S depth_lower = S(0);  // distance from the origin to the polytope's boundary (polytope ⊂ D)
  out.status = DistanceStatus::iteration_limit;
  constexpr std::size_t max_faces = 1 << 14;
  std::vector<int> stack;
  std::vector<std::pair<int, int>> horizon;
  for (int e = 0; e < options.max_iterations * 4 && faces.size() < max_faces; ++e) {
    int best = -1;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (faces[f].alive && (best < 0 || faces[f].distance < faces[static_cast<std::size_t>(best)].distance))
        best = static_cast<int>(f);
    }
    if (best < 0 ||
        !(faces[static_cast<std::size_t>(best)].distance < std::numeric_limits<detail::underlying_t<S>>::max())) {
      out.status = DistanceStatus::degenerate;
      break;
    }
    const detail::EpaFace<S> face = faces[static_cast<std::size_t>(best)];
    depth_lower = std::max<S>(S(0), face.distance);
    const auto w = support(face.normal);
    record_gap(face.normal, w);  // gap(n) = −h_D(n): minus an upper bound on the depth
    if (-best_gap - depth_lower <= tol) {
      out.status = DistanceStatus::converged;
      break;
    }
    if (face.normal.dot(w.w) - face.distance <= noise) {  // no point beyond the face in this precision
      out.status = DistanceStatus::degenerate;
      break;
    }
    const int wi = static_cast<int>(verts.size());
    verts.push_back(w);
    const auto sees = [&](const detail::EpaFace<S>& f) {
      return f.normal.dot(w.w - verts[static_cast<std::size_t>(f.v[0])].w) > noise;
    };
    horizon.clear();
    stack.assign(1, best);
    faces[static_cast<std::size_t>(best)].alive = false;
    while (!stack.empty()) {
      const auto f = faces[static_cast<std::size_t>(stack.back())];
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int i = f.v[static_cast<std::size_t>(k)], j = f.v[static_cast<std::size_t>((k + 1) % 3)];
        edge_face.erase(edge_key(i, j));
        const auto other = edge_face.find(edge_key(j, i));
        if (other == edge_face.end()) continue;  // the neighbour was removed already
        auto& g = faces[static_cast<std::size_t>(other->second)];
        if (!g.alive) continue;  // also being removed: an inner edge of the region
        if (sees(g)) {
          g.alive = false;
          stack.push_back(other->second);
        } else {
          horizon.emplace_back(i, j);
        }
      }
    }
    for (const auto& [i, j] : horizon) make_face(i, j, wi);
    ++out.iterations;
  }
  witness_from(best_normal, depth_lower);
  return out;
}

/// The separating plane of a signed-distance result in quasi-phi convention (A on ψ ≥ 0), with
/// μ midway between the bodies: quasi_phi with it equals the signed distance's lower bound / 2.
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
