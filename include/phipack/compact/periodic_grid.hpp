// The checkerboard cell grid of a periodic cell, on which the NPT run finds each object's
// neighbour images and moves the cells of one colour side by side.
//
// The grid divides the fractional cube into n_a slabs along each lattice vector, each at least a
// given side wide (2·(largest radius) + margin, or more), so every image within reach of an object
// lies in its own cell or the 26 around it, counted with wrap-around (with n_a ≤ 2 one cell is
// visited as several, with different image shifts, which is what it is). n_a is even or 1, so no
// two cells of one colour of the 8 are side by side, across the wrap as well. The grid may be
// shifted by a random fraction of a cell, so that no cell boundary stays where it was.
#pragma once

#include "phipack/compact/detail/checkerboard_sweep.hpp"
#include "phipack/core/placement.hpp"
#include "phipack/core/random.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace phipack::detail {

class PeriodicGrid {
 public:
  /// The grid of `lattice` with cells at least `side` wide, shifted by a random fraction of a
  /// cell drawn from `rng` (none without `shifted`), every object of fractional centre f[i] in
  /// its cell; wrap(i) is the whole-cell shift that puts f + shift in [0, 1). The packed centres
  /// are not touched: pack() them for the lattice they are read in.
  void lay(const Mat3<double>& lattice, const std::vector<Vec3<double>>& f, double side, std::mt19937_64& rng,
           bool shifted) {
    const Vec3<double> w = PeriodicCell(lattice).widths();
    lattice_ = lattice;
    for (int a = 0; a < 3; ++a) {
      long n = std::max(1L, long(std::floor(w[a] / side)));
      // Even (or 1): the checkerboard's two colours along the axis alternate across the wrap too.
      // Odd counts with a third colour for the last slab were measured (docs/results/jamming.md).
      if (n > 1 && n % 2 == 1) --n;
      counts_[std::size_t(a)] = n;
      slab_[a] = w[a] / double(n);
      shift_[a] = shifted ? unit_uniform(rng) / double(n) : 0.0;
    }
    cells_.resize(std::size_t(counts_[0] * counts_[1] * counts_[2]));
    for (auto& c : cells_) c.clear();
    const std::size_t n = f.size();
    home_.resize(n);
    wrap_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        double g = f[i][a] + shift_[a];
        wrap_[i][std::size_t(a)] = -int(std::floor(g));
        g += wrap_[i][std::size_t(a)];
        home_[i][std::size_t(a)] =
            std::clamp(long(std::floor(g * double(counts_[std::size_t(a)]))), 0L, counts_[std::size_t(a)] - 1);
      }
      cells_[cell_index(home_[i])].push_back(int(i));
    }
  }

  /// Each cell's members' centres shifted by their whole-cell wraps, and their radii, side by
  /// side in the members' order: the sphere test of the neighbour loop reads them in one stream
  /// instead of gathering every neighbour's placement.
  void pack(const std::vector<Placement<double>>& at, const Mat3<double>& lattice, const std::vector<double>& radius,
            double largest) {
    packed_.resize(cells_.size());
    slot_.resize(at.size());
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      packed_[c].clear();
      for (int j : cells_[c]) {
        const auto jj = std::size_t(j);
        slot_[jj] = packed_[c].size();
        packed_[c].push_back(packed_centre(jj, at[jj].translation, lattice, radius[jj]));
      }
    }
    // Far beyond the round-off of either way of computing an image's centre: the packed test only
    // skips a neighbour that the exact sphere test would skip too.
    slack_ = 1e-9 * (lattice.rowwise().norm().sum() + largest);
  }

  [[nodiscard]] const std::array<long, 3>& counts() const { return counts_; }
  [[nodiscard]] std::size_t size() const { return cells_.size(); }
  [[nodiscard]] std::size_t cell_index(const GridCell& c) const {
    return std::size_t((c[2] * counts_[1] + c[1]) * counts_[0] + c[0]);
  }
  [[nodiscard]] const std::vector<int>& members(std::size_t c) const { return cells_[c]; }
  [[nodiscard]] const std::vector<Eigen::Vector4d>& packed(std::size_t c) const { return packed_[c]; }
  [[nodiscard]] const GridCell& home(std::size_t i) const { return home_[i]; }
  /// How far the packed test reaches beyond the spheres (round-off head-room).
  [[nodiscard]] double slack() const { return slack_; }
  /// The cells of one colour (0–7: the parities of x, y, z) that hold an object.
  void colour_cells(int colour, std::vector<GridCell>& out) const { cells_of_colour(counts_, cells_, colour, out); }

  /// A centre of object i seen from i's wrap, as the packed centres are shifted.
  [[nodiscard]] Vec3<double> wrapped(std::size_t i, const Vec3<double>& centre, const Mat3<double>& lattice) const {
    return centre + lattice.transpose() * Vec3<double>(wrap_[i][0], wrap_[i][1], wrap_[i][2]);
  }

  /// g(c, period) for each of the 27 cells around i's, c wrapped into the grid and `period` the
  /// whole cells of the wrap (so j in c is seen by i through the image shift wrap_j − wrap_i +
  /// period). Stops when g is false; returns whether it never was.
  template <class G>
  bool for_each_cell_around(std::size_t i, G&& g) const {
    constexpr std::array<bool, 3> all{true, true, true};
    return visit_cells(i, {all, all, all}, g);
  }

  /// g(c, period) as for_each_cell_around, for the cells around i's that can hold a point within
  /// `reach` of i's centre at fractional coordinates f in `lattice`: a neighbour slab along an
  /// axis is skipped when the centre is farther than `reach` from the face between them, which no
  /// point beyond the face is nearer than. The cells are visited in the same order, and a cell
  /// wider than a pair's reach (the checkerboard's cells are, by up to half of one, as their
  /// counts are even) spares most of the 26. All 27 when the grid was laid for another lattice.
  template <class G>
  bool for_each_cell_within(std::size_t i, const Mat3<double>& lattice, const Vec3<double>& f, double reach,
                            G&& g) const {
    if (lattice != lattice_) return for_each_cell_around(i, g);
    std::array<std::array<bool, 3>, 3> visit{};  // per axis, the slabs −1, 0, +1
    for (std::size_t a = 0; a < 3; ++a) {
      const double u = (f[long(a)] + shift_[long(a)] + wrap_[i][a]) * double(counts_[a]) - double(home_[i][a]);
      visit[a] = {u * slab_[long(a)] < reach, true, (1 - u) * slab_[long(a)] < reach};
    }
    return visit_cells(i, visit, g);
  }

  /// The image shift of j seen from i through a cell of the given period.
  [[nodiscard]] ImageShift shift_between(std::size_t i, std::size_t j, const std::array<int, 3>& period) const {
    return {wrap_[j][0] - wrap_[i][0] + period[0], wrap_[j][1] - wrap_[i][1] + period[1],
            wrap_[j][2] - wrap_[i][2] + period[2]};
  }

  /// f(j, s) for every neighbour image: object j shifted by s lattice vectors (relative to the
  /// fractional coordinates kept) lies in one of the 27 cells around i's. Stops when f is false;
  /// returns whether it never was.
  template <class F>
  bool for_each_neighbour(std::size_t i, F&& f) const {
    return for_each_cell_around(i, [&](std::size_t c, const std::array<int, 3>& period) {
      for (int j : cells_[c]) {
        const auto jj = std::size_t(j);
        if (jj == i) continue;  // itself, or its own image: the cell is wide enough
        if (!f(jj, shift_between(i, jj, period))) return false;
      }
      return true;
    });
  }

  /// Whether j's cell is one of the 27 around i's (cyclically): only those are still while i
  /// moves, since another thread may be moving the objects two cells away.
  [[nodiscard]] bool around(std::size_t i, std::size_t j) const {
    for (std::size_t a = 0; a < 3; ++a) {
      const long d = std::abs(home_[i][a] - home_[j][a]);
      if (std::min(d, counts_[a] - d) > 1) return false;
    }
    return true;
  }

  /// Whether the fractional centre f of object i stays in its cell.
  [[nodiscard]] bool stays_home(std::size_t i, const Vec3<double>& f) const {
    for (int a = 0; a < 3; ++a) {
      const double g = (f[a] + shift_[a] + wrap_[i][std::size_t(a)]) * double(counts_[std::size_t(a)]);
      const auto along = double(home_[i][std::size_t(a)]);
      if (g < along || g >= along + 1) return false;
    }
    return true;
  }

  /// Object i's packed centre after a move within its cell.
  void update(std::size_t i, const Vec3<double>& centre, const Mat3<double>& lattice, double radius) {
    packed_[cell_index(home_[i])][slot_[i]] = packed_centre(i, centre, lattice, radius);
  }

  /// Object i, of fractional centre f, back in the cell f now lies in (an event chain moves it
  /// across cells).
  void rehome(std::size_t i, const Vec3<double>& f, const Vec3<double>& centre, const Mat3<double>& lattice,
              double radius) {
    GridCell h{};
    std::array<int, 3> w{};
    for (std::size_t a = 0; a < 3; ++a) {
      double g = f[long(a)] + shift_[long(a)];
      w[a] = -int(std::floor(g));
      g += w[a];
      h[a] = std::clamp(long(std::floor(g * double(counts_[a]))), 0L, counts_[a] - 1);
    }
    if (h == home_[i] && w == wrap_[i]) {
      update(i, centre, lattice, radius);
      return;
    }
    const std::size_t from = cell_index(home_[i]), s = slot_[i];
    const auto last = std::size_t(cells_[from].back());
    cells_[from][s] = int(last);
    packed_[from][s] = packed_[from].back();
    slot_[last] = s;
    cells_[from].pop_back();
    packed_[from].pop_back();
    home_[i] = h;
    wrap_[i] = w;
    const std::size_t to = cell_index(h);
    slot_[i] = cells_[to].size();
    cells_[to].push_back(int(i));
    packed_[to].push_back(packed_centre(i, centre, lattice, radius));
  }

 private:
  /// g(c, period) for the cells around i's whose offsets −1, 0, +1 along each axis `visit` marks,
  /// z, then y, then x.
  template <class G>
  bool visit_cells(std::size_t i, const std::array<std::array<bool, 3>, 3>& visit, G& g) const {
    const GridCell& h = home_[i];
    for (long dz = -1; dz <= 1; ++dz) {
      if (!visit[2][std::size_t(dz + 1)]) continue;
      for (long dy = -1; dy <= 1; ++dy) {
        if (!visit[1][std::size_t(dy + 1)]) continue;
        for (long dx = -1; dx <= 1; ++dx) {
          if (!visit[0][std::size_t(dx + 1)]) continue;
          GridCell c{h[0] + dx, h[1] + dy, h[2] + dz};
          std::array<int, 3> period{};
          for (std::size_t a = 0; a < 3; ++a) {
            period[a] = c[a] < 0 ? -1 : (c[a] >= counts_[a] ? 1 : 0);
            c[a] -= period[a] * counts_[a];
          }
          if (!g(cell_index(c), period)) return false;
        }
      }
    }
    return true;
  }

  [[nodiscard]] Eigen::Vector4d packed_centre(std::size_t j, const Vec3<double>& centre, const Mat3<double>& lattice,
                                              double radius) const {
    const Vec3<double> u = wrapped(j, centre, lattice);
    return {u[0], u[1], u[2], radius};
  }

  std::array<long, 3> counts_{1, 1, 1};
  Mat3<double> lattice_ = Mat3<double>::Zero();  ///< the one the grid was laid for
  Vec3<double> slab_ = Vec3<double>::Zero();     ///< the cells' widths, face to face
  Vec3<double> shift_ = Vec3<double>::Zero();
  std::vector<std::vector<int>> cells_;
  std::vector<std::vector<Eigen::Vector4d>> packed_;  ///< per cell, beside cells_ (pack)
  std::vector<std::size_t> slot_;                     ///< per object, its place in its cell's lists
  double slack_ = 0;
  std::vector<GridCell> home_;
  std::vector<std::array<int, 3>> wrap_;
};

}  // namespace phipack::detail
