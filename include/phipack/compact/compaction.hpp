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

#include "phipack/compact/compaction_scene.hpp"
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

/// Sequential linear programming's options (the container is the packing's; the rest of what
/// both compactions share is in CompactionSettings).
struct CompactionOptions : CompactionSettings {
  /// Trust region per translation coordinate, in the packing's length unit. 0 (default): 0.02 × the
  /// mean bounding radius.
  double step = 0;
  double turn = 0.02;   ///< trust region per rotation-vector coordinate, radians (default 0.02)
  double floor = 0.02;  ///< stop when the trust region has shrunk below this share of its start (default 0.02)
  int max_steps = 100;  ///< at most this many steps (default 100)
  /// Objects per block (about): larger packings are solved block by block, the rest fixed (an LP's
  /// cost grows faster than its size). 0: one LP over all. Default 400.
  int block_particles = 400;

  /// Throws invalid_input naming the first bad field.
  void validate(std::size_t objects) const {
    validate_settings(objects, "compact");
    if (!(step >= 0) || !std::isfinite(step)) throw invalid_input("phipack: compact: step must be finite and ≥ 0");
    if (!(turn >= 0) || !std::isfinite(turn)) throw invalid_input("phipack: compact: turn must be finite and ≥ 0");
    if (!(floor > 0 && floor <= 1)) throw invalid_input("phipack: compact: floor must lie in (0, 1]");
    if (max_steps < 0) throw invalid_input("phipack: compact: max_steps must be ≥ 0");
    if (block_particles < 0) throw invalid_input("phipack: compact: block_particles must be ≥ 0");
  }
};

struct CompactionStep {
  int step = 0;
  int moved = 0;       ///< particles whose move was kept in full
  int backed_off = 0;  ///< particles whose move was halved or undone
  std::size_t pairs = 0, rows = 0, columns = 0;
  double potential = 0;  ///< volume-weighted mean height of the centres (along −gravity) after the step
  double predicted = 0;  ///< the drop the LP predicted
  double drop = 0;       ///< the drop kept after backing off
  double step_size = 0, turn = 0;
  double lp_seconds = 0, distance_seconds = 0, seconds = 0;  ///< seconds: since the compaction began
  lp::LpStatus status = lp::LpStatus::optimal;               ///< of the last block whose LP failed, if any
  int lp_iterations = 0;
  int blocks = 0;         ///< LPs solved in the step
  int failed_blocks = 0;  ///< LPs the backend did not solve (their particles stay put)
};

/// Why a compaction ended.
enum class CompactionStop {
  converged,  ///< the trust region shrank below its floor
  max_steps,  ///< CompactionOptions::max_steps steps were taken
  time,       ///< the time limit was reached
};

struct CompactionReport {
  double potential_before = 0, potential_after = 0;
  std::vector<CompactionStep> steps;
  double seconds = 0;
  CompactionStop stopped = CompactionStop::converged;
};

namespace detail {

/// The world points of a convex part with n·p ≥ h(n) − depth: every such vertex of a
/// polyhedron; for other shapes the support point along n and along eight directions tilted
/// 0.3 rad about it (round shapes have no finite set of contact points, and the certificate after
/// the step catches what the sample misses).
template <ConvexShape C>
void near_points(const C& c, const Placement<double>& at, const Vec3<double>& n, double depth,
                 std::vector<Vec3<double>>& out) {
  out.clear();
  const Vec3<double> local = at.direction_to_local(n);
  if constexpr (requires { c.vertices(); }) {
    double h = -std::numeric_limits<double>::infinity();
    for (const auto& v : c.vertices()) h = std::max(h, local.dot(v));
    for (const auto& v : c.vertices())
      if (local.dot(v) >= h - depth) out.push_back(at.to_world(v));
  } else {
    const Vec3<double> s = c.support(local);
    const double h = local.dot(s);
    out.push_back(at.to_world(s));
    const Vec3<double> u = local.unitOrthogonal(), w = local.cross(u);
    constexpr double tilt = 0.3;
    for (int k = 0; k < 8; ++k) {
      const double phi = k * std::numbers::pi / 4;
      const Vec3<double> d = std::cos(tilt) * local + std::sin(tilt) * (std::cos(phi) * u + std::sin(phi) * w);
      const Vec3<double> p = c.support(d);
      if (local.dot(p) >= h - depth && (p - s).squaredNorm() > 0) out.push_back(at.to_world(p));
    }
  }
}

/// The least proven lower bound of the signed distance over all pairs of convex parts.
template <class Shape>
double pair_lower(const Shape& a, const Placement<double>& pa, const Shape& b, const Placement<double>& pb) {
  double lower = std::numeric_limits<double>::infinity();
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      lower = std::min(lower, double(signed_distance(ca, wa, cb, wb).lower));
    });
  });
  return lower;
}

