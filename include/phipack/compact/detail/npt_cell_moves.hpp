// The periodic cell's moves in the NPT run, and the proofs they rest on: volume, length and shear
// moves of the lattice kept by the NPT acceptance; the greedy isotropic compression; the strain
// bound (how far any lattice change may strain the cell before a pair of images can come within
// the margin) and the pairs' budgets that decide most cell moves without a pair test; and the
// test of every pair of images at a trial lattice. A piece of detail::NptRun (npt.hpp), whose
// particles and grid it reads.
#pragma once

#include "phipack/compact/monte_carlo.hpp"
#include "phipack/compact/move_sizes.hpp"
#include "phipack/compact/npt_options.hpp"
#include "phipack/core/random.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace phipack::detail {

/// The cell moves of one NPT run (`Run` is detail::NptRun<Shape>).
template <class Run>
class NptCellMoves {
 public:
  // Cell moves are ten a sweep against one per particle: tuned after every 10 of a kind, from 1 %.
  NptCellMoves(Run& run, std::size_t objects, const NptOptions& options)
      : run_(run), cell_sizes_(1, {0.01, 0.01, 0.01}, {0.1, 0.1, 0.1}, options.cell_acceptance, 10) {
    trial_at_.resize(objects);
  }

  /// The cell moves after a sweep's particle moves, at reduced pressure `pressure`: the strain
  /// bound and the budgets measured, the greedy compression, then the random cell moves, drawn
  /// from the sweep's own stream; their sizes tuned.
  void sweep(long index, double pressure) {
    const NptOptions& o = run_.options_;
    strain_bound_ = o.cell_moves > 0 ? strain_bound(0.05) : 0.0;
    if (o.greedy) greedy_compression(pressure);
    std::mt19937_64 rng(o.seed ^ (0x94d049bb133111ebULL * std::uint64_t(index + 1)));
    for (int m = 0; m < o.cell_moves; ++m) cell_move(pressure, rng);
    budgets_valid_ = false;  // the particles move next
    cell_sizes_.tune();
  }

  /// The largest isotropic compression, by bisection on the scale, at which every pair of
  /// images is still proven apart.
  void squeeze() {
    run_.wrap_all();
    double lo = 1, hi = 0.9;  // lo: known to hold; hi: to try
    for (int step = 0; step < 40 && lo - hi > 1e-9; ++step) {
      const Mat3<double> trial = hi * run_.lattice_;
      if (run_.wide_enough(trial) && all_apart(trial))
        lo = hi, hi = std::max(0.5, hi - 2 * (1 - hi));  // it held: try further
      else
        hi = 0.5 * (lo + hi);
      if (lo == hi) break;
    }
    if (lo < 1) run_.set_lattice(lo * run_.lattice_);
  }

  /// The budgets no longer hold: the particles are about to move, or every pair is to be tested.
  void forget_budgets() { budgets_valid_ = false; }
  /// The pair all_apart found not apart last.
  [[nodiscard]] std::pair<int, int> blocking() const { return blocking_; }
  [[nodiscard]] const MoveTally& counts() const { return cell_moves_; }

  /// Whether every pair of images is proven apart with the centres scaled into `lattice`
  /// (fractional coordinates kept). The pair that failed last time is tried first.
  bool all_apart(const Mat3<double>& lattice) {
    for (std::size_t i = 0; i < run_.n_; ++i) {
      trial_at_[i] = run_.at_[i];
      trial_at_[i].translation = lattice.transpose() * run_.f_[i];
    }
    if (const auto budgeted = apart_within_budgets(lattice)) return *budgeted;
    std::mt19937_64 none;
    run_.grid_for(lattice, none, false);
    const auto test = [&](std::size_t i) {
      return run_.grid_.for_each_neighbour(i, [&](std::size_t j, const ImageShift& s) {
        if (j < i) return true;  // each pair once
        if (!run_.spheres_meet(i, trial_at_[i].translation, j, s, lattice, trial_at_)) return true;
        if (run_.apart(i, trial_at_[i], j, s, run_.image_of(j, s, lattice, trial_at_), run_.pair_tests_)) return true;
        blocking_ = {int(i), int(j)};
        return false;
      });
    };
    return every_object_passes(test);
  }

