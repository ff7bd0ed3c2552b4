// The strain bound of the NPT run's cell moves and the pairs' budgets it records: how far any
// lattice change may strain the cell before a pair of images can come within the margin, and,
// per pair that a strain below the bound's cap could bring that close, its distance and a proven
// gap. Until the particles move, the budgets prove most pairs apart at a trial lattice without a
// pair test. A piece of detail::NptCellMoves (npt_cell_moves.hpp); it reads detail::NptRun's
// particles, grid and neighbour list.
#pragma once

#include "phipack/compact/monte_carlo.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace phipack::detail {

/// A bound e on how much a change of lattice to `trial` can move one image relative to another,
/// per unit of their distance, from the lattice H whose H⁻ᵀ is `inverse_transpose`:
/// r′ = (H′ᵀH⁻ᵀ) r, so |r′ − r| ≤ ‖H′ᵀH⁻ᵀ − I‖_F · |r|.
inline double lattice_strain(const Mat3<double>& trial, const Mat3<double>& inverse_transpose) {
  return (trial.transpose() * inverse_transpose - Mat3<double>::Identity()).norm();
}

template <class Run>
class NptStrainBudgets {
  /// A pair (i, j's image by `shift`) as strain_bound found it: the centres' distance and a proven
  /// lower bound on the gap.
  struct Budget {
    std::size_t j;
    ImageShift shift;
    double r, gap;
  };
  /// A recorded pair and its budget's share (gap − kept) / distance (least_over_budgets).
  struct Candidate {
    double share;
    std::uint32_t i, k;
  };

 public:
  explicit NptStrainBudgets(Run& run) : run_(run) {}

  /// The least proven (gap − 1.5·margin) / distance over every pair of images, at most `cap`: a
  /// lattice change of strain e below it keeps every pair apart, since a gap shrinks by at most
  /// as much as the pair's centres move (rigid shapes), e·r. Half a margin is kept in reserve:
  /// moves within the bound are not tested, and a pair they leave exactly at the margin would not
  /// be proven apart again once its centres are rounded anew (the next npt_compress refused such a
  /// packing). Each pair's gap is the largest of
  /// its bounding spheres', its gap along the cached direction and the signed distance's proven
  /// lower bound, and a pair whose spheres or cached direction already prove more than the least
  /// found so far gets no signed distance; so the answer is the same for any order of pairs and
  /// number of threads.
  ///
  /// On the way it records, per pair that a strain below `cap` could bring within the margin, its
  /// distance and the larger of its spheres' gap and its gap along the cached direction (the
  /// budgets all_apart reads until the particles move).
  double strain_bound(double cap) {
    valid_ = false;
    // The neighbour list gives the pairs without a grid where it holds every pair that a tenth
    // of the cap could bring within the 1.5 margins kept, and the cap comes down to what it
    // holds (near jamming the bound and the cell moves' strains are orders of magnitude below
    // either); else the grid's 27 cells around.
    const double listed = run_.list_.strain_listed(1.5);
    const bool by_list = listed >= 0.1 * cap;
    if (by_list) {
      cap = std::min(cap, listed);
      cell_width_ = std::numeric_limits<double>::infinity();
    } else {
      cap = std::min(cap, grid_for_strain_bound(cap));
    }
    if (!(cap > 0)) return 0;
    run_.work_.resize(std::size_t(run_.crew_.size()));
    budgets_.resize(run_.n_);
    cap_ = cap;
    inverse_transpose_ = run_.inverse_transpose_;
    if (by_list) {
      // In ranges of objects: a thread writes the budgets of its own objects.
      run_.crew_.for_each_in_ranges(
          run_.n_, [&](std::size_t i, int worker) { bound_pairs_of(i, cap, run_.work_[std::size_t(worker)], true); });
    } else {
      // Cell by cell, in ranges: a thread reads the particles it moved last.
      run_.crew_.for_each_in_ranges(run_.grid_.size(), [&](std::size_t c, int worker) {
        for (int member : run_.grid_.members(c))
          bound_pairs_of(std::size_t(member), cap, run_.work_[std::size_t(worker)], false);
      });
    }
    valid_ = true;
    return least_over_budgets(cap);
  }

