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
// rearrange (the "tapping" of a vibrated bed), and `cooling` < 1 anneals it. T also sets the
// pressure in the pile: depth D under the free surface carries about φ·D / (T R̄) per mean
// particle volume in units of T, so at T = 0.02 a pile is jammed a few particles down and hardly
// sinks, while annealing from T ≈ 0.3 starts from a dense fluid near the top (docs/compaction.md).
#pragma once

#include "phipack/compact/compaction.hpp"
#include "phipack/core/thread_crew.hpp"
#include "phipack/distance/separation.hpp"
#include "phipack/shapes/generators.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace phipack {

struct MonteCarloOptions {
  Vec3<double> container = Vec3<double>::Zero();  ///< the cuboid [0, l] × [0, w] × [0, h]
  bool lid = true;
  Vec3<double> gravity{0, 0, -1};
  double temperature = 0.01;  ///< in mean bounding radii of height per mean particle volume
  double cooling = 1;         ///< the temperature is multiplied by this after every sweep
  long sweeps = 100;          ///< a sweep is one trial move per movable particle
  double seconds = std::numeric_limits<double>::infinity();
  double acceptance = 0.3;  ///< the acceptance the move sizes are tuned to, per shape and move kind
  double margin = 0;        ///< gap every pair keeps; 0: 1e-7 × the mean bounding radius
  std::vector<char> movable;
  std::uint64_t seed = 1;
  int threads = 1;  ///< cells of one colour are swept side by side (the result does not depend on it)
};

struct MonteCarloSweep {
  long sweep = 0;
  double acceptance = 0;      ///< kept / tried in this sweep
  double potential = 0;       ///< volume-weighted mean height of the centres after it
  double move = 0, turn = 0;  ///< mean translation (absolute) and turn (radians) sizes
  double temperature = 0;
  double seconds = 0;  ///< since the compaction began
};

struct MonteCarloReport {
  double potential_before = 0, potential_after = 0;
  std::vector<MonteCarloSweep> sweeps;
  long tried = 0, kept = 0;
  long pair_tests = 0;
  double seconds = 0;
  std::string stopped;  ///< "sweeps" or "time"
};

namespace detail {

/// Whether every pair of convex pieces of a and b is proven apart by more than `margin`; `axis`
/// caches the pair's direction (for a convex pair; unions try each pair of parts cold).
template <class Shape>
bool pieces_apart(const Shape& a, const Placement<double>& pa, const Shape& b, const Placement<double>& pb,
                  double margin, Vec3<double>& axis) {
  int pieces = 0;
  for_each_convex(a, pa, [&](const auto&, const Placement<double>&) { ++pieces; });
  for_each_convex(b, pb, [&](const auto&, const Placement<double>&) { ++pieces; });
  bool apart = true;
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      if (!apart) return;
      Vec3<double> cold = Vec3<double>::Zero();
      apart = proven_apart(ca, wa, cb, wb, margin, pieces == 2 ? axis : cold);
    });
  });
  return apart;
}

}  // namespace detail

