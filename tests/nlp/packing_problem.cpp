#include <catch2/catch.hpp>
#include <phipack/nlp/nlopt_backend.hpp>
#include <phipack/nlp/packing_problem.hpp>
#include <phipack/phipack.hpp>

#include <random>

using namespace phipack;
using namespace phipack::nlp;

namespace {
using ThreeShapes = PackingProblem<ConvexPolyhedron<double>, Sphere<double>, Cylinder<double>>;

/// Certifies a solution with the signed distance: smallest pair distance and containment slack.
std::pair<double, double> certify(const ThreeShapes& pk, std::span<const double> x) {
  double closest = 1e300, slack = 1e300;
  for (int k = 0; k < pk.pair_count(); ++k) {
    const auto [a, b] = pk.pair(k);
    closest = std::min(
        closest,
        signed_distance(pk.shape(a), to_placement(pk.pose(x, a)), pk.shape(b), to_placement(pk.pose(x, b))).value);
  }
  for (int i = 0; i < pk.object_count(); ++i) {
    slack = std::min(slack, containment_phi(pk.shape(i), to_placement(pk.pose(x, i)), pk.container(x)));
  }
  return {closest, slack};
}
}  // namespace

TEST_CASE("assembled packing problem: Jacobian matches central differences", "[nlp][packing][gradient]") {
  ThreeShapes pk;
  pk.add_object(platonic_solid<double>(PlatonicSolid::cube, 1.0), {{1, 1, 1}, {0.3, 0.5, 0.2}});
  pk.add_object(Sphere<double>(0.6), {{2.3, 1.2, 1.1}, {0, 0.4, 0}});
  pk.add_object(Cylinder<double>(0.4, 1.2), {{1.2, 2.5, 1.3}, {0.2, 1.1, 0.3}});
  pk.add_object(platonic_solid<double>(PlatonicSolid::cube, 1.0), {{2.5, 2.6, 1.0}, {0, 0, 0}}, /*fixed=*/true);
  pk.add_pairs_within(2.0);
  pk.set_variable_container({4, 4, 3}, {1, 1, 1}, {10, 10, 10});
  pk.set_min_distance(0.05);
  pk.minimise_container_volume();
  const Problem p = pk.build();
  REQUIRE(pk.pair_count() == 6);
  REQUIRE(p.variable_count() == 3 * 6 + 3 + 3 * 6);
  const auto structure = p.jacobian_structure();
  std::vector<double> x = p.start(), values(static_cast<std::size_t>(p.constraint_count())), jac(structure.size());
  p.constraints(x, values, jac);
  const double h = 1e-6;
  std::vector<double> up(values.size()), down(values.size());
  for (int v = 0; v < p.variable_count(); ++v) {
    auto xp = x, xm = x;
    xp[static_cast<std::size_t>(v)] += h;
    xm[static_cast<std::size_t>(v)] -= h;
    p.constraints(xp, up);
    p.constraints(xm, down);
    std::vector<double> analytic(values.size(), 0.0);
    for (std::size_t k = 0; k < structure.size(); ++k) {
      if (structure[k].column == v) analytic[static_cast<std::size_t>(structure[k].row)] += jac[k];
    }
    for (std::size_t r = 0; r < values.size(); ++r) {
      CAPTURE(v, r);
      REQUIRE((up[r] - down[r]) / (2 * h) == Approx(analytic[r]).margin(1e-6));
    }
  }
  std::vector<double> g(x.size());
  p.objective(x, g);
  REQUIRE(g[static_cast<std::size_t>(pk.container_variable())] == Approx(4 * 3));
}

TEST_CASE("two and four unit spheres into a box of least volume: 16 and 32", "[nlp][packing]") {
  for (int n : {2, 4}) {
    ThreeShapes pk;
    const std::vector<Vec3<double>> starts = {{1.1, 1.2, 1.1}, {3.3, 1.0, 1.2}, {1.2, 3.2, 1.1}, {3.4, 3.3, 1.3}};
    for (int i = 0; i < n; ++i) pk.add_object(Sphere<double>(1.0), {starts[static_cast<std::size_t>(i)], {0, 0.3, 0}});
    pk.add_pairs_within(10);
    pk.set_variable_container(n == 2 ? Vec3<double>(4.6, 2.6, 2.5) : Vec3<double>(4.6, 4.6, 2.6), {1, 1, 1},
                              {20, 20, 20});
    pk.minimise_container_volume();
    const Problem p = pk.build();
    const Result r = NloptSolver{}.solve(p);
    CAPTURE(n, to_string(r.status), r.objective, r.evaluations);
    REQUIRE(r.ok());
    REQUIRE(r.objective == Approx(n == 2 ? 16.0 : 32.0).epsilon(1e-6));
    const auto [closest, slack] = certify(pk, r.x);
    REQUIRE(closest > -1e-7);
    REQUIRE(slack > -1e-7);
  }
}

