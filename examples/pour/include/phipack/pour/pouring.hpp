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
#include "phipack/pour/drop.hpp"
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
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack::pour {

class Pouring;
/// An LP step of a compaction round, for progress output.
struct CompactionStepInfo {
  int round;
  const char* method;  ///< "lp" (an LP step), "mc" or "npt" (every 50th sweep)
  long step;
  double potential;  ///< volume-weighted mean height of the centres (lp, mc) or the lid's (npt), normalised units
};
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
    validate_and_normalise();
    build_shapes();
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
  [[nodiscard]] std::vector<int> inside() const {
    std::vector<int> keep;
    const auto& all = particles();
    for (std::size_t i = 0; i < all.size(); ++i) {
      const auto& p = all[i];
      const auto slack =
          proven_face_slacks(pile_.shape(p.shape), to_placement(p.pose), Vec3<double>(room_.L, room_.W, room_.H));
      if (*std::min_element(slack.begin(), slack.end()) >= 0) keep.push_back(int(i));
    }
    return keep;
  }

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

  // ---- Step 1 and input checks
  void validate_and_normalise() {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (o_.classes.empty()) throw std::invalid_argument("no size classes");
    double sum = 0;
    for (const auto& c : o_.classes) {
      if (!positive(c.feret) || !(c.share >= 0) || !std::isfinite(c.share))
        throw std::invalid_argument("a size class needs a positive Feret diameter and a share >= 0");
      sum += c.share;
    }
    if (std::abs(sum - 1) > 1e-6)
      throw std::invalid_argument("the size-class shares sum to " + std::to_string(sum) + ", not 1");
    if (o_.types.empty()) o_.types = irregular_types(o_.seed);
    sum = 0;
    for (const auto& t : o_.types) {
      if (!(t.share >= 0) || !std::isfinite(t.share)) throw std::invalid_argument("a shape share must be >= 0");
      sum += t.share;
    }
    if (std::abs(sum - 1) > 1e-6)
      throw std::invalid_argument("the shape-type shares sum to " + std::to_string(sum) + ", not 1");
    if (!positive(o_.container[0]) || !positive(o_.container[1]) || !positive(o_.container[2]))
      throw std::invalid_argument("the container needs three positive, finite sides");
    check_ranges(o_);
#if !PHIPACK_WITH_IPOPT
    if (o_.solver == Solver::ipopt) throw std::invalid_argument("this build has no IPOPT backend");
#endif
#if !PHIPACK_WITH_CLP
    if (o_.compact == Compaction::lp || o_.compact == Compaction::both)
      throw std::invalid_argument("this build has no Clp: --compact lp and both need it");
#endif
    if (o_.compact != Compaction::none && o_.finish != Finish::level)
      throw std::invalid_argument(
          "compaction needs the levelling finish (it refills the room it opens): --finish cut, Duriagina 2023's "
          "step 10 alone, goes with --compact none");
    if (o_.monte_carlo.temperature > 0 && o_.monte_carlo.final_temperature > o_.monte_carlo.temperature)
      throw std::invalid_argument("compact_final_temperature: at most compact_temperature (the anneal cools)");
    r_ = 0;
    for (const auto& c : o_.classes) r_ += c.feret * c.share;
    // Checked before anything is allocated: the room in mean Feret diameters cubed bounds the
    // particle count and the cell grid's size.
    const double room = (o_.container[0] / r_) * (o_.container[1] / r_) * (o_.container[2] / r_);
    if (!(room <= max_room)) {
      char text[300];
      std::snprintf(text, sizeof text,
                    "the container %g x %g x %g is too large: %.3g cubed mean Feret diameters (%g), and at most %g "
                    "(about that many particles) is allowed",
                    o_.container[0], o_.container[1], o_.container[2], room, r_, max_room);
      throw std::invalid_argument(text);
    }
    room_ = {o_.container[0] / r_, o_.container[1] / r_, o_.container[2] / r_, false};
  }

  void build_shapes() {
    std::vector<Poly> shapes;
    for (const auto& t : o_.types) {
      for (const auto& c : o_.classes) shapes.push_back(t.prototype.scaled_to_mean_width(c.feret / r_));
    }
    pile_ = Pile(std::move(shapes), room_);
    for (std::size_t k = 0; k < pile_.shapes().size(); ++k) {
      const auto& s = pile_.shapes()[k];
      if (o_.classes[k % o_.classes.size()].share > 0 && o_.types[k / o_.classes.size()].share > 0 &&
          2 * s.bounding_radius() >= std::min({room_.L, room_.W, room_.H})) {
        std::ostringstream what;
        what << "the container is smaller than a particle (" << o_.types[k / o_.classes.size()].name << ", Feret "
             << o_.classes[k % o_.classes.size()].feret << ", bounding diameter " << 2 * s.bounding_radius() * r_
             << ")";
        throw std::invalid_argument(what.str());
      }
    }
    layer_.delta = o_.layer * pile_.max_radius();  // step 2
  }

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

  /// Euler angles of a uniformly random rotation (z-x-z: cos θ2 uniform).
  Vec3<double> random_orientation() {
    const double a = 2 * std::numbers::pi * uniform();
    const double b = std::acos(std::clamp(2 * uniform() - 1, -1.0, 1.0));
    const double c = 2 * std::numbers::pi * uniform();
    return {a, b, c};
  }

  [[nodiscard]] Drop drop() const { return {pile_, layer_, o_.margin}; }
  [[nodiscard]] Settle settler() const { return {pile_, layer_, room_, o_}; }

  // ---- Algorithm S
  /// The lowest of the g landings first, then the next lowest, up to Options::starts of them. When
  /// no landing is feasible, one particle with z = +∞.
  std::vector<Particle> algorithm_s(int shape) {
    const auto& s = pile_.shape(shape);
    const double R = s.bounding_radius();
    // The draws come first, in Duriagina 2023's order; the drops are independent and run side by side.
    std::vector<Pose<double>> drops;
    Vec3<double> euler = random_orientation();                    // S2: the angles are fixed for all trials...
    for (int k = 0; k < o_.trials; ++k) {                         // S3–S7
      if (k > 0 && o_.turn_trials) euler = random_orientation();  // ...unless asked to draw them per trial
      const auto at0 = to_placement(Pose<double>{Vec3<double>::Zero(), euler});
      // Exact x, y ranges that keep the particle between the walls in this orientation.
      const double x0 = support_value(s, at0, Vec3<double>(-1, 0, 0));
      const double x1 = room_.L - support_value(s, at0, Vec3<double>(1, 0, 0));
      const double y0 = support_value(s, at0, Vec3<double>(0, -1, 0));
      const double y1 = room_.W - support_value(s, at0, Vec3<double>(0, 1, 0));
      const double below = support_value(s, at0, Vec3<double>(0, 0, -1));
      const double x = x0 + (x1 - x0) * uniform();
      const double y = y0 + (y1 - y0) * uniform();
      drops.push_back({{x, y, std::max(layer_.h_max + R, std::max(below, layer_.z_floor(R)))}, euler});  // above all
    }
    const Drop d = drop();
    in_parallel(drops.size(), [&](std::size_t k) {
      drops[k].translation[2] = o_.drop == DropRule::lowest ? d.lowest_feasible(s, drops[k]) : d.fall(s, drops[k]);
    });
    std::vector<Pose<double>> landed;
    for (const auto& p : drops)
      if (std::isfinite(p.translation[2])) landed.push_back(p);
    // Stable, so equal heights keep the order they were drawn in.
    std::stable_sort(landed.begin(), landed.end(),
                     [](const auto& a, const auto& b) { return a.translation[2] < b.translation[2]; });
    std::vector<Particle> out;
    for (std::size_t k = 0; k < landed.size() && int(k) < o_.starts; ++k)
      out.push_back(pile_.make_particle(shape, landed[k]));
    if (out.empty()) {
      Particle none{shape, {}, R, 0, 0};
      none.pose.translation[2] = std::numeric_limits<double>::infinity();
      out.push_back(none);
    }
    return out;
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
  /// One round: every particle moves at once, down, inside the lidded box, certified pair by
  /// pair (phipack::compact); the pile is then rebuilt from the new poses and the levelling goes on.
  void compaction_round() {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Placement<double>> at;
    std::vector<int> shape_of;
    for (const auto& q : particles()) {
      at.push_back(to_placement(q.pose));
      shape_of.push_back(q.shape);
    }
    const Vec3<double> box(room_.L, room_.W, room_.H);
    const int round = int(stats_.compact_rounds) + 1;
    // After the first round only the top moves: the levelling refilled it, the rest has been
    // compacted once and would cost a sweep per particle for little.
    std::vector<char> movable;
    if (round > 1 && o_.compact_window > 0)
      for (const auto& p : at) movable.push_back(char(p.translation[2] > room_.H - o_.compact_window));
    Packing<Poly> packing(pile_.shapes(), shape_of, at, Container{box, true});
    double before = 0, after = 0;
    if (o_.compact == Compaction::mc || o_.compact == Compaction::both) {
      MonteCarloOptions m = o_.monte_carlo;
      m.threads = o_.shake_threads;
      m.movable = movable;
      m.margin = o_.compact_margin;
      m.seed = o_.seed + std::uint64_t(round);  // its own stream: the pour's is untouched
      const MonteCarloReport report = monte_carlo_compact(packing, m, [&](const MonteCarloSweep& w) {
        if (on_compaction_step && w.sweep % 50 == 0) on_compaction_step({round, "mc", long(w.sweep), w.potential});
      });
      before = report.potential_before;
      after = report.potential_after;
      stats_.compact_sweeps += long(report.sweeps.size());
    }
    if (o_.compact == Compaction::npt) {
      before = mean_height(packing);
      press(packing, round);
      after = mean_height(packing);
    }
#if PHIPACK_WITH_CLP
    if (o_.compact == Compaction::lp || o_.compact == Compaction::both) {
      CompactionOptions c = o_.lp_compaction;
      c.threads = o_.shake_threads;
      c.movable = movable;
      c.margin = o_.compact_margin;
      const CompactionReport report = compact(packing, c, lp::ClpSolver{}, [&](const CompactionStep& step) {
        if (on_compaction_step) on_compaction_step({round, "lp", long(step.step), step.potential});
      });
      if (o_.compact == Compaction::lp) before = report.potential_before;
      after = report.potential_after;
      stats_.compact_steps += long(report.steps.size());
    }
#endif
    at = packing.placements();
    std::vector<Particle> moved;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const auto& q = particles()[i];
      const auto was = to_placement(q.pose);
      moved.push_back(was.translation == at[i].translation && was.rotation == at[i].rotation
                          ? q
                          : particle_inside(shape_of[i], at[i]));
    }
    rebuild(moved);
    check_proven(round);
    ++stats_.compact_rounds;
    stats_.compact_drop += before - after;
    stats_.compact_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    misses_in_row_ = 0;
  }

  /// After a round the pile holds the compaction's placements as Euler angles, which hold the
  /// rotation only to round-off: every pair and wall is proven again (certify), and a pile that
  /// is not proven apart and inside is an error, never a packing to go on with.
  void check_proven(int round) const {
    std::vector<Placement<double>> at;
    std::vector<int> shape_of;
    for (const auto& q : particles()) {
      at.push_back(to_placement(q.pose));
      shape_of.push_back(q.shape);
    }
    const Packing<Poly> pile(pile_.shapes(), shape_of, at, Container{Vec3<double>(room_.L, room_.W, room_.H), true});
    const auto c = certify(pile);
    if (c.holds()) return;
    char text[300];
    std::snprintf(text, sizeof text,
                  "phipack::pour: compaction round %d left particles %d and %d at a proven distance of %.3g and a "
                  "particle up to %.3g outside (normalised units)",
                  round, c.closest.first, c.closest.second, c.min_distance, c.worst_outside);
    throw std::logic_error(text);
  }

  /// The volume-weighted mean height of the centres: what a compaction lowers (the potential of
  /// monte_carlo_compact and compact, for the piston too).
  static double mean_height(const Packing<Poly>& packing) {
    double weighted = 0, volume = 0;
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const double v = packing.shape(i).volume();
      weighted += v * packing.placement(i).translation[2];
      volume += v;
    }
    return volume > 0 ? weighted / volume : 0.0;
  }

  /// The round's piston (phipack::piston_compress): the Monte Carlo anneal under gravity with the
  /// lid pressing, capped at the room's height; the room it opens is left for the levelling.
  void press(Packing<Poly>& packing, int round) {
    PistonOptions o = o_.piston;
    o.sweeps = o_.monte_carlo.sweeps;
    o.temperature = o_.monte_carlo.temperature;
    o.final_temperature = o_.monte_carlo.final_temperature;
    o.threads = o_.shake_threads;
    o.margin = o_.compact_margin;
    o.seed = o_.seed + std::uint64_t(round);
    const PistonReport report = piston_compress(packing, o, [&](const PistonSweep& w) {
      if (on_compaction_step && w.sweep % 50 == 0) on_compaction_step({round, "npt", w.sweep, w.lid});
    });
    stats_.compact_sweeps += long(report.sweeps.size());
    packing.set_container(Container{Vec3<double>(room_.L, room_.W, room_.H), true});
  }

  /// The particle at `at` as the pile keeps it, by Euler angles. They hold the rotation to
  /// round-off, so a particle touching a wall may come out by that much: it is moved back in by
  /// as much (the compaction keeps every pair apart by far more).
  Particle particle_inside(int shape, const Placement<double>& at) const {
    Pose<double> pose{at.translation, euler_zxz_from_matrix(at.rotation)};
    const auto& s = pile_.shape(shape);
    const auto placed = to_placement(pose);
    const Vec3<double> box(room_.L, room_.W, room_.H);
    for (int a = 0; a < 3; ++a) {
      Vec3<double> e = Vec3<double>::Zero();
      e[a] = 1;
      const double low = -support_value(s, placed, Vec3<double>(-e)), high = support_value(s, placed, e) - box[a];
      const double tiny = 8 * std::numeric_limits<double>::epsilon() * (box[a] + s.bounding_radius());
      if (low < 0 && -low < tiny) pose.translation[a] += -low + tiny;
      if (high > 0 && high < tiny) pose.translation[a] -= high + tiny;
    }
    return pile_.make_particle(shape, pose);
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
