// Algorithm D of Duriagina 2023, settling: a local NLP in a particle's six placement variables
// (and, with Model::planes, the separating planes of its neighbours) that lowers its z against
// the neighbours within reach, the walls and the active layer's floor, repeated while z falls
// (D2–D5). Every accepted move is proven by the signed distance's lower bound against everything
// in reach (and by the walls' proven slacks), so D never creates an overlap, whatever the backend
// returned: an end point short of that is repaired or refused, never accepted within a tolerance.
#pragma once

#include "phipack/pour/active_layer.hpp"
#include "phipack/pour/drop.hpp"
#include "phipack/pour/pile.hpp"
#include "phipack/pour/stats.hpp"

#include <phipack/nlp/nlopt_backend.hpp>
#include <phipack/nlp/packing_problem.hpp>
#include <phipack/phi/containment.hpp>
#if PHIPACK_WITH_IPOPT
#include <phipack/nlp/ipopt_backend.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace phipack::pour {

struct Settle {
  const Pile& pile;
  const ActiveLayer& layer;
  const Room& room;
  const Options& o;

  /// D on p (in place): rounds of one NLP each, while they lower p's energy.
  void operator()(Particle& p, Stats& stats) const {
    const auto& s = pile.shape(p.shape);
    const double R = p.radius, move = o.step, turn = o.turn;
    // How far any point of the particle can travel in one round: translation by at most `move`
    // per coordinate, each Euler angle by at most `turn` (a rotation of at most 3·turn).
    const double reach = std::sqrt(3.0) * move + 3 * turn * R;
    // Most rounds turn the particle far less than that bound, so with the distance model the
    // neighbours are screened with a fraction `screen` of the turning part, and any neighbour the
    // solution then comes within 2ρ of joins Ξ_k and the round is solved again (constraint
    // generation): the NLPs stay small and nothing in reach is left unchecked.
    const double screen = o.model == Model::distance ? std::sqrt(3.0) * move + o.screen * 3 * turn * R : reach;
    std::vector<int> near, used;
    bool turning = true;
    for (int round = 0; round < o.rounds; ++round) {  // D2–D5
      near.clear();
      used.clear();
      pile.query(p.pose.translation, R + pile.max_radius() + reach, layer.lower_limit(), near);
      const auto at = to_placement(p.pose);
      for (int j : near) {
        const auto& q = pile[j];
        if ((q.pose.translation - p.pose.translation).norm() - q.radius - R > screen) continue;
        // Ξ_k: the neighbours within the screening reach become constraints at once.
        if (signed_distance(s, at, pile.shape(q.shape), to_placement(q.pose)).value > screen) continue;
        used.push_back(j);
      }
      const Vec3<double> c = p.pose.translation;
      // SLSQP can stall where the signed distance has a kink in the angles (faces touching); a round
      // that then slides without turning usually still descends, so D alternates to such a round.
      const double t = turning ? turn : 0;
      std::optional<Pose<double>> found;
      for (int pass = 0; pass < 4; ++pass) {
        nlp::PackingProblem<Poly> packing;
        packing.add_object(s, p.pose);
        if (o.model == Model::planes) {
          for (int j : used) packing.add_pair(0, packing.add_object(pile.shape(pile[j].shape), pile[j].pose, true));
        }
        unsigned walls = 0;                                    // only the walls within reach
        const Vec3<double> size(room.L, room.W, room.top(R));  // Ω* of Duriagina 2023: L × W × (H + 2R)
        for (int axis = 0; axis < 3; ++axis) {
          if (c[axis] - R - reach <= 0) walls |= 1u << (2 * axis);
          if (c[axis] + R + reach >= size[axis]) walls |= 1u << (2 * axis + 1);
        }
        packing.set_container(size);
        packing.set_walls(walls);
        packing.set_min_distance(o.margin);
        packing.minimise_coordinate(0, 2);
        nlp::Problem problem = packing.build();
        if (o.wall_pull > 0) {
          const auto var = std::size_t(packing.object_variable(0));
          problem.set_objective([this, var, R](std::span<const double> x, std::span<double> g) {
            Vec3<double> gradient;
            const double e = energy(Vec3<double>(x[var], x[var + 1], x[var + 2]), R, &gradient);
            if (!g.empty()) {
              std::fill(g.begin(), g.end(), 0.0);
              for (std::size_t k = 0; k < 3; ++k) g[var + k] = gradient[int(k)];
            }
            return e;
          });
        }
        if (o.model == Model::distance) add_distance_constraints(problem, p.shape, used);
        const int v = packing.object_variable(0);
        for (int k = 0; k < 3; ++k) problem.set_bounds(v + k, c[k] - move, c[k] + move);
        problem.set_bounds(v + 2, std::max(c[2] - move, layer.z_floor(R)), c[2] + move);
        for (int k = 0; k < 3; ++k) problem.set_bounds(v + 3 + k, p.pose.euler[k] - t, p.pose.euler[k] + t);
        ++stats.d_solves;
        const auto result = solve(problem);
        stats.used_pairs += long(used.size());
        stats.evaluations += result.evaluations;
        if (result.x.empty()) break;
        found = packing.pose(result.x, 0);
        if (screen >= reach) break;
        // Neighbours left out that the solution comes too close to join, and the round runs again.
        const auto at_next = to_placement(*found);
        bool added = false;
        for (int j : near) {
          if (std::find(used.begin(), used.end(), j) != used.end()) continue;
          const auto& q = pile[j];
          if ((q.pose.translation - found->translation).norm() - q.radius - R > 2 * o.margin) continue;
          if (signed_distance(s, at_next, pile.shape(q.shape), to_placement(q.pose)).value < 2 * o.margin) {
            used.push_back(j);
            added = true;
          }
        }
        if (!added) break;
        ++stats.d_regenerated;
        found.reset();
      }
      if (!found) break;
      const Pose<double> next = *found;
      const double before = energy(c, R);
      if (!(energy(next.translation, R) < before - 1e-9 * std::max(1.0, c[2]))) {
        if (!turning) break;
        turning = false;
        continue;
      }
      turning = true;
      // Accept only what the signed distance proves (against every particle in reach, not only
      // Ξ_k): D must never create an overlap. The backend stops within its tolerances, so an end
      // point that violates a constraint by any amount is first pushed out of what it touches.
      Particle candidate = pile.make_particle(p.shape, next);
      if (!repair(candidate, near) || !(energy(candidate.pose.translation, R) < before)) {
        ++stats.d_rejected;
        break;
      }
      // D moved the particle off its support: let it fall to the next contact before the next
      // round, where the fall too is proven.
      const double landed = Drop{pile, layer, o.margin}.fall(s, candidate.pose);
      if (landed < candidate.pose.translation[2]) {
        Particle fallen = pile.make_particle(
            p.shape, {{candidate.pose.translation[0], candidate.pose.translation[1], landed}, candidate.pose.euler});
        if (secure(fallen)) candidate = fallen;
      }
      p = candidate;
      ++stats.d_improved;
    }
  }

