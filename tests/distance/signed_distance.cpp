#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

using namespace phipack;

namespace {
const double pi = 3.141592653589793;
const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
Placement<double> at(double x, double y = 0, double z = 0) { return Placement<double>::translated({x, y, z}); }
Placement<double> turned(const Mat3<double>& r, double x) { return {Vec3<double>(x, 0, 0), r}; }

template <class A, class B>
void check(const A& a, const Placement<double>& pa, const B& b, const Placement<double>& pb, double expected,
           double tol = 1e-10) {
  const auto d = signed_distance(a, pa, b, pb);
  CAPTURE(expected, d.value, d.lower, d.upper, static_cast<int>(d.status), d.iterations);
  REQUIRE(d.value == Approx(expected).margin(tol));
  REQUIRE(d.lower <= expected + 1e-12);
  REQUIRE(d.upper >= expected - 1e-12);
  // The normal really attains the value: the gap along it, evaluated afresh.
  REQUIRE(-(support_value(a, pa, d.normal) + support_value(b, pb, Vec3<double>(-d.normal))) ==
          Approx(d.lower).margin(1e-12));
  if (d.separated()) REQUIRE((d.point_a - d.point_b).norm() == Approx(expected).margin(tol));
}
}  // namespace

TEST_CASE("cubes: face-face, edge-edge, vertex-face, overlapping", "[distance][known]") {
  check(cube, at(0), cube, at(1.25), 0.25);
  check(cube, at(0), cube, at(1.0), 0.0);
  const Mat3<double> about_z = euler_zxz(pi / 4, 0.0, 0.0);
  const Mat3<double> about_y = Eigen::AngleAxisd(pi / 4, Vec3<double>::UnitY()).toRotationMatrix();
  check(cube, turned(about_z, 0), cube, turned(about_y, 2.0), 2.0 - std::sqrt(2.0));  // edge–edge, crossed
  check(cube, turned(about_z, 0), cube, at(1.5), 1.0 - std::sqrt(0.5));               // edge–face
  const Mat3<double> diag =
      Eigen::Quaterniond::FromTwoVectors(Vec3<double>(1, 1, 1), Vec3<double>::UnitX()).toRotationMatrix();
  check(cube, turned(diag, 0), cube, at(2.0), 1.5 - std::sqrt(3.0) / 2);           // vertex–face
  check(cube, at(0), cube, at(0.9), -0.1);                                         // overlap by 0.1
  check(cube, at(0), cube, at(0.9, 0.95, 0.2), -0.05);                             // the smallest way out
  check(cube, at(0), cube, at(0), -1.0);                                           // coincident
  check(cube, turned(diag, 0), cube, at(1.6), -(std::sqrt(3.0) / 2 + 0.5 - 1.6));  // vertex pushed into a face
}

TEST_CASE("cylinders: side by side, end to end, crossed, and oblique cylinders", "[distance][known]") {
  const Cylinder<double> c(0.4, 1.3);
  check(c, at(0), c, at(1.0), 0.2);
  check(c, at(0), c, at(0.7), -0.1);
  check(c, at(0), c, at(0, 0, 1.4), 0.1);
  check(c, at(0), c, at(0.3, 0, 1.2), -0.1);
  const Mat3<double> along_y = euler_zxz(0.0, pi / 2, 0.0);
  check(c, at(0), c, Placement<double>{Vec3<double>(1.0, 0, 0), along_y}, 0.2);
  check(c, at(0), c, Placement<double>{Vec3<double>(0.0, 0, 1.05), along_y}, 0.0);  // crossed, touching end on side
  const Sphere<double> s(0.5);
  check(c, at(0), s, at(0, 0, 1.3), 0.15);
  check(c, at(0), s, at(1.0, 0, 0), 0.1);

  const double alpha = 15 * pi / 180;
  const auto o = ObliqueCylinder<double>::inclined(1.5, 12.5, alpha);  // Scheithauer 2023's CG2
  check(o, at(0), o, at(0, 4.0), 1.0);                                 // across the inclination: discs side by side
  check(o, at(0), o, at(4.0), (4.0 - 3.0) * std::cos(alpha), 1e-9);    // along it: the ellipse of width d·cos α
  const Cylinder<double> tilted(1.5, 12.5);
  const Mat3<double> tilt = Eigen::AngleAxisd(alpha, Vec3<double>::UnitY()).toRotationMatrix();
  check(tilted, Placement<double>{Vec3<double>::Zero(), tilt}, tilted, Placement<double>{Vec3<double>(4.0, 0, 0), tilt},
        4.0 * std::cos(alpha) - 3.0, 1e-9);  // tilted right cylinders need 4/cos α for a 1 mm gap
}

