// The EPA stages on their own (distance/detail/epa.hpp): the seed tetrahedron grown from GJK's
// simplex, a flat difference refused, and the expansion to the depth of boxes and of a ball at
// shallow and deep overlaps, whose polytope the certificate then proves.
#include <phipack/distance/detail/certificate.hpp>
#include <phipack/distance/detail/epa.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using phipack::Vec3;
using phipack::detail::BestGap;
using phipack::detail::EpaPolytope;
using phipack::detail::Simplex;
using phipack::detail::SupportPair;

namespace {

SupportPair<double> point(const Vec3<double>& w) { return {w, w, Vec3<double>::Zero()}; }

auto box(const Vec3<double>& lo, const Vec3<double>& hi) {
  return [lo, hi](const Vec3<double>& d) {
    Vec3<double> w;
    for (int i = 0; i < 3; ++i) w[i] = d[i] > 0 ? hi[i] : lo[i];
    return point(w);
  };
}

/// D = a ball of radius r about c.
auto ball(const Vec3<double>& c, double r) {
  return [c, r](const Vec3<double>& d) { return point(Vec3<double>(c + r * d.normalized())); };
}

Simplex<double> one_point(const Vec3<double>& w) {
  Simplex<double> s;
  s.p[0] = point(w);
  s.weight[0] = 1;
  s.size = 1;
  return s;
}

}  // namespace

TEST_CASE("EPA stage: the seed is a positively oriented tetrahedron round the origin", "[distance][epa]") {
  const auto d = box(Vec3<double>(-0.3, -1, -1), Vec3<double>(1.7, 1, 1));
  EpaPolytope<double> poly;
  REQUIRE(phipack::detail::epa_seed(d, one_point(Vec3<double>(1.7, 1, 1)), 1e-14, 2.0, poly));
  REQUIRE(poly.verts.size() == 4);
  REQUIRE(poly.faces.size() == 4);
  for (std::size_t f = 0; f < 4; ++f) {
    const auto& face = poly.faces[f];
    for (const int v : face.v)
      CHECK(face.normal.dot(poly.verts[static_cast<std::size_t>(v)].w) == Approx(face.distance));
    // Adjacency is symmetric: the face across each edge has this face across the same edge.
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& other = poly.faces[static_cast<std::size_t>(face.adj[k])];
      CHECK(std::count(other.adj.begin(), other.adj.end(), static_cast<int>(f)) == 1);
    }
  }
  // A flat difference (a square in the plane z = 0) has no tetrahedron.
  const auto square = [](const Vec3<double>& n) {
    return point(Vec3<double>(n.x() > 0 ? 1 : -1, n.y() > 0 ? 1 : -1, 0));
  };
  CHECK_FALSE(phipack::detail::epa_seed(square, one_point(Vec3<double>(1, 1, 0)), 1e-14, 2.0, poly));
  CHECK(poly.faces.empty());
}

TEST_CASE("EPA stage: the expansion finds a box's depth and the certificate proves it", "[distance][epa]") {
  const auto d = box(Vec3<double>(-0.3, -1, -1), Vec3<double>(1.7, 1, 1));
  EpaPolytope<double> poly;
  REQUIRE(phipack::detail::epa_seed(d, one_point(Vec3<double>(1.7, 1, 1)), 1e-14, 2.0, poly));
  BestGap<double> gaps;
  const auto r = phipack::detail::epa_expand(d, poly, 1e-14, 1e-13, 1e-9, 512, gaps);
  CHECK(r.depth_lower == Approx(0.3).margin(1e-13));
  CHECK(gaps.gap == Approx(-0.3).margin(1e-15));
  CHECK((gaps.normal - Vec3<double>(-1, 0, 0)).norm() < 1e-12);
  const auto proof = phipack::detail::prove_overlap(poly.verts, poly.faces);
  REQUIRE(proof.proven);
  CHECK(proof.depth <= 0.3);
  CHECK(proof.depth == Approx(0.3).margin(1e-13));
}

TEST_CASE("EPA stage: a shallow overlap of a round difference goes on to the strict tolerance", "[distance][epa]") {
  // The ball of radius 1 about (1 − depth, 0, 0): the origin is `depth` inside. With a loose
  // tolerance of 1e-4, the deep overlap stops early, and the shallow one carries on until its
  // depth is clear of the width, so that the certificate proves its sign.
  for (const double depth : {1e-1, 1e-6}) {
    const auto d = ball(Vec3<double>(1 - depth, 0, 0), 1.0);
    EpaPolytope<double> poly;
    REQUIRE(phipack::detail::epa_seed(d, one_point(d(Vec3<double>(1, 0.2, 0.1)).w), 1e-15, 2.0, poly));
    BestGap<double> gaps;
    const auto r = phipack::detail::epa_expand(d, poly, 1e-15, 1e-13, 1e-4, 4096, gaps);
    const double width = -gaps.gap - r.depth_lower;
    CHECK(-gaps.gap >= depth - 1e-15);
    CHECK(r.depth_lower <= depth + 1e-15);
    CHECK((width <= 1e-13 || (width <= 1e-4 && r.depth_lower > width)));
    const auto proof = phipack::detail::prove_overlap(poly.verts, poly.faces);
    CHECK(proof.proven);
    CHECK(proof.depth <= depth);
  }
}
