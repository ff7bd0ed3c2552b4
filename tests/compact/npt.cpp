#include <phipack/compact/npt.hpp>
#include <phipack/phipack.hpp>

#include "support/hard_spheres.hpp"

#include <catch2/catch.hpp>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;

Poly octahedron() {
  return phipack::platonic_solid<double>(phipack::PlatonicSolid::octahedron).centered().scaled_to_mean_width(1.0);
}

phipack::NptOptions short_run() {
  phipack::NptOptions o;
  o.quick_sweeps = 400;
  o.sweeps = 100;
  o.ramp_sweeps = 0;
  o.start_pressure = o.ramp_pressure = 100;
  o.final_pressure = 1e4;
  return o;
}

/// n octahedra from their dilute start (seed), quick-compressed for 3000 sweeps without a squeeze.
phipack::Packing<Poly> quick_compressed(std::size_t n, std::uint64_t seed) {
  auto packing = phipack::dilute_packing<Poly>(
      {octahedron()}, n, [](std::size_t) { return 0; }, seed);
  phipack::NptOptions quick;
  quick.quick_sweeps = 3000;
  quick.sweeps = 0;
  quick.squeeze = false;
  phipack::npt_compress(packing, quick);
  return packing;
}

}  // namespace

TEST_CASE("npt: the options name their bad field", "[npt]") {
  const auto bad = [](auto change) {
    phipack::NptOptions o;
    change(o);
    return o;
  };
  CHECK_THROWS_WITH(bad([](auto& o) { o.start_pressure = 0; }).validate(), Catch::Contains("start_pressure"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.final_pressure = -1; }).validate(), Catch::Contains("final_pressure"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.sweeps = -1; }).validate(), Catch::Contains("sweeps"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.acceptance = 1; }).validate(), Catch::Contains("acceptance"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.quick_step = 0.9; }).validate(), Catch::Contains("quick_step"));
  CHECK_THROWS_WITH(bad([](auto& o) { o.threads = 0; }).validate(), Catch::Contains("threads"));
  phipack::NptOptions o;
  o.ramp_sweeps = 10;
  o.sweeps = 20;
  CHECK(o.pressure(0) == Approx(o.start_pressure));
  CHECK(o.pressure(10) == Approx(o.ramp_pressure));
  CHECK(o.pressure(19) == Approx(o.final_pressure));
  CHECK(o.pressure(5) == Approx(std::sqrt(o.start_pressure * o.ramp_pressure)));
}

TEST_CASE("npt: the slow ramp holds the pressure under 200 for 40 000 sweeps from a fluid start", "[npt]") {
  const auto o = phipack::NptOptions::slow_ramp();
  CHECK_NOTHROW(o.validate());
  CHECK(o.quick_density == 0.55);
  CHECK(o.pressure(0) == Approx(20));
  CHECK(o.pressure(39999) < 200);
  CHECK(o.pressure(40000) == Approx(200));
  CHECK(o.pressure(o.sweeps - 1) == Approx(o.final_pressure));
  CHECK(o.final_pressure == phipack::NptOptions{}.final_pressure);
}

TEST_CASE("npt: the dilute start is apart, in a cubic periodic cell", "[npt]") {
  const auto p = phipack::dilute_packing<Poly>(
      {octahedron()}, 30, [](std::size_t) { return 0; }, 3);
  REQUIRE(p.periodic_cell());
  CHECK(p.size() == 30);
  CHECK(phipack::certify(p).holds());
  // 27 sites would be too few: a 4³ lattice, at 1.05 bounding diameters.
  CHECK(p.periodic_cell()->volume() == Approx(std::pow(4 * 2 * 1.05 * octahedron().bounding_radius(), 3)));
}

