#include <phipack/compact/event_chain.hpp>
#include <phipack/compact/npt.hpp>
#include <phipack/phipack.hpp>

#include "support/hard_spheres.hpp"

#include <catch2/catch.hpp>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;
using Ball = phipack::Sphere<double>;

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
