#include <catch2/catch.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/certificate.hpp>
#include <phipack/scene/shape_set.hpp>

#include <random>

using namespace phipack;

namespace {

using Hulls = Packing<ConvexPolyhedron<double>>;

// A dilute random packing of three random hulls of unit mean width in a 5 × 5 × 10 box, by rejection.
Hulls dilute(int count, std::uint64_t seed) {
  const Vec3<double> box{5, 5, 10};
  std::vector<ConvexPolyhedron<double>> shapes;
  std::vector<int> shape_of;
  std::vector<Placement<double>> at;
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 3; ++k) shapes.push_back(random_convex_polyhedron<double>(rng).scaled_to_mean_width(1.0));
  std::normal_distribution<double> g;
  for (int tries = 0; int(at.size()) < count && tries < 20000; ++tries) {
    const int k = int(rng() % shapes.size());
    const double r = shapes[std::size_t(k)].bounding_radius();
    Placement<double> p{{r + (box[0] - 2 * r) * unit_uniform(rng), r + (box[1] - 2 * r) * unit_uniform(rng),
                         r + (box[2] - 2 * r) * unit_uniform(rng)},
                        Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix()};
    bool free = true;
    for (std::size_t j = 0; j < at.size() && free; ++j)
      free = signed_distance(shapes[std::size_t(k)], p, shapes[std::size_t(shape_of[j])], at[j]).lower > 0.01;
    if (free) at.push_back(p), shape_of.push_back(k);
  }
  REQUIRE(int(at.size()) == count);
  return {shapes, shape_of, at, Container{box}};
}

void require_certified(const Hulls& p) {
  const auto c = certify(p);
  REQUIRE(c.min_distance >= 0);
  REQUIRE(c.worst_outside <= 0);
}

}  // namespace

TEST_CASE("Monte Carlo at zero temperature only lowers the pile, and every pair stays certified", "[compact]") {
  Hulls p = dilute(40, 3);
  MonteCarloOptions o;
  o.temperature = 0;
  o.sweeps = 300;
  const auto report = monte_carlo_compact(p, o);
  require_certified(p);
  CHECK(report.stopped == MonteCarloStop::sweeps);
  CHECK(report.potential_after < report.potential_before - 1.0);
  for (std::size_t k = 1; k < report.sweeps.size(); ++k)
    CHECK(report.sweeps[k].potential <= report.sweeps[k - 1].potential);
  // The move sizes are tuned towards the acceptance band.
  CHECK(report.sweeps.back().acceptance > 0.1);
  CHECK(report.sweeps.back().acceptance < 0.6);
}

TEST_CASE("Monte Carlo's result does not depend on the number of threads", "[compact]") {
  Hulls one = dilute(30, 5), two = one;
  MonteCarloOptions o;
  o.temperature = 0.05;
  o.final_temperature = 0.05 * std::pow(0.98, 60);
  o.sweeps = 60;
  o.seed = 11;
  o.threads = 1;
  const auto a = monte_carlo_compact(one, o);
  o.threads = 2;
  const auto b = monte_carlo_compact(two, o);
  CHECK(a.kept == b.kept);
  for (std::size_t i = 0; i < one.size(); ++i) {
    CHECK(one.placement(i).translation == two.placement(i).translation);
    CHECK(one.placement(i).rotation == two.placement(i).rotation);
  }
  // The schedule runs from the start to the final temperature by one factor a sweep.
  CHECK(a.sweeps.front().temperature == Approx(0.05 * 0.98));
  CHECK(a.sweeps.back().temperature == Approx(o.final_temperature));
  require_certified(one);
  // Hot enough, the pile rises against gravity (a sweep ends higher than the one before).
  o.temperature = o.final_temperature = 10;
  o.sweeps = 20;
  const auto hot = monte_carlo_compact(one, o);
  bool rose = false;
  for (std::size_t k = 1; k < hot.sweeps.size(); ++k)
    rose = rose || hot.sweeps[k].potential > hot.sweeps[k - 1].potential;
  CHECK(rose);
  require_certified(one);
}

TEST_CASE("Monte Carlo moves only the movable particles and works on a cylinder scene", "[compact]") {
  using Set = ShapeSet<Sphere<double>, Cylinder<double>>;
  const std::vector<Set> shapes{Sphere<double>(0.5), Cylinder<double>(0.4, 1.2)};
  Packing<Set> p(shapes, {0, 1, 0},
                 {Placement<double>::translated({1, 1, 1}), Placement<double>::translated({1, 1, 3}),
                  Placement<double>::translated({1.1, 0.9, 5})},
                 Container{{2, 2, 8}});
  MonteCarloOptions o;
  o.temperature = 0;
  o.sweeps = 500;
  o.movable = {1, 1, 0};
  const auto fixed = p.placement(2);
  const auto report = monte_carlo_compact(p, o);
  CHECK(p.placement(2).translation == fixed.translation);
  CHECK(report.potential_after < report.potential_before - 0.4);
  CHECK(p.placement(0).translation[2] == Approx(0.5).margin(0.05));  // the sphere has come down to the floor
  CHECK(certify(p).min_distance >= 0);
}

TEST_CASE("Monte Carlo rejects bad input with a clear error, naming the field", "[compact]") {
  Hulls p = dilute(2, 1);
  MonteCarloOptions o;
  const auto refuses = [&](const MonteCarloOptions& bad, const std::string& field) {
    try {
      monte_carlo_compact(p, bad);
      FAIL("accepted bad " << field);
    } catch (const invalid_input& e) {
      CHECK_THAT(e.what(), Catch::Matchers::Contains(field));
    }
  };
  auto bad = o;
  bad.temperature = -1;
  refuses(bad, "temperature");
  bad = o;
  bad.final_temperature = std::numeric_limits<double>::quiet_NaN();
  refuses(bad, "final_temperature");
  bad = o;
  bad.acceptance = 1;
  refuses(bad, "acceptance");
  bad = o;
  bad.movable = {1};
  refuses(bad, "movable");
  bad = o;
  bad.gravity = Vec3<double>::Zero();
  refuses(bad, "gravity");
  bad = o;
  bad.threads = 0;
  refuses(bad, "threads");
  Hulls loose(p.shapes(), p.shape_of(), p.placements());  // no container
  CHECK_THROWS_AS(monte_carlo_compact(loose, o), invalid_input);
  // A time limit of 0 stops before the first sweep and says so.
  o.seconds = 0;
  const auto r = monte_carlo_compact(p, o);
  CHECK(r.stopped == MonteCarloStop::time);
  CHECK(r.sweeps.empty());
}

TEST_CASE("Monte Carlo: the same run whichever compiler built it", "[compact]") {
  // 27 unit cubes on a lattice in a 6 × 6 × 6 box, 40 sweeps with turns: the turns' random axes
  // are drawn in a fixed order, so this trajectory is the same under GCC and Clang (the CI runs
  // it under both) and the value below is one any build must reproduce.
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  std::vector<Placement<double>> at;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z) at.push_back(Placement<double>::translated({1 + 2.0 * x, 1 + 2.0 * y, 1 + 2.0 * z}));
  Packing<ConvexPolyhedron<double>> p({cube}, std::vector<int>(27, 0), at, Container{{6, 6, 6}});
  MonteCarloOptions o;
  o.sweeps = 40;
  o.seed = 11;
  const auto report = monte_carlo_compact(p, o);
  require_certified(p);
  // Clang, with the axis drawn as a constructor's arguments in its order, gave 2.4661476.
  CHECK(report.potential_after == Approx(2.4565846456286664).epsilon(1e-9));
}
