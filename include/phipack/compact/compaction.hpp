// Collective compaction by sequential linear programming: every movable particle of a packing
// moves at once, down a potential (gravity), inside a cuboid, and every pair stays certified.
// It is the adaptive shrinking cell's linear-programming step (Torquato & Jiao, Phys. Rev. E 80,
// 041104, 2009) on a box with walls and gravity instead of a shrinking periodic cell.
//
// One step:
//   1. The broad phase (close_pairs) keeps the pairs whose bounding spheres can come within the
//      margin in one step; the signed distance of each gives its separating normal n and gap.
//      A pair whose proven gap exceeds what one step can close gets no rows at all.
//   2. Variables: per movable particle a displacement Δx and a small rotation vector ω, each
//      coordinate within the trust region (±step, ±turn), split into positive and negative parts
//      with a small cost each so that an unused coordinate is 0, not at a bound. Per pair an offset
//      of a separating plane with the fixed normal n.
//   3. Rows: the points of A near the contact (for a polyhedron, every vertex that one step could
//      carry across the plane; for a round shape, support points about n) stay on A's side of the
//      plane, B's on B's side, by the margin, to first order in ω. The first-order error of a
//      rotation is at most |ω|²r/2 for a point at r from the centre, so the margin of every row is
//      raised by that bound: for a polyhedron, the hull of its vertices, an LP step is then
//      separated in exact arithmetic too. Walls alike: the points near a wall stay inside.
//   4. Objective: the volume-weighted drop of the centres along gravity.
//   5. The step is applied with exact rotations, and every pair with rows is certified again by
//      the signed distance. A particle of a pair that came closer than half the margin (or closer
//      than before, if it already was) has its move halved, up to three times, then undone; the
//      certificate is then repeated for the pairs it is in. The result is therefore certified
//      whatever the LP did.
//   6. A packing of more than CompactionOptions::block_particles is solved block by block (cubes
//      holding about that many particles, from the bottom up, the others fixed), since an LP's
//      cost grows faster than its size: one LP over 4803 particles took 91 s, blocks of about 400
//      take well under a second each.
//   7. The trust region shrinks (×0.6) when a step gains less than a fifth of the best step's gain,
//      and the compaction stops when the region is below its floor, after max_steps, or at the
//      time limit.
//
// The stages are the members of detail::LpCompaction: the broad phase of a step (begin_step), the
// blocks (blocks), and per block the pairs and their distances (measure_pairs, measure_walls), the
// LP (add_columns, add_pair_rows, add_wall_rows), the moves it gives (read_moves) and their
// application with the back-off (apply_and_back_off).
//
// Shapes: convex shapes, unions of them (rows per pair of parts), or a ShapeSet variant of them.
// The LP backend is any lp::LinearProgramSolver (lp/clp_backend.hpp): this header never sees it.
#pragma once

#include "phipack/compact/compaction_options.hpp"
#include "phipack/compact/compaction_scene.hpp"
#include "phipack/compact/detail/lp_block_program.hpp"
#include "phipack/core/thread_crew.hpp"
#include "phipack/distance/signed_distance.hpp"
#include "phipack/lp/linear_program.hpp"
#include "phipack/scene/close_pairs.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace phipack {

namespace detail {

/// One compaction by sequential LP over `at` (the packing's placements, changed in place).
template <class Shape>
class LpCompaction {
  friend class LpBlockProgram<LpCompaction>;  // the LP reads the particles and the step

 public:
  LpCompaction(const CompactionContext<Shape>& context, const CompactionOptions& options)
      : c_(context),
        options_(options),
        margin_(options.margin > 0 ? options.margin : 2e-6 * context.scene.mean_radius),
        unit_(context.scene.mean_radius),
        column_of_(c_.n, -1),
        turns_(c_.n, 1),
        active_(c_.n, 0),
        stamp_(c_.n, -1) {
    for (std::size_t i = 0; i < c_.n; ++i) largest_weight_ = std::max(largest_weight_, c_.scene.volume[i]);
    side_ = options.block_particles > 0 && c_.n > std::size_t(options.block_particles)
                ? std::cbrt(double(options.block_particles) * c_.scene.box.size.prod() / double(c_.n))
                : std::numeric_limits<double>::infinity();
  }

