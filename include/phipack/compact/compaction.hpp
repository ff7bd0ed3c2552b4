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
// Shapes: convex shapes, unions of them (rows per pair of parts), or a ShapeSet variant of them.
// The LP backend is any lp::LinearProgramSolver (lp/clp_backend.hpp): this header never sees it.
#pragma once

#include "phipack/core/thread_crew.hpp"
#include "phipack/distance/signed_distance.hpp"
#include "phipack/lp/linear_program.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/shape_set.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace phipack {

struct CompactionOptions {
  Vec3<double> container = Vec3<double>::Zero();  ///< the cuboid [0, l] × [0, w] × [0, h]
  bool lid = true;                                ///< z = h is a wall (else only the sides and floor)
  Vec3<double> gravity{0, 0, -1};                 ///< the direction the potential falls along
  double step = 0;      ///< trust region per translation coordinate; 0: 0.02 × the mean bounding radius
  double turn = 0.02;   ///< trust region per rotation-vector coordinate, radians
  double margin = 0;    ///< gap every row keeps; 0: 2e-6 × the mean bounding radius
  double floor = 0.02;  ///< stop when the trust region has shrunk below this share of its start
  int max_steps = 100;
  double seconds = std::numeric_limits<double>::infinity();  ///< wall-time limit
  std::vector<char> movable;                                 ///< per particle, 1 if it may move; empty: all
  /// Particles per block (about): larger packings are solved block by block, the rest fixed.
  /// 0: one LP over all.
  int block_particles = 400;
  int threads = 1;  ///< for the signed distances (each LP is one solve)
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

struct CompactionReport {
  double potential_before = 0, potential_after = 0;
  std::vector<CompactionStep> steps;
  double seconds = 0;
  std::string stopped;  ///< "converged", "max_steps" or "time"
};

namespace detail {

/// f(convex piece, its world placement) for a convex shape, each part of a union, or the member
/// of a ShapeSet.
template <class Shape, class F>
void for_each_convex(const Shape& shape, const Placement<double>& at, F&& f) {
  if constexpr (AnyShapeSet<Shape>) {
    std::visit([&](const auto& member) { for_each_convex(member, at, f); }, shape);
  } else if constexpr (ConvexShape<Shape>) {
    f(shape, at);
  } else {
    shape.for_each_part([&](const auto& part) { for_each_convex(part.shape, at.compose(part.placement), f); });
  }
}

template <class Shape>
double volume_of(const Shape& shape) {
  if constexpr (AnyShapeSet<Shape>)
    return std::visit([](const auto& member) { return double(member.volume()); }, shape);
  else
    return double(shape.volume());
}

template <class Shape>
double radius_of_shape(const Shape& shape) {
  if constexpr (AnyShapeSet<Shape>)
    return double(bounding_radius(shape));
  else
    return double(shape.bounding_radius());
}

/// The world points of a convex piece with n·p ≥ h(n) − depth: every such vertex of a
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

/// The placement moved by s·(Δx, ω): translation + s·Δx, rotation exp(s·ω) · rotation.
inline Placement<double> moved(const Placement<double>& p, const Vec3<double>& dx, const Vec3<double>& w, double s) {
  Placement<double> q = p;
  q.translation += s * dx;
  const double angle = s * w.norm();
  if (angle > 0) {
    q.rotation = Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() * p.rotation;
    // Re-orthonormalise: many small turns must not let the rotation drift from SO(3).
    const Eigen::Quaterniond qq(q.rotation);
    q.rotation = qq.normalized().toRotationMatrix();
  }
  return q;
}

/// The least proven lower bound of the signed distance over all pairs of convex pieces.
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

/// The least slack of a shape inside the container's walls (negative: outside).
template <class Shape>
double wall_slack(const Shape& shape, const Placement<double>& at, const Vec3<double>& box, bool lid) {
  double slack = std::numeric_limits<double>::infinity();
  for_each_convex(shape, at, [&](const auto& c, const Placement<double>& w) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3<double> e = Vec3<double>::Zero();
      e[axis] = 1;
      slack = std::min(slack, -support_value(c, w, Vec3<double>(-e)));  // the low wall at 0
      if (axis < 2 || lid) slack = std::min(slack, box[axis] - support_value(c, w, e));
    }
  });
  return slack;
}