 private:
  /// A cell move drawn from the stream, kept by the NPT acceptance and when all pairs are apart.
  void cell_move(double pressure, std::mt19937_64& rng) {
    const int kinds = run_.options_.shear ? 3 : 2;
    const auto kind = std::size_t(std::min(kinds - 1, int(unit_uniform(rng) * kinds)));
    const Mat3<double> trial = trial_lattice(kind, rng);
    const double v = std::abs(run_.lattice_.determinant()), v_new = std::abs(trial.determinant());
    const double mean_volume = run_.sizes_.volume / double(run_.n_);
    const double log_p = -(pressure / mean_volume) * (v_new - v) + double(run_.n_ + 1) * std::log(v_new / v);
    const double draw = unit_uniform(rng);
    ++cell_moves_.tried;
    long kept = 0;
    if ((log_p >= 0 || draw < std::exp(log_p)) && (kind != 2 || reduced(trial)) && run_.wide_enough(trial)) {
      // Within the sweep's strain bound the move is proven without a pair test; beyond it, every
      // pair is tested (and the bound is spent).
      const double e = strain_of(trial);
      if (e < strain_bound_) {
        strain_bound_ = (strain_bound_ - e) / (1 + e);
        kept = 1;
      } else if (all_apart(trial)) {
        strain_bound_ = 0;
        kept = 1;
      }
    }
    if (kept) {
      run_.set_lattice(trial);
      ++cell_moves_.kept;
    }
    cell_sizes_.count(0, kind, 1, kept);
  }

  /// The isotropic compression by most of the strain bound, kept by the pressure's Metropolis
  /// factor (a draw-free test: kept when the factor is at least 1).
  void greedy_compression(double pressure) {
    const double e = run_.options_.greedy_share * strain_bound_;
    if (!(e > 0)) return;
    const Mat3<double> trial = (1 - e) * run_.lattice_;
    const double v = std::abs(run_.lattice_.determinant()), v_new = std::abs(trial.determinant());
    const double log_p =
        -(pressure / (run_.sizes_.volume / double(run_.n_))) * (v_new - v) + double(run_.n_) * std::log(v_new / v);
    if (log_p < 0 || !run_.wide_enough(trial)) return;
    strain_bound_ = (strain_bound_ - e) / (1 + e);
    run_.set_lattice(trial);
  }

  /// The proven gap of i and j's image along the direction cached for the pair, or −∞ without one.
  [[nodiscard]] double cached_gap(std::size_t i, std::size_t j, const ImageShift& s,
                                  const Placement<double>& pj) const {
    const Vec3<double>* axis = run_.axes_[i].find(run_.image_key(j, s));
    if (!axis) return -std::numeric_limits<double>::infinity();
    return gap_along(run_.packing_.shape(i), run_.at_[i], run_.packing_.shape(j), pj, *axis);
  }

