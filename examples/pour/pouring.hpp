// Seed 000's pouring algorithm (Duriagina et al. 2023, section 4), composed from phipack's parts:
// polyhedral particles fall one by one into the cuboid Ω = [0,l] × [0,w] × [0,h].
//
//   Step 1   normalise: lengths in units of the number-weighted mean Feret diameter r.
//   Q, G     a particle's size class and shape type from their shares.
//   S        g random drops (x, y and orientation random, z falling): keep the lowest. A drop is
//            exact: against each neighbour the signed distance along the fall is convex, so Newton's
//            method from above reaches first contact without ever overlapping.
//   D        local NLP in all six placement variables and the separating planes of the neighbours
//            within reach (quasi-phi-functions + containment), minimising z; repeated while z falls.
//   Step 7   the active layer [h_max − Δ, h_max]: particles wholly below it are frozen (never visited
//            again: the cell grid is queried only inside the layer); Δ grows ×1.1 when a particle
//            lands on its lower limit.
//   Step 10  particles not wholly inside l × w × h are deleted.
//   Levelling (beyond seed 000, on by default, `finish = "cut"` turns it off): step 10 leaves a
//            rough top in which a layer of about one particle is half empty. As a recoater blade
//            or a strike-off would, the pour then goes on under a flat lid at h: step 10 is applied
//            first, and from then on only particles that end wholly inside l × w × h are kept,
//            until `lid_misses` in a row find no such room.
//
// Everything is reproducible from the options (one std::mt19937_64 stream), and the whole state
// can be saved between two particles and resumed bit for bit.
#pragma once

#include <phipack/nlp/nlopt_backend.hpp>
#include <phipack/nlp/packing_problem.hpp>
#include <phipack/phipack.hpp>
#if PHIPACK_WITH_IPOPT
#include <phipack/nlp/ipopt_backend.hpp>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace pour {

using Poly = phipack::ConvexPolyhedron<double>;
using phipack::Pose;
using phipack::Vec3;

struct SizeClass {
  double feret;  ///< average Feret diameter (= mean width), container units
  double share;  ///< fraction of the particles
};

/// Seed 000's Table 1, shares from the particle counts behind the percentages.
inline std::vector<SizeClass> table1_fraction(int fraction) {
  std::vector<std::pair<double, int>> c;
  switch (fraction) {
    case 1:
      c = {{96.6, 1}, {156.9, 2}, {199.7, 12}, {214.5, 17}, {228.3, 5}, {241.3, 6}};
      break;
    case 2:
      c = {{178.8, 14}, {183.4, 7}, {187.6, 18}, {193.6, 14}, {200.1, 20}};
      break;
    case 3:
      c = {{75.9, 5}, {92.3, 3}, {106.2, 7}, {118.4, 6}, {129.5, 5}, {139.8, 2}, {149.3, 7}, {158.3, 20}, {166.8, 21}};
      break;
    default:
      throw std::invalid_argument("fraction must be 1, 2 or 3");
  }
  int total = 0;
  for (const auto& [d, n] : c) total += n;
  std::vector<SizeClass> out;
  for (const auto& [d, n] : c) out.push_back({d, double(n) / total});
  return out;
}

/// A shape type: a prototype of mean width 1, and its share of the particles.
struct ShapeType {
  std::string name;
  Poly prototype;
  double share;
};

struct Options {
  std::vector<SizeClass> classes = table1_fraction(1);
  std::vector<ShapeType> types;  ///< empty: irregular_types() with the defaults below
  Vec3<double> container{2000, 2000, 2000};
  std::uint64_t seed = 1;
  int trials = 20;               ///< g of algorithm S
  std::string solver = "slsqp";  ///< algorithm D's backend: slsqp | ipopt | none (S only)
  /// D's phi-functions: "planes" (seed 000: quasi-phi-functions, three plane variables per
  /// neighbour) or "distance" (the signed distance itself as the phi-function: six variables in all).
  std::string model = "distance";
  double tolerance = 1e-12;  ///< D's relative x tolerance
  /// At most this many D rounds (D5: while D's objective decreases); 8: +0.3–0.5 points at 1.2×
  /// the time.
  int rounds = 6;
  double layer = 4;        ///< Δ = layer × largest bounding radius (seed 000: 4)
  double step = 0.25;      ///< δ: D's move per round in each coordinate, in units of r
  double turn = 0.6;       ///< D's change per round of each Euler angle, radians (and the shakes')
  int misses = 30;         ///< stop after this many particles in a row found no room (S fails)
  long max_particles = 0;  ///< 0: until the container is full
  /// S: "lowest" (seed 000's S5: the lowest feasible z on the line, cavities included) or "fall"
  /// (first contact falling from above the pile: physical pouring).
  std::string drop = "fall";
  int evaluations = 120;  ///< D: most evaluations (iterations for IPOPT) per NLP
  int shake_threads = 2;  ///< threads for the shakes (the result does not depend on it)
  int shakes = 2;         ///< D: random turns of a settled particle, kept when it then settles lower
  int starts = 2;         ///< D starts from this many of S's lowest landings (side by side; at most g); the lowest wins
  bool turn_trials = false;  ///< S: a new random orientation for every trial (seed 000 fixes it per particle)
  double margin = 1e-7;      ///< ρ kept between particles in D, units of r (round-off head-room)
  /// D's screening: neighbours within √3·step + screen·3·turn·R become constraints at once (1: the
  /// full bound on how far a round moves any point); the others join only if a solution comes
  /// within 2ρ of them, and the round is solved again.
  double screen = 0;
  std::string finish = "level";  ///< "level": refill the top under a lid after step 10; "cut": step 10 only
  int lid_misses = 100;          ///< levelling stops after this many particles in a row found no room
  /// D lowers z − wall_pull · Σ max(0, 2R − d), d the centre's distance to each side wall: within
  /// two bounding radii of a wall, settling also leans into it, so a particle there turns a face to
  /// the wall instead of resting askew against it (not in seed 000; 0 is its pure z).
  double wall_pull = 0.3;
  /// D: a neighbour whose gap along its last separating normal exceeds this (units of r) enters
  /// the NLP by that gap alone, a lower bound on the distance, without GJK (∞: GJK for every row).
  /// 1.2–1.3× faster, with packings as dense within the noise (README).
  double far_gap = 0.05;
};

