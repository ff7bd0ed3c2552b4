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
// The stages are members of detail::NptRun: the cell grid of a lattice (grid_for), a sweep
// colour by colour (sweep) and one cell's moves (sweep_cell), a particle's trial (trial_move,
// free_of_neighbours), a cell move (cell_move, trial_lattice, all_apart), the tuning of move
// sizes (MoveSizes), and the last isotropic squeeze (squeeze).
#pragma once

#include "phipack/compact/compaction_scene.hpp"
#include "phipack/compact/event_chain.hpp"
#include "phipack/compact/monte_carlo.hpp"
#include "phipack/compact/move_sizes.hpp"
#include "phipack/core/random.hpp"
#include "phipack/core/rotation.hpp"
#include "phipack/core/thread_crew.hpp"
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

/// The options of npt_compress. Pressures are reduced: βP·v̄, v̄ the mean particle volume.
struct NptOptions {
  // The pressure schedule of the NPT sweeps that follow the quick compression: they start from a
  // dense state, so from a pressure that holds it (a pressure near 1 would melt it again).
  double start_pressure = 100;    ///< at the first NPT sweep (default 100)
  double ramp_pressure = 1000;    ///< reached after ramp_sweeps (default 1000)
  long ramp_sweeps = 1000;        ///< the first, geometric ramp (default 1000 sweeps)
  double final_pressure = 1e6;    ///< reached at the last sweep, geometrically from ramp_pressure (default 1e6: jammed)
  long sweeps = 40000;            ///< NPT sweeps in all, the ramp's included (default 40 000)
  double acceptance = 0.3;        ///< the acceptance particle moves are tuned to (default 0.3)
  double cell_acceptance = 0.25;  ///< the acceptance cell moves are tuned to (default 0.25)
  int cell_moves = 10;            ///< cell moves tried after each sweep (default 10)
  bool shear = true;              ///< whether cell moves include shears (default true)
  /// After each sweep, compress isotropically by greedy_share of the proven strain bound (when
  /// the pressure favours it): far faster than random cell moves, which the closest pair limits.
  bool greedy = true;         ///< (default true)
  double greedy_share = 0.9;  ///< in (0, 1) (default 0.9)
  /// Quick compression first (HOOMD-blue's QuickCompress, made a jamming protocol): the volume
  /// shrunk by a share, overlaps removed by soft sweeps, the share grown by half after a step
  /// that held and halved after one that did not, until it is below quick_min_step or
  /// quick_sweeps have been spent. 0 quick_sweeps: none.
  long quick_sweeps = 40000;
  double quick_step = 0.02;      ///< the first share of the volume (default 2 %)
  double quick_min_step = 1e-5;  ///< the share below which it stops (default 0.001 %)
  long quick_relax = 100;        ///< soft sweeps a step may take (default 100)
  double quick_density = 1;      ///< quick compression stops at this density (default 1: none)
  bool squeeze = true;           ///< end with the largest isotropic compression that stays apart (default true)
  /// Every this many NPT sweeps, the pressure the packing holds is measured by the scale
  /// distribution (scale_histogram) into NptReport::pressures; 0 (default): never. It reads the
  /// state only: the run is the same with or without it.
  long measure_every = 0;
  /// Event chains after each NPT sweep's particle moves (compact/event_chain.hpp): a random
  /// object travels along a random direction, handing the rest of the travel on to each object
  /// it meets, chain_length mean radii in all. Collective and never rejected, where a particle
  /// move waits for its closest neighbour. Counts and the pressure they measure go to
  /// NptReport::chains. 0 (default): none.
  long chains = 0;
  double chain_length = 2;  ///< each chain's travel, mean radii (default 2)
  /// The gap every pair of images keeps; 0 (default): 1e-7 of the mean bounding radius.
  double margin = 0;
  double seconds = std::numeric_limits<double>::infinity();  ///< wall-time limit (default none)
  int threads = 1;                                           ///< the result does not depend on it (default 1)
  std::uint64_t seed = 1;                                    ///< the result is a function of the seed

  /// Throws invalid_input naming the first bad field.
  void validate() const {
    const std::string who = "phipack: npt_compress: ";
    const auto positive = [&](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v)) throw invalid_input(who + name + " must be finite and > 0");
    };
    positive(start_pressure, "start_pressure");
    positive(ramp_pressure, "ramp_pressure");
    positive(final_pressure, "final_pressure");
    if (ramp_sweeps < 0) throw invalid_input(who + "ramp_sweeps must be ≥ 0");
    if (sweeps < 0) throw invalid_input(who + "sweeps must be ≥ 0");
    if (!(acceptance > 0 && acceptance < 1)) throw invalid_input(who + "acceptance must lie in (0, 1)");
    if (!(cell_acceptance > 0 && cell_acceptance < 1)) throw invalid_input(who + "cell_acceptance must lie in (0, 1)");
    if (cell_moves < 0) throw invalid_input(who + "cell_moves must be ≥ 0");
    if (quick_sweeps < 0) throw invalid_input(who + "quick_sweeps must be ≥ 0");
    if (!(quick_step > 0 && quick_step <= 0.5)) throw invalid_input(who + "quick_step must lie in (0, 0.5]");
    if (!(quick_min_step > 0 && quick_min_step <= quick_step))
      throw invalid_input(who + "quick_min_step must lie in (0, quick_step]");
    if (quick_relax < 1) throw invalid_input(who + "quick_relax must be ≥ 1");
    if (!(quick_density > 0) || !std::isfinite(quick_density))
      throw invalid_input(who + "quick_density must be finite and > 0");
    if (!(greedy_share > 0 && greedy_share < 1)) throw invalid_input(who + "greedy_share must lie in (0, 1)");
    if (!(margin >= 0) || !std::isfinite(margin)) throw invalid_input(who + "margin must be finite and ≥ 0");
    if (!(seconds >= 0)) throw invalid_input(who + "seconds must be ≥ 0");
    if (threads < 1) throw invalid_input(who + "threads must be ≥ 1");
    if (measure_every < 0) throw invalid_input(who + "measure_every must be ≥ 0");
    if (chains < 0) throw invalid_input(who + "chains must be ≥ 0");
    positive(chain_length, "chain_length");
  }

  /// The reduced pressure of sweep k (0-based): geometric from start to ramp over ramp_sweeps,
  /// then geometric from ramp to final over the rest.
  [[nodiscard]] double pressure(long k) const {
    const auto geometric = [](double from, double to, double t) { return from * std::pow(to / from, t); };
    if (k < ramp_sweeps) return geometric(start_pressure, ramp_pressure, double(k) / double(ramp_sweeps));
    const long rest = sweeps - ramp_sweeps;
    if (rest <= 1) return ramp_pressure;
    return geometric(ramp_pressure, final_pressure, double(k - ramp_sweeps) / double(rest - 1));
  }

  /// The slow ramp (phipack-jam's defaults): quick compression only into the fluid (0.55), then
  /// βP·v̄ held under 200 for 40 000 sweeps, where the fluid still rearranges, before the climb to
  /// 10⁶ over 40 000 more. Denser than the defaults, which jam in quick compression: octahedra
  /// 0.687 against 0.661, dodecahedra 0.695, icosahedra 0.686 (N = 1000; docs/compaction.md).
  [[nodiscard]] static NptOptions slow_ramp() {
    NptOptions o;
    o.quick_density = 0.55;
    o.start_pressure = 20;
    o.ramp_pressure = 200;
    o.ramp_sweeps = 40000;
    o.sweeps = 80000;
    return o;
  }
};

