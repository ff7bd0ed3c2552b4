// The EPA stages on their own (distance/detail/epa.hpp): the seed tetrahedron grown from GJK's
// simplex, a flat difference refused, and the expansion to the depth of boxes and of a ball at
// shallow and deep overlaps, whose polytope the certificate then proves; an expansion that
// round-off would leave open is undone.
#include <phipack/distance/detail/epa.hpp>
#include <phipack/distance/detail/proven_bounds.hpp>
#include <phipack/distance/signed_distance.hpp>
#include <phipack/shapes/cylinder.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using phipack::Mat3;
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

namespace {

/// Every live face's neighbours are valid, live, and have it across the same edge reversed.
bool closed_and_consistent(const EpaPolytope<double>& poly) {
  for (std::size_t f = 0; f < poly.faces.size(); ++f) {
    const auto& face = poly.faces[f];
    if (!face.alive) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const int g = face.adj[k];
      if (g < 0 || static_cast<std::size_t>(g) >= poly.faces.size()) return false;
      const auto& other = poly.faces[static_cast<std::size_t>(g)];
      if (!other.alive) return false;
      const int from = face.v[k], to = face.v[(k + 1) % 3];
      bool back = false;
      for (std::size_t l = 0; l < 3; ++l)
        back = back || (other.v[l] == to && other.v[(l + 1) % 3] == from && other.adj[l] == static_cast<int>(f));
      if (!back) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("EPA stage: a horizon that round-off breaks is undone, the polytope stays closed", "[distance][epa]") {
  // A regression: two parallel cylinder needles (aspect 4e5) overlapping side by side by 1 % of
  // their radius, half their length along each other. The faces that see a new
  // support point were bounded by more than one loop, the new faces' adjacency was left at -1,
  // and the next flood wrote out of bounds (AddressSanitizer: heap-buffer-overflow in
  // epa_expand). Now that expansion is undone and EPA stops, reporting a broken horizon.
  const phipack::Cylinder<double> needle(2.4761363206805303e-06, 2);
  Mat3<double> R;
  R << 0.86293792103493761, -0.45722933702704877, 0.21512665525616564, -0.015042971899511953, -0.44878849610886706,
      -0.89351138479415682, 0.50508598618089795, 0.76780871258546335, -0.39415469988511237;
  const phipack::Placement<double> pa{Vec3<double>::Zero(), R},
      pb{Vec3<double>(0.21512806173377044, -0.89351299270898465, -0.39415028724959683), R};
  const phipack::detail::MinkowskiDifference<phipack::Cylinder<double>, phipack::Cylinder<double>, double> support{
      {needle}, pa.rotation, {needle}, pb.rotation, pb.translation};
  const double size = 2 * needle.bounding_radius();
  const auto round = phipack::detail::round_off(size, pb.translation.norm(), 0.0);
  BestGap<double> gaps;
  const auto g = phipack::detail::gjk(support, support.tb, round.noise, 1e-13 * size, 128, gaps);
  REQUIRE(g.enclosed);
  EpaPolytope<double> poly;
  REQUIRE(phipack::detail::epa_seed(support, g.simplex, round.noise, size, poly));
  const auto r = phipack::detail::epa_expand(support, poly, round.noise, 1e-13 * size, 3.7e-11 * size, 512, gaps);
  CHECK(closed_and_consistent(poly));
  CHECK(r.stop != phipack::EpaStop::iteration_limit);
  // And the whole signed distance brackets the truth: the axes' distance less both radii (the
  // lateral depth is far below the axial one).
  const auto d = phipack::signed_distance(needle, pa, needle, pb);
  const phipack::Vec3<long double> local = R.cast<long double>().transpose() * pb.translation.cast<long double>();
  const long double truth = std::hypot(local[0], local[1]) - 2.0L * needle.radius();
  CHECK(truth < 0);
  CHECK(d.lower <= double(truth) + 1e-15);
  CHECK(d.upper >= double(truth) - 1e-15);
}

TEST_CASE("EPA stage: horizons that are not one simple loop are recognised", "[distance][epa]") {
  using phipack::detail::HorizonEdge;
  std::vector<int> scratch(8, 5);  // stale values from an earlier expansion
  CHECK(phipack::detail::horizon_is_simple_loop({{0, 1, 0}, {1, 2, 0}, {2, 0, 0}}, scratch));
  CHECK(phipack::detail::horizon_is_simple_loop({{3, 1, 0}, {2, 3, 0}, {1, 4, 0}, {4, 2, 0}}, scratch));
  CHECK_FALSE(phipack::detail::horizon_is_simple_loop({{0, 1, 0}, {1, 2, 0}}, scratch));             // too short
  CHECK_FALSE(phipack::detail::horizon_is_simple_loop({{0, 1, 0}, {1, 2, 0}, {2, 3, 0}}, scratch));  // open
  CHECK_FALSE(phipack::detail::horizon_is_simple_loop(  // two loops through vertex 0
      {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}, {0, 3, 0}, {3, 4, 0}, {4, 0, 0}}, scratch));
  CHECK_FALSE(phipack::detail::horizon_is_simple_loop(  // two disjoint loops
      {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}, {3, 4, 0}, {4, 5, 0}, {5, 3, 0}}, scratch));
}
