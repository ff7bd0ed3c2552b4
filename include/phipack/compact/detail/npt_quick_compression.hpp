// Quick compression in the NPT run (HOOMD-blue's QuickCompress, made a jamming protocol): the
// volume shrunk by a share, then soft sweeps whose rule lets overlapping pairs drift apart, until
// no pair of images overlaps; undone if they do not part. A piece of detail::NptRun (npt.hpp),
// whose particle sweeps it runs under the soft rule.
#pragma once

#include "phipack/core/placement.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace phipack::detail {

/// What one quick-compression step did.
struct QuickStep {
  bool kept = false;  ///< every overlap was removed: the smaller volume stands
  long sweeps = 0;    ///< the soft sweeps it took
};

/// The quick compression of one NPT run (`Run` is detail::NptRun<Shape>).
template <class Run>
class NptQuickCompression {
 public:
  explicit NptQuickCompression(Run& run) : run_(run) {}

  /// One quick-compression step: the volume shrunk by `share` (centres with it), then
  /// sweeps under the soft rule — a move is kept when the particle overlaps no more neighbours
  /// than before — until no pair of images overlaps, at most `relax` sweeps (numbered from
  /// `index`). Kept if the overlaps were all removed, undone otherwise.
  QuickStep step(double share, long index, long relax) {
    run_.wrap_all();
    saved_f_ = run_.f_;
    saved_at_ = run_.at_;
    const Mat3<double> saved_lattice = run_.lattice_;
    const Mat3<double> trial = std::cbrt(1 - share) * run_.lattice_;
    if (!run_.wide_enough(trial)) return {false, 0};
    run_.set_lattice(trial);
    for (long k = 0; k < relax; ++k) {
      if (mark_overlapping(k == 0) == 0) return {true, k};
      run_.particle_sweep(index + k, true);
    }
    if (mark_overlapping(relax == 0) == 0) return {true, relax};
    run_.f_ = saved_f_;
    run_.at_ = saved_at_;
    run_.set_lattice(saved_lattice);
    return {false, relax};
  }

  /// The soft rule of quick compression: the trial overlaps fewer neighbours than i does now, or
  /// as many with their centres no nearer in all (so overlapping pairs drift apart rather than
  /// into each other). An object not marked overlapping at the sweep's start must stay free of
  /// overlaps (if a neighbour has since moved into it, that rule is only stricter).
  template <class Work>
  bool no_more_overlaps(std::size_t i, const Placement<double>& trial, Work& work) {
    if (!overlapping_[i]) return run_.free_of_neighbours(i, trial, work);
    const Overlaps before = overlaps(i, run_.at_[i], std::numeric_limits<int>::max() - 1, work);
    if (before.count == 0) return run_.free_of_neighbours(i, trial, work);
    const Overlaps after = overlaps(i, trial, before.count, work);
    return after.count < before.count || (after.count == before.count && after.distance >= before.distance);
  }

  /// Whether object i was marked overlapping at the soft sweep's start.
  [[nodiscard]] bool overlapping(std::size_t i) const { return overlapping_[i] != 0; }
  /// Object i, marked overlapping, has moved: its neighbours are tested again after the sweep.
  void moved(std::size_t i) { moved_[i] = 1; }

 private:
  /// The neighbour images an object is not proven apart from.
  struct Overlaps {
    int count = 0;        ///< how many (counted up to the limit + 1)
    double distance = 0;  ///< the sum of their centres' distances from the object's
  };

  /// The neighbour images object i at p is not proven apart from: how many (counted up to
  /// limit + 1) and the sum of their centres' distances from p. `theirs` as NptRun::apart's.
  template <class Work>
  Overlaps overlaps(std::size_t i, const Placement<double>& p, int limit, Work& work, bool theirs = true) {
    int count = 0;
    double distance = 0;
    run_.for_each_near(i, p.translation, work.near, [&](std::size_t j, const ImageShift& s) {
      if (!run_.spheres_meet(i, p.translation, j, s, run_.lattice_, run_.at_)) return true;
      const Placement<double> pj = run_.image_of(j, s, run_.lattice_, run_.at_);
      if (!run_.apart(i, p, j, s, pj, work.counts.pair_tests, theirs)) {
        ++count;
        distance += (pj.translation - p.translation).norm();
      }
      return count <= limit;
    });
    return {count, distance};
  }
  /// Marks the objects not proven apart from some neighbour image; returns how many. After a
  /// soft sweep (not `all`) only the objects marked before and those whose spheres meet one that
  /// was marked and moved are tested again: an unmarked object keeps only moves free of overlaps,
  /// so only a marked one can have moved into another.
  long mark_overlapping(bool all) {
    std::mt19937_64 none;
    run_.grid_for(run_.lattice_, none, false);
    run_.pack_cells();
    if (all || overlapping_.size() != run_.n_) {
      recheck_.resize(run_.n_);
      for (std::size_t i = 0; i < run_.n_; ++i) recheck_[i] = i;
    } else {
      std::vector<char> check(overlapping_);
      std::vector<std::uint32_t> near;
      for (std::size_t i = 0; i < run_.n_; ++i)
        if (moved_[i])
          run_.for_each_near(i, run_.at_[i].translation, near, [&](std::size_t j, const ImageShift& s) {
            if (run_.spheres_meet(i, run_.at_[i].translation, j, s, run_.lattice_, run_.at_)) check[j] = 1;
            return true;
          });
      recheck_.clear();
      for (std::size_t i = 0; i < run_.n_; ++i)
        if (check[i]) recheck_.push_back(i);
    }
    overlapping_.resize(run_.n_);
    moved_.assign(run_.n_, 0);
    std::vector<typename Run::Work> work(std::size_t(run_.crew_.size()));  // its pair tests are not counted
    run_.crew_.for_each_block(recheck_.size(), 64, [&](std::size_t k, int worker) {
      const std::size_t i = recheck_[k];
      // Every object at once on the threads: no object may read another's cached directions.
      overlapping_[i] = overlaps(i, run_.at_[i], 0, work[std::size_t(worker)], false).count > 0 ? 1 : 0;
    });
    long count = 0;
    for (char c : overlapping_) count += c;
    return count;
  }

  Run& run_;
  std::vector<char> overlapping_;  ///< per object, in a soft sweep: overlapping at its start
  std::vector<char> moved_;        ///< per object: moved in a soft sweep while marked overlapping
  std::vector<std::size_t> recheck_;
  std::vector<Vec3<double>> saved_f_;
  std::vector<Placement<double>> saved_at_;
};

}  // namespace phipack::detail
