// Compression of a packing in a periodic cell by sequential linear programming: every particle's
// translation and turn and the cell's strain are the variables of one LP that shrinks the cell's
// volume while every pair of images near contact stays apart, linearised at its separating plane
// (the adaptive shrinking cell of Torquato & Jiao, Phys. Rev. E 80, 041104, 2009, solved as an LP
// as in their algorithm for spheres, Phys. Rev. E 82, 061302, 2010).
//
// Monte Carlo moves one particle at a time and a cell move scales every pair at once, so near
// jamming both are limited by the closest pair. The LP moves all particles and the cell together,
// so it finds the collective rearrangements that single moves take long to stumble upon: from a
// packing that Monte Carlo left locally jammed it goes on to one that is jammed collectively and
// under strain.
//
// A step, its stages members of detail::CellLp: measure (the pairs of images a step can bring
// within the margin, their signed distances, and how far each particle may turn), build (the LP:
// per particle (Δx, ω), the strain E = Eᵀ, a plane offset per pair of convex parts), apply (the
// exact motion: lattice H(I + E), centres (I + E)c + Δx, rotations exp(ω)) and all_apart (every
// pair of images proven apart by the margin again). A step that is not proven is halved, up to
// four times, then undone, and the trust region shrinks.
//
// Solve it with the dual simplex (lp::ClpSolver with Method::dual): the strain's six columns have
// an entry in most rows, which makes an interior point's normal equations dense.
//
// Exactness: translations and the strain enter the rows exactly (a polyhedron's points near the
// plane are all its vertices within the step's reach of it); a turn's error is at most
// 1.5·t²·r at any point, and each particle's turn bound t is set so that this error takes at most
// a quarter of the gap of its closest pair. Every kept step is proven whole (all_apart), so the
// packing returned is apart by the margin whatever the LP did.
#pragma once

#include "phipack/compact/compaction.hpp"
#include "phipack/compact/compaction_scene.hpp"
#include "phipack/core/thread_crew.hpp"
#include "phipack/lp/linear_program.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace phipack {

/// The options of cell_lp_compress. Lengths are in mean bounding radii of the particles.
struct CellLpOptions {
  int max_steps = 200;    ///< LP steps at most (default 200)
  double step = 0.01;     ///< translation bound of each coordinate in a step, in mean radii (default 0.01)
  double turn = 0.02;     ///< turn bound of each component in a step, radians (default 0.02)
  double strain = 0.003;  ///< strain bound of each diagonal entry; off-diagonal ones half of it (default 0.003)
  double floor = 1e-3;    ///< stop when the trust region has shrunk below this share of the first (default 1e-3)
  double margin = 0;      ///< the gap every pair of images keeps; 0 (default): 1e-7 mean radii
  double seconds = std::numeric_limits<double>::infinity();  ///< wall-time limit (default none)
  int threads = 1;                                           ///< the result does not depend on it (default 1)

  /// Throws invalid_input naming the first bad field.
  void validate() const {
    const std::string who = "phipack: cell_lp_compress: ";
    const auto positive = [&](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v)) throw invalid_input(who + name + " must be finite and > 0");
    };
    if (max_steps < 0) throw invalid_input(who + "max_steps must be ≥ 0");
    positive(step, "step");
    positive(turn, "turn");
    if (!(strain > 0 && strain <= 0.05)) throw invalid_input(who + "strain must lie in (0, 0.05]");
    if (!(floor > 0 && floor < 1)) throw invalid_input(who + "floor must lie in (0, 1)");
    if (!(margin >= 0) || !std::isfinite(margin)) throw invalid_input(who + "margin must be finite and ≥ 0");
    if (!(seconds >= 0)) throw invalid_input(who + "seconds must be ≥ 0");
    if (threads < 1) throw invalid_input(who + "threads must be ≥ 1");
  }
};

struct CellLpStep {
  int step = 0;
  double trust = 1;       ///< the trust region's scale (1: the options' bounds)
  double density = 0;     ///< after the step
  double predicted = 0;   ///< the LP's relative volume drop, −tr E
  double gain = 0;        ///< the density gained
  int halvings = 0;       ///< of the LP's step before it was proven (5: undone)
  std::size_t pairs = 0;  ///< pairs of images with rows
  int rows = 0, columns = 0, lp_iterations = 0;
  double lp_seconds = 0, seconds = 0;
  lp::LpStatus status = lp::LpStatus::optimal;
};

enum class CellLpStop { trust_region, max_steps, time, lp_failed };

