// The stages of npt_compress that its result hides: the jamming fit of the sweeps' equation of state.
#include <phipack/compact/npt.hpp>

#include <catch2/catch.hpp>

#include <cmath>

TEST_CASE("npt: the jamming fit recovers the free-volume equation of state", "[npt]") {
  std::vector<phipack::NptSweep> sweeps;
  for (double p = 100; p < 1e6; p *= 1.1) {
    const double phi = 0.7 * p / (p + 6);  // βP·v̄ = 6·φ / (0.7 − φ)
    sweeps.push_back({0, p, phi, 0, 0, 0});
  }
  const auto [jammed, slope] = phipack::detail::jamming_fit(sweeps);
  CHECK(jammed == Approx(0.7).epsilon(1e-9));
  CHECK(slope == Approx(6).epsilon(1e-9));
  sweeps.resize(5);
  CHECK(std::isnan(phipack::detail::jamming_fit(sweeps).first));
}
