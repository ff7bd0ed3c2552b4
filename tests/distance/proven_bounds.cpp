// The signed distance's bounds are proven after the fact: at contact, where GJK and EPA can be
// fooled by thin features and round-off, `lower ≤ truth ≤ upper` must still hold, and a sign the
// bounds do not prove is reported as `uncertain`, never as `converged`. The three pairs below
// were reported converged with bounds on the wrong side of zero before the a-posteriori
// certificate; their true separations come from an independent long-double computation.
#include "support/reference.hpp"

#include <phipack/phipack.hpp>

#include <catch2/catch.hpp>

#include <limits>

using phipack::DistanceStatus;
using phipack::Mat3;
using phipack::Placement;
using phipack::Vec3;

namespace {

Mat3<double> rows(std::initializer_list<double> v) {
  Mat3<double> m;
  auto it = v.begin();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = *it++;
  return m;
}

void check_bounds(const phipack::SignedDistance<double>& d, double truth) {
  INFO("value " << d.value << ", bounds [" << d.lower << ", " << d.upper << "], status " << int(d.status) << ", truth "
                << truth);
  CHECK(d.lower <= truth);
  CHECK(truth <= d.upper);
  CHECK(d.lower <= d.value);
  CHECK(d.value <= d.upper);
  // A wrong sign is allowed only where the bounds leave the sign open and say so.
  if ((d.value > 0) != (truth > 0)) CHECK(d.status == DistanceStatus::uncertain);
}

}  // namespace

TEST_CASE("certificate: a needle 1e-6 thick kissing a cube, 1e-12 apart", "[distance][certificate]") {
  const double e = 0x1.0c6f7a0b5ed8dp-21;
  std::vector<Vec3<double>> corners;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) corners.emplace_back(0.5 * sx, e * sy, e * sz);
  const auto needle = phipack::ConvexPolyhedron<double>::from_points(corners);
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const Placement<double> pa{
      {-0.42123083716358523, 0.40578759146250931, -0.43813189386871909},
      rows({0.42542887977731736, 0.45583757244223849, 0.78180712186663015, -0.022380374469554931, -0.8583195814340171,
            0.51262716955457621, 0.90471508614039331, -0.23558353863736042, -0.35495212245185964})};
  const Placement<double> pb{
      {-1.2574020524577718, 0.4282797949757044, -1.2239181234520053},
      rows({-0.27870191520073556, -0.89285208796941817, -0.35375187840079719, -0.82507854543105397, 0.41111383975804766,
            -0.38759618758286379, 0.4914983584233199, 0.18384928547058513, -0.85125131653298314})};
  const double truth = double(ref::polyhedron_signed_distance(needle, pa, cube, pb));
  CHECK(truth == Approx(1.0e-12).margin(2e-14));
  check_bounds(phipack::signed_distance(needle, pa, cube, pb), truth);
}

TEST_CASE("certificate: parallel cylinders whose rim touches a side, 2.4e-12 apart", "[distance][certificate]") {
  const auto R =
      rows({0.48804699261929629, -0.83167639508091284, 0.2648103224205543, 0.73612986064464669, 0.55522801015523338,
            0.38708485504647827, -0.46895944522160288, 0.0060191863467966384, 0.88319918938661224});
  const phipack::Cylinder<double> a(0.099251218462842627, 0.90416526682525633);
  const phipack::Cylinder<double> b(0.082722449194943704, 1.5214903760216978);
  const Placement<double> pa{{-0.20126828801417285, -0.064119274899167467, 0.18254744414348867}, R};
  const Placement<double> pb{{0.11077064347822894, 0.15978767374123296, 1.1314015127442025}, R};
  check_bounds(phipack::signed_distance(a, pa, b, pb), 2.43e-12);
}

