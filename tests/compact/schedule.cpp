// The one schedule type of the compactions: its knots, the options' schedules built on it, and a
// run driven by a schedule of the user's own.
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/compact/npt.hpp>
#include <phipack/compact/piston.hpp>
#include <phipack/compact/schedule.hpp>
#include <phipack/shapes/generators.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using phipack::Schedule;

TEST_CASE("schedule: geometric between knots, held outside them, a step at a repeated sweep", "[schedule]") {
  const Schedule c = Schedule::constant(7);
  CHECK(c.at(-5) == 7);
  CHECK(c.at(0) == 7);
  CHECK(c.at(1000000) == 7);
  const Schedule g = Schedule::geometric(100, 1e6, 4);
  CHECK(g.at(0) == 100);
  CHECK(g.at(2) == Approx(1e4));  // half way in sweeps is half way in decades
  CHECK(g.at(1) == Approx(1e3));
  CHECK(g.at(4) == Approx(1e6));
  CHECK(g.at(9) == 1e6);
  CHECK(g.at(-1) == 100);
  // A step: 1 up to sweep 10, then 50 from sweep 10 on, falling to 5 at sweep 20.
  const Schedule s = Schedule().then(0, 1).then(10, 1).then(10, 50).then(20, 5);
  CHECK(s.at(9) == 1);
  CHECK(s.at(10) == 50);
  CHECK(s.at(15) == Approx(std::sqrt(50.0 * 5.0)));
  CHECK(s.at(25) == 5);
  // From 0 a geometric schedule stays 0 (the anneal from a frozen start).
  CHECK(Schedule::geometric(0, 1, 10).at(5) == 0);
  CHECK(Schedule().at(3) == 0);
}

TEST_CASE("schedule: validation names the schedule and the knot", "[schedule]") {
  CHECK_THROWS_WITH(Schedule().validate("npt_compress", "pressures"), Catch::Contains("pressures has no knot"));
  CHECK_THROWS_WITH(Schedule().then(5, 1).then(3, 2).validate("x", "pressures"), Catch::Contains("knot 1"));
  CHECK_THROWS_WITH(Schedule().then(0, 1).then(3, 0).validate("x", "pressures"), Catch::Contains("> 0"));
  CHECK_NOTHROW(Schedule().then(0, 1).then(3, 0).validate("x", "temperatures", true));
  CHECK_THROWS_WITH(Schedule().then(0, 0).then(3, 1).validate("x", "temperatures", true),
                    Catch::Contains("rise from 0"));
  CHECK_THROWS_WITH(Schedule::constant(NAN).validate("x", "temperatures", true), Catch::Contains("finite"));
  phipack::NptOptions o;
  o.pressures = Schedule().then(-1, 5);
  CHECK_THROWS_WITH(o.validate(), Catch::Contains("npt_compress: pressures"));
  phipack::PistonOptions p;
  p.pressures = Schedule::constant(-3);
  CHECK_THROWS_WITH(p.validate(), Catch::Contains("piston_compress: pressures"));
}

