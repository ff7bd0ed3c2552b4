#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

using namespace phipack;

namespace {
using Dumbbell = Union<Cylinder<double>, Sphere<double>, Sphere<double>>;
Dumbbell dumbbell() {
  return Dumbbell(Part<Cylinder<double>>{Cylinder<double>(0.1, 2.0), {}},
                  Part<Sphere<double>>{Sphere<double>(0.3), Placement<double>::translated({0, 0, 1})},
                  Part<Sphere<double>>{Sphere<double>(0.3), Placement<double>::translated({0, 0, -1})});
}
}  // namespace

TEST_CASE("union phi is the minimum over part pairs", "[phi][union]") {
  const auto d = dumbbell();
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  // Cube beside the top ball: 1.0 − 0.5 − 0.3 = 0.2.
  REQUIRE(phi(d, Placement<double>{}, cube, Placement<double>::translated({1.0, 0, 1.0})) ==
          Approx(0.2).epsilon(1e-10));
  REQUIRE(phi(cube, Placement<double>::translated({1.0, 0, 1.0}), d, Placement<double>{}) ==
          Approx(0.2).epsilon(1e-10));
  // Two dumbbells crossed at right angles with axes 1 apart: the balls are off to the sides
  // (√2 − 0.4 from the other rod), so the rods decide: 1 − 2 · 0.1.
  const auto crossed = to_placement(Pose<double>{{1.0, 0, 0}, {0, 3.141592653589793 / 2, 0}});
  REQUIRE(phi(d, Placement<double>{}, d, crossed) == Approx(0.8).epsilon(1e-9));
  // Containment: the balls reach 1.3 from the centre along z.
  REQUIRE(containment_phi(d, Placement<double>::translated({1, 1, 1.5}), Vec3<double>(2, 2, 3)) == Approx(0.2));
}

TEST_CASE("union quasi-phi: one plane per part pair, exact gradients", "[phi][union][gradient]") {
  const auto d = dumbbell();
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 10; ++trial) {
    const Pose<double> pa = ref::random_pose(rng, 1.0), pb = ref::random_pose(rng, 1.0);
    std::array<SeparatingPlane<double>, 3> planes;
    std::uniform_real_distribution<double> u(-1, 1);
    for (auto& p : planes) p = {3 * u(rng), 0.2 + 2.5 * std::abs(u(rng)), u(rng)};
    using V21 = Eigen::Matrix<double, 21, 1>;
    V21 x;
    x << pa.translation, pa.euler, pb.translation, pb.euler, planes[0].theta1, planes[0].theta2, planes[0].mu,
        planes[1].theta1, planes[1].theta2, planes[1].mu, planes[2].theta1, planes[2].theta2, planes[2].mu;
    const auto unpack = [](const V21& y) {
      std::array<SeparatingPlane<double>, 3> p;
      for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] = {y[12 + 3 * k], y[13 + 3 * k], y[14 + 3 * k]};
      return p;
    };
    const auto f = [&](const V21& y) {
      const auto p = unpack(y);
      return quasi_phi_gradient(d, differentiable(Pose<double>{y.head<3>(), y.segment<3>(3)}), cube,
                                differentiable(Pose<double>{y.segment<3>(6), y.segment<3>(9)}),
                                std::span<const SeparatingPlane<double>>(p), 0.02)
          .value;
    };
    const auto g = quasi_phi_gradient(d, differentiable(pa), cube, differentiable(pb),
                                      std::span<const SeparatingPlane<double>>(planes), 0.02);
    V21 analytic = V21::Zero();
    analytic.head<6>() = g.d_a;
    analytic.segment<6>(6) = g.d_b;
    analytic.segment<3>(12 + 3 * static_cast<int>(g.plane)) = g.d_plane;
    const V21 numeric = ref::numeric_gradient<21>(f, x);
    CAPTURE(trial);
    REQUIRE((analytic - numeric).norm() < 1e-6 * (1 + analytic.norm()));
    std::array<Plane<double>, 3> fast;
    for (std::size_t k = 0; k < 3; ++k) fast[k] = planes[k].plane();
    REQUIRE(quasi_phi(d, to_placement(pa), cube, to_placement(pb), std::span<const Plane<double>>(fast), 0.02) ==
            Approx(g.value).margin(1e-14));
  }
  std::array<Plane<double>, 2> wrong{};
  REQUIRE_THROWS_AS(quasi_phi(d, Placement<double>{}, cube, Placement<double>{}, std::span<const Plane<double>>(wrong)),
                    invalid_input);
}
