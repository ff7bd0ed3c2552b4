// EPA (the expanding polytope algorithm, van den Bergen 2001) on the Minkowski difference
// D = A − B once GJK has found the origin inside it: a closed polytope of D's support points
// around the origin, expanded at its face nearest the origin until that face lies on D's
// boundary. Two stages:
//   epa_seed    grows GJK's simplex into a positively oriented tetrahedron with its four
//               outward faces, or reports D flat about the origin (a contact of no measurable
//               depth);
//   epa_expand  expands it; every face normal tried is recorded as a direction, and the polytope
//               is left closed and consistently oriented for the certificate (prove_overlap).
//
// Round-off can make the faces that see a new point a region whose boundary is not one simple
// loop (thin differences: needles, discs). Such an expansion is undone before any face is added,
// and EPA stops there: the polytope stays the closed one of the step before, every adjacency a
// valid face index.
#pragma once

#include "phipack/distance/detail/gjk.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace phipack::detail {

template <class S>
struct EpaFace {
  std::array<int, 3> v;    ///< vertices, counter-clockwise seen from outside
  std::array<int, 3> adj;  ///< face across edge (v[k], v[k+1])
  Vec3<S> normal;
  S distance;
  bool alive;
};

struct HorizonEdge {
  int from, to, outside;
};

/// True when the horizon edges (from → to) form one simple closed loop: every vertex starts at
/// most one edge, and following the edges from the first visits all of them before returning.
/// Uses `starting_at` (at least as long as the vertex count) as scratch: afterwards it maps each
/// horizon vertex to the edge that starts there.
inline bool horizon_is_simple_loop(const std::vector<HorizonEdge>& horizon, std::vector<int>& starting_at) {
  if (horizon.size() < 3) return false;
  for (const auto& h : horizon) {
    starting_at[static_cast<std::size_t>(h.from)] = -1;
    starting_at[static_cast<std::size_t>(h.to)] = -1;
  }
  for (std::size_t i = 0; i < horizon.size(); ++i) {
    int& slot = starting_at[static_cast<std::size_t>(horizon[i].from)];
    if (slot != -1) return false;  // a vertex the region's boundary passes twice
    slot = static_cast<int>(i);
  }
  int at = 0;
  for (std::size_t step = 1; step < horizon.size(); ++step) {
    at = starting_at[static_cast<std::size_t>(horizon[static_cast<std::size_t>(at)].to)];
    if (at <= 0) return false;  // an open chain, or a loop shorter than the horizon
  }
  return starting_at[static_cast<std::size_t>(horizon[static_cast<std::size_t>(at)].to)] == 0;
}

/// The polytope and the scratch of its expansion. Kept per thread by the caller, so that
/// repeated calls allocate nothing.
template <class S>
struct EpaPolytope {
  std::vector<SupportPair<S>> verts;
  std::vector<EpaFace<S>> faces;
  std::vector<int> stack;
  std::vector<HorizonEdge> horizon;
  std::vector<S> reach;          ///< each face's distance from the origin, the largest value once removed
  std::vector<int> starting_at;  ///< new face (or horizon edge) starting at each vertex, within one expansion
  std::vector<int> removed;      ///< the faces one expansion removes, to undo it

  int add_face(int i, int j, int k) {
    using U = underlying_t<S>;
    const Vec3<S>& p0 = verts[static_cast<std::size_t>(i)].w;
    const Vec3<S> n_raw = (verts[static_cast<std::size_t>(j)].w - p0).cross(verts[static_cast<std::size_t>(k)].w - p0);
    const S len = n_raw.norm();
    EpaFace<S> f{{i, j, k}, {-1, -1, -1}, Vec3<S>::Zero(), std::numeric_limits<U>::max(), true};
    if (len > S(0)) {
      f.normal = n_raw / len;
      f.distance = f.normal.dot(p0);
    }
    faces.push_back(f);
    reach.push_back(f.distance);
    return static_cast<int>(faces.size()) - 1;
  }

