#include <catch2/catch.hpp>
#include <phipack/core/rotation.hpp>

#include "support/reference.hpp"

using namespace phipack;

TEST_CASE("M(theta) is Rz(t1) Rx(t2) Rz(t3), orthonormal with det 1", "[core][rotation]") {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Vec3<double> t = ref::random_pose(rng, 1).euler;
    const Mat3<double> m = euler_zxz(t);
    const Mat3<double> expected =
        (Eigen::AngleAxisd(t[0], Vec3<double>::UnitZ()) * Eigen::AngleAxisd(t[1], Vec3<double>::UnitX()) *
         Eigen::AngleAxisd(t[2], Vec3<double>::UnitZ()))
            .toRotationMatrix();
    REQUIRE((m - expected).norm() < 1e-14);
    REQUIRE((m * m.transpose() - Mat3<double>::Identity()).norm() < 1e-14);
    REQUIRE(m.determinant() == Approx(1.0).epsilon(1e-14));
  }
}

TEST_CASE("dM/dtheta matches central differences", "[core][rotation]") {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 20; ++i) {
    const Vec3<double> t = ref::random_pose(rng, 1).euler;
    const auto d = euler_zxz_derivatives(t);
    for (int k = 0; k < 3; ++k) {
      Vec3<double> up = t, down = t;
      up[k] += 1e-6;
      down[k] -= 1e-6;
      const Mat3<double> fd = (euler_zxz(up) - euler_zxz(down)) / 2e-6;
      REQUIRE((fd - d[static_cast<std::size_t>(k)]).norm() < 1e-8);
    }
  }
}

TEST_CASE("Euler angles round-trip, including the gimbal-lock points", "[core][rotation]") {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Mat3<double> m = euler_zxz(ref::random_pose(rng, 1).euler);
    REQUIRE((euler_zxz(euler_zxz_from_matrix(m)) - m).norm() < 1e-12);
  }
  // theta2 = 0: only theta1 + theta3 matters; the inverse puts it all into theta1.
  const Mat3<double> lock = euler_zxz(0.3, 0.0, 0.4);
  const Vec3<double> back = euler_zxz_from_matrix(lock);
  REQUIRE(back[0] == Approx(0.7));
  REQUIRE(back[2] == 0.0);
  REQUIRE((euler_zxz(back) - lock).norm() < 1e-14);
  // theta2 = pi: only theta1 - theta3 matters.
  const Mat3<double> flip = euler_zxz(0.3, 3.141592653589793, 0.4);
  REQUIRE((euler_zxz(euler_zxz_from_matrix(flip)) - flip).norm() < 1e-12);
  // At theta2 = 0 the derivatives in theta1 and theta3 coincide: the parametrisation loses rank.
  const auto d = euler_zxz_derivatives(Vec3<double>(0.3, 0.0, 0.4));
  REQUIRE((d[0] - d[2]).norm() < 1e-15);
}

TEST_CASE("plane normal is unit, its derivatives and inverse are right", "[core][rotation]") {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 20; ++i) {
    const Vec3<double> t = ref::random_pose(rng, 1).euler;
    const Vec3<double> n = plane_normal(t[0], t[1]);
    REQUIRE(n.norm() == Approx(1.0).epsilon(1e-15));
    REQUIRE((n - euler_zxz(t).col(2)).norm() < 1e-15);
    const auto d = plane_normal_derivatives(t[0], t[1]);
    REQUIRE(((plane_normal(t[0] + 1e-6, t[1]) - plane_normal(t[0] - 1e-6, t[1])) / 2e-6 - d[0]).norm() < 1e-8);
    REQUIRE(((plane_normal(t[0], t[1] + 1e-6) - plane_normal(t[0], t[1] - 1e-6)) / 2e-6 - d[1]).norm() < 1e-8);
    const Vec2<double> a = plane_angles(Vec3<double>(3.0 * n));
    REQUIRE((plane_normal(a[0], a[1]) - n).norm() < 1e-14);
  }
  REQUIRE((plane_normal(0.0, 0.0) - Vec3<double>::UnitZ()).norm() == 0.0);
  REQUIRE_THROWS_AS(plane_angles(Vec3<double>(Vec3<double>::Zero())), invalid_input);
  REQUIRE_THROWS_AS(plane_angles(Vec3<double>(std::nan(""), 0, 1)), invalid_input);
}