TEST_CASE("schedule: the options' schedules are their fields' ramps, the presets the library's runs", "[schedule]") {
  // The NPT ramp: geometric from start to ramp over ramp_sweeps, then to final at the last sweep.
  phipack::NptOptions n;
  n.start_pressure = 10, n.ramp_pressure = 1000, n.ramp_sweeps = 100, n.final_pressure = 1e5, n.sweeps = 301;
  const Schedule ns = n.pressure_schedule();
  for (long k : {0L, 37L, 99L, 100L, 101L, 250L, 300L}) {
    const double expected =
        k < 100 ? 10 * std::pow(100.0, double(k) / 100) : 1000 * std::pow(100.0, double(k - 100) / 200);
    CHECK(ns.at(k) == Approx(expected).epsilon(1e-14));
  }
  n.ramp_sweeps = 0;  // the ramp skipped: from ramp_pressure at once
  CHECK(n.pressure(0) == 1000);
  const Schedule slow = Schedule::slow_ramp(), jam = phipack::NptOptions::slow_ramp().pressure_schedule();
  for (long k : {0L, 1L, 20000L, 39999L, 40000L, 60000L, 79999L}) CHECK(jam.at(k) == slow.at(k));
  // From a dilute fluid: 5 → 50 over the first half, 200 at three quarters, 10⁶ at the last
  // sweep, for any run length; NptOptions::dilute_ramp() is its 160 000 sweeps from 0.40.
  for (long sweeps : {160000L, 600L, 61L}) {
    const Schedule d = Schedule::dilute_ramp(sweeps);
    CHECK(d.at(0) == 5);
    CHECK(d.at(sweeps / 2) == Approx(50).epsilon(1e-14));
    CHECK(d.at(3 * sweeps / 4) == Approx(200).epsilon(1e-14));
    CHECK(d.at(sweeps - 1) == Approx(1e6).epsilon(1e-14));
    CHECK(d.at(sweeps / 4) == Approx(5 * std::sqrt(10.0)).epsilon(1e-12));
  }
  const phipack::NptOptions dilute = phipack::NptOptions::dilute_ramp();
  CHECK(dilute.quick_density == 0.40);
  CHECK(dilute.sweeps == 160000);
  for (long k : {0L, 40000L, 80000L, 100000L, 120000L, 159999L})
    CHECK(dilute.pressure(k) == Schedule::dilute_ramp().at(k));
  CHECK(Schedule::parse("0:5,80000:50,120000:200,159999:1e6").at(100000) == Schedule::dilute_ramp().at(100000));
  // The anneal: the Monte Carlo defaults.
  const Schedule mc = phipack::MonteCarloOptions{}.temperature_schedule(), anneal = Schedule::anneal();
  for (long k : {0L, 7000L, 13999L, 14000L}) CHECK(mc.at(k) == anneal.at(k));
  CHECK(anneal.at(14000) == Approx(1e-4));
  // The piston's ramp, and a schedule of the user's own in its place.
  phipack::PistonOptions p;
  p.sweeps = 5;
  CHECK(p.pressure(4) == Approx(p.final_pressure));
  p.pressures = Schedule::constant(42);
  CHECK(p.pressure(3) == 42);
}

TEST_CASE("schedule: a pressure schedule of the user's own drives npt_compress sweep by sweep", "[schedule][npt]") {
  using Poly = phipack::ConvexPolyhedron<double>;
  const Poly octahedron =
      phipack::platonic_solid<double>(phipack::PlatonicSolid::octahedron).centered().scaled_to_mean_width(1.0);
  auto packing = phipack::dilute_packing<Poly>(
      {octahedron}, 16, [](std::size_t) { return 0; }, 5);
  phipack::NptOptions o;
  o.quick_sweeps = 0;
  o.sweeps = 12;
  o.squeeze = false;
  o.pressures = Schedule().then(0, 2).then(5, 2).then(5, 40).then(11, 400);
  const auto report = phipack::npt_compress(packing, o);
  REQUIRE(report.sweeps.size() == 12);
  for (std::size_t k = 0; k < 12; ++k) CHECK(report.sweeps[k].pressure == o.pressures->at(long(k)));
  CHECK(report.sweeps[4].pressure == 2);
  CHECK(report.sweeps[5].pressure == 40);
  CHECK(report.density_after > report.density_before);
}

TEST_CASE("schedule: parsed from SWEEP:VALUE knots, a bad knot named", "[schedule]") {
  const Schedule s = Schedule::parse("0:20,40000:200,79999:1e6");
  for (long k : {0L, 123L, 40000L, 55555L, 79999L}) CHECK(s.at(k) == Schedule::slow_ramp().at(k));
  CHECK(Schedule::parse("7:0.5").knots().size() == 1);
  CHECK_THROWS_WITH(Schedule::parse("0:20,x"), Catch::Contains("knot 1 (\"x\")"));
  CHECK_THROWS_WITH(Schedule::parse("0:20,"), Catch::Contains("knot 1"));
  CHECK_THROWS_WITH(Schedule::parse("0:2e"), Catch::Contains("knot 0"));
  CHECK_THROWS_WITH(Schedule::parse("1.5:2"), Catch::Contains("knot 0"));
  CHECK_THROWS_WITH(Schedule::parse(""), Catch::Contains("knot 0"));
}