  /// Adds support point `w` and removes the faces that see it: a flood from face `best` (which
  /// sees it), so that the removed region stays connected and the surface a closed manifold even
  /// where round-off makes it slightly non-convex; its boundary is left in `horizon`, walked in
  /// order. Returns false, with nothing changed, when that boundary is not one simple loop.
  template <class Point>
  bool remove_visible(int best, const Point& w, S noise) {
    using U = underlying_t<S>;
    const auto valid = [&](int f) { return f >= 0 && static_cast<std::size_t>(f) < faces.size(); };
    const auto sees = [&](const EpaFace<S>& f) {
      return f.normal.dot(w.w - verts[static_cast<std::size_t>(f.v[0])].w) > noise;
    };
    verts.push_back(w);
    horizon.clear();
    removed.assign(1, best);
    faces[static_cast<std::size_t>(best)].alive = false;
    reach[static_cast<std::size_t>(best)] = std::numeric_limits<U>::max();
    stack.assign(1, best);
    bool closed = true;
    while (!stack.empty() && closed) {
      const int fi = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const auto& f = faces[static_cast<std::size_t>(fi)];
        const int gi = f.adj[static_cast<std::size_t>(k)];
        if (!valid(gi)) {  // cannot happen on a closed polytope; never index with it
          closed = false;
          break;
        }
        auto& g = faces[static_cast<std::size_t>(gi)];
        if (!g.alive) continue;  // removed too: an inner edge of the region
        if (sees(g)) {
          g.alive = false;
          reach[static_cast<std::size_t>(gi)] = std::numeric_limits<U>::max();
          stack.push_back(gi);
          removed.push_back(gi);
        } else {
          horizon.push_back({f.v[static_cast<std::size_t>(k)], f.v[static_cast<std::size_t>((k + 1) % 3)], gi});
        }
      }
    }
    starting_at.resize(verts.size());
    if (closed && horizon_is_simple_loop(horizon, starting_at)) return true;
    // Undo: the polytope of the step before is closed and its faces all valid.
    for (const int f : removed) {
      faces[static_cast<std::size_t>(f)].alive = true;
      reach[static_cast<std::size_t>(f)] = faces[static_cast<std::size_t>(f)].distance;
    }
    verts.pop_back();
    return false;
  }

  /// Closes the hole that remove_visible left with a fan of new faces (from, to, w) about the
  /// last vertex w, one per horizon edge, and their adjacency: across (from, to) the face outside
  /// the horizon, across (to, w) the new face starting at `to`, across (w, from) the one ending at
  /// `from` (the horizon is one simple loop, so every `to` starts one new face).
  void stitch_horizon() {
    const int wi = static_cast<int>(verts.size()) - 1;
    const std::size_t first_new = faces.size();
    for (const auto& h : horizon) {
      const int nf = add_face(h.from, h.to, wi);
      faces[static_cast<std::size_t>(nf)].adj[0] = h.outside;
      auto& outside = faces[static_cast<std::size_t>(h.outside)];
      for (int l = 0; l < 3; ++l) {
        if (outside.v[static_cast<std::size_t>(l)] == h.to &&
            outside.v[static_cast<std::size_t>((l + 1) % 3)] == h.from) {
          outside.adj[static_cast<std::size_t>(l)] = nf;
        }
      }
    }
    for (std::size_t g = first_new; g < faces.size(); ++g)
      starting_at[static_cast<std::size_t>(faces[g].v[0])] = static_cast<int>(g);
    for (std::size_t f = first_new; f < faces.size(); ++f) {
      const int g = starting_at[static_cast<std::size_t>(faces[f].v[1])];
      faces[f].adj[1] = g;
      faces[static_cast<std::size_t>(g)].adj[2] = static_cast<int>(f);
    }
  }
};

/// The directions tried when a simplex must be grown: the axes.
template <class S>
std::array<Vec3<S>, 6> axis_directions() {
  return {Vec3<S>::UnitX(),           Vec3<S>(-Vec3<S>::UnitX()), Vec3<S>::UnitY(),
          Vec3<S>(-Vec3<S>::UnitY()), Vec3<S>::UnitZ(),           Vec3<S>(-Vec3<S>::UnitZ())};
}

