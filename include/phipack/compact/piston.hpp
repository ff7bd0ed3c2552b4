// Compression of hard particles in a walled box whose lid is a piston: NPT Monte Carlo between a
// fixed floor and side walls, the lid moving under a rising pressure. Gravity settles a pile layer
// by layer (the pressure at depth D is about φ·D / (T R̄), so the bottom jams while the top is
// still fluid); a piston presses on the whole pile at once, as the periodic cell of npt_compress
// does, and keeps the walls the packing has to fit.
//
// Each sweep is monte_carlo_compact's (one translation or turn per particle, kept when it stays
// inside and proven apart from every neighbour), with gravity or without; then piston moves
// (WallMoves): the lid's height H scaled by s, every centre's height with it (the floor at z = 0
// fixed) or none (the lid alone), kept with probability min(1, exp(−βP·ΔV − ΔU/T) · s^(N+1)) or
// min(1, exp(−βP·ΔV) · s), ΔU/T the change of the potential under gravity, and only when every
// particle is then inside and every pair proven apart. With PistonOptions::side_walls the walls
// at x = L_x and y = L_y are pistons too, moved in the same way (the walls at 0 fixed, no
// potential changes). Random moves of each ln L in both directions are tuned to an acceptance; a
// greedy compression of each, tried when the pressure favours it, takes what the proof allows
// (its share grown after a success, halved after a failure). βP·v̄ rises geometrically from
// start_pressure to final_pressure; the run ends with the largest compression of each that stays
// proven (squeeze). Every kept state is certified by construction.
#pragma once

#include "phipack/compact/monte_carlo.hpp"
#include "phipack/scene/certificate.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/objects.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

namespace phipack {

/// The options of piston_compress. Pressures are reduced: βP·v̄, v̄ the mean particle volume.
struct PistonOptions {
  double start_pressure = 100;  ///< at the first sweep (default 100)
  double final_pressure = 1e6;  ///< at the last, geometrically from the start (default 1e6: jammed)
  long sweeps = 10000;          ///< a sweep is one trial move per particle (default 10 000)
  int lid_moves = 4;            ///< random lid moves after each sweep (default 4)
  bool greedy = true;           ///< a greedy compression after each sweep (default true)
  bool squeeze = true;          ///< end with the largest compression that stays proven (default true)
  /// Whether the lid stays at or under the container's height, and the side walls within its
  /// width (default false: they may open, so that a pile jammed under the lid can loosen before
  /// it is pressed).
  bool capped = false;
  /// Whether the side walls at x = L_x and y = L_y are pistons too, each moved as the lid is, so
  /// that the box is pressed from three sides (default false: the lid alone).
  bool side_walls = false;
  /// Whether gravity (−z) acts too, at monte_carlo_compact's temperature (in mean bounding radii of
  /// height per mean particle volume), cooled geometrically from `temperature` to
  /// `final_temperature` over the sweeps (default false: hard particles and the piston only).
  bool gravity = false;
  double temperature = 0.3, final_temperature = 1e-4;
  /// A pressure schedule of its own, in place of `start_pressure` → `final_pressure` (default none).
  std::optional<Schedule> pressures;
  /// With gravity, a temperature schedule of its own, in place of `temperature` →
  /// `final_temperature` (default none).
  std::optional<Schedule> temperatures;
  double acceptance = 0.3;       ///< particle moves are tuned to it (default 0.3)
  double lid_acceptance = 0.25;  ///< random lid moves are tuned to it (default 0.25)
  /// The gap every pair keeps, by the margin, and every particle keeps from the walls, by half of
  /// it. 0 (default): 1e-7 of the mean bounding radius, or half the least gap of the start if
  /// that is smaller.
  double margin = 0;
  double seconds = std::numeric_limits<double>::infinity();  ///< wall-time limit (default none)
  int threads = 1;                                           ///< the result does not depend on it (default 1)
  std::uint64_t seed = 1;                                    ///< the result is a function of the seed