TEST_CASE("npt: compression under a rising pressure is dense, certified and a function of the seed", "[npt]") {
  auto a = phipack::dilute_packing<Poly>(
      {octahedron()}, 64, [](std::size_t) { return 0; }, 1);
  auto b = a;
  const double start = phipack::density(a);
  auto o = short_run();
  const auto report = phipack::npt_compress(a, o);
  CHECK(report.density_before == Approx(start));
  CHECK(report.density_after == Approx(phipack::density(a)));
  CHECK(phipack::density(a) > 3 * start);  // from 0.15 to past 0.45
  CHECK(report.quick_kept > 0);
  CHECK(report.sweeps.size() == 100);
  // Each sweep's acceptance is its translations' and turns' weighted together: between the two.
  // The sizes are the tuner's, within its caps (1 mean radius, 1 radian), and tuned down from
  // their start (0.05) at this density.
  for (const auto& s : report.sweeps) {
    CHECK(s.acceptance >= std::min(s.translation_acceptance, s.turn_acceptance) - 1e-12);
    CHECK(s.acceptance <= std::max(s.translation_acceptance, s.turn_acceptance) + 1e-12);
    CHECK((s.translation_size > 0 && s.translation_size <= 1));
    CHECK((s.turn_size > 0 && s.turn_size <= 1));
  }
  CHECK(report.sweeps.back().translation_size < 0.05);
  CHECK(report.sweeps.back().turn_acceptance > 0);
  const auto c = phipack::certify(a);
  CHECK(c.holds());
  CHECK(c.pairs > 64);
  // Two threads, the same packing.
  o.threads = 2;
  phipack::npt_compress(b, o);
  REQUIRE(b.size() == a.size());
  CHECK(b.periodic_cell()->lattice() == a.periodic_cell()->lattice());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(b.placement(i).translation == a.placement(i).translation);
    CHECK(b.placement(i).rotation == a.placement(i).rotation);
  }
}

TEST_CASE("npt: a packing it returns it takes again, run after run at a high pressure", "[npt]") {
  // Cell moves within the strain bound are not pair-tested; one that used the bound up to the
  // margin itself left a pair that the next run, rounding the centres anew, could not prove apart
  // (27 octahedra: refused after 4 of these runs).
  auto packing = quick_compressed(27, 1);
  auto run = ref::fixed_pressure(1e5, 10);
  for (int k = 0; k < 40; ++k) {
    run.seed = std::uint64_t(k + 1);
    REQUIRE_NOTHROW(phipack::npt_compress(packing, run));
  }
  CHECK(phipack::certify(packing).holds());
}

TEST_CASE("npt: many cell moves a sweep, decided by the pairs' strain budgets, keep every pair apart", "[npt]") {
  // After the particle moves every pair a strain below the cap could close is recorded with its
  // proven gap; the cell moves of that sweep test only those whose gap the strain could use up.
  // Each run starts by testing every pair (it refuses a packing that is not apart).
  auto packing = quick_compressed(64, 1);
  const double start = phipack::density(packing);
  auto run = ref::fixed_pressure(1e4, 5);
  run.cell_moves = 40;
  run.shear = true;
  long cell_kept = 0;
  for (int k = 0; k < 20; ++k) {
    run.seed = std::uint64_t(k + 1);
    run.threads = 1 + k % 2;
    phipack::NptReport report;
    REQUIRE_NOTHROW(report = phipack::npt_compress(packing, run));
    cell_kept += report.cell_kept;
    CHECK(phipack::certify(packing).holds());
  }
  CHECK(cell_kept > 40);  // 73 of the 4000 tried here
  CHECK(phipack::density(packing) > start);
}

TEST_CASE("npt: the cell moves' strain budgets are the same on any number of threads", "[npt]") {
  // strain_bound measures each pair only as far as the least bound found so far needs, and which
  // pairs a worker has seen depends on the threads; the gap a budget records must not.
  auto start = quick_compressed(64, 2);
  auto run = ref::fixed_pressure(1e4, 40);
  run.cell_moves = 40;
  std::vector<phipack::Packing<Poly>> packings;
  std::vector<long> tests;
  for (int threads : {1, 2, 3, 2}) {
    auto p = start;
    run.threads = threads;
    tests.push_back(phipack::npt_compress(p, run).pair_tests);
    packings.push_back(p);
  }
  for (std::size_t k = 1; k < packings.size(); ++k) {
    CHECK(tests[k] == tests[0]);
    CHECK(packings[k].periodic_cell()->lattice() == packings[0].periodic_cell()->lattice());
    for (std::size_t i = 0; i < start.size(); ++i)
      CHECK(packings[k].placement(i).translation == packings[0].placement(i).translation);
  }
}

