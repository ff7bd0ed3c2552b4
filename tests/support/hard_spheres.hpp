// Hard spheres as the reference fluid of the NPT sampler: Carnahan & Starling's equation of state
// (J. Chem. Phys. 51, 635, 1969) and the protocol that samples it with npt_compress, shared by
// tests/scene/pressure.cpp and benchmarks/hard_sphere_eos.cpp; and the fixed-pressure runs the
// NPT tests chain.
#pragma once

#include <phipack/compact/npt.hpp>
#include <phipack/scene/pressure.hpp>

#include <cmath>
#include <cstdint>
#include <functional>

namespace ref {

/// βP·v = φ (1 + φ + φ² − φ³) / (1 − φ)³, v the volume of one sphere.
inline double carnahan_starling_pressure(double phi) {
  return phi * (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
}

/// The φ at which carnahan_starling_pressure is `pressure` (bisection on the fluid branch).
inline double carnahan_starling_density(double pressure) {
  double lo = 0, hi = 0.6;
  for (int k = 0; k < 60; ++k) {
    const double phi = 0.5 * (lo + hi);
    (carnahan_starling_pressure(phi) < pressure ? lo : hi) = phi;
  }
  return 0.5 * (lo + hi);
}

/// NPT sweeps at one fixed reduced pressure, no quick compression and no squeeze: the runs the
/// tests chain (greedy compression left on; sampling the equation of state turns it off).
inline phipack::NptOptions fixed_pressure(double pressure, long sweeps) {
  phipack::NptOptions run;
  run.quick_sweeps = 0;
  run.sweeps = sweeps;
  run.ramp_sweeps = 0;
  run.squeeze = false;
  run.start_pressure = run.ramp_pressure = run.final_pressure = pressure;
  return run;
}

/// N spheres of diameter 1 on a simple cubic lattice at 0.21, quick-compressed to
/// `start_density`, then npt_compress at the fixed reduced pressure (greedy compression and
/// squeeze off) in runs of 20 sweeps: `settle` runs, then `measured` runs each followed by
/// snapshot(packing). Returns the packing at the end.
inline phipack::Packing<phipack::Sphere<double>> sample_hard_spheres(
    double pressure, long n, double start_density, int settle, int measured,
    const std::function<void(const phipack::Packing<phipack::Sphere<double>>&)>& snapshot) {
  using Ball = phipack::Sphere<double>;
  auto packing = phipack::dilute_packing<Ball>(
      {Ball(0.5)}, std::size_t(n), [](std::size_t) { return 0; }, 5, 1.35);
  phipack::NptOptions quick;
  quick.quick_density = start_density;
  quick.sweeps = 0;
  quick.squeeze = false;
  phipack::npt_compress(packing, quick);
  phipack::NptOptions run = fixed_pressure(pressure, 20);
  run.greedy = false;  // a compression by the strain bound is not a move of the ensemble
  for (int k = 0; k < settle + measured; ++k) {
    run.seed = std::uint64_t(k + 1);
    phipack::npt_compress(packing, run);
    if (k >= settle) snapshot(packing);
  }
  return packing;
}

}  // namespace ref
