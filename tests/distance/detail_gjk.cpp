// The GJK stage on its own (distance/detail/gjk.hpp), against Minkowski differences given as
// plain support functions: the closest point of a simplex, thin tetrahedra that enclose the
// origin, convergence on boxes, and the face completion of a stalled contact.
#include <phipack/distance/detail/gjk.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using phipack::Vec3;
using phipack::detail::BestGap;
using phipack::detail::Simplex;
using phipack::detail::SupportPair;

namespace {

SupportPair<double> point(const Vec3<double>& w) { return {w, w, Vec3<double>::Zero()}; }

Simplex<double> simplex_of(std::initializer_list<Vec3<double>> points) {
  Simplex<double> s;
  for (const auto& p : points) s.p[static_cast<std::size_t>(s.size++)] = point(p);
  return s;
}

/// D = the box [lo, hi] (as A − B for a box A and the origin B).
auto box(const Vec3<double>& lo, const Vec3<double>& hi) {
  return [lo, hi](const Vec3<double>& d) {
    Vec3<double> w;
    for (int i = 0; i < 3; ++i) w[i] = d[i] > 0 ? hi[i] : lo[i];
    return point(w);
  };
}

}  // namespace

TEST_CASE("GJK stage: the closest point of a triangle, an edge and a vertex", "[distance][gjk]") {
  Vec3<double> closest;
  // Triangle above the origin: the closest point is the foot of the perpendicular.
  auto s = simplex_of({{-1, -1, 2}, {2, -1, 2}, {-1, 2, 2}});
  phipack::detail::reduce_to_closest(s, closest);
  CHECK(s.size == 3);
  CHECK((closest - Vec3<double>(0, 0, 2)).norm() < 1e-15);
  double sum = 0;
  Vec3<double> combined = Vec3<double>::Zero();
  for (int i = 0; i < s.size; ++i) {
    CHECK(s.weight[static_cast<std::size_t>(i)] > 0);
    sum += s.weight[static_cast<std::size_t>(i)];
    combined += s.weight[static_cast<std::size_t>(i)] * s.p[static_cast<std::size_t>(i)].w;
  }
  CHECK(sum == Approx(1));
  CHECK((combined - closest).norm() < 1e-15);
  // The origin beyond an edge: the triangle shrinks to that edge.
  s = simplex_of({{1, 1, 0}, {3, 0, 0}, {1, -1, 0}});
  phipack::detail::reduce_to_closest(s, closest);
  CHECK(s.size == 2);
  CHECK((closest - Vec3<double>(1, 0, 0)).norm() < 1e-15);
  // ... beyond a vertex: to the vertex (the last point added, which carries it).
  s = simplex_of({{3, 1, 0}, {3, -1, 0}, {1, 0, 0}});
  phipack::detail::reduce_to_closest(s, closest);
  CHECK(s.size == 1);
  CHECK((closest - Vec3<double>(1, 0, 0)).norm() < 1e-15);
}

TEST_CASE("GJK stage: a thin tetrahedron round the origin encloses it", "[distance][gjk]") {
  // A sliver triangle 2e-6 wide, 1e-12 above the origin, and a point 1e-5 below: the tetrahedron
  // holds the origin. Its Gram determinant is ~1e-21 of its edges' product, which a test on the
  // normal equations would take for degenerate.
  Vec3<double> closest;
  for (const double above : {1e-12, 1e-9, 1e-6}) {
    auto s = simplex_of({{-1, 0, above}, {1, 1e-6, above}, {1, -1e-6, above}, {0, 0, -1e-5}});
    phipack::detail::reduce_to_closest(s, closest);
    CHECK(s.size == 4);
  }
  // Moved sideways out of the sliver, the origin is outside: a face with the new point is kept.
  auto s = simplex_of({{-1, 1e-5, 1e-12}, {1, 1e-5 + 1e-6, 1e-12}, {1, 1e-5 - 1e-6, 1e-12}, {0, 1e-5, -1e-5}});
  phipack::detail::reduce_to_closest(s, closest);
  CHECK(s.size < 4);
  CHECK(closest.norm() > 0);
}

TEST_CASE("GJK stage: converges on separated boxes and encloses the origin of overlapping ones", "[distance][gjk]") {
  const double noise = 1e-14, tol = 1e-13;
  for (const double gap : {0.5, 1e-3, 1e-9}) {
    const auto d = box(Vec3<double>(gap, -1, -1), Vec3<double>(gap + 2, 1, 1));
    BestGap<double> gaps;
    auto g = phipack::detail::gjk(d, Vec3<double>(1, 0.3, 0.2), noise, tol, 64, gaps);
    CHECK_FALSE(g.enclosed);
    if (!g.converged) phipack::detail::complete_face(d, g, noise, gaps);
    CHECK(gaps.gap == Approx(gap).margin(1e-15));
    CHECK(g.v.norm() >= gaps.gap);  // a point of D: an upper bound
    CHECK((gaps.normal - Vec3<double>(-1, 0, 0)).norm() < 1e-12);
  }
  const auto inside = box(Vec3<double>(-0.2, -1, -1), Vec3<double>(1.8, 1, 1));
  BestGap<double> gaps;
  const auto g = phipack::detail::gjk(inside, Vec3<double>(1, 0.3, 0.2), noise, tol, 64, gaps);
  CHECK(g.enclosed);
  CHECK(gaps.gap <= -0.2 + 1e-15);  // every gap is a lower bound: at most minus the depth
}

TEST_CASE("GJK stage: a stalled face contact is completed to the face's normal", "[distance][gjk]") {
  // D's face x = 1e-12 (a box), seen from a point of that face whose direction −v̂ is 1e-4 rad
  // off the normal, as round-off leaves it at |v| = 1e-12: the gap along −v̂ is off by 1e-4 times
  // the face's width; the support points along tilted directions give the face itself.
  const auto d = box(Vec3<double>(1e-12, -1, -1), Vec3<double>(2, 1, 1));
  phipack::detail::GjkResult<double> g;
  g.simplex = simplex_of({{1e-12, 1e-16, 1e-16}});
  g.simplex.weight[0] = 1;
  g.v = g.simplex.p[0].w;
  BestGap<double> along_v;
  along_v.record(Vec3<double>(-g.v.normalized()), d(Vec3<double>(-g.v)));
  CHECK(along_v.gap < -1e-4);
  BestGap<double> gaps;
  phipack::detail::complete_face(d, g, 1e-14, gaps);
  CHECK(gaps.gap == 1e-12);
  CHECK(gaps.normal == Vec3<double>(-1, 0, 0));
}
