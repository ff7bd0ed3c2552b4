// The periodic cell's moves in the NPT run: volume, length and shear moves of the lattice kept
// by the NPT acceptance, the greedy isotropic compression, and the test of every pair of images at
// a trial lattice. A move within the sweep's strain bound needs no pair test, and the pairs'
// budgets decide most of the others (NptStrainBudgets, npt_strain_budgets.hpp). A piece of
// detail::NptRun (npt.hpp), whose particles and grid it reads.
#pragma once

#include "phipack/compact/detail/npt_strain_budgets.hpp"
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
      : run_(run), cell_sizes_(1, {0.01, 0.01, 0.01}, {0.1, 0.1, 0.1}, options.cell_acceptance, 10), budgets_(run) {
    trial_at_.resize(objects);
  }

  /// The cell moves after a sweep's particle moves, at reduced pressure `pressure`: the strain
  /// bound and the budgets measured, the greedy compression, then the random cell moves, drawn
  /// from the sweep's own stream; their sizes tuned.
  void sweep(long index, double pressure) {
    const NptOptions& o = run_.options_;
    strain_bound_ = o.cell_moves > 0 ? budgets_.strain_bound(0.05) : 0.0;
    if (o.greedy) greedy_compression(pressure);
    std::mt19937_64 rng(o.seed ^ (0x94d049bb133111ebULL * std::uint64_t(index + 1)));
    for (int m = 0; m < o.cell_moves; ++m) cell_move(pressure, rng);
    budgets_.forget();  // the particles move next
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
  void forget_budgets() { budgets_.forget(); }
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

  /// The strain of a move to `trial` from the present lattice (lattice_strain).
  [[nodiscard]] double strain_of(const Mat3<double>& trial) const {
    return lattice_strain(trial, run_.inverse_transpose_);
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

  /// all_apart by the budgets the strain bound recorded, when they decide `lattice`
  /// (NptStrainBudgets::strain_decided): only the pairs they do not prove apart are tested.
  std::optional<bool> apart_within_budgets(const Mat3<double>& lattice) {
    const std::optional<double> e = budgets_.strain_decided(lattice);
    if (!e) return std::nullopt;
    const auto test = [&](std::size_t i) {
      return budgets_.for_each_unproven(i, *e, [&](std::size_t j, const ImageShift& s) {
        if (run_.apart(i, trial_at_[i], j, s, run_.image_of(j, s, lattice, trial_at_), run_.pair_tests_)) return true;
        blocking_ = {int(i), int(j)};
        return false;
      });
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

  Run& run_;
  MoveSizes cell_sizes_;
  MoveTally cell_moves_;
  std::vector<Placement<double>> trial_at_;  ///< the placements at a trial lattice (all_apart)
  NptStrainBudgets<Run> budgets_;
  std::pair<int, int> blocking_{0, 0};
  double strain_bound_ = 0;  ///< what cell moves may still strain the lattice by without a pair test
};

}  // namespace phipack::detail