  /// The least gap a kept placement is proven to keep to every neighbour, wall and the layer's
  /// floor: half D's margin, and never less than the head-room that the placements' scaling to
  /// container units needs (64 ε of the room's size, far above its round-off).
  [[nodiscard]] double kept_gap() const {
    return std::max(0.5 * o.margin, 64 * std::numeric_limits<double>::epsilon() * (room.L + room.W + room.H));
  }

  /// Proves p apart from every particle of the pile that can touch it, inside Ω* and above the
  /// layer's floor (repair against the pile's particles around p), repairing it if it must.
  bool secure(Particle& p) const {
    std::vector<int> around;
    pile.query(p.pose.translation, p.radius + pile.max_radius() + 4 * repair_target(), layer.lower_limit(), around);
    return repair(p, around);
  }

  /// Proves p apart from `near` by the signed distance's proven lower bound, inside Ω* by the
  /// walls' proven slacks and above the floor of the layer, each by at least kept_gap(). Where
  /// it falls short, at most a few times, the worst shortfall is undone by a translation to D's
  /// margin (away from the wall, or along the signed distance's normal), and everything is proven
  /// again. False if p is not proven so: the placement must then not be kept. A solver's end
  /// point that violates its constraints by any amount is repaired here or refused, never kept
  /// within a tolerance.
  bool repair(Particle& p, const std::vector<int>& near) const {
    const auto& s = pile.shape(p.shape);
    const double need = kept_gap(), target = repair_target();
    for (int attempt = 0; attempt < 4; ++attempt) {
      const auto at = to_placement(p.pose);
      const Vec3<double> size(room.L, room.W, room.top(p.radius));
      const auto slack = proven_face_slacks(s, at, size);
      double worst = std::numeric_limits<double>::infinity();
      Vec3<double> shift = Vec3<double>::Zero();
      for (int face = 0; face < 6; ++face) {
        if (slack[std::size_t(face)] >= worst) continue;
        worst = slack[std::size_t(face)];
        shift = Vec3<double>::Zero();
        shift[face / 2] = (face % 2 == 0 ? 1 : -1) * (target - worst);
      }
      const double z_gap = p.pose.translation[2] - layer.z_floor(p.radius);
      if (z_gap < worst) worst = z_gap, shift = Vec3<double>(0, 0, target - z_gap);
      for (int j : near) {
        const auto& q = pile[j];
        // Bounding spheres this far apart keep far more than `need`, round-off and all.
        if ((q.pose.translation - p.pose.translation).norm() - q.radius - p.radius > 4 * target) continue;
        const auto d = signed_distance(s, at, pile.shape(q.shape), to_placement(q.pose));
        if (d.lower < worst) worst = d.lower, shift = -(target - d.lower) * d.normal;
      }
      if (worst >= need) return true;
      if (!(worst >= -1e-3)) return false;  // not a round-off matter (or nothing proven): refuse the step
      p = pile.make_particle(p.shape, {p.pose.translation + shift, p.pose.euler});
    }
    return false;
  }

