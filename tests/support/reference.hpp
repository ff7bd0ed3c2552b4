// Independent references for the tests: brute-force geometry in long double that shares no code
// with the library's GJK/EPA, random placements, and a central-difference gradient.
#pragma once

#include <phipack/phipack.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <random>
#include <vector>

namespace ref {

using L = long double;
using V = Eigen::Matrix<L, 3, 1>;

inline V to_l(const phipack::Vec3<double>& v) { return v.cast<L>(); }

/// World vertices of a placed polyhedron, in long double.
inline std::vector<V> world_vertices(const phipack::ConvexPolyhedron<double>& p, const phipack::Placement<double>& at) {
  std::vector<V> out;
  for (const auto& v : p.vertices()) out.push_back(to_l(at.translation) + at.rotation.cast<L>() * to_l(v));
  return out;
}

/// World triangles (fans of the faces).
inline std::vector<std::array<V, 3>> world_triangles(const phipack::ConvexPolyhedron<double>& p,
                                                     const phipack::Placement<double>& at) {
  const auto w = world_vertices(p, at);
  std::vector<std::array<V, 3>> out;
  for (const auto& f : p.faces()) {
    for (std::size_t i = 1; i + 1 < f.size(); ++i) out.push_back({w[f[0]], w[f[i]], w[f[i + 1]]});
  }
  return out;
}

/// Distance from p to the segment ab (a projection clamped to the segment: well conditioned).
inline L point_segment_distance(const V& p, const V& a, const V& b) {
  const V d = b - a;
  const L dd = d.squaredNorm();
  const L t = dd > 0 ? std::clamp((p - a).dot(d) / dd, L(0), L(1)) : L(0);
  return (p - (a + t * d)).norm();
}

/// Distance from p to triangle abc: the distance to its plane when p projects inside it (sides
/// tested against the normal, which stays accurate for slivers), else to its nearest edge. The
/// closed-form barycentrics of Ericson's method lose the position of the foot along a sliver
/// 1e-6 wide.
inline L point_triangle_distance(const V& p, const V& a, const V& b, const V& c) {
  const V n = (b - a).cross(c - a);
  if (n.norm() > 0) {
    const V u = n.normalized();
    const V foot = p - u * u.dot(p - a);
    if (u.dot((b - a).cross(foot - a)) >= 0 && u.dot((c - b).cross(foot - b)) >= 0 &&
        u.dot((a - c).cross(foot - c)) >= 0)
      return std::abs(u.dot(p - a));
  }
  return std::min({point_segment_distance(p, a, b), point_segment_distance(p, b, c), point_segment_distance(p, c, a)});
}

/// Distance between segments p1q1 and p2q2: the least of the four end-to-segment distances and,
/// when the segments are not parallel, the distance between the interior points of the normal
/// equations (Ericson 5.1.9) if both fall inside. Every candidate is the distance of two points
/// of the segments, so round-off in the interior solution can only cost its second order.
inline L segment_distance(const V& p1, const V& q1, const V& p2, const V& q2) {
  L best = std::min({point_segment_distance(p1, p2, q2), point_segment_distance(q1, p2, q2),
                     point_segment_distance(p2, p1, q1), point_segment_distance(q2, p1, q1)});
  const V d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const L a = d1.dot(d1), e = d2.dot(d2), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
  const L denom = a * e - b * b;
  if (denom > 0) {
    const L s = (b * f - c * e) / denom, t = (a * f - b * c) / denom;
    if (s > 0 && s < 1 && t > 0 && t < 1) best = std::min(best, ((p1 + d1 * s) - (p2 + d2 * t)).norm());
  }
  return best;
}

/// Distance between two disjoint convex polyhedra: the minimum over triangle pairs of their
/// vertex–triangle and edge–edge distances (exact for non-intersecting triangles).
inline L polyhedron_distance(const phipack::ConvexPolyhedron<double>& a, const phipack::Placement<double>& pa,
                             const phipack::ConvexPolyhedron<double>& b, const phipack::Placement<double>& pb) {
  const auto ta = world_triangles(a, pa), tb = world_triangles(b, pb);
  L best = std::numeric_limits<L>::max();
  for (const auto& x : ta) {
    for (const auto& y : tb) {
      for (int i = 0; i < 3; ++i) {
        best = std::min(best, point_triangle_distance(x[i], y[0], y[1], y[2]));
        best = std::min(best, point_triangle_distance(y[i], x[0], x[1], x[2]));
        for (int j = 0; j < 3; ++j) best = std::min(best, segment_distance(x[i], x[(i + 1) % 3], y[j], y[(j + 1) % 3]));
      }
    }
  }
  return best;
}

/// Separating-axis test over all candidate axes of two polytopes (face normals of both and
/// cross products of edge pairs). Returns min over axes of the overlap h_A(n) + h_B(−n): positive
/// ⇔ interiors overlap, and then it is exactly the penetration depth.
inline L sat_overlap(const phipack::ConvexPolyhedron<double>& a, const phipack::Placement<double>& pa,
                     const phipack::ConvexPolyhedron<double>& b, const phipack::Placement<double>& pb) {
  const auto wa = world_vertices(a, pa), wb = world_vertices(b, pb);
  std::vector<V> axes;
  const auto ra = pa.rotation.cast<L>(), rb = pb.rotation.cast<L>();
  for (std::size_t f = 0; f < a.faces().size(); ++f) axes.push_back(ra * to_l(a.face_normal(f)));
  for (std::size_t f = 0; f < b.faces().size(); ++f) axes.push_back(rb * to_l(b.face_normal(f)));
  for (const auto& ea : a.edges()) {
    const V da = ra * (to_l(a.vertices()[ea.b]) - to_l(a.vertices()[ea.a]));
    for (const auto& eb : b.edges()) {
      const V db = rb * (to_l(b.vertices()[eb.b]) - to_l(b.vertices()[eb.a]));
      const V n = da.cross(db);
      if (n.norm() > 1e-12L * da.norm() * db.norm()) axes.push_back(n.normalized());
    }
  }
  L best = std::numeric_limits<L>::max();
  for (const V& n0 : axes) {
    for (const V& n : {n0, V(-n0)}) {
      L ha = -std::numeric_limits<L>::max(), hb = -std::numeric_limits<L>::max();
      for (const auto& p : wa) ha = std::max(ha, n.dot(p));
      for (const auto& p : wb) hb = std::max(hb, -n.dot(p));
      best = std::min(best, ha + hb);
    }
  }
  return best;
}

/// Reference signed distance of two polyhedra: distance when apart, minus SAT depth otherwise.
inline L polyhedron_signed_distance(const phipack::ConvexPolyhedron<double>& a, const phipack::Placement<double>& pa,
                                    const phipack::ConvexPolyhedron<double>& b, const phipack::Placement<double>& pb) {
  const L overlap = sat_overlap(a, pa, b, pb);
  return overlap > 0 ? -overlap : polyhedron_distance(a, pa, b, pb);
}

inline phipack::Pose<double> random_pose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> pos(-spread, spread), ang(-3.14159, 3.14159);
  return {{pos(rng), pos(rng), pos(rng)}, {ang(rng), ang(rng), ang(rng)}};
}