/// The thorough search: more of everything that finds a lower place (S's drops, D's starts, the
/// shakes, the turn per round, the rounds), at about 2.5× the time per particle. On fraction 1
/// it packed 2.6 points denser than the defaults (README).
inline void thorough_search(Options& o) {
  o.trials = 100;
  o.starts = 4;
  o.shakes = 4;
  o.turn = 1.0;
  o.rounds = 8;
}

/// `count` irregular blocky prototypes: hulls of `points` random points on ellipsoids whose two
/// shorter semi-axes are drawn in [aspect, 1] (HDH titanium powder is blocky and irregular; seed
/// 000 gives no shapes).
inline std::vector<ShapeType> irregular_types(std::uint64_t seed, int count = 12, int points = 16, double share = 1,
                                              double aspect = 0.7) {
  std::mt19937_64 rng(seed ^ 0x5eed0000u);
  std::vector<ShapeType> out;
  for (int k = 0; k < count; ++k) {
    phipack::RandomPolyhedronOptions<double> o;
    o.points = points;
    const double b = aspect + (1 - aspect) * phipack::detail::unit_uniform(rng);
    o.aspect = {1.0, b, aspect + (1 - aspect) * phipack::detail::unit_uniform(rng)};
    out.push_back({"irregular-" + std::to_string(k), phipack::random_convex_polyhedron<double>(rng, o), share / count});
  }
  return out;
}

struct Particle {
  int shape;  ///< index into Pouring::shapes()
  Pose<double> pose;
  double radius;  ///< bounding radius, normalised units
  double bottom;  ///< lowest point (exact), normalised units
  double top;     ///< highest point (exact)
};

struct Stats {
  long used_pairs = 0, evaluations = 0, placed = 0, attempts = 0, misses_total = 0, d_solves = 0, d_improved = 0,
       d_rejected = 0;
  long d_regenerated = 0;  ///< D rounds solved again with neighbours the screening had left out
  long cut = 0;            ///< particles deleted by step 10 before levelling
  long levelled = 0;       ///< particles placed under the lid
  double s_seconds = 0, d_seconds = 0;
};

