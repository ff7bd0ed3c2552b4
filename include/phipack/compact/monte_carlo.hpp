// Hard-particle Monte Carlo compaction: one particle at a time is translated or turned at random
// and the move is kept only if the particle stays inside the container and is proven apart from
// every neighbour (proven_apart, with the pair's last separating direction cached), and then with
// the Metropolis probability of its change of height under gravity. This is hard-particle Monte
// Carlo as HOOMD-blue's HPMC does it (move sizes tuned to an acceptance band, here per shape and
// move kind), with gravity and walls instead of a pressure, and every kept move certified rather
// than tested in float.
//
// At temperature T (a height, in mean bounding radii), a move that lifts particle i by Δh > 0 is
// kept with probability exp(−(V_i / V̄) Δh / (T R̄)): T = 0 only ever lowers the pile, T > 0 lets it
// rearrange (the "tapping" of a vibrated bed), and a final temperature below the start anneals it. T also sets the
// pressure in the pile: depth D under the free surface carries about φ·D / (T R̄) per mean
// particle volume in units of T, so at T = 0.02 a pile is jammed a few particles down and hardly
// sinks, while annealing from T ≈ 0.3 starts from a dense fluid near the top (docs/compaction.md).
// The sweep is the one trial-move loop of every container (detail/checkerboard_sweep.hpp); the
// walled box's stages are the members of detail::MonteCarloRun: a move's acceptance (try_move:
// metropolis, stays_home, inside_walls, free_of_neighbours) and the tuning of the move sizes (tune).
#pragma once

#include "phipack/compact/compaction_scene.hpp"
#include "phipack/compact/detail/checkerboard_sweep.hpp"
#include "phipack/compact/move_sizes.hpp"
#include "phipack/compact/schedule.hpp"
#include "phipack/core/random.hpp"
#include "phipack/core/thread_crew.hpp"
#include "phipack/distance/separation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace phipack {

/// Hard-particle Monte Carlo's options (the container is the packing's; the rest of what both
/// compactions share is in CompactionSettings). The defaults anneal a pour's pile as
/// docs/compaction.md measures it: from a dense fluid at the top to nearly frozen.
struct MonteCarloOptions : CompactionSettings {
  /// The temperature of the first sweep, in mean bounding radii of height per mean particle
  /// volume (default 0.3).
  double temperature = 0.3;
  /// The temperature after the last sweep, reached geometrically: below `temperature` anneals,
  /// equal keeps it (a start of 0 stays 0). Default 1e-4 (with the defaults: Schedule::anneal()).
  double final_temperature = 1e-4;
  /// A temperature schedule of its own, in place of `temperature` → `final_temperature` (values
  /// ≥ 0; default none).
  std::optional<Schedule> temperatures;
  long sweeps = 14000;      ///< a sweep is one trial move per movable particle (default 14 000)
  double acceptance = 0.3;  ///< the acceptance the move sizes are tuned to, per shape and move kind (default 0.3)
  std::uint64_t seed = 1;   ///< the result is a function of the seed (and not of the threads)

  /// Throws invalid_input naming the first bad field.
  void validate(std::size_t objects) const {
    validate_settings(objects, "monte_carlo_compact");
    const std::string who = "phipack: monte_carlo_compact: ";
    if (!(temperature >= 0) || !std::isfinite(temperature))
      throw invalid_input(who + "temperature must be finite and ≥ 0");
    if (!(final_temperature >= 0) || !std::isfinite(final_temperature))
      throw invalid_input(who + "final_temperature must be finite and ≥ 0");
    if (sweeps < 0) throw invalid_input(who + "sweeps must be ≥ 0");
    if (!(acceptance > 0 && acceptance < 1)) throw invalid_input(who + "acceptance must lie in (0, 1)");
    if (temperatures) temperatures->validate("monte_carlo_compact", "temperatures", true);
  }
  /// The temperature of each sweep: `temperatures`, or geometric from `temperature` at the first
  /// sweep to `final_temperature` after the last.
  [[nodiscard]] Schedule temperature_schedule() const {
    if (temperatures) return *temperatures;
    return temperature > 0 ? Schedule::geometric(temperature, final_temperature, sweeps) : Schedule::constant(0);
  }
};

struct MonteCarloSweep {
  long sweep = 0;
  double acceptance = 0;      ///< kept / tried in this sweep
  double potential = 0;       ///< volume-weighted mean height of the centres after it
  double move = 0, turn = 0;  ///< mean translation (absolute) and turn (radians) sizes
  double temperature = 0;
  double seconds = 0;  ///< since the compaction began
};

