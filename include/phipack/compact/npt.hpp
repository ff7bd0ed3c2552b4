// Compression of hard particles in a periodic cell under a rising pressure: NPT Monte Carlo, the
// protocol that reaches the densities of jammed packings (the adaptive shrinking cell of Torquato
// & Jiao, Phys. Rev. E 80, 041104, 2009; HOOMD-blue's HPMC with BoxMC). Gravity-driven settling
// and annealing jam a pile layer by layer; here the whole packing is compressed at once.
//
// Each sweep tries one move per particle (a translation or a turn, as monte_carlo_compact does,
// kept when the particle is proven apart from every image of every neighbour), then cell moves:
// the logarithm of the volume (centres scaled with the cell), the logarithm of one lattice
// vector's length, or a shear (one lattice vector plus a multiple of another, the volume kept). A
// cell move is kept with probability min(1, exp(−βP ΔV + (N + 1) ln(V′/V))) (both scalings are
// symmetric in ln V, hence N + 1; a shear has ΔV = 0), and only when every pair of images is then
// proven apart. Hard spheres sampled so follow Carnahan & Starling's equation of state, and the
// pressure measured by the scale distribution (scene/pressure.hpp) is the one imposed (tested).
// βP·v̄ (the reduced pressure, v̄ the mean particle volume) follows NptOptions::pressure: a
// geometric ramp, then geometric again to a pressure at which the packing is jammed. Move sizes
// are tuned per shape type and move kind to an acceptance. Near jamming the packing falls behind
// the pressure it is given (NptOptions::measure_every measures what it holds; docs/compaction.md).
//
// Every kept state is certified: at the end every pair of images is apart by the margin (tested
// pair by pair before the packing is handed back), and the packing's periodic cell is the final
// lattice. The result is a function of the seed, not of the number of threads (cells of one
// colour of a checkerboard move side by side, each from its own random stream, as in
// monte_carlo_compact).
//
// The particle sweep is the one trial-move loop of every container (detail/checkerboard_sweep.hpp);
// the periodic cell's stages are members of detail::NptRun: the cell grid of a lattice (grid_for,
// a PeriodicGrid), a move's acceptance (try_move, free_of_neighbours; the neighbours from a list,
// NptNeighbours in detail/npt_neighbours.hpp), the cell moves (NptCellMoves,
// detail/npt_cell_moves.hpp) and their strain bound (NptStrainBudgets,
// detail/npt_strain_budgets.hpp), the tuning of move sizes (MoveSizes), and the last isotropic
// squeeze (squeeze).
#pragma once

#include "phipack/compact/compaction_scene.hpp"
#include "phipack/compact/detail/checkerboard_sweep.hpp"
#include "phipack/compact/detail/npt_cell_moves.hpp"
#include "phipack/compact/detail/npt_event_chains.hpp"
#include "phipack/compact/detail/npt_neighbours.hpp"
#include "phipack/compact/detail/npt_quick_compression.hpp"
#include "phipack/compact/event_chain.hpp"
#include "phipack/compact/monte_carlo.hpp"
#include "phipack/compact/move_sizes.hpp"
#include "phipack/compact/npt_options.hpp"
#include "phipack/compact/periodic_grid.hpp"
#include "phipack/core/random.hpp"
#include "phipack/core/rotation.hpp"
#include "phipack/core/thread_crew.hpp"
#include "phipack/scene/dilute.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/scene/pressure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace phipack {

namespace detail {

/// 1 + the largest shape index used.
template <class Shape>
std::size_t shape_types(const Packing<Shape>& packing) {
  std::size_t types = 1;
  for (std::size_t i = 0; i < packing.size(); ++i) types = std::max(types, std::size_t(packing.shape_index(i)) + 1);
  return types;
}

/// One NPT compression over the packing's objects in its periodic cell.
///
/// Positions are kept as fractional coordinates f (in [0, 1) at the start of each sweep), so a
/// cell move scales the centres with the cell without touching them. The cell grid
/// (periodic_grid.hpp) has cells at least 2·(largest radius) + margin wide, so every image within
/// reach of a particle lies in its own or the 26 cells around it, and a checkerboard of 8 colours.
template <class Shape>
class NptRun {
  friend class NptCellMoves<NptRun>;         // the cell moves read the particles and the grid
  friend class NptStrainBudgets<NptRun>;     // their strain bound reads them too, and the list
  friend class NptEventChains<NptRun>;       // the chains move the particles
  friend class NptQuickCompression<NptRun>;  // its soft sweeps are the run's
  friend class NptNeighbours<NptRun>;        // the list reads the particles and the grid