TEST_CASE("a cube pressed down onto two others comes to rest on top", "[nlp][packing]") {
  ThreeShapes pk;
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  pk.add_object(cube, {{0.5, 0.6, 0.5}, {0, 0, 0}}, true);
  pk.add_object(cube, {{1.5, 0.6, 0.5}, {0, 0, 0}}, true);
  // Tilted at the start; the flat top of the two fixed cubes at z = 1 is the only rest.
  const int top = pk.add_object(cube, {{1.1, 0.6, 1.8}, {0.02, 0.04, -0.02}});
  pk.add_pairs_within(10);
  pk.set_container({2, 1.2, 5});
  pk.minimise_coordinate(top, 2);
  const Problem p = pk.build();
  const Result r = NloptSolver{}.solve(p);
  CAPTURE(to_string(r.status), r.objective, r.evaluations);
  REQUIRE(r.ok());
  REQUIRE(r.objective == Approx(1.5).epsilon(1e-6));
  const auto [closest, slack] = certify(pk, r.x);
  REQUIRE(closest > -1e-7);
  REQUIRE(slack > -1e-7);
}

TEST_CASE("eight unit cubes into a box of least volume: 8", "[nlp][packing]") {
  ThreeShapes pk;
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int i = 0; i < 8; ++i) {
    const Vec3<double> c(0.6 + 1.2 * (i & 1), 0.6 + 1.2 * ((i >> 1) & 1), 0.6 + 1.2 * ((i >> 2) & 1));
    pk.add_object(cube, {c, {jitter(rng), jitter(rng), jitter(rng)}});
  }
  pk.add_pairs_within(10);
  pk.set_variable_container({2.5, 2.5, 2.5}, {1, 1, 1}, {10, 10, 10});
  pk.minimise_container_volume();
  const Problem p = pk.build();
  NloptSolver solver;
  solver.max_evaluations = 5000;
  const Result r = solver.solve(p);
  CAPTURE(to_string(r.status), r.objective, r.evaluations, r.seconds);
  REQUIRE(r.ok());
  REQUIRE(r.objective == Approx(8.0).epsilon(1e-5));
  const auto [closest, slack] = certify(pk, r.x);
  REQUIRE(closest > -1e-6);
  REQUIRE(slack > -1e-6);
}

TEST_CASE("packing problems reject what they cannot model", "[nlp][packing][errors]") {
  ThreeShapes pk;
  REQUIRE_THROWS_AS(pk.add_object(Sphere<double>(1.0), {{std::nan(""), 0, 0}, {0, 0, 0}}), invalid_input);
  pk.add_object(Sphere<double>(1.0), {{1, 1, 1}, {0, 0, 0}});
  REQUIRE_THROWS_AS(pk.add_pair(0, 0), invalid_input);
  REQUIRE_THROWS_AS(pk.add_pair(0, 3), invalid_input);
  REQUIRE_THROWS_AS(pk.set_min_distance(-1), invalid_input);
  REQUIRE_THROWS_AS(pk.set_container({1, 0, 1}), invalid_input);
  REQUIRE_THROWS_AS(pk.build(), invalid_input);  // no objective
  pk.minimise_container_volume();
  REQUIRE_THROWS_AS(pk.build(), invalid_input);  // fixed container
}

TEST_CASE("walls left out of the NLP are not constraints, the rest still bind", "[nlp][packing]") {
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  const auto rows = [&](unsigned walls) {
    ThreeShapes pk;
    pk.add_object(cube, {{1, 1, 1}, {0.1, 0.2, 0.3}});
    pk.set_container({2, 2, 2});
    if (walls != all_walls) pk.set_walls(walls);
    pk.minimise_coordinate(0, 2);
    return pk.build().constraint_count();
  };
  CHECK(rows(all_walls) == 6 * 8);
  CHECK(rows(1u << 4) == 8);  // the floor only
  CHECK(rows(0) == 0);
  ThreeShapes bad;
  CHECK_THROWS(bad.set_walls(1u << 6));
  // Only the floor: a cube minimising z rests on it (z = 1/2) though it starts far from the walls.
  ThreeShapes pk;
  const int c = pk.add_object(cube, {{5, 5, 3}, {0, 0, 0}});
  pk.set_container({2, 2, 10});
  pk.set_walls(1u << 4);
  pk.minimise_coordinate(c, 2);
  const Result r = NloptSolver{}.solve(pk.build());
  REQUIRE(r.ok());
  CHECK(r.objective == Approx(0.5).epsilon(1e-6));
}