/// Why a Monte Carlo compaction ended.
enum class MonteCarloStop {
  sweeps,  ///< every sweep was run
  time,    ///< the time limit was reached
};

struct MonteCarloReport {
  double potential_before = 0, potential_after = 0;
  std::vector<MonteCarloSweep> sweeps;
  long tried = 0, kept = 0;
  long pair_tests = 0;
  double seconds = 0;
  MonteCarloStop stopped = MonteCarloStop::sweeps;
};

namespace detail {

/// Whether every pair of convex parts of a and b is proven apart by more than `margin`; `axis`
/// caches the pair's direction (for a convex pair; unions try each pair of parts cold), and
/// `theirs`, when given, is b's cached direction towards a, tried turned round after `axis` (in a
/// Monte Carlo run it is the fresher of the two when b moved last). The placements are the
/// compaction's own, made from checked ones, so they are not checked again.
template <class Shape>
bool parts_apart(const Shape& a, const Placement<double>& pa, const Shape& b, const Placement<double>& pb,
                 double margin, Vec3<double>& axis, const Vec3<double>* theirs = nullptr) {
  int parts = 0;
  for_each_convex(a, pa, [&](const auto&, const Placement<double>&) { ++parts; });
  for_each_convex(b, pb, [&](const auto&, const Placement<double>&) { ++parts; });
  const Vec3<double> back = theirs != nullptr ? Vec3<double>(-*theirs) : Vec3<double>::Zero();
  bool apart = true;
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      if (!apart) return;
      Vec3<double> cold = Vec3<double>::Zero();
      apart = parts == 2 ? proven_apart_unchecked(ca, wa, cb, wb, margin, axis, 64, theirs ? &back : nullptr)
                         : proven_apart_unchecked(ca, wa, cb, wb, margin, cold);
    });
  });
  return apart;
}

/// The proven gap of a and b along the direction `axis` (any length but 0), less its round-off:
/// two support scans, against GJK's many. Convex shapes only; −∞ for a union, whose parts
/// share no one direction.
template <class Shape>
double gap_along(const Shape& a, const Placement<double>& pa, const Shape& b, const Placement<double>& pb,
                 const Vec3<double>& axis) {
  if constexpr (ConvexShape<Shape>) {
    const Vec3<double> tb = pb.translation - pa.translation;
    const double err =
        round_off(a.bounding_radius() + b.bounding_radius(), tb.norm(), inflation_of(a) + inflation_of(b)).err;
    return scanned_gap(core_of(a), pa.rotation, core_of(b), pb.rotation, tb, Vec3<double>(axis.normalized())) -
           inflation_of(a) - inflation_of(b) - err;
  } else {
    return -std::numeric_limits<double>::infinity();
  }
}

/// One particle's cached separating directions, one per pair it was tested in (keyed by the other
/// object, and in a periodic cell its image). A moving particle keeps its own list, so each list
/// is touched by one thread only.
class AxisCache {
 public:
  /// The pair's direction (zero when new), marked as used in `sweep`. Once the list holds 32, it
  /// forgets the pairs not tested for two sweeps (the particle has moved on).
  Vec3<double>& axis(long key, long sweep) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.key == key; });
    if (it == entries_.end()) {
      if (entries_.size() >= 32) std::erase_if(entries_, [&](const auto& e) { return e.used + 2 < sweep; });
      entries_.push_back({key, sweep, Vec3<double>::Zero()});
      it = entries_.end() - 1;
    }
    it->used = sweep;
    return it->axis;
  }
  /// The pair's direction if there is one (and not zero), without touching the list.
  [[nodiscard]] const Vec3<double>* find(long key) const {
    const auto it = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.key == key; });
    return it == entries_.end() || !(it->axis.squaredNorm() > 0) ? nullptr : &it->axis;
  }

 private:
  struct Entry {
    long key;
    long used;  ///< the sweep it was last tested in
    Vec3<double> axis;
  };
  std::vector<Entry> entries_;
};

