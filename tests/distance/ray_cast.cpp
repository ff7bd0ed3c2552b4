// The GJK ray cast against closed forms (spheres, cubes face to face) and against contact_along
// on random polyhedra: every travel it reports keeps the gap, and a contact is within the
// tolerance of it.
#include <phipack/distance/contact_along.hpp>
#include <phipack/distance/ray_cast.hpp>
#include <phipack/shapes/cylinder.hpp>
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

// Two needles (aspects 566 and 283) end to end: their support points make a tetrahedron 7e6 long
// and 1e-5 thick, whose triple products once put the ray's point inside it and claimed a contact
// 2e-5 short, where the tolerance is 5.6e-6 (found by the fuzzer).
TEST_CASE("ray_cast: needles end to end are not met short of the gap by a flat tetrahedron", "[distance][ray_cast]") {
  const phipack::Cylinder<double> a(12578.60133754948, 7121533.6286024861), b(7121.5336286024867, 4031945.9900456993);
  Placement<double> pa, pb;
  pa.translation = Vec3<double>(-4260.4628403820579, -3988.0656523013022, 0);
  pa.rotation << -0.96671840426918842, 0.13376106428812512, 0.21809058789352204, 0.25584277759443202,
      0.50542479188898093, 0.82406932529778476, 0, 0.85243988493294254, -0.5228252505144636;
  pb.translation = Vec3<double>(-4260.4628403820579, -3988.0656523015246, 7676266.2211536327);
  pb.rotation << -0.96667929397444352, -0.25592612777011536, 0.0057410561455273398, 0.25599051269393786,
      -0.96643586094525846, 0.021692950230251001, -3.430213600191648e-06, 0.022439781718900004, 0.99974819638979184;
  const Vec3<double> u(-0.032544, 0.014003, 7676266.222485);
  const double gap = 0.0055767746051116141, tolerance = 5.5767746051116142e-06;
  const auto cast = phipack::ray_cast(a, pa, b, pb, u, gap, tolerance, 5576.7746051116137);
  Placement<double> at = pa;
  at.translation += cast.travel * u;
  const auto d = phipack::signed_distance(a, at, b, pb);
  INFO("status " << int(cast.status) << " travel " << cast.travel << " distance " << d.lower << " … " << d.upper);
  CHECK(d.upper >= gap);  // the travel keeps the gap
  if (cast.status == RayCastStatus::contact) CHECK(d.lower <= gap + tolerance);
  CHECK(cast.travel > 0.73);  // and it gets there: 2e-5 from the band, 3e6 from the start
}
