// The a-posteriori proof of the signed distance's bounds (distance/signed_distance.hpp): what can be
// proven about A and B from points and directions that GJK and EPA found, whatever their own
// conclusions were. Every bound here carries a bound on its round-off.
//
//   local_support_value   h_K(d), with every vertex of a polytope scanned (the proof of a lower
//                         bound may not rest on a local climb), and scanned_gap, the gap of a
//                         pair along a direction from those values;
//   closest_on_triangle   a point of a triangle of points of D = A − B: a point of D;
//   prove_overlap         the radius of a ball about the origin inside a closed, consistently
//                         oriented polytope of points of D (EPA's), or the distance to its faces
//                         that do not prove it.
#pragma once

#include "phipack/core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace phipack::detail {

/// Shapes that list their vertices (polytopes): their support values can be proven by a scan.
template <class Shape>
concept VertexList = requires(const Shape& shape) {
  shape.vertices().size();
  shape.vertices().front().dot(shape.vertices().front());
};

/// h_K(d) in K's local frame. For a polytope every vertex is scanned: the climb that GJK and EPA
/// use is a local search, and a certificate may not rest on it; other shapes' support functions
/// are closed forms.
template <class Shape, class S>
S local_support_value(const Shape& shape, const Vec3<S>& d) {
  if constexpr (requires {
                  Shape::scan_limit;
                  shape.support_value(d);
                }) {
    // phipack's polyhedra scan every vertex themselves below scan_limit (four lanes at a time).
    if (shape.vertices().size() <= Shape::scan_limit) return shape.support_value(d);
  }
  if constexpr (VertexList<Shape>) {
    S h = -std::numeric_limits<underlying_t<S>>::infinity();
    for (const auto& v : shape.vertices()) h = std::max<S>(h, d.dot(v));
    return h;
  } else {
    return d.dot(shape.support(d));
  }
}

/// The round-off model of a pair in A's centred frame: `noise` bounds the error of one support
/// evaluation (below it no test is meaningful), `err` twice that plus the rounding of subtracting
/// the inflation radii; every proven bound is shifted by `err`.
template <class S>
struct RoundOff {
  S noise;
  S err;
};

/// `size`: the pair's size (sum of bounding radii); `offset`: |t_B − t_A|; `inflation`: the sum
/// of the inflation radii.
template <class S>
RoundOff<S> round_off(S size, S offset, S inflation) {
  const S noise = S(16) * S(epsilon<S>()) * (size + offset);
  return {noise, S(2) * noise + S(2) * S(epsilon<S>()) * inflation};
}

/// The gap along a unit direction n from A towards B, −h_A(Raᵀn) − h_B(−Rbᵀn) + n·tb (tb: B's
/// translation relative to A's), with every vertex of a polytope scanned: a lower bound on the
/// signed distance once its round-off is subtracted. In a scaled frame (frame_scale) the support
/// values are multiplied by `scale` and tb is already scaled.
template <class A, class B, class S>
S scanned_gap(const A& a, const Mat3<S>& ra, const B& b, const Mat3<S>& rb, const Vec3<S>& tb, const Vec3<S>& n,
              S scale = S(1)) {
  const S ha = local_support_value(a, Vec3<S>(ra.transpose() * n));
  const S hb = local_support_value(b, Vec3<S>(-(rb.transpose() * n)));
  if (scale != S(1)) return -(scale * ha + scale * hb - n.dot(tb));
  return -(ha + hb - n.dot(tb));
}

/// The point of triangle (a, b, c) nearest the origin, as a convex combination of its corners
/// (Ericson, Real-Time Collision Detection, 5.1.5), so that it is a point of any convex set that
/// holds the corners.
template <class S>
Vec3<S> closest_on_triangle(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& c) {
  const Vec3<S> ab = b - a, ac = c - a, ap = -a;
  const S d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= S(0) && d2 <= S(0)) return a;
  const Vec3<S> bp = -b;
  const S d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= S(0) && d4 <= d3) return b;
  const S vc = d1 * d4 - d3 * d2;
  if (vc <= S(0) && d1 >= S(0) && d3 <= S(0)) return Vec3<S>(a + (d1 / (d1 - d3)) * ab);
  const Vec3<S> cp = -c;
  const S d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= S(0) && d5 <= d6) return c;
  const S vb = d5 * d2 - d1 * d6;
  if (vb <= S(0) && d2 >= S(0) && d6 <= S(0)) return Vec3<S>(a + (d2 / (d2 - d6)) * ac);
  const S va = d3 * d6 - d5 * d4;
  if (va <= S(0) && (d4 - d3) >= S(0) && (d5 - d6) >= S(0))
    return Vec3<S>(b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
  const S denom = S(1) / (va + vb + vc);
  const S v = vb * denom, w = vc * denom;
  if (!(v >= S(0) && w >= S(0) && v + w <= S(1))) return a;  // round-off: a corner is still a point of the set
  return Vec3<S>(a + ab * v + ac * w);
}