/// The pouring run: construct, then step() until done() (or run()); save()/load() for checkpoints.
class Pouring {
 public:
  explicit Pouring(Options options) : o_(std::move(options)), rng_(o_.seed) {
    validate_and_normalise();
    build_shapes();
    grid_init();
  }

  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] const Options& options() const { return o_; }
  [[nodiscard]] const Stats& stats() const { return stats_; }
  [[nodiscard]] double unit() const { return r_; }
  [[nodiscard]] double height_reached() const { return h_max_ * r_; }
  [[nodiscard]] bool levelling() const { return lid_; }
  [[nodiscard]] const std::vector<Particle>& particles() const { return particles_; }
  [[nodiscard]] const std::vector<Poly>& shapes() const { return shapes_; }  ///< normalised
  [[nodiscard]] int shape_class(int shape) const { return shape % int(o_.classes.size()); }
  [[nodiscard]] int shape_type(int shape) const { return shape / int(o_.classes.size()); }

  /// Pours one particle (steps 3–8). Sets done() when the container is full.
  void step() {
    if (done_) return;
    if (o_.max_particles > 0 && long(particles_.size()) >= o_.max_particles) {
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
      if (++misses_in_row_ < (lid_ ? o_.lid_misses : o_.misses)) return;
      if (!lid_ && o_.finish == "level") {
        put_on_lid();
      } else {
        done_ = true;
      }
    };
    if (!(p.pose.translation[2] <= H_ + p.radius)) {  // seed 000: no room in L × W × (H + 2R)
      miss();
      return;
    }
    // Under the lid, a particle whose lowest drop still sticks out by more than half its radius is
    // not worth a D solve: D rarely lowers it that far (a measured shortcut; misses cost D time).
    if (lid_ && p.top > H_ + 0.5 * p.radius) {
      miss();
      return;
    }
    if (o_.solver != "none") {
      settle(p, landings);
      shake(p);
    }
    stats_.d_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (lid_ && !(p.top <= H_)) {  // under the lid only what ends wholly inside counts
      miss();
      return;
    }
    misses_in_row_ = 0;
    add(p);
    update_layer(p);
    ++stats_.placed;
    if (lid_) ++stats_.levelled;
  }

  void run(const std::function<void(const Pouring&)>& progress = {}) {
    while (!done_) {
      step();
      if (progress) progress(*this);
    }
  }

  /// Step 10: the particles wholly inside l × w × h (within `tolerance`, container units).
  [[nodiscard]] std::vector<int> inside(double tolerance) const {
    std::vector<int> keep;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const auto& p = particles_[i];
      const double slack = phipack::containment_phi(shapes_[std::size_t(p.shape)], phipack::to_placement(p.pose),
                                                    Vec3<double>(L_, W_, H_));
      if (slack * r_ >= -tolerance) keep.push_back(int(i));
    }
    return keep;
  }

  /// Shape `k` in container units, and a particle's pose in container units (step 9).
  [[nodiscard]] Poly shape_in_container_units(int k) const { return shapes_[std::size_t(k)].scaled(r_); }
  [[nodiscard]] Pose<double> pose_in_container_units(int i) const {
    auto pose = particles_[std::size_t(i)].pose;
    pose.translation *= r_;
    return pose;
  }

  /// Every pair among `subset` whose bounding spheres meet, found with the cell grid.
  template <class F>
  void for_each_close_pair(const std::vector<int>& subset, F&& f) const {
    std::vector<char> in(particles_.size(), 0);
    for (int i : subset) in[std::size_t(i)] = 1;
    std::vector<int> near;
    for (int i : subset) {
      const auto& p = particles_[std::size_t(i)];
      near.clear();
      query(p.pose.translation, p.radius + max_radius_, -1e300, near);
      for (int j : near) {
        if (j <= i || !in[std::size_t(j)]) continue;
        const auto& q = particles_[std::size_t(j)];
        if ((p.pose.translation - q.pose.translation).norm() <= p.radius + q.radius) f(i, j);
      }
    }
  }

  // ---- checkpoints: the whole state as text, resumable bit for bit
  [[nodiscard]] std::string save() const {
    std::ostringstream s;
    s.precision(17);
    s << "phipack-pour-state 2\n" << rng_ << '\n';
    s << h_max_ << ' ' << delta_ << ' ' << misses_in_row_ << ' ' << done_ << ' ' << lid_ << ' ' << stats_.cut << ' '
      << stats_.levelled << ' ' << stats_.d_regenerated << '\n';
    s << stats_.placed << ' ' << stats_.attempts << ' ' << stats_.misses_total << ' ' << stats_.d_solves << ' '
      << stats_.d_improved << ' ' << stats_.d_rejected << ' ' << stats_.s_seconds << ' ' << stats_.d_seconds << ' '
      << stats_.used_pairs << ' ' << stats_.evaluations << '\n';
    s << particles_.size() << '\n';
    for (const auto& p : particles_) {
      s << p.shape;
      for (int k = 0; k < 3; ++k) s << ' ' << std::hexfloat << p.pose.translation[k];
      for (int k = 0; k < 3; ++k) s << ' ' << p.pose.euler[k];
      s << std::defaultfloat << '\n';
    }
    return s.str();
  }
  void load(const std::string& text) {
    std::istringstream s(text);
    std::string magic;
    int version = 0;
    s >> magic >> version;
    if (magic != "phipack-pour-state" || (version != 1 && version != 2))
      throw std::runtime_error("not a phipack-pour checkpoint");
    s >> rng_;
    s >> h_max_ >> delta_ >> misses_in_row_ >> done_;
    lid_ = false;
    if (version >= 2) s >> lid_ >> stats_.cut >> stats_.levelled >> stats_.d_regenerated;
    s >> stats_.placed >> stats_.attempts >> stats_.misses_total >> stats_.d_solves >> stats_.d_improved >>
        stats_.d_rejected >> stats_.s_seconds >> stats_.d_seconds >> stats_.used_pairs >> stats_.evaluations;
    std::size_t n = 0;
    s >> n;
    particles_.clear();
    grid_init();
    for (std::size_t i = 0; i < n; ++i) {
      int shape = 0;
      std::string v[6];
      s >> shape;
      for (auto& x : v) s >> x;
      if (!s || shape < 0 || shape >= int(shapes_.size())) throw std::runtime_error("checkpoint is damaged");
      Pose<double> pose;
      for (int k = 0; k < 3; ++k) pose.translation[k] = std::strtod(v[k].c_str(), nullptr);
      for (int k = 0; k < 3; ++k) pose.euler[k] = std::strtod(v[3 + k].c_str(), nullptr);
      Particle p = make_particle(shape, pose);
      add(p);
    }
  }

 private:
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
    if (o_.trials < 1 || o_.trials > 100) throw std::invalid_argument("the trials g must be in [1, 100] (seed 000)");
    if (o_.starts < 1) throw std::invalid_argument("D's starts must be at least 1 (more than g: all g landings)");
    if (!(o_.screen >= 0 && o_.screen <= 1)) throw std::invalid_argument("the screen share must be in [0, 1]");
    if (!positive(o_.tolerance) || !positive(o_.layer) || !positive(o_.step) || !(o_.margin >= 0))
      throw std::invalid_argument("tolerance, layer and step must be positive; margin >= 0");
    if (o_.drop != "lowest" && o_.drop != "fall")
      throw std::invalid_argument("unknown drop '" + o_.drop + "' (lowest or fall)");
    if (o_.model != "planes" && o_.model != "distance")
      throw std::invalid_argument("unknown D model '" + o_.model + "' (planes or distance)");
    if (o_.finish != "level" && o_.finish != "cut")
      throw std::invalid_argument("unknown finish '" + o_.finish + "' (level or cut)");
    if (o_.lid_misses < 1) throw std::invalid_argument("lid misses must be at least 1");
    if (!(o_.wall_pull >= 0 && o_.wall_pull < 1))
      throw std::invalid_argument("the wall pull must be in [0, 1): at 1 a particle would climb as readily as fall");
    if (!(o_.far_gap > 0))
      throw std::invalid_argument(
          "the far gap must be positive: at 0 every separated neighbour would be a fixed plane");
    if (o_.solver != "slsqp" && o_.solver != "ipopt" && o_.solver != "none")
      throw std::invalid_argument("unknown solver '" + o_.solver + "' (slsqp, ipopt or none)");
#if !PHIPACK_WITH_IPOPT
    if (o_.solver == "ipopt") throw std::invalid_argument("this build has no IPOPT backend");