/// Central-difference gradient of f at x.
template <int N>
Eigen::Matrix<double, N, 1> numeric_gradient(const std::function<double(const Eigen::Matrix<double, N, 1>&)>& f,
                                             Eigen::Matrix<double, N, 1> x, double h = 1e-6) {
  Eigen::Matrix<double, N, 1> g;
  for (int i = 0; i < N; ++i) {
    const double keep = x[i];
    x[i] = keep + h;
    const double up = f(x);
    x[i] = keep - h;
    const double down = f(x);
    x[i] = keep;
    g[i] = (up - down) / (2 * h);
  }
  return g;
}

}  // namespace ref

namespace ref {
/// Mean width by quadrature of the support function over a Fibonacci sphere: b = (1/2π)∫h dA.
template <class Support>
double numeric_mean_width(const Support& h, int count = 200000) {
  const double golden = 3.141592653589793 * (3.0 - std::sqrt(5.0));
  double sum = 0;
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count, r = std::sqrt(1.0 - z * z);
    sum += h(phipack::Vec3<double>(r * std::cos(golden * i), r * std::sin(golden * i), z));
  }
  return 2.0 * sum / count;
}
}  // namespace ref

namespace ref {
/// A zoo of convex shapes for tests that must hold for every shape type.
struct Zoo {
  phipack::ConvexPolyhedron<double> cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  phipack::ConvexPolyhedron<double> poly20 = [] {
    phipack::RandomPolyhedronOptions<double> o;
    o.points = 20;
    o.aspect = {1.0, 0.7, 0.5};
    o.mean_width = 1.2;
    return phipack::random_convex_polyhedron<double>(11, o);
  }();
  phipack::Cylinder<double> cylinder{0.4, 1.3};
  phipack::ObliqueCylinder<double> oblique = phipack::ObliqueCylinder<double>::inclined(0.35, 1.2, 0.26);
  phipack::Sphere<double> sphere{0.6};

  /// Calls f(shape, name) for each.
  template <class F>
  void each(F&& f) const {
    f(cube, "cube");
    f(poly20, "poly20");
    f(cylinder, "cylinder");
    f(oblique, "oblique cylinder");
    f(sphere, "sphere");
  }
};

using Vec15 = Eigen::Matrix<double, 15, 1>;
inline phipack::Pose<double> pose_of(const Vec15& x, int offset) {
  return {x.segment<3>(offset), x.segment<3>(offset + 3)};
}
}  // namespace ref

namespace ref {
/// A k-gon prism inscribed in (scale 1) or circumscribed about (scale 1/cos(π/k)) the cylinder
/// with discs of radius r at ∓top (top = centre of the upper disc; oblique when top has x, y).
inline phipack::ConvexPolyhedron<double> prism(double r, const phipack::Vec3<double>& top, int k, bool outer) {
  const double rr = outer ? r / std::cos(3.141592653589793 / k) : r;
  std::vector<phipack::Vec3<double>> p;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * 3.141592653589793 * i / k;
    const phipack::Vec3<double> rim(rr * std::cos(a), rr * std::sin(a), 0);
    p.push_back(top + rim);
    p.push_back(-top + rim);
  }
  return phipack::ConvexPolyhedron<double>::from_points(p);
}
}  // namespace ref
