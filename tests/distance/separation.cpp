// The yes/no test of hard-particle Monte Carlo (distance/separation.hpp): `true` only for pairs
// whose reference distance exceeds the margin, and for nearly every pair clearly beyond it; the
// cached direction alone answers after a small move.
#include "support/reference.hpp"

#include <phipack/phipack.hpp>

#include <catch2/catch.hpp>

using phipack::Placement;
using phipack::Vec3;

TEST_CASE("proven_apart: never for pairs within the margin, and for pairs clearly beyond it",
          "[distance][separation]") {
  std::mt19937_64 rng(21);
  const ref::Zoo zoo;
  const std::array<const phipack::ConvexPolyhedron<double>*, 2> shapes{&zoo.cube, &zoo.poly20};
  int apart = 0, clear = 0;
  for (int i = 0; i < 400; ++i) {
    const auto& a = *shapes[static_cast<std::size_t>(i) % 2];
    const auto& b = *shapes[static_cast<std::size_t>(i / 2) % 2];
    const auto pa = phipack::to_placement(ref::random_pose(rng, 0.8)),
               pb = phipack::to_placement(ref::random_pose(rng, 0.8));
    const double truth = static_cast<double>(ref::polyhedron_signed_distance(a, pa, b, pb));
    for (const double margin : {0.0, 0.05}) {
      Vec3<double> axis = Vec3<double>::Zero();
      const bool yes = phipack::proven_apart(a, pa, b, pb, margin, axis);
      CAPTURE(i, margin, truth);
      if (yes) {
        CHECK(truth > margin);
        CHECK(axis.norm() == Approx(1));
        ++apart;
      }
      if (truth > margin + 1e-9) {
        ++clear;
        CHECK(yes);
      }
    }
  }
  CHECK(apart > 100);
  CHECK(clear > 100);
}

TEST_CASE("proven_apart: the cached direction answers alone, and a stale one is only a start",
          "[distance][separation]") {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const Placement<double> pa{};
  const Placement<double> pb = Placement<double>::translated({1.01, 0.2, 0.1});
  Vec3<double> axis = Vec3<double>::Zero();
  REQUIRE(phipack::proven_apart(cube, pa, cube, pb, 0.0, axis));
  // With no GJK iterations allowed, only the cached direction can prove it.
  const Placement<double> moved = Placement<double>::translated({1.008, 0.21, 0.1});
  CHECK(phipack::proven_apart(cube, pa, cube, moved, 0.0, axis, 0));
  Vec3<double> none = Vec3<double>::Zero();
  CHECK_FALSE(phipack::proven_apart(cube, pa, cube, moved, 0.0, none, 0));
  // A stale direction that no longer separates: GJK takes over and finds the new one.
  Vec3<double> stale(0, 1, 0);
  const Placement<double> above = Placement<double>::translated({0.1, 0.0, 1.02});
  CHECK(phipack::proven_apart(cube, pa, cube, above, 0.0, stale));
  CHECK(stale.z() > 0.99);
  // Overlapping, or closer than the margin: never.
  CHECK_FALSE(phipack::proven_apart(cube, pa, cube, Placement<double>::translated({0.999, 0, 0}), 0.0, stale));
  CHECK_FALSE(phipack::proven_apart(cube, pa, cube, Placement<double>::translated({1.01, 0, 0}), 0.02, stale));
}

TEST_CASE("proven_apart: spheres at 1e-12 of contact, and bad input", "[distance][separation]") {
  const phipack::Sphere<double> s(0.5);
  Vec3<double> axis = Vec3<double>::Zero();
  CHECK(phipack::proven_apart(s, Placement<double>{}, s, Placement<double>::translated({1 + 1e-12, 0, 0}), 0.0, axis));
  axis.setZero();
  CHECK_FALSE(
      phipack::proven_apart(s, Placement<double>{}, s, Placement<double>::translated({1 - 1e-12, 0, 0}), 0.0, axis));
  const phipack::Cylinder<double> c(0.3, 1.0);
  axis.setZero();
  CHECK(
      phipack::proven_apart(c, Placement<double>{}, s, Placement<double>::translated({0.8 + 1e-9, 0, 0.2}), 0.0, axis));
  axis.setZero();
  CHECK_FALSE(
      phipack::proven_apart(c, Placement<double>{}, s, Placement<double>::translated({0.8 - 1e-9, 0, 0.2}), 0.0, axis));
  CHECK_THROWS_AS(
      phipack::proven_apart(s, Placement<double>{}, s, Placement<double>::translated({NAN, 0, 0}), 0.0, axis),
      phipack::invalid_input);
  CHECK_THROWS_AS(phipack::proven_apart(s, Placement<double>{}, s, Placement<double>{}, NAN, axis),
                  phipack::invalid_input);
  CHECK_THROWS_AS(phipack::proven_apart(s, Placement<double>{}, s, Placement<double>{}, -0.1, axis),
                  phipack::invalid_input);
}
