#include <catch2/catch.hpp>
#include <phipack/shapes/convex_polyhedron.hpp>
#include <phipack/shapes/generators.hpp>

#include "support/reference.hpp"

using namespace phipack;

namespace {
const double pi = 3.141592653589793;
}

TEST_CASE("Platonic solids: counts, volume, mean width", "[shapes][polyhedron]") {
  const double a = 2.5;
  struct Expect {
    PlatonicSolid kind;
    std::size_t v, e, f;
    double volume, mean_width;
  };
  const double acos13 = std::acos(1.0 / 3.0);
  const Expect cases[] = {
      {PlatonicSolid::tetrahedron, 4, 6, 4, a * a * a / (6 * std::sqrt(2.0)), 6 * a * (pi - acos13) / (4 * pi)},
      {PlatonicSolid::cube, 8, 12, 6, a * a * a, 1.5 * a},
      {PlatonicSolid::octahedron, 6, 12, 8, std::sqrt(2.0) / 3 * a * a * a, 12 * a * acos13 / (4 * pi)},
      {PlatonicSolid::dodecahedron, 20, 30, 12, (15 + 7 * std::sqrt(5.0)) / 4 * a * a * a,
       30 * a * (pi - std::acos(-1 / std::sqrt(5.0))) / (4 * pi)},
      {PlatonicSolid::icosahedron, 12, 30, 20, 5 * (3 + std::sqrt(5.0)) / 12 * a * a * a,
       30 * a * (pi - std::acos(-std::sqrt(5.0) / 3)) / (4 * pi)},
  };
  for (const auto& c : cases) {
    const auto p = platonic_solid<double>(c.kind, a);
    CAPTURE(static_cast<int>(c.kind));
    REQUIRE(p.vertices().size() == c.v);
    REQUIRE(p.edges().size() == c.e);
    REQUIRE(p.faces().size() == c.f);
    REQUIRE(p.volume() == Approx(c.volume).epsilon(1e-13));
    REQUIRE(p.mean_width() == Approx(c.mean_width).epsilon(1e-13));
    REQUIRE(p.centroid().norm() < 1e-13);
    // The exact edge formula agrees with integrating the support function over directions.
    REQUIRE(ref::numeric_mean_width([&](const Vec3<double>& n) { return p.support_value(n); }) ==
            Approx(p.mean_width()).epsilon(1e-5));
  }
}

TEST_CASE("polyhedron from vertices and faces, either orientation", "[shapes][polyhedron]") {
  std::vector<Vec3<double>> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 2 : 0, i & 2 ? 1 : 0, i & 4 ? 3 : 0);
  // Faces of the box, some clockwise and some counter-clockwise from outside.
  std::vector<std::vector<int>> f = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const auto box = ConvexPolyhedron<double>::from_vertices_faces(v, f);
  REQUIRE(box.volume() == Approx(6.0));
  REQUIRE(box.mean_width() == Approx((2.0 + 1.0 + 3.0) / 2.0));  // box: (a + b + c)/2
  REQUIRE((box.centroid() - Vec3<double>(1, 0.5, 1.5)).norm() < 1e-14);
  for (std::size_t i = 0; i < box.faces().size(); ++i) {
    // outward: the centroid is behind every face
    const Vec3<double>& p0 = box.vertices()[static_cast<std::size_t>(box.faces()[i][0])];
    REQUIRE(box.face_normal(i).dot(box.centroid() - p0) < 0);
  }
  const auto c = box.centered();
  REQUIRE(c.centroid().norm() < 1e-15);
  REQUIRE(c.bounding_radius() == Approx(std::sqrt(1 + 0.25 + 2.25)));
  REQUIRE(c.scaled_to_mean_width(7.0).mean_width() == Approx(7.0).epsilon(1e-14));
}

TEST_CASE("hull of a point cloud drops interior points and merges coplanar facets", "[shapes][polyhedron]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  std::vector<Vec3<double>> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  for (int i = 0; i < 100; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  pts.emplace_back(1, 0.5, 0.25);  // on a face: not a vertex of the hull
  const auto cube = ConvexPolyhedron<double>::from_points(pts);
  REQUIRE(cube.vertices().size() == 8);
  REQUIRE(cube.faces().size() == 6);
  REQUIRE(cube.volume() == Approx(8.0));
}

TEST_CASE("bad polyhedra get clear errors", "[shapes][polyhedron][errors]") {
  using P = ConvexPolyhedron<double>;
  std::vector<Vec3<double>> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  REQUIRE_THROWS_WITH(P::from_points(three), Catch::Contains("at least four"));
  std::vector<Vec3<double>> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-17}};
  REQUIRE_THROWS_WITH(P::from_points(flat), Catch::Contains("coplanar"));
  std::vector<Vec3<double>> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  REQUIRE_THROWS_WITH(P::from_points(line), Catch::Contains("collinear"));
  std::vector<Vec3<double>> nan = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}};
  REQUIRE_THROWS_WITH(P::from_points(nan), Catch::Contains("not finite"));
  std::vector<Vec3<double>> same(5, Vec3<double>(1, 2, 3));
  REQUIRE_THROWS_AS(P::from_points(same), invalid_input);

  // A non-convex "roof": vertex 4 pushed inside the box's top face.
  std::vector<Vec3<double>> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  REQUIRE_THROWS_WITH(P::from_vertices_faces(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}}), Catch::Contains("four faces"));
  REQUIRE_THROWS_WITH(P::from_vertices_faces(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 7}}),
                      Catch::Contains("does not exist"));
  REQUIRE_THROWS_WITH(P::from_vertices_faces(v, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {0, 1, 2}}),
                      Catch::Contains("closed"));
  std::vector<Vec3<double>> dent = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {0.2, 0.2, 0.2}};
  REQUIRE_THROWS_AS(P::from_vertices_faces(dent, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 4}, {2, 3, 4}, {3, 1, 4}}),
                    invalid_input);
  REQUIRE_THROWS_AS(platonic_solid<double>(PlatonicSolid::cube, 0.0), invalid_input);
  REQUIRE_THROWS_AS(platonic_solid<double>(PlatonicSolid::cube, 1.0).scaled(-1.0), invalid_input);
}