TEST_CASE("certificate: kissing cubes at every separation keep their bounds", "[distance][certificate]") {
  // Two unit cubes face to face, turned together, at separations ±1e-12 … 1e-6: the truth is the
  // separation itself (face contact is invariant under the common rotation).
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  std::mt19937_64 rng(11);
  long uncertain = 0, total = 0;
  for (int k = 0; k < 200; ++k) {
    const auto R = phipack::euler_zxz(ref::random_pose(rng, 1.0).euler);
    for (double s : {-1e-6, -1e-9, -1e-12, 1e-12, 1e-9, 1e-6}) {
      const Vec3<double> axis = R.col(0);
      const auto d = phipack::signed_distance(cube, Placement<double>{Vec3<double>::Zero(), R}, cube,
                                              Placement<double>{Vec3<double>(axis * (1 + s)), R});
      // The placement's own round-off: |axis·(1 + s)| is within a few ulps of 1 + s.
      const double truth = (axis * (1 + s)).dot(axis) - 1;
      INFO("separation " << s);
      CHECK(d.lower <= truth + 1e-15);
      CHECK(truth - 1e-15 <= d.upper);
      if ((d.value > 0) != (s > 0)) CHECK(d.status == DistanceStatus::uncertain);
      uncertain += d.status == DistanceStatus::uncertain;
      ++total;
    }
  }
  INFO(uncertain << " of " << total << " uncertain");
  CHECK(uncertain * 10 <= total);
}

TEST_CASE("certificate: non-finite and non-rotation input is refused", "[distance][certificate]") {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Placement<double> at = Placement<double>::translated({1, 1, 1});
  // containment_phi once dropped the NaN inside std::min and answered 0.5 or 1.
  CHECK_THROWS_AS(phipack::containment_phi(cube, Placement<double>::translated({nan, 1, 1}), Vec3<double>(3, 3, 3)),
                  phipack::invalid_input);
  CHECK_THROWS_AS(phipack::containment_phi(cube, phipack::to_placement(phipack::Pose<double>{{1, 1, 1}, {0, 0, 0}}),
                                           Vec3<double>(3, nan, 3)),
                  phipack::invalid_input);
  CHECK_THROWS_AS(phipack::to_placement(phipack::Pose<double>{{1, 1, 1}, {nan, 0, 0}}), phipack::invalid_input);
  const auto plane = phipack::Plane<double>{Vec3<double>(1, 0, 0), nan};
  CHECK_THROWS_AS(phipack::quasi_phi(cube, at, cube, Placement<double>::translated({3, 1, 1}), plane),
                  phipack::invalid_input);
  const phipack::Sphere<double> ball(1.0);
  CHECK_THROWS_AS(phipack::phi(ball, at, ball, Placement<double>::translated({nan, 0, 0})), phipack::invalid_input);
  // A zero, scaled or reflecting matrix is not a rotation.
  for (const Mat3<double>& m : {Mat3<double>(Mat3<double>::Zero()), Mat3<double>(2 * Mat3<double>::Identity()),
                                Mat3<double>(Vec3<double>(1, 1, -1).asDiagonal())}) {
    CHECK_THROWS_AS(phipack::signed_distance(cube, Placement<double>{{0, 0, 0}, m}, cube, at), phipack::invalid_input);
  }
  // Within √ε of orthonormal is accepted (a rotation rounded through float, say).
  const Mat3<double> rounded = phipack::euler_zxz(Vec3<double>(0.3, 0.7, 0.1)).cast<float>().cast<double>();
  CHECK_NOTHROW(phipack::signed_distance(cube, Placement<double>{{0, 0, 0}, rounded}, cube, at));
}

TEST_CASE("certificate: shapes from 1e-150 to 1e150 across, built, measured and certified", "[distance][certificate]") {
  // Their cross products and squared norms would underflow or overflow in the hull's checks: the
  // construction works on coordinates scaled by a power of two and scales the results back. The
  // signed distance's products are of two lengths at most. A volume is checked where the cube of
  // the edge is itself a normal double.
  for (const double edge : {1e-150, 1e-100, 1e-30, 1e30, 1e80, 1e150}) {
    INFO("edge " << edge);
    const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, edge);
    const double cubed = edge * edge * edge;
    if (std::isnormal(cubed)) CHECK(cube.volume() / cubed == Approx(1).epsilon(1e-12));
    CHECK(cube.mean_width() / edge == Approx(1.5).epsilon(1e-12));
    const auto d =
        phipack::signed_distance(cube, Placement<double>{}, cube, Placement<double>::translated({1.5 * edge, 0, 0}));
    CHECK(d.lower / edge <= 0.5 + 1e-15);
    CHECK(d.upper / edge >= 0.5 - 1e-15);
    CHECK(d.value / edge == Approx(0.5).epsilon(1e-12));
    CHECK(d.status == DistanceStatus::converged);
    const phipack::Cylinder<double> cylinder(edge, 2 * edge);
    const phipack::Sphere<double> sphere(edge);
    const Placement<double> turned{Vec3<double>(0.3 * edge, 2.9 * edge, 0.1 * edge),
                                   phipack::euler_zxz(Vec3<double>(0.3, 0.7, 0.1))};
    const auto round = phipack::signed_distance(cylinder, Placement<double>{}, sphere, turned);
    const double truth = std::hypot(0.3, 2.9) - 2;  // the centre's distance to the axis, less the radii
    CHECK(round.lower / edge <= truth + 1e-14);
    CHECK(round.upper / edge >= truth - 1e-14);
    CHECK(round.status == DistanceStatus::converged);
    const auto two = phipack::signed_distance(cylinder, Placement<double>{}, cylinder, turned);
    CHECK(two.lower / edge <= two.upper / edge);
    CHECK(two.lower > 0);
  }
}