  /// Throws invalid_input naming the first bad field.
  void validate() const {
    const std::string who = "phipack: piston_compress: ";
    const auto positive = [&](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v)) throw invalid_input(who + name + " must be finite and > 0");
    };
    positive(start_pressure, "start_pressure");
    positive(final_pressure, "final_pressure");
    if (sweeps < 0) throw invalid_input(who + "sweeps must be ≥ 0");
    if (lid_moves < 0) throw invalid_input(who + "lid_moves must be ≥ 0");
    if (gravity && (!(temperature >= 0) || !std::isfinite(temperature)))
      throw invalid_input(who + "temperature must be finite and ≥ 0");
    if (gravity && !(final_temperature >= 0 && final_temperature <= temperature))
      throw invalid_input(who + "final_temperature must lie in [0, temperature]");
    if (!(acceptance > 0 && acceptance < 1)) throw invalid_input(who + "acceptance must lie in (0, 1)");
    if (!(lid_acceptance > 0 && lid_acceptance < 1)) throw invalid_input(who + "lid_acceptance must lie in (0, 1)");
    if (!(margin >= 0) || !std::isfinite(margin)) throw invalid_input(who + "margin must be finite and ≥ 0");
    if (!(seconds >= 0)) throw invalid_input(who + "seconds must be ≥ 0");
    if (threads < 1) throw invalid_input(who + "threads must be ≥ 1");
    if (pressures) pressures->validate("piston_compress", "pressures");
    if (temperatures) temperatures->validate("piston_compress", "temperatures", true);
  }
  /// The reduced pressure of each sweep: `pressures`, or geometric from `start_pressure` at the
  /// first sweep to `final_pressure` at the last.
  [[nodiscard]] Schedule pressure_schedule() const {
    if (pressures) return *pressures;
    return sweeps > 1 ? Schedule::geometric(start_pressure, final_pressure, sweeps - 1)
                      : Schedule::constant(start_pressure);
  }
  /// The reduced pressure of sweep k (0-based).
  [[nodiscard]] double pressure(long k) const { return pressure_schedule().at(k); }
};

struct PistonSweep {
  long sweep = 0;
  double pressure = 0;                      ///< reduced, βP·v̄
  double density = 0;                       ///< the particles' volume over the box under the lid, after the lid moves
  double lid = 0;                           ///< the lid's height
  double acceptance = 0;                    ///< particle moves kept / tried in this sweep
  double lid_acceptance = 0;                ///< random piston moves kept / tried, over the run so far
  double seconds = 0;                       ///< since the compression began
  Vec3<double> box = Vec3<double>::Zero();  ///< the box within the walls and under the lid
};

enum class PistonStop { sweeps, time };

struct PistonReport {
  double density_before = 0, density_after = 0;  ///< under the lid
  double lid_before = 0, lid_after = 0;
  Vec3<double> box_before = Vec3<double>::Zero(), box_after = Vec3<double>::Zero();  ///< within the walls
  double margin = 0;                                                                 ///< the gap kept
  std::vector<PistonSweep> sweeps;
  /// Particle moves; random piston moves (the lid's and the side walls'); greedy compressions kept.
  long tried = 0, kept = 0, lid_tried = 0, lid_kept = 0, greedy_kept = 0, pair_tests = 0;
  double seconds = 0;
  PistonStop stopped = PistonStop::sweeps;
};

namespace detail {

/// A piston move and its proof. The wall across axis a (the lid: a = 2) goes from L to L′, and
/// either every centre's coordinate a is scaled by L′/L with it (the wall at 0 fixed; a scaled
/// move, whose Jacobian is (L′/L)^N) or the wall alone moves (it opens room over a pile whose
/// contacts a scaling would close). `proven` tells whether the moved state keeps every particle
/// inside and every pair apart: pairs are found among the moved centres; a pair whose cached
/// direction proves the gap is settled by two support scans, the others by GJK (parts_apart),
/// which caches the direction found. The pair or particle that failed last is tried first: it
/// usually fails the next move too.
template <class Shape>
class WallMoves {
 public:
  WallMoves(const Packing<Shape>& packing, const CompactionScene& scene, double margin)
      : packing_(packing), scene_(scene), margin_(margin) {}

  [[nodiscard]] long pair_tests() const { return pair_tests_; }
  /// The moved placements of the last `proven`.
  [[nodiscard]] const std::vector<Placement<double>>& moved() const { return moved_; }

  /// Whether the state with the wall across `axis` moved from `from` to `to` (placements in
  /// moved()) is proven: every particle inside by half the margin (or by half of what it had, or
  /// no further out than it was), every pair apart by the margin. A wall alone moves no pair.
  bool proven(const std::vector<Placement<double>>& at, double from, double to, bool scaled, int axis) {
    moved_ = at;
    centres_.resize(at.size());
    for (std::size_t i = 0; i < at.size(); ++i) {
      if (scaled) moved_[i].translation[axis] *= to / from;
      centres_[i] = moved_[i].translation;
    }
    if (!inside(at, from, to, axis)) return false;
    if (!scaled) return true;
    if (blocking_.first >= 0 && !pair_apart(blocking_.first, blocking_.second)) return false;
    for (const auto& [i, j] : close_pairs(centres_, scene_.radius, margin_))
      if (!pair_apart(i, j)) {
        blocking_ = {i, j};
        return false;
      }
    return true;
  }