  /// What D lowers for a particle of bounding radius R centred at c: its height, less the pull
  /// towards the side walls within 2R (Options::wall_pull); its gradient in c if asked.
  [[nodiscard]] double energy(const Vec3<double>& c, double R, Vec3<double>* gradient = nullptr) const {
    double e = c[2];
    if (gradient) *gradient = Vec3<double>(0, 0, 1);
    if (o.wall_pull <= 0) return e;
    const double band = 2 * R;
    const double distance[4] = {c[0], room.L - c[0], c[1], room.W - c[1]};
    for (int k = 0; k < 4; ++k) {
      if (distance[k] >= band) continue;
      e -= o.wall_pull * (band - distance[k]);
      if (gradient) (*gradient)[k / 2] += k % 2 == 0 ? o.wall_pull : -o.wall_pull;
    }
    return e;
  }

 private:
  /// Where repair moves a shortfall to: D's margin, or twice the kept gap where that is larger.
  [[nodiscard]] double repair_target() const { return std::max(o.margin, 2 * kept_gap()); }

  /// One constraint per neighbour: the signed distance (a phi-function, normalised) minus ρ. Its
  /// gradient in the pose comes from the witness point: ∂/∂v = −n, ∂/∂θk = −n · (∂M/∂θk) p*, where
  /// p* is the witness in the particle's frame (exact wherever the witness is unique).
  void add_distance_constraints(nlp::Problem& problem, int shape, const std::vector<int>& used) const {
    if (used.empty()) return;
    nlp::ConstraintBlock block;
    block.rows = int(used.size());
    for (int r = 0; r < block.rows; ++r) {
      for (int c = 0; c < 6; ++c) block.structure.push_back({r, c});
    }
    // Each pair starts GJK from its last normal: the optimiser's iterates are close together.
    auto hints = std::make_shared<std::vector<Vec3<double>>>(used.size(), Vec3<double>::Zero());
    // The neighbours are fixed: their rotations are computed once, not at every evaluation.
    std::vector<Placement<double>> others;
    for (int j : used) others.push_back(to_placement(pile[j].pose));
    block.evaluate = [pile = &pile, shape, used, hints, others = std::move(others), far_gap = o.far_gap,
                      margin = o.margin](std::span<const double> x, std::span<double> values, std::span<double> jac) {
      const Pose<double> pose{Vec3<double>(x[0], x[1], x[2]), Vec3<double>(x[3], x[4], x[5])};
      const auto d_at = differentiable(pose);
      const auto& s = pile->shape(shape);
      SignedDistanceOptions<double> options;
      for (std::size_t r = 0; r < used.size(); ++r) {
        const auto& q = (*pile)[used[r]];
        const auto& sq = pile->shape(q.shape);
        Vec3<double> normal = (*hints)[r], point_a;
        // A neighbour well clear along its last normal is far from active: the gap along that
        // normal, a proven lower bound on the distance, is value enough, and costs two support
        // points instead of GJK (half the rows of a solve are this far).
        bool far = false;
        if (!normal.isZero()) {
          point_a = support_point(s, d_at.placement, normal);
          values[r] = normal.dot(support_point(sq, others[r], Vec3<double>(-normal)) - point_a);
          far = values[r] > far_gap;
        }
        if (far) {
          values[r] -= margin;
        } else {
          options.hint = normal;
          const auto d = signed_distance(s, d_at.placement, sq, others[r], options);
          normal = (*hints)[r] = d.normal;
          point_a = d.point_a;
          values[r] = d.value - margin;
        }
        if (jac.empty()) continue;
        const Vec3<double> local = d_at.placement.rotation.transpose() * (point_a - pose.translation);
        for (int k = 0; k < 3; ++k) jac[6 * r + std::size_t(k)] = -normal[k];
        for (int k = 0; k < 3; ++k)
          jac[6 * r + 3 + std::size_t(k)] = -normal.dot(d_at.d_rotation[std::size_t(k)] * local);
      }
    };
    problem.add_constraints(std::move(block));
  }

  [[nodiscard]] nlp::Result solve(const nlp::Problem& problem) const {
#if PHIPACK_WITH_IPOPT
    if (o.solver == Solver::ipopt) {
      nlp::IpoptSolver solver;
      solver.tolerance = o.tolerance;
      solver.constraint_tolerance = 1e-10;
      solver.max_iterations = o.evaluations;
      return solver.solve(problem);
    }
#endif
    nlp::NloptSolver solver;
    solver.algorithm = nlp::NloptAlgorithm::slsqp;
    solver.relative_x_tolerance = o.tolerance;
    solver.relative_f_tolerance = o.tolerance * 1e-2;
    solver.constraint_tolerance = 1e-10;
    solver.max_evaluations = o.evaluations;
    return solver.solve(problem);
  }
};

}  // namespace phipack::pour
