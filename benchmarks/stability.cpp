// The signed distance at contact, in numbers: for each family of tests/support/stability.hpp,
// pairs at separations of ±1e-12 … 1e-3 of their size against an independent truth, and a table
// of what went wrong: wrong signs (and whether the status owned up to them as `uncertain`),
// proven bounds violated, the share of uncertain results, the largest error, the slowest call.
//
//   phipack-stability [pairs per family, default 1000000] [seed, default 1] [families whose name holds this]
#include "support/stability.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 1000000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const std::string only = argc > 3 ? argv[3] : "";
  std::printf("%ld pairs per family, separations ±1e-12 … 1e-3 of the size, seed %llu\n\n", n,
              static_cast<unsigned long long>(seed));
  std::printf(
      "| family | pairs | wrong signs | of them not `uncertain` | proven bounds violated | `converged` wider than "
      "its tolerance | NaN | uncertain | converged | uncertain only below (/ size) | largest error / size | slowest "
      "call (µs) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int failures = 0;
  for (const auto& family : stability::families()) {
    if (family.name.find(only) == std::string::npos) continue;
    std::mt19937_64 rng(seed);
    stability::Tally t;
    for (long k = 0; k < n; ++k) family.draw_one(rng, t);
    std::printf("| %s | %ld | %ld | %ld | %ld | %ld | %ld | %.3f %% | %.2f %% | %.1e | %.1e | %.0f |\n",
                family.name.c_str(), t.pairs, t.wrong_sign, t.wrong_sign_not_uncertain, t.bounds_violated,
                t.converged_too_wide, t.not_a_number, 100.0 * double(t.uncertain) / double(t.pairs),
                100.0 * double(t.converged) / double(t.pairs), t.widest_uncertain, t.largest_error, t.slowest_us);
    if (!t.first_violation.empty()) std::fprintf(stderr, "%s: %s\n", family.name.c_str(), t.first_violation.c_str());
    std::fflush(stdout);
    failures +=
        t.bounds_violated > 0 || t.wrong_sign_not_uncertain > 0 || t.converged_too_wide > 0 || t.not_a_number > 0;
  }
  return failures == 0 ? 0 : 1;
}
