// Numerical stability at the extremes: tiny and huge shapes, shapes far from the origin, kissing
// contact, needles and plates, nearly parallel faces, the pole of the Euler angles, and float.
#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

using namespace phipack;

namespace {
const auto unit_cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
}

TEST_CASE("sizes from 1e-6 to 1e6 keep their relative accuracy", "[distance][extremes]") {
  for (double s : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    const auto c = unit_cube.scaled(s);
    const Cylinder<double> cyl(0.4 * s, 1.3 * s);
    const auto rot = to_placement(Pose<double>{{0, 0, 0}, {0.3, 0.7, 1.1}});
    CAPTURE(s);
    REQUIRE(signed_distance(c, Placement<double>{}, c, Placement<double>::translated({1.25 * s, 0, 0})).value ==
            Approx(0.25 * s).epsilon(1e-12));
    REQUIRE(signed_distance(c, Placement<double>{}, c, Placement<double>::translated({0.9 * s, 0, 0})).value ==
            Approx(-0.1 * s).epsilon(1e-12));
    REQUIRE(signed_distance(cyl, Placement<double>{}, cyl, Placement<double>::translated({s, 0, 0})).value ==
            Approx(0.2 * s).epsilon(1e-10));
    const double d1 = signed_distance(unit_cube, rot, unit_cube, Placement<double>::translated({1.3, 0.2, 0})).value;
    const double ds = signed_distance(c, Placement<double>{rot.translation, rot.rotation}, c,
                                      Placement<double>::translated({1.3 * s, 0.2 * s, 0}))
                          .value;
    REQUIRE(ds / s == Approx(d1).epsilon(1e-11));
  }
}

TEST_CASE("shapes 1e6 away from the origin lose only what their coordinates cannot hold", "[distance][extremes]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(71);
  const Vec3<double> far(1e6, -1e6, 1e6);
  for (int i = 0; i < 30; ++i) {
    auto pa = to_placement(ref::random_pose(rng, 0.7)), pb = to_placement(ref::random_pose(rng, 0.7));
    const double near_value = signed_distance(zoo.poly20, pa, zoo.cylinder, pb).value;
    pa.translation += far;
    pb.translation += far;
    // Each coordinate near 1e6 is only known to 1e6 · 2^-53 ≈ 1.2e-10.
    REQUIRE(signed_distance(zoo.poly20, pa, zoo.cylinder, pb).value == Approx(near_value).margin(1e-9));
  }
}

TEST_CASE("kissing contact: separations of 1e-9 of the size", "[distance][extremes]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(72);
  for (int i = 0; i < 30; ++i) {
    const auto pa = to_placement(ref::random_pose(rng, 0.7));
    auto pb = to_placement(ref::random_pose(rng, 0.7));
    const auto d = signed_distance(zoo.poly20, pa, zoo.poly20, pb);
    // Moving B along the separating direction changes the signed distance by exactly the move.
    for (double target : {1e-9, 0.0, -1e-9}) {
      Placement<double> q = pb;
      q.translation += (target - d.value) * d.normal;
      const double expected = static_cast<double>(ref::polyhedron_signed_distance(zoo.poly20, pa, zoo.poly20, q));
      const auto e = signed_distance(zoo.poly20, pa, zoo.poly20, q);
      CAPTURE(i, target, expected, e.value, e.lower, e.upper);
      REQUIRE(e.value == Approx(expected).margin(1e-13));
      if (std::abs(expected) > 1e-12) REQUIRE((e.value > 0) == (expected > 0));
    }
  }
  // Two spheres and two side-by-side cylinders 1e-9 apart.
  REQUIRE(
      signed_distance(zoo.sphere, Placement<double>{}, zoo.sphere, Placement<double>::translated({1.2 + 1e-9, 0, 0}))
          .value == Approx(1e-9).margin(1e-15));
  REQUIRE(signed_distance(zoo.cylinder, Placement<double>{}, zoo.cylinder,
                          Placement<double>::translated({0.8 + 1e-9, 0, 0}))
              .value == Approx(1e-9).margin(1e-14));
}

TEST_CASE("needles and plates with aspect ratio 1e4", "[distance][extremes]") {
  RandomPolyhedronOptions<double> needle_opt, plate_opt;
  needle_opt.aspect = {1e4, 1, 1};
  needle_opt.mean_width = 1.0;
  plate_opt.aspect = {1, 1, 1e-4};
  plate_opt.mean_width = 1.0;
  const auto needle = random_convex_polyhedron<double>(81, needle_opt);
  const auto plate = random_convex_polyhedron<double>(82, plate_opt);
  std::mt19937_64 rng(73);
  for (int i = 0; i < 40; ++i) {
    const auto& a = i % 2 ? needle : plate;
    const auto& b = i % 3 ? needle : plate;
    const auto pa = to_placement(ref::random_pose(rng, 0.3)), pb = to_placement(ref::random_pose(rng, 0.3));
    const double expected = static_cast<double>(ref::polyhedron_signed_distance(a, pa, b, pb));
    const auto d = signed_distance(a, pa, b, pb);
    CAPTURE(i, expected, d.value, d.lower, d.upper, static_cast<int>(d.status));
    REQUIRE(d.value == Approx(expected).margin(1e-9));
    REQUIRE(d.lower <= expected + 1e-12);
    REQUIRE(d.upper >= expected - 1e-12);
  }
}