  /// The broad phase of a step with trust region (step, turn): the pairs it can bring within the
  /// margin, since every particle moves once, by at most its reach.
  void begin_step(double step, double turn) {
    step_ = step;
    turn_ = turn;
    double largest_reach = 0;
    centres_.resize(c_.n);
    for (std::size_t i = 0; i < c_.n; ++i) {
      centres_[i] = c_.at[i].translation;
      if (options_.is_movable(i))
        largest_reach = std::max(largest_reach, std::sqrt(3.0) * (step_ + turn_ * c_.scene.radius[i]));
    }
    candidates_.clear();
    for (const auto& [i, j] : close_pairs(centres_, c_.scene.radius, margin_ + 2 * largest_reach))
      if (options_.is_movable(std::size_t(i)) || options_.is_movable(std::size_t(j))) candidates_.emplace_back(i, j);
    pairs_near_.assign(c_.n, {});
    for (std::size_t k = 0; k < candidates_.size(); ++k) {
      pairs_near_[std::size_t(candidates_[k].first)].push_back(int(k));
      pairs_near_[std::size_t(candidates_[k].second)].push_back(int(k));
    }
  }

  /// The movable particles in blocks (cubes of about block_particles, from the bottom up), the
  /// corner shifted by half a side every other step so that no boundary stays where it was.
  [[nodiscard]] std::vector<std::vector<std::size_t>> blocks(int step_index) const {
    std::vector<std::pair<std::array<long, 3>, int>> in_block;
    const double shift = (step_index % 2) ? 0.5 * side_ : 0.0;
    for (std::size_t i = 0; i < c_.n; ++i) {
      if (!options_.is_movable(i)) continue;
      std::array<long, 3> key{0, 0, 0};
      if (std::isfinite(side_))
        for (int a = 0; a < 3; ++a) key[std::size_t(2 - a)] = long(std::floor((centres_[i][a] + shift) / side_));
      in_block.push_back({key, int(i)});  // keys (z, y, x): blocks from the bottom up
    }
    std::sort(in_block.begin(), in_block.end());
    std::vector<std::vector<std::size_t>> out;
    for (std::size_t first = 0; first < in_block.size();) {
      std::size_t last = first;
      while (last < in_block.size() && in_block[last].first == in_block[first].first) ++last;
      auto& block = out.emplace_back();
      for (std::size_t b = first; b < last; ++b) block.push_back(std::size_t(in_block[b].second));
      first = last;
    }
    return out;
  }

  /// One LP over the particles of `block`, every other particle fixed where it is now.
  template <class Solver>
  void solve_block(const std::vector<std::size_t>& block, Solver& solve, CompactionStep& info) {
    using Clock = std::chrono::steady_clock;
    activate(block);
    const auto t_distance = Clock::now();
    std::vector<StepPair> pairs = measure_pairs(block);
    info.distance_seconds += seconds_since(t_distance);
    const BlockWalls walls = measure_walls(block);
    lp::LinearProgram program;
    program_.add_columns(block, program);
    info.pairs += program_.add_pair_rows(pairs, program);
    program_.add_wall_rows(block, walls, program);
    info.rows += std::size_t(program.rows());
    info.columns += std::size_t(program.columns());
    ++info.blocks;
    const auto t_lp = Clock::now();
    const lp::LpSolution solution = solve(program);
    info.lp_seconds += seconds_since(t_lp);
    info.lp_iterations += solution.iterations;
    if (solution.status != lp::LpStatus::optimal) {
      info.status = solution.status;
      ++info.failed_blocks;
    } else {
      const BlockMoves moves = program_.read_moves(solution, block, info);
      const auto t_check = Clock::now();
      apply_and_back_off(block, pairs, walls, moves, info);
      info.distance_seconds += seconds_since(t_check);
    }
    deactivate(block);
  }

  /// The block's particles move in this LP (and may turn, until a close pair or wall says not).
  void activate(const std::vector<std::size_t>& block) {
    for (std::size_t i : block) active_[i] = 1, turns_[i] = 1;
  }
  void deactivate(const std::vector<std::size_t>& block) {
    for (std::size_t i : block) active_[i] = 0, column_of_[i] = -1;
  }

  /// The pairs that touch the block, each once, with their signed distances. A pair closer than
  /// the margin plus the turns' error bound would lose its gap to a turn: its particles only
  /// translate in this step, which the rows model exactly.
  std::vector<StepPair> measure_pairs(const std::vector<std::size_t>& block) {
    std::vector<int> near;
    for (std::size_t i : block)
      for (int k : pairs_near_[i]) near.push_back(k);
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    std::vector<StepPair> pairs(near.size());
    c_.crew.for_each(near.size(), [&](std::size_t t, int) {
      StepPair& p = pairs[t];
      p.i = std::size_t(candidates_[std::size_t(near[t])].first);
      p.j = std::size_t(candidates_[std::size_t(near[t])].second);
      double lower = std::numeric_limits<double>::infinity();
      int part = 0;
      const double within = margin_ + reach(p.i) + reach(p.j);
      for_each_convex(c_.packing.shape(p.i), c_.at[p.i], [&](const auto& ca, const Placement<double>& wa) {
        for_each_convex(c_.packing.shape(p.j), c_.at[p.j], [&](const auto& cb, const Placement<double>& wb) {
          const auto d = signed_distance(ca, wa, cb, wb);
          lower = std::min(lower, double(d.lower));
          if (d.lower <= within) p.contacts.push_back({part, d});
          ++part;
        });
      });
      p.required = kept_lower(lower, margin_);
    });
    for (const StepPair& p : pairs)
      for (const auto& c : p.contacts)
        if (c.d.value < margin_ + second_order(p.i) + second_order(p.j)) turns_[p.i] = turns_[p.j] = 0;
    return pairs;
  }