/// What a closed polytope of points of D proves about the origin.
template <class S>
struct OverlapProof {
  bool proven = false;  ///< every face sees the origin on its inner side, beyond round-off
  S depth = S(0);       ///< then: a ball of this radius about the origin lies inside the polytope
  S outside = std::numeric_limits<underlying_t<S>>::max();  ///< else: distance to the nearest face that fails
};

/// The type a face's determinant is evaluated in: a wider one where there is (long double for
/// double, double for float), since the faces that decide the proof are thin (a round shape's
/// or a needle's), and their determinant is small beside the round-off of its corners.
template <class S>
using wide_t =
    std::conditional_t<std::is_same_v<S, float>, double, std::conditional_t<std::is_same_v<S, double>, long double, S>>;

/// One face's part of the proof, evaluated in T: det[w0, w1, w2] = w0 · (d1 × d2) > 0 puts the
/// origin on the face's inner side. From the corners as given, its round-off in T is below
/// 64 ε_T M³ for M the face's largest |w|; the face's distance is then at least
/// (det − that) / (|d1 × d2| + the cross product's round-off, below 16 ε_T |d1| |d2| ≤
/// 8 ε_T (|d1|² + |d2|²)). Returns that distance, or a value ≤ 0 when nothing is proven.
/// `m2` and `m` are M² and M (prove_overlap has them per vertex: the largest of the corners'
/// square roots is the square root of the largest square, both correctly rounded).
template <class T>
T face_distance_proven(const Vec3<T>& w0, const Vec3<T>& w1, const Vec3<T>& w2, T m2, T m) {
  const T det_error = T(64) * T(epsilon<T>()) * m2 * m;
  const Vec3<T> d1 = w1 - w0, d2 = w2 - w0;
  const Vec3<T> c = d1.cross(d2);
  const T margin = w0.dot(c) - det_error;
  if (!(margin > T(0))) return T(0);
  return margin / (c.norm() + T(8) * T(epsilon<T>()) * (d1.squaredNorm() + d2.squaredNorm()));
}

template <class T, class V>
T face_distance_proven(const V& s0, const V& s1, const V& s2) {
  using std::sqrt;
  const Vec3<T> w0 = s0.template cast<T>(), w1 = s1.template cast<T>(), w2 = s2.template cast<T>();
  const T m2 = std::max({w0.squaredNorm(), w1.squaredNorm(), w2.squaredNorm()});
  return face_distance_proven<T>(w0, w1, w2, m2, T(sqrt(m2)));
}

/// A face that no type can orient, because its corners are (nearly) collinear: |det| within its
/// round-off. It cannot turn the winding number by more than its solid angle, at most its area
/// over the square of its distance; returns that bound and the distance (a lower bound), or a
/// distance ≤ 0 when the face comes too near the origin to bound.
template <class T, class V>
std::pair<T, T> degenerate_face_bound(const V& s0, const V& s1, const V& s2) {
  using std::sqrt;
  const std::array<Vec3<T>, 3> w{s0.template cast<T>(), s1.template cast<T>(), s2.template cast<T>()};
  const T m = sqrt(std::max({w[0].squaredNorm(), w[1].squaredNorm(), w[2].squaredNorm()}));
  // Every point of the triangle lies within its width (twice its area over its longest edge) of
  // an edge, so the nearest edge, less that width, bounds its distance from below.
  const T twice_area = ((w[1] - w[0]).cross(w[2] - w[0])).norm() + T(32) * T(epsilon<T>()) * m * m;
  T nearest_edge = std::numeric_limits<underlying_t<T>>::max(), longest = T(0);
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3<T>& a = w[k];
    const Vec3<T> e = w[(k + 1) % 3] - a;
    const T ee = e.squaredNorm();
    longest = std::max(longest, sqrt(ee));
    const T t = ee > T(0) ? std::clamp(T(-a.dot(e) / ee), T(0), T(1)) : T(0);
    nearest_edge = std::min(nearest_edge, (a + t * e).norm());
  }
  if (!(longest > T(0))) return {T(0), T(0)};
  const T distance = nearest_edge - twice_area / longest - T(16) * T(epsilon<T>()) * m;
  if (!(distance > T(0))) return {T(0), T(0)};
  return {twice_area / T(2) / (distance * distance), distance};
}