TEST_CASE("certificate: huge and tiny overlaps are proven in a scaled frame, what cannot be held is refused, never NaN",
          "[distance][certificate]") {
  // A regression: the certificate squares and cubes lengths. Overlapping cubes 1e150 across came
  // back `uncertain` with a positive upper bound (the seed's volume overflowed), cylinders of
  // radius 1e155 with upper = NaN, and cubes at x = ±1e308 with lower = NaN.
  for (const double edge : {1e-150, 1e-100, 1e100, 1e150}) {
    INFO("edge " << edge);
    const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, edge);
    const auto d =
        phipack::signed_distance(cube, Placement<double>{}, cube, Placement<double>::translated({0.9 * edge, 0, 0}));
    CHECK(d.lower / edge <= -0.1 + 1e-15);
    CHECK(d.upper / edge >= -0.1 - 1e-15);
    CHECK(d.upper < 0);
    CHECK(d.status == DistanceStatus::converged);
    CHECK(d.upper - d.lower <= d.tolerance);
  }
  for (const double r : {1e-300, 1e-200, 1e-150, 1e150}) {
    INFO("radius " << r);
    const phipack::Cylinder<double> c(r, r);
    const auto d = phipack::signed_distance(c, Placement<double>{}, c, Placement<double>::translated({1.5 * r, 0, 0}));
    CHECK(d.lower / r <= -0.5 + 1e-12);
    CHECK(d.upper / r >= -0.5 - 1e-12);
    CHECK(d.upper < 0);
    CHECK(std::isfinite(d.point_a.norm() / r));
  }
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const auto far = phipack::signed_distance(cube, Placement<double>::translated({-1e300, 0, 0}), cube,
                                            Placement<double>::translated({1e300, 0, 0}));
  CHECK(far.lower > 0);
  CHECK(std::isfinite(far.lower));
  CHECK(std::isfinite(far.upper));
  // t_B − t_A overflows: no meaningful answer in double.
  CHECK_THROWS_AS(phipack::signed_distance(cube, Placement<double>::translated({-1e308, 0, 0}), cube,
                                           Placement<double>::translated({1e308, 0, 0})),
                  phipack::invalid_input);
  Vec3<double> axis = Vec3<double>::Zero();
  CHECK_THROWS_AS(phipack::proven_apart(cube, Placement<double>::translated({-1e308, 0, 0}), cube,
                                        Placement<double>::translated({1e308, 0, 0}), 0.0, axis),
                  phipack::invalid_input);
  // A bounding radius that overflows.
  const phipack::Cylinder<double> huge(1e160, 1e160);
  CHECK_THROWS_AS(
      phipack::signed_distance(huge, Placement<double>{}, huge, Placement<double>::translated({1e160, 0, 0})),
      phipack::invalid_input);
}

TEST_CASE("check_placement: the caller's check for phi-function input", "[distance][certificate]") {
  CHECK_NOTHROW(
      phipack::check_placement(Placement<double>{{1, 2, 3}, phipack::euler_zxz(Vec3<double>(0.3, 0.7, 0.1))}));
  CHECK_THROWS_AS(phipack::check_placement(Placement<double>::translated({NAN, 0, 0})), phipack::invalid_input);
  CHECK_THROWS_AS(phipack::check_placement(Placement<double>{{0, 0, 0}, Mat3<double>(2 * Mat3<double>::Identity())}),
                  phipack::invalid_input);
  CHECK_THROWS_AS(phipack::check_placement(Placement<double>{{0, 0, 0}, Mat3<double>(-Mat3<double>::Identity())}),
                  phipack::invalid_input);
}
