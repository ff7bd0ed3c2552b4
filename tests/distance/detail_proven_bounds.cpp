// The certificate's stages on their own (distance/detail/proven_bounds.hpp): a ball proven inside a
// closed polytope, refused when the origin is outside or on a face, and support values that scan
// every vertex.
#include <phipack/distance/signed_distance.hpp>
#include <phipack/shapes/generators.hpp>

#include <catch2/catch.hpp>

using phipack::Vec3;

namespace {

struct Point {
  Vec3<double> w;
};
struct Face {
  std::array<int, 3> v;
  bool alive;
};

/// The octahedron with corners at ±r on the axes, shifted by `by`, faces counter-clockwise seen
/// from outside.
std::pair<std::vector<Point>, std::vector<Face>> octahedron(double r, const Vec3<double>& by) {
  std::vector<Point> p;
  for (int a = 0; a < 3; ++a)
    for (double s : {1.0, -1.0}) {
      Vec3<double> w = by;
      w[a] += s * r;
      p.push_back({w});
    }
  // corners: 0 +x, 1 −x, 2 +y, 3 −y, 4 +z, 5 −z
  std::vector<Face> f;
  for (int x : {0, 1})
    for (int y : {2, 3})
      for (int z : {4, 5}) {
        // (x, y, z) is counter-clockwise from outside when the octant's orientation is positive.
        const bool positive = ((x == 0) == (y == 2)) == (z == 4);
        f.push_back({positive ? std::array<int, 3>{x, y, z} : std::array<int, 3>{x, z, y}, true});
      }
  return {p, f};
}

}  // namespace

TEST_CASE("certificate stage: a ball inside an octahedron, and none when the origin is out",
          "[distance][certificate]") {
  // Centred: the faces are 1/√3 of r from the origin.
  auto [p, f] = octahedron(1.0, Vec3<double>::Zero());
  auto proof = phipack::detail::prove_overlap(p, f);
  REQUIRE(proof.proven);
  CHECK(proof.depth <= 1 / std::sqrt(3.0));
  CHECK(proof.depth == Approx(1 / std::sqrt(3.0)).epsilon(1e-12));
  // Shifted so that the origin is 1e-9 outside a face: no proof, and the distance to that face.
  const double out = 1 / std::sqrt(3.0) + 1e-9;
  std::tie(p, f) = octahedron(1.0, Vec3<double>(-out, -out, -out) / std::sqrt(3.0));
  proof = phipack::detail::prove_overlap(p, f);
  CHECK_FALSE(proof.proven);
  CHECK(proof.outside == Approx(1e-9).margin(1e-15));
  // Exactly on a face (corners exact in binary, plane x + y + z = 0): no proof either.
  std::tie(p, f) = octahedron(1.0, Vec3<double>(-0.5, -0.25, -0.25));
  CHECK_FALSE(phipack::detail::prove_overlap(p, f).proven);
  // Removed faces do not count; a polytope with no face proves nothing.
  CHECK_FALSE(phipack::detail::prove_overlap(p, std::vector<Face>{}).proven);
  // A thin face that double cannot prove and the wider type can: a sliver 1e-7 wide, 1 long,
  // 1e-9 beyond the origin, closed by a far corner.
  const std::vector<Point> sliver{{Vec3<double>(-0.5, 1e-9, -1e-7)},
                                  {Vec3<double>(0.5, 1e-9, -1e-7)},
                                  {Vec3<double>(0, 1e-9, 1e-7)},
                                  {Vec3<double>(0, -1, 0)}};
  const std::vector<Face> closed{{{0, 2, 1}, true}, {{0, 1, 3}, true}, {{1, 2, 3}, true}, {{2, 0, 3}, true}};
  const auto thin = phipack::detail::prove_overlap(sliver, closed);
  CHECK(thin.proven);
  CHECK(thin.depth <= 1e-9);
  CHECK(thin.depth == Approx(1e-9).epsilon(1e-2));  // less its round-off bound, about 0.4 %
  CHECK(phipack::detail::face_distance_proven<double>(sliver[0].w, sliver[1].w, sliver[2].w) <= 0);
}