/// One Monte Carlo compaction over `at` (the packing's placements, changed in place).
///
/// Checkerboard cells: of side at least 2·(largest radius) + margin, so the neighbours of a
/// particle are in its own cell and the 26 around it, and particles in two different cells of the
/// same colour (cell coordinates of the same parities) never interact. The cells of one colour
/// are swept side by side on threads; a move that would take a centre out of its cell is not
/// tried. Each cell draws from its own random stream (from the seed, the sweep and the cell), so
/// the result does not depend on the number of threads. The grid is shifted at random every
/// sweep, so no cell boundary stays where it was.
template <class Shape>
class MonteCarloRun {
 public:
  /// Without `gravity` every move that stays apart is kept (the piston's hard particles).
  MonteCarloRun(const CompactionContext<Shape>& context, const MonteCarloOptions& options, bool gravity = true)
      : c_(context),
        gravity_(gravity),
        options_(options),
        margin_(options.margin > 0 ? options.margin : 1e-7 * context.scene.mean_radius),
        mean_volume_(context.scene.total_volume / double(context.n)),
        side_(2 * context.scene.largest_radius + margin_),
        axes_(context.n),
        blocker_(context.n, -1),
        // Move kinds 0, a translation (lengths), and 1, a turn (radians).
        sizes_(std::size_t(context.scene.shape_count), {0.05 * context.scene.mean_radius, 0.05},
               {0.5 * context.scene.mean_radius, 0.5}, options.acceptance),
        temperatures_(options.temperature_schedule()),
        temperature_(temperatures_.at(0)) {
    for (int a = 0; a < 3; ++a)
      counts_[std::size_t(a)] = std::max(1L, long(std::ceil(context.scene.box.size[a] / side_)) + 1);
    cells_.resize(std::size_t(counts_[0] * counts_[1] * counts_[2]));
  }

  [[nodiscard]] double temperature() const { return temperature_; }

  /// One sweep: every movable particle tried once, cell by cell, colour by colour
  /// (checkerboard_sweep).
  MoveTally sweep(long index, MonteCarloReport& report) {
    sweep_ = index;
    report_ = &report;
    std::mt19937_64 master(options_.seed ^ (0x9e3779b97f4a7c15ULL * std::uint64_t(index + 1)));
    for (int a = 0; a < 3; ++a) shift_[a] = side_ * unit_uniform(master);
    for (auto& c : cells_) c.clear();
    home_.resize(c_.n);
    for (std::size_t i = 0; i < c_.n; ++i) {
      for (int a = 0; a < 3; ++a)
        home_[i][std::size_t(a)] = std::clamp(long(std::floor((c_.at[i].translation[a] + shift_[a]) / side_)), 0L,
                                              counts_[std::size_t(a)] - 1);
      cells_[cell_index(home_[i])].push_back(int(i));
    }
    pack_cells();
    return checkerboard_sweep(*this, c_.crew, master(), sizes_.types(), work_, colour_cells_);
  }

  /// The move sizes tuned (MoveSizes: every 50 trials of a shape and kind), then the temperature
  /// set to the next sweep's.
  void tune() {
    sizes_.tune();
    temperature_ = temperatures_.at(++tuned_);
  }
  /// The move sizes, per shape type and kind (0: translation, 1: turn).
  [[nodiscard]] const MoveSizes& move_sizes() const { return sizes_; }

  // What checkerboard_sweep asks of a container.
  using Random = std::mt19937_64;
  static constexpr AxisDraw axis_draw = AxisDraw::z_first;  // the order GCC gave: the documented trajectories stand
  void colour_cells(int colour, std::vector<GridCell>& out) const { cells_of_colour(counts_, cells_, colour, out); }
  [[nodiscard]] std::size_t cell_index(const GridCell& c) const {
    return std::size_t((c[2] * counts_[1] + c[1]) * counts_[0] + c[0]);
  }
  [[nodiscard]] const std::vector<int>& members(std::size_t c) const { return cells_[c]; }
  [[nodiscard]] bool movable(std::size_t i) const { return options_.is_movable(i); }
  [[nodiscard]] static int tries(std::size_t) { return 1; }
  [[nodiscard]] std::size_t type(std::size_t i) const { return std::size_t(c_.packing.shape_index(i)); }
  [[nodiscard]] double translation_size(std::size_t type) const { return sizes_.size(type, 0); }
  [[nodiscard]] double turn_size(std::size_t type) const { return sizes_.size(type, 1); }
  void count(const MoveCounters& counts) {
    report_->pair_tests += counts.pair_tests;
    sizes_.count(counts);
  }

  /// The move `d` of particle i, kept (and true) when it passes metropolis, stays_home,
  /// inside_walls and free_of_neighbours.
  bool try_move(std::size_t i, const MoveDraw& d, Random& rng, SweepWork& work) {
    const Placement<double> trial = moved_by(i, d);
    const double draw = unit_uniform(rng);  // drawn for every move, so the stream does not depend on the outcome
    if (!metropolis(i, up_lift(i, trial), draw) || !stays_home(i, trial) || !inside_walls(i, trial) ||
        !free_of_neighbours(i, trial, work.counts))
      return false;
    c_.at[i] = trial;
    packed_[cell_index(home_[i])][slot_[i]] = packed_centre(i);
    return true;
  }

