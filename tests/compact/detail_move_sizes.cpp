// The move-size tuner and the move counters every Monte Carlo loop of compact/ shares.
#include <phipack/compact/move_sizes.hpp>

#include <catch2/catch.hpp>

using phipack::detail::MoveCounters;
using phipack::detail::MoveSizes;

TEST_CASE("move sizes: scaled by acceptance over the target within [0.5, 1.5], capped, each after its trials",
          "[compact][tuner]") {
  MoveSizes sizes(2, {0.1, 0.2}, {0.25, 1.0}, 0.3, 10);
  // Type 0 translations: 6 of 10 kept, twice the target: ×1.5 (not ×2).
  sizes.count(0, 0, 10, 6);
  // Type 0 turns: 3 of 9 tried: not yet tuned.
  sizes.count(0, 1, 9, 3);
  // Type 1 translations: none of 10 kept: ×0.5; type 1 turns: 3 of 10, the target: unchanged.
  sizes.count(1, 0, 10, 0);
  sizes.count(1, 1, 10, 3);
  sizes.tune();
  CHECK(sizes.size(0, 0) == Approx(0.15));
  CHECK(sizes.size(0, 1) == 0.2);
  CHECK(sizes.size(1, 0) == Approx(0.05));
  CHECK(sizes.size(1, 1) == Approx(0.2));
  CHECK(sizes.mean(0) == Approx(0.1));
  // The turns' tenth trial tunes them with the nine before: 4 of 10 kept, ×4/3.
  sizes.count(0, 1, 1, 1);
  sizes.tune();
  CHECK(sizes.size(0, 1) == Approx(0.2 * 4 / 3.0));
  // Growth stops at the cap.
  for (int k = 0; k < 5; ++k) {
    sizes.count(0, 0, 10, 10);
    sizes.tune();
  }
  CHECK(sizes.size(0, 0) == 0.25);
}

TEST_CASE("move counters: per type and kind, their total, fed to the tuner", "[compact][tuner]") {
  MoveCounters c(2, 2);
  c.trial(0, 0);
  c.trial(1, 1);
  c.trial(1, 1);
  c.keep(1, 1);
  CHECK(c.total().tried == 3);
  CHECK(c.total().kept == 1);
  CHECK(c.total().acceptance() == Approx(1 / 3.0));
  MoveSizes sizes(2, {1.0, 1.0}, {10.0, 10.0}, 0.5, 2);
  sizes.count(c);
  sizes.tune();
  CHECK(sizes.size(0, 0) == 1.0);          // tried once: not yet
  CHECK(sizes.size(1, 1) == Approx(1.0));  // 1 of 2 kept, the target
  c.reset(1, 3);
  CHECK(c.tried.size() == 3);
  CHECK(c.total().tried == 0);
}
