// Each object's neighbour images in a periodic cell within a pair's reach plus a skin (a Verlet
// list), so that a trial move reads a few listed neighbours instead of the packed centres of the
// cells around it. Sweep after sweep the objects barely move, so one build serves many sweeps.
//
// The list holds while no image it leaves out can have come within reach. An image left out was
// farther than reach + skin at the build; since then the lattice's strain has shortened every
// vector by at most the factor σ (the least singular value of the map from the built lattice to
// this one), and the two objects have each moved by at most half a budget. With the budget
// b = σ·skin − (1 − σ)·(the largest reach), for σ ≤ 1, the pair is still beyond reach. holds()
// checks that at the start of a sweep from the fractional centres themselves, so moves of any
// kind (event chains, quick compression, cell moves) in between need no bookkeeping; a trial that
// would take an object beyond half the budget is tested by the grid instead, and the list is
// set aside until the next build (lose()).
#pragma once

#include "phipack/core/types.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

namespace phipack::detail {

class NeighbourList {
 public:
  static constexpr double kept = 0.9;

  /// Whether the list built earlier serves a sweep at `lattice` and fractional centres `f`: every
  /// object within `kept` of half the budget of its built place, so that moves have the rest (a
  /// move beyond it loses the list for the rest of the sweep, which is rare). Keeps each object's
  /// whole-lattice wraps since the build for for_each.
  bool holds(const Mat3<double>& lattice, const std::vector<Vec3<double>>& f) {
    lost_.store(false, std::memory_order_relaxed);
    if (!measure(lattice, f)) return false;
    half_budget_ = budget() / 2;
    return half_budget_ > 0 && moved_ <= kept * half_budget_;
  }

  /// Measures the list built earlier against `lattice` and fractional centres `f`: each object's
  /// whole-lattice wraps since the build (for for_each), the strain's least stretch σ and the
  /// farthest an object has moved (for unlisted_beyond). False when no list was built for as
  /// many objects. holds() does this first.
  bool measure(const Mat3<double>& lattice, const std::vector<Vec3<double>>& f) {
    if (!built_ || f.size() != f0_.size()) return false;
    sigma_ = least_stretch(lattice);
    double worst = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec3<double> k = (f[i] - f0_[i]).array().round();
      for (int a = 0; a < 3; ++a) wraps_[i][std::size_t(a)] = int(k[a]);
      worst = std::max(worst, (lattice.transpose() * (f[i] - f0_[i] - k)).squaredNorm());
    }
    moved_ = std::sqrt(worst);
    return true;
  }

  /// After measure(): every image the list leaves out of a pair whose reach is `reach` is farther
  /// than this from the other centre. It was farther than reach + skin at the build, the strain
  /// has shortened it to σ times that at least, and each centre has moved by the farthest at most
  /// (less a hair for round-off). When holds() is true, this exceeds every pair's reach.
  [[nodiscard]] double unlisted_beyond(double reach) const {
    return sigma_ * (reach + skin_) - 2 * moved_ - 1e-9 * (skin_ + largest_reach_);
  }

  /// Builds the list at `lattice` and fractional centres `f` (wrapped into the cell): `near(i,
  /// add)` calls add(j, s) for every image j by s within reach + skin of i (a superset will do:
  /// each is measured here). `reach(i, j)` is the pair's reach, `largest_reach` the largest.
  template <class Near, class Reach>
  void build(const Mat3<double>& lattice, const std::vector<Vec3<double>>& f, double skin, double largest_reach,
             Near&& near, Reach&& reach) {
    const std::size_t n = f.size();
    lattice_ = lattice;
    f0_ = f;
    skin_ = skin;
    largest_reach_ = largest_reach;
    wraps_.assign(n, ImageShift{0, 0, 0});
    first_.assign(n + 1, 0);
    images_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3<double> ci = lattice.transpose() * f[i];
      near(i, [&](std::size_t j, const ImageShift& s) {
        if (j == i) return;  // its own images are beyond reach: the cell is wide enough
        const Vec3<double> cj = lattice.transpose() * (f[j] + Vec3<double>(s[0], s[1], s[2]));
        const double far = reach(i, j) + skin;
        if ((cj - ci).squaredNorm() <= far * far) images_.push_back({std::uint32_t(j), s});
      });
      first_[i + 1] = images_.size();
    }
    built_ = true;
    sigma_ = 1;
    moved_ = 0;
    half_budget_ = budget() / 2;
  }

  /// Whether object i may be tested by the list at fractional centre g in `lattice` (the lattice
  /// of the last holds()): within half the budget of where it was built, and no object yet lost.
  [[nodiscard]] bool covers(std::size_t i, const Vec3<double>& g, const Mat3<double>& lattice) const {
    if (lost_.load(std::memory_order_relaxed)) return false;
    const Vec3<double> w(wraps_[i][0], wraps_[i][1], wraps_[i][2]);
    return (lattice.transpose() * (g - f0_[i] - w)).squaredNorm() <= half_budget_ * half_budget_;
  }

  /// After object i was moved where covers() said no: the list no longer holds this sweep. The
  /// objects moving at the same time are in cells of the colour, none within reach of i.
  void lose() { lost_.store(true, std::memory_order_relaxed); }

  /// f(j, s) for every listed image of i, s relative to the fractional centres of the last
  /// holds(); stops when f is false and returns whether it never was.
  template <class F>
  bool for_each(std::size_t i, F&& f) const {
    const ImageShift& wi = wraps_[i];
    for (std::size_t k = first_[i]; k < first_[i + 1]; ++k) {
      const Image& e = images_[k];
      const ImageShift& wj = wraps_[e.j];
      if (!f(std::size_t(e.j), ImageShift{e.s[0] + wi[0] - wj[0], e.s[1] + wi[1] - wj[1], e.s[2] + wi[2] - wj[2]}))
        return false;
    }
    return true;
  }

  /// Half the budget at the lattice of the last holds() or build(): how far each object may be
  /// from its built place.
  [[nodiscard]] double half_budget() const { return half_budget_; }

 private:
  struct Image {
    std::uint32_t j;
    ImageShift s;  ///< at the build
  };

  /// The least stretch σ of the map from the built lattice to `lattice` (its least singular
  /// value), at most 1, less a hair for its own round-off.
  [[nodiscard]] double least_stretch(const Mat3<double>& lattice) const {
    const Mat3<double> m = lattice.transpose() * lattice_.transpose().inverse();
    const Eigen::SelfAdjointEigenSolver<Mat3<double>> eig(m.transpose() * m, Eigen::EigenvaluesOnly);
    return std::min(1.0, std::sqrt(std::max(0.0, eig.eigenvalues()[0])) - 1e-9);
  }

  /// σ·skin − (1 − σ)·largest reach at the σ last measured, less a hair for round-off.
  [[nodiscard]] double budget() const {
    return sigma_ * skin_ - (1 - sigma_) * largest_reach_ - 1e-9 * (skin_ + largest_reach_);
  }

  bool built_ = false;
  Mat3<double> lattice_ = Mat3<double>::Identity();
  std::vector<Vec3<double>> f0_;
  std::vector<ImageShift> wraps_;
  std::vector<std::size_t> first_;
  std::vector<Image> images_;
  double skin_ = 0, largest_reach_ = 0, half_budget_ = 0;
  double sigma_ = 1, moved_ = 0;  ///< at the last measure()
  std::atomic<bool> lost_{false};
};

}  // namespace phipack::detail
