#include <catch2/catch.hpp>
#include <numbers>
#include <phipack/phipack.hpp>
#include <phipack/scene/shape_set.hpp>

using namespace phipack;

TEST_CASE("a scene's shape set dispatches to the concrete pair, with nothing else compiled", "[scene]") {
  using Set = ShapeSet<Sphere<double>, Cylinder<double>>;  // a cylinder-and-sphere scene: no polyhedra
  const std::vector<Set> scene{Sphere<double>(0.5), Cylinder<double>(0.4, 1.3)};
  const auto at = [](double x) { return Placement<double>::translated({x, 0, 0}); };
  REQUIRE(phi(scene[0], at(0), scene[0], at(1.5)) == Approx(0.5));  // closed form
  REQUIRE(phi(scene[0], at(0), scene[1], at(1.5)) == Approx(0.6));  // signed distance
  REQUIRE(signed_distance(scene[1], at(0), scene[1], at(1.0)).value == Approx(0.2));
  REQUIRE(quasi_phi(scene[1], at(0), scene[1], at(-1.0), Plane<double>{Vec3<double>::UnitX(), 0.5}) == Approx(0.1));
  REQUIRE(containment_phi(scene[1], Placement<double>::translated({1, 1, 1}), Vec3<double>(2, 2, 2)) == Approx(0.35));
  REQUIRE(bounding_radius(scene[0]) == 0.5);
  static_assert(std::variant_size_v<Set> == 2);
}

TEST_CASE("a mixed scene's members answer every shape query: proven apart, volume, mean width, support", "[scene]") {
  using Poly = ConvexPolyhedron<double>;
  using Pair = Union<Sphere<double>, Sphere<double>>;
  using Set = ShapeSet<Cylinder<double>, Poly, Pair>;
  const Set cylinder = Cylinder<double>(0.5, 2.0);
  const Set cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  const Set dumbbell = Pair(Part<Sphere<double>>{Sphere<double>(0.5), Placement<double>::translated({0, 0, -1})},
                            Part<Sphere<double>>{Sphere<double>(0.5), Placement<double>::translated({0, 0, 1})});
  const auto at = [](double x, double z = 0) { return Placement<double>::translated({x, 0, z}); };
  Vec3<double> axis = Vec3<double>::Zero();
  // The cylinder (radius 0.5) and the cube (half edge 0.5) are 0.2 apart at a distance of 1.2.
  REQUIRE(proven_apart(cylinder, at(0), cube, at(1.2), 0.1, axis));
  REQUIRE(axis.normalized().isApprox(Vec3<double>::UnitX(), 1e-6));
  REQUIRE_FALSE(proven_apart(cylinder, at(0), cube, at(1.2), 0.3, axis));
  REQUIRE_FALSE(proven_apart(cylinder, at(0), cube, at(0.9), 0.0, axis));
  // The union by its parts (balls of radius 0.5 at z = ±1): the cube beside the upper ball, then
  // between the balls.
  axis.setZero();
  REQUIRE_FALSE(proven_apart(dumbbell, at(0), cube, at(0.95, 1), 0.0, axis));
  REQUIRE(proven_apart(dumbbell, at(0), cube, at(1.05, 1), 0.0, axis));
  REQUIRE_FALSE(
      proven_apart(dumbbell, at(0), cube, at(0.3, 0.1), 0.0, axis));  // its top face above the upper ball's bottom
  REQUIRE(proven_apart(dumbbell, at(0), cube, at(1.1), 0.05, axis));
  REQUIRE(volume(cylinder) == Approx(std::numbers::pi * 0.25 * 2));
  REQUIRE(volume(cube) == Approx(1.0));
  REQUIRE(volume(dumbbell) == Approx(2 * 4.0 / 3 * std::numbers::pi * 0.125));
  REQUIRE(mean_width(cube) == Approx(1.5));  // a cube's mean width is 3/2 its edge
  REQUIRE(support(cube, Vec3<double>(1, 1, 1)).isApprox(Vec3<double>(0.5, 0.5, 0.5)));
  REQUIRE(support(dumbbell, Vec3<double>(0, 0, 1)).isApprox(Vec3<double>(0, 0, 1.5)));
  REQUIRE(support(cylinder, Vec3<double>(0, 0, -1)).z() == Approx(-1.0));
  REQUIRE(bounding_radius(dumbbell) == Approx(1.5));
}
