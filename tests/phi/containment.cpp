#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

using namespace phipack;

TEST_CASE("containment of a cube in the cuboid: known values", "[phi][containment]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  const Cuboid<double> box(3, 2, 4);
  REQUIRE(containment_phi(cube, Placement<double>::translated({1.5, 1.0, 2.0}), box) == Approx(0.5));
  REQUIRE(containment_phi(cube, Placement<double>::translated({0.6, 1.0, 2.0}), box) == Approx(0.1));
  REQUIRE(containment_phi(cube, Placement<double>::translated({0.6, 1.0, 3.7}), box) == Approx(-0.2));
  REQUIRE(containment_phi(cube, Placement<double>::translated({0.6, 1.0, 2.0}), box, 0.1) == Approx(0.0).margin(1e-15));
  // Turned 45° about z, the half-extent along x and y is √2/2.
  const auto turned = to_placement(Pose<double>{{1.5, 1.0, 2.0}, {3.141592653589793 / 4, 0, 0}});
  REQUIRE(containment_phi(cube, turned, box) == Approx(1.0 - std::sqrt(0.5)));
  REQUIRE_THROWS_AS(Cuboid<double>(1, 0, 1), invalid_input);
  REQUIRE_THROWS_AS(Cuboid<double>(1, 1, -1), invalid_input);
  REQUIRE_THROWS_AS(Cuboid<double>(1, 1, std::nan("")), invalid_input);
}

TEST_CASE("containment agrees with testing the vertices", "[phi][containment]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(31);
  const Vec3<double> size(3, 3, 3);
  for (int i = 0; i < 200; ++i) {
    auto pose = ref::random_pose(rng, 1.2);
    pose.translation += Vec3<double>(1.5, 1.5, 1.5);
    const auto at = to_placement(pose);
    double slack = 1e300;
    for (const auto& v : zoo.poly20.vertices()) {
      const Vec3<double> p = at.to_world(v);
      slack = std::min({slack, p.minCoeff(), (size - p).minCoeff()});
    }
    REQUIRE(containment_phi(zoo.poly20, at, size) == Approx(slack).margin(1e-14));
  }
}

TEST_CASE("containment gradient (pose and container size) and split form", "[phi][containment][gradient]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(32);
  using V9 = Eigen::Matrix<double, 9, 1>;
  zoo.each([&](const auto& shape, const char* name) {
    for (int trial = 0; trial < 10; ++trial) {
      auto pose = ref::random_pose(rng, 0.5);
      V9 x;
      x << pose.translation + Vec3<double>(1.5, 1.6, 1.7), pose.euler, 3.0, 3.2, 3.4;
      const auto pose_of = [](const V9& y) { return Pose<double>{y.head<3>(), y.segment<3>(3)}; };
      const auto f = [&](const V9& y) {
        return containment_phi_gradient(shape, differentiable(pose_of(y)), Vec3<double>(y.tail<3>()), 0.01).value;
      };
      const auto g = containment_phi_gradient(shape, differentiable(pose_of(x)), Vec3<double>(x.tail<3>()), 0.01);
      V9 analytic;
      analytic << g.d_pose, g.d_size;
      const V9 numeric = ref::numeric_gradient<9>(f, x);
      CAPTURE(name, trial);
      REQUIRE((analytic - numeric).norm() < 1e-6 * (1 + analytic.norm()));
      REQUIRE(g.value ==
              Approx(containment_phi(shape, to_placement(pose_of(x)), Vec3<double>(x.tail<3>()), 0.01)).margin(1e-14));
      std::size_t count = 0;
      double low = 1e300;
      containment_phi_split(shape, differentiable(pose_of(x)), Vec3<double>(x.tail<3>()), 0.01,
                            [&](const ContainmentGradient<double>& t) {
                              ++count;
                              low = std::min(low, t.value);
                            });
      REQUIRE(count == 6 * piece_count(shape));
      REQUIRE(low == Approx(g.value).margin(1e-14));
    }
  });
}