 public:
  NptRun(const Packing<Shape>& packing, const NptOptions& options, ThreadCrew& crew)
      : packing_(packing),
        options_(options),
        crew_(crew),
        n_(packing.size()),
        types_(shape_types(packing)),
        // Translations are in mean radii, turns in radians; both start at 0.05 and stay below 1.
        moves_(types_, {0.05, 0.05}, {1.0, 1.0}, options.acceptance),
        cell_(*this, n_, options) {
    sizes_ = particle_sizes(packing);
    margin_ = options.margin > 0 ? options.margin : 1e-7 * sizes_.mean;
    side_ = 2 * sizes_.largest + margin_;
    const PeriodicCell cell = packing.require_periodic_cell("npt_compress");
    if (!wide_enough(cell.lattice()))
      throw invalid_input("phipack: npt_compress: the periodic cell is narrower (" +
                          std::to_string(cell.widths().minCoeff()) + ") than two of its largest objects (" +
                          std::to_string(side_) + "): an object would meet its own image");
    f_.resize(n_);
    at_ = packing.placements();
    for (std::size_t i = 0; i < n_; ++i) f_[i] = cell.fractional(at_[i].translation);
    set_lattice(cell.lattice());
    wrap_all();
    axes_.resize(n_);
    blocker_.assign(n_, {-1, ImageShift{0, 0, 0}});
    if (!cell_.all_apart(lattice_))
      throw invalid_input("phipack: npt_compress needs a packing whose objects are apart (by the margin, " +
                          std::to_string(margin_) + ") from every image of every other; objects " +
                          std::to_string(cell_.blocking().first) + " and " + std::to_string(cell_.blocking().second) +
                          " are not");
  }

  [[nodiscard]] double density() const { return sizes_.volume / std::abs(lattice_.determinant()); }
  [[nodiscard]] const Mat3<double>& lattice() const { return lattice_; }
  [[nodiscard]] long pair_tests() const { return pair_tests_; }
  [[nodiscard]] const ChainCounts& chain_counts() const { return chains_.counts(); }
  [[nodiscard]] const MoveTally& cell_counts() const { return cell_.counts(); }

  /// The placements, centres wrapped into the cell.
  [[nodiscard]] std::vector<Placement<double>> placements() const { return at_; }

  /// Whether every pair of images is proven apart at the present lattice by testing each (no
  /// strain bound, no budgets); if not, `blocking()` names a pair that is not.
  [[nodiscard]] bool every_pair_apart() {
    cell_.forget_budgets();
    return cell_.all_apart(lattice_);
  }
  [[nodiscard]] std::pair<int, int> blocking() const { return cell_.blocking(); }

  /// One sweep at reduced pressure `pressure`: a move per particle, then the cell moves.
  /// Returns the particle moves.
  MoveTally sweep(long index, double pressure) {
    const auto moves = particle_sweep(index, false);
    if (options_.chains > 0) chains_.run(index);
    cell_.sweep(index, pressure);
    return moves;
  }

  /// One quick-compression step (NptQuickCompression::step).
  QuickStep compress_step(double step, long index, long relax) { return quick_.step(step, index, relax); }

  /// One move per particle, cell by cell, colour by colour; `soft` keeps moves that do not add
  /// overlaps (quick compression) rather than only those free of them.
  MoveTally particle_sweep(long index, bool soft) {
    soft_ = soft;
    sweep_ = index;
    kinds_ = {};
    std::mt19937_64 master(options_.seed ^ (0x9e3779b97f4a7c15ULL * std::uint64_t(index + 1)));
    wrap_all();
    list_.start_sweep(soft);
    grid_for(lattice_, master);
    pack_cells();
    const MoveTally moves = checkerboard_sweep(*this, crew_, master(), types_, work_, colour_cells_);
    moves_.tune();
    return moves;
  }

  /// The largest isotropic compression that keeps every pair apart (NptCellMoves::squeeze).
  /// Returns the density gained.
  double squeeze() {
    const double before = density();
    cell_.squeeze();
    return density() - before;
  }