 private:
  bool inside(const std::vector<Placement<double>>& at, double from, double to, int axis) {
    Vec3<double> box = scene_.box.size, was_box = scene_.box.size;
    box[axis] = to;
    was_box[axis] = from;
    const auto holds = [&](std::size_t i) {
      // Only coordinate `axis` moved: a sphere clear of the two walls across it is inside.
      const double x = moved_[i].translation[axis], r = scene_.radius[i];
      if (x - r >= margin_ && to - x - r >= margin_) return true;
      const double slack = wall_slack(packing_.shape(i), moved_[i], box, true);
      if (slack >= 0.5 * margin_) return true;
      const double was = wall_slack(packing_.shape(i), at[i], was_box, true);
      return slack >= (was > 0 ? 0.5 * was : was);
    };
    if (outside_ >= 0 && !holds(std::size_t(outside_))) return false;
    for (std::size_t i = 0; i < at.size(); ++i)
      if (!holds(i)) {
        outside_ = int(i);
        return false;
      }
    return true;
  }

  bool pair_apart(int i, int j) {
    if (packing_.same_owner(std::size_t(i), std::size_t(j))) return true;
    const auto& a = packing_.shape(std::size_t(i));
    const auto& b = packing_.shape(std::size_t(j));
    const Placement<double>& pa = moved_[std::size_t(i)];
    const Placement<double>& pb = moved_[std::size_t(j)];
    const double reach = scene_.radius[std::size_t(i)] + scene_.radius[std::size_t(j)] + margin_;
    if ((pb.translation - pa.translation).squaredNorm() > reach * reach) return true;
    Vec3<double>& axis = axes_[std::uint64_t(i) * packing_.size() + std::uint64_t(j)];
    if (axis.squaredNorm() > 0 && gap_along(a, pa, b, pb, axis) > margin_) return true;
    ++pair_tests_;
    return parts_apart(a, pa, b, pb, margin_, axis);
  }

  const Packing<Shape>& packing_;
  const CompactionScene& scene_;
  double margin_;
  std::vector<Placement<double>> moved_;
  std::vector<Vec3<double>> centres_;
  std::unordered_map<std::uint64_t, Vec3<double>> axes_;  ///< per pair i < j, kept between moves
  std::pair<int, int> blocking_{-1, -1};
  int outside_ = -1;
  long pair_tests_ = 0;
};

/// The least proven gap over every close pair of the packing (+∞ without one), for the margin.
template <class Shape>
double least_gap(const Packing<Shape>& packing, const CompactionScene& scene, double reach) {
  std::vector<Vec3<double>> centres(packing.size());
  for (std::size_t i = 0; i < packing.size(); ++i) centres[i] = packing.placement(i).translation;
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [i, j] : close_pairs(centres, scene.radius, reach))
    if (!packing.same_owner(std::size_t(i), std::size_t(j)))
      least = std::min(least, distance_bounds(packing.shape(std::size_t(i)), packing.placement(std::size_t(i)),
                                              packing.shape(std::size_t(j)), packing.placement(std::size_t(j)))
                                  .first);
  return least;
}

/// One piston compression: the particle sweeps (a MonteCarloRun, with gravity or without), the
/// lid moves and their tuning, the squeeze.
template <class Shape>
class PistonRun {
 public:
  PistonRun(const Packing<Shape>& packing, const PistonOptions& options, CompactionScene& scene,
            std::vector<Placement<double>>& at, ThreadCrew& crew, double margin)
      : options_(options),
        scene_(scene),
        at_(at),
        mc_options_(monte_carlo_options(options, margin)),
        run_({packing, at, scene, crew, at.size()}, mc_options_, options.gravity),
        walls_(packing, scene, margin),
        mean_volume_(scene.total_volume / double(at.size())),
        top_(scene.box.size) {}

  [[nodiscard]] double lid() const { return scene_.box.size[2]; }
  [[nodiscard]] double density() const {
    return scene_.total_volume / (scene_.box.size[0] * scene_.box.size[1] * lid());
  }
  [[nodiscard]] const Vec3<double>& box() const { return scene_.box.size; }
  [[nodiscard]] long pair_tests() const { return report_.pair_tests + walls_.pair_tests(); }

