// The contact scale of one pair (detail::contact_scale), the step of the scale distribution that
// its histogram rounds into bins: exact for cubes face to face.
#include <phipack/phipack.hpp>
#include <phipack/scene/pressure.hpp>

#include <catch2/catch.hpp>

TEST_CASE("pressure: the contact scale of cubes face to face is exact to 1e-8", "[pressure]") {
  // Unit cubes 1.25 apart along x touch at (1 − x)·1.25 = 1, x = 0.2.
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const phipack::Placement<double> a = phipack::Placement<double>::translated({0, 0, 0});
  const phipack::Placement<double> b = phipack::Placement<double>::translated({1.25, 0, 0});
  bool stopped = false;
  const double x = phipack::detail::contact_scale(cube, a, cube, b, 0.5, stopped);
  CHECK(x == Approx(0.2).margin(1e-8));
  CHECK_FALSE(stopped);
}