struct NptSweep {
  long sweep = 0;
  double pressure = 0;         ///< reduced, βP·v̄
  double density = 0;          ///< after the sweep's cell moves
  double acceptance = 0;       ///< particle moves kept / tried in this sweep
  double cell_acceptance = 0;  ///< cell moves kept / tried, over the run so far
  double seconds = 0;          ///< since the compression began
};

/// The pressure a packing holds, measured after an NPT sweep, beside the one imposed.
struct NptPressure {
  long sweep = 0;       ///< numbered as NptSweep::sweep (quick compression's sweeps first)
  double imposed = 0;   ///< βP·v̄ of the sweep
  double measured = 0;  ///< βP·v̄ by the scale distribution
  double density = 0;
};

enum class NptStop { sweeps, time };

struct NptReport {
  double density_before = 0, density_after = 0;
  double density_before_squeeze = 0;  ///< density_after less the squeeze's gain
  /// The jamming density extrapolated from the sweeps at pressures of at least 100: the
  /// intercept of density against density / pressure (the free-volume equation of state
  /// βP·v̄ = d·φ / (φ_J − φ)), and its slope d. NaN when fewer than 10 sweeps qualify.
  double extrapolated_density = std::numeric_limits<double>::quiet_NaN();
  double extrapolation_slope = std::numeric_limits<double>::quiet_NaN();
  double final_pressure = 0;
  std::vector<NptSweep> sweeps;        ///< the NPT sweeps
  std::vector<NptSweep> quick;         ///< after each quick-compression step (pressure infinite)
  std::vector<NptPressure> pressures;  ///< every measure_every sweeps
  long quick_steps = 0, quick_kept = 0;
  double density_after_quick = 0;
  long tried = 0, kept = 0, cell_tried = 0, cell_kept = 0, pair_tests = 0;
  /// The event chains' counts; at a fixed density (no cell moves) βP·v̄ is
  /// density_after · chains.pressure_over_density().
  ChainCounts chains;
  double seconds = 0;
  NptStop stopped = NptStop::sweeps;
};

namespace detail {

/// What one quick-compression step did.
struct QuickStep {
  bool kept = false;  ///< every overlap was removed: the smaller volume stands
  long sweeps = 0;    ///< the soft sweeps it took
};

/// One NPT compression over the packing's objects in its periodic cell.
///
/// Positions are kept as fractional coordinates f (in [0, 1) at the start of each sweep), so a
/// cell move scales the centres with the cell without touching them. The cell grid divides the
/// fractional cube into n_a slabs along each lattice vector, each at least 2·(largest radius) +
/// margin wide, so every image within reach of a particle lies in its own or the 26 cells around
/// it, counted with wrap-around (with n_a ≤ 2 one cell is visited as several, with different
/// image shifts, which is what it is). n_a is even or 1, so a checkerboard of 8 colours has no
/// two cells of one colour side by side, across the wrap as well.
template <class Shape>
class NptRun {
 public:
  NptRun(const Packing<Shape>& packing, const NptOptions& options, ThreadCrew& crew)
      : packing_(packing),
        options_(options),
        crew_(crew),
        n_(packing.size()),
        types_(shape_types(packing)),
        // Translations are in mean radii, turns in radians; both start at 0.05 and stay below 1.
        moves_(types_, {0.05, 0.05}, {1.0, 1.0}, options.acceptance),
        // Cell moves are ten a sweep against one per particle: tuned after every 10 of a kind, from 1 %.
        cell_sizes_(1, {0.01, 0.01, 0.01}, {0.1, 0.1, 0.1}, options.cell_acceptance, 10) {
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
    trial_at_.resize(n_);
    if (!all_apart(lattice_))
      throw invalid_input("phipack: npt_compress needs a packing whose objects are apart (by the margin, " +
                          std::to_string(margin_) + ") from every image of every other; objects " +
                          std::to_string(blocking_.first) + " and " + std::to_string(blocking_.second) + " are not");
  }

  [[nodiscard]] double density() const { return sizes_.volume / std::abs(lattice_.determinant()); }
  [[nodiscard]] const Mat3<double>& lattice() const { return lattice_; }
  [[nodiscard]] long pair_tests() const { return pair_tests_; }
  [[nodiscard]] const ChainCounts& chain_counts() const { return chain_counts_; }
  [[nodiscard]] const MoveTally& cell_counts() const { return cell_moves_; }

  /// The placements, centres wrapped into the cell.
  [[nodiscard]] std::vector<Placement<double>> placements() const { return at_; }

  /// Whether every pair of images is proven apart at the present lattice by testing each (no
  /// strain bound, no budgets); if not, `blocking()` names a pair that is not.
  [[nodiscard]] bool every_pair_apart() {
    budgets_valid_ = false;
    return all_apart(lattice_);
  }
  [[nodiscard]] std::pair<int, int> blocking() const { return blocking_; }