/// The solid angle a face subtends at the origin (Van Oosterom and Strackee 1983), for a face
/// that sees the origin on its inner side.
template <class T, class V>
T solid_angle(const V& s0, const V& s1, const V& s2) {
  using std::atan2;
  const Vec3<T> a = s0.template cast<T>(), b = s1.template cast<T>(), c = s2.template cast<T>();
  const T la = a.norm(), lb = b.norm(), lc = c.norm();
  const T det = a.dot(b.cross(c));
  return T(2) * atan2(det, la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
}

/// The proof for EPA's polytope: `verts[i].w` its points, `faces` its triangles (alive ones count),
/// counter-clockwise seen from outside and closed. Every point of the polytope's region is a
/// point of conv(verts) ⊂ D: a point outside the hull has winding number 0, since a ray away
/// from the hull meets no face. The origin's winding number is positive when every face sees it
/// on its inner side (each triangle's solid angle is positive); a face that no type can orient
/// (collinear corners) is allowed when it is far enough that its solid angle cannot cancel the
/// others'. No face comes nearer than `depth`, so the ball of that radius keeps the origin's
/// winding number and lies within the polytope, hence within D. A face that the scalar cannot
/// prove is tried again in a wider type (wide_t): such faces are thin (a round shape's, a
/// needle's), with a determinant small beside the round-off of their corners.
template <class Vert, class Face>
auto prove_overlap(const std::vector<Vert>& verts, const std::vector<Face>& faces) {
  using S = std::remove_cvref_t<decltype(verts.front().w[0])>;
  using W = wide_t<S>;
  OverlapProof<S> out;
  out.depth = std::numeric_limits<underlying_t<S>>::max();
  out.proven = !faces.empty();
  W unoriented = W(0);  // a bound on the solid angle of the faces that no type can orient
  const auto corners = [&](const Face& f) {
    return std::array<const Vec3<S>*, 3>{&verts[static_cast<std::size_t>(f.v[0])].w,
                                         &verts[static_cast<std::size_t>(f.v[1])].w,
                                         &verts[static_cast<std::size_t>(f.v[2])].w};
  };
  const auto round_down = [](W wide) {
    S d = S(wide);  // rounded down, so that it stays a lower bound
    if (W(d) > wide) d = std::nextafter(d, S(0));
    return d;
  };
  // Each vertex's |w|² and |w| once, not once for each face it is a corner of.
  thread_local std::vector<std::array<S, 2>> norms;
  norms.resize(verts.size());
  for (std::size_t i = 0; i < verts.size(); ++i) {
    using std::sqrt;
    const S n2 = verts[i].w.squaredNorm();
    norms[i] = {n2, S(sqrt(n2))};
  }
  for (const auto& f : faces) {
    if (!f.alive) continue;
    const auto [s0, s1, s2] = corners(f);
    const auto& n0 = norms[static_cast<std::size_t>(f.v[0])];
    const auto& n1 = norms[static_cast<std::size_t>(f.v[1])];
    const auto& n2 = norms[static_cast<std::size_t>(f.v[2])];
    S d = face_distance_proven<S>(*s0, *s1, *s2, std::max({n0[0], n1[0], n2[0]}), std::max({n0[1], n1[1], n2[1]}));
    if constexpr (!std::is_same_v<W, S>) {
      if (!(d > S(0))) d = round_down(face_distance_proven<W>(*s0, *s1, *s2));
    }
    if (!(d > S(0))) {
      // Not oriented inwards. Collinear corners (no orientation in any type) may be bounded.
      const W flipped = face_distance_proven<W>(*s0, *s2, *s1);
      const auto [angle, distance] = degenerate_face_bound<W>(*s0, *s1, *s2);
      if (!(flipped > W(0)) && distance > W(0)) {
        unoriented += angle;
        d = round_down(distance);
      }
    }
    if (d > S(0)) {
      out.depth = std::min<S>(out.depth, d);
    } else {
      out.proven = false;
      out.outside = std::min<S>(out.outside, closest_on_triangle(*s0, *s1, *s2).norm());
    }
  }
  if (out.proven && unoriented > W(0)) {
    // The oriented faces' solid angles sum to about 4π; they must outweigh the unoriented ones.
    W oriented = W(0);
    for (const auto& f : faces) {
      if (!f.alive) continue;
      const auto [s0, s1, s2] = corners(f);
      if (face_distance_proven<W>(*s0, *s1, *s2) > W(0)) oriented += solid_angle<W>(*s0, *s1, *s2);
    }
    if (!(unoriented < W(1) && oriented > W(2) + unoriented)) {
      out.proven = false;  // then the nearest point of a face is all that is known (a point of D)
      for (const auto& f : faces) {
        if (!f.alive) continue;
        const auto [s0, s1, s2] = corners(f);
        out.outside = std::min<S>(out.outside, closest_on_triangle(*s0, *s1, *s2).norm());
      }
    }
  }
  return out;
}

}  // namespace phipack::detail