inline const char* to_string(CellLpStop s) {
  switch (s) {
    case CellLpStop::trust_region:
      return "trust region";
    case CellLpStop::max_steps:
      return "max steps";
    case CellLpStop::time:
      return "time";
    case CellLpStop::lp_failed:
      return "LP failed";
  }
  return "?";
}

struct CellLpReport {
  double density_before = 0, density_after = 0;
  std::vector<CellLpStep> steps;
  CellLpStop stopped = CellLpStop::max_steps;
  double seconds = 0;
};

namespace detail {

/// A pair of images with rows in a step: i, j's image by `shift`, the offset of that image's
/// centre from i's, and its pairs of convex parts within reach.
struct CellLpPair {
  struct Contact {
    int part = 0;
    Vec3<double> normal;  ///< from i's part towards j's
    double gap = 0;       ///< of the supporting planes along the normal
    double middle = 0;    ///< the offset of the plane halfway between them
    double lower = 0;     ///< the proven lower bound of the parts' distance
  };
  int i = 0, j = 0;
  ImageShift shift{0, 0, 0};
  Vec3<double> offset;
  double reach = 0;  ///< how far the step can bring the pair's points towards each other
  std::vector<Contact> contacts;
};

/// The LP's step: the strain, and per particle (Δx, ω).
struct CellLpMove {
  Mat3<double> strain = Mat3<double>::Zero();
  std::vector<Vec3<double>> dx, dw;
};

template <class Shape>
class CellLp {
 public:
  CellLp(const Packing<Shape>& packing, const CellLpOptions& options, ThreadCrew& crew)
      : packing_(packing), options_(options), crew_(crew), n_(packing.size()) {
    sizes_ = particle_sizes(packing);
    margin_ = options.margin > 0 ? options.margin : 1e-7 * sizes_.mean;
    lattice_ = packing.require_periodic_cell("cell_lp_compress").lattice();
    at_ = packing.placements();
    if (!all_apart(lattice_, at_))
      throw invalid_input("phipack: cell_lp_compress needs a packing whose objects are apart (by the margin, " +
                          std::to_string(margin_) + ") from every image of every other; objects " +
                          std::to_string(blocking_.first) + " and " + std::to_string(blocking_.second) + " are not");
  }

  [[nodiscard]] double density() const { return sizes_.volume / std::abs(lattice_.determinant()); }
  [[nodiscard]] const Mat3<double>& lattice() const { return lattice_; }
  [[nodiscard]] const std::vector<Placement<double>>& placements() const { return at_; }

  /// The pairs of images a step of trust `scale` can bring within the margin, with the convex
  /// parts' separating planes, and each particle's turn bound from its closest pair.
  std::vector<CellLpPair> measure(double scale) {
    step_ = scale * options_.step * sizes_.mean;
    turn_ = scale * options_.turn;
    strain_ = scale * options_.strain;
    // ‖E‖_F ≤ √(3e² + 6(e/2)²) < 2.13 e moves j's image by at most that times the offset.
    const double reach_most = std::sqrt(3.0) * (step_ + turn_ * sizes_.largest);
    const double cut = (margin_ + 2 * reach_most + 2.13 * strain_ * 2 * sizes_.largest) / (1 - 2.13 * strain_);
    std::vector<Vec3<double>> centres(n_);
    for (std::size_t i = 0; i < n_; ++i) centres[i] = at_[i].translation;
    const PeriodicCell cell(lattice_);
    const auto near = periodic_close_pairs(cell, centres, sizes_.radius, cut);
    std::vector<CellLpPair> pairs(near.size());
    crew_.for_each(near.size(), [&](std::size_t t, int) { pairs[t] = measure_pair(cell, near[t]); });
    // The closest pair of each particle bounds its turn: a turn's error takes at most a quarter of that gap.
    std::vector<double> closest(n_, std::numeric_limits<double>::infinity());
    for (const CellLpPair& p : pairs)
      for (const auto& c : p.contacts)
        for (int end : {p.i, p.j}) closest[std::size_t(end)] = std::min(closest[std::size_t(end)], c.gap);
    turn_of_.assign(n_, 0.0);
    for (std::size_t i = 0; i < n_; ++i) {
      const double room = std::max(0.0, closest[i] - margin_);
      turn_of_[i] = std::min(turn_, std::sqrt(0.25 * room / (1.5 * sizes_.radius[i])));
    }
    // With the particles' own turn bounds a pair's reach is shorter: fewer contacts, fewer points.
    for (CellLpPair& p : pairs) {
      p.reach = reach_of(std::size_t(p.i)) + reach_of(std::size_t(p.j)) + 2.13 * strain_ * p.offset.norm();
      std::erase_if(p.contacts, [&](const CellLpPair::Contact& c) { return c.lower > margin_ + p.reach; });
    }
    std::erase_if(pairs, [](const CellLpPair& p) { return p.contacts.empty(); });
    return pairs;
  }

