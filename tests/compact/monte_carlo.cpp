#include <catch2/catch.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/phipack.hpp>
#include <phipack/scene/shape_set.hpp>

#include <random>

using namespace phipack;

namespace {

struct Scene {
  std::vector<ConvexPolyhedron<double>> shapes;
  std::vector<int> shape_of;
  std::vector<Placement<double>> at;
  Vec3<double> box{5, 5, 10};
};

// A dilute random packing of three random hulls of unit mean width, by rejection.
Scene dilute(int count, std::uint64_t seed) {
  Scene s;
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 3; ++k) s.shapes.push_back(random_convex_polyhedron<double>(rng).scaled_to_mean_width(1.0));
  std::normal_distribution<double> g;
  for (int tries = 0; int(s.at.size()) < count && tries < 20000; ++tries) {
    const int k = int(rng() % s.shapes.size());
    const double r = s.shapes[std::size_t(k)].bounding_radius();
    Placement<double> p{{r + (s.box[0] - 2 * r) * unit_uniform(rng), r + (s.box[1] - 2 * r) * unit_uniform(rng),
                         r + (s.box[2] - 2 * r) * unit_uniform(rng)},
                        Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix()};
    bool free = true;
    for (std::size_t j = 0; j < s.at.size() && free; ++j)
      free = signed_distance(s.shapes[std::size_t(k)], p, s.shapes[std::size_t(s.shape_of[j])], s.at[j]).lower > 0.01;
    if (free) s.at.push_back(p), s.shape_of.push_back(k);
  }
  REQUIRE(int(s.at.size()) == count);
  return s;
}

void require_certified(const Scene& s) {
  for (std::size_t i = 0; i < s.at.size(); ++i) {
    REQUIRE(detail::wall_slack(s.shapes[std::size_t(s.shape_of[i])], s.at[i], s.box, true) >= 0);
    for (std::size_t j = i + 1; j < s.at.size(); ++j)
      REQUIRE(detail::pair_lower(s.shapes[std::size_t(s.shape_of[i])], s.at[i], s.shapes[std::size_t(s.shape_of[j])],
                                 s.at[j]) >= 0);
  }
}

}  // namespace

TEST_CASE("Monte Carlo at zero temperature only lowers the pile, and every pair stays certified", "[compact]") {
  Scene s = dilute(40, 3);
  MonteCarloOptions o;
  o.container = s.box;
  o.temperature = 0;
  o.sweeps = 300;
  const auto report = monte_carlo_compact(s.shapes, s.shape_of, s.at, o);
  require_certified(s);
  CHECK(report.potential_after < report.potential_before - 1.0);
  for (std::size_t k = 1; k < report.sweeps.size(); ++k)
    CHECK(report.sweeps[k].potential <= report.sweeps[k - 1].potential);
  // The move sizes are tuned towards the acceptance band.
  CHECK(report.sweeps.back().acceptance > 0.1);
  CHECK(report.sweeps.back().acceptance < 0.6);
}

TEST_CASE("Monte Carlo's result does not depend on the number of threads", "[compact]") {
  Scene one = dilute(30, 5), two = one;
  MonteCarloOptions o;
  o.container = one.box;
  o.temperature = 0.05;
  o.cooling = 0.98;
  o.sweeps = 60;
  o.seed = 11;
  o.threads = 1;
  const auto a = monte_carlo_compact(one.shapes, one.shape_of, one.at, o);
  o.threads = 2;
  const auto b = monte_carlo_compact(two.shapes, two.shape_of, two.at, o);
  CHECK(a.kept == b.kept);
  for (std::size_t i = 0; i < one.at.size(); ++i) {
    CHECK(one.at[i].translation == two.at[i].translation);
    CHECK(one.at[i].rotation == two.at[i].rotation);
  }
  require_certified(one);
  // Hot enough, the pile rises against gravity (a sweep ends higher than the one before).
  o.temperature = 10;
  o.cooling = 1;
  o.sweeps = 20;
  const auto hot = monte_carlo_compact(one.shapes, one.shape_of, one.at, o);
  bool rose = false;
  for (std::size_t k = 1; k < hot.sweeps.size(); ++k)
    rose = rose || hot.sweeps[k].potential > hot.sweeps[k - 1].potential;
  CHECK(rose);
  require_certified(one);
}

TEST_CASE("Monte Carlo moves only the movable particles and works on a cylinder scene", "[compact]") {
  using Set = ShapeSet<Sphere<double>, Cylinder<double>>;
  const std::vector<Set> shapes{Sphere<double>(0.5), Cylinder<double>(0.4, 1.2)};
  std::vector<Placement<double>> at{Placement<double>::translated({1, 1, 1}), Placement<double>::translated({1, 1, 3}),
                                    Placement<double>::translated({1.1, 0.9, 5})};
  MonteCarloOptions o;
  o.container = {2, 2, 8};
  o.temperature = 0;
  o.sweeps = 500;
  o.movable = {1, 1, 0};
  const auto fixed = at[2];
  const auto report = monte_carlo_compact(shapes, std::vector<int>{0, 1, 0}, at, o);
  CHECK(at[2].translation == fixed.translation);
  CHECK(report.potential_after < report.potential_before - 0.4);
  CHECK(at[0].translation[2] == Approx(0.5).margin(0.05));  // the sphere has come down to the floor
  CHECK(signed_distance(shapes[0], at[0], shapes[1], at[1]).lower >= 0);
  CHECK(signed_distance(shapes[1], at[1], shapes[0], at[2]).lower >= 0);
}

TEST_CASE("Monte Carlo rejects bad input with a clear error", "[compact]") {
  Scene s = dilute(2, 1);
  MonteCarloOptions o;
  o.container = s.box;
  CHECK_THROWS_AS(monte_carlo_compact(s.shapes, std::vector<int>{0}, s.at, o), invalid_input);
  auto bad = o;
  bad.temperature = -1;
  CHECK_THROWS_AS(monte_carlo_compact(s.shapes, s.shape_of, s.at, bad), invalid_input);
  bad = o;
  bad.cooling = 0;
  CHECK_THROWS_AS(monte_carlo_compact(s.shapes, s.shape_of, s.at, bad), invalid_input);
  bad = o;
  bad.container[2] = -1;
  CHECK_THROWS_AS(monte_carlo_compact(s.shapes, s.shape_of, s.at, bad), invalid_input);
  bad = o;
  bad.acceptance = 1;
  CHECK_THROWS_AS(monte_carlo_compact(s.shapes, s.shape_of, s.at, bad), invalid_input);
}