/// Grows GJK's simplex into a tetrahedron with support points in fresh directions and builds its
/// four outward faces. Returns false when D is flat about the origin in this precision (the
/// polytope is then left without faces).
template <class Support, class S>
bool epa_seed(const Support& support, const Simplex<S>& simplex, S noise, S size, EpaPolytope<S>& poly) {
  using U = underlying_t<S>;
  using std::abs;
  auto& verts = poly.verts;
  verts.assign(simplex.p.begin(), simplex.p.begin() + simplex.size);
  poly.faces.clear();
  poly.reach.clear();
  const auto add_if_new = [&](const Vec3<S>& d) {
    const auto w = support(d);
    for (const auto& s : verts) {
      if ((s.w - w.w).squaredNorm() <= noise * noise) return false;
    }
    verts.push_back(w);
    return true;
  };
  const auto axes = axis_directions<S>();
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
  const auto volume = [&] {
    return (verts[1].w - verts[0].w).dot((verts[2].w - verts[0].w).cross(verts[3].w - verts[0].w));
  };
  if (verts.size() < 4 || !(abs(volume()) > noise * noise * size)) return false;
  if (volume() < S(0)) std::swap(verts[1], verts[2]);
  // Outward faces of the positively oriented tetrahedron (0,1,2,3), and who is across each edge
  // (edge k joins v[k] and v[k+1]).
  poly.add_face(0, 2, 1);
  poly.add_face(0, 1, 3);
  poly.add_face(0, 3, 2);
  poly.add_face(1, 2, 3);
  constexpr int tetra_adjacency[4][3] = {{2, 3, 1}, {0, 3, 2}, {1, 3, 0}, {0, 2, 1}};
  for (std::size_t f = 0; f < 4; ++f) {
    for (std::size_t k = 0; k < 3; ++k) poly.faces[f].adj[k] = tetra_adjacency[f][k];
  }
  return true;
}

template <class S>
struct EpaResult {
  S depth_lower = S(0);  ///< distance from the origin to the nearest face (unproven: the certificate proves it)
  int expansions = 0;
  EpaStop stop = EpaStop::iteration_limit;
};

/// Expands the seeded polytope at its nearest face until the depth is known within `tol`, or
/// within `loose_tol` once the depth is clear of it (round shapes converge linearly; a shallower
/// overlap goes on to `tol`, or its sign would be left to the certificate's round-off: an
/// inscribed polytope's faces sag below the surface by about the width). Stops as well when the
/// support along the nearest face's normal is within `noise` of the face.
template <class Support, class S>
EpaResult<S> epa_expand(const Support& support, EpaPolytope<S>& poly, S noise, S tol, S loose_tol, int max_expansions,
                        BestGap<S>& gaps) {
  using U = underlying_t<S>;
  auto& faces = poly.faces;
  auto& reach = poly.reach;
  EpaResult<S> out;
  constexpr std::size_t max_faces = 1 << 14;
  for (int e = 0;; ++e) {
    if (e >= max_expansions) {
      out.stop = EpaStop::iteration_limit;
      break;
    }
    if (faces.size() >= max_faces) {
      out.stop = EpaStop::face_limit;
      break;
    }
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
    if (best < 0 || !(faces[static_cast<std::size_t>(best)].distance < std::numeric_limits<U>::max())) {
      out.stop = EpaStop::no_face;
      break;
    }
    const EpaFace<S> face = faces[static_cast<std::size_t>(best)];
    out.depth_lower = std::max<S>(S(0), face.distance);
    const auto w = support(face.normal);
    gaps.record(face.normal, w);  // gap(n) = −h_D(n): minus an upper bound on the depth
    const S width = -gaps.gap - out.depth_lower;
    if (width <= tol || (width <= loose_tol && out.depth_lower > width)) {
      out.stop = EpaStop::converged;
      break;
    }
    if (face.normal.dot(w.w) - face.distance <= noise) {  // nothing beyond the face in this precision
      out.stop = EpaStop::no_progress;
      break;
    }
    if (!poly.remove_visible(best, w, noise)) {
      out.stop = EpaStop::broken_horizon;
      break;
    }
    poly.stitch_horizon();
    ++out.expansions;
  }
  return out;
}

}  // namespace phipack::detail