  /// The LP of a step: minimise tr E (the relative change of volume) subject to the pairs' rows.
  lp::LinearProgram build(const std::vector<CellLpPair>& pairs) {
    lp::LinearProgram program;
    column_of_.assign(n_, -1);
    // A bounded column per coordinate of the translation, without cost: one no row needs may end
    // at a bound, which every row allows. A turn's positive and negative parts each have a small
    // cost, so that a particle turns only where a row asks it to (turns left at their bounds
    // misalign faces that could close). Splitting translations as well doubles the dual
    // simplex's time.
    const double idle = 1e-6 / double(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      column_of_[i] = program.columns();
      for (int a = 0; a < 3; ++a) program.add_column(0, -step_ / sizes_.mean, step_ / sizes_.mean);
      for (int a = 0; a < 6; ++a) program.add_column(idle * sizes_.radius[i] / sizes_.mean, 0, turn_of_[i]);
    }
    strain_column_ = program.columns();
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b)
        program.add_column(a == b ? 1.0 : 0.0, a == b ? -strain_ : -0.5 * strain_, a == b ? strain_ : 0.5 * strain_);
    for (const CellLpPair& p : pairs) add_pair_rows(p, program);
    return program;
  }

  /// The step the LP's solution says.
  [[nodiscard]] CellLpMove read(const lp::LpSolution& solution) const {
    CellLpMove m;
    m.dx.assign(n_, Vec3<double>::Zero());
    m.dw.assign(n_, Vec3<double>::Zero());
    for (std::size_t i = 0; i < n_; ++i) {
      const auto first = std::size_t(column_of_[i]);
      for (std::size_t a = 0; a < 3; ++a) {
        m.dx[i][int(a)] = solution.x[first + a] * sizes_.mean;
        m.dw[i][int(a)] = solution.x[first + 3 + 2 * a] - solution.x[first + 4 + 2 * a];
      }
    }
    auto k = std::size_t(strain_column_);
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) m.strain(a, b) = m.strain(b, a) = solution.x[k++];
    return m;
  }

  /// The lattice and placements after s times the step: H(I + sE), (I + sE)c + sΔx, exp(sω).
  [[nodiscard]] std::pair<Mat3<double>, std::vector<Placement<double>>> apply(const CellLpMove& m, double s) const {
    const Mat3<double> deform = Mat3<double>::Identity() + s * m.strain;
    std::vector<Placement<double>> at(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      at[i] = moved(at_[i], Vec3<double>::Zero(), m.dw[i], s);
      at[i].translation = deform * at_[i].translation + s * m.dx[i];
    }
    return {Mat3<double>(lattice_ * deform), std::move(at)};
  }

  void accept(const Mat3<double>& lattice, std::vector<Placement<double>> at) {
    lattice_ = lattice;
    at_ = std::move(at);
  }

  /// Whether every pair of images whose bounding spheres come within the margin is proven apart
  /// by it (the first pair that is not is kept in blocking_).
  bool all_apart(const Mat3<double>& lattice, const std::vector<Placement<double>>& at) {
    const PeriodicCell cell(lattice);  // an object's own images are among the pairs
    std::vector<Vec3<double>> centres(n_);
    for (std::size_t i = 0; i < n_; ++i) centres[i] = at[i].translation;
    const auto near = periodic_close_pairs(cell, centres, sizes_.radius, margin_);
    std::vector<char> bad(near.size(), 0);
    crew_.for_each(near.size(), [&](std::size_t t, int) {
      const ImagePair& e = near[t];
      if (e.shift == ImageShift{0, 0, 0} && packing_.same_owner(std::size_t(e.i), std::size_t(e.j))) return;
      Placement<double> pj = at[std::size_t(e.j)];
      pj.translation = cell.image(pj.translation, e.shift);
      bad[t] = pair_lower(packing_.shape(std::size_t(e.i)), at[std::size_t(e.i)], packing_.shape(std::size_t(e.j)),
                          pj) < margin_;
    });
    for (std::size_t t = 0; t < near.size(); ++t)
      if (bad[t]) {
        blocking_ = {near[t].i, near[t].j};
        return false;
      }
    return true;
  }

 private:
  static constexpr double penalty = 1e3;  // per unit of a row's deficit, far above any gain of volume

  CellLpPair measure_pair(const PeriodicCell& cell, const ImagePair& e) const {
    CellLpPair p;
    p.i = e.i;
    p.j = e.j;
    p.shift = e.shift;
    const auto i = std::size_t(e.i), j = std::size_t(e.j);
    if (e.shift == ImageShift{0, 0, 0} && packing_.same_owner(i, j)) return p;
    Placement<double> pj = at_[j];
    pj.translation = cell.image(pj.translation, e.shift);
    p.offset = pj.translation - at_[i].translation;
    const double bound =
        std::sqrt(3.0) * (step_ + turn_ * sizes_.radius[i]) + std::sqrt(3.0) * (step_ + turn_ * sizes_.radius[j]);
    p.reach = bound + 2.13 * strain_ * p.offset.norm();
    int part = 0;
    for_each_convex(packing_.shape(i), at_[i], [&](const auto& ca, const Placement<double>& wa) {
      for_each_convex(packing_.shape(j), pj, [&](const auto& cb, const Placement<double>& wb) {
        const auto d = signed_distance(ca, wa, cb, wb);
        if (d.lower <= margin_ + p.reach) {
          const Vec3<double> nrm = d.normal;
          const double high_a = support_value(ca, wa, nrm), low_b = -support_value(cb, wb, Vec3<double>(-nrm));
          p.contacts.push_back({part, nrm, low_b - high_a, 0.5 * (high_a + low_b), double(d.lower)});
        }
        ++part;
      });
    });
    return p;
  }

  /// The rows of one pair of images: the points of i's part near the plane stay on its side, by
  /// half of what the pair must keep, those of j's image on the other; j's image moves with the
  /// strain as E·offset (i's own share of the strain is a common translation of the pair).
  void add_pair_rows(const CellLpPair& p, lp::LinearProgram& program) {
    const auto i = std::size_t(p.i), j = std::size_t(p.j);
    const PeriodicCell cell(lattice_);
    Placement<double> pj = at_[j];
    pj.translation = cell.image(pj.translation, p.shift);
    int part = 0;
    std::size_t next = 0;
    for_each_convex(packing_.shape(i), at_[i], [&](const auto& ca, const Placement<double>& wa) {
      for_each_convex(packing_.shape(j), pj, [&](const auto& cb, const Placement<double>& wb) {
        const int here = part++;
        if (next == p.contacts.size() || p.contacts[next].part != here) return;
        const CellLpPair::Contact& c = p.contacts[next++];
        const double need = margin_ + second_order(i) + second_order(j);
        const double deficit = std::max(0.0, need - c.gap);
        const int mu = program.add_column(0, -p.reach / sizes_.mean, p.reach / sizes_.mean);
        const int slack = deficit > 0 ? program.add_column(penalty, 0, deficit / sizes_.mean) : -1;
        const double depth = 0.5 * std::max(c.gap, 0.0) + 2 * p.reach + margin_;
        near_points(ca, wa, c.normal, depth, points_);
        for (const auto& q : points_) {
          const int row = program.add_row(-lp::infinity, (c.middle - 0.5 * need - c.normal.dot(q)) / sizes_.mean);
          add_point(program, row, i, at_[i].translation, q, c.normal);
          program.add_entry(row, mu, -1);
          if (slack >= 0) program.add_entry(row, slack, -0.5);
        }
        near_points(cb, wb, Vec3<double>(-c.normal), depth, points_);
        for (const auto& q : points_) {
          const int row = program.add_row((c.middle + 0.5 * need - c.normal.dot(q)) / sizes_.mean, lp::infinity);
          add_point(program, row, j, pj.translation, q, c.normal);
          add_strain(program, row, p.offset, c.normal);
          program.add_entry(row, mu, -1);
          if (slack >= 0) program.add_entry(row, slack, 0.5);
        }
      });
    });
  }

  /// The farthest any point of particle i moves in a step, the strain's share aside.
  [[nodiscard]] double reach_of(std::size_t i) const {
    return std::sqrt(3.0) * (step_ + turn_of_[i] * sizes_.radius[i]);
  }
  /// The bound on the first-order error of particle i's turn at any of its points.
  [[nodiscard]] double second_order(std::size_t i) const { return 1.5 * turn_of_[i] * turn_of_[i] * sizes_.radius[i]; }

  /// Row entries for a point q of particle i (centre c) moving along e: e·Δx + ((q − c) × e)·ω, over unit.
  void add_point(lp::LinearProgram& program, int row, std::size_t i, const Vec3<double>& c, const Vec3<double>& q,
                 const Vec3<double>& e) const {
    const Vec3<double> lever = (q - c).cross(e) / sizes_.mean;
    const int first = column_of_[i];
    for (int a = 0; a < 3; ++a) {
      if (e[a] != 0) program.add_entry(row, first + a, e[a]);
      if (turn_of_[i] > 0 && lever[a] != 0) {
        program.add_entry(row, first + 3 + 2 * a, lever[a]);
        program.add_entry(row, first + 4 + 2 * a, -lever[a]);
      }
    }
  }

  /// Row entries for e·(E d), E symmetric, over unit: E_aa gets e_a d_a, E_ab (a < b) e_a d_b + e_b d_a.
  void add_strain(lp::LinearProgram& program, int row, const Vec3<double>& d, const Vec3<double>& e) const {
    int k = strain_column_;
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b, ++k) {
        const double g = a == b ? e[a] * d[a] : e[a] * d[b] + e[b] * d[a];
        if (g != 0) program.add_entry(row, k, g / sizes_.mean);
      }
  }

  const Packing<Shape>& packing_;
  const CellLpOptions& options_;
  ThreadCrew& crew_;
  std::size_t n_;
  ParticleSizes sizes_;  ///< bounding radii, their largest and mean (the unit of lengths), the volume
  double margin_ = 0;
  double step_ = 0, turn_ = 0, strain_ = 0;
  Mat3<double> lattice_;
  std::vector<Placement<double>> at_;
  std::vector<double> turn_of_;
  std::vector<int> column_of_;
  int strain_column_ = 0;
  std::vector<Vec3<double>> points_;
  std::pair<int, int> blocking_{-1, -1};
};

}  // namespace detail

