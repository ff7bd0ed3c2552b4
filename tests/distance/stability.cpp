// A reduced draw of the stability executable (benchmarks/stability.cpp): pairs at contact in every
// family, where a proven bound may never be violated, a wrong sign must be reported uncertain,
// `converged` must hold its tolerance and nothing may be NaN.
#include "support/stability.hpp"

#include <catch2/catch.hpp>

TEST_CASE("stability: pairs at contact keep their proven bounds in every family", "[distance][stability]") {
  for (const auto& family : stability::families()) {
    std::mt19937_64 rng(5);
    stability::Tally t;
    const bool brute_force = family.name.find("hulls") != std::string::npos ||
                             family.name.find("needles,") != std::string::npos ||
                             family.name.find("boxes") != std::string::npos;
    const long n = brute_force ? 300 : 3000;
    for (long k = 0; k < n; ++k) family.draw_one(rng, t);
    INFO(family.name << ": " << t.pairs << " pairs, " << t.wrong_sign << " wrong signs (" << t.wrong_sign_not_uncertain
                     << " not uncertain), " << t.bounds_violated << " bounds violated, " << t.uncertain
                     << " uncertain, largest error " << t.largest_error << "; " << t.first_violation);
    CHECK(t.bounds_violated == 0);
    CHECK(t.wrong_sign_not_uncertain == 0);
    CHECK(t.converged_too_wide == 0);  // `converged` means upper − lower within the tolerance reported
    CHECK(t.not_a_number == 0);
  }
}
