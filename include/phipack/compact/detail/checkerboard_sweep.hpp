// The one trial-move loop of hard-particle Monte Carlo, whatever the container: a sweep visits
// the cells of a checkerboard colour by colour, the cells of one colour side by side on the
// threads (no two of them hold particles that can touch: a cell is at least a pair's reach wide),
// and each cell moves its particles one at a time, in an order drawn from the cell's own random
// stream, so the result is a function of the seed and not of the threads. A move's random part is
// drawn here (draw_move); whether it is kept is the container's rule: the walled box's
// (MonteCarloRun: gravity's Metropolis test, the walls, the neighbours) or the periodic cell's
// (NptRun: the images of the neighbours, or a soft sweep's overlaps).
//
// A container `Run` gives: `Random` (its streams' engine) and `axis_draw`; colour_cells(colour,
// out), cell_index(cell), members(cell index); movable(i), tries(i), type(i),
// translation_size(type), turn_size(type); try_move(i, draw, rng, work), which keeps the move
// or not and says which; and count(work), which takes one thread's counts after a colour.
#pragma once

#include "phipack/compact/move_sizes.hpp"
#include "phipack/core/random.hpp"
#include "phipack/core/thread_crew.hpp"
#include "phipack/core/types.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace phipack::detail {

using GridCell = std::array<long, 3>;

/// The random part of a trial move.
struct MoveDraw {
  int kind = 0;                              ///< 0: a translation, 1: a turn
  Vec3<double> step = Vec3<double>::Zero();  ///< the translation, or the turn's rotation vector (axis × angle)
};

/// The order a turn's axis is drawn in: x first, or z first (the walled box's: the order its
/// documented trajectories were drawn in, which a call's arguments do not fix).
enum class AxisDraw { x_first, z_first };

/// A translation uniform in the cube [−translation, translation]³ or, as often, a turn about a
/// uniform axis by an angle uniform in [0, turn).
template <class Random>
MoveDraw draw_move(Random& rng, std::normal_distribution<double>& gauss, double translation, double turn,
                   AxisDraw order) {
  MoveDraw d;
  d.kind = unit_uniform(rng) < 0.5 ? 0 : 1;
  if (d.kind == 0) {
    for (int a = 0; a < 3; ++a) d.step[a] = translation * (2 * unit_uniform(rng) - 1);
  } else {
    for (int a = 0; a < 3; ++a) d.step[order == AxisDraw::z_first ? 2 - a : a] = gauss(rng);
    d.step *= turn * unit_uniform(rng) / std::max(d.step.norm(), 1e-300);
  }
  return d;
}

/// One thread's counts and scratch in a sweep, a cache line apart from the next thread's.
struct alignas(64) SweepWork {
  MoveCounters counts;              ///< per (type, kind), and the pair tests
  std::vector<int> order;           ///< a cell's members in the order they move
  std::vector<std::uint32_t> near;  ///< a cell's members whose spheres reach a trial's (periodic)
  double bound = 0;                 ///< a strain bound's least so far (periodic cell moves)
};

/// The cells of one colour (0–7: the parities of x, y, z) of a grid of `counts` cells that hold a
/// particle.
inline void cells_of_colour(const std::array<long, 3>& counts, const std::vector<std::vector<int>>& cells, int colour,
                            std::vector<GridCell>& out) {
  out.clear();
  for (long z = (colour >> 2) & 1; z < counts[2]; z += 2)
    for (long y = (colour >> 1) & 1; y < counts[1]; y += 2)
      for (long x = colour & 1; x < counts[0]; x += 2)
        if (!cells[std::size_t((z * counts[1] + y) * counts[0] + x)].empty()) out.push_back({x, y, z});
}

/// One cell's moves: its movable members in an order drawn from `rng`, each tried run.tries(i)
/// times.
template <class Run>
void move_cell(Run& run, const std::vector<int>& members, typename Run::Random& rng, SweepWork& work) {
  std::normal_distribution<double> gauss;  // per cell: its pairs of draws stay in the cell's stream
  auto& order = work.order;
  order.clear();
  for (int id : members)
    if (run.movable(std::size_t(id))) order.push_back(id);
  std::shuffle(order.begin(), order.end(), rng);
  for (int id : order) {
    const auto i = std::size_t(id);
    for (int t = 0, tries = run.tries(i); t < tries; ++t) {
      const std::size_t type = run.type(i);
      const MoveDraw d = draw_move(rng, gauss, run.translation_size(type), run.turn_size(type), Run::axis_draw);
      work.counts.trial(type, std::size_t(d.kind));
      if (run.try_move(i, d, rng, work)) work.counts.keep(type, std::size_t(d.kind));
    }
  }
}

/// One sweep of `run`'s particles, colour by colour, the cells of a colour in ranges on `crew`
/// (a thread moves the particles of one slab of cells), each cell from the stream of
/// `sweep_seed` and its index. `work` is the threads' scratch, reset for `types` shape types.
template <class Run>
MoveTally checkerboard_sweep(Run& run, ThreadCrew& crew, std::uint64_t sweep_seed, std::size_t types,
                             std::vector<SweepWork>& work, std::vector<GridCell>& cells) {
  MoveTally moves;
  for (int colour = 0; colour < 8; ++colour) {
    run.colour_cells(colour, cells);
    work.resize(std::size_t(crew.size()));
    for (auto& w : work) w.counts.reset(types, 2);
    crew.for_each_in_ranges(cells.size(), [&](std::size_t m, int worker) {
      const std::size_t c = run.cell_index(cells[m]);
      typename Run::Random rng(sweep_seed ^ (0xbf58476d1ce4e5b9ULL * std::uint64_t(c + 1)));
      move_cell(run, run.members(c), rng, work[std::size_t(worker)]);
    });
    for (const auto& w : work) {
      run.count(w.counts);
      moves += w.counts.total();
    }
  }
  return moves;
}

}  // namespace phipack::detail
