#include <phipack/compact/event_chain.hpp>
#include <phipack/compact/npt.hpp>
#include <phipack/phipack.hpp>

#include "support/hard_spheres.hpp"

#include <catch2/catch.hpp>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;
using Ball = phipack::Sphere<double>;

phipack::Placement<double> at(double x, double y, double z) {
  phipack::Placement<double> p;
  p.translation = phipack::Vec3<double>(x, y, z);
  return p;
}

/// Quick compression alone, until the density passes `density`.
template <class Shape>
void quick_compress_to(phipack::Packing<Shape>& packing, double density) {
  phipack::NptOptions quick;
  quick.quick_density = density;
  quick.sweeps = 0;
  quick.squeeze = false;
  phipack::npt_compress(packing, quick);
}

/// Sweeps of particle moves and `chains` chains each in a fixed cell (no cell moves, no greedy
/// compression): a run at fixed density.
phipack::NptOptions fixed_cell(long sweeps, long chains) {
  auto run = ref::fixed_pressure(3, sweeps);
  run.greedy = false;
  run.cell_moves = 0;
  run.chains = chains;
  return run;
}

}  // namespace

TEST_CASE("event chain: the first contact along a line, for spheres and for cubes face to face", "[chain]") {
  const double gap = 1e-6;
  const phipack::Vec3<double> x(1, 0, 0);
  bool met = false;
  // Spheres of radius 0.5, centres 3 apart: they meet after 2, less the gap kept (2 to 2.5 gaps).
  const double t = phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(3, 0, 0), x, gap, 10.0, met);
  CHECK(met);
  CHECK(t >= 2 - 2.5 * gap);
  CHECK(t <= 2 - 2 * gap + 1e-12);
  // Moving away, or passing beside it: the limit, not met.
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(3, 0, 0), -x, gap, 10.0, met) == 10.0);
  CHECK_FALSE(met);
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(3, 1.5, 0), x, gap, 10.0, met) == 10.0);
  CHECK_FALSE(met);
  // Already touching (closer than two gaps): met at once going towards it, never going away.
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(1 + gap, 0, 0), x, gap, 1.0, met) == 0.0);
  CHECK(met);
  CHECK(phipack::detail::first_contact(Ball(0.5), at(0, 0, 0), Ball(0.5), at(1 + gap, 0, 0), -x, gap, 1.0, met) == 1.0);
  CHECK_FALSE(met);
  // Unit cubes face to face, 0.5 apart, one sliding along the other's normal.
  const Poly cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0).centered();
  const double c = phipack::detail::first_contact(cube, at(0, 0, 0), cube, at(1.5, 0.2, 0), x, gap, 10.0, met);
  CHECK(met);
  CHECK(c == Approx(0.5 - 2 * gap).margin(0.5 * gap));
  CHECK(c <= 0.5 - 2 * gap + 1e-12);
  // The sphere test that orders the candidates.
  CHECK(phipack::detail::sphere_entry(phipack::Vec3<double>(3, 0, 0), x, 1.0) == Approx(2));
  CHECK(phipack::detail::sphere_entry(phipack::Vec3<double>(0.5, 0, 0), x, 1.0) == 0.0);
  CHECK(std::isinf(phipack::detail::sphere_entry(phipack::Vec3<double>(-3, 0, 0), x, 1.0)));
  CHECK(std::isinf(phipack::detail::sphere_entry(phipack::Vec3<double>(3, 1.2, 0), x, 1.0)));
}