  /// One sweep at reduced pressure `pressure`: a move per particle, then the cell moves.
  /// Returns the particle moves.
  MoveTally sweep(long index, double pressure) {
    const auto moves = particle_sweep(index, false);
    if (options_.chains > 0) event_chains(index);
    strain_bound_ = options_.cell_moves > 0 ? strain_bound(0.05) : 0.0;
    if (options_.greedy) greedy_compression(pressure);
    std::mt19937_64 rng(options_.seed ^ (0x94d049bb133111ebULL * std::uint64_t(index + 1)));
    for (int m = 0; m < options_.cell_moves; ++m) cell_move(pressure, rng);
    budgets_valid_ = false;  // the particles move next
    cell_sizes_.tune();
    return moves;
  }

  /// One quick-compression step: the volume shrunk by the share `step` (centres with it), then
  /// sweeps under the soft rule — a move is kept when the particle overlaps no more neighbours
  /// than before — until no pair of images overlaps, at most `relax` sweeps (numbered from
  /// `index`). Kept if the overlaps were all removed, undone otherwise.
  QuickStep compress_step(double step, long index, long relax) {
    wrap_all();
    saved_f_ = f_;
    saved_at_ = at_;
    const Mat3<double> saved_lattice = lattice_;
    const Mat3<double> trial = std::cbrt(1 - step) * lattice_;
    if (!wide_enough(trial)) return {false, 0};
    set_lattice(trial);
    for (long k = 0; k < relax; ++k) {
      if (mark_overlapping(k == 0) == 0) return {true, k};
      particle_sweep(index + k, true);
    }
    if (mark_overlapping(relax == 0) == 0) return {true, relax};
    f_ = saved_f_;
    at_ = saved_at_;
    set_lattice(saved_lattice);
    return {false, relax};
  }

  /// One move per particle, cell by cell, colour by colour; `soft` keeps moves that do not add
  /// overlaps (quick compression) rather than only those free of them.
  MoveTally particle_sweep(long index, bool soft) {
    soft_ = soft;
    sweep_ = index;
    std::mt19937_64 master(options_.seed ^ (0x9e3779b97f4a7c15ULL * std::uint64_t(index + 1)));
    wrap_all();
    grid_for(lattice_, master);
    pack_cells();
    sweep_seed_ = master();
    MoveTally moves;
    for (int colour = 0; colour < 8; ++colour) {
      colour_cells_.clear();
      for (long z = (colour >> 2) & 1; z < counts_[2]; z += 2)
        for (long y = (colour >> 1) & 1; y < counts_[1]; y += 2)
          for (long x = colour & 1; x < counts_[0]; x += 2)
            if (!cells_[cell_index({x, y, z})].empty()) colour_cells_.push_back({x, y, z});
      work_.resize(std::size_t(crew_.size()));
      for (auto& w : work_) w.counts.reset(types_, 2);
      // In ranges: colour after colour, a thread moves the particles of the same slab of cells.
      crew_.for_each_in_ranges(colour_cells_.size(), [&](std::size_t m, int worker) {
        sweep_cell(colour_cells_[m], work_[std::size_t(worker)]);
      });
      for (const auto& w : work_) {
        pair_tests_ += w.counts.pair_tests;
        moves_.count(w.counts);
        moves += w.counts.total();
      }
    }
    moves_.tune();
    return moves;
  }

  /// The sweep's event chains, one after another from the sweep's own stream, on a grid whose
  /// cells are wider than a pair's reach by a stretch's search range: every object a stretch
  /// can meet then lies in the 27 cells around the mover's.
  void event_chains(long index) {
    sweep_ = index;
    wrap_all();
    std::mt19937_64 rng(options_.seed ^ (0xd6e8feb86659fd93ULL * std::uint64_t(index + 1)));
    grid_for(lattice_, rng, true, side_ + std::min(options_.chain_length, 0.1) * sizes_.mean);
    pack_cells();
    const Vec3<double> widths = PeriodicCell(lattice_).widths();
    double range = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < 3; ++a)
      range = std::min(range, widths[long(a)] / double(counts_[a]) - side_ - 3 * margin_ - packed_slack_);
    if (!(range > 0)) return;  // a cell barely wider than two objects: no room to search ahead
    std::normal_distribution<double> gauss;
    for (long c = 0; c < options_.chains; ++c) {
      const auto i = std::min(n_ - 1, std::size_t(unit_uniform(rng) * double(n_)));
      Vec3<double> e;
      for (int a = 0; a < 3; ++a) e[a] = gauss(rng);  // in order: a call's arguments have none
      if (!(e.norm() > 0)) continue;
      run_chain(i, e.normalized(), options_.chain_length * sizes_.mean, range);
    }
    pair_tests_ += chain_work_.counts.pair_tests;
    chain_work_.counts.pair_tests = 0;
  }

  /// The largest isotropic compression, by bisection on the scale, at which every pair of
  /// images is still proven apart. Returns the density gained.
  double squeeze() {
    const double before = density();
    wrap_all();
    double lo = 1, hi = 0.9;  // lo: known to hold; hi: to try
    for (int step = 0; step < 40 && lo - hi > 1e-9; ++step) {
      const Mat3<double> trial = hi * lattice_;
      if (wide_enough(trial) && all_apart(trial))
        lo = hi, hi = std::max(0.5, hi - 2 * (1 - hi));  // it held: try further
      else
        hi = 0.5 * (lo + hi);
      if (lo == hi) break;
    }
    if (lo < 1) set_lattice(lo * lattice_);
    return density() - before;
  }

 private:
  struct alignas(64) Work {
    MoveCounters counts;              ///< per (type, kind), and the pair tests
    std::vector<int> order;           ///< scratch: a cell's members in the order they move
    std::vector<std::uint32_t> near;  ///< scratch: a cell's members whose spheres reach a trial's
    double bound = 0;                 ///< strain_bound's least so far, on this thread
  };
  using Cell = std::array<long, 3>;

