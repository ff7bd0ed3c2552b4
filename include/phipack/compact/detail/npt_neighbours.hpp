// The periodic cell's neighbour list as the NPT run's particle sweeps use it: when to build it,
// when to leave a sweep to the cell grid, and the moves it covers. A piece of detail::NptRun
// (npt.hpp), whose particles and grid it reads; the list itself is neighbour_list.hpp.
#pragma once

#include "phipack/compact/detail/neighbour_list.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace phipack::detail {

template <class Run>
class NptNeighbours {
 public:
  /// The skin in mean radii: wide enough that a list lasts many sweeps of moves tuned to an
  /// acceptance of 0.3, narrow enough that it stays short (docs/results/trial_moves.md).
  static constexpr double skin_radii = 0.3;
  /// A list that served fewer sweeps than min_life before it no longer held leaves the next
  /// `rest` sweeps to the grid: where some objects roam (the small ones of a polydisperse powder
  /// through the voids), a list lasts a few sweeps and its builds cost more than it saves.
  static constexpr long min_life = 8, rest = 32;

  explicit NptNeighbours(Run& run) : run_(run) {}

  /// Before a sweep: whether its moves may read the list (not in a soft sweep), built anew if
  /// the one there no longer holds; not in a cell too narrow for a grid of cells a reach and a
  /// skin wide, nor while resting.
  void start_sweep(bool soft) { listed_ = !soft && ready(); }

  /// Whether object i's trial at fractional centre f is tested by the list.
  [[nodiscard]] bool covers(std::size_t i, const Vec3<double>& f) const {
    return listed_ && list_.covers(i, f, run_.lattice_);
  }
  /// After a move of i kept where covers() said no: the list is set aside for the sweep.
  void kept_uncovered() {
    if (listed_) list_.lose();
  }
  /// The largest strain below which the list, measured against the present centres and
  /// lattice, holds every image that the strain could bring within `margins` margins of a
  /// neighbour (the pairs of the cell moves' strain bound), whether or not the sweeps read it;
  /// 0 without a list. An image it leaves out, of a pair of reach R (the radii and a margin), is
  /// farther than B(R) (unlisted_beyond), and a strain e keeps it out when
  /// B(R)·(1 − e) ≥ R + (margins − 1)·margin. Both sides are linear in R, so the ends of R's
  /// range (a margin, and the largest reach) decide. for_each then gives the present shifts.
  double strain_listed(double margins) {
    if (!list_.measure(run_.lattice_, run_.f_)) return 0;
    double e = 1;
    for (const double reach : {run_.margin_, run_.side_}) {
      const double beyond = list_.unlisted_beyond(reach);
      if (!(beyond > 0)) return 0;
      e = std::min(e, 1 - (reach + (margins - 1) * run_.margin_) / beyond - 1e-12);
    }
    return std::max(0.0, e);
  }

  /// f(j, s) for every listed image of i (NeighbourList::for_each).
  template <class F>
  bool for_each(std::size_t i, F&& f) const {
    return list_.for_each(i, f);
  }

 private:
  bool ready() {
    if (resting_ > 0) {
      --resting_;
      return false;
    }
    const double skin = skin_radii * run_.sizes_.mean;
    if (!(PeriodicCell(run_.lattice_).widths().minCoeff() >= run_.side_ + skin)) return false;
    if (list_.holds(run_.lattice_, run_.f_)) {
      ++served_;
      return true;
    }
    if (served_ > 0 && served_ < min_life) {
      served_ = 0;
      resting_ = rest - 1;
      return false;
    }
    served_ = 1;
    build(skin);
    return true;
  }

  /// The list from a grid of cells a reach and a skin wide, every image within reach + skin.
  void build(double skin) {
    std::mt19937_64 none;
    run_.grid_for(run_.lattice_, none, false, run_.side_ + skin);
    run_.pack_cells();
    std::vector<std::uint32_t> near;
    const double margins = 1 + skin / run_.margin_;  // for_each_near's reach: radii + margin + skin
    list_.build(
        run_.lattice_, run_.f_, skin, run_.side_,
        [&](std::size_t i, auto&& add) {
          run_.for_each_near(
              i, run_.at_[i].translation, near,
              [&](std::size_t j, const ImageShift& s) {
                add(j, s);
                return true;
              },
              1, margins);
        },
        [&](std::size_t i, std::size_t j) { return run_.sizes_.radius[i] + run_.sizes_.radius[j] + run_.margin_; });
  }

  Run& run_;
  NeighbourList list_;
  bool listed_ = false;  ///< whether this sweep's moves may read the list
  long served_ = 0;      ///< sweeps served by the list since its build
  long resting_ = 0;     ///< sweeps left to the grid (min_life)
};

}  // namespace phipack::detail
