#include <catch2/catch.hpp>
#include <phipack/shapes/generators.hpp>

using namespace phipack;

TEST_CASE("random polyhedra: exact mean width, centred, reproducible from a seed", "[shapes][generators]") {
  RandomPolyhedronOptions<double> opt;
  opt.points = 30;
  opt.aspect = {1.0, 0.8, 0.6};
  opt.mean_width = 210.3;
  const auto a = random_convex_polyhedron<double>(42, opt);
  const auto b = random_convex_polyhedron<double>(42, opt);
  const auto c = random_convex_polyhedron<double>(43, opt);
  REQUIRE(a.mean_width() == Approx(210.3).epsilon(1e-14));
  REQUIRE(a.centroid().norm() < 1e-10 * a.bounding_radius());
  REQUIRE(a.vertices().size() >= 4);
  REQUIRE(a.vertices().size() <= 30);
  REQUIRE(a.vertices() == b.vertices());
  REQUIRE(a.vertices() != c.vertices());
  // Volume of a blocky particle of mean width 210 µm is a few 10^6 µm³ (Duriagina 2023's powders).
  REQUIRE(a.volume() > 1e6);
  REQUIRE(a.volume() < 5e6);
}

TEST_CASE("random polyhedra reject bad options", "[shapes][generators][errors]") {
  RandomPolyhedronOptions<double> opt;
  opt.points = 3;
  REQUIRE_THROWS_AS(random_convex_polyhedron<double>(1, opt), invalid_input);
  opt.points = 10;
  opt.aspect = {1, 0, 1};
  REQUIRE_THROWS_AS(random_convex_polyhedron<double>(1, opt), invalid_input);
  opt.aspect = {1, 1, 1};
  opt.mean_width = std::nan("");
  REQUIRE_THROWS_AS(random_convex_polyhedron<double>(1, opt), invalid_input);
}