  // What checkerboard_sweep asks of a container.
  using Work = SweepWork;
  using Random = SplitMix64;
  static constexpr AxisDraw axis_draw = AxisDraw::x_first;
  void colour_cells(int colour, std::vector<GridCell>& out) const { grid_.colour_cells(colour, out); }
  [[nodiscard]] std::size_t cell_index(const GridCell& c) const { return grid_.cell_index(c); }
  [[nodiscard]] const std::vector<int>& members(std::size_t c) const { return grid_.members(c); }
  [[nodiscard]] static bool movable(std::size_t) { return true; }
  /// In a soft sweep an overlapping particle has several tries: it is where the rest waits.
  [[nodiscard]] int tries(std::size_t i) const { return soft_ && quick_.overlapping(i) ? 8 : 1; }
  [[nodiscard]] std::size_t type(std::size_t i) const { return std::size_t(packing_.shape_index(i)); }
  /// Translations are in mean radii.
  [[nodiscard]] double translation_size(std::size_t type) const { return moves_.size(type, 0) * sizes_.mean; }
  [[nodiscard]] double turn_size(std::size_t type) const { return moves_.size(type, 1); }
  void count(const MoveCounters& counts) {
    pair_tests_ += counts.pair_tests;
    moves_.count(counts);
    for (std::size_t kind = 0; kind < kinds_.size(); ++kind) kinds_[kind] += counts.of_kind(kind);
  }
  /// The last sweep's translations (kind 0) or turns (kind 1), over every shape type.
  [[nodiscard]] const MoveTally& kind_tally(std::size_t kind) const { return kinds_[kind]; }
  /// The mean over the shape types of the translation size (in mean bounding radii, kind 0) or
  /// of the turn size (radians, kind 1), as tuned now.
  [[nodiscard]] double mean_move_size(std::size_t kind) const { return moves_.mean(kind); }

  /// The move `d` of particle i, kept (and true) when its centre stays in its cell and it is
  /// proven apart from every image of every neighbour (in a soft sweep: when it adds no overlap).
  bool try_move(std::size_t i, const MoveDraw& d, Random&, Work& work) {
    Placement<double> trial = at_[i];
    Vec3<double> f = f_[i];
    if (d.kind == 0) {
      trial.translation += d.step;
      f += inverse_transpose_ * d.step;
    } else {
      trial = moved(at_[i], Vec3<double>::Zero(), d.step, 1.0);
    }
    if (!grid_.stays_home(i, f)) return false;
    const bool by_list = list_.covers(i, f);
    if (!(soft_ ? quick_.no_more_overlaps(i, trial, work) : free_of_neighbours(i, trial, work, by_list))) return false;
    if (!by_list) list_.kept_uncovered();
    at_[i] = trial;
    f_[i] = f;
    grid_.update(i, trial.translation, lattice_, sizes_.radius[i]);
    if (soft_ && quick_.overlapping(i)) quick_.moved(i);
    return true;
  }

 private:
  /// Whether no object can meet its own image: no lattice vector is shorter than the least
  /// width, and an object's image is then more than 2·radius + margin away.
  [[nodiscard]] bool wide_enough(const Mat3<double>& lattice) const {
    return PeriodicCell(lattice).widths().minCoeff() > side_;
  }

  /// Fractional coordinates into [0, 1), placements to match.
  void wrap_all() {
    for (std::size_t i = 0; i < n_; ++i) {
      for (int a = 0; a < 3; ++a) f_[i][a] -= std::floor(f_[i][a]);
      at_[i].translation = lattice_.transpose() * f_[i];
    }
  }
  void set_lattice(const Mat3<double>& lattice) {
    lattice_ = lattice;
    inverse_transpose_ = lattice_.inverse().transpose();
    for (std::size_t i = 0; i < n_; ++i) at_[i].translation = lattice_.transpose() * f_[i];
  }

  /// The grid of a lattice (PeriodicGrid::lay), with cells at least `side` and a pair's reach
  /// wide, shifted by a random fraction of a cell drawn from `rng` unless not `shifted`.
  void grid_for(const Mat3<double>& lattice, std::mt19937_64& rng, bool shifted = true, double side = 0) {
    grid_.lay(lattice, f_, std::max(side, side_), rng, shifted);
  }
  void pack_cells() { grid_.pack(at_, lattice_, sizes_.radius, sizes_.largest); }