  /// Each object's slack to the walls now, and what it must keep; one too close to turn only
  /// translates.
  BlockWalls measure_walls(const std::vector<std::size_t>& block) {
    BlockWalls w{std::vector<double>(block.size()), std::vector<double>(block.size())};
    for (std::size_t b = 0; b < block.size(); ++b) {
      const std::size_t i = block[b];
      w.slack[b] = wall_slack(c_.packing.shape(i), c_.at[i], c_.scene.box.size, c_.scene.box.lid);
      w.required[b] = kept_lower(w.slack[b], 0.5 * margin_);
      if (w.slack[b] < 0.5 * margin_ + second_order(i)) turns_[i] = 0;
    }
    return w;
  }

  /// Applies the moves with exact rotations and certifies every pair with rows and every wall
  /// again; a particle of a pair or wall that came too close has its move halved, up to three
  /// times, then undone, and its pairs are certified again.
  void apply_and_back_off(const std::vector<std::size_t>& block, const std::vector<StepPair>& pairs,
                          const BlockWalls& walls, const BlockMoves& moves, CompactionStep& info) {
    std::vector<Placement<double>> before(block.size());
    std::vector<double> scale(block.size(), 0.0);
    std::vector<int> halvings(block.size(), 0);
    for (std::size_t b = 0; b < block.size(); ++b) {
      before[b] = c_.at[block[b]];
      stamp_[block[b]] = int(b);  // the particle's place in the block
      if (moves.dx[b].squaredNorm() > 0 || moves.dw[b].squaredNorm() > 0) scale[b] = 1;
    }
    const auto place = [&](std::size_t b) {
      c_.at[block[b]] = scale[b] > 0 ? moved(before[b], moves.dx[b], moves.dw[b], scale[b]) : before[b];
    };
    for (std::size_t b = 0; b < block.size(); ++b) place(b);
    std::vector<char> check_pair(pairs.size(), 0), check_wall(block.size(), 0), backed(block.size(), 0);
    std::vector<std::vector<int>> pairs_of(block.size());
    for (std::size_t t = 0; t < pairs.size(); ++t) {
      if (pairs[t].contacts.empty()) continue;
      for (std::size_t end : {pairs[t].i, pairs[t].j})
        if (active_[end]) pairs_of[std::size_t(stamp_[end])].push_back(int(t));
    }
    const auto recheck = [&](std::size_t b) {
      check_wall[b] = 1;
      for (int t : pairs_of[b]) check_pair[std::size_t(t)] = 1;
    };
    for (std::size_t b = 0; b < block.size(); ++b)
      if (scale[b] > 0) recheck(b);
    while (true) {
      std::vector<std::size_t> shrink = too_close(block, pairs, walls, check_pair, check_wall);
      bool changed = false;
      for (std::size_t b : shrink) {
        if (scale[b] == 0) continue;
        backed[b] = 1;
        scale[b] = ++halvings[b] > 3 ? 0.0 : 0.5 * scale[b];
        place(b);
        changed = true;
        recheck(b);
      }
      if (!changed) break;
    }
    for (std::size_t b = 0; b < block.size(); ++b) {
      info.backed_off += backed[b];
      info.moved += scale[b] == 1 ? 1 : 0;
      stamp_[block[b]] = -1;
    }
  }

