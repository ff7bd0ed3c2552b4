#include <catch2/catch.hpp>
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