TEST_CASE("certificate stage: support values scan every vertex, closest points stay in the triangle",
          "[distance][certificate]") {
  std::mt19937_64 rng(3);
  phipack::RandomPolyhedronOptions<double> o;
  o.points = 60;  // above the scan limit: the polyhedron itself climbs
  const auto hull = phipack::random_convex_polyhedron<double>(rng, o);
  for (int k = 0; k < 200; ++k) {
    const Vec3<double> d = Vec3<double>(phipack::unit_uniform(rng) - 0.5, phipack::unit_uniform(rng) - 0.5,
                                        phipack::unit_uniform(rng) - 0.5);
    double brute = -1e300;
    for (const auto& v : hull.vertices()) brute = std::max(brute, d.dot(v));
    CHECK(phipack::detail::local_support_value(hull, d) == brute);
  }
  const Vec3<double> a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
  const Vec3<double> q = phipack::detail::closest_on_triangle(a, b, c);
  CHECK((q - Vec3<double>::Constant(1.0 / 3)).norm() < 1e-15);
  const Vec3<double> edge =
      phipack::detail::closest_on_triangle(Vec3<double>(1, -1, 0), Vec3<double>(1, 1, 0), Vec3<double>(3, 0, 0));
  CHECK((edge - Vec3<double>(1, 0, 0)).norm() < 1e-15);
}

TEST_CASE("certificate stage: a face with collinear corners is bounded by its solid angle, not refused",
          "[distance][certificate]") {
  // The octahedron with its face (+x, +y, +z) split at the midpoint M of the edge (+x, +y): the
  // surface closes with the face (M, +x, +y), whose corners are collinear. EPA leaves such faces
  // on round shapes (three support points on one straight line of a cylinder's side).
  auto [p, f] = octahedron(1.0, Vec3<double>::Zero());
  const auto split = [&](const Vec3<double>& by) {
    auto [q, g] = octahedron(1.0, by);
    const int m = static_cast<int>(q.size());
    q.push_back({Vec3<double>((q[0].w + q[2].w) / 2)});
    for (auto& face : g) {
      if (face.v == std::array<int, 3>{0, 2, 4}) face.alive = false;
    }
    g.push_back({{0, m, 4}, true});
    g.push_back({{m, 2, 4}, true});
    g.push_back({{m, 0, 2}, true});  // edges m→0, 0→2, 2→m close the cut
    return std::pair{q, g};
  };
  std::tie(p, f) = split(Vec3<double>::Zero());
  const auto proof = phipack::detail::prove_overlap(p, f);
  CHECK(proof.proven);
  CHECK(proof.depth <= 1 / std::sqrt(3.0));
  CHECK(proof.depth > 0.5);
  // The collinear face 1e-3 from the origin is bounded too; the nearest faces are then the split
  // face's halves, 2d/√3 away.
  const double d = 1e-3 / std::sqrt(2.0);
  std::tie(p, f) = split(Vec3<double>(-0.5 + d, -0.5 + d, 0));
  const auto near = phipack::detail::prove_overlap(p, f);
  CHECK(near.proven);
  CHECK(near.depth <= 2 * d / std::sqrt(3.0));
  CHECK(near.depth == Approx(2 * d / std::sqrt(3.0)).epsilon(1e-9));
  // 1e-3 beyond it, the origin is outside: no proof, and the nearest point of a face is 1e-3 away.
  std::tie(p, f) = split(Vec3<double>(-0.5 - d, -0.5 - d, 0));
  const auto beyond = phipack::detail::prove_overlap(p, f);
  CHECK_FALSE(beyond.proven);
  CHECK(beyond.outside == Approx(1e-3).epsilon(1e-9));
}