/// What both compactions measure of a scene once they have checked it: one shape index in range
/// and one proper placement per particle, a positive finite container, a non-zero gravity and a
/// movable flag per particle (or none).
struct CompactionScene {
  std::vector<double> radius, volume;  ///< bounding radius and volume per particle
  double total_volume = 0, mean_radius = 0, largest_radius = 0;
  int shape_count = 0;  ///< 1 + the largest shape index used
  Vec3<double> up;      ///< against gravity, unit

  /// The volume-weighted mean height of the centres.
  [[nodiscard]] double potential(const std::vector<Placement<double>>& at) const {
    double p = 0;
    for (std::size_t i = 0; i < at.size(); ++i) p += volume[i] * up.dot(at[i].translation);
    return p / total_volume;
  }
};

template <class Shape>
CompactionScene compaction_scene(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                                 const std::vector<Placement<double>>& placements, const Vec3<double>& container,
                                 const Vec3<double>& gravity, const std::vector<char>& movable,
                                 const std::string& who) {
  const std::size_t n = placements.size();
  if (shape_of.size() != n) throw invalid_input("phipack: " + who + " needs one shape index per placement");
  if (!movable.empty() && movable.size() != n)
    throw invalid_input("phipack: " + who + ": movable needs one entry per particle");
  require_finite(container, "compaction container");
  if (!(container.array() > 0).all()) throw invalid_input("phipack: " + who + " needs a container with positive sides");
  require_finite(gravity, "compaction gravity");
  if (!(gravity.norm() > 0)) throw invalid_input("phipack: " + who + " needs a non-zero gravity direction");
  CompactionScene scene;
  scene.radius.resize(n);
  scene.volume.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = shape_of[i];
    if (k < 0 || std::size_t(k) >= shapes.size())
      throw invalid_input("phipack: " + who + ": a shape index is out of range");
    check_placement(placements[i], "compaction placement");
    scene.radius[i] = radius_of_shape(shapes[std::size_t(k)]);
    scene.volume[i] = volume_of(shapes[std::size_t(k)]);
    scene.total_volume += scene.volume[i];
    scene.mean_radius += scene.radius[i];
    scene.largest_radius = std::max(scene.largest_radius, scene.radius[i]);
    scene.shape_count = std::max(scene.shape_count, k + 1);
  }
  if (n > 0) scene.mean_radius /= double(n);
  scene.up = -gravity.normalized();
  return scene;
}

}  // namespace detail

