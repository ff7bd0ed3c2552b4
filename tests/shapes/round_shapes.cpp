#include <catch2/catch.hpp>
#include <phipack/shapes/cylinder.hpp>
#include <phipack/shapes/oblique_cylinder.hpp>
#include <phipack/shapes/sphere.hpp>

#include "support/reference.hpp"

using namespace phipack;

namespace {
/// Brute-force support value over a dense sample of the boundary given by a parametrisation.
template <class Boundary>
double sampled_support(const Boundary& boundary, const Vec3<double>& n) {
  double best = -1e300;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j < 720; ++j) best = std::max(best, n.dot(boundary(i / 400.0, j * 2 * 3.141592653589793 / 720)));
  }
  return best;
}
}  // namespace

TEST_CASE("cylinder support, volume and mean width", "[shapes][cylinder]") {
  const Cylinder<double> c(1.5, 12.5);
  const auto rim = [&](double s, double a) {
    return Vec3<double>(1.5 * std::cos(a), 1.5 * std::sin(a), (s - 0.5) * 12.5);
  };
  std::mt19937_64 rng(6);
  for (int i = 0; i < 20; ++i) {
    const Vec3<double> n = ref::random_pose(rng, 1).translation.normalized();
    REQUIRE(c.support_value(n) == Approx(sampled_support(rim, n)).epsilon(1e-4));
    REQUIRE(n.dot(c.support(n)) == Approx(c.support_value(n)).epsilon(1e-14));
  }
  REQUIRE(c.volume() == Approx(3.141592653589793 * 1.5 * 1.5 * 12.5));
  REQUIRE(c.mean_width() ==
          Approx(ref::numeric_mean_width([&](const Vec3<double>& n) { return c.support_value(n); })).epsilon(1e-5));
  REQUIRE(c.bounding_radius() == Approx(std::hypot(1.5, 6.25)));
}

TEST_CASE("oblique cylinder: bases parallel, axis inclined", "[shapes][oblique]") {
  const double incl = 15 * 3.141592653589793 / 180;
  const auto c = ObliqueCylinder<double>::inclined(1.5, 12.5, incl);
  REQUIRE(c.axis_length() == Approx(12.5));
  REQUIRE(c.height() == Approx(12.5 * std::cos(incl)));
  const Vec3<double> top = c.top_center();
  const auto boundary = [&](double s, double a) {
    return Vec3<double>((2 * s - 1) * top[0] + 1.5 * std::cos(a), (2 * s - 1) * top[1] + 1.5 * std::sin(a),
                        (2 * s - 1) * top[2]);
  };
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20; ++i) {
    const Vec3<double> n = ref::random_pose(rng, 1).translation.normalized();
    REQUIRE(c.support_value(n) == Approx(sampled_support(boundary, n)).epsilon(1e-4));
    REQUIRE(n.dot(c.support(n)) == Approx(c.support_value(n)).epsilon(1e-14));
  }
  // Cavalieri: same volume as the upright cylinder of the same height.
  REQUIRE(c.volume() == Approx(3.141592653589793 * 2.25 * c.height()));
  REQUIRE(c.mean_width() ==
          Approx(ref::numeric_mean_width([&](const Vec3<double>& n) { return c.support_value(n); })).epsilon(1e-5));
  double far = 0;
  for (int i = 0; i <= 1; ++i)
    for (int j = 0; j < 3600; ++j) far = std::max(far, boundary(i, j * 2 * 3.141592653589793 / 3600).norm());
  REQUIRE(c.bounding_radius() == Approx(far).epsilon(1e-6));
}

TEST_CASE("sphere", "[shapes][sphere]") {
  const Sphere<double> s(2.0);
  REQUIRE(s.mean_width() == 4.0);
  REQUIRE(s.volume() == Approx(4.0 / 3.0 * 3.141592653589793 * 8));
  REQUIRE((s.support(Vec3<double>(0, 0, 5)) - Vec3<double>(0, 0, 2)).norm() < 1e-15);
}

TEST_CASE("round shapes reject zero, negative and non-finite sizes", "[shapes][errors]") {
  REQUIRE_THROWS_AS(Sphere<double>(0.0), invalid_input);
  REQUIRE_THROWS_AS(Sphere<double>(-1.0), invalid_input);
  REQUIRE_THROWS_AS(Cylinder<double>(1.0, 0.0), invalid_input);
  REQUIRE_THROWS_AS(Cylinder<double>(std::numeric_limits<double>::infinity(), 1.0), invalid_input);
  REQUIRE_THROWS_AS(ObliqueCylinder<double>(1.0, -2.0, Vec2<double>(0, 0)), invalid_input);
  REQUIRE_THROWS_AS(ObliqueCylinder<double>(1.0, 2.0, Vec2<double>(std::nan(""), 0)), invalid_input);
  REQUIRE_THROWS_AS(ObliqueCylinder<double>::inclined(1.0, 2.0, 1.6), invalid_input);
}