  /// The cache key of j's image by s (each entry of s is within ±3: two wraps and a period).
  static long image_key(std::size_t j, const ImageShift& s) {
    return long(j) * 729 + (s[0] + 4) + 9 * (s[1] + 4) + 81 * (s[2] + 4);
  }

  /// Whether object i at `pi` is proven apart from object j's image at `pj`, with the pair's
  /// cached direction (kept by i) and, with `theirs`, j's towards i turned round. j's list is
  /// only read, which is safe while j is still and no other thread moves i's neighbours (a
  /// colour of the checkerboard, or one thread); a loop over every object on several threads
  /// passes `theirs` false.
  bool apart(std::size_t i, const Placement<double>& pi, std::size_t j, const ImageShift& s,
             const Placement<double>& pj, long& tests, bool theirs = true) {
    const double reach = sizes_.radius[i] + sizes_.radius[j] + margin_;
    if ((pj.translation - pi.translation).squaredNorm() > reach * reach) return true;
    ++tests;
    return parts_apart(packing_.shape(i), pi, packing_.shape(j), pj, margin_, axes_[i].axis(image_key(j, s), sweep_),
                       theirs ? axes_[j].find(image_key(i, ImageShift{-s[0], -s[1], -s[2]})) : nullptr);
  }

  /// apart's own bounding-sphere test of i at `centre` and j's image by s, made on j's centre
  /// alone (image_of's arithmetic), before j's placement is copied: most neighbours fail it.
  [[nodiscard]] bool spheres_meet(std::size_t i, const Vec3<double>& centre, std::size_t j, const ImageShift& s,
                                  const Mat3<double>& lattice, const std::vector<Placement<double>>& at) const {
    const Vec3<double> cj = at[j].translation + lattice.transpose() * Vec3<double>(s[0], s[1], s[2]);
    const double reach = sizes_.radius[i] + sizes_.radius[j] + margin_;
    return (cj - centre).squaredNorm() <= reach * reach;
  }

  /// The placement of j's image by s (relative to the kept fractional coordinates) in `lattice`.
  [[nodiscard]] Placement<double> image_of(std::size_t j, const ImageShift& s, const Mat3<double>& lattice,
                                           const std::vector<Placement<double>>& at) const {
    Placement<double> p = at[j];
    p.translation += lattice.transpose() * Vec3<double>(s[0], s[1], s[2]);
    return p;
  }

  /// Calls f(j, s) for each neighbour image whose bounding sphere may reach object i's at
  /// `centre`, by the cells within reach (PeriodicGrid::for_each_cell_within) and their packed
  /// centres (a test a little wider than the exact one, which f makes), in the order of
  /// for_each_neighbour; stops when f returns false. Each cell's members
  /// are first tested side by side without a branch: most are too far. With `stretch` > 1 and
  /// `margins` the reach is (r_i + r_j + margins·margin)·stretch: the pairs a strain of
  /// 1 − 1/stretch could bring within that many margins.
  template <class F>
  bool for_each_near(std::size_t i, const Vec3<double>& centre, std::vector<std::uint32_t>& near, F&& f,
                     double stretch = 1, double margins = 1) const {
    // Seen from i's wrap: the centre, shifted as the packed centres are.
    const Vec3<double> q = grid_.wrapped(i, centre, lattice_);
    const double reach_i = (sizes_.radius[i] + margins * margin_) * stretch + grid_.slack();
    const Vec3<double> fractional = inverse_transpose_ * centre;
    const double reach = reach_i + sizes_.largest * stretch + grid_.slack();
    return grid_.for_each_cell_within(
        i, lattice_, fractional, reach, [&](std::size_t c, const std::array<int, 3>& period) {
          const Vec3<double> o = lattice_.transpose() * Vec3<double>(period[0], period[1], period[2]) - q;
          const auto& members = grid_.members(c);
          const auto& packed = grid_.packed(c);
          near.resize(members.size());
          std::size_t hits = 0;
          for (std::size_t k = 0; k < members.size(); ++k) {
            const double far = reach_i + packed[k][3] * stretch;
            const double dx = packed[k][0] + o[0], dy = packed[k][1] + o[1], dz = packed[k][2] + o[2];
            near[hits] = std::uint32_t(k);
            hits += dx * dx + dy * dy + dz * dz > far * far ? 0 : 1;
          }
          for (std::size_t h = 0; h < hits; ++h) {
            const auto j = std::size_t(members[near[h]]);
            if (j == i) continue;  // itself, or its own image: the cell is wide enough (wide_enough)
            if (!f(j, grid_.shift_between(i, j, period))) return false;
          }
          return true;
        });
  }

