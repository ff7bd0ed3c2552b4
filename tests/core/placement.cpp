#include <catch2/catch.hpp>
#include <phipack/core/placement.hpp>

using namespace phipack;

TEST_CASE("placements map local points and compose", "[core][placement]") {
  const auto outer = to_placement(Pose<double>{{1, 2, 3}, {0.3, 0.5, 0.7}});
  const auto inner = to_placement(Pose<double>{{-1, 0.5, 2}, {1.1, -0.2, 0.4}});
  const Vec3<double> p(0.2, -0.3, 0.9);
  REQUIRE((outer.compose(inner).to_world(p) - outer.to_world(inner.to_world(p))).norm() < 1e-14);
  REQUIRE((outer.direction_to_local(outer.rotation * p) - p).norm() < 1e-14);
  REQUIRE(rotation_from_quaternion(Eigen::Quaterniond(2, 0, 0, 0)).isIdentity());
  REQUIRE_THROWS_AS(rotation_from_quaternion(Eigen::Quaterniond(0, 0, 0, 0)), invalid_input);
  REQUIRE_THROWS_AS(to_placement(Pose<double>{{1, std::numeric_limits<double>::infinity(), 0}, {0, 0, 0}}),
                    invalid_input);
  REQUIRE_THROWS_AS(to_placement(Pose<double>{{0, 0, 0}, {std::nan(""), 0, 0}}), invalid_input);
}
