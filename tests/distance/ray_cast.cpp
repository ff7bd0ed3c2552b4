// The GJK ray cast against closed forms (spheres, cubes face to face) and against contact_along
// on random polyhedra: every travel it reports keeps the gap, and a contact is within the
// tolerance of it.
#include <phipack/distance/contact_along.hpp>
#include <phipack/distance/ray_cast.hpp>
#include <phipack/shapes/generators.hpp>
#include <phipack/shapes/sphere.hpp>

#include <catch2/catch.hpp>

#include <random>

using phipack::Placement;
using phipack::RayCastStatus;
using phipack::Vec3;

TEST_CASE("ray_cast: spheres and cubes meet where their gap reaches the target", "[distance][ray_cast]") {
  const phipack::Sphere<double> a(1.0), b(0.5);
  const auto pb = Placement<double>::translated({5, 0, 0});
  const Vec3<double> x(1, 0, 0);
  const auto c = phipack::ray_cast(a, Placement<double>{}, b, pb, x, 0.1, 1e-9);
  REQUIRE(c.status == RayCastStatus::contact);
  CHECK(c.travel <= 5 - 1.6 + 1e-12);  // never past the gap
  CHECK(c.travel >= 5 - 1.6 - 1e-9);
  CHECK(c.normal.dot(x) == Approx(1));
  // At an angle, the closed form is the root of |(5, 0) − t·u| = 1.6.
  const Vec3<double> u = Vec3<double>(1, 0.2, 0).normalized();
  const double t = 5 * u[0] - std::sqrt(1.6 * 1.6 - 25 * u[1] * u[1]);
  CHECK(phipack::ray_cast(a, Placement<double>{}, b, pb, u, 0.1, 1e-9).travel == Approx(t).margin(1e-8));
  // Away, beside, beyond the limit, already within the gap.
  CHECK(phipack::ray_cast(a, Placement<double>{}, b, pb, Vec3<double>(-x), 0.1, 1e-9).status == RayCastStatus::none);
  CHECK(phipack::ray_cast(a, Placement<double>{}, b, pb, Vec3<double>(0, 1, 0), 0.1, 1e-9).status ==
        RayCastStatus::none);
  const auto far = phipack::ray_cast(a, Placement<double>{}, b, pb, x, 0.1, 1e-9, 2.0);
  CHECK(far.status == RayCastStatus::beyond_limit);
  CHECK(far.travel == 2.0);
  CHECK(
      phipack::ray_cast(a, Placement<double>{}, b, Placement<double>::translated({1.55, 0, 0}), x, 0.1, 1e-9).status ==
      RayCastStatus::start_within);
  // Unit cubes, one slid 0.5 along the other's face normal (offset sideways: a face contact).
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0).centered();
  const auto f =
      phipack::ray_cast(cube, Placement<double>{}, cube, Placement<double>::translated({1.5, 0.2, 0.1}), x, 1e-7, 1e-8);
  REQUIRE(f.status == RayCastStatus::contact);
  CHECK(f.travel == Approx(0.5 - 1e-7).margin(1e-8));
  CHECK(f.travel <= 0.5 - 1e-7 + 1e-15);
  CHECK(f.normal.dot(x) == Approx(1).margin(1e-9));
}

TEST_CASE("ray_cast: bad input is refused with a sentence", "[distance][ray_cast]") {
  const phipack::Sphere<double> a(1.0);
  const auto pb = Placement<double>::translated({5, 0, 0});
  const Vec3<double> x(1, 0, 0);
  const double nan = std::nan("");
  CHECK_THROWS_AS(phipack::ray_cast(a, Placement<double>{}, a, pb, Vec3<double>(Vec3<double>::Zero()), 0.1, 1e-9),
                  phipack::invalid_input);
  CHECK_THROWS_AS(phipack::ray_cast(a, Placement<double>{}, a, pb, Vec3<double>(nan, 0, 0), 0.1, 1e-9),
                  phipack::invalid_input);
  CHECK_THROWS_AS(phipack::ray_cast(a, Placement<double>{}, a, pb, x, -0.1, 1e-9), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::ray_cast(a, Placement<double>{}, a, pb, x, 0.1, 0.0), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::ray_cast(a, Placement<double>{}, a, pb, x, 0.1, 1e-9, nan), phipack::invalid_input);
}

TEST_CASE("ray_cast: on random polyhedra it finds contact_along's contacts, within the gap's band",
          "[distance][ray_cast]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  const auto turn = [&] {
    return phipack::rotation_from_quaternion(Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized());
  };
  const double gap = 1e-7, tolerance = 0.5e-7;
  int contacts = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto a = phipack::random_convex_polyhedron<double>(std::uint64_t(trial % 17 + 1));
    const auto b = phipack::random_convex_polyhedron<double>(std::uint64_t(trial % 13 + 50));
    Placement<double> pa, pb;
    pa.rotation = turn();
    pb.rotation = turn();
    pb.translation = Vec3<double>(g(rng), g(rng), g(rng)).normalized() * 3.5;
    if (!(phipack::signed_distance(a, pa, b, pb).value > 1e-3)) continue;
    const Vec3<double> u = (pb.translation + 0.7 * Vec3<double>(g(rng), g(rng), g(rng))).normalized();
    phipack::ContactAlongOptions<double> o;
    o.target = gap;
    o.slack = tolerance;
    o.limit = 10;
    const auto newton = phipack::contact_along(a, pa, b, pb, u, o);
    const auto cast = phipack::ray_cast(a, pa, b, pb, u, gap, tolerance, 10.0);
    INFO("trial " << trial);
    REQUIRE((cast.status == RayCastStatus::contact) == (newton.status == phipack::ContactStatus::contact));
    if (cast.status != RayCastStatus::contact) continue;
    ++contacts;
    Placement<double> at = pa;
    at.translation += cast.travel * u;
    const double reached = phipack::signed_distance(a, at, b, pb).value;
    CHECK(reached >= gap * (1 - 1e-6));
    CHECK(reached <= gap + tolerance * (1 + 1e-6));
  }
  CHECK(contacts > 100);
}