  /// Whether the trial is proven apart from every image of every neighbour, by the neighbour
  /// list when `by_list`, else by the grid; the neighbour that blocked the particle's last
  /// rejected move is tried first.
  bool free_of_neighbours(std::size_t i, const Placement<double>& trial, Work& work, bool by_list = false) {
    const int first = blocker_[i].first;  // not a structured binding: lambdas capture it below
    const ImageShift first_shift = blocker_[i].second;
    const bool tried_first = first >= 0 && grid_.around(i, std::size_t(first));
    if (tried_first && !apart(i, trial, std::size_t(first), first_shift,
                              image_of(std::size_t(first), first_shift, lattice_, at_), work.counts.pair_tests))
      return false;
    const auto apart_from = [&](std::size_t j, const ImageShift& s) {
      if (tried_first && int(j) == first && s == first_shift) return true;
      if (!spheres_meet(i, trial.translation, j, s, lattice_, at_)) return true;  // the exact test
      if (apart(i, trial, j, s, image_of(j, s, lattice_, at_), work.counts.pair_tests)) return true;
      blocker_[i] = {int(j), s};
      return false;
    };
    return by_list ? list_.for_each(i, apart_from) : for_each_near(i, trial.translation, work.near, apart_from);
  }

  const Packing<Shape>& packing_;
  const NptOptions& options_;
  ThreadCrew& crew_;
  std::size_t n_;
  std::size_t types_;
  MoveSizes moves_;
  NptCellMoves<NptRun> cell_;
  NptEventChains<NptRun> chains_{*this};
  NptQuickCompression<NptRun> quick_{*this};
  Mat3<double> lattice_, inverse_transpose_;
  ParticleSizes sizes_;  ///< bounding radii, their largest and mean, the objects' volume
  double margin_ = 0, side_ = 0;
  NptNeighbours<NptRun> list_{*this};
  std::vector<Vec3<double>> f_;
  std::vector<Placement<double>> at_;
  std::vector<AxisCache> axes_;  ///< per particle
  /// Per particle, the neighbour image that blocked its last rejected move (tested first next time).
  std::vector<std::pair<int, ImageShift>> blocker_;
  PeriodicGrid grid_;
  std::vector<GridCell> colour_cells_;
  std::vector<Work> work_;
  long sweep_ = 0, pair_tests_ = 0;
  std::array<MoveTally, 2> kinds_{};  ///< the sweep's translations and turns
  bool soft_ = false;
  Work chain_work_;  ///< the event chains' counts of pair tests, and their scratch
};

/// The free-volume fit of density against density / pressure over the sweeps at pressure ≥ 100:
/// {intercept φ_J, slope d}, NaN when fewer than 10 sweeps qualify.
inline std::pair<double, double> jamming_fit(const std::vector<NptSweep>& sweeps) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  long n = 0;
  for (const auto& s : sweeps) {
    if (s.pressure < 100) continue;
    const double x = s.density / s.pressure, y = s.density;
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n < 10) return {nan, nan};
  const double det = double(n) * sxx - sx * sx;
  if (!(det > 0)) return {nan, nan};
  const double slope = (double(n) * sxy - sx * sy) / det;
  return {(sy - slope * sx) / double(n), -slope};
}

}  // namespace detail

