// The compactions' stages on their own: what each promises, apart from the loop around it.
#include <catch2/catch.hpp>
#include <phipack/compact/compaction.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/phipack.hpp>

#include <random>

using namespace phipack;

namespace {
/// Two unit cubes in a 4 × 4 × 4 box: one on the floor, one floating above it.
Packing<ConvexPolyhedron<double>> two_cubes() {
  const std::vector<ConvexPolyhedron<double>> shapes{platonic_solid<double>(PlatonicSolid::cube, 1.0)};
  return {shapes,
          {0, 0},
          {Placement<double>::translated({1, 1, 0.5}), Placement<double>::translated({1, 1, 2.5})},
          Container{{4, 4, 4}}};
}
}  // namespace

TEST_CASE("compaction stages: the scene, the kept bound and the options' checks", "[compact]") {
  const auto packing = two_cubes();
  MonteCarloOptions o;
  const auto [scene, at] = detail::prepare_compaction(packing, o, "test");
  CHECK(scene.total_volume == Approx(2.0));
  CHECK(scene.potential(at) == Approx(1.5));  // mean centre height, volume-weighted
  CHECK(scene.up == Vec3<double>(0, 0, 1));
  CHECK(at.size() == 2);
  // A bound kept ≥ 0 may shrink to half of itself or of the margin; a negative one may not fall.
  CHECK(detail::kept_lower(1.0, 0.1) == 0.05);
  CHECK(detail::kept_lower(0.01, 0.1) == 0.005);
  CHECK(detail::kept_lower(-0.2, 0.1) == -0.2);
  o.sweeps = -1;
  CHECK_THROWS_WITH(detail::prepare_compaction(packing, o, "test"), Catch::Contains("sweeps"));
  // One factor a sweep from the start to the final temperature; none from 0.
  o = MonteCarloOptions{};
  o.temperature = 1;
  o.final_temperature = 0.01;
  o.sweeps = 2;
  CHECK(o.temperature_schedule().at(1) == Approx(0.1));
  CHECK(o.temperature_schedule().at(2) == Approx(0.01));
  o.temperature = 0;
  CHECK(o.temperature_schedule().at(1) == 0);
  o.temperatures = Schedule().then(0, 1).then(10, -1);
  CHECK_THROWS_WITH(detail::prepare_compaction(packing, o, "test"), Catch::Contains("temperatures"));
}

TEST_CASE("Monte Carlo stages: acceptance, the cell a centre may not leave, the walls", "[compact]") {
  const auto packing = two_cubes();
  MonteCarloOptions o;
  o.temperature = o.final_temperature = 0;
  const auto [scene, at] = detail::prepare_compaction(packing, o, "test");
  auto placements = at;
  ThreadCrew crew(1);
  detail::MonteCarloRun<ConvexPolyhedron<double>> run({packing, placements, scene, crew, placements.size()}, o);
  // At T = 0 a lift is never kept, a fall always is.
  CHECK(run.metropolis(1, -0.1, 0.999));
  CHECK_FALSE(run.metropolis(1, 0.1, 0.0));
  MonteCarloOptions hot = o;
  hot.temperature = hot.final_temperature = 1;
  detail::MonteCarloRun<ConvexPolyhedron<double>> warm({packing, placements, scene, crew, placements.size()}, hot);
  // exp(−(V/V̄)·lift / (T·R̄)) with V = V̄: a draw below it keeps the lift, one above does not.
  const double keep = std::exp(-0.1 / scene.mean_radius);
  CHECK(warm.metropolis(1, 0.1, keep * 0.99));
  CHECK_FALSE(warm.metropolis(1, 0.1, keep * 1.01));
  // The walls: the floating cube may move inside, not through the lid; the one on the floor not
  // below it.
  CHECK(run.inside_walls(1, Placement<double>::translated({1, 1, 3.4})));
  CHECK_FALSE(run.inside_walls(1, Placement<double>::translated({1, 1, 3.6})));
  CHECK_FALSE(run.inside_walls(0, Placement<double>::translated({1, 1, 0.4})));
  // After a sweep's grid is laid, a trial may not take a centre out of its cell.
  MonteCarloReport report;
  run.sweep(0, report);
  CHECK(run.stays_home(1, placements[1]));
  CHECK_FALSE(run.stays_home(1, Placement<double>::translated({1, 1, 2.5 + 10})));
  // Proven apart from every neighbour: the floating cube may not move into the other.
  MonteCarloReport unused;
  detail::MoveCounters work(1, 2);
  CHECK(run.free_of_neighbours(1, placements[1], work));
  CHECK_FALSE(
      run.free_of_neighbours(1, Placement<double>::translated({1.2, 1, placements[0].translation.z() + 0.9}), work));
}