/// Compresses a packing in its periodic cell by sequential LP (the packing's placements and cell
/// change): each step moves every particle and strains the cell as one LP says, and is kept only
/// when every pair of images is proven apart by the margin. The packing given must be so.
/// `progress` is called after each step.
template <class Shape, lp::LinearProgramSolver Solver>
CellLpReport cell_lp_compress(Packing<Shape>& packing, const CellLpOptions& options, Solver&& solve,
                              const std::function<void(const CellLpStep&)>& progress = {}) {
  const detail::Stopwatch clock;
  options.validate();
  CellLpReport report;
  static_cast<void>(packing.require_periodic_cell("cell_lp_compress"));
  if (packing.empty()) return report;
  ThreadCrew crew(options.threads);
  detail::CellLp<Shape> lp(packing, options, crew);
  report.density_before = report.density_after = lp.density();
  double scale = 1, best_gain = 0;
  for (int s = 0; s < options.max_steps; ++s) {
    if (clock.seconds() > options.seconds) {
      report.stopped = CellLpStop::time;
      break;
    }
    if (scale < options.floor) {
      report.stopped = CellLpStop::trust_region;
      break;
    }
    CellLpStep info;
    info.step = s + 1;
    info.trust = scale;
    const double before = lp.density();
    const auto pairs = lp.measure(scale);
    const lp::LinearProgram program = lp.build(pairs);
    info.pairs = pairs.size();
    info.rows = program.rows();
    info.columns = program.columns();
    const detail::Stopwatch lp_clock;
    const lp::LpSolution solution = solve(program);
    info.lp_seconds = lp_clock.seconds();
    info.lp_iterations = solution.iterations;
    info.status = solution.status;
    if (solution.status != lp::LpStatus::optimal) {
      report.stopped = CellLpStop::lp_failed;
      break;
    }
    const detail::CellLpMove move = lp.read(solution);
    info.predicted = -move.strain.trace();
    double t = 1;
    for (; info.halvings < 5; ++info.halvings, t *= 0.5) {
      auto [lattice, at] = lp.apply(move, t);
      if (lp.all_apart(lattice, at)) {
        lp.accept(lattice, std::move(at));
        break;
      }
    }
    info.density = lp.density();
    info.gain = info.density - before;
    info.seconds = clock.seconds();
    report.steps.push_back(info);
    if (progress) progress(info);
    // The trust region shrinks after a step that had to be halved, or that gained less than a
    // fifth of the best step's gain.
    best_gain = std::max(best_gain, info.gain);
    if (info.halvings > 0 || info.gain < 0.2 * best_gain) scale *= info.halvings > 0 ? 0.5 : 0.6;
    if (s + 1 == options.max_steps) report.stopped = CellLpStop::max_steps;
  }
  report.density_after = lp.density();
  std::vector<Placement<double>> at = lp.placements();
  const PeriodicCell cell(lp.lattice());
  for (auto& p : at) p.translation = cell.wrapped(p.translation).first;
  packing.set_placements(std::move(at));
  packing.set_periodic_cell(cell);
  report.seconds = clock.seconds();
  return report;
}

}  // namespace phipack