/// A lower bound kept ≥ 0 stays ≥ half of itself or of the margin (round-off and the LP's
/// tolerance must not undo a step); one already below 0 (a packing given so) must not fall.
inline double kept_lower(double lower, double kept_margin) {
  return lower >= 0 ? 0.5 * std::min(kept_margin, lower) : lower;
}

/// A pair of a block's step: its objects, the lower bound it must keep, and its pairs of convex
/// parts within reach with their signed distances (in the order for_each_convex visits them).
struct StepPair {
  struct PartContact {
    int part;
    SignedDistance<double> d;
  };
  std::size_t i = 0, j = 0;
  double required = 0;
  std::vector<PartContact> contacts;
};

/// A block's objects against the walls: the slack each has now and the slack it must keep.
struct BlockWalls {
  std::vector<double> slack, required;
};

/// The moves the LP gave a block, per object of the block.
struct BlockMoves {
  std::vector<Vec3<double>> dx, dw;
};

/// One compaction by sequential LP over `at` (the packing's placements, changed in place).
template <class Shape>
class LpCompaction {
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
    add_columns(block, program);
    info.pairs += add_pair_rows(pairs, program);
    add_wall_rows(block, walls, program);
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
      const BlockMoves moves = read_moves(solution, block, info);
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

  /// Per particle of the block, (Δx / unit, ω) split into positive and negative parts, each with
  /// a small cost so that an unused coordinate is 0, not at a bound.
  void add_columns(const std::vector<std::size_t>& block, lp::LinearProgram& program) {
    for (std::size_t i : block) {
      column_of_[i] = program.columns();
      const double weight = c_.scene.volume[i] / largest_weight_;
      for (int a = 0; a < 6; ++a) {
        const double bound = a < 3 ? step_ / unit_ : (turns_[i] ? turn_ : 0.0);
        const double gain = a < 3 ? weight * c_.scene.up[a] : 0.0;  // cost of +1 along a: the rise of the potential
        const double idle = a < 3 ? 1e-3 * weight : 1e-2 * weight * c_.scene.radius[i] / unit_;
        program.add_column(gain + idle, 0, bound);   // positive part
        program.add_column(-gain + idle, 0, bound);  // negative part
      }
    }
  }

  /// The rows of the pairs: the points of A near the contact stay on A's side of a plane with the
  /// pair's normal, B's on B's side, by the margin plus the turns' error bound. Returns the
  /// number of pairs with rows.
  std::size_t add_pair_rows(const std::vector<StepPair>& pairs, lp::LinearProgram& program) {
    std::size_t with_rows = 0;
    for (const StepPair& p : pairs) {
      if (p.contacts.empty()) continue;
      ++with_rows;
      const double both = reach(p.i) + reach(p.j);
      int part = 0;
      std::size_t next = 0;  // p.contacts is in the order the parts are visited
      for_each_convex(c_.packing.shape(p.i), c_.at[p.i], [&](const auto& ca, const Placement<double>& wa) {
        for_each_convex(c_.packing.shape(p.j), c_.at[p.j], [&](const auto& cb, const Placement<double>& wb) {
          const int here = part++;
          if (next == p.contacts.size() || p.contacts[next].part != here) return;
          add_contact_rows(p, p.contacts[next++].d, both, ca, wa, cb, wb, program);
        });
      });
    }
    return with_rows;
  }

  /// The rows of one pair of convex parts. A pair closer than it must be now (a contact of the
  /// packing given) may use the deficit as slack, at a cost far above any gain of potential, so
  /// the LP opens the gap where it can.
  template <class A, class B>
  void add_contact_rows(const StepPair& p, const SignedDistance<double>& d, double both, const A& ca,
                        const Placement<double>& wa, const B& cb, const Placement<double>& wb,
                        lp::LinearProgram& program) {
    const Vec3<double> nrm = d.normal;
    const double gap = d.value;
    const double high_a = support_value(ca, wa, nrm), low_b = -support_value(cb, wb, Vec3<double>(-nrm));
    const double mu0 = 0.5 * (high_a + low_b);
    const double need = margin_ + second_order(p.i) + second_order(p.j);
    const double deficit = std::max(0.0, need - gap);
    const int mu = program.add_column(0, -both / unit_, both / unit_);
    const int slack = deficit > 0 ? program.add_column(penalty, 0, deficit / unit_) : -1;
    const double depth = 0.5 * std::max(gap, 0.0) + 2 * both + margin_;
    near_points(ca, wa, nrm, depth, points_);
    for (const auto& q : points_) {
      const int row = program.add_row(-lp::infinity, (mu0 - 0.5 * need - nrm.dot(q)) / unit_);
      add_point(program, row, p.i, q, nrm);
      program.add_entry(row, mu, -1);
      if (slack >= 0) program.add_entry(row, slack, -0.5);
    }
    near_points(cb, wb, Vec3<double>(-nrm), depth, points_);
    for (const auto& q : points_) {
      const int row = program.add_row((mu0 + 0.5 * need - nrm.dot(q)) / unit_, lp::infinity);
      add_point(program, row, p.j, q, nrm);
      program.add_entry(row, mu, -1);
      if (slack >= 0) program.add_entry(row, slack, 0.5);
    }
  }