/// Compacts particle i = shapes[shape_of[i]] at placements[i] (changed in place) by sequential
/// linear programming. The packing given must be inside the container; pairs already closer than
/// the margin may stay so but never come closer. `progress` is called after each step.
template <class Shape, lp::LinearProgramSolver Solver>
CompactionReport compact(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                         std::vector<Placement<double>>& placements, const CompactionOptions& options, Solver&& solve,
                         const std::function<void(const CompactionStep&)>& progress = {}) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const std::size_t n = placements.size();
  const detail::CompactionScene scene = detail::compaction_scene(shapes, shape_of, placements, options.container,
                                                                 options.gravity, options.movable, "compact");
  if (!(options.turn >= 0) || !(options.step >= 0) || !(options.margin >= 0) || !std::isfinite(options.turn) ||
      !std::isfinite(options.step) || !std::isfinite(options.margin))
    throw invalid_input("phipack: compact needs a finite step, turn and margin ≥ 0");
  if (!(options.floor > 0 && options.floor <= 1)) throw invalid_input("phipack: compact needs a floor in (0, 1]");
  if (options.block_particles < 0) throw invalid_input("phipack: compact needs block_particles ≥ 0");
  const std::vector<double>& radius = scene.radius;
  const std::vector<double>& volume = scene.volume;
  const double total_volume = scene.total_volume, mean_radius = scene.mean_radius;
  CompactionReport report;
  if (n == 0) return report;
  const Vec3<double>& up = scene.up;
  const double margin = options.margin > 0 ? options.margin : 2e-6 * mean_radius;
  double step = options.step > 0 ? options.step : 0.02 * mean_radius;
  double turn = options.turn;
  const double step_floor = options.floor * step;
  const auto movable = [&](std::size_t i) { return options.movable.empty() || options.movable[i] != 0; };
  const auto potential = [&] { return scene.potential(placements); };
  report.potential_before = report.potential_after = potential();

  // Started once; an exception in a worker (invalid input met in a pair) reaches the caller.
  ThreadCrew crew(options.threads);
  std::vector<int> column_of(n, -1);  // first of the particle's 12 columns, while its block is solved
  std::vector<char> turns(n, 1);      // 0: the particle only translates in this step
  std::vector<char> active(n, 0);     // in the block being solved
  double largest_weight = 0;
  for (std::size_t i = 0; i < n; ++i) largest_weight = std::max(largest_weight, volume[i]);
  // The LP is written in units of the mean bounding radius and of the heaviest particle's weight,
  // so that its coefficients are of order one whatever the packing's units.
  const double unit = mean_radius;
  // Blocks: an LP's cost grows faster than its size (the interior-point factorisation fills in),
  // so a large packing is solved block by block, the others fixed, the blocks' corner shifted by
  // half a side every other step so that no boundary stays where it was.
  const double side = options.block_particles > 0 && n > std::size_t(options.block_particles)
                          ? std::cbrt(double(options.block_particles) * options.container.prod() / double(n))
                          : std::numeric_limits<double>::infinity();
  std::vector<Vec3<double>> centres(n);
  std::vector<int> stamp(n, -1);
  double best_gain = 0;
  for (int s = 0; s < options.max_steps; ++s) {
    if (since(start) > options.seconds) {
      report.stopped = "time";
      break;
    }
    if (step < step_floor) {
      report.stopped = "converged";
      break;
    }
    CompactionStep info;
    info.step = s + 1;
    info.step_size = step;
    info.turn = turn;
    // The farthest any point of particle i moves in one step, and the bound on the first-order
    // error of its turn at any of its points.
    const auto reach = [&](std::size_t i) { return active[i] ? std::sqrt(3.0) * (step + turn * radius[i]) : 0.0; };
    const auto second_order = [&](std::size_t i) {
      return active[i] && turns[i] ? 1.5 * turn * turn * radius[i] : 0.0;
    };
    double largest_reach = 0;
    for (std::size_t i = 0; i < n; ++i) {
      centres[i] = placements[i].translation;
      if (movable(i)) largest_reach = std::max(largest_reach, std::sqrt(3.0) * (step + turn * radius[i]));
    }
    // Every particle moves once per step, by at most its reach: pairs further apart now than the
    // margin plus twice the largest reach can not meet in this step.
    std::vector<std::pair<int, int>> candidates;
    for (const auto& [i, j] : close_pairs(centres, radius, margin + 2 * largest_reach))
      if (movable(std::size_t(i)) || movable(std::size_t(j))) candidates.emplace_back(i, j);
    std::vector<std::vector<int>> pairs_near(n);
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      pairs_near[std::size_t(candidates[k].first)].push_back(int(k));
      pairs_near[std::size_t(candidates[k].second)].push_back(int(k));
    }
    struct PieceContact {
      int piece;  ///< which pair of pieces, in the order for_each_convex visits them
      SignedDistance<double> d;
    };
    // A lower bound kept ≥ 0 stays ≥ half of itself or of the margin (round-off and the LP's
    // tolerance must not undo a step); one already below 0 (a packing given so) must not fall.
    const auto keep = [&](double lower, double kept_margin) {
      return lower >= 0 ? 0.5 * std::min(kept_margin, lower) : lower;
    };
    constexpr double penalty = 10;  // per unit of a row's deficit: ten times the largest gain per unit of drop

    // One LP over the particles of `block`, every other particle fixed where it is now.
    const auto solve_block = [&](const std::vector<std::size_t>& block) {
      // ---- The pairs that touch the block, each once, and their signed distances.
      std::vector<int> near;
      for (std::size_t i : block)
        for (int k : pairs_near[i]) near.push_back(k);
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      const auto t_distance = Clock::now();
      std::vector<double> required(near.size());
      std::vector<std::vector<PieceContact>> contacts(near.size());
      crew.for_each(near.size(), [&](std::size_t t, int) {
        // (Not a structured binding: the lambdas below use i and j, which Clang before 16 cannot capture.)
        const int i = candidates[std::size_t(near[t])].first, j = candidates[std::size_t(near[t])].second;
        const auto& a = shapes[std::size_t(shape_of[std::size_t(i)])];
        const auto& b = shapes[std::size_t(shape_of[std::size_t(j)])];
        double lower = std::numeric_limits<double>::infinity();
        int piece = 0;
        detail::for_each_convex(a, placements[std::size_t(i)], [&](const auto& ca, const Placement<double>& wa) {
          detail::for_each_convex(b, placements[std::size_t(j)], [&](const auto& cb, const Placement<double>& wb) {
            const auto d = signed_distance(ca, wa, cb, wb);
            lower = std::min(lower, double(d.lower));
            if (d.lower <= margin + reach(std::size_t(i)) + reach(std::size_t(j))) contacts[t].push_back({piece, d});
            ++piece;
          });
        });
        required[t] = keep(lower, margin);
      });
      info.distance_seconds += since(t_distance);
      // A pair closer than the margin plus the turns' error bound would lose its gap to a turn:
      // its particles only translate in this step, which the rows model exactly.
      for (std::size_t t = 0; t < near.size(); ++t) {
        const auto i = std::size_t(candidates[std::size_t(near[t])].first);
        const auto j = std::size_t(candidates[std::size_t(near[t])].second);
        for (const auto& c : contacts[t])
          if (c.d.value < margin + second_order(i) + second_order(j)) turns[i] = turns[j] = 0;
      }
      std::vector<double> wall_slack0(block.size()), wall_required(block.size());
      for (std::size_t b = 0; b < block.size(); ++b) {
        const std::size_t i = block[b];
        wall_slack0[b] =
            detail::wall_slack(shapes[std::size_t(shape_of[i])], placements[i], options.container, options.lid);
        wall_required[b] = keep(wall_slack0[b], 0.5 * margin);
        if (wall_slack0[b] < 0.5 * margin + second_order(i)) turns[i] = 0;
      }

      // ---- Columns: per particle of the block, (Δx / unit, ω) split into positive and negative parts.
      lp::LinearProgram program;
      for (std::size_t i : block) {
        column_of[i] = program.columns();
        const double weight = volume[i] / largest_weight;
        for (int a = 0; a < 6; ++a) {
          const double bound = a < 3 ? step / unit : (turns[i] ? turn : 0.0);
          const double gain = a < 3 ? weight * up[a] : 0.0;  // cost of +1 along a: the rise of the potential
          const double idle = a < 3 ? 1e-3 * weight : 1e-2 * weight * radius[i] / unit;
          program.add_column(gain + idle, 0, bound);   // positive part
          program.add_column(-gain + idle, 0, bound);  // negative part
        }
      }
      const auto add_term = [&](int row, std::size_t i, int a, double g) {
        program.add_entry(row, column_of[i] + 2 * a, g);
        program.add_entry(row, column_of[i] + 2 * a + 1, -g);
      };
      // Row for a point p of particle i moving along e: e·Δx + ((p − c) × e)·ω, over unit.
      const auto add_point = [&](int row, std::size_t i, const Vec3<double>& p, const Vec3<double>& e) {
        if (column_of[i] < 0) return;
        const Vec3<double> lever = (p - placements[i].translation).cross(e) / unit;
        for (int a = 0; a < 3; ++a) {
          if (e[a] != 0) add_term(row, i, a, e[a]);
          if (turns[i] && lever[a] != 0) add_term(row, i, 3 + a, lever[a]);
        }
      };

      // ---- Rows of the pairs, then of the walls.
      std::vector<Vec3<double>> points;
      for (std::size_t t = 0; t < near.size(); ++t) {
        if (contacts[t].empty()) continue;
        ++info.pairs;
        const auto i = std::size_t(candidates[std::size_t(near[t])].first);
        const auto j = std::size_t(candidates[std::size_t(near[t])].second);
        const auto& a = shapes[std::size_t(shape_of[i])];
        const auto& b = shapes[std::size_t(shape_of[j])];
        const double both = reach(i) + reach(j);
        int piece = 0;
        std::size_t next = 0;  // contacts[t] is in the order the pieces are visited
        detail::for_each_convex(a, placements[i], [&](const auto& ca, const Placement<double>& wa) {
          detail::for_each_convex(b, placements[j], [&](const auto& cb, const Placement<double>& wb) {
            const int here = piece++;
            if (next == contacts[t].size() || contacts[t][next].piece != here) return;
            const SignedDistance<double>& d = contacts[t][next++].d;
            const Vec3<double> nrm = d.normal;
            const double gap = d.value;
            const double high_a = support_value(ca, wa, nrm), low_b = -support_value(cb, wb, Vec3<double>(-nrm));
            const double mu0 = 0.5 * (high_a + low_b);
            // Every row asks for the margin plus the turns' error bound. A pair closer than that
            // now (a contact of the packing given) may use the deficit as slack, at a cost far
            // above any gain of potential, so the LP opens the gap where it can.
            const double need = margin + second_order(i) + second_order(j);
            const double deficit = std::max(0.0, need - gap);
            const int mu = program.add_column(0, -both / unit, both / unit);
            const int slack = deficit > 0 ? program.add_column(penalty, 0, deficit / unit) : -1;
            const double depth = 0.5 * std::max(gap, 0.0) + 2 * both + margin;
            detail::near_points(ca, wa, nrm, depth, points);
            for (const auto& p : points) {
              const int row = program.add_row(-lp::infinity, (mu0 - 0.5 * need - nrm.dot(p)) / unit);
              add_point(row, i, p, nrm);
              program.add_entry(row, mu, -1);
              if (slack >= 0) program.add_entry(row, slack, -0.5);
            }
            detail::near_points(cb, wb, Vec3<double>(-nrm), depth, points);
            for (const auto& p : points) {
              const int row = program.add_row((mu0 + 0.5 * need - nrm.dot(p)) / unit, lp::infinity);
              add_point(row, j, p, nrm);
              program.add_entry(row, mu, -1);
              if (slack >= 0) program.add_entry(row, slack, 0.5);
            }
          });
        });
      }
      for (std::size_t b = 0; b < block.size(); ++b) {
        const std::size_t i = block[b];
        if (wall_slack0[b] > margin + reach(i)) continue;
        detail::for_each_convex(
            shapes[std::size_t(shape_of[i])], placements[i], [&](const auto& c, const Placement<double>& w) {
              for (int axis = 0; axis < 3; ++axis)
                for (int side_of = 0; side_of < 2; ++side_of) {
                  if (side_of == 1 && axis == 2 && !options.lid) continue;
                  Vec3<double> e = Vec3<double>::Zero();
                  e[axis] = side_of == 0 ? -1 : 1;
                  const double bound = side_of == 0 ? 0.0 : options.container[axis];  // e·p ≤ bound
                  const double slack = bound - support_value(c, w, e);
                  if (slack > margin + reach(i)) continue;
                  const double need = 0.5 * margin + second_order(i);
                  const double deficit = std::max(0.0, need - slack);
                  const int relax = deficit > 0 ? program.add_column(penalty, 0, deficit / unit) : -1;
                  detail::near_points(c, w, e, 2 * reach(i) + margin + std::max(slack, 0.0), points);
                  for (const auto& p : points) {
                    const int row = program.add_row(-lp::infinity, (bound - need - e.dot(p)) / unit);
                    add_point(row, i, p, e);
                    if (relax >= 0) program.add_entry(row, relax, -1);
                  }
                }
            });
      }
      info.rows += std::size_t(program.rows());
      info.columns += std::size_t(program.columns());
      ++info.blocks;

      // ---- Solve.
      const auto t_lp = Clock::now();
      const lp::LpSolution solution = solve(program);
      info.lp_seconds += since(t_lp);
      info.lp_iterations += solution.iterations;
      if (solution.status != lp::LpStatus::optimal) {
        info.status = solution.status;
        ++info.failed_blocks;
        return;
      }
      std::vector<Vec3<double>> dx(block.size(), Vec3<double>::Zero()), dw(block.size(), Vec3<double>::Zero());
      for (std::size_t b = 0; b < block.size(); ++b) {
        const std::size_t i = block[b];
        for (int a = 0; a < 6; ++a) {
          const double v =
              solution.x[std::size_t(column_of[i] + 2 * a)] - solution.x[std::size_t(column_of[i] + 2 * a + 1)];
          if (a < 3)
            dx[b][a] = v * unit;
          else
            dw[b][a - 3] = turns[i] ? v : 0.0;
        }
        info.predicted += volume[i] / total_volume * -up.dot(dx[b]);
      }

      // ---- Apply, certify, back off.
      std::vector<Placement<double>> before(block.size());
      std::vector<double> scale(block.size(), 0.0);
      std::vector<int> halvings(block.size(), 0);
      for (std::size_t b = 0; b < block.size(); ++b) {
        before[b] = placements[block[b]];
        stamp[block[b]] = int(b);  // the particle's place in the block
        if (dx[b].squaredNorm() > 0 || dw[b].squaredNorm() > 0) scale[b] = 1;
      }
      const auto place = [&](std::size_t b) {
        placements[block[b]] = scale[b] > 0 ? detail::moved(before[b], dx[b], dw[b], scale[b]) : before[b];
      };
      for (std::size_t b = 0; b < block.size(); ++b) place(b);
      const auto t_check = Clock::now();
      std::vector<char> check_pair(near.size(), 0), check_wall(block.size(), 0), bad_pair(near.size(), 0);
      std::vector<char> backed(block.size(), 0);
      std::vector<std::vector<int>> near_of(block.size());
      for (std::size_t t = 0; t < near.size(); ++t) {
        if (contacts[t].empty()) continue;
        for (int end : {candidates[std::size_t(near[t])].first, candidates[std::size_t(near[t])].second})
          if (active[std::size_t(end)]) near_of[std::size_t(stamp[std::size_t(end)])].push_back(int(t));
      }
      for (std::size_t b = 0; b < block.size(); ++b)
        if (scale[b] > 0) {
          check_wall[b] = 1;
          for (int t : near_of[b]) check_pair[std::size_t(t)] = 1;
        }
      std::vector<int> todo;
      while (true) {
        todo.clear();
        for (std::size_t t = 0; t < near.size(); ++t)
          if (check_pair[t]) todo.push_back(int(t));
        crew.for_each(todo.size(), [&](std::size_t u, int) {
          const auto t = std::size_t(todo[u]);
          const auto i = std::size_t(candidates[std::size_t(near[t])].first);
          const auto j = std::size_t(candidates[std::size_t(near[t])].second);
          bad_pair[t] = detail::pair_lower(shapes[std::size_t(shape_of[i])], placements[i],
                                           shapes[std::size_t(shape_of[j])], placements[j]) < required[t];
        });
        std::vector<std::size_t> shrink;
        for (int t : todo)
          if (bad_pair[std::size_t(t)]) {
            bad_pair[std::size_t(t)] = 0;
            for (int end : {candidates[std::size_t(near[std::size_t(t)])].first,
                            candidates[std::size_t(near[std::size_t(t)])].second})
              if (active[std::size_t(end)]) shrink.push_back(std::size_t(stamp[std::size_t(end)]));
          }
        for (std::size_t b = 0; b < block.size(); ++b)
          if (check_wall[b] && detail::wall_slack(shapes[std::size_t(shape_of[block[b]])], placements[block[b]],
                                                  options.container, options.lid) < wall_required[b])
            shrink.push_back(b);
        std::fill(check_pair.begin(), check_pair.end(), 0);
        std::fill(check_wall.begin(), check_wall.end(), 0);
        std::sort(shrink.begin(), shrink.end());
        shrink.erase(std::unique(shrink.begin(), shrink.end()), shrink.end());
        bool changed = false;
        for (std::size_t b : shrink) {
          if (scale[b] == 0) continue;
          backed[b] = 1;
          scale[b] = ++halvings[b] > 3 ? 0.0 : 0.5 * scale[b];
          place(b);
          changed = true;
          check_wall[b] = 1;
          for (int t : near_of[b]) check_pair[std::size_t(t)] = 1;
        }
        if (!changed) break;
      }
      info.distance_seconds += since(t_check);
      for (std::size_t b = 0; b < block.size(); ++b) {
        info.backed_off += backed[b];
        info.moved += scale[b] == 1 ? 1 : 0;
        stamp[block[b]] = -1;
      }
    };

    std::vector<std::pair<std::array<long, 3>, int>> in_block;
    const double shift = (s % 2) ? 0.5 * side : 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!movable(i)) continue;
      std::array<long, 3> key{0, 0, 0};
      if (std::isfinite(side))
        for (int a = 0; a < 3; ++a) key[std::size_t(2 - a)] = long(std::floor((centres[i][a] + shift) / side));
      in_block.push_back({key, int(i)});  // keys (z, y, x): blocks from the bottom up
    }
    std::sort(in_block.begin(), in_block.end());
    const double p_before = report.potential_after;
    for (std::size_t first = 0; first < in_block.size();) {
      std::size_t last = first;
      while (last < in_block.size() && in_block[last].first == in_block[first].first) ++last;
      std::vector<std::size_t> block;
      for (std::size_t b = first; b < last; ++b) block.push_back(std::size_t(in_block[b].second));
      first = last;
      for (std::size_t i : block) active[i] = 1, turns[i] = 1;
      solve_block(block);
      for (std::size_t i : block) active[i] = 0, column_of[i] = -1;
    }
    report.potential_after = potential();
    info.potential = report.potential_after;
    info.drop = p_before - report.potential_after;
    info.seconds = since(start);
    report.steps.push_back(info);
    if (progress) progress(info);
    best_gain = std::max(best_gain, info.drop);
    if (info.drop < 0.2 * best_gain) {
      step *= 0.6;
      turn *= 0.6;
    }
    if (s + 1 == options.max_steps) report.stopped = "max_steps";
  }
  if (report.stopped.empty()) report.stopped = "converged";
  report.seconds = since(start);
  return report;
}

}  // namespace phipack