  /// One chain from object i along the unit direction e, `length` in all, in stretches of at
  /// most `range`. Each stretch ends where the mover meets another (which moves on) or at its
  /// range; its end is proven free of every neighbour before it is taken, and halved up to four
  /// times when the proof fails (then the chain ends).
  void run_chain(std::size_t i, const Vec3<double>& e, double length, double range) {
    ++chain_counts_.chains;
    double left = length;
    long standstill = 0;  // lifts without travel in a row: a ring of touching images ends the chain
    // The object that handed the chain on lies behind the mover, which moves away from it along
    // e (their gap never shrinks again: it is convex in the travel): not a candidate until the
    // next hand-on.
    Event behind{0.0, -1, {0, 0, 0}};
    while (left > 1e-12 * length && standstill < long(n_)) {
      const Event ev = next_event(i, e, std::min(left, range), behind);
      double step = ev.travel;
      Placement<double> trial = at_[i];
      trial.translation += step * e;
      bool whole = true;
      for (int k = 0; step > 0 && !free_of_neighbours(i, trial, chain_work_); ++k) {
        ++chain_counts_.shortened;
        whole = false;
        step = k < 4 ? 0.5 * step : 0.0;
        trial.translation = at_[i].translation + step * e;
      }
      ++chain_counts_.events;
      if (!whole && step == 0) return;
      if (step > 0) {
        at_[i] = trial;
        f_[i] += inverse_transpose_ * (step * e);
        rehome(i);
      }
      left -= step;
      chain_counts_.travel += step;
      standstill = step > 0 ? 0 : standstill + 1;
      if (whole && ev.met >= 0) {
        const Placement<double> pj = image_of(std::size_t(ev.met), ev.shift, lattice_, at_);
        chain_counts_.lifted += (pj.translation - at_[i].translation).dot(e);
        ++chain_counts_.lifts;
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
    const Vec3<double> q =
        at_[i].translation + lattice_.transpose() * Vec3<double>(wrap_[i][0], wrap_[i][1], wrap_[i][2]);
    for_each_cell_around(i, [&](std::size_t c, const std::array<int, 3>& period) {
      const Vec3<double> o = lattice_.transpose() * Vec3<double>(period[0], period[1], period[2]) - q;
      const auto& members = cells_[c];
      const auto& packed = packed_[c];
      for (std::size_t k = 0; k < members.size(); ++k) {
        const auto j = std::size_t(members[k]);
        if (j == i) continue;  // its own image moves with it
        if (int(j) == behind.met && shift_between(i, j, period) == behind.shift) continue;
        const Vec3<double> r(packed[k][0] + o[0], packed[k][1] + o[1], packed[k][2] + o[2]);
        const double entry = detail::sphere_entry(r, e, sizes_.radius[i] + packed[k][3] + 3 * margin_ + packed_slack_);
        if (entry < limit) candidates_.push_back({entry, int(j), shift_between(i, j, period)});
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
      const double t = detail::first_contact(packing_.shape(i), at_[i], packing_.shape(j),
                                             image_of(j, c.shift, lattice_, at_), e, margin_, best.travel, met);
      if (t < best.travel) best = {t, met ? c.met : -1, c.shift};
    }
    return best;
  }

  /// Object i back in the cell its fractional centre now lies in (a chain moves it across cells).
  void rehome(std::size_t i) {
    Cell h{};
    std::array<int, 3> w{};
    for (std::size_t a = 0; a < 3; ++a) {
      double g = f_[i][long(a)] + shift_[long(a)];
      w[a] = -int(std::floor(g));
      g += w[a];
      h[a] = std::clamp(long(std::floor(g * double(counts_[a]))), 0L, counts_[a] - 1);
    }
    if (h != home_[i] || w != wrap_[i]) {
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
      packed_[to].push_back(packed_centre(i, at_[i].translation));
      return;
    }
    packed_[cell_index(h)][slot_[i]] = packed_centre(i, at_[i].translation);
  }

  /// 1 + the largest shape index used.
  static std::size_t shape_types(const Packing<Shape>& packing) {
    std::size_t types = 1;
    for (std::size_t i = 0; i < packing.size(); ++i) types = std::max(types, std::size_t(packing.shape_index(i)) + 1);
    return types;
  }
  [[nodiscard]] std::size_t cell_index(const Cell& c) const {
    return std::size_t((c[2] * counts_[1] + c[1]) * counts_[0] + c[0]);
  }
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

  /// The grid of a lattice, shifted by a random fraction of a cell (none without a stream), every
  /// particle in its cell; `wrap_` is the whole-cell shift that puts f + shift in [0, 1).
  void grid_for(const Mat3<double>& lattice, std::mt19937_64& rng, bool shifted = true, double side = 0) {
    const Vec3<double> w = PeriodicCell(lattice).widths();
    for (int a = 0; a < 3; ++a) {
      long n = std::max(1L, long(std::floor(w[a] / std::max(side, side_))));
      // Even (or 1): the checkerboard's two colours along the axis alternate across the wrap too.
      // Odd counts with a third colour for the last slab were measured (docs/compaction.md).
      if (n > 1 && n % 2 == 1) --n;
      counts_[std::size_t(a)] = n;
      shift_[a] = shifted ? unit_uniform(rng) / double(n) : 0.0;
    }
    cells_.resize(std::size_t(counts_[0] * counts_[1] * counts_[2]));
    for (auto& c : cells_) c.clear();
    home_.resize(n_);
    wrap_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (int a = 0; a < 3; ++a) {
        double g = f_[i][a] + shift_[a];
        wrap_[i][std::size_t(a)] = -int(std::floor(g));
        g += wrap_[i][std::size_t(a)];
        home_[i][std::size_t(a)] =
            std::clamp(long(std::floor(g * double(counts_[std::size_t(a)]))), 0L, counts_[std::size_t(a)] - 1);
      }
      cells_[cell_index(home_[i])].push_back(int(i));
    }
  }

  /// g(c, period) for each of the 27 cells around i's, c wrapped into the grid and `period` the
  /// whole cells of the wrap (so j in c is seen by i through the image shift wrap_j − wrap_i +
  /// period). Stops when g is false; returns whether it never was.
  template <class G>
  bool for_each_cell_around(std::size_t i, G&& g) const {
    const Cell& h = home_[i];
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          Cell c{h[0] + dx, h[1] + dy, h[2] + dz};
          std::array<int, 3> period{};
          for (std::size_t a = 0; a < 3; ++a) {
            period[a] = c[a] < 0 ? -1 : (c[a] >= counts_[a] ? 1 : 0);
            c[a] -= period[a] * counts_[a];
          }
          if (!g(cell_index(c), period)) return false;
        }
    return true;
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
        if (jj == i) continue;  // itself, or its own image: the cell is wide enough (wide_enough)
        if (!f(jj, shift_between(i, jj, period))) return false;
      }
      return true;
    });
  }

  /// Each cell's members' centres shifted by their whole-cell wraps, and their radii, side by
  /// side in the members' order: the sphere test of the neighbour loop reads them in one stream
  /// instead of gathering every neighbour's placement.
  void pack_cells() {
    packed_.resize(cells_.size());
    slot_.resize(n_);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      packed_[c].clear();
      for (int j : cells_[c]) {
        const auto jj = std::size_t(j);
        slot_[jj] = packed_[c].size();
        packed_[c].push_back(packed_centre(jj, at_[jj].translation));
      }
    }
    // Far beyond the round-off of either way of computing an image's centre: the packed test only
    // skips a neighbour that the exact sphere test would skip too.
    packed_slack_ = 1e-9 * (lattice_.rowwise().norm().sum() + sizes_.largest);
  }
  [[nodiscard]] Eigen::Vector4d packed_centre(std::size_t j, const Vec3<double>& centre) const {
    const Vec3<double> u = centre + lattice_.transpose() * Vec3<double>(wrap_[j][0], wrap_[j][1], wrap_[j][2]);
    return {u[0], u[1], u[2], sizes_.radius[j]};
  }

  /// The cache key of j's image by s (each entry of s is within ±3: two wraps and a period).
  static long image_key(std::size_t j, const ImageShift& s) {
    return long(j) * 729 + (s[0] + 4) + 9 * (s[1] + 4) + 81 * (s[2] + 4);
  }

  /// Whether object i at `pi` is proven apart from object j's image at `pj`, with the pair's
  /// cached direction (kept by i).
  bool apart(std::size_t i, const Placement<double>& pi, std::size_t j, const ImageShift& s,
             const Placement<double>& pj, long& tests) {
    const double reach = sizes_.radius[i] + sizes_.radius[j] + margin_;
    if ((pj.translation - pi.translation).squaredNorm() > reach * reach) return true;
    ++tests;
    return parts_apart(packing_.shape(i), pi, packing_.shape(j), pj, margin_, axes_[i].axis(image_key(j, s), sweep_));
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

  /// One cell's moves, in an order drawn from the cell's own stream.
  void sweep_cell(const Cell& c, Work& work) {
    const auto& members = cells_[cell_index(c)];
    SplitMix64 rng(sweep_seed_ ^ (0xbf58476d1ce4e5b9ULL * std::uint64_t(cell_index(c) + 1)));
    std::normal_distribution<double> gauss;
    auto& order = work.order;
    order.assign(members.begin(), members.end());
    std::shuffle(order.begin(), order.end(), rng);
    for (int id : order) {
      // In a soft sweep an overlapping particle has several tries: it is where the rest waits.
      for (int t = 0, tries = soft_ && overlapping_[std::size_t(id)] ? 8 : 1; t < tries; ++t)
        move_one(id, rng, gauss, work);
    }
  }

  /// One trial move of particle `id`, kept by the sweep's rule.
  void move_one(int id, SplitMix64& rng, std::normal_distribution<double>& gauss, Work& work) {
    const auto i = std::size_t(id);
    const auto type = std::size_t(packing_.shape_index(i));
    const int kind = unit_uniform(rng) < 0.5 ? 0 : 1;
    const auto [trial, f] = trial_move(i, kind, rng, gauss);
    work.counts.trial(type, std::size_t(kind));
    if (!stays_home(i, f) || !(soft_ ? no_more_overlaps(i, trial, work) : free_of_neighbours(i, trial, work))) return;
    at_[i] = trial;
    f_[i] = f;
    packed_[cell_index(home_[i])][slot_[i]] = packed_centre(i, trial.translation);
    if (soft_ && overlapping_[i]) moved_[i] = 1;
    work.counts.keep(type, std::size_t(kind));
  }

  /// A translation uniform in the cube of the type's move size (times the mean radius), or a
  /// turn about a uniform axis by an angle uniform up to its turn size; and its fractional centre.
  std::pair<Placement<double>, Vec3<double>> trial_move(std::size_t i, int kind, SplitMix64& rng,
                                                        std::normal_distribution<double>& gauss) const {
    const auto type = std::size_t(packing_.shape_index(i));
    Placement<double> trial = at_[i];
    Vec3<double> f = f_[i];
    if (kind == 0) {
      Vec3<double> d;
      for (int a = 0; a < 3; ++a) d[a] = moves_.size(type, 0) * sizes_.mean * (2 * unit_uniform(rng) - 1);
      trial.translation += d;
      f += inverse_transpose_ * d;
    } else {
      Vec3<double> w;
      for (int a = 0; a < 3; ++a) w[a] = gauss(rng);  // in order: a call's arguments have none
      w *= moves_.size(type, 1) * unit_uniform(rng) / std::max(w.norm(), 1e-300);
      trial = moved(at_[i], Vec3<double>::Zero(), w, 1.0);
    }
    return {trial, f};
  }

  /// Whether the fractional centre stays in its cell (another thread may be moving the particles
  /// two cells away).
  [[nodiscard]] bool stays_home(std::size_t i, const Vec3<double>& f) const {
    for (int a = 0; a < 3; ++a) {
      const double g = (f[a] + shift_[a] + wrap_[i][std::size_t(a)]) * double(counts_[std::size_t(a)]);
      const auto along = double(home_[i][std::size_t(a)]);
      if (g < along || g >= along + 1) return false;
    }
    return true;
  }

  /// Calls f(j, s) for each neighbour image whose bounding sphere may reach object i's at
  /// `centre`, by the cells' packed centres (a test a little wider than the exact one, which f
  /// makes), in the order of for_each_neighbour; stops when f returns false. Each cell's members
  /// are first tested side by side without a branch: most are too far. With `stretch` > 1 and
  /// `margins` the reach is (r_i + r_j + margins·margin)·stretch: the pairs a strain of
  /// 1 − 1/stretch could bring within that many margins.
  template <class F>
  bool for_each_near(std::size_t i, const Vec3<double>& centre, std::vector<std::uint32_t>& near, F&& f,
                     double stretch = 1, double margins = 1) const {
    // Seen from i's wrap: the centre, shifted as the packed centres are.
    const Vec3<double> q = centre + lattice_.transpose() * Vec3<double>(wrap_[i][0], wrap_[i][1], wrap_[i][2]);
    const double reach_i = (sizes_.radius[i] + margins * margin_) * stretch + packed_slack_;
    return for_each_cell_around(i, [&](std::size_t c, const std::array<int, 3>& period) {
      const Vec3<double> o = lattice_.transpose() * Vec3<double>(period[0], period[1], period[2]) - q;
      const auto& members = cells_[c];
      const auto& packed = packed_[c];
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
        if (!f(j, shift_between(i, j, period))) return false;
      }
      return true;
    });
  }

  /// Whether the trial is proven apart from every image of every neighbour; the neighbour that
  /// blocked the particle's last rejected move is tried first.
  bool free_of_neighbours(std::size_t i, const Placement<double>& trial, Work& work) {
    const int first = blocker_[i].first;  // not a structured binding: lambdas capture it below
    const ImageShift first_shift = blocker_[i].second;
    const bool tried_first = first >= 0 && around(i, std::size_t(first));
    if (tried_first && !apart(i, trial, std::size_t(first), first_shift,
                              image_of(std::size_t(first), first_shift, lattice_, at_), work.counts.pair_tests))
      return false;
    return for_each_near(i, trial.translation, work.near, [&](std::size_t j, const ImageShift& s) {
      if (tried_first && int(j) == first && s == first_shift) return true;
      if (!spheres_meet(i, trial.translation, j, s, lattice_, at_)) return true;  // the exact test
      if (apart(i, trial, j, s, image_of(j, s, lattice_, at_), work.counts.pair_tests)) return true;
      blocker_[i] = {int(j), s};
      return false;
    });
  }

  /// Whether j's cell is one of the 27 around i's (cyclically): only those are still while i
  /// moves, since another thread may be moving the particles two cells away.
  [[nodiscard]] bool around(std::size_t i, std::size_t j) const {
    for (std::size_t a = 0; a < 3; ++a) {
      const long d = std::abs(home_[i][a] - home_[j][a]);
      if (std::min(d, counts_[a] - d) > 1) return false;
    }
    return true;
  }

  /// The neighbour images object i at p is not proven apart from: how many (counted up to
  /// limit + 1) and the sum of their centres' distances from p.
  std::pair<int, double> overlaps(std::size_t i, const Placement<double>& p, int limit, Work& work) {
    int count = 0;
    double distance = 0;
    for_each_near(i, p.translation, work.near, [&](std::size_t j, const ImageShift& s) {
      if (!spheres_meet(i, p.translation, j, s, lattice_, at_)) return true;
      const Placement<double> pj = image_of(j, s, lattice_, at_);
      if (!apart(i, p, j, s, pj, work.counts.pair_tests)) {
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
    grid_for(lattice_, none, false);
    pack_cells();
    if (all || overlapping_.size() != n_) {
      recheck_.resize(n_);
      for (std::size_t i = 0; i < n_; ++i) recheck_[i] = i;
    } else {
      std::vector<char> check(overlapping_);
      std::vector<std::uint32_t> near;
      for (std::size_t i = 0; i < n_; ++i)
        if (moved_[i])
          for_each_near(i, at_[i].translation, near, [&](std::size_t j, const ImageShift& s) {
            if (spheres_meet(i, at_[i].translation, j, s, lattice_, at_)) check[j] = 1;
            return true;
          });
      recheck_.clear();
      for (std::size_t i = 0; i < n_; ++i)
        if (check[i]) recheck_.push_back(i);
    }
    overlapping_.resize(n_);
    moved_.assign(n_, 0);
    std::vector<Work> work(std::size_t(crew_.size()));  // its pair tests are not counted
    crew_.for_each_block(recheck_.size(), 64, [&](std::size_t k, int worker) {
      const std::size_t i = recheck_[k];
      overlapping_[i] = overlaps(i, at_[i], 0, work[std::size_t(worker)]).first > 0 ? 1 : 0;
    });
    long count = 0;
    for (char c : overlapping_) count += c;
    return count;
  }

  /// The soft rule of quick compression: the trial overlaps fewer neighbours than i does now, or
  /// as many with their centres no nearer in all (so overlapping pairs drift apart rather than
  /// into each other). An object not marked overlapping at the sweep's start must stay free of
  /// overlaps (if a neighbour has since moved into it, that rule is only stricter).
  bool no_more_overlaps(std::size_t i, const Placement<double>& trial, Work& work) {
    if (!overlapping_[i]) return free_of_neighbours(i, trial, work);
    const auto [before, near_before] = overlaps(i, at_[i], std::numeric_limits<int>::max() - 1, work);
    if (before == 0) return free_of_neighbours(i, trial, work);
    const auto [after, near_after] = overlaps(i, trial, before, work);
    return after < before || (after == before && near_after >= near_before);
  }

  /// A cell move drawn from the stream, kept by the NPT acceptance and when all pairs are apart.
  void cell_move(double pressure, std::mt19937_64& rng) {
    const int kinds = options_.shear ? 3 : 2;
    const auto kind = std::size_t(std::min(kinds - 1, int(unit_uniform(rng) * kinds)));
    const Mat3<double> trial = trial_lattice(kind, rng);
    const double v = std::abs(lattice_.determinant()), v_new = std::abs(trial.determinant());
    const double mean_volume = sizes_.volume / double(n_);
    const double log_p = -(pressure / mean_volume) * (v_new - v) + double(n_ + 1) * std::log(v_new / v);
    const double draw = unit_uniform(rng);
    ++cell_moves_.tried;
    long kept = 0;
    if ((log_p >= 0 || draw < std::exp(log_p)) && (kind != 2 || reduced(trial)) && wide_enough(trial)) {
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
      set_lattice(trial);
      ++cell_moves_.kept;
    }
    cell_sizes_.count(0, kind, 1, kept);
  }

  /// The isotropic compression by most of the strain bound, kept by the pressure's Metropolis
  /// factor (a draw-free test: kept when the factor is at least 1).
  void greedy_compression(double pressure) {
    const double e = options_.greedy_share * strain_bound_;
    if (!(e > 0)) return;
    const Mat3<double> trial = (1 - e) * lattice_;
    const double v = std::abs(lattice_.determinant()), v_new = std::abs(trial.determinant());
    const double log_p = -(pressure / (sizes_.volume / double(n_))) * (v_new - v) + double(n_) * std::log(v_new / v);
    if (log_p < 0 || !wide_enough(trial)) return;
    strain_bound_ = (strain_bound_ - e) / (1 + e);
    set_lattice(trial);
  }

  /// The proven gap of i and j's image along the direction cached for the pair, or −∞ without one.
  [[nodiscard]] double cached_gap(std::size_t i, std::size_t j, const ImageShift& s,
                                  const Placement<double>& pj) const {
    const Vec3<double>* axis = axes_[i].find(image_key(j, s));
    if (!axis) return -std::numeric_limits<double>::infinity();
    return gap_along(packing_.shape(i), at_[i], packing_.shape(j), pj, *axis);
  }

  /// A bound e on how much a change of lattice can move one image relative to another, per unit
  /// of their distance: r′ = (H′ᵀH⁻ᵀ) r, so |r′ − r| ≤ ‖H′ᵀH⁻ᵀ − I‖_F · |r|.
  [[nodiscard]] double strain_of(const Mat3<double>& trial) const {
    return (trial.transpose() * inverse_transpose_ - Mat3<double>::Identity()).norm();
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
    grid_for(lattice_, none, false, reach / (1 - cap));
    pack_cells();
    const Vec3<double> widths = PeriodicCell(lattice_).widths();
    budget_cell_width_ =
        std::min({widths[0] / double(counts_[0]), widths[1] / double(counts_[1]), widths[2] / double(counts_[2])});
    cap = std::min(cap, 1 - reach / budget_cell_width_);
    budgets_valid_ = false;
    if (!(cap > 0)) return 0;
    work_.resize(std::size_t(crew_.size()));
    budgets_.resize(n_);
    budget_cap_ = cap;
    budget_inverse_transpose_ = inverse_transpose_;
    for (auto& w : work_) w.bound = cap;
    // Cell by cell, in ranges: a thread reads the particles it moved last.
    crew_.for_each_in_ranges(cells_.size(), [&](std::size_t c, int worker) {
      for (int member : cells_[c]) bound_pairs_of(std::size_t(member), cap, work_[std::size_t(worker)]);
    });
    budgets_valid_ = true;
    double bound = cap;
    for (const auto& w : work_) bound = std::min(bound, w.bound);
    return bound;
  }

  /// strain_bound's pairs of object i with the later ones: their budgets, and the least bound
  /// into work.bound.
  void bound_pairs_of(std::size_t i, double cap, Work& work) {
    double& best = work.bound;
    auto& budgets = budgets_[i];
    budgets.clear();
    // The packed test passes only pairs whose spheres a strain below the cap could bring
    // within the 1.5 margins kept.
    const double kept = 1.5 * margin_;
    for_each_near(
        i, at_[i].translation, work.near,
        [&](std::size_t j, const ImageShift& s) {
          if (j < i) return true;
          // The spheres first, on the centre alone (image_of's arithmetic), before j is copied.
          const Vec3<double> centre = at_[j].translation + lattice_.transpose() * Vec3<double>(s[0], s[1], s[2]);
          const double r = (centre - at_[i].translation).norm();
          const double spheres = r - sizes_.radius[i] - sizes_.radius[j];
          if (spheres - kept >= cap * r) return true;  // no strain below the cap can matter (nor the bound, ≤ cap)
          const Placement<double> pj = image_of(j, s, lattice_, at_);
          // The gap along the pair's cached direction is a proven lower bound too, and costs two
          // support scans. It is the budget's gap whatever the bound found so far, which depends on
          // the pairs a worker has seen: so the budgets, and the pairs all_apart tests, do not
          // depend on the threads. Only a pair it leaves below the least so far gets the signed
          // distance, for the bound alone.
          const double cached = std::max(spheres, cached_gap(i, j, s, pj));
          budgets.push_back({j, s, r, cached});
          if (cached - kept >= best * r) return true;
          for_each_convex(packing_.shape(i), at_[i], [&](const auto& ca, const Placement<double>& wa) {
            for_each_convex(packing_.shape(j), pj, [&](const auto& cb, const Placement<double>& wb) {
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
    Mat3<double> trial = lattice_;
    if (kind == 0) return trial * std::cbrt(std::exp(delta * u));
    const int k = std::min(2, int(unit_uniform(rng) * 3));
    if (kind == 1) {
      // In ln L, as the volume move is in ln V: a step in L proportional to L would not be
      // symmetric (from L' the reverse step is drawn from a different width).
      trial.row(k) *= std::exp(delta * u);
    } else {
      const int other = (k + 1 + std::min(1, int(unit_uniform(rng) * 2))) % 3;
      trial.row(k) += delta * u * lattice_.row(other);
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

  /// Whether every pair of images is proven apart with the centres scaled into `lattice`
  /// (fractional coordinates kept). The pair that failed last time is tried first.
  bool all_apart(const Mat3<double>& lattice) {
    for (std::size_t i = 0; i < n_; ++i) {
      trial_at_[i] = at_[i];
      trial_at_[i].translation = lattice.transpose() * f_[i];
    }
    if (const auto budgeted = apart_within_budgets(lattice)) return *budgeted;
    std::mt19937_64 none;
    grid_for(lattice, none, false);
    const auto test = [&](std::size_t i) {
      return for_each_neighbour(i, [&](std::size_t j, const ImageShift& s) {
        if (j < i) return true;  // each pair once
        if (!spheres_meet(i, trial_at_[i].translation, j, s, lattice, trial_at_)) return true;
        if (apart(i, trial_at_[i], j, s, image_of(j, s, lattice, trial_at_), pair_tests_)) return true;
        blocking_ = {int(i), int(j)};
        return false;
      });
    };
    const auto first = std::size_t(std::max(0, blocking_.first));
    if (first < n_ && !test(first)) return false;
    for (std::size_t i = 0; i < n_; ++i)
      if (i != first && !test(i)) return false;
    return true;
  }

  /// The farthest apart two centres can be with the pair within the 1.5 margins the budgets
  /// keep: a cell of the budgets' grid must stay wider than this under any strain they allow.
  [[nodiscard]] double budget_reach() const { return 2 * sizes_.largest + 1.5 * margin_; }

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
    const double kept = 1.5 * margin_;
    if (!(e < budget_cap_) || !(budget_cell_width_ * (1 - e) > budget_reach())) return std::nullopt;
    const auto test = [&](std::size_t i) {
      for (const Budget& b : budgets_[i]) {
        if (b.gap - e * b.r > kept) continue;
        if (apart(i, trial_at_[i], b.j, b.shift, image_of(b.j, b.shift, lattice, trial_at_), pair_tests_)) continue;
        blocking_ = {int(i), int(b.j)};
        return false;
      }
      return true;
    };
    const auto first = std::size_t(std::max(0, blocking_.first));
    if (first < n_ && !test(first)) return false;
    for (std::size_t i = 0; i < n_; ++i)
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

  const Packing<Shape>& packing_;
  const NptOptions& options_;
  ThreadCrew& crew_;
  std::size_t n_;
  std::size_t types_;
  MoveSizes moves_, cell_sizes_;
  Mat3<double> lattice_, inverse_transpose_;
  ParticleSizes sizes_;  ///< bounding radii, their largest and mean, the objects' volume
  double margin_ = 0, side_ = 0;
  std::vector<Vec3<double>> f_;
  std::vector<Placement<double>> at_, trial_at_;
  std::vector<AxisCache> axes_;  ///< per particle
  /// Per particle, its pairs (with the later objects) that a strain below budget_cap_ could bring
  /// within the margin; valid from strain_bound until the particles move (apart_within_budgets).
  std::vector<std::vector<Budget>> budgets_;
  bool budgets_valid_ = false;
  double budget_cap_ = 0, budget_cell_width_ = 0;
  Mat3<double> budget_inverse_transpose_ = Mat3<double>::Identity();
  /// Per particle, the neighbour image that blocked its last rejected move (tested first next time).
  std::vector<std::pair<int, ImageShift>> blocker_;
  std::pair<int, int> blocking_{0, 0};
  std::array<long, 3> counts_{1, 1, 1};
  Vec3<double> shift_ = Vec3<double>::Zero();
  std::vector<std::vector<int>> cells_;
  std::vector<std::vector<Eigen::Vector4d>> packed_;  ///< per cell, beside cells_ (pack_cells)
  std::vector<std::size_t> slot_;                     ///< per object, its place in its cell's lists
  double packed_slack_ = 0;
  std::vector<Cell> home_;
  std::vector<std::array<int, 3>> wrap_;
  std::vector<Cell> colour_cells_;
  std::vector<Work> work_;
  long sweep_ = 0, pair_tests_ = 0;
  MoveTally cell_moves_;
  bool soft_ = false;
  std::vector<char> overlapping_;  ///< per object, in a soft sweep: overlapping at its start
  std::vector<char> moved_;        ///< per object: moved in a soft sweep while marked overlapping
  std::vector<std::size_t> recheck_;
  std::vector<Vec3<double>> saved_f_;
  std::vector<Placement<double>> saved_at_;
  double strain_bound_ = 0;  ///< what cell moves may still strain the lattice by without a pair test
  std::uint64_t sweep_seed_ = 0;
  ChainCounts chain_counts_;
  Work chain_work_;
  std::vector<Event> candidates_;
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

/// A dilute start for npt_compress: `count` objects, shape `shape_of(k)` of `shapes` for object
/// k, on a simple cubic lattice of spacing `spacing` × the largest bounding diameter (at least 1,
/// so no two can touch), in random orientations, the lattice sites left empty spread at random;
/// the periodic cell is the lattice's cube.
template <class Shape, class ShapeOf>
Packing<Shape> dilute_packing(std::vector<Shape> shapes, std::size_t count, ShapeOf&& shape_of, std::uint64_t seed,
                              double spacing = 1.05) {
  if (shapes.empty()) throw invalid_input("phipack: dilute_packing needs a shape");
  if (!(spacing >= 1) || !std::isfinite(spacing)) throw invalid_input("phipack: dilute_packing needs a spacing ≥ 1");
  double largest = 0;
  for (const auto& s : shapes) largest = std::max(largest, detail::radius_of(s));
  const auto side = std::size_t(std::ceil(std::cbrt(double(count)) - 1e-9));
  const double step = 2 * largest * spacing;
  std::vector<std::size_t> sites(side * side * side);
  for (std::size_t k = 0; k < sites.size(); ++k) sites[k] = k;
  std::mt19937_64 rng(seed);
  std::shuffle(sites.begin(), sites.end(), rng);
  std::sort(sites.begin(), sites.begin() + std::ptrdiff_t(count));
  std::vector<int> kinds(count);
  std::vector<Placement<double>> at(count);
  std::normal_distribution<double> gauss;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t s = sites[k];
    at[k].translation =
        step * Vec3<double>(double(s % side) + 0.5, double(s / side % side) + 0.5, double(s / side / side) + 0.5);
    std::array<double, 4> g{};
    for (auto& x : g) x = gauss(rng);  // one after another: the order of a call's arguments is not fixed
    const Eigen::Quaterniond q(g[0], g[1], g[2], g[3]);
    at[k].rotation = rotation_from_quaternion(q.normalized());
    kinds[k] = int(shape_of(k));
  }
  return Packing<Shape>(std::move(shapes), std::move(kinds), std::move(at),
                        PeriodicCell::box(Vec3<double>::Constant(step * double(std::max<std::size_t>(side, 1)))));
}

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
  for (long sweep = 0; sweep < options.sweeps && report.stopped != NptStop::time; ++sweep) {
    if (clock.seconds() > options.seconds) {
      report.stopped = NptStop::time;
      break;
    }
    const double pressure = options.pressure(sweep);
    const MoveTally moves = run.sweep(index + sweep, pressure);
    report.tried += moves.tried;
    report.kept += moves.kept;
    report.final_pressure = pressure;
    const NptSweep info{index + sweep + 1, pressure, run.density(), moves.acceptance(), run.cell_counts().acceptance(),
                        clock.seconds()};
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