  /// Particle i moved by `d`: translated, or turned about its centre.
  [[nodiscard]] Placement<double> moved_by(std::size_t i, const MoveDraw& d) const {
    if (d.kind == 1) return moved(c_.at[i], Vec3<double>::Zero(), d.step, 1.0);
    Placement<double> trial = c_.at[i];
    trial.translation += d.step;
    return trial;
  }

  /// The Metropolis test of a lift under gravity, with a uniform draw in [0, 1).
  [[nodiscard]] bool metropolis(std::size_t i, double lift, double draw) const {
    return !gravity_ || lift <= 0 ||
           (temperature_ > 0 &&
            draw < std::exp(-(c_.scene.volume[i] / mean_volume_) * lift / (temperature_ * c_.scene.mean_radius)));
  }

  /// Whether the trial keeps the centre in its cell (cells at the boundary reach past the
  /// container, whose walls inside_walls tests).
  [[nodiscard]] bool stays_home(std::size_t i, const Placement<double>& trial) const {
    for (int a = 0; a < 3; ++a) {
      const double u = (trial.translation[a] + shift_[a]) / side_;
      const long along = home_[i][std::size_t(a)];
      if ((along > 0 && u < double(along)) || (along < counts_[std::size_t(a)] - 1 && u >= double(along + 1)))
        return false;
    }
    return true;
  }

  /// Inside by half the margin (round-off head-room for whoever stores the placement), or no
  /// further out than before for a particle given outside.
  [[nodiscard]] bool inside_walls(std::size_t i, const Placement<double>& trial) const {
    const auto& shape = c_.packing.shape(i);
    const double slack = wall_slack(shape, trial, c_.scene.box.size, c_.scene.box.lid);
    if (slack >= 0.5 * margin_) return true;
    const double was = wall_slack(shape, c_.at[i], c_.scene.box.size, c_.scene.box.lid);
    return was < 0 && slack >= was;
  }