namespace detail {

/// The pressure the run's packing holds after the sweep `info`. The scale distribution's range
/// follows the last measurement (ten times its 1 / s(0⁺), where the pairs' density is near its
/// value at 0), from 0.05 at first.
template <class Shape>
NptPressure measured_pressure(const Packing<Shape>& packing, const NptRun<Shape>& run, const NptSweep& info,
                              const std::vector<NptPressure>& before) {
  Packing<Shape> now = packing;
  now.set_placements(run.placements());
  now.set_periodic_cell(PeriodicCell(run.lattice()));
  double range = 0.05;
  if (!before.empty()) {
    const double s0 = 6 * (before.back().measured / before.back().density - 1);
    if (s0 > 0 && std::isfinite(s0)) range = std::clamp(10 / s0, 1e-9, 0.05);
  }
  const double measured = scale_histogram(now, range, 40).reduced_pressure();
  return {info.sweep, info.pressure, measured, info.density};
}

}  // namespace detail

/// Compresses the packing (its placements and its periodic cell change) by NPT hard-particle
/// Monte Carlo under the options' pressure schedule. Throws invalid_input for a packing that is
/// not periodic, a cell narrower than two of its largest objects, or objects not apart at the
/// start. `progress` is called after each sweep.
template <class Shape>
NptReport npt_compress(Packing<Shape>& packing, const NptOptions& options,
                       const std::function<void(const NptSweep&)>& progress = {}) {
  const detail::Stopwatch clock;
  options.validate();
  NptReport report;
  static_cast<void>(packing.require_periodic_cell("npt_compress"));  // before the empty case returns
  if (packing.empty()) return report;
  ThreadCrew crew(options.threads);
  detail::NptRun<Shape> run(packing, options, crew);
  report.density_before = run.density();
  long index = 0;
  for (double step = options.quick_step;
       index < options.quick_sweeps && step >= options.quick_min_step && run.density() < options.quick_density;) {
    if (clock.seconds() > options.seconds) {
      report.stopped = NptStop::time;
      break;
    }
    const detail::QuickStep quick = run.compress_step(step, index, options.quick_relax);
    index += quick.sweeps;
    step = quick.kept ? std::min(1.5 * step, 0.05) : 0.5 * step;
    ++report.quick_steps;
    report.quick_kept += quick.kept ? 1 : 0;
    const NptSweep info{index, std::numeric_limits<double>::infinity(), run.density(), 0.0, 0.0, clock.seconds()};
    report.quick.push_back(info);
    if (progress) progress(info);
  }
  report.density_after_quick = run.density();
  const Schedule pressures = options.pressure_schedule();
  for (long sweep = 0; sweep < options.sweeps && report.stopped != NptStop::time; ++sweep) {
    if (clock.seconds() > options.seconds) {
      report.stopped = NptStop::time;
      break;
    }
    const double pressure = pressures.at(sweep);
    const MoveTally moves = run.sweep(index + sweep, pressure);
    report.tried += moves.tried;
    report.kept += moves.kept;
    report.final_pressure = pressure;
    NptSweep info{index + sweep + 1, pressure, run.density(), moves.acceptance(), run.cell_counts().acceptance(),
                  clock.seconds()};
    info.translation_acceptance = run.kind_tally(0).acceptance();
    info.turn_acceptance = run.kind_tally(1).acceptance();
    info.translation_size = run.mean_move_size(0);
    info.turn_size = run.mean_move_size(1);
    report.sweeps.push_back(info);
    if (options.measure_every > 0 && (sweep + 1) % options.measure_every == 0)
      report.pressures.push_back(detail::measured_pressure(packing, run, info, report.pressures));
    if (progress) progress(info);
  }
  report.density_before_squeeze = run.density();
  if (options.squeeze) run.squeeze();
  report.density_after = run.density();
  std::tie(report.extrapolated_density, report.extrapolation_slope) = detail::jamming_fit(report.sweeps);
  report.cell_tried = run.cell_counts().tried;
  report.cell_kept = run.cell_counts().kept;
  report.pair_tests = run.pair_tests();
  report.chains = run.chain_counts();
  // Cell moves within the strain bound, and those decided by the budgets, were proven by an
  // argument rather than by testing each pair: the packing goes back only when the test agrees.
  if (!run.every_pair_apart())
    throw std::logic_error("phipack: npt_compress ended with objects " + std::to_string(run.blocking().first) +
                           " and " + std::to_string(run.blocking().second) +
                           " not proven apart; the packing is left as it was given (a bug: please report it)");
  packing.set_placements(run.placements());
  packing.set_periodic_cell(PeriodicCell(run.lattice()));
  report.seconds = clock.seconds();
  return report;
}

}  // namespace phipack