  /// One sweep of particle moves.
  MoveTally particle_sweep(long index) {
    const auto moves = run_.sweep(index, report_);
    run_.tune();
    return moves;
  }

  /// The piston moves after sweep `index` at reduced pressure `pressure`: a greedy compression of
  /// each moving wall, then the random moves, each of a wall drawn among them (the lid alone: no
  /// draw); counts them in `report`.
  void piston_sweep(long index, double pressure, PistonReport& report) {
    std::mt19937_64 rng(options_.seed ^ (0xd6e8feb86659fd93ULL * std::uint64_t(index + 1)));
    if (options_.greedy)
      for (const int a : moving()) greedy_compression(a, pressure, report);
    for (int m = 0; m < options_.lid_moves; ++m) {
      // The wall's index among the moving ones is its kind of move size: the lid's is 0.
      const auto kind = options_.side_walls ? std::size_t(std::min(2, int(unit_uniform(rng) * 3))) : std::size_t(0);
      const int a = moving()[kind];
      const double s = std::exp(step_.size(0, kind) * (2 * unit_uniform(rng) - 1));
      const double draw = unit_uniform(rng);
      const bool scaled = unit_uniform(rng) < 0.5;
      const double log_p = log_acceptance(pressure, s, scaled, a);
      ++report.lid_tried;
      long kept = 0;
      if ((log_p >= 0 || draw < std::exp(log_p)) && (s <= 1 || !options_.capped || s * size(a) <= top_[a]) &&
          walls_.proven(at_, size(a), s * size(a), scaled, a)) {
        apply(a, s * size(a));
        ++report.lid_kept;
        kept = 1;
      }
      step_.count(0, kind, 1, kept);
    }
    step_.tune();
  }

  /// The largest compression, by bisection on the scale, that stays proven: the lid's, then each
  /// side wall's. Returns the density gained.
  double squeeze() {
    const double before = density();
    for (const int a : moving()) {
      const double start = size(a);
      double lo = 1, hi = 1 - 8 * greedy_[std::size_t(a)];  // lo: known to hold; hi: to try (shares of the start)
      for (int step = 0; step < 40 && lo - hi > 1e-9; ++step) {
        if (walls_.proven(at_, size(a), hi * start, true, a)) {
          apply(a, hi * start);
          lo = hi, hi = std::max(0.5, hi - 2 * (1 - hi));
        } else {
          hi = 0.5 * (lo + hi);
        }
      }
    }
    return density() - before;
  }

 private:
  static MonteCarloOptions monte_carlo_options(const PistonOptions& o, double margin) {
    MonteCarloOptions m;
    m.margin = margin;
    m.temperature = o.gravity ? o.temperature : 0;
    m.final_temperature = o.gravity ? o.final_temperature : 0;
    if (o.gravity) m.temperatures = o.temperatures;
    m.acceptance = o.acceptance;
    m.threads = o.threads;
    m.seed = o.seed;
    m.sweeps = std::max(1L, o.sweeps);
    return m;
  }
  /// The walls that move: the lid (axis 2) first, then the side walls' axes.
  [[nodiscard]] const std::vector<int>& moving() const { return moving_; }
  [[nodiscard]] double size(int a) const { return scene_.box.size[a]; }

  /// The greedy compression of the wall across axis a, kept when the pressure favours it and the
  /// proof allows it; its share grows after a success and halves after a failure.
  void greedy_compression(int a, double pressure, PistonReport& report) {
    double& share = greedy_[std::size_t(a)];
    if (log_acceptance(pressure, 1 - share, true, a) < 0) return;
    if (walls_.proven(at_, size(a), (1 - share) * size(a), true, a)) {
      apply(a, (1 - share) * size(a));
      ++report.greedy_kept;
      share = std::min(0.05, 1.5 * share);
    } else {
      share *= 0.5;
    }
  }

  /// ln of the acceptance factor of the wall across axis a moved by s: exp(−βP ΔV) times the
  /// map's Jacobian and s for the wall's own distance (the move is uniform in ln L); gravity
  /// changes the potential of a scaled move of the lid only.
  [[nodiscard]] double log_acceptance(double pressure, double s, bool scaled, int a) const {
    const double v = scene_.box.size[0] * scene_.box.size[1] * lid();
    if (!scaled) return -(pressure / mean_volume_) * v * (s - 1) + std::log(s);
    return -(pressure / mean_volume_) * v * (s - 1) + double(at_.size() + 1) * std::log(s) - (a == 2 ? lift(s) : 0.0);
  }
  /// The potential's change (in units of the temperature) when every height is scaled by s.
  [[nodiscard]] double lift(double s) const {
    if (!options_.gravity) return 0;
    const double t = run_.temperature();
    if (!(t > 0)) return s > 1 ? std::numeric_limits<double>::infinity() : 0.0;
    double sum = 0;
    for (std::size_t i = 0; i < at_.size(); ++i) sum += scene_.volume[i] * at_[i].translation[2];
    return (s - 1) * sum / (mean_volume_ * t * scene_.mean_radius);
  }
  /// The wall across axis a at `to`, and the placements of the move just proven.
  void apply(int a, double to) {
    at_ = walls_.moved();
    scene_.box.size[a] = to;
  }

