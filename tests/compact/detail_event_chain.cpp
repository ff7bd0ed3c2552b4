// The event chain's stages: the first contact along a line between two objects, by ray casts on
// their convex parts, and the entry of a line into a sphere (the broad phase of a stretch).
#include <phipack/compact/event_chain.hpp>
#include <phipack/phipack.hpp>

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;
using Ball = phipack::Sphere<double>;

phipack::Placement<double> at(double x, double y, double z) {
  phipack::Placement<double> p;
  p.translation = phipack::Vec3<double>(x, y, z);
  return p;
}

}  // namespace

TEST_CASE("event chain: the first contact along a line, for spheres and for cubes face to face", "[chain]") {
  const double gap = 1e-6;
  const phipack::Vec3<double> x(1, 0, 0);
  bool met = false;
  // Spheres of radius 0.5, centres 3 apart: they meet after 2, less the gap kept (2 to 2.5 gaps).
  const double t = phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(3, 0, 0), x, gap, 10.0, met);
  CHECK(met);
  CHECK(t >= 2 - 2.5 * gap);
  CHECK(t <= 2 - 2 * gap + 1e-12);
  // Moving away, or passing beside it: the limit, not met.
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(3, 0, 0), -x, gap, 10.0, met) == 10.0);
  CHECK_FALSE(met);
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(3, 1.5, 0), x, gap, 10.0, met) == 10.0);
  CHECK_FALSE(met);
  // Already touching (closer than two gaps): met at once going towards it, never going away.
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(1 + gap, 0, 0), x, gap, 1.0, met) == 0.0);
  CHECK(met);
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(1 + gap, 0, 0), -x, gap, 1.0, met) == 1.0);
  CHECK_FALSE(met);
  // Unit cubes face to face, 0.5 apart, one sliding along the other's normal.
  const Poly cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0).centered();
  const double c = phipack::detail::first_contact(cube, at(0, 0, 0), cube, at(1.5, 0.2, 0), x, gap, 10.0, met);
  CHECK(met);
  CHECK(c == Approx(0.5 - 2 * gap).margin(0.5 * gap));
  CHECK(c <= 0.5 - 2 * gap + 1e-12);
  // The sphere test that orders the candidates.
  CHECK(phipack::detail::sphere_entry(phipack::Vec3<double>(3, 0, 0), x, 1.0) == Approx(2));
  CHECK(phipack::detail::sphere_entry(phipack::Vec3<double>(0.5, 0, 0), x, 1.0) == 0.0);
  CHECK(std::isinf(phipack::detail::sphere_entry(phipack::Vec3<double>(-3, 0, 0), x, 1.0)));
  CHECK(std::isinf(phipack::detail::sphere_entry(phipack::Vec3<double>(3, 1.2, 0), x, 1.0)));
}
