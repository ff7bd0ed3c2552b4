// An incremental uniform grid of cells over a box: objects are added one at a time by their
// centre (and may be moved or removed), and a query visits the objects whose centres fall in the
// cells that a box of interest overlaps. It is the broad phase of scenes that grow (a pour adds a particle, then asks
// who is near the next one); `close_pairs` is the one-shot broad phase of a finished scene.
//
// Contract: cells are cubes of side `cell` starting at `origin`, `counts` of them along x, y, z.
// A centre outside the grid's box falls into the nearest boundary cell, so nothing added is ever
// lost by a query; it is only visited more often. Queries visit cells z-slab by z-slab (z outer,
// then y, then x) and, within a cell, objects in the order they were added: callers that need a
// reproducible order of neighbours get one.
#pragma once

#include "phipack/core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace phipack {

template <class S = double>
class CellGrid {
 public:
  CellGrid() = default;

  /// `counts` cells of side `cell` along each axis from `origin`.
  CellGrid(const Vec3<S>& origin, S cell, const std::array<int, 3>& counts) { reset(origin, cell, counts); }

  /// The most cells a grid may have: each is an empty list of 24 bytes before anything is added.
  static constexpr std::size_t max_cells = std::size_t(1) << 26;

  /// Cell counts given as numbers (ceil of extent over cell, say) as ints, at least 1 each.
  /// Throws invalid_input, before anything is allocated, when they are not finite or more than
  /// max_cells in all: the box is too large for the size of its objects.
  static std::array<int, 3> checked_counts(const std::array<double, 3>& wanted) {
    std::array<int, 3> counts{};
    double total = 1;
    for (std::size_t k = 0; k < 3; ++k) {
      if (std::isnan(wanted[k])) throw invalid_input("phipack: a cell grid's cell count is not a number");
      const double n = std::max(1.0, wanted[k]);
      total *= n;
      if (!(total <= double(max_cells)))
        throw invalid_input("phipack: a cell grid of " + std::to_string(wanted[0]) + " x " + std::to_string(wanted[1]) +
                            " x " + std::to_string(wanted[2]) + " cells is more than the " + std::to_string(max_cells) +
                            " allowed: the box is too large for the size of its objects");
      counts[k] = int(n);
    }
    return counts;
  }

  /// Empties the grid and gives it a new shape. Throws invalid_input for a non-finite origin, a
  /// cell that is not positive, or counts below 1 or above max_cells in all.
  void reset(const Vec3<S>& origin, S cell, const std::array<int, 3>& counts) {
    detail::require_finite(origin, "cell grid origin");
    detail::require_positive(cell, "cell grid cell size");
    for (int n : counts)
      if (n < 1) throw invalid_input("phipack: a cell grid needs at least one cell along each axis");
    if (double(counts[0]) * double(counts[1]) * double(counts[2]) > double(max_cells))
      throw invalid_input("phipack: a cell grid of more than " + std::to_string(max_cells) + " cells");
    origin_ = origin;
    cell_ = cell;
    counts_ = counts;
    cells_.assign(std::size_t(counts[0]) * std::size_t(counts[1]) * std::size_t(counts[2]), {});
  }

  /// Removes every object, keeping the grid's shape.
  void clear() {
    for (auto& c : cells_) c.clear();
  }

  /// Adds object `id` with its centre at `centre`.
  void insert(int id, const Vec3<S>& centre) { cells_[flat(coordinate(centre))].push_back(id); }

  /// Moves object `id` from centre `from` (where it was inserted or last moved to) to `to`: a
  /// Monte Carlo move or a settling step. Within one cell nothing changes, so the order of a
  /// query stays as it was; across cells the object goes last in its new cell. Throws
  /// invalid_input if `id` is not in the cell of `from`.
  void move(int id, const Vec3<S>& from, const Vec3<S>& to) {
    const std::size_t a = flat(coordinate(from)), b = flat(coordinate(to));
    if (a == b) {
      if (std::find(cells_[a].begin(), cells_[a].end(), id) == cells_[a].end())
        throw invalid_input("phipack: cell grid move of an object that is not where it was said to be");
      return;
    }
    erase(id, from);
    cells_[b].push_back(id);
  }

  /// Removes object `id`, whose centre is `centre`. Throws invalid_input if it is not there.
  void erase(int id, const Vec3<S>& centre) {
    auto& cell = cells_[flat(coordinate(centre))];
    const auto it = std::find(cell.begin(), cell.end(), id);
    if (it == cell.end())
      throw invalid_input("phipack: cell grid erase of an object that is not where it was said to be");
    cell.erase(it);  // keeps the others in the order they were added
  }

  /// Calls f(id) for every object whose cell overlaps the box lo..hi (a superset of the objects
  /// whose centres lie in the box: callers filter by exact distance).
  template <class F>
  void for_each_in_box(const Vec3<S>& lo, const Vec3<S>& hi, F&& f) const {
    const auto a = coordinate(lo), b = coordinate(hi);
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
          for (int id : cells_[flat({i, j, k})]) f(id);
  }

  [[nodiscard]] S cell() const { return cell_; }
  [[nodiscard]] const std::array<int, 3>& counts() const { return counts_; }
  [[nodiscard]] const Vec3<S>& origin() const { return origin_; }

  /// The cell holding point p along one axis, clamped into the grid (the floor is clamped as a
  /// floating-point number first, so points far outside, even ±1e300, are safe; NaN goes to cell 0).
  [[nodiscard]] int coordinate(S v, int axis) const {
    const S c = std::floor((v - origin_[axis]) / cell_);
    if (!(c > S(0))) return 0;  // below the grid, or NaN
    return int(std::min(c, S(counts_[std::size_t(axis)] - 1)));
  }

 private:
  [[nodiscard]] std::array<int, 3> coordinate(const Vec3<S>& p) const {
    return {coordinate(p[0], 0), coordinate(p[1], 1), coordinate(p[2], 2)};
  }
  [[nodiscard]] std::size_t flat(const std::array<int, 3>& c) const {
    return (std::size_t(c[2]) * std::size_t(counts_[1]) + std::size_t(c[1])) * std::size_t(counts_[0]) +
           std::size_t(c[0]);
  }

  Vec3<S> origin_ = Vec3<S>::Zero();
  S cell_ = S(1);
  std::array<int, 3> counts_{1, 1, 1};
  std::vector<std::vector<int>> cells_ = std::vector<std::vector<int>>(1);
};

}  // namespace phipack
