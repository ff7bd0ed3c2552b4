// The interior filling factor's lattice count against volumes known exactly.
#include <phipack/pour/covered_fraction.hpp>
#include <phipack/shapes/generators.hpp>

#include <catch2/catch.hpp>

using phipack::Vec3;

TEST_CASE("covered_fraction counts the share of a box that placed polyhedra cover", "[pour][measure]") {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.6);  // side 1.6
  const Vec3<double> lo(-2, -2, -2), hi(2, 2, 2);
  SECTION("one cube, axis-aligned and turned, against its volume over the box's") {
    for (const double angle : {0.0, 0.4, 1.1}) {
      const phipack::Placement<double> at{
          Vec3<double>(0.05, -0.1, 0.02),
          Eigen::AngleAxisd(angle, Vec3<double>(1, 2, 3).normalized()).toRotationMatrix()};
      const double f = phipack::pour::covered_fraction({{&cube, at}}, lo, hi, 120);
      INFO("angle " << angle << ": " << f << " against " << cube.volume() / 64);
      // Faces along the lattice planes are the worst case, about (surface / volume) · h / 4 = 3.1 %
      // for h = 4 / 120; turned faces average out far better.
      CHECK(f == Approx(cube.volume() / 64).epsilon(angle == 0.0 ? 0.031 : 0.005));
    }
  }
  SECTION("objects outside the box count for nothing, and a box inside an object is covered") {
    const phipack::Placement<double> far{Vec3<double>(9, 9, 9), Eigen::Matrix3d::Identity()};
    CHECK(phipack::pour::covered_fraction({{&cube, far}}, lo, hi, 40) == 0.0);
    const phipack::Placement<double> here{Vec3<double>::Zero(), Eigen::Matrix3d::Identity()};
    CHECK(phipack::pour::covered_fraction({{&cube, here}}, Vec3<double>::Constant(-0.1), Vec3<double>::Constant(0.1),
                                          20) == 1.0);
  }
  CHECK_THROWS(phipack::pour::covered_fraction({}, hi, lo, 10));
}
