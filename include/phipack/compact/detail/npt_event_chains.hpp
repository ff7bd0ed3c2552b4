// Event chains in the NPT run's periodic cell (compact/event_chain.hpp has the stretch between
// two objects): a random object travels along a random direction, handing the rest of the travel
// on to each object it meets. A piece of detail::NptRun (npt.hpp), whose particles and grid it
// moves.
#pragma once

#include "phipack/compact/event_chain.hpp"
#include "phipack/core/random.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace phipack::detail {

/// The event chains of one NPT run (`Run` is detail::NptRun<Shape>).
template <class Run>
class NptEventChains {
 public:
  explicit NptEventChains(Run& run) : run_(run) {}

  [[nodiscard]] const ChainCounts& counts() const { return counts_; }

  /// The sweep's event chains, one after another from the sweep's own stream, on a grid whose
  /// cells are wider than a pair's reach by a stretch's search range: every object a stretch
  /// can meet then lies in the 27 cells around the mover's.
  void run(long index) {
    run_.sweep_ = index;
    run_.wrap_all();
    std::mt19937_64 rng(run_.options_.seed ^ (0xd6e8feb86659fd93ULL * std::uint64_t(index + 1)));
    run_.grid_for(run_.lattice_, rng, true, run_.side_ + std::min(run_.options_.chain_length, 0.1) * run_.sizes_.mean);
    run_.pack_cells();
    const Vec3<double> widths = PeriodicCell(run_.lattice_).widths();
    double range = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < 3; ++a)
      range = std::min(
          range, widths[long(a)] / double(run_.grid_.counts()[a]) - run_.side_ - 3 * run_.margin_ - run_.grid_.slack());
    if (!(range > 0)) return;  // a cell barely wider than two objects: no room to search ahead
    std::normal_distribution<double> gauss;
    for (long c = 0; c < run_.options_.chains; ++c) {
      const auto i = std::min(run_.n_ - 1, std::size_t(unit_uniform(rng) * double(run_.n_)));
      Vec3<double> e;
      for (int a = 0; a < 3; ++a) e[a] = gauss(rng);  // in order: a call's arguments have none
      if (!(e.norm() > 0)) continue;
      run_chain(i, e.normalized(), run_.options_.chain_length * run_.sizes_.mean, range);
    }
    run_.pair_tests_ += run_.chain_work_.counts.pair_tests;
    run_.chain_work_.counts.pair_tests = 0;
  }

 private:
  /// One chain from object i along the unit direction e, `length` in all, in stretches of at
  /// most `range`. Each stretch ends where the mover meets another (which moves on) or at its
  /// range; its end is proven free of every neighbour before it is taken, and halved up to four
  /// times when the proof fails (then the chain ends).
  void run_chain(std::size_t i, const Vec3<double>& e, double length, double range) {
    ++counts_.chains;
    double left = length;
    long standstill = 0;  // lifts without travel in a row: a ring of touching images ends the chain
    // The object that handed the chain on lies behind the mover, which moves away from it along
    // e (their gap never shrinks again: it is convex in the travel): not a candidate until the
    // next hand-on.
    Event behind{0.0, -1, {0, 0, 0}};
    while (left > 1e-12 * length && standstill < long(run_.n_)) {
      const Event ev = next_event(i, e, std::min(left, range), behind);
      double step = ev.travel;
      Placement<double> trial = run_.at_[i];
      trial.translation += step * e;
      bool whole = true;
      for (int k = 0; step > 0 && !run_.free_of_neighbours(i, trial, run_.chain_work_); ++k) {
        ++counts_.shortened;
        whole = false;
        step = k < 4 ? 0.5 * step : 0.0;
        trial.translation = run_.at_[i].translation + step * e;
      }
      ++counts_.events;
      if (!whole && step == 0) return;
      if (step > 0) {
        run_.at_[i] = trial;
        run_.f_[i] += run_.inverse_transpose_ * (step * e);
        run_.grid_.rehome(i, run_.f_[i], run_.at_[i].translation, run_.lattice_, run_.sizes_.radius[i]);
      }
      left -= step;
      counts_.travel += step;
      standstill = step > 0 ? 0 : standstill + 1;
      if (whole && ev.met >= 0) {
        const Placement<double> pj = run_.image_of(std::size_t(ev.met), ev.shift, run_.lattice_, run_.at_);
        counts_.lifted += (pj.translation - run_.at_[i].translation).dot(e);
        ++counts_.lifts;
        behind = {0.0, int(i), {-ev.shift[0], -ev.shift[1], -ev.shift[2]}};
        i = std::size_t(ev.met);
      }
    }
  }

  struct Event {
    double travel;
    int met;  ///< the object met at the end of the stretch, −1 for none
    ImageShift shift;
  };
  /// The stretch of object i along e, at most `limit`: neighbour images in the order their
  /// bounding spheres are entered (but `behind`), each tried by first_contact until the next
  /// sphere lies beyond the nearest contact found.
  Event next_event(std::size_t i, const Vec3<double>& e, double limit, const Event& behind) {
    candidates_.clear();
    const Vec3<double> q = run_.grid_.wrapped(i, run_.at_[i].translation, run_.lattice_);
    run_.grid_.for_each_cell_around(i, [&](std::size_t c, const std::array<int, 3>& period) {
      const Vec3<double> o = run_.lattice_.transpose() * Vec3<double>(period[0], period[1], period[2]) - q;
      const auto& members = run_.grid_.members(c);
      const auto& packed = run_.grid_.packed(c);
      for (std::size_t k = 0; k < members.size(); ++k) {
        const auto j = std::size_t(members[k]);
        if (j == i) continue;  // its own image moves with it
        if (int(j) == behind.met && run_.grid_.shift_between(i, j, period) == behind.shift) continue;
        const Vec3<double> r(packed[k][0] + o[0], packed[k][1] + o[1], packed[k][2] + o[2]);
        const double entry =
            detail::sphere_entry(r, e, run_.sizes_.radius[i] + packed[k][3] + 3 * run_.margin_ + run_.grid_.slack());
        if (entry < limit) candidates_.push_back({entry, int(j), run_.grid_.shift_between(i, j, period)});
      }
      return true;
    });
    std::sort(candidates_.begin(), candidates_.end(), [](const Event& a, const Event& b) {
      return a.travel < b.travel || (a.travel == b.travel && a.met < b.met);
    });
    Event best{limit, -1, {0, 0, 0}};
    for (const Event& c : candidates_) {
      if (c.travel >= best.travel) break;
      const auto j = std::size_t(c.met);
      bool met = false;
      const double t =
          detail::first_contact(run_.packing_.shape(i), run_.at_[i], run_.packing_.shape(j),
                                run_.image_of(j, c.shift, run_.lattice_, run_.at_), e, run_.margin_, best.travel, met);
      if (t < best.travel) best = {t, met ? c.met : -1, c.shift};
    }
    return best;
  }

  Run& run_;
  ChainCounts counts_;
  std::vector<Event> candidates_;
};

}  // namespace phipack::detail