TEST_CASE("random polyhedron pairs against the brute-force reference", "[distance][random]") {
  const ref::Zoo zoo;
  RandomPolyhedronOptions<double> o;
  o.points = 100;
  o.mean_width = 1.0;
  const auto poly100 = random_convex_polyhedron<double>(12, o);
  const std::array<const ConvexPolyhedron<double>*, 3> shapes{&zoo.cube, &zoo.poly20, &poly100};
  std::mt19937_64 rng(61);
  int separated = 0, overlapping = 0;
  double worst = 0;
  for (int i = 0; i < 150; ++i) {
    const auto& a = *shapes[static_cast<std::size_t>(i) % 3];
    const auto& b = *shapes[static_cast<std::size_t>(i / 3) % 3];
    const auto pa = to_placement(ref::random_pose(rng, 0.7)), pb = to_placement(ref::random_pose(rng, 0.7));
    const auto d = signed_distance(a, pa, b, pb);
    const double expected = static_cast<double>(ref::polyhedron_signed_distance(a, pa, b, pb));
    CAPTURE(i, expected, d.value, d.lower, d.upper, static_cast<int>(d.status));
    REQUIRE(d.status == DistanceStatus::converged);
    REQUIRE(std::abs(d.value - expected) < 1e-10);
    REQUIRE(d.lower <= expected + 1e-12);
    REQUIRE(d.upper >= expected - 1e-12);
    // The sign agrees with the separating-axis test.
    REQUIRE((ref::sat_overlap(a, pa, b, pb) > 0) == (d.value < 0));
    (expected > 0 ? separated : overlapping)++;
    worst = std::max(worst, std::abs(d.value - expected));
  }
  REQUIRE(separated > 20);
  REQUIRE(overlapping > 20);
}

TEST_CASE("random cylinder and oblique cylinder pairs lie between inscribed and circumscribed prisms",
          "[distance][random]") {
  const ref::Zoo zoo;
  const Vec3<double> top_c(0, 0, zoo.cylinder.length() / 2);
  const Vec3<double> top_o = zoo.oblique.top_center();
  const int k = 24;
  const auto cyl_in = ref::prism(zoo.cylinder.radius(), top_c, k, false),
             cyl_out = ref::prism(zoo.cylinder.radius(), top_c, k, true);
  const auto obl_in = ref::prism(zoo.oblique.radius(), top_o, k, false),
             obl_out = ref::prism(zoo.oblique.radius(), top_o, k, true);
  std::mt19937_64 rng(62);
  for (int i = 0; i < 60; ++i) {
    const auto pa = to_placement(ref::random_pose(rng, 0.7)), pb = to_placement(ref::random_pose(rng, 0.7));
    const bool oblique_b = i % 2 == 1;
    const double value = oblique_b ? signed_distance(zoo.cylinder, pa, zoo.oblique, pb).value
                                   : signed_distance(zoo.cylinder, pa, zoo.cylinder, pb).value;
    const double inner =
        static_cast<double>(ref::polyhedron_signed_distance(cyl_in, pa, oblique_b ? obl_in : cyl_in, pb));
    const double outer =
        static_cast<double>(ref::polyhedron_signed_distance(cyl_out, pa, oblique_b ? obl_out : cyl_out, pb));
    CAPTURE(i, value, inner, outer);
    REQUIRE(outer - 1e-10 <= value);
    REQUIRE(value <= inner + 1e-10);
  }
}

TEST_CASE("signed distance: a warm-start hint changes nothing but the start", "[distance]") {
  using namespace phipack;
  std::mt19937_64 rng(11);
  const auto a = random_convex_polyhedron<double>(rng), b = random_convex_polyhedron<double>(rng);
  for (int k = 0; k < 200; ++k) {
    const Pose<double> pa{{0, 0, 0}, {0.1 * k, 0.7, 0.3}};
    const Pose<double> pb{{0.2 + 0.01 * k, 0.5, 0.4 - 0.005 * k}, {0.5, 1.1, 0.2 * k}};
    const auto plain = signed_distance(a, to_placement(pa), b, to_placement(pb));
    SignedDistanceOptions<double> o;
    o.hint = k % 3 == 0 ? Vec3<double>(plain.normal) : Vec3<double>(-plain.normal + Vec3<double>(0.3, 0.1, 0));
    const auto hinted = signed_distance(a, to_placement(pa), b, to_placement(pb), o);
    CHECK(hinted.value == Approx(plain.value).margin(1e-12));
    CHECK(hinted.lower <= plain.upper + 1e-12);
    CHECK(plain.lower <= hinted.upper + 1e-12);
  }
}

TEST_CASE("signed distance: each stage says why it stopped and after how many steps", "[distance]") {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  using P = phipack::Placement<double>;
  const auto apart = phipack::signed_distance(cube, P{}, cube, P::translated({1.5, 0.2, 0.1}));
  CHECK(apart.epa_stop == phipack::EpaStop::not_run);
  CHECK(apart.epa_expansions == 0);
  CHECK(apart.gjk_iterations == apart.iterations);
  CHECK(apart.gjk_stop != phipack::GjkStop::enclosed);
  CHECK(apart.gjk_stop != phipack::GjkStop::iteration_limit);
  const auto deep = phipack::signed_distance(cube, P{}, cube, P::translated({0.7, 0.2, 0.1}));
  CHECK(deep.gjk_stop == phipack::GjkStop::enclosed);
  CHECK(deep.epa_stop == phipack::EpaStop::converged);
  CHECK(deep.epa_expansions > 0);
  CHECK(deep.iterations == deep.gjk_iterations + deep.epa_expansions);
  // A limit of one iteration is reported as such.
  phipack::SignedDistanceOptions<double> one;
  one.max_iterations = 1;
  const auto cut =
      phipack::signed_distance(cube, P{}, phipack::Cylinder<double>(0.5, 2.0), P::translated({2, 0.3, 0.2}), one);
  CHECK((cut.gjk_stop == phipack::GjkStop::iteration_limit || cut.gjk_stop == phipack::GjkStop::converged));
  CHECK(cut.gjk_iterations <= 2);
  CHECK(cut.lower <= cut.upper);
}
