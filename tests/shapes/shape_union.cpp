#include <catch2/catch.hpp>
#include <phipack/shapes/cylinder.hpp>
#include <phipack/shapes/shape_union.hpp>
#include <phipack/shapes/sphere.hpp>

using namespace phipack;

TEST_CASE("union of parts: volume, mean width of the hull, bounding radius", "[shapes][union]") {
  // Two unit spheres 4 apart: the hull is a capsule, mean width = 2r + segment/2 = 2 + 2.
  const Union<Sphere<double>, Sphere<double>> pair(
      Part<Sphere<double>>{Sphere<double>(1.0), Placement<double>::translated({-2, 0, 0})},
      Part<Sphere<double>>{Sphere<double>(1.0), Placement<double>::translated({2, 0, 0})});
  REQUIRE(pair.volume() == Approx(2 * 4.0 / 3.0 * 3.141592653589793));
  REQUIRE(pair.mean_width() == Approx(4.0).epsilon(1e-6));
  REQUIRE(pair.bounding_radius() == Approx(3.0));
  REQUIRE((pair.hull_support(Vec3<double>(1, 0, 0)) - Vec3<double>(3, 0, 0)).norm() < 1e-14);

  // A single part: the union is that part.
  const Union<Cylinder<double>> one(Part<Cylinder<double>>{Cylinder<double>(1.0, 3.0), {}});
  REQUIRE(one.mean_width() == Approx(Cylinder<double>(1.0, 3.0).mean_width()).epsilon(1e-6));
  static_assert(!ConvexShape<Union<Cylinder<double>>>, "a union must not pass for a convex shape");
  static_assert(ComposedShape<Union<Cylinder<double>>>);
}
