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
