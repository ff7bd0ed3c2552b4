#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

using namespace phipack;

namespace {
ref::Vec15 random_state(std::mt19937_64& rng) {
  ref::Vec15 x;
  const auto a = ref::random_pose(rng, 1.0), b = ref::random_pose(rng, 1.0);
  std::uniform_real_distribution<double> u(-1, 1);
  x << a.translation, a.euler, b.translation, b.euler, u(rng) * 3, 0.2 + std::abs(u(rng)) * 2.5, u(rng);
  return x;
}
SeparatingPlane<double> plane_of(const ref::Vec15& x) { return {x[12], x[13], x[14]}; }
}  // namespace

TEST_CASE("quasi-phi gradient matches central differences for every shape pair", "[phi][quasi][gradient]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(21);
  zoo.each([&](const auto& a, const char* name_a) {
    zoo.each([&](const auto& b, const char* name_b) {
      for (int trial = 0; trial < 10; ++trial) {
        const ref::Vec15 x = random_state(rng);
        const double rho = 0.05;
        const auto value = [&](const ref::Vec15& y) {
          return quasi_phi_gradient(a, differentiable(ref::pose_of(y, 0)), b, differentiable(ref::pose_of(y, 6)),
                                    plane_of(y), rho)
              .value;
        };
        const auto g = quasi_phi_gradient(a, differentiable(ref::pose_of(x, 0)), b, differentiable(ref::pose_of(x, 6)),
                                          plane_of(x), rho);
        ref::Vec15 analytic;
        analytic << g.d_a, g.d_b, g.d_plane;
        const ref::Vec15 numeric = ref::numeric_gradient<15>(value, x);
        CAPTURE(name_a, name_b, trial, analytic.transpose(), numeric.transpose());
        REQUIRE((analytic - numeric).norm() < 1e-6 * (1 + analytic.norm()));
        // The value form (plane given by normal and offset) agrees.
        REQUIRE(quasi_phi(a, to_placement(ref::pose_of(x, 0)), b, to_placement(ref::pose_of(x, 6)), plane_of(x).plane(),
                          rho) == Approx(g.value).margin(1e-14));
      }
    });
  });
}

TEST_CASE("split form: one smooth inequality per piece, minimum equals quasi-phi", "[phi][quasi][split]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(22);
  zoo.each([&](const auto& a, const char* name_a) {
    zoo.each([&](const auto& b, const char* name_b) {
      const ref::Vec15 x = random_state(rng);
      const auto pa = differentiable(ref::pose_of(x, 0)), pb = differentiable(ref::pose_of(x, 6));
      std::vector<SplitTerm<double>> terms;
      quasi_phi_split(a, pa, b, pb, plane_of(x), 0.0, [&](const SplitTerm<double>& t) { terms.push_back(t); });
      CAPTURE(name_a, name_b);
      REQUIRE(terms.size() == piece_count(a) + piece_count(b));
      double low = 1e300;
      for (const auto& t : terms) low = std::min(low, t.value);
      REQUIRE(low == Approx(quasi_phi_gradient(a, pa, b, pb, plane_of(x)).value).margin(1e-14));
      // Every term's gradient is exact too.
      for (std::size_t k = 0; k < terms.size(); ++k) {
        const auto term_value = [&](const ref::Vec15& y) {
          std::size_t i = 0;
          double v = 0;
          quasi_phi_split(a, differentiable(ref::pose_of(y, 0)), b, differentiable(ref::pose_of(y, 6)), plane_of(y),
                          0.0, [&](const SplitTerm<double>& t) { v = (i++ == k) ? t.value : v; });
          return v;
        };
        const ref::Vec15 numeric = ref::numeric_gradient<15>(term_value, x);
        ref::Vec15 analytic = ref::Vec15::Zero();
        analytic.segment<6>(terms[k].body == 0 ? 0 : 6) = terms[k].d_pose;
        analytic.tail<3>() = terms[k].d_plane;
        REQUIRE((analytic - numeric).norm() < 1e-6 * (1 + analytic.norm()));
      }
    });
  });
}

TEST_CASE("quasi-phi maximised over the plane is half the signed distance", "[phi][quasi]") {
  const ref::Zoo zoo;
  std::mt19937_64 rng(23);
  zoo.each([&](const auto& a, const char* name_a) {
    zoo.each([&](const auto& b, const char* name_b) {
      for (int trial = 0; trial < 10; ++trial) {
        const auto pa = to_placement(ref::random_pose(rng, 0.8)), pb = to_placement(ref::random_pose(rng, 0.8));
        const auto d = signed_distance(a, pa, b, pb);
        const auto plane = separating_plane(a, pa, b, pb, d);
        CAPTURE(name_a, name_b, trial, d.value);
        REQUIRE(quasi_phi(a, pa, b, pb, plane.plane()) == Approx(d.value / 2).margin(1e-10));
        REQUIRE(quasi_phi(a, pa, b, pb, plane.plane(), 0.3) == Approx(d.value / 2 - 0.15).margin(1e-10));
        // No plane does better than half the signed distance.
        for (int k = 0; k < 20; ++k) {
          const ref::Vec15 x = random_state(rng);
          const Vec3<double> n = plane_of(x).plane().normal;
          REQUIRE(quasi_phi(a, pa, b, pb, Plane<double>{n, best_plane_offset(a, pa, b, pb, n)}) <= d.upper / 2 + 1e-12);
        }
      }
    });
  });
}

TEST_CASE("adjusted quasi-phi: a slab of width rho fits exactly when the gap is rho", "[phi][quasi][adjusted]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  const auto at = [](double x) { return Placement<double>::translated({x, 0, 0}); };
  // B at the origin, A at x = 1 + gap; the plane's normal points from B to A (+x).
  const Plane<double> mid{Vec3<double>::UnitX(), -(1.0 + 0.3) / 2};
  REQUIRE(quasi_phi(cube, at(1.3), cube, at(0.0), mid) == Approx(0.15));
  REQUIRE(quasi_phi(cube, at(1.3), cube, at(0.0), mid, 0.3) == Approx(0.0).margin(1e-15));
  REQUIRE(quasi_phi(cube, at(1.3), cube, at(0.0), mid, 0.31) < 0);
}
