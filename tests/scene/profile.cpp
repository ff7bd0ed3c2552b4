#include <catch2/catch.hpp>
#include <phipack/scene/profile.hpp>
#include <phipack/shapes/generators.hpp>

#include <Eigen/Geometry>

using namespace phipack;

TEST_CASE("profile: the volume under a plane is exact for a cube and adds up for any plane", "[profile]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 2.0);  // 8, centred at the origin
  const Placement<double> at{{5, 5, 5}, Mat3<double>::Identity()};
  const Vec3<double> z(0, 0, 1);
  CHECK(volume_below(cube, at, z, 3.0) == 0);
  CHECK(volume_below(cube, at, z, 7.0) == Approx(8));
  CHECK(volume_below(cube, at, z, 4.5) == Approx(2));  // a 2 × 2 × 0.5 slab
  CHECK(volume_below(cube, at, z, 5.0) == Approx(4));
  // A turned cube: a plane through its centre halves it, and the two sides of any plane add up.
  const Placement<double> turned{{5, 5, 5},
                                 Eigen::AngleAxisd(0.7, Vec3<double>(1, 2, 3).normalized()).toRotationMatrix()};
  const Vec3<double> n = Vec3<double>(0.3, -0.5, 0.8).normalized();
  CHECK(volume_below(cube, turned, n, n.dot(turned.translation)) == Approx(4));
  for (double c : {7.0, 7.5, 8.2, 9.0})
    CHECK(volume_below(cube, turned, n, c) + volume_below(cube, turned, Vec3<double>(-n), -c) == Approx(8));
  // A corner cut off a cube is a tetrahedron: the plane x + y + z = c through three edges at 1.
  const Placement<double> origin{{1, 1, 1}, Mat3<double>::Identity()};
  CHECK(volume_below(cube, origin, Vec3<double>::Ones().normalized(), 1 / std::sqrt(3.0)) == Approx(1.0 / 6));
}

TEST_CASE("profile: the volume inside a box clips by every wall that cuts", "[profile]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 2.0);
  const Placement<double> at{{1, 1, 1}, Mat3<double>::Identity()};  // [0, 2]³
  CHECK(volume_in_box(cube, at, Vec3<double>::Zero(), Vec3<double>::Constant(10)) == Approx(8));
  CHECK(volume_in_box(cube, at, Vec3<double>(0.5, 0.5, 0.5), Vec3<double>(1.5, 1.75, 4)) == Approx(1.0 * 1.25 * 1.5));
  CHECK(volume_in_box(cube, at, Vec3<double>(3, 0, 0), Vec3<double>(4, 4, 4)) == 0);
}

TEST_CASE("profile: a cube on the floor fills the floor's first slabs and nothing further", "[profile]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  Packing<ConvexPolyhedron<double>> p({cube}, {0}, {{{2, 2, 0.5}, Mat3<double>::Identity()}},
                                      Container{Vec3<double>(4, 4, 8)});
  const auto profile = packing_profile(p, 0.25, 6, 1.0);
  REQUIRE(profile.walls.size() == 6);
  CHECK(profile.walls[4].wall == "floor");
  // The floor's slabs: a 1 × 1 × 0.25 slice of the cube over a 2 × 2 cross-section, four slabs up.
  for (int k = 0; k < 6; ++k)
    CHECK(profile.walls[4].fraction[std::size_t(k)] == Approx(k < 4 ? 0.25 : 0.0).margin(1e-12));
  // The side walls' cross-sections keep z ≥ 1 (the skin): the cube is not in them.
  CHECK(profile.walls[0].fraction[0] == Approx(0).margin(1e-12));
  CHECK(profile.walls[0].fraction[5] == Approx(0).margin(1e-12));
  CHECK(profile.box == Approx(1.0 / 128));
  CHECK(profile.interior == Approx(0).margin(1e-12));  // z ≥ 1 keeps none of it
  REQUIRE_THROWS_WITH(packing_profile(p, 0.25, 9, 1.0), Catch::Contains("middle"));
  REQUIRE_THROWS_WITH(packing_profile(p, 0, 2, 1.0), Catch::Contains("bin"));
}