  /// The least (gap − 1.5 margins) / distance over the recorded pairs, at most `cap`: a pair's
  /// gap is the larger of its budget's and the signed distance's proven lower bound. The signed
  /// distance is computed only for a pair whose budget leaves it under the least found so far,
  /// the pairs taken least budget first (a heap), so for as few as can be: near jamming a few
  /// pairs in thousands. The least is the same in any order.
  double least_over_budgets(double cap) {
    const double kept = kept_gap();
    candidates_.clear();
    for (std::size_t i = 0; i < budgets_.size(); ++i)
      for (std::size_t k = 0; k < budgets_[i].size(); ++k) {
        const Budget& b = budgets_[i][k];
        const double share = std::max(0.0, (b.gap - kept) / b.r);
        if (share < cap) candidates_.push_back({share, std::uint32_t(i), std::uint32_t(k)});
      }
    const auto later = [](const Candidate& a, const Candidate& b) { return a.share > b.share; };
    std::make_heap(candidates_.begin(), candidates_.end(), later);
    double best = cap;
    while (!candidates_.empty() && candidates_.front().share < best) {
      std::pop_heap(candidates_.begin(), candidates_.end(), later);
      const Candidate c = candidates_.back();
      candidates_.pop_back();
      best = std::min(best, proven_share(c.i, budgets_[c.i][c.k], kept, best));
    }
    return best;
  }

  /// (gap − kept) / distance of object i and the budget's image, at least 0, the gap the larger
  /// of the budget's and the signed distance's proven lower bound (the least over a union's
  /// parts); or `best` when the pair is proven apart by more than best·distance + kept, which
  /// the yes/no test of the particle moves (from the pair's cached direction) decides for most
  /// pairs at a fraction of the signed distance's cost.
  double proven_share(std::size_t i, const Budget& b, double kept, double best) const {
    const Placement<double> pj = run_.image_of(b.j, b.shift, run_.lattice_, run_.at_);
    const auto& a = run_.packing_.shape(i);
    const auto& other = run_.packing_.shape(b.j);
    const Vec3<double>* cached = run_.axes_[i].find(run_.image_key(b.j, b.shift));
    Vec3<double> axis = cached ? *cached : Vec3<double>::Zero();
    if (parts_apart(a, run_.at_[i], other, pj, best * b.r + kept, axis)) return best;
    double least = std::numeric_limits<double>::infinity();
    for_each_convex(a, run_.at_[i], [&](const auto& ca, const Placement<double>& wa) {
      for_each_convex(other, pj, [&](const auto& cb, const Placement<double>& wb) {
        const double part = std::max(b.gap, double(signed_distance(ca, wa, cb, wb).lower));
        least = std::min(least, std::max(0.0, (part - kept) / b.r));
      });
    });
    return least;
  }

  /// The grid strain_bound reads without the list, and the cap it allows. Only the 27 cells
  /// around are read. A pair of images beyond them is a cell's width W apart at least, and a
  /// strain e brings it to W(1 − e): the cells are made wide enough that no strain below the cap
  /// brings such a pair within reach, and where the periodic cell is too narrow for that, the
  /// cap comes down.
  double grid_for_strain_bound(double cap) {
    std::mt19937_64 none;
    const double reach = budget_reach();
    run_.grid_for(run_.lattice_, none, false, reach / (1 - cap));
    run_.pack_cells();
    const Vec3<double> widths = PeriodicCell(run_.lattice_).widths();
    cell_width_ = std::min({widths[0] / double(run_.grid_.counts()[0]), widths[1] / double(run_.grid_.counts()[1]),
                            widths[2] / double(run_.grid_.counts()[2])});
    return 1 - reach / cell_width_;
  }