  const PistonOptions& options_;
  CompactionScene& scene_;
  std::vector<Placement<double>>& at_;
  MonteCarloOptions mc_options_;
  MonteCarloRun<Shape> run_;
  WallMoves<Shape> walls_;
  double mean_volume_;
  Vec3<double> top_;  ///< the container's size: a capped wall never opens beyond it
  std::vector<int> moving_ = options_.side_walls ? std::vector<int>{2, 0, 1} : std::vector<int>{2};
  /// The random moves' sizes in ln L (kinds: the lid, the walls across x and y), from 1e-3 and
  /// at most 0.05, tuned like the particle moves every 20 moves of a wall.
  MoveSizes step_{1, {1e-3, 1e-3, 1e-3}, {0.05, 0.05, 0.05}, options_.lid_acceptance, 20};
  std::array<double, 3> greedy_{1e-3, 1e-3, 1e-3};  ///< the greedy shares, per axis
  MonteCarloReport report_;                         ///< the particle sweeps' pair tests
};

}  // namespace detail

/// Compresses the packing in its container (a box with a lid) by hard-particle Monte Carlo with
/// the lid as a piston: the placements change, the container's height becomes the lid's final
/// height. Throws invalid_input for a packing without a lidded container, objects outside it, or
/// objects not apart at the start. `progress` is called after each sweep.
template <class Shape>
PistonReport piston_compress(Packing<Shape>& packing, const PistonOptions& options,
                             const std::function<void(const PistonSweep&)>& progress = {}) {
  const detail::Stopwatch clock;
  options.validate();
  CompactionSettings settings;
  detail::CompactionScene scene = detail::compaction_scene(packing, settings, "piston_compress");
  if (!scene.box.lid) throw invalid_input("phipack: piston_compress needs a container with a lid (the piston)");
  PistonReport report;
  report.lid_before = report.lid_after = scene.box.size[2];
  report.box_before = report.box_after = scene.box.size;
  if (packing.empty()) return report;
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (detail::wall_slack(packing.shape(i), packing.placement(i), scene.box.size, true) < 0)
      throw invalid_input("phipack: piston_compress: object " + std::to_string(i) + " is outside its container");
  const double margin = options.margin > 0 ? options.margin : 1e-7 * scene.mean_radius;
  const double least = detail::least_gap(packing, scene, margin);
  if (!(least > 0))
    throw invalid_input("phipack: piston_compress needs objects apart at the start (the least gap is " +
                        std::to_string(least) + ")");
  report.margin = options.margin > 0 ? margin : std::min(margin, 0.5 * least);
  auto at = packing.placements();
  ThreadCrew crew(options.threads);
  detail::PistonRun<Shape> run(packing, options, scene, at, crew, report.margin);
  report.density_before = run.density();
  const Schedule pressures = options.pressure_schedule();
  for (long sweep = 0; sweep < options.sweeps; ++sweep) {
    if (clock.seconds() > options.seconds) {
      report.stopped = PistonStop::time;
      break;
    }
    const double pressure = pressures.at(sweep);
    const MoveTally moves = run.particle_sweep(sweep);
    run.piston_sweep(sweep, pressure, report);
    report.tried += moves.tried;
    report.kept += moves.kept;
    const PistonSweep info{
        sweep + 1,          pressure,
        run.density(),      run.lid(),
        moves.acceptance(), report.lid_tried ? double(report.lid_kept) / double(report.lid_tried) : 0.0,
        clock.seconds(),    run.box()};
    report.sweeps.push_back(info);
    if (progress) progress(info);
  }
  if (options.squeeze) run.squeeze();
  report.density_after = run.density();
  report.lid_after = run.lid();
  report.box_after = run.box();
  report.pair_tests = run.pair_tests();
  packing.set_placements(std::move(at));
  packing.set_container(Container{scene.box.size, true});
  report.seconds = clock.seconds();
  return report;
}

}  // namespace phipack
