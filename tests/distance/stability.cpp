// A reduced draw of the stability executable (benchmarks/stability.cpp): pairs at contact in every
// family, where a proven bound may never be violated and a wrong sign must be reported uncertain.
#include "support/stability.hpp"

#include <catch2/catch.hpp>

TEST_CASE("stability: pairs at contact keep their proven bounds in every family", "[distance][stability]") {
  for (const auto& family : stability::families()) {
    std::mt19937_64 rng(5);
    stability::Tally t;
    const long n =
        family.name.find("hulls") != std::string::npos || family.name.find("needles") != std::string::npos ? 300 : 3000;
    for (long k = 0; k < n; ++k) family.draw_one(rng, t);
    INFO(family.name << ": " << t.pairs << " pairs, " << t.wrong_sign << " wrong signs (" << t.wrong_sign_not_uncertain
                     << " not uncertain), " << t.bounds_violated << " bounds violated, " << t.uncertain
                     << " uncertain, largest error " << t.largest_error);
    CHECK(t.bounds_violated == 0);
    CHECK(t.wrong_sign_not_uncertain == 0);
  }
}