TEST_CASE("event chain: hard spheres at a fixed density, the chains' pressure is Carnahan-Starling's", "[chain][npt]") {
  // 216 spheres quick-compressed to 0.40, then sweeps of particle moves and 50 chains each, the
  // cell fixed (no cell moves, no greedy compression): βP/ρ = 1 + Σ lifts (x_j − x_i)·e / Σ travel.
  // Carnahan & Starling at the density reached (about 0.41) give βP·v ≈ 3.07; the estimator's
  // statistical error over 10 000 chains is about 1 %.
  auto packing = phipack::dilute_packing<Ball>(
      {Ball(0.5)}, 216, [](std::size_t) { return 0; }, 5, 1.35);
  quick_compress_to(packing, 0.40);
  auto run = fixed_cell(50, 50);
  phipack::npt_compress(packing, run);  // settles the quick compression's state
  run.sweeps = 200;
  run.seed = 2;
  const auto report = phipack::npt_compress(packing, run);
  const double phi = report.density_after;
  CHECK(phi == Approx(report.density_before));  // the cell did not move
  CHECK(report.chains.chains == 200 * 50);
  CHECK(report.chains.travel == Approx(200 * 50 * 2 * 0.5));  // every chain ran its length
  CHECK(report.chains.lifts > report.chains.chains);
  CHECK(report.chains.shortened == 0);
  CHECK(phi * report.chains.pressure_over_density() == Approx(ref::carnahan_starling_pressure(phi)).epsilon(0.04));
  CHECK(phipack::certify(packing).holds());
}

TEST_CASE("event chain: on octahedra the chains' pressure is the scale distribution's", "[chain][pressure]") {
  // Two estimators from different mechanisms (hand-ons along a chain; contacts under a scaling),
  // on one run of 125 octahedra at a fixed density near 0.45: snapshots every 20 sweeps.
  const Poly octahedron =
      phipack::platonic_solid<double>(phipack::PlatonicSolid::octahedron).centered().scaled_to_mean_width(1.0);
  auto packing = phipack::dilute_packing<Poly>(
      {octahedron}, 125, [](std::size_t) { return 0; }, 7);
  quick_compress_to(packing, 0.45);
  auto run = fixed_cell(20, 20);
  phipack::ScaleHistogram sdf;
  phipack::ChainCounts chains;
  for (int k = 0; k < 24; ++k) {
    run.seed = std::uint64_t(k + 1);
    const auto report = phipack::npt_compress(packing, run);
    if (k < 4) continue;
    chains.add(report.chains);
    sdf.add(phipack::scale_histogram(packing, 0.05, 50));
  }
  const double phi = phipack::density(packing);
  CHECK(phi == Approx(0.45).margin(0.02));  // quick compression stops within a step of its density
  CHECK(phi * chains.pressure_over_density() == Approx(sdf.reduced_pressure()).epsilon(0.08));
  CHECK(phipack::certify(packing).holds());
}

TEST_CASE("event chains in a dense NPT run: certified, a function of the seed, not of the threads", "[chain][npt]") {
  const Poly octahedron =
      phipack::platonic_solid<double>(phipack::PlatonicSolid::octahedron).centered().scaled_to_mean_width(1.0);
  auto a = phipack::dilute_packing<Poly>(
      {octahedron}, 64, [](std::size_t) { return 0; }, 3);
  phipack::NptOptions o;
  o.quick_sweeps = 400;
  o.sweeps = 40;
  o.ramp_sweeps = 0;
  o.start_pressure = o.ramp_pressure = 100;
  o.final_pressure = 1e4;
  o.chains = 10;
  auto b = a;
  const auto report = phipack::npt_compress(a, o);
  CHECK(report.chains.chains == 400);
  CHECK(report.chains.lifts > 0);
  CHECK(phipack::certify(a).holds());
  o.threads = 2;
  phipack::npt_compress(b, o);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(b.placement(i).translation == a.placement(i).translation);
    CHECK(b.placement(i).rotation == a.placement(i).rotation);
  }
  o.chains = -1;
  CHECK_THROWS_WITH(phipack::npt_compress(b, o), Catch::Contains("chains"));
  o.chains = 1;
  o.chain_length = 0;
  CHECK_THROWS_WITH(phipack::npt_compress(b, o), Catch::Contains("chain_length"));
}
