#include <catch2/catch.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/dilute.hpp>

using namespace phipack;

namespace {
using Mixed = ShapeSet<Cylinder<double>, ConvexPolyhedron<double>>;
std::vector<Mixed> cylinders_and_cubes() {
  return {Mixed(Cylinder<double>(0.3, 1.2)), Mixed(platonic_solid<double>(PlatonicSolid::cube, 0.7))};
}
}  // namespace

TEST_CASE("dilute_walled_packing: a mixed scene inside its box, apart, the same from the same seed", "[scene]") {
  const auto p = dilute_walled_packing(
      cylinders_and_cubes(), 50, [](std::size_t k) { return k % 2; }, 7, 1.05, 3);
  REQUIRE(p.size() == 50);
  REQUIRE(p.container().has_value());
  const double step = 2 * 1.05 * std::max(Cylinder<double>(0.3, 1.2).bounding_radius(), std::sqrt(3.0) * 0.35);
  // Three by three sites across the floor, six layers for 50 objects.
  CHECK(p.container()->size.isApprox(step * Vec3<double>(3, 3, 6)));
  const auto c = certify(p);
  CHECK(c.holds());
  CHECK(c.min_distance > 0.05 * step / 2 - 1e-12);  // (spacing − 1) × the largest bounding diameter, at least
  CHECK(c.worst_outside <= 0);                      // every object proven inside
  const auto again = dilute_walled_packing(
      cylinders_and_cubes(), 50, [](std::size_t k) { return k % 2; }, 7, 1.05, 3);
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(again.placement(i).translation == p.placement(i).translation);
  const auto other = dilute_walled_packing(
      cylinders_and_cubes(), 50, [](std::size_t k) { return k % 2; }, 8, 1.05, 3);
  CHECK(other.placement(0).rotation != p.placement(0).rotation);
  REQUIRE_THROWS_WITH(dilute_walled_packing(
                          std::vector<Mixed>{}, 5, [](std::size_t) { return 0; }, 1),
                      Catch::Contains("needs a shape"));
  REQUIRE_THROWS_WITH(dilute_walled_packing(
                          cylinders_and_cubes(), 5, [](std::size_t) { return 0; }, 1, 0.9),
                      Catch::Contains("spacing"));
}

TEST_CASE("dilute_walled_packing: the loose start settles under gravity and stays certified", "[scene]") {
  auto p = dilute_walled_packing(
      cylinders_and_cubes(), 40, [](std::size_t k) { return k % 2; }, 3, 1.05, 4);
  MonteCarloOptions o;
  o.sweeps = 200;
  o.threads = 1;
  const auto report = monte_carlo_compact(p, o);
  CHECK(report.potential_after < report.potential_before);
  CHECK(certify(p).holds());
  // The periodic start of the same scene, for npt_compress.
  const auto cell = dilute_packing(
      cylinders_and_cubes(), 27, [](std::size_t k) { return k % 2; }, 3);
  CHECK(cell.periodic_cell().has_value());
  CHECK(certify(cell).holds());
}