  /// A bound e on how much a change of lattice can move one image relative to another, per unit
  /// of their distance: r′ = (H′ᵀH⁻ᵀ) r, so |r′ − r| ≤ ‖H′ᵀH⁻ᵀ − I‖_F · |r|.
  [[nodiscard]] double strain_of(const Mat3<double>& trial) const {
    return (trial.transpose() * run_.inverse_transpose_ - Mat3<double>::Identity()).norm();
  }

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
    std::mt19937_64 none;
    // Only the 27 cells around are read. A pair of images beyond them is a cell's width W apart
    // at least, and a strain e brings it to W(1 − e): the cells are made wide enough that no
    // strain below the cap brings such a pair within reach, and where the periodic cell is too
    // narrow for that, the cap comes down.
    const double reach = budget_reach();
    run_.grid_for(run_.lattice_, none, false, reach / (1 - cap));
    run_.pack_cells();
    const Vec3<double> widths = PeriodicCell(run_.lattice_).widths();
    budget_cell_width_ =
        std::min({widths[0] / double(run_.grid_.counts()[0]), widths[1] / double(run_.grid_.counts()[1]),
                  widths[2] / double(run_.grid_.counts()[2])});
    cap = std::min(cap, 1 - reach / budget_cell_width_);
    budgets_valid_ = false;
    if (!(cap > 0)) return 0;
    run_.work_.resize(std::size_t(run_.crew_.size()));
    budgets_.resize(run_.n_);
    budget_cap_ = cap;
    budget_inverse_transpose_ = run_.inverse_transpose_;
    for (auto& w : run_.work_) w.bound = cap;
    // Cell by cell, in ranges: a thread reads the particles it moved last.
    run_.crew_.for_each_in_ranges(run_.grid_.size(), [&](std::size_t c, int worker) {
      for (int member : run_.grid_.members(c))
        bound_pairs_of(std::size_t(member), cap, run_.work_[std::size_t(worker)]);
    });
    budgets_valid_ = true;
    double bound = cap;
    for (const auto& w : run_.work_) bound = std::min(bound, w.bound);
    return bound;
  }

  /// strain_bound's pairs of object i with the later ones: their budgets, and the least bound
  /// into work.bound.
  template <class Work>
  void bound_pairs_of(std::size_t i, double cap, Work& work) {
    double& best = work.bound;
    auto& budgets = budgets_[i];
    budgets.clear();
    // The packed test passes only pairs whose spheres a strain below the cap could bring
    // within the 1.5 margins kept.
    const double kept = 1.5 * run_.margin_;
    run_.for_each_near(
        i, run_.at_[i].translation, work.near,
        [&](std::size_t j, const ImageShift& s) {
          if (j < i) return true;
          // The spheres first, on the centre alone (image_of's arithmetic), before j is copied.
          const Vec3<double> centre =
              run_.at_[j].translation + run_.lattice_.transpose() * Vec3<double>(s[0], s[1], s[2]);
          const double r = (centre - run_.at_[i].translation).norm();
          const double spheres = r - run_.sizes_.radius[i] - run_.sizes_.radius[j];
          if (spheres - kept >= cap * r) return true;  // no strain below the cap can matter (nor the bound, ≤ cap)
          const Placement<double> pj = run_.image_of(j, s, run_.lattice_, run_.at_);
          // The gap along the pair's cached direction is a proven lower bound too, and costs two
          // support scans. It is the budget's gap whatever the bound found so far, which depends on
          // the pairs a worker has seen: so the budgets, and the pairs all_apart tests, do not
          // depend on the threads. Only a pair it leaves below the least so far gets the signed
          // distance, for the bound alone.
          const double cached = std::max(spheres, cached_gap(i, j, s, pj));
          budgets.push_back({j, s, r, cached});
          if (cached - kept >= best * r) return true;
          for_each_convex(run_.packing_.shape(i), run_.at_[i], [&](const auto& ca, const Placement<double>& wa) {
            for_each_convex(run_.packing_.shape(j), pj, [&](const auto& cb, const Placement<double>& wb) {
              const double part = std::max(cached, double(signed_distance(ca, wa, cb, wb).lower));
              best = std::min(best, std::max(0.0, (part - kept) / r));
            });
          });
          return true;
        },
        1 / (1 - cap), 1.5);
  }

  /// Kind 0: the volume scaled by exp(δ u); 1: one lattice vector's length by exp(δ u); 2: one
  /// lattice vector plus δ u times another (u uniform in [−1, 1], δ the kind's move size).
  Mat3<double> trial_lattice(std::size_t kind, std::mt19937_64& rng) const {
    const double u = 2 * unit_uniform(rng) - 1, delta = cell_sizes_.size(0, kind);
    Mat3<double> trial = run_.lattice_;
    if (kind == 0) return trial * std::cbrt(std::exp(delta * u));
    const int k = std::min(2, int(unit_uniform(rng) * 3));
    if (kind == 1) {
      // In ln L, as the volume move is in ln V: a step in L proportional to L would not be
      // symmetric (from L' the reverse step is drawn from a different width).
      trial.row(k) *= std::exp(delta * u);
    } else {
      const int other = (k + 1 + std::min(1, int(unit_uniform(rng) * 2))) % 3;
      trial.row(k) += delta * u * run_.lattice_.row(other);
    }
    return trial;
  }

  /// Whether no lattice vector leans more than half its length over another: shears stay within
  /// a reduced cell, whose grid the widths describe well.
  static bool reduced(const Mat3<double>& lattice) {
    for (int k = 0; k < 3; ++k)
      for (int m = 0; m < 3; ++m)
        if (k != m && std::abs(lattice.row(k).dot(lattice.row(m))) > 0.5 * lattice.row(m).squaredNorm()) return false;
    return true;
  }

  /// The farthest apart two centres can be with the pair within the 1.5 margins the budgets
  /// keep: a cell of the budgets' grid must stay wider than this under any strain they allow.
  [[nodiscard]] double budget_reach() const { return 2 * run_.sizes_.largest + 1.5 * run_.margin_; }

  /// all_apart by the budgets strain_bound recorded, when they still hold: the particles have not
  /// moved since, and `lattice` is within their strain e (relative to the lattice they were
  /// recorded at) of it. A pair whose recorded gap exceeds e times its distance by 1.5 margins
  /// stays apart (a gap shrinks by at most as much as the centres move); the others are tested.
  /// A pair not recorded either had spheres apart by more than the cap's strain, or lay outside
  /// the 27 cells around, at least a cell's width away, which stays wider than any reach.
  /// Nothing when the budgets do not hold.
  std::optional<bool> apart_within_budgets(const Mat3<double>& lattice) {
    if (!budgets_valid_) return std::nullopt;
    const double e = (lattice.transpose() * budget_inverse_transpose_ - Mat3<double>::Identity()).norm();
    const double kept = 1.5 * run_.margin_;
    if (!(e < budget_cap_) || !(budget_cell_width_ * (1 - e) > budget_reach())) return std::nullopt;
    const auto test = [&](std::size_t i) {
      for (const Budget& b : budgets_[i]) {
        if (b.gap - e * b.r > kept) continue;
        if (run_.apart(i, trial_at_[i], b.j, b.shift, run_.image_of(b.j, b.shift, lattice, trial_at_),
                       run_.pair_tests_))
          continue;
        blocking_ = {int(i), int(b.j)};
        return false;
      }
      return true;
    };
    return every_object_passes(test);
  }

  /// Whether test(i) holds for every object, the first of the pair that failed last tried first
  /// (it usually fails again).
  template <class Test>
  bool every_object_passes(const Test& test) const {
    const auto first = std::size_t(std::max(0, blocking_.first));
    if (first < run_.n_ && !test(first)) return false;
    for (std::size_t i = 0; i < run_.n_; ++i)
      if (i != first && !test(i)) return false;
    return true;
  }

  /// A pair (i, j's image by `shift`) as strain_bound found it: the centres' distance and a proven
  /// lower bound on the gap.
  struct Budget {
    std::size_t j;
    ImageShift shift;
    double r, gap;
  };

  Run& run_;
  MoveSizes cell_sizes_;
  MoveTally cell_moves_;
  std::vector<Placement<double>> trial_at_;  ///< the placements at a trial lattice (all_apart)
  /// Per particle, its pairs (with the later objects) that a strain below budget_cap_ could bring
  /// within the margin; valid from strain_bound until the particles move (apart_within_budgets).
  std::vector<std::vector<Budget>> budgets_;
  bool budgets_valid_ = false;
  double budget_cap_ = 0, budget_cell_width_ = 0;
  Mat3<double> budget_inverse_transpose_ = Mat3<double>::Identity();
  std::pair<int, int> blocking_{0, 0};
  double strain_bound_ = 0;  ///< what cell moves may still strain the lattice by without a pair test
};

}  // namespace phipack::detail
