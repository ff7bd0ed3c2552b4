// The pouring of Duriagina 2023 (section 4): polyhedral particles fall one by one into the cuboid
// Ω = [0,l] × [0,w] × [0,h], composed from phipack's parts.
//
//   Step 1   normalise: lengths in units of the number-weighted mean Feret diameter r.
//   Q, G     a particle's size class and shape type from their shares (one uniform draw each).
//   S        g random drops, x, y and orientation random: keep the lowest landings (drop.hpp).
//   D        settle: a local NLP in the six placement variables, repeated while z falls
//            (settle.hpp); from several of S's landings side by side, then shaken.
//   Step 7   the active layer (active_layer.hpp).
//   Step 10  particles not wholly inside l × w × h are deleted (inside()).
//   Levelling (Finish::level, the default; not in Duriagina 2023): step 10 leaves a rough top in
//            which a layer of about one particle is half empty. As a recoater blade or a strike-off
//            would, the pour then goes on under a flat lid at h: step 10 is applied first, and from
//            then on only particles that end wholly inside l × w × h are kept, until
//            Options::lid_misses in a row find no such room.
//   Compaction (Options::compact; not in Duriagina 2023): once the container is full under the
//            lid, every particle moves at once by phipack::compact (sequential linear programming,
//            certified), and the levelling goes on in the room that opened; Options::compact_rounds
//            times.
//
// Everything is reproducible from the options (one std::mt19937_64 stream), and the whole state
// can be saved between two particles and resumed bit for bit (checkpoint.hpp).
#pragma once

#include "phipack/pour/active_layer.hpp"
#include "phipack/pour/algorithm_s.hpp"
#include "phipack/pour/compaction_round.hpp"
#include "phipack/pour/drop.hpp"
#include "phipack/pour/normalise.hpp"
#include "phipack/pour/options.hpp"
#include "phipack/pour/pile.hpp"
#include "phipack/pour/settle.hpp"
#include "phipack/pour/shape_types.hpp"
#include "phipack/pour/stats.hpp"

#include <phipack/compact/compaction.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/core/thread_crew.hpp>
#include <phipack/phi/containment.hpp>
#include <phipack/scene/certificate.hpp>
#include <phipack/shapes/generators.hpp>
#if PHIPACK_WITH_CLP
#include <phipack/lp/clp_backend.hpp>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack::pour {

class Pouring;
/// A point of the density–time curve: the filling factor (particles wholly inside l × w × h)
/// when a pour phase or a compaction round ended, and the seconds the algorithms had taken.
struct Stage {
  std::string what;  ///< "pour" (up to the first lid), "level" (refilled after a round), "lp" (a round)
  long particles = 0;
  double filling_factor = 0;
  double seconds = 0;
};
std::string save_checkpoint(const Pouring& p);
void load_checkpoint(Pouring& p, const std::string& text);

/// The pouring run: construct, then step() until done() (or run()).
class Pouring {
 public:
  /// The largest container allowed, in cubed mean Feret diameters (l·w·h / d̄³): about as many
  /// particles (Duriagina 2023's 2000 µm cube holds 2.8·10³ of fraction 3's).
  static constexpr double max_room = 1e8;