TEST_CASE("npt: measuring the pressure along the run leaves the run as it was", "[npt][pressure]") {
  auto a = phipack::dilute_packing<Poly>(
      {octahedron()}, 27, [](std::size_t) { return 0; }, 2);
  auto b = a;
  auto o = short_run();
  const auto plain = phipack::npt_compress(a, o);
  o.measure_every = 25;
  const auto measured = phipack::npt_compress(b, o);
  CHECK(plain.pressures.empty());
  REQUIRE(measured.pressures.size() == 4);
  for (std::size_t k = 1; k < 4; ++k) CHECK(measured.pressures[k].sweep - measured.pressures[k - 1].sweep == 25);
  for (const auto& p : measured.pressures) {
    CHECK(p.imposed > 0);
    CHECK(p.measured > p.density);  // βP·v̄ = φ (1 + s(0⁺)/6) with contacts: above the ideal gas's φ
    CHECK(std::isfinite(p.measured));
  }
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(b.placement(i).translation == a.placement(i).translation);
  o.measure_every = -1;
  CHECK_THROWS_WITH(phipack::npt_compress(b, o), Catch::Contains("measure_every"));
}

TEST_CASE("npt: bad packings are refused with a sentence", "[npt]") {
  const Poly s = octahedron();
  phipack::Packing<Poly> walled({s}, {0}, {phipack::Placement<double>{}}, phipack::Container{{5, 5, 5}, true});
  CHECK_THROWS_WITH(phipack::npt_compress(walled, short_run()), Catch::Contains("periodic"));
  phipack::Packing<Poly> narrow({s}, {0}, {phipack::Placement<double>{}}, phipack::PeriodicCell::box({1.0, 5, 5}));
  CHECK_THROWS_WITH(phipack::npt_compress(narrow, short_run()), Catch::Contains("narrower"));
  phipack::Packing<Poly> overlapping(
      {s, s}, {0, 1}, {phipack::Placement<double>{}, phipack::Placement<double>::translated({0.1, 0, 0})},
      phipack::PeriodicCell::box({5, 5, 5}));
  CHECK_THROWS_WITH(phipack::npt_compress(overlapping, short_run()), Catch::Contains("objects 0 and 1"));
}

TEST_CASE("npt: SplitMix64 is the reference generator, so cell streams are the same everywhere", "[npt]") {
  phipack::SplitMix64 rng(0);
  CHECK(rng() == 0xe220a8397b1dcdafULL);  // the reference implementation's first output from state 0
  CHECK(rng() == 0x6e789e6aa1b965f4ULL);
  phipack::SplitMix64 a(42), b(42);
  for (int k = 0; k < 100; ++k) CHECK(phipack::unit_uniform(a) == phipack::unit_uniform(b));
  CHECK(phipack::unit_uniform(a) < 1.0);
}

TEST_CASE("npt: the strain bound holds for pairs beyond the 27 cells around, where the cells are narrow", "[npt]") {
  // Two spheres of diameter 1, 1.007 apart along a cell 4.02 long: on a grid of 4 cells 1.005 wide they
  // lie in cells 0 and 2, which are not side by side, yet a strain of 0.7 % closes their gap.
  // The bound may count only the pairs it reads, so the cells it reads by must be wider.
  using Ball = phipack::Sphere<double>;
  long kept = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto packing = phipack::dilute_packing<Ball>(
        {Ball(0.5)}, 2, [](std::size_t) { return 0; }, 1);
    Eigen::Matrix3d lattice = Eigen::Vector3d(4.02, 1.2, 1.2).asDiagonal();
    packing.set_periodic_cell(phipack::PeriodicCell(lattice));
    packing.set_placements({phipack::Placement<double>::translated({1.004, 0.6, 0.6}),
                            phipack::Placement<double>::translated({2.011, 0.6, 0.6})});
    REQUIRE(phipack::certify(packing).holds());
    auto run = ref::fixed_pressure(1e6, 1);
    run.greedy = false;
    run.shear = false;
    run.cell_moves = 40;
    run.seed = seed;
    phipack::NptReport report;
    REQUIRE_NOTHROW(report = phipack::npt_compress(packing, run));
    kept += report.cell_kept;
    CHECK(phipack::certify(packing).holds());
  }
  CHECK(kept > 0);
}
