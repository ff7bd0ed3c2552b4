#include <catch2/catch.hpp>
#include <phipack/scene/profile.hpp>
#include <phipack/scene/shape_set.hpp>
#include <phipack/shapes/cylinder.hpp>
#include <phipack/shapes/oblique_cylinder.hpp>
#include <phipack/shapes/shape_union.hpp>
#include <phipack/shapes/sphere.hpp>

#include <numbers>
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

TEST_CASE("profile: round shapes, unions and mixed scenes, cut and whole, against closed forms", "[profile]") {
  const double pi = std::numbers::pi;
  const Sphere<double> ball(1.0);
  const Placement<double> at{{0, 0, 0}, Mat3<double>::Identity()};
  const Vec3<double> big = Vec3<double>::Constant(10);
  // Whole: exact. Half (cut through its centre): half, to the mesh's accuracy.
  CHECK(volume_in_box(ball, at, -big, big) == Approx(4 * pi / 3).epsilon(1e-14));
  CHECK(volume_in_box(ball, at, Vec3<double>(0, -10, -10), big) == Approx(2 * pi / 3).epsilon(1e-3));
  // A cap of height 0.5: π h² (3r − h) / 3.
  CHECK(volume_below(ball, at, Vec3<double>::UnitZ(), -0.5) == Approx(pi * 0.25 * 2.5 / 3).epsilon(2e-3));
  // A cylinder along z (radius 0.5, length 2) cut at z = 0.25: 0.75 of its length below.
  const Cylinder<double> rod(0.5, 2.0);
  CHECK(volume_below(rod, at, Vec3<double>::UnitZ(), 0.25) == Approx(pi * 0.25 * 1.25).epsilon(1e-3));
  // Lying along x (turned about y), cut lengthwise through its axis: half.
  const Placement<double> lying{
      {0, 0, 0}, rotation_from_quaternion(Eigen::Quaterniond(Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitY())))};
  CHECK(volume_below(rod, lying, Vec3<double>::UnitZ(), 0.0) == Approx(pi * 0.25).epsilon(1e-3));
  // An oblique cylinder's slice between its bases' planes is a right cylinder's of that height
  // (its axis 2 long at 30°: the bases at z = ±cos 30°).
  const auto leaning = ObliqueCylinder<double>::inclined(0.5, 2.0, pi / 6);
  const double h = leaning.height();
  CHECK(volume_in_box(leaning, at, -big, Vec3<double>(10, 10, 0.5)) ==
        Approx(leaning.volume() * (0.5 + h / 2) / h).epsilon(1e-3));
  // A union counts its parts; a shape set's member its own shape.
  using Dumbbell = Union<Sphere<double>, Sphere<double>>;
  const Dumbbell pair(Part<Sphere<double>>{ball, Placement<double>::translated({0, 0, -2})},
                      Part<Sphere<double>>{ball, Placement<double>::translated({0, 0, 2})});
  CHECK(volume_below(pair, at, Vec3<double>::UnitZ(), 0.0) == Approx(4 * pi / 3).epsilon(1e-14));
  using Mixed = ShapeSet<Cylinder<double>, ConvexPolyhedron<double>>;
  Packing<Mixed> scene({Mixed(rod), Mixed(platonic_solid<double>(PlatonicSolid::cube, 1.0))}, {0, 1},
                       {{{1, 1, 1}, Mat3<double>::Identity()}, {{3, 1, 0.5}, Mat3<double>::Identity()}},
                       Container{Vec3<double>(4, 2, 2)});
  // The layer z ∈ [0, 1]: half the rod (π/4 · 0.25 · 2 / 2) and the whole cube, over 4 × 2 × 1.
  CHECK(density_in_box(scene, Vec3<double>::Zero(), Vec3<double>(4, 2, 1)) ==
        Approx((pi * 0.25 + 1) / 8).epsilon(1e-3));
  const auto profile = packing_profile(scene, 0.25, 2, 0.0);
  CHECK(profile.box == Approx((2 * pi * 0.25 + 1) / 16).epsilon(1e-12));
  REQUIRE_THROWS_WITH(density_in_box(scene, Vec3<double>::Zero(), Vec3<double>(4, 0, 1)), Catch::Contains("lo < hi"));
}

namespace {
struct Ball {  // the library does not know this shape: only its support function
  using scalar_type = double;
  double r = 1;
  Vec3<double> support(const Vec3<double>& n) const {
    return n.norm() > 0 ? Vec3<double>(r * n.normalized()) : Vec3<double>::Zero();
  }
  double volume() const { return 4 * std::numbers::pi / 3 * r * r * r; }
  double mean_width() const { return 2 * r; }
  double bounding_radius() const { return r; }
};
}  // namespace

TEST_CASE("profile: a user's convex shape is clipped as the hull of its support points", "[profile]") {
  const Placement<double> at{{0, 0, 0}, Mat3<double>::Identity()};
  CHECK(volume_below(Ball{}, at, Vec3<double>::UnitX(), 0.0) == Approx(2 * std::numbers::pi / 3).epsilon(1e-3));
}
