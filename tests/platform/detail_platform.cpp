// The platform planner's internal stages (phipack::platform::detail): the leftover stacks and
// the cutting stock's rounding, tested on their own.
#include <phipack/platform.hpp>

#include <catch2/catch.hpp>

#include <vector>

namespace platform = phipack::platform;

TEST_CASE("platform: the leftover stacks' and the cutting stock's stages", "[platform]") {
  const auto scene = platform::scheithauer2023_scene();
  const platform::Combiners c(scene);
  const auto& comb = c.directions[0];
  const auto counts = comb.counts_for(comb.width());
  // Each geometry's leftover as the shallowest section that holds it, deepest first.
  const auto items = platform::detail::leftover_sections(comb, counts, 3, {20, 0, 5});
  REQUIRE(items.size() == 2);
  CHECK(items[0].depth >= items[1].depth);
  for (const auto& it : items) {
    const int g = comb.kinds()[std::size_t(it.kind)].o.geometry;
    CHECK(counts[std::size_t(it.kind)][std::size_t(it.rows)] >= (g == 0 ? 20 : 5));
  }
  // A stack fits the platform's depth, or has no positions.
  CHECK(platform::detail::stack_positions(comb, items).size() == 2);
  std::vector<platform::detail::StackItem> deep(40, items[0]);
  CHECK(platform::detail::stack_positions(comb, deep).empty());
  // The LP rounded down and repaired covers the demand.
  std::vector<platform::Board> singles;
  for (int g = 0; g < 3; ++g) singles.push_back(platform::single_type(c, scene, g));
  platform::CuttingStock out;
  out.columns = singles;
  out.x = {1.5, 0.2, 2.9};
  const auto plan = platform::detail::rounded_plan(out, {1000, 300, 700});
  CHECK(platform::detail::covers(plan, {1000, 300, 700}));
  int copies = 0;
  for (const auto& j : plan.jobs) copies += j.copies;
  CHECK(copies == plan.platforms);
}