TEST_CASE("nearly parallel faces", "[distance][extremes]") {
  for (double angle : {1e-4, 1e-7, 1e-10}) {
    const Placement<double> tilted{Vec3<double>(1.1, 0.3, 0.2),
                                   Eigen::AngleAxisd(angle, Vec3<double>(0.3, 1, 0.2).normalized()).toRotationMatrix()};
    const double expected =
        static_cast<double>(ref::polyhedron_signed_distance(unit_cube, Placement<double>{}, unit_cube, tilted));
    CAPTURE(angle, expected);
    REQUIRE(signed_distance(unit_cube, Placement<double>{}, unit_cube, tilted).value == Approx(expected).margin(1e-13));
    Placement<double> pushed = tilted;
    pushed.translation[0] = 0.95;
    const double depth =
        static_cast<double>(ref::polyhedron_signed_distance(unit_cube, Placement<double>{}, unit_cube, pushed));
    REQUIRE(signed_distance(unit_cube, Placement<double>{}, unit_cube, pushed).value == Approx(depth).margin(1e-12));
  }
}

TEST_CASE("quasi-phi gradients stay exact at the pole theta2 -> 0", "[phi][extremes]") {
  const ref::Zoo zoo;
  for (double t2 : {1e-3, 1e-8, 0.0}) {
    const Pose<double> pa{{0, 0, 0}, {0.4, t2, 0.2}}, pb{{0, 0, 2.0}, {0.1, t2, -0.3}};
    const SeparatingPlane<double> plane{0.5, t2, -1.0};
    // Irregular polyhedra: a unique support point in every direction near the normal (a cube's
    // face or a cylinder's cap facing the plane would make the quasi-phi itself non-smooth there).
    const auto g = quasi_phi_gradient(zoo.poly20, differentiable(pa), zoo.poly20, differentiable(pb), plane);
    ref::Vec15 x, analytic;
    x << pa.translation, pa.euler, pb.translation, pb.euler, plane.theta1, plane.theta2, plane.mu;
    analytic << g.d_a, g.d_b, g.d_plane;
    const auto f = [&](const ref::Vec15& y) {
      return quasi_phi_gradient(zoo.poly20, differentiable(ref::pose_of(y, 0)), zoo.poly20,
                                differentiable(ref::pose_of(y, 6)), SeparatingPlane<double>{y[12], y[13], y[14]})
          .value;
    };
    // Steps stay on one side of θ2 = 0, where the parametrisation folds; at 0 itself the θ2
    // derivatives are one-sided and skipped.
    const ref::Vec15 numeric = ref::numeric_gradient<15>(f, x, t2 > 0 ? t2 / 10 : 1e-7);
    CAPTURE(t2, analytic.transpose(), numeric.transpose());
    REQUIRE(analytic.allFinite());
    for (int i = 0; i < 15; ++i) {
      if (t2 == 0.0 && (i == 4 || i == 10 || i == 13)) continue;  // θ2 of A, B and the plane: one-sided kink
      REQUIRE(std::abs(analytic[i] - numeric[i]) < 1e-5);
    }
    // θ1 of the plane does nothing at the pole.
    if (t2 == 0.0) REQUIRE(g.d_plane[0] == 0.0);
  }
}

TEST_CASE("float reaches about 1e-5 of the size, double about 1e-12", "[distance][extremes][float]") {
  const auto cf = platonic_solid<float>(PlatonicSolid::cube, 1.0f);
  const Cylinder<float> yf(0.4f, 1.3f);
  std::mt19937_64 rng(74);
  double worst_float = 0, worst_double = 0;
  const ref::Zoo zoo;
  for (int i = 0; i < 50; ++i) {
    const auto pose = ref::random_pose(rng, 0.7), pose_b = ref::random_pose(rng, 0.7);
    const auto pd = to_placement(pose), qd = to_placement(pose_b);
    const Placement<float> pf{pd.translation.cast<float>(), pd.rotation.cast<float>()},
        qf{qd.translation.cast<float>(), qd.rotation.cast<float>()};
    const double expected = static_cast<double>(ref::polyhedron_signed_distance(zoo.cube, pd, zoo.cube, qd));
    worst_double = std::max(worst_double, std::abs(signed_distance(zoo.cube, pd, zoo.cube, qd).value - expected));
    worst_float = std::max(worst_float, std::abs(double(signed_distance(cf, pf, cf, qf).value) - expected));
    const float fy = signed_distance(yf, pf, yf, qf).value;
    REQUIRE(std::isfinite(fy));
    REQUIRE(std::abs(double(fy) - signed_distance(zoo.cylinder, pd, zoo.cylinder, qd).value) < 1e-4);
  }
  WARN("worst signed-distance error over 50 cube pairs: float " << worst_float << ", double " << worst_double);
  REQUIRE(worst_float < 1e-5);
  REQUIRE(worst_double < 1e-12);
}

TEST_CASE("non-finite placements are rejected, not evaluated", "[distance][errors]") {
  const double inf = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_AS(
      signed_distance(unit_cube, Placement<double>::translated({inf, 0, 0}), unit_cube, Placement<double>{}),
      invalid_input);
  Placement<double> bad;
  bad.rotation(1, 1) = std::nan("");
  REQUIRE_THROWS_AS(signed_distance(unit_cube, Placement<double>{}, unit_cube, bad), invalid_input);
}
