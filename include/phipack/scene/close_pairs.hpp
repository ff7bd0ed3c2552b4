// Which pairs of bounding spheres come within a given reach of each other: the broad phase that
// decides which phi-functions a scene evaluates at all.
//
// A uniform grid of cells of side at least 2·(largest radius) + reach: two spheres within reach
// have centres at most one cell apart along each axis, so each object is compared with the
// objects of its own and the 26 surrounding cells. The work is
// O(N + K) for N objects and K close pairs when the radii are alike (a powder, a build platform);
// with very unequal radii the small objects see more candidates, never a wrong answer.
#pragma once

#include "phipack/core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace phipack {

/// Every pair (i, j), i < j, of spheres (centres[i], radii[i]) whose gap
/// |c_i − c_j| − r_i − r_j is at most `reach`, sorted by i then j (the order of a double loop).
/// An infinite reach gives every pair.
inline std::vector<std::pair<int, int>> close_pairs(const std::vector<Vec3<double>>& centres,
                                                    const std::vector<double>& radii, double reach) {
  if (centres.size() != radii.size()) throw invalid_input("phipack: close_pairs needs one radius per centre");
  if (std::isnan(reach)) throw invalid_input("phipack: the reach of close_pairs is NaN");
  const std::size_t n = centres.size();
  double largest = 0;
  Vec3<double> low = Vec3<double>::Constant(std::numeric_limits<double>::max()), high = -low;
  for (std::size_t i = 0; i < n; ++i) {
    detail::require_finite(centres[i], "centre in close_pairs");
    if (!(radii[i] >= 0) || !std::isfinite(radii[i])) throw invalid_input("phipack: close_pairs needs radii ≥ 0");
    largest = std::max(largest, radii[i]);
    low = low.cwiseMin(centres[i]);
    high = high.cwiseMax(centres[i]);
  }
  std::vector<std::pair<int, int>> out;
  const auto test = [&](std::size_t i, std::size_t j) {
    // A square-root-free rejection first (most candidates are far); the decision itself is the
    // gap test as written above, so the answer is exactly that of the double loop.
    const double within = radii[i] + radii[j] + reach;
    const double d2 = (centres[i] - centres[j]).squaredNorm();
    if (within >= 0 && d2 > within * within * (1 + 1e-12)) return;
    if (std::sqrt(d2) - radii[i] - radii[j] <= reach) {
      out.emplace_back(static_cast<int>(std::min(i, j)), static_cast<int>(std::max(i, j)));
    }
  };
  if (n < 2 || reach < -2 * largest) return out;
  const Vec3<double> extent = high - low;
  // Any cell at least 2·largest + reach is correct; cells are made coarser until there are at
  // most about 4 per object, so that the grid is a dense array (counting sort, no hashing).
  double cell = 2 * largest + reach;
  const double budget = 4.0 * double(n) + 64;
  const auto cells_along = [&](int axis) { return std::floor(extent[axis] / cell) + 1; };
  const auto cell_count = [&] { return cells_along(0) * cells_along(1) * cells_along(2); };
  if (!(cell > 0)) cell = std::max(extent.maxCoeff(), 1.0) / std::cbrt(budget);
  while (std::isfinite(cell) && !(cell_count() <= budget)) cell *= std::max(1.1, std::cbrt(cell_count() / budget));
  if (!std::isfinite(cell) || cell_count() < 27) {  // a block of 3 × 3 × 3 or less: compare all
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) test(i, j);
    return out;
  }
  const std::array<std::size_t, 3> dims{static_cast<std::size_t>(cells_along(0)),
                                        static_cast<std::size_t>(cells_along(1)),
                                        static_cast<std::size_t>(cells_along(2))};
  const auto coordinate = [&](std::size_t i, int axis) {
    const auto c = static_cast<std::size_t>(std::floor((centres[i][axis] - low[axis]) / cell));
    return std::min(c, dims[static_cast<std::size_t>(axis)] - 1);
  };
  const auto flat = [&](std::size_t x, std::size_t y, std::size_t z) { return (x * dims[1] + y) * dims[2] + z; };
  // Compressed rows: the objects of cell c are members[first[c] … first[c + 1]), in index order.
  std::vector<std::size_t> home(n), first(dims[0] * dims[1] * dims[2] + 1, 0), members(n);
  for (std::size_t i = 0; i < n; ++i) {
    home[i] = flat(coordinate(i, 0), coordinate(i, 1), coordinate(i, 2));
    ++first[home[i] + 1];
  }
  for (std::size_t c = 1; c < first.size(); ++c) first[c] += first[c - 1];
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[home[i]]++] = i;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t begin = out.size();
    const std::size_t x = coordinate(i, 0), y = coordinate(i, 1), z = coordinate(i, 2);
    for (std::size_t cx = x > 0 ? x - 1 : 0; cx <= std::min(x + 1, dims[0] - 1); ++cx)
      for (std::size_t cy = y > 0 ? y - 1 : 0; cy <= std::min(y + 1, dims[1] - 1); ++cy)
        for (std::size_t cz = z > 0 ? z - 1 : 0; cz <= std::min(z + 1, dims[2] - 1); ++cz) {
          const std::size_t c = flat(cx, cy, cz);
          for (std::size_t k = first[c]; k < first[c + 1]; ++k) {
            if (members[k] > i) test(i, members[k]);
          }
        }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end());
  }
  return out;
}

}  // namespace phipack
