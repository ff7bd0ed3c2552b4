#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

using namespace phipack;

TEST_CASE("sphere-sphere closed form agrees with the signed distance", "[phi][exact]") {
  const Sphere<double> a(0.7), b(1.3);
  std::mt19937_64 rng(41);
  for (int i = 0; i < 50; ++i) {
    const auto pa = to_placement(ref::random_pose(rng, 1.5)), pb = to_placement(ref::random_pose(rng, 1.5));
    const double exact = phi(a, pa, b, pb);
    REQUIRE(exact == Approx((pa.translation - pb.translation).norm() - 2.0).margin(1e-15));
    REQUIRE(signed_distance(a, pa, b, pb).value == Approx(exact).margin(1e-10));
    REQUIRE(phi(a, pa, b, pb, 0.25) == Approx(exact - 0.25).margin(1e-15));
    const auto g = phi_gradient(a, pa.translation, b, pb.translation);
    Eigen::Matrix<double, 6, 1> x, analytic;
    x << pa.translation, pb.translation;
    analytic << g.d_a, g.d_b;
    const auto f = [&](const Eigen::Matrix<double, 6, 1>& y) {
      return phi(a, Placement<double>::translated(y.head<3>()), b, Placement<double>::translated(y.tail<3>()));
    };
    REQUIRE((ref::numeric_gradient<6>(f, x) - analytic).norm() < 1e-8);
  }
}

TEST_CASE("generic phi is the signed distance, adjusted by rho", "[phi]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  const Sphere<double> ball(0.5);
  REQUIRE(phi(cube, Placement<double>{}, ball, Placement<double>::translated({0, 0, 1.25})) ==
          Approx(0.25).epsilon(1e-12));
  REQUIRE(phi(cube, Placement<double>{}, ball, Placement<double>::translated({0, 0, 1.25}), 0.25) ==
          Approx(0).margin(1e-12));
  // Overlapping round shapes: EPA certifies to eps^(2/3) of the size (signed_distance.hpp).
  REQUIRE(phi(cube, Placement<double>{}, ball, Placement<double>::translated({0, 0, 0.75})) ==
          Approx(-0.25).margin(1e-10));
}