  /// Checks the options (std::invalid_argument says what is wrong) and prepares an empty container.
  explicit Pouring(Options options) : o_(std::move(options)), rng_(o_.seed) {
    r_ = normalise(o_, max_room);
    room_ = {o_.container[0] / r_, o_.container[1] / r_, o_.container[2] / r_, false};
    pile_ = Pile(normalised_shapes(o_, r_, room_), room_);
    layer_.delta = o_.layer * pile_.max_radius();  // step 2
  }

  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] const Options& options() const { return o_; }
  [[nodiscard]] const Stats& stats() const { return stats_; }
  [[nodiscard]] double unit() const { return r_; }  ///< r: the normalised unit in container units
  [[nodiscard]] double height_reached() const { return layer_.h_max * r_; }
  [[nodiscard]] bool levelling() const { return room_.lid; }
  [[nodiscard]] const std::vector<Particle>& particles() const { return pile_.particles(); }
  [[nodiscard]] const std::vector<Poly>& shapes() const { return pile_.shapes(); }  ///< normalised
  [[nodiscard]] const Room& room() const { return room_; }                          ///< normalised
  [[nodiscard]] const std::vector<Stage>& stages() const { return stages_; }
  /// The volume of the particles wholly inside l × w × h over l·w·h.
  [[nodiscard]] double filling_factor() const {
    double v = 0;
    for (int i : inside()) v += pile_.shape(pile_[i].shape).volume();
    return v / (room_.L * room_.W * room_.H);
  }
  /// Called after every LP step of a compaction round (progress of a long round).
  std::function<void(const CompactionStepInfo&)> on_compaction_step;
  [[nodiscard]] int shape_class(int shape) const { return shape % int(o_.classes.size()); }
  [[nodiscard]] int shape_type(int shape) const { return shape / int(o_.classes.size()); }

  /// Pours one particle (steps 3–8). Sets done() when the container is full.
  void step() {
    if (done_) return;
    if (o_.max_particles > 0 && long(particles().size()) >= o_.max_particles) {
      done_ = true;
      return;
    }
    const int m = algorithm_q();
    const int t = algorithm_g();
    const int shape = t * int(o_.classes.size()) + m;
    ++stats_.attempts;
    auto t0 = std::chrono::steady_clock::now();
    std::vector<Particle> landings = algorithm_s(shape);
    Particle p = landings.front();
    auto t1 = std::chrono::steady_clock::now();
    stats_.s_seconds += std::chrono::duration<double>(t1 - t0).count();
    const auto miss = [&] {
      ++stats_.misses_total;
      if (++misses_in_row_ < (room_.lid ? o_.lid_misses : o_.misses)) return;
      if (!room_.lid && o_.finish == Finish::level) {
        put_on_lid();
      } else if (room_.lid && o_.compact != Compaction::none && stats_.compact_rounds < o_.compact_rounds) {
        log_stage(stats_.compact_rounds == 0 ? "pour" : "level");
        compaction_round();
        log_stage(enum_name(o_.compact));
      } else {
        done_ = true;
        if (o_.compact != Compaction::none) log_stage("level");
      }
    };
    if (!(p.pose.translation[2] <= room_.H + p.radius)) {  // Duriagina 2023: no room in L × W × (H + 2R)
      miss();
      return;
    }
    // Under the lid, a particle whose lowest drop still sticks out by more than half its radius is
    // not worth a D solve: D rarely lowers it that far (a measured shortcut; misses cost D time).
    if (room_.lid && p.top > room_.H + 0.5 * p.radius) {
      miss();
      return;
    }
    if (o_.solver != Solver::none) {
      settle(p, landings);
      shake(p);
    }
    // Kept only if proven apart from every particle it can touch and inside Ω*: a landing that D
    // did not improve, or any placement that falls short, is repaired here or refused.
    const bool proven = settler().secure(p);
    stats_.d_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (!proven) {
      ++stats_.d_rejected;
      miss();
      return;
    }
    if (room_.lid && !(p.top <= room_.H)) {  // under the lid only what ends wholly inside counts
      miss();
      return;
    }
    misses_in_row_ = 0;
    pile_.add(p);
    layer_.update(p.pose.translation[2], p.radius, p.top);
    ++stats_.placed;
    if (room_.lid) ++stats_.levelled;
  }

  /// Steps until done(), calling progress after each particle.
  void run(const std::function<void(const Pouring&)>& progress = {}) {
    while (!done_) {
      step();
      if (progress) progress(*this);
    }
  }

  /// Step 10: the particles proven wholly inside l × w × h (by the walls' proven slacks, with no
  /// tolerance).
  [[nodiscard]] std::vector<int> inside() const { return proven_inside(pile_, room_); }

  /// Shape `k` in container units, and a particle's pose in container units (step 9).
  [[nodiscard]] Poly shape_in_container_units(int k) const { return pile_.shape(k).scaled(r_); }
  [[nodiscard]] Pose<double> pose_in_container_units(int i) const {
    auto pose = pile_[i].pose;
    pose.translation *= r_;
    return pose;
  }

 private:
  friend std::string save_checkpoint(const Pouring& p);
  friend void load_checkpoint(Pouring& p, const std::string& text);

  // ---- Algorithms Q and G: the first index whose cumulative share reaches a uniform draw
  double uniform() { return unit_uniform(rng_); }
  template <class Items>
  int draw(const Items& items) {
    const double u = uniform();
    double cumulative = 0;
    for (std::size_t m = 0; m < items.size(); ++m) {
      cumulative += items[m].share;
      if (u < cumulative) return int(m);
    }
    return int(items.size()) - 1;  // shares summing to 1 − round-off
  }
  int algorithm_q() { return draw(o_.classes); }
  int algorithm_g() { return draw(o_.types); }

  [[nodiscard]] Drop drop() const { return {pile_, layer_, o_.margin}; }
  [[nodiscard]] Settle settler() const { return {pile_, layer_, room_, o_}; }

  // ---- Algorithm S (algorithm_s.hpp), its draws from the pour's stream
  std::vector<Particle> algorithm_s(int shape) {
    const auto draw_uniform = [&] { return uniform(); };
    const auto parallel = [&](std::size_t n, const auto& work) { in_parallel(n, work); };
    return pour::algorithm_s(pile_, layer_, room_, o_, shape, draw_uniform, parallel);
  }

  // ---- Algorithm D, from several starts, then shaken
  /// D from each of S's lowest landings (Options::starts), side by side on the shake threads; the
  /// lowest settled particle wins (ties: the lower landing). A landing that sticks out of the lid
  /// by more than half its radius is not settled.
  void settle(Particle& p, const std::vector<Particle>& landings) {
    const Settle d = settler();
    std::vector<Particle> out(landings);
    std::vector<Stats> stats(landings.size());
    std::vector<char> ok(landings.size(), 0);
    in_parallel(landings.size(), [&](std::size_t k) {
      if (k > 0 && room_.lid && out[k].top > room_.H + 0.5 * out[k].radius) return;
      d(out[k], stats[k]);
      ok[k] = char(d.secure(out[k]));
    });
    for (std::size_t k = 0; k < landings.size(); ++k) {
      stats_.add_d(stats[k]);
      if (ok[k] &&
          (k == 0 || d.energy(out[k].pose.translation, out[k].radius) < d.energy(p.pose.translation, p.radius)))
        p = out[k];
    }
  }

  /// Shakes: the settled particle turned a little at random, lifted, dropped and settled again;
  /// the lowest result is kept if it is lower. SLSQP can stop at a kink of the distance (faces
  /// touching); a shake steps past it. The shakes are independent, so they run on threads; the
  /// turns are drawn first, so the result does not depend on the number of threads.
  void shake(Particle& p) {
    if (o_.shakes <= 0) return;
    const Settle d = settler();
    std::vector<Vec3<double>> turns(std::size_t(o_.shakes));
    for (auto& e : turns) {
      e = p.pose.euler;
      for (int a = 0; a < 3; ++a) e[a] += o_.turn * (2 * uniform() - 1);
    }
    std::vector<Particle> out(turns.size(), p);
    std::vector<Stats> stats(turns.size());
    std::vector<char> ok(turns.size(), 0);
    in_parallel(turns.size(), [&](std::size_t k) {
      Particle q = pile_.make_particle(p.shape, {p.pose.translation + Vec3<double>(0, 0, 2 * p.radius), turns[k]});
      if (room_.lid && q.top > room_.H)  // lifted no higher than the lid
        q = pile_.make_particle(q.shape, {q.pose.translation - Vec3<double>(0, 0, q.top - room_.H), q.pose.euler});
      std::vector<int> around;
      pile_.query(q.pose.translation, q.radius + pile_.max_radius(), layer_.lower_limit(), around);
      if (!d.repair(q, around)) return;
      q = pile_.make_particle(
          q.shape,
          {{q.pose.translation[0], q.pose.translation[1], drop().fall(pile_.shape(q.shape), q.pose)}, q.pose.euler});
      d(q, stats[k]);
      ok[k] = char(d.secure(q));
      out[k] = q;
    });
    for (std::size_t k = 0; k < turns.size(); ++k) {
      stats_.add_d(stats[k]);
      if (ok[k] && d.energy(out[k].pose.translation, out[k].radius) < d.energy(p.pose.translation, p.radius))
        p = out[k];
    }
  }

  /// work(0), …, work(n − 1) on up to Options::shake_threads threads. Each k must touch only its
  /// own outputs, so the result does not depend on the number of threads. The threads are
  /// started once (a pour runs three such loops per particle).
  template <class Work>
  void in_parallel(std::size_t n, Work&& work) const {
    if (!crew_) crew_ = std::make_unique<ThreadCrew>(std::max(1, o_.shake_threads));
    crew_->for_each(n, [&](std::size_t k, int) { work(k); });
  }

  // ---- Compaction
  void log_stage(const std::string& what) {
    stages_.push_back(
        {what, long(inside().size()), filling_factor(), stats_.s_seconds + stats_.d_seconds + stats_.compact_seconds});
  }
  /// One round (compact_pile): every particle moves at once, down, inside the lidded box; the pile
  /// is then rebuilt from the new poses, proven again, and the levelling goes on.
  void compaction_round() {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Placement<double>> at;
    std::vector<int> shape_of;
    for (const auto& q : particles()) {
      at.push_back(to_placement(q.pose));
      shape_of.push_back(q.shape);
    }
    const Container box{Vec3<double>(room_.L, room_.W, room_.H), true};
    const int round = int(stats_.compact_rounds) + 1;
    // After the first round only the top moves: the levelling refilled it, the rest has been
    // compacted once and would cost a sweep per particle for little.
    std::vector<char> movable;
    if (round > 1 && o_.compact_window > 0)
      for (const auto& p : at) movable.push_back(char(p.translation[2] > room_.H - o_.compact_window));
    Packing<Poly> packing(pile_.shapes(), shape_of, at, box);
    const RoundReport report = compact_pile(o_, packing, round, movable, on_compaction_step);
    at = packing.placements();
    std::vector<Particle> moved;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const auto& q = particles()[i];
      const auto was = to_placement(q.pose);
      moved.push_back(was.translation == at[i].translation && was.rotation == at[i].rotation
                          ? q
                          : particle_inside(pile_, room_, shape_of[i], at[i]));
    }
    rebuild(moved);
    std::vector<Placement<double>> kept;
    for (const auto& q : particles()) kept.push_back(to_placement(q.pose));
    require_proven(Packing<Poly>(pile_.shapes(), shape_of, kept, box), round);
    ++stats_.compact_rounds;
    stats_.compact_sweeps += report.sweeps;
    stats_.compact_steps += report.steps;
    stats_.compact_drop += report.before - report.after;
    stats_.compact_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    misses_in_row_ = 0;
  }

  /// The pile made again of `kept` (after step 10 or a compaction round).
  void rebuild(const std::vector<Particle>& kept) {
    pile_.clear();
    layer_.h_max = 0;
    for (const auto& q : kept) {
      pile_.add(q);
      layer_.h_max = std::max(layer_.h_max, q.top);
    }
  }

  // ---- Levelling
  /// Levelling begins: step 10 now, then the lid. The pile is rebuilt from the kept particles.
  void put_on_lid() {
    const std::vector<int> keep = inside();
    std::vector<Particle> kept;
    for (int i : keep) kept.push_back(pile_[i]);
    stats_.cut += long(particles().size() - kept.size());
    rebuild(kept);
    room_.lid = true;
    misses_in_row_ = 0;
  }

  Options o_;
  std::mt19937_64 rng_;
  double r_ = 1;
  Room room_;
  Pile pile_;
  ActiveLayer layer_;
  int misses_in_row_ = 0;
  bool done_ = false;
  Stats stats_;
  std::vector<Stage> stages_;
  mutable std::unique_ptr<ThreadCrew> crew_;  ///< made at the first parallel loop
};

}  // namespace phipack::pour