/// Compacts particle i = shapes[shape_of[i]] at placements[i] (changed in place) by hard-particle
/// Monte Carlo under gravity. Pairs given closer than the margin may stay so; a move never
/// brings a pair closer than the margin. `progress` is called after each sweep.
template <class Shape>
MonteCarloReport monte_carlo_compact(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                                     std::vector<Placement<double>>& placements, const MonteCarloOptions& options,
                                     const std::function<void(const MonteCarloSweep&)>& progress = {}) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto since = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const std::size_t n = placements.size();
  const detail::CompactionScene scene = detail::compaction_scene(
      shapes, shape_of, placements, options.container, options.gravity, options.movable, "monte_carlo_compact");
  if (!(options.temperature >= 0) || !std::isfinite(options.temperature) || !(options.cooling > 0) ||
      !(options.cooling <= 1) || !(options.acceptance > 0 && options.acceptance < 1) || !(options.margin >= 0) ||
      !std::isfinite(options.margin) || options.sweeps < 0)
    throw invalid_input(
        "phipack: monte_carlo_compact needs temperature ≥ 0, cooling in (0, 1], acceptance in (0, 1), a finite "
        "margin ≥ 0 and sweeps ≥ 0");
  const std::vector<double>& radius = scene.radius;
  const std::vector<double>& volume = scene.volume;
  const double mean_radius = scene.mean_radius, largest = scene.largest_radius;
  const int kinds = scene.shape_count;
  MonteCarloReport report;
  report.stopped = "sweeps";
  if (n == 0) return report;
  const double mean_volume = scene.total_volume / double(n);
  const Vec3<double>& up = scene.up;
  const double margin = options.margin > 0 ? options.margin : 1e-7 * mean_radius;
  const auto movable = [&](std::size_t i) { return options.movable.empty() || options.movable[i] != 0; };
  const auto potential = [&] { return scene.potential(placements); };
  report.potential_before = report.potential_after = potential();

  // Checkerboard cells: of side at least 2·(largest radius) + margin, so the neighbours of a
  // particle are in its own cell and the 26 around it, and particles in two different cells of
  // the same colour (cell coordinates of the same parities) never interact. The cells of one colour
  // are swept side by side on threads; a move that would take a centre out of its cell is not
  // tried. Each cell draws from its own random stream (from the seed, the sweep and the cell), so
  // the result does not depend on the number of threads. The grid is shifted at random every
  // sweep, so no cell boundary stays where it was.
  const double side = 2 * largest + margin;
  std::array<long, 3> counts{};
  for (int a = 0; a < 3; ++a) counts[std::size_t(a)] = std::max(1L, long(std::ceil(options.container[a] / side)) + 1);
  const auto cell_index = [&](const std::array<long, 3>& c) {
    return std::size_t((c[2] * counts[1] + c[1]) * counts[0] + c[0]);
  };
  std::vector<std::vector<int>> cells(std::size_t(counts[0] * counts[1] * counts[2]));
  // The pair's last separating direction, kept by the particle that moves (so each list is
  // touched by one thread only).
  struct CachedAxis {
    int other;
    long used;  ///< the sweep it was last tested in
    Vec3<double> axis;
  };
  std::vector<std::vector<CachedAxis>> axes(n);
  std::vector<int> blocker(n, -1);  ///< per particle, the neighbour that blocked its last rejected move

  // Move sizes per shape and kind (0: translation, 1: turn), tuned as the sweeps go.
  std::vector<std::array<double, 2>> size(std::size_t(kinds), {0.05 * mean_radius, 0.05});
  const std::vector<std::array<long, 2>> zero(std::size_t(kinds), std::array<long, 2>{0, 0});
  std::vector<std::array<long, 2>> tried = zero, kept = zero;
  double temperature = options.temperature;
  ThreadCrew crew(std::max(1, options.threads));

  // One thread's counts, a cache line apart from the next thread's (they are written per move).
  struct alignas(64) CellWork {
    std::vector<std::array<long, 2>> tried, kept;
    long pair_tests = 0;
  };
  for (long sweep = 0; sweep < options.sweeps; ++sweep) {
    if (since() > options.seconds) {
      report.stopped = "time";
      break;
    }
    std::mt19937_64 master(options.seed ^ (0x9e3779b97f4a7c15ULL * std::uint64_t(sweep + 1)));
    Vec3<double> shift;
    for (int a = 0; a < 3; ++a) shift[a] = side * unit_uniform(master);
    for (auto& c : cells) c.clear();
    std::vector<std::array<long, 3>> home(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a)
        home[i][std::size_t(a)] = std::clamp(long(std::floor((placements[i].translation[a] + shift[a]) / side)), 0L,
                                             counts[std::size_t(a)] - 1);
      cells[cell_index(home[i])].push_back(int(i));
    }
    const std::uint64_t sweep_seed = master();
    long sweep_tried = 0, sweep_kept = 0;

    // One cell's moves, in an order drawn from the cell's own stream.
    const auto sweep_cell = [&](const std::array<long, 3>& c, CellWork& work) {
      auto& members = cells[cell_index(c)];
      if (members.empty()) return;
      std::mt19937_64 rng(sweep_seed ^ (0xbf58476d1ce4e5b9ULL * std::uint64_t(cell_index(c) + 1)));
      std::normal_distribution<double> gauss;
      std::vector<int> order;
      for (int id : members)
        if (movable(std::size_t(id))) order.push_back(id);
      std::shuffle(order.begin(), order.end(), rng);
      for (int id : order) {
        const auto i = std::size_t(id);
        const auto k = std::size_t(shape_of[i]);
        const int kind = unit_uniform(rng) < 0.5 ? 0 : 1;
        Placement<double> trial = placements[i];
        if (kind == 0) {
          for (int a = 0; a < 3; ++a) trial.translation[a] += size[k][0] * (2 * unit_uniform(rng) - 1);
        } else {
          Vec3<double> w(gauss(rng), gauss(rng), gauss(rng));
          w *= size[k][1] * unit_uniform(rng) / std::max(w.norm(), 1e-300);
          trial = detail::moved(placements[i], Vec3<double>::Zero(), w, 1.0);
        }
        ++work.tried[k][std::size_t(kind)];
        const double lift = up.dot(trial.translation - placements[i].translation);
        const double draw = unit_uniform(rng);  // drawn for every move, so the stream does not depend on the outcome
        if (lift > 0 &&
            !(temperature > 0 && draw < std::exp(-(volume[i] / mean_volume) * lift / (temperature * mean_radius))))
          continue;
        bool inside_cell = true;
        for (int a = 0; a < 3; ++a) {
          const double u = (trial.translation[a] + shift[a]) / side;
          const long along = home[i][std::size_t(a)];
          // Boundary cells reach past the container, whose walls are tested below.
          if ((along > 0 && u < double(along)) || (along < counts[std::size_t(a)] - 1 && u >= double(along + 1)))
            inside_cell = false;
        }
        if (!inside_cell) continue;
        const auto& shape = shapes[k];
        // Inside by half the margin (round-off head-room for whoever stores the placement), or no
        // further out than before for a particle given outside.
        const double slack = detail::wall_slack(shape, trial, options.container, options.lid);
        if (slack < 0.5 * margin) {
          const double was = detail::wall_slack(shape, placements[i], options.container, options.lid);
          if (was >= 0 || slack < was) continue;
        }
        // The neighbour that blocked this particle's last rejected move is tested first: it
        // usually blocks the next one too, and then one test decides instead of a dozen.
        const auto apart_from = [&](int j) {
          const auto jj = std::size_t(j);
          const double reach = radius[i] + radius[jj] + margin;
          if ((placements[jj].translation - trial.translation).squaredNorm() > reach * reach) return true;
          ++work.pair_tests;
          auto& cache = axes[i];
          auto it = std::find_if(cache.begin(), cache.end(), [&](const auto& e) { return e.other == j; });
          if (it == cache.end()) {
            // Forget the directions of pairs not tested for two sweeps (the particle has moved on).
            if (cache.size() >= 32) std::erase_if(cache, [&](const auto& e) { return e.used + 2 < sweep; });
            cache.push_back({j, sweep, Vec3<double>::Zero()});
            it = cache.end() - 1;
          }
          it->used = sweep;
          return detail::pieces_apart(shape, trial, shapes[std::size_t(shape_of[jj])], placements[jj], margin,
                                      it->axis);
        };
        // Only a blocker in the cells around is looked at: any other may be moving on another
        // thread.
        const auto& h = home[i];
        const auto around = [&](int j) {
          for (int a = 0; a < 3; ++a)
            if (std::abs(home[std::size_t(j)][std::size_t(a)] - h[std::size_t(a)]) > 1) return false;
          return true;
        };
        const int first = blocker[i] >= 0 && around(blocker[i]) ? blocker[i] : -1;
        bool free = first < 0 || apart_from(first);
        for (long z = std::max(0L, h[2] - 1); free && z <= std::min(counts[2] - 1, h[2] + 1); ++z)
          for (long y = std::max(0L, h[1] - 1); free && y <= std::min(counts[1] - 1, h[1] + 1); ++y)
            for (long x = std::max(0L, h[0] - 1); free && x <= std::min(counts[0] - 1, h[0] + 1); ++x)
              for (int j : cells[cell_index({x, y, z})]) {
                if (std::size_t(j) == i || j == first) continue;
                if (!apart_from(j)) {
                  blocker[i] = j;
                  free = false;
                  break;
                }
              }
        if (!free) continue;
        placements[i] = trial;
        ++work.kept[k][std::size_t(kind)];
      }
    };

    for (int colour = 0; colour < 8; ++colour) {
      std::vector<std::array<long, 3>> mine;
      for (long z = (colour >> 2) & 1; z < counts[2]; z += 2)
        for (long y = (colour >> 1) & 1; y < counts[1]; y += 2)
          for (long x = colour & 1; x < counts[0]; x += 2)
            if (!cells[cell_index({x, y, z})].empty()) mine.push_back({x, y, z});
      std::vector<CellWork> work(std::size_t(crew.size()), CellWork{zero, zero, 0});
      crew.for_each(mine.size(), [&](std::size_t m, int worker) { sweep_cell(mine[m], work[std::size_t(worker)]); });
      for (const auto& w : work) {
        report.pair_tests += w.pair_tests;
        for (std::size_t k = 0; k < std::size_t(kinds); ++k)
          for (std::size_t kind = 0; kind < 2; ++kind) {
            tried[k][kind] += w.tried[k][kind];
            kept[k][kind] += w.kept[k][kind];
            sweep_tried += w.tried[k][kind];
            sweep_kept += w.kept[k][kind];
          }
      }
    }
    report.tried += sweep_tried;
    report.kept += sweep_kept;
    // Tune: larger moves when too many are kept, smaller when too few, once a shape and kind has
    // been tried 50 times since it was last tuned (a rare shape waits several sweeps).
    double mean_move = 0, mean_turn = 0;
    for (std::size_t k = 0; k < std::size_t(kinds); ++k) {
      for (std::size_t kind = 0; kind < 2; ++kind) {
        if (tried[k][kind] < 50) continue;
        const double rate = double(kept[k][kind]) / double(tried[k][kind]);
        const double factor = std::clamp(rate / options.acceptance, 0.5, 1.5);
        size[k][kind] *= factor;
        size[k][kind] = std::min(size[k][kind], kind == 0 ? 0.5 * mean_radius : 0.5);
        tried[k][kind] = kept[k][kind] = 0;
      }
      mean_move += size[k][0] / kinds;
      mean_turn += size[k][1] / kinds;
    }
    temperature *= options.cooling;
    report.potential_after = potential();
    MonteCarloSweep info{sweep + 1,
                         sweep_tried ? double(sweep_kept) / double(sweep_tried) : 0.0,
                         report.potential_after,
                         mean_move,
                         mean_turn,
                         temperature,
                         since()};
    report.sweeps.push_back(info);
    if (progress) progress(info);
  }
  report.seconds = since();
  return report;
}

}  // namespace phipack
