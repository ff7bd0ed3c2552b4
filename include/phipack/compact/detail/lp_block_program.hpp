// The linear program of one block of the LP compaction (compact/compaction.hpp): its columns
// (each particle's move and turn, split into positive and negative parts), the rows that keep each
// close pair on its sides of a separating plane and each particle inside the walls, by the margin
// plus the turns' error bound, and the moves read back from its solution. A piece of
// detail::LpCompaction, whose particles, trust region and contacts it reads.
#pragma once

#include "phipack/compact/compaction_options.hpp"
#include "phipack/compact/detail/lp_contacts.hpp"
#include "phipack/lp/linear_program.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace phipack::detail {

/// The LP of one block (`Run` is detail::LpCompaction<Shape>).
template <class Run>
class LpBlockProgram {
 public:
  explicit LpBlockProgram(Run& run) : run_(run) {}

  /// Per particle of the block, (Δx / unit, ω) split into positive and negative parts, each with
  /// a small cost so that an unused coordinate is 0, not at a bound.
  void add_columns(const std::vector<std::size_t>& block, lp::LinearProgram& program) {
    for (std::size_t i : block) {
      run_.column_of_[i] = program.columns();
      const double weight = run_.c_.scene.volume[i] / run_.largest_weight_;
      for (int a = 0; a < 6; ++a) {
        const double bound = a < 3 ? run_.step_ / run_.unit_ : (run_.turns_[i] ? run_.turn_ : 0.0);
        const double gain =
            a < 3 ? weight * run_.c_.scene.up[a] : 0.0;  // cost of +1 along a: the rise of the potential
        const double idle = a < 3 ? 1e-3 * weight : 1e-2 * weight * run_.c_.scene.radius[i] / run_.unit_;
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
      const double both = run_.reach(p.i) + run_.reach(p.j);
      int part = 0;
      std::size_t next = 0;  // p.contacts is in the order the parts are visited
      for_each_convex(run_.c_.packing.shape(p.i), run_.c_.at[p.i], [&](const auto& ca, const Placement<double>& wa) {
        for_each_convex(run_.c_.packing.shape(p.j), run_.c_.at[p.j], [&](const auto& cb, const Placement<double>& wb) {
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
    const double need = run_.margin_ + run_.second_order(p.i) + run_.second_order(p.j);
    const double deficit = std::max(0.0, need - gap);
    const int mu = program.add_column(0, -both / run_.unit_, both / run_.unit_);
    const int slack = deficit > 0 ? program.add_column(penalty, 0, deficit / run_.unit_) : -1;
    const double depth = 0.5 * std::max(gap, 0.0) + 2 * both + run_.margin_;
    near_points(ca, wa, nrm, depth, points_);
    for (const auto& q : points_) {
      const int row = program.add_row(-lp::infinity, (mu0 - 0.5 * need - nrm.dot(q)) / run_.unit_);
      add_point(program, row, p.i, q, nrm);
      program.add_entry(row, mu, -1);
      if (slack >= 0) program.add_entry(row, slack, -0.5);
    }
    near_points(cb, wb, Vec3<double>(-nrm), depth, points_);
    for (const auto& q : points_) {
      const int row = program.add_row((mu0 + 0.5 * need - nrm.dot(q)) / run_.unit_, lp::infinity);
      add_point(program, row, p.j, q, nrm);
      program.add_entry(row, mu, -1);
      if (slack >= 0) program.add_entry(row, slack, 0.5);
    }
  }

  /// The rows of the walls: the points of a particle near a wall stay inside by half the margin.
  void add_wall_rows(const std::vector<std::size_t>& block, const BlockWalls& walls, lp::LinearProgram& program) {
    for (std::size_t b = 0; b < block.size(); ++b) {
      const std::size_t i = block[b];
      if (walls.slack[b] > run_.margin_ + run_.reach(i)) continue;
      for_each_convex(run_.c_.packing.shape(i), run_.c_.at[i], [&](const auto& c, const Placement<double>& w) {
        for (int axis = 0; axis < 3; ++axis)
          for (int side_of = 0; side_of < 2; ++side_of) {
            if (side_of == 1 && axis == 2 && !run_.c_.scene.box.lid) continue;
            Vec3<double> e = Vec3<double>::Zero();
            e[axis] = side_of == 0 ? -1 : 1;
            const double bound = side_of == 0 ? 0.0 : run_.c_.scene.box.size[axis];  // e·p ≤ bound
            const double slack = bound - support_value(c, w, e);
            if (slack > run_.margin_ + run_.reach(i)) continue;
            const double need = 0.5 * run_.margin_ + run_.second_order(i);
            const double deficit = std::max(0.0, need - slack);
            const int relax = deficit > 0 ? program.add_column(penalty, 0, deficit / run_.unit_) : -1;
            near_points(c, w, e, 2 * run_.reach(i) + run_.margin_ + std::max(slack, 0.0), points_);
            for (const auto& q : points_) {
              const int row = program.add_row(-lp::infinity, (bound - need - e.dot(q)) / run_.unit_);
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
      const auto first = std::size_t(run_.column_of_[i]);
      for (int a = 0; a < 6; ++a) {
        const double v = solution.x[first + std::size_t(2 * a)] - solution.x[first + std::size_t(2 * a + 1)];
        if (a < 3)
          m.dx[b][a] = v * run_.unit_;
        else
          m.dw[b][a - 3] = run_.turns_[i] ? v : 0.0;
      }
      info.predicted += run_.c_.scene.volume[i] / run_.c_.scene.total_volume * -run_.c_.scene.up.dot(m.dx[b]);
    }
    return m;
  }

 private:
  static constexpr double penalty = 10;  // per unit of a row's deficit: ten times the largest gain per unit of drop

  void add_term(lp::LinearProgram& program, int row, std::size_t i, int a, double g) const {
    program.add_entry(row, run_.column_of_[i] + 2 * a, g);
    program.add_entry(row, run_.column_of_[i] + 2 * a + 1, -g);
  }
  /// Row entries for a point p of particle i moving along e: e·Δx + ((p − c) × e)·ω, over unit.
  void add_point(lp::LinearProgram& program, int row, std::size_t i, const Vec3<double>& p,
                 const Vec3<double>& e) const {
    if (run_.column_of_[i] < 0) return;
    const Vec3<double> lever = (p - run_.c_.at[i].translation).cross(e) / run_.unit_;
    for (int a = 0; a < 3; ++a) {
      if (e[a] != 0) add_term(program, row, i, a, e[a]);
      if (run_.turns_[i] && lever[a] != 0) add_term(program, row, i, 3 + a, lever[a]);
    }
  }

  Run& run_;
  std::vector<Vec3<double>> points_;  ///< scratch: a part's points near a plane
};

}  // namespace phipack::detail