  /// Of the pairs and walls marked for checking (the marks are cleared), the places in the block
  /// of the particles whose pair or wall came closer than it must be, sorted, each once.
  std::vector<std::size_t> too_close(const std::vector<std::size_t>& block, const std::vector<StepPair>& pairs,
                                     const BlockWalls& walls, std::vector<char>& check_pair,
                                     std::vector<char>& check_wall) {
    std::vector<int> todo;
    for (std::size_t t = 0; t < pairs.size(); ++t)
      if (check_pair[t]) todo.push_back(int(t));
    std::vector<char> bad(todo.size(), 0);
    c_.crew.for_each(todo.size(), [&](std::size_t u, int) {
      const StepPair& p = pairs[std::size_t(todo[u])];
      bad[u] = pair_lower(c_.packing.shape(p.i), c_.at[p.i], c_.packing.shape(p.j), c_.at[p.j]) < p.required;
    });
    std::vector<std::size_t> shrink;
    for (std::size_t u = 0; u < todo.size(); ++u)
      if (bad[u])
        for (std::size_t end : {pairs[std::size_t(todo[u])].i, pairs[std::size_t(todo[u])].j})
          if (active_[end]) shrink.push_back(std::size_t(stamp_[end]));
    for (std::size_t b = 0; b < block.size(); ++b)
      if (check_wall[b] && wall_slack(c_.packing.shape(block[b]), c_.at[block[b]], c_.scene.box.size,
                                      c_.scene.box.lid) < walls.required[b])
        shrink.push_back(b);
    std::fill(check_pair.begin(), check_pair.end(), 0);
    std::fill(check_wall.begin(), check_wall.end(), 0);
    std::sort(shrink.begin(), shrink.end());
    shrink.erase(std::unique(shrink.begin(), shrink.end()), shrink.end());
    return shrink;
  }

 private:
  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  /// The farthest any point of particle i moves in one step.
  [[nodiscard]] double reach(std::size_t i) const {
    return active_[i] ? std::sqrt(3.0) * (step_ + turn_ * c_.scene.radius[i]) : 0.0;
  }
  /// The bound on the first-order error of particle i's turn at any of its points.
  [[nodiscard]] double second_order(std::size_t i) const {
    return active_[i] && turns_[i] ? 1.5 * turn_ * turn_ * c_.scene.radius[i] : 0.0;
  }
  CompactionContext<Shape> c_;
  const CompactionOptions& options_;
  double margin_, unit_;       // the LP is written in units of the mean bounding radius...
  double largest_weight_ = 0;  // ...and of the heaviest particle's weight: its coefficients are of order one
  double side_ = 0;            // of a block
  double step_ = 0, turn_ = 0;
  std::vector<int> column_of_;  // first of the particle's 12 columns, while its block is solved
  std::vector<char> turns_;     // 0: the particle only translates in this step
  std::vector<char> active_;    // in the block being solved
  std::vector<int> stamp_;      // the particle's place in the block being applied
  std::vector<Vec3<double>> centres_;
  std::vector<std::pair<int, int>> candidates_;
  std::vector<std::vector<int>> pairs_near_;
  LpBlockProgram<LpCompaction> program_{*this};
};

}  // namespace detail

/// Compacts the packing (its placements change) by sequential linear programming inside its
/// container. The packing given must be inside; pairs already closer than the margin may stay so
/// but never come closer. `progress` is called after each step.
template <class Shape, lp::LinearProgramSolver Solver>
CompactionReport compact(Packing<Shape>& packing, const CompactionOptions& options, Solver&& solve,
                         const std::function<void(const CompactionStep&)>& progress = {}) {
  const detail::Stopwatch clock;
  auto [scene, at] = detail::prepare_compaction(packing, options, "compact");
  CompactionReport report;
  if (packing.empty()) return report;
  report.potential_before = report.potential_after = scene.potential(at);
  double step = options.step > 0 ? options.step : 0.02 * scene.mean_radius;
  double turn = options.turn;
  const double step_floor = options.floor * step;
  // Started once; an exception in a worker (invalid input met in a pair) reaches the caller.
  ThreadCrew crew(options.threads);
  detail::LpCompaction<Shape> lp({packing, at, scene, crew, at.size()}, options);
  double best_gain = 0;
  for (int s = 0; s < options.max_steps; ++s) {
    if (clock.seconds() > options.seconds) {
      report.stopped = CompactionStop::time;
      break;
    }
    if (step < step_floor) break;
    CompactionStep info;
    info.step = s + 1;
    info.step_size = step;
    info.turn = turn;
    lp.begin_step(step, turn);
    const double p_before = report.potential_after;
    for (const auto& block : lp.blocks(s)) lp.solve_block(block, solve, info);
    report.potential_after = scene.potential(at);
    info.potential = report.potential_after;
    info.drop = p_before - report.potential_after;
    info.seconds = clock.seconds();
    report.steps.push_back(info);
    if (progress) progress(info);
    // The trust region shrinks when a step gains less than a fifth of the best step's gain.
    best_gain = std::max(best_gain, info.drop);
    if (info.drop < 0.2 * best_gain) {
      step *= 0.6;
      turn *= 0.6;
    }
    if (s + 1 == options.max_steps) report.stopped = CompactionStop::max_steps;
  }
  packing.set_placements(std::move(at));
  report.seconds = clock.seconds();
  return report;
}

}  // namespace phipack