  /// Whether the trial is proven apart from every neighbour in the cells around. The neighbour
  /// that blocked this particle's last rejected move is tested first: it usually blocks the next
  /// one too, and then one test decides instead of a dozen. Only a blocker in the cells around is
  /// looked at: any other may be moving on another thread.
  bool free_of_neighbours(std::size_t i, const Placement<double>& trial, MoveCounters& work) {
    const auto& h = home_[i];
    const auto around = [&](int j) {
      for (int a = 0; a < 3; ++a)
        if (std::abs(home_[std::size_t(j)][std::size_t(a)] - h[std::size_t(a)]) > 1) return false;
      return true;
    };
    const int first = blocker_[i] >= 0 && around(blocker_[i]) ? blocker_[i] : -1;
    if (first >= 0 && !apart_from(i, trial, first, work)) return false;
    const Vec3<double>& t = trial.translation;
    // A neighbour cell is looked in only when the trial's centre is within reach of the face
    // between them (no point beyond the face is nearer): a particle smaller than the largest, or
    // away from its cell's faces, skips most of the 26.
    const double reach = c_.scene.radius[i] + c_.scene.largest_radius + margin_ + packed_slack_;
    std::array<long, 3> lo{}, hi{};
    for (std::size_t a = 0; a < 3; ++a) {
      const double u = (t[long(a)] + shift_[long(a)]) - side_ * double(h[a]);  // from the cell's lower face
      lo[a] = std::max(0L, u < reach ? h[a] - 1 : h[a]);
      hi[a] = std::min(counts_[a] - 1, side_ - u < reach ? h[a] + 1 : h[a]);
    }
    for (long z = lo[2]; z <= hi[2]; ++z)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long x = lo[0]; x <= hi[0]; ++x) {
          const std::size_t c = cell_index({x, y, z});
          const auto& packed = packed_[c];
          for (std::size_t k = 0; k < packed.size(); ++k) {
            const double far = c_.scene.radius[i] + packed[k][3] + margin_ + packed_slack_;
            const double dx = packed[k][0] - t[0], dy = packed[k][1] - t[1], dz = packed[k][2] - t[2];
            if (dx * dx + dy * dy + dz * dz > far * far) continue;
            const int j = cells_[c][k];
            if (std::size_t(j) == i || j == first) continue;
            if (!apart_from(i, trial, j, work)) {
              blocker_[i] = j;
              return false;
            }
          }
        }
    return true;
  }

 private:
  /// Each cell's members' centres and radii side by side, in the members' order: the neighbour
  /// loop's first sphere test reads them in one stream instead of gathering every placement.
  void pack_cells() {
    packed_.resize(cells_.size());
    slot_.resize(c_.n);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      packed_[c].clear();
      for (int j : cells_[c]) {
        slot_[std::size_t(j)] = packed_[c].size();
        packed_[c].push_back(packed_centre(std::size_t(j)));
      }
    }
    // Far beyond round-off: the packed test only skips a neighbour apart_from's would skip too.
    packed_slack_ = 1e-9 * (c_.scene.box.size.norm() + c_.scene.largest_radius);
  }
  [[nodiscard]] Eigen::Vector4d packed_centre(std::size_t j) const {
    const Vec3<double>& p = c_.at[j].translation;
    return {p[0], p[1], p[2], c_.scene.radius[j]};
  }
  [[nodiscard]] double up_lift(std::size_t i, const Placement<double>& trial) const {
    return c_.scene.up.dot(trial.translation - c_.at[i].translation);
  }
  bool apart_from(std::size_t i, const Placement<double>& trial, int j, MoveCounters& work) {
    const auto jj = std::size_t(j);
    const double reach = c_.scene.radius[i] + c_.scene.radius[jj] + margin_;
    if ((c_.at[jj].translation - trial.translation).squaredNorm() > reach * reach) return true;
    ++work.pair_tests;
    // j's list is read, not written: j is in a cell around i's, which no other thread moves now.
    return parts_apart(c_.packing.shape(i), trial, c_.packing.shape(jj), c_.at[jj], margin_, axes_[i].axis(j, sweep_),
                       axes_[jj].find(long(i)));
  }

  CompactionContext<Shape> c_;
  bool gravity_;
  const MonteCarloOptions& options_;
  double margin_, mean_volume_, side_;
  std::array<long, 3> counts_{};
  std::vector<std::vector<int>> cells_;
  std::vector<GridCell> colour_cells_;                ///< scratch: the cells of one colour
  std::vector<SweepWork> work_;                       ///< per thread
  MonteCarloReport* report_ = nullptr;                ///< the sweep's, for its pair tests
  std::vector<std::vector<Eigen::Vector4d>> packed_;  ///< per cell, beside cells_ (pack_cells)
  std::vector<std::size_t> slot_;                     ///< per particle, its place in its cell's lists
  double packed_slack_ = 0;
  std::vector<AxisCache> axes_;  ///< per particle
  std::vector<int> blocker_;     ///< per particle, the neighbour that blocked its last rejected move
  MoveSizes sizes_;              ///< per shape and kind, tuned as the sweeps go
  Schedule temperatures_;
  double temperature_;
  long tuned_ = 0;  ///< the sweeps tuned after: temperature_ is the schedule's there
  long sweep_ = 0;
  Vec3<double> shift_ = Vec3<double>::Zero();
  std::vector<GridCell> home_;
};

}  // namespace detail

/// Compacts the packing (its placements change) by hard-particle Monte Carlo under gravity inside
/// its container. Pairs given closer than the margin may stay so; a move never brings a pair
/// closer than the margin. `progress` is called after each sweep.
template <class Shape>
MonteCarloReport monte_carlo_compact(Packing<Shape>& packing, const MonteCarloOptions& options,
                                     const std::function<void(const MonteCarloSweep&)>& progress = {}) {
  const detail::Stopwatch clock;
  auto [scene, at] = detail::prepare_compaction(packing, options, "monte_carlo_compact");
  MonteCarloReport report;
  if (packing.empty()) return report;
  report.potential_before = report.potential_after = scene.potential(at);
  ThreadCrew crew(options.threads);
  detail::MonteCarloRun<Shape> run({packing, at, scene, crew, at.size()}, options);
  for (long sweep = 0; sweep < options.sweeps; ++sweep) {
    if (clock.seconds() > options.seconds) {
      report.stopped = MonteCarloStop::time;
      break;
    }
    const MoveTally moves = run.sweep(sweep, report);
    report.tried += moves.tried;
    report.kept += moves.kept;
    run.tune();
    report.potential_after = scene.potential(at);
    const MonteCarloSweep info{sweep + 1,
                               moves.acceptance(),
                               report.potential_after,
                               run.move_sizes().mean(0),
                               run.move_sizes().mean(1),
                               run.temperature(),
                               clock.seconds()};
    report.sweeps.push_back(info);
    if (progress) progress(info);
  }
  packing.set_placements(std::move(at));
  report.seconds = clock.seconds();
  return report;
}

}  // namespace phipack