#endif
    r_ = 0;
    for (const auto& c : o_.classes) r_ += c.feret * c.share;
    L_ = o_.container[0] / r_;
    W_ = o_.container[1] / r_;
    H_ = o_.container[2] / r_;
  }

  void build_shapes() {
    for (const auto& t : o_.types) {
      for (const auto& c : o_.classes) shapes_.push_back(t.prototype.scaled_to_mean_width(c.feret / r_));
    }
    max_radius_ = 0;
    for (const auto& s : shapes_) max_radius_ = std::max(max_radius_, s.bounding_radius());
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      const auto& s = shapes_[k];
      if (o_.classes[k % o_.classes.size()].share > 0 && o_.types[k / o_.classes.size()].share > 0 &&
          2 * s.bounding_radius() >= std::min({L_, W_, H_})) {
        std::ostringstream what;
        what << "the container is smaller than a particle (" << o_.types[k / o_.classes.size()].name << ", Feret "
             << o_.classes[k % o_.classes.size()].feret << ", bounding diameter " << 2 * s.bounding_radius() * r_
             << ")";
        throw std::invalid_argument(what.str());
      }
    }
    delta_ = o_.layer * max_radius_;  // step 2
  }

  // ---- Algorithms Q and G: the first index whose cumulative share reaches a uniform draw
  double uniform() { return phipack::detail::unit_uniform(rng_); }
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

  Particle make_particle(int shape, const Pose<double>& pose) const {
    const auto& s = shapes_[std::size_t(shape)];
    const auto at = phipack::to_placement(pose);
    const Vec3<double> up(0, 0, 1);
    // support_value of a placed shape includes n·v: the lowest point is −h(−e_z), the highest h(e_z).
    return {shape, pose, s.bounding_radius(), -phipack::support_value(s, at, Vec3<double>(-up)),
            phipack::support_value(s, at, up)};
  }

  [[nodiscard]] double lower_limit() const { return h_max_ - delta_; }
  /// Seed 000's z ≥ z_min: the centre stays R above the active layer's lower limit, so a new
  /// particle never reaches a frozen one.
  [[nodiscard]] double z_floor(double radius) const { return lower_limit() + radius; }

  /// Shakes: the settled particle turned a little at random, lifted, dropped and settled again;
  /// the lowest result is kept if it is lower. SLSQP can stop at a kink of the distance (faces
  /// touching); a shake steps past it. The shakes are independent, so they run on threads; the
  /// turns are drawn first, so the result does not depend on the number of threads.
  void shake(Particle& p) {
    if (o_.shakes <= 0) return;
    std::vector<Vec3<double>> turns(std::size_t(o_.shakes));
    for (auto& e : turns) {
      e = p.pose.euler;
      for (int a = 0; a < 3; ++a) e[a] += o_.turn * (2 * uniform() - 1);
    }
    std::vector<Particle> out(turns.size(), p);
    std::vector<Stats> stats(turns.size());
    std::vector<char> ok(turns.size(), 0);
    in_parallel(turns.size(), [&](std::size_t k) {
      Particle q = make_particle(p.shape, {p.pose.translation + Vec3<double>(0, 0, 2 * p.radius), turns[k]});
      if (lid_ && q.top > H_)  // lifted no higher than the lid
        q = make_particle(q.shape, {q.pose.translation - Vec3<double>(0, 0, q.top - H_), q.pose.euler});
      std::vector<int> around;
      query(q.pose.translation, q.radius + max_radius_, lower_limit(), around);
      if (!repair(q, around)) return;
      q = make_particle(
          q.shape,
          {{q.pose.translation[0], q.pose.translation[1], fall(shapes_[std::size_t(q.shape)], q.pose)}, q.pose.euler});
      algorithm_d(q, stats[k]);
      out[k] = q;
      ok[k] = 1;
    });
    for (std::size_t k = 0; k < turns.size(); ++k) {
      add_d_stats(stats[k]);
      if (ok[k] && energy(out[k].pose.translation, out[k].radius) < energy(p.pose.translation, p.radius)) p = out[k];
    }
  }

  /// D from each of S's lowest landings (Options::starts), side by side on the shake threads; the
  /// lowest settled particle wins (ties: the lower landing). A landing that sticks out of the lid
  /// by more than half its radius is not settled.
  void settle(Particle& p, const std::vector<Particle>& landings) {
    std::vector<Particle> out(landings);
    std::vector<Stats> stats(landings.size());
    std::vector<char> ok(landings.size(), 0);
    in_parallel(landings.size(), [&](std::size_t k) {
      if (k > 0 && lid_ && out[k].top > H_ + 0.5 * out[k].radius) return;
      algorithm_d(out[k], stats[k]);
      ok[k] = 1;
    });
    for (std::size_t k = 0; k < landings.size(); ++k) {
      add_d_stats(stats[k]);
      if (ok[k] && (k == 0 || energy(out[k].pose.translation, out[k].radius) < energy(p.pose.translation, p.radius)))
        p = out[k];
    }
  }

  /// work(0), …, work(n − 1) on up to Options::shake_threads threads. Each k must touch only its
  /// own outputs, so the result does not depend on the number of threads.
  template <class Work>
  void in_parallel(std::size_t n, Work&& work) const {
    const std::size_t threads = std::min<std::size_t>(std::size_t(std::max(1, o_.shake_threads)), n);
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (std::size_t k = t; k < n; k += threads) work(k);
      });
    for (std::size_t k = 0; k < n; k += threads) work(k);
    for (auto& t : pool) t.join();
  }

  void add_d_stats(const Stats& s) {
    stats_.d_solves += s.d_solves;
    stats_.d_improved += s.d_improved;
    stats_.d_rejected += s.d_rejected;
    stats_.d_regenerated += s.d_regenerated;
    stats_.used_pairs += s.used_pairs;
    stats_.evaluations += s.evaluations;
  }

  // ---- Algorithm S
  /// The lowest of the g landings first, then the next lowest, up to Options::starts of them. When
  /// no landing is feasible, one particle with z = +∞.
  std::vector<Particle> algorithm_s(int shape) {
    const auto& s = shapes_[std::size_t(shape)];
    const double R = s.bounding_radius();
    // The draws come first, in seed 000's order; the drops are independent and run side by side.
    std::vector<Pose<double>> drops;
    Vec3<double> euler = random_orientation();                    // S2: the angles are fixed for all trials...
    for (int k = 0; k < o_.trials; ++k) {                         // S3–S7
      if (k > 0 && o_.turn_trials) euler = random_orientation();  // ...unless asked to draw them per trial
      const auto at0 = phipack::to_placement(Pose<double>{Vec3<double>::Zero(), euler});
      // Exact x, y ranges that keep the particle between the walls in this orientation.
      const double x0 = phipack::support_value(s, at0, Vec3<double>(-1, 0, 0));
      const double x1 = L_ - phipack::support_value(s, at0, Vec3<double>(1, 0, 0));
      const double y0 = phipack::support_value(s, at0, Vec3<double>(0, -1, 0));
      const double y1 = W_ - phipack::support_value(s, at0, Vec3<double>(0, 1, 0));
      const double below = phipack::support_value(s, at0, Vec3<double>(0, 0, -1));
      const double x = x0 + (x1 - x0) * uniform();
      const double y = y0 + (y1 - y0) * uniform();
      drops.push_back({{x, y, std::max(h_max_ + R, std::max(below, z_floor(R)))}, euler});  // above all
    }
    in_parallel(drops.size(), [&](std::size_t k) {
      drops[k].translation[2] = o_.drop == "lowest" ? lowest_feasible(s, drops[k]) : fall(s, drops[k]);
    });
    std::vector<Pose<double>> landed;
    for (const auto& d : drops)
      if (std::isfinite(d.translation[2])) landed.push_back(d);
    // Stable, so equal heights keep the order they were drawn in.
    std::stable_sort(landed.begin(), landed.end(),
                     [](const auto& a, const auto& b) { return a.translation[2] < b.translation[2]; });
    std::vector<Particle> out;
    for (std::size_t k = 0; k < landed.size() && int(k) < o_.starts; ++k)
      out.push_back(make_particle(shape, landed[k]));
    if (out.empty()) {
      Particle none{shape, {}, R, 0, 0};
      none.pose.translation[2] = std::numeric_limits<double>::infinity();
      out.push_back(none);
    }
    return out;
  }

  /// S5: the lowest feasible z on the vertical line through (x, y), cavities included. Along the
  /// line, each neighbour's overlap is an interval (convexity); the lowest point left uncovered is
  /// found bottom-up: a candidate inside some interval jumps to that interval's upper end, found by
  /// Newton's method from above, until no neighbour covers it.
  double lowest_feasible(const Poly& s, Pose<double> pose) const {
    std::vector<int> near_;
    const double R = s.bounding_radius();
    const auto at0 = phipack::to_placement(Pose<double>{{0, 0, 0}, pose.euler});
    const double below = phipack::support_value(s, at0, Vec3<double>(0, 0, -1));
    const double above = phipack::support_value(s, at0, Vec3<double>(0, 0, 1));
    const double limit = pose.translation[2];
    double c = std::max(below, z_floor(R));
    near_.clear();
    column(pose.translation[0], pose.translation[1], R, near_);
    for (std::size_t jumps = 0; jumps <= 4 * near_.size() + 4 && c < limit; ++jumps) {
      bool covered = false;
      for (int j : near_) {
        const auto& q = particles_[std::size_t(j)];
        if (c - below > q.top || c + above < q.bottom) continue;  // the extents in z do not meet
        pose.translation[2] = c;
        if ((pose.translation - q.pose.translation).squaredNorm() > std::pow(R + q.radius + o_.margin, 2)) continue;
        const auto& qs = shapes_[std::size_t(q.shape)];
        const auto at_q = phipack::to_placement(q.pose);
        if (phipack::signed_distance(s, phipack::to_placement(pose), qs, at_q).value >= o_.margin) continue;
        // Inside j's interval (or closer than ρ): jump to its upper end, reached from above j.
        pose.translation[2] = q.top + below;
        const double t = first_contact(s, pose, q, 0, pose.translation[2] - c);
        c = std::max(std::nextafter(c, 1e300), q.top + below - t);
        covered = true;
        break;
      }
      if (!covered) return c;
    }
    pose.translation[2] = limit;  // no gap below the start: fall from above as a fallback
    return fall(s, pose);
  }

  /// The lowest z reached by falling straight down from a feasible pose, x, y and angles fixed:
  /// first contact with a particle whose x-y extent overlaps (S4's Ξ), the floor or the layer's limit.
  double fall(const Poly& s, Pose<double> pose) const {
    std::vector<int> near_;
    std::vector<std::pair<double, int>> order_;
    const double R = s.bounding_radius();
    const double below =
        phipack::support_value(s, phipack::to_placement(Pose<double>{{0, 0, 0}, pose.euler}), Vec3<double>(0, 0, -1));
    const double z0 = pose.translation[2];
    double fall = std::max(0.0, z0 - std::max(below, z_floor(R)));
    near_.clear();
    column(pose.translation[0], pose.translation[1], R, near_);
    order_.clear();
    for (int j : near_) order_.push_back({particles_[std::size_t(j)].top, j});
    std::sort(order_.begin(), order_.end(), std::greater<>());
    for (const auto& [top, j] : order_) {
      // The particle's lowest point reaches j's top only after falling z0 − below − top.
      const double earliest = z0 - below - top;
      if (earliest >= fall) break;  // sorted by top: no later j can stop the fall sooner
      fall = std::min(fall, first_contact(s, pose, particles_[std::size_t(j)], std::max(0.0, earliest), fall));
    }
    return z0 - fall;
  }

  /// Newton's method on the convex function t ↦ signed distance after a fall t: from the left it
  /// never passes the first root, so every iterate is feasible. Returns min(first contact, limit).
  double first_contact(const Poly& s, Pose<double> pose, const Particle& other, double t, double limit) const {
    const double z0 = pose.translation[2];
    const auto& q = shapes_[std::size_t(other.shape)];
    const auto at_q = phipack::to_placement(other.pose);
    // Stop at a gap of 1.5–3 ρ (never an overlap), so that D starts feasible for its own margin ρ.
    const double target = 1.5 * o_.margin, contact = 3 * o_.margin;
    for (int it = 0; it < 60; ++it) {
      pose.translation[2] = z0 - t;
      const auto d = phipack::signed_distance(s, phipack::to_placement(pose), q, at_q);
      if (d.value <= contact) return t;
      const double slope = d.normal[2];     // d(distance)/d(fall) = n_z (n from the particle to `other`)
      if (!(slope < -1e-12)) return limit;  // never gets closer: by convexity no contact ahead
      t += (d.value - target) / -slope;
      if (t >= limit) return limit;
    }
    return t;
  }

  // ---- Algorithm D
  void algorithm_d(Particle& p, Stats& stats) const {
    const auto& s = shapes_[std::size_t(p.shape)];
    const double R = p.radius, move = o_.step, turn = o_.turn;
    // How far any point of the particle can travel in one round: translation by at most `move`
    // per coordinate, each Euler angle by at most `turn` (a rotation of at most 3·turn).
    const double reach = std::sqrt(3.0) * move + 3 * turn * R;
    // Most rounds turn the particle far less than that bound, so with the distance model the
    // neighbours are screened with a fraction `screen` of the turning part, and any neighbour the
    // solution then comes within 2ρ of joins Ξ_k and the round is solved again (constraint
    // generation): the NLPs stay small and nothing in reach is left unchecked.
    const double screen = o_.model == "distance" ? std::sqrt(3.0) * move + o_.screen * 3 * turn * R : reach;
    std::vector<int> near, used;
    bool turning = true;
    for (int round = 0; round < o_.rounds; ++round) {  // D2–D5
      near.clear();
      used.clear();
      query(p.pose.translation, R + max_radius_ + reach, lower_limit(), near);
      const auto at = phipack::to_placement(p.pose);
      for (int j : near) {
        const auto& q = particles_[std::size_t(j)];
        if ((q.pose.translation - p.pose.translation).norm() - q.radius - R > screen) continue;
        // Ξ_k: the neighbours within the screening reach become constraints at once.
        if (phipack::signed_distance(s, at, shapes_[std::size_t(q.shape)], phipack::to_placement(q.pose)).value >
            screen)
          continue;
        used.push_back(j);
      }
      const Vec3<double> c = p.pose.translation;
      // SLSQP can stall where the signed distance has a kink in the angles (faces touching); a round
      // that then slides without turning usually still descends, so D alternates to such a round.
      const double t = turning ? turn : 0;
      std::optional<Pose<double>> found;
      for (int pass = 0; pass < 4; ++pass) {
        phipack::nlp::PackingProblem<Poly> packing;
        packing.add_object(s, p.pose);
        if (o_.model == "planes") {
          for (int j : used)
            packing.add_pair(0, packing.add_object(shapes_[std::size_t(particles_[std::size_t(j)].shape)],
                                                   particles_[std::size_t(j)].pose, true));
        }
        unsigned walls = 0;                          // only the walls within reach
        const Vec3<double> size(L_, W_, top_of(R));  // Ω* of seed 000: L × W × (H + 2R)
        for (int axis = 0; axis < 3; ++axis) {
          if (c[axis] - R - reach <= 0) walls |= 1u << (2 * axis);
          if (c[axis] + R + reach >= size[axis]) walls |= 1u << (2 * axis + 1);
        }
        packing.set_container(size);
        packing.set_walls(walls);
        packing.set_min_distance(o_.margin);
        packing.minimise_coordinate(0, 2);
        phipack::nlp::Problem problem = packing.build();
        if (o_.wall_pull > 0) {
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
        if (o_.model == "distance") add_distance_constraints(problem, p.shape, used);
        const int v = packing.object_variable(0);
        for (int k = 0; k < 3; ++k) problem.set_bounds(v + k, c[k] - move, c[k] + move);
        problem.set_bounds(v + 2, std::max(c[2] - move, z_floor(R)), c[2] + move);
        for (int k = 0; k < 3; ++k) problem.set_bounds(v + 3 + k, p.pose.euler[k] - t, p.pose.euler[k] + t);
        ++stats.d_solves;
        const auto result = solve(problem);
        stats.used_pairs += long(used.size());
        stats.evaluations += result.evaluations;
        if (result.x.empty()) break;
        found = packing.pose(result.x, 0);
        if (screen >= reach) break;
        // Neighbours left out that the solution comes too close to join, and the round runs again.
        const auto at_next = phipack::to_placement(*found);
        bool added = false;
        for (int j : near) {
          if (std::find(used.begin(), used.end(), j) != used.end()) continue;
          const auto& q = particles_[std::size_t(j)];
          if ((q.pose.translation - found->translation).norm() - q.radius - R > 2 * o_.margin) continue;
          if (phipack::signed_distance(s, at_next, shapes_[std::size_t(q.shape)], phipack::to_placement(q.pose)).value <
              2 * o_.margin) {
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
      // Accept only what the signed distance certifies (against every particle in reach, not only
      // Ξ_k): D must never create an overlap. The backend stops within its tolerances, so a slightly
      // infeasible end point is first pushed out of what it touches.
      Particle candidate = make_particle(p.shape, next);
      if (!repair(candidate, near) || !(energy(candidate.pose.translation, R) < before)) {
        ++stats.d_rejected;
        break;
      }
      // D moved the particle off its support: let it fall to the next contact before the next round.
      const double landed = fall(s, candidate.pose);
      if (landed < candidate.pose.translation[2])
        candidate = make_particle(
            p.shape, {{candidate.pose.translation[0], candidate.pose.translation[1], landed}, candidate.pose.euler});
      p = candidate;
      ++stats.d_improved;
    }
  }

  /// One constraint per neighbour: the signed distance (a phi-function, normalised) minus ρ. Its
  /// gradient in the pose comes from the witness point: ∂/∂v = −n, ∂/∂θk = −n · (∂M/∂θk) p*, where
  /// p* is the witness in the particle's frame (exact wherever the witness is unique).
  void add_distance_constraints(phipack::nlp::Problem& problem, int shape, const std::vector<int>& used) const {
    if (used.empty()) return;
    phipack::nlp::ConstraintBlock block;
    block.rows = int(used.size());
    for (int r = 0; r < block.rows; ++r) {
      for (int c = 0; c < 6; ++c) block.structure.push_back({r, c});
    }
    // Each pair starts GJK from its last normal: the optimiser's iterates are close together.
    auto hints = std::make_shared<std::vector<Vec3<double>>>(used.size(), Vec3<double>::Zero());
    // The neighbours are fixed: their rotations are computed once, not at every evaluation.
    std::vector<phipack::Placement<double>> others;
    for (int j : used) others.push_back(phipack::to_placement(particles_[std::size_t(j)].pose));
    block.evaluate = [this, shape, used, hints, others = std::move(others)](
                         std::span<const double> x, std::span<double> values, std::span<double> jac) {
      const Pose<double> pose{Vec3<double>(x[0], x[1], x[2]), Vec3<double>(x[3], x[4], x[5])};
      const auto d_at = phipack::differentiable(pose);
      const auto& s = shapes_[std::size_t(shape)];
      phipack::SignedDistanceOptions<double> options;
      for (std::size_t r = 0; r < used.size(); ++r) {
        const auto& q = particles_[std::size_t(used[r])];
        const auto& sq = shapes_[std::size_t(q.shape)];
        Vec3<double> normal = (*hints)[r], point_a;
        // A neighbour well clear along its last normal is far from active: the gap along that
        // normal, a proven lower bound on the distance, is value enough, and costs two support
        // points instead of GJK (half the rows of a solve are this far).
        bool far = false;
        if (!normal.isZero()) {
          point_a = phipack::support_point(s, d_at.placement, normal);
          values[r] = normal.dot(phipack::support_point(sq, others[r], Vec3<double>(-normal)) - point_a);
          far = values[r] > o_.far_gap;
        }
        if (far) {
          values[r] -= o_.margin;
        } else {
          options.hint = normal;
          const auto d = phipack::signed_distance(s, d_at.placement, sq, others[r], options);
          normal = (*hints)[r] = d.normal;
          point_a = d.point_a;
          values[r] = d.value - o_.margin;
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

  phipack::nlp::Result solve(const phipack::nlp::Problem& problem) const {
#if PHIPACK_WITH_IPOPT
    if (o_.solver == "ipopt") {
      phipack::nlp::IpoptSolver solver;
      solver.tolerance = o_.tolerance;
      solver.constraint_tolerance = 1e-10;
      solver.max_iterations = o_.evaluations;
      return solver.solve(problem);
    }
#endif
    phipack::nlp::NloptSolver solver;
    solver.algorithm = phipack::nlp::NloptAlgorithm::slsqp;
    solver.relative_x_tolerance = o_.tolerance;
    solver.relative_f_tolerance = o_.tolerance * 1e-2;
    solver.constraint_tolerance = 1e-10;
    solver.max_evaluations = o_.evaluations;
    return solver.solve(problem);
  }

  /// Certifies p against the walls, the floor of the layer and `near`: at most a few times, the
  /// worst violation is undone by a translation (away from the wall, or along the signed
  /// distance's normal), then everything is checked again. False if p stays infeasible.
  bool repair(Particle& p, const std::vector<int>& near) const {
    const auto& s = shapes_[std::size_t(p.shape)];
    const double tol = 1e-9, push = 1e-7;
    for (int attempt = 0; attempt < 4; ++attempt) {
      const auto at = phipack::to_placement(p.pose);
      const Vec3<double> size(L_, W_, top_of(p.radius));
      double worst = -tol;
      Vec3<double> shift = Vec3<double>::Zero();
      for (int axis = 0; axis < 3; ++axis) {
        Vec3<double> e = Vec3<double>::Zero();
        e[axis] = 1;
        const double low = -phipack::support_value(s, at, Vec3<double>(-e));
        const double high = size[axis] - phipack::support_value(s, at, e);
        if (low < worst) worst = low, shift = (push - low) * e;
        if (high < worst) worst = high, shift = -(push - high) * e;
      }
      const double z_gap = p.pose.translation[2] - z_floor(p.radius);
      if (z_gap < worst) worst = z_gap, shift = Vec3<double>(0, 0, push - z_gap);
      for (int j : near) {
        const auto& q = particles_[std::size_t(j)];
        const auto d = phipack::signed_distance(s, at, shapes_[std::size_t(q.shape)], phipack::to_placement(q.pose));
        if (d.value < worst) worst = d.value, shift = -(push - d.value) * d.normal;
      }
      if (worst >= -tol) return true;
      if (worst < -1e-3) return false;  // not a round-off matter: refuse the step
      p = make_particle(p.shape, {p.pose.translation + shift, p.pose.euler});
    }
    return false;
  }

  /// What D lowers for a particle of bounding radius R centred at c: its height, less the pull
  /// towards the side walls within 2R (Options::wall_pull); its gradient in c if asked.
  [[nodiscard]] double energy(const Vec3<double>& c, double R, Vec3<double>* gradient = nullptr) const {
    double e = c[2];
    if (gradient) *gradient = Vec3<double>(0, 0, 1);
    if (o_.wall_pull <= 0) return e;
    const double band = 2 * R;
    const double distance[4] = {c[0], L_ - c[0], c[1], W_ - c[1]};
    for (int k = 0; k < 4; ++k) {
      if (distance[k] >= band) continue;
      e -= o_.wall_pull * (band - distance[k]);
      if (gradient) (*gradient)[k / 2] += k % 2 == 0 ? o_.wall_pull : -o_.wall_pull;
    }
    return e;
  }

  /// Ω*'s height for a particle of bounding radius R: seed 000's H + 2R, or the lid h when levelling.
  [[nodiscard]] double top_of(double R) const { return lid_ ? H_ : H_ + 2 * R; }

  /// Levelling begins: step 10 now, then the lid. The grid is rebuilt over the kept particles.
  void put_on_lid() {
    const std::vector<int> keep = inside(0.0);
    std::vector<Particle> kept;
    for (int i : keep) kept.push_back(particles_[std::size_t(i)]);
    stats_.cut += long(particles_.size() - kept.size());
    particles_.clear();
    grid_init();
    h_max_ = 0;
    for (const auto& q : kept) {
      add(q);
      h_max_ = std::max(h_max_, q.top);
    }
    lid_ = true;
    misses_in_row_ = 0;
  }

  // ---- Step 7
  void update_layer(const Particle& p) {
    if (lower_limit() > 0 && p.pose.translation[2] <= z_floor(p.radius) + 1e-9) {
      delta_ *= 1.1;  // the particle reached the lower limit: thicken the layer (frozen ones thaw)
    }
    h_max_ = std::max(h_max_, p.top);
  }

  // ---- the cell grid: cells of side 2·max R over the container (and above it)
  void grid_init() {
    cell_ = 2 * max_radius_;
    nx_ = std::max(1, int(std::ceil(L_ / cell_)));
    ny_ = std::max(1, int(std::ceil(W_ / cell_)));
    nz_ = std::max(1, int(std::ceil((H_ + 4 * max_radius_) / cell_)) + 1);
    cells_.assign(std::size_t(nx_) * std::size_t(ny_) * std::size_t(nz_), {});
  }
  [[nodiscard]] int clampi(double v, int n) const { return std::clamp(int(std::floor(v / cell_)), 0, n - 1); }
  void add(const Particle& p) {
    const auto& c = p.pose.translation;
    const int i = clampi(c[0], nx_), j = clampi(c[1], ny_), k = clampi(c[2], nz_);
    cells_[(std::size_t(k) * std::size_t(ny_) + std::size_t(j)) * std::size_t(nx_) + std::size_t(i)].push_back(
        int(particles_.size()));
    particles_.push_back(p);
  }
  /// Calls f(id) for every active particle (top not below `above`) in the cells that hold centres
  /// in the box lo..hi: cells wholly below the layer are never visited.
  template <class F>
  void for_each_in_cells(const Vec3<double>& lo, const Vec3<double>& hi, double above, F&& f) const {
    for (int k = clampi(std::max(lo[2], above - max_radius_), nz_); k <= clampi(hi[2], nz_); ++k) {
      for (int j = clampi(lo[1], ny_); j <= clampi(hi[1], ny_); ++j) {
        for (int i = clampi(lo[0], nx_); i <= clampi(hi[0], nx_); ++i) {
          for (int id :
               cells_[(std::size_t(k) * std::size_t(ny_) + std::size_t(j)) * std::size_t(nx_) + std::size_t(i)])
            if (particles_[std::size_t(id)].top >= above) f(id);
        }
      }
    }
  }
  /// Particles whose centre lies within `radius` (per coordinate) of c, skipping the frozen ones.
  void query(const Vec3<double>& c, double radius, double above, std::vector<int>& out) const {
    const Vec3<double> r = Vec3<double>::Constant(radius);
    for_each_in_cells(c - r, c + r, above, [&](int id) {
      if ((particles_[std::size_t(id)].pose.translation - c).cwiseAbs().maxCoeff() <= radius) out.push_back(id);
    });
  }
  /// S4's Ξ: active particles with |x − x_j| < R + R_j and |y − y_j| < R + R_j.
  void column(double x, double y, double R, std::vector<int>& out) const {
    const double reach = R + max_radius_;
    for_each_in_cells(
        {x - reach, y - reach, -1e300}, {x + reach, y + reach, h_max_ + max_radius_}, lower_limit(), [&](int id) {
          const auto& q = particles_[std::size_t(id)];
          if (std::abs(q.pose.translation[0] - x) < R + q.radius && std::abs(q.pose.translation[1] - y) < R + q.radius)
            out.push_back(id);
        });
  }

  Options o_;
  std::mt19937_64 rng_;
  double r_ = 1, L_ = 1, W_ = 1, H_ = 1;
  std::vector<Poly> shapes_;
  double max_radius_ = 0;
  double h_max_ = 0, delta_ = 0;
  int misses_in_row_ = 0;
  bool done_ = false;
  bool lid_ = false;
  std::vector<Particle> particles_;
  Stats stats_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<std::vector<int>> cells_;
};

}  // namespace pour
