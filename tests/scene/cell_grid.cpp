// The incremental cell grid: a query finds every object whose centre is in the box, in a fixed
// order, and points outside the grid are kept in its boundary cells.
#include <phipack/scene/cell_grid.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>

using phipack::CellGrid;
using phipack::Vec3;

TEST_CASE("cell_grid: a box query is a superset of the centres inside it, in z-slab order", "[scene][cell_grid]") {
  CellGrid<double> grid(Vec3<double>(-1, -1, -1), 0.5, {4, 4, 4});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);  // some outside the grid's [-1, 1]³
  std::vector<Vec3<double>> centres;
  for (int i = 0; i < 500; ++i) {
    centres.emplace_back(u(rng), u(rng), u(rng));
    grid.insert(i, centres.back());
  }
  for (int q = 0; q < 50; ++q) {
    const Vec3<double> c(u(rng), u(rng), u(rng));
    const Vec3<double> lo = c - Vec3<double>::Constant(0.3), hi = c + Vec3<double>::Constant(0.3);
    std::vector<int> found;
    grid.for_each_in_box(lo, hi, [&](int id) { found.push_back(id); });
    for (int i = 0; i < int(centres.size()); ++i) {
      const auto& p = centres[std::size_t(i)];
      if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())
        CHECK(std::find(found.begin(), found.end(), i) != found.end());
    }
    // Visited slab by slab from the bottom: the cells' z never decrease.
    for (std::size_t k = 1; k < found.size(); ++k)
      CHECK(grid.coordinate(centres[std::size_t(found[k - 1])][2], 2) <=
            grid.coordinate(centres[std::size_t(found[k])][2], 2));
  }
  grid.clear();
  int n = 0;
  grid.for_each_in_box(Vec3<double>::Constant(-10), Vec3<double>::Constant(10), [&](int) { ++n; });
  CHECK(n == 0);
}

TEST_CASE("cell_grid: far-out and non-finite coordinates are clamped, bad shapes refused", "[scene][cell_grid]") {
  CellGrid<double> grid(Vec3<double>::Zero(), 1.0, {3, 2, 1});
  CHECK(grid.coordinate(1e300, 0) == 2);
  CHECK(grid.coordinate(-1e300, 0) == 0);
  CHECK(grid.coordinate(std::numeric_limits<double>::quiet_NaN(), 1) == 0);
  CHECK_THROWS_AS(CellGrid<double>(Vec3<double>::Zero(), 0.0, {1, 1, 1}), phipack::invalid_input);
  CHECK_THROWS_AS(CellGrid<double>(Vec3<double>::Zero(), 1.0, {1, 0, 1}), phipack::invalid_input);
}

TEST_CASE("cell_grid: counts too large are refused before anything is allocated", "[scene][cell_grid]") {
  // A regression: a 1e9 container with cells of 400 asked std::vector for 1.6e19 cells.
  CHECK(CellGrid<double>::checked_counts({3, 0.5, 2}) == std::array<int, 3>{3, 1, 2});
  CHECK_THROWS_WITH(CellGrid<double>::checked_counts({2.5e6, 2.5e6, 2.5e6}), Catch::Contains("too large"));
  CHECK_THROWS_AS(CellGrid<double>::checked_counts({1e300, 1, 1}), phipack::invalid_input);
  CHECK_THROWS_AS(CellGrid<double>::checked_counts({std::numeric_limits<double>::infinity(), 1, 1}),
                  phipack::invalid_input);
  CHECK_THROWS_AS(CellGrid<double>::checked_counts({std::numeric_limits<double>::quiet_NaN(), 1, 1}),
                  phipack::invalid_input);
  CHECK_THROWS_AS(CellGrid<double>(Vec3<double>::Zero(), 1.0, {1 << 20, 1 << 20, 1}), phipack::invalid_input);
}

TEST_CASE("cell_grid: moved and removed objects are found where they are, and only there", "[scene][cell_grid]") {
  CellGrid<double> grid(Vec3<double>(0, 0, 0), 1.0, {4, 4, 4});
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0, 4);
  std::vector<Vec3<double>> at;
  for (int i = 0; i < 200; ++i) {
    at.emplace_back(u(rng), u(rng), u(rng));
    grid.insert(i, at.back());
  }
  for (int step = 0; step < 2000; ++step) {  // random moves, some within a cell, some across
    const int i = int(rng() % at.size());
    Vec3<double> to = at[std::size_t(i)] + Vec3<double>(u(rng) - 2, u(rng) - 2, u(rng) - 2) * 0.3;
    to = to.cwiseMax(Vec3<double>::Zero()).cwiseMin(Vec3<double>::Constant(3.999));
    grid.move(i, at[std::size_t(i)], to);
    at[std::size_t(i)] = to;
  }
  grid.erase(7, at[7]);
  for (int i = 0; i < int(at.size()); ++i) {  // each object once, in its own cell only
    const Vec3<double>& p = at[std::size_t(i)];
    int seen = 0, anywhere = 0;
    grid.for_each_in_box(p, p, [&](int id) { seen += id == i; });
    grid.for_each_in_box(Vec3<double>::Zero(), Vec3<double>::Constant(4), [&](int id) { anywhere += id == i; });
    CHECK(seen == (i == 7 ? 0 : 1));
    CHECK(anywhere == (i == 7 ? 0 : 1));
  }
  CHECK_THROWS_AS(grid.erase(7, at[7]), phipack::invalid_input);
  // A wrong `from` (two cells away along x) is refused, and the object stays where it is.
  const Vec3<double> elsewhere = at[3] + Vec3<double>(at[3].x() < 2 ? 2 : -2, 0, 0);
  CHECK_THROWS_AS(grid.move(3, elsewhere, at[3]), phipack::invalid_input);
  int still = 0;
  grid.for_each_in_box(at[3], at[3], [&](int id) { still += id == 3; });
  CHECK(still == 1);
}