  /// The rows of the walls: the points of a particle near a wall stay inside by half the margin.
  void add_wall_rows(const std::vector<std::size_t>& block, const BlockWalls& walls, lp::LinearProgram& program) {
    for (std::size_t b = 0; b < block.size(); ++b) {
      const std::size_t i = block[b];
      if (walls.slack[b] > margin_ + reach(i)) continue;
      for_each_convex(c_.packing.shape(i), c_.at[i], [&](const auto& c, const Placement<double>& w) {
        for (int axis = 0; axis < 3; ++axis)
          for (int side_of = 0; side_of < 2; ++side_of) {
            if (side_of == 1 && axis == 2 && !c_.scene.box.lid) continue;
            Vec3<double> e = Vec3<double>::Zero();
            e[axis] = side_of == 0 ? -1 : 1;
            const double bound = side_of == 0 ? 0.0 : c_.scene.box.size[axis];  // e·p ≤ bound
            const double slack = bound - support_value(c, w, e);
            if (slack > margin_ + reach(i)) continue;
            const double need = 0.5 * margin_ + second_order(i);
            const double deficit = std::max(0.0, need - slack);
            const int relax = deficit > 0 ? program.add_column(penalty, 0, deficit / unit_) : -1;
            near_points(c, w, e, 2 * reach(i) + margin_ + std::max(slack, 0.0), points_);
            for (const auto& q : points_) {
              const int row = program.add_row(-lp::infinity, (bound - need - e.dot(q)) / unit_);
              add_point(program, row, i, q, e);
              if (relax >= 0) program.add_entry(row, relax, -1);
            }
          }
      });
    }
  }

  /// The block's moves from the LP's solution, and the drop it predicts.
  BlockMoves read_moves(const lp::LpSolution& solution, const std::vector<std::size_t>& block,
                        CompactionStep& info) const {
    BlockMoves m{std::vector<Vec3<double>>(block.size(), Vec3<double>::Zero()),
                 std::vector<Vec3<double>>(block.size(), Vec3<double>::Zero())};
    for (std::size_t b = 0; b < block.size(); ++b) {
      const std::size_t i = block[b];
      const auto first = std::size_t(column_of_[i]);
      for (int a = 0; a < 6; ++a) {
        const double v = solution.x[first + std::size_t(2 * a)] - solution.x[first + std::size_t(2 * a + 1)];
        if (a < 3)
          m.dx[b][a] = v * unit_;
        else
          m.dw[b][a - 3] = turns_[i] ? v : 0.0;
      }
      info.predicted += c_.scene.volume[i] / c_.scene.total_volume * -c_.scene.up.dot(m.dx[b]);
    }
    return m;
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
  static constexpr double penalty = 10;  // per unit of a row's deficit: ten times the largest gain per unit of drop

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
  void add_term(lp::LinearProgram& program, int row, std::size_t i, int a, double g) const {
    program.add_entry(row, column_of_[i] + 2 * a, g);
    program.add_entry(row, column_of_[i] + 2 * a + 1, -g);
  }
  /// Row entries for a point p of particle i moving along e: e·Δx + ((p − c) × e)·ω, over unit.
  void add_point(lp::LinearProgram& program, int row, std::size_t i, const Vec3<double>& p,
                 const Vec3<double>& e) const {
    if (column_of_[i] < 0) return;
    const Vec3<double> lever = (p - c_.at[i].translation).cross(e) / unit_;
    for (int a = 0; a < 3; ++a) {
      if (e[a] != 0) add_term(program, row, i, a, e[a]);
      if (turns_[i] && lever[a] != 0) add_term(program, row, i, 3 + a, lever[a]);
    }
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
  std::vector<Vec3<double>> points_;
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