  /// strain_bound's pairs of object i with the later ones, from the neighbour list when
  /// `by_list`, else from the grid: their budgets.
  template <class Work>
  void bound_pairs_of(std::size_t i, double cap, Work& work, bool by_list) {
    auto& budgets = budgets_[i];
    budgets.clear();
    // The packed test passes only pairs whose spheres a strain below the cap could bring
    // within the 1.5 margins kept.
    const double kept = kept_gap();
    const auto bound_pair = [&](std::size_t j, const ImageShift& s) {
      if (j < i) return true;
      // The spheres first, on the centre alone (image_of's arithmetic), before j is copied.
      const Vec3<double> centre = run_.at_[j].translation + run_.lattice_.transpose() * Vec3<double>(s[0], s[1], s[2]);
      const double r = (centre - run_.at_[i].translation).norm();
      const double spheres = r - run_.sizes_.radius[i] - run_.sizes_.radius[j];
      if (spheres - kept >= cap * r) return true;  // no strain below the cap can matter (nor the bound, ≤ cap)
      const Placement<double> pj = run_.image_of(j, s, run_.lattice_, run_.at_);
      // The gap along the pair's cached direction is a proven lower bound too, and costs two
      // support scans: the budget's gap, so the budgets, and the pairs all_apart tests, do not
      // depend on the threads.
      budgets.push_back({j, s, r, std::max(spheres, cached_gap(i, j, s, pj))});
      return true;
    };
    if (by_list)
      run_.list_.for_each(i, bound_pair);
    else
      run_.for_each_near(i, run_.at_[i].translation, work.near, bound_pair, 1 / (1 - cap), 1.5);
  }

  /// The budgets no longer hold: the particles are about to move, or every pair is to be tested.
  void forget() { valid_ = false; }

  /// The strain e of `lattice` from the lattice the budgets were recorded at, when they decide
  /// it: the particles have not moved since, e is below the cap, and the grid's cells stay wider
  /// than any reach at e. Nothing otherwise. A pair not recorded then either had spheres apart by
  /// more than the cap's strain, or lay outside the 27 cells around, at least a cell's width
  /// away, or was left out by a neighbour list that holds every pair within the cap's strain.
  [[nodiscard]] std::optional<double> strain_decided(const Mat3<double>& lattice) const {
    if (!valid_) return std::nullopt;
    const double e = lattice_strain(lattice, inverse_transpose_);
    if (!(e < cap_) || !(cell_width_ * (1 - e) > budget_reach())) return std::nullopt;
    return e;
  }

  /// f(j, s) for each pair of object i with j's image by s that its budget does not prove apart
  /// at a strain e that strain_decided gave: a pair whose recorded gap exceeds e times its
  /// distance by 1.5 margins stays apart (a gap shrinks by at most as much as the centres move).
  /// Stops when f is false, and returns whether it never was.
  template <class F>
  bool for_each_unproven(std::size_t i, double e, F&& f) const {
    const double kept = kept_gap();
    for (const Budget& b : budgets_[i])
      if (b.gap - e * b.r <= kept && !f(b.j, b.shift)) return false;
    return true;
  }

 private:
  /// The proven gap of i and j's image along the direction cached for the pair, or −∞ without one.
  [[nodiscard]] double cached_gap(std::size_t i, std::size_t j, const ImageShift& s,
                                  const Placement<double>& pj) const {
    const Vec3<double>* axis = run_.axes_[i].find(run_.image_key(j, s));
    if (!axis) return -std::numeric_limits<double>::infinity();
    return gap_along(run_.packing_.shape(i), run_.at_[i], run_.packing_.shape(j), pj, *axis);
  }

  /// The farthest apart two centres can be with the pair within the 1.5 margins the budgets
  /// keep: a cell of the budgets' grid must stay wider than this under any strain they allow.
  [[nodiscard]] double budget_reach() const { return 2 * run_.sizes_.largest + kept_gap(); }
  /// The gap the bound and the budgets keep: 1.5 margins (strain_bound says why).
  [[nodiscard]] double kept_gap() const { return 1.5 * run_.margin_; }

  Run& run_;
  /// Per particle, its pairs (with the later objects) that a strain below cap_ could bring within
  /// the margin; valid from strain_bound until the particles move.
  std::vector<std::vector<Budget>> budgets_;
  std::vector<Candidate> candidates_;
  bool valid_ = false;
  double cap_ = 0, cell_width_ = 0;
  Mat3<double> inverse_transpose_ = Mat3<double>::Identity();
};

}  // namespace phipack::detail
