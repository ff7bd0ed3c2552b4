// The options of the pour, described once. `describe(options, visitor)` lists every scalar
// option with its name, help text, range and whether it changes the result; from that one table
// come the command line (phipack-pour's flags and --help), the validation of the ranges, the JSON
// of the summary, and the fingerprint that a checkpoint must match to be resumed.
//
// Units: lengths of the algorithm (step, margin, far gap) are in units of the number-weighted
// mean Feret diameter r of the size classes ("normalised units", Duriagina 2023's step 1); the
// container is in the caller's units (µm for Duriagina 2023's scenes).
#pragma once

#include "phipack/pour/duriagina2023.hpp"

#include <phipack/compact/compaction.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/compact/piston.hpp>
#include <phipack/shapes/convex_polyhedron.hpp>

#include <nlohmann/json.hpp>
#include <phipack/io/json_keys.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace phipack::pour {

using Poly = ConvexPolyhedron<double>;

/// Algorithm D's backend.
enum class Solver { slsqp, ipopt, none };
/// D's phi-functions: Duriagina 2023's quasi-phi-functions (three plane variables per
/// neighbour), or the signed distance itself as the phi-function (six variables in all).
enum class Model { planes, distance };
/// Algorithm S: the lowest feasible z on the line, cavities included (Duriagina 2023's S5), or
/// the first contact falling from above the pile (physical pouring).
enum class DropRule { lowest, fall };
/// After step 10: refill the top under a flat lid at h ("level"), or stop ("cut").
enum class Finish { level, cut };
/// Once the container is full under the lid: compaction rounds, each followed by more
/// levelling. lp: phipack::compact, every particle at once by sequential linear programming
/// (Clp); mc: phipack::monte_carlo_compact, annealed hard-particle Monte Carlo; both: mc, then lp;
/// npt: phipack::piston_compress, mc's anneal with the lid as a piston under a rising pressure;
/// none: Duriagina 2023's algorithm alone. The default is mc (docs/compaction.md measures them).
enum class Compaction { none, lp, mc, both, npt };

/// The names of an enumeration's values, as the command line and the JSON files spell them.
template <class E>
struct EnumNames;
template <>
struct EnumNames<Solver> {
  static constexpr std::array<std::pair<Solver, std::string_view>, 3> values{
      {{Solver::slsqp, "slsqp"}, {Solver::ipopt, "ipopt"}, {Solver::none, "none"}}};
};
template <>
struct EnumNames<Model> {
  static constexpr std::array<std::pair<Model, std::string_view>, 2> values{
      {{Model::planes, "planes"}, {Model::distance, "distance"}}};
};
template <>
struct EnumNames<Compaction> {
  static constexpr std::array<std::pair<Compaction, std::string_view>, 5> values{{{Compaction::none, "none"},
                                                                                  {Compaction::lp, "lp"},
                                                                                  {Compaction::mc, "mc"},
                                                                                  {Compaction::both, "both"},
                                                                                  {Compaction::npt, "npt"}}};
};
template <>
struct EnumNames<DropRule> {
  static constexpr std::array<std::pair<DropRule, std::string_view>, 2> values{
      {{DropRule::lowest, "lowest"}, {DropRule::fall, "fall"}}};
};
template <>
struct EnumNames<Finish> {
  static constexpr std::array<std::pair<Finish, std::string_view>, 2> values{
      {{Finish::level, "level"}, {Finish::cut, "cut"}}};
};

template <class E>
concept NamedEnum = requires {
  EnumNames<E>::values;
};

template <NamedEnum E>
std::string enum_name(E e) {
  for (const auto& [v, name] : EnumNames<E>::values)
    if (v == e) return std::string(name);
  throw std::invalid_argument("an enumeration value without a name");
}

/// The names of E's values joined by ", " (for messages and help texts).
template <NamedEnum E>
std::string choices() {
  std::string out;
  for (const auto& [v, name] : EnumNames<E>::values) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

template <NamedEnum E>
E enum_value(std::string_view text, std::string_view what) {
  for (const auto& [v, name] : EnumNames<E>::values)
    if (name == text) return v;
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(text) + "' (" + choices<E>() + ")");
}

template <NamedEnum E>
void to_json(nlohmann::json& j, E e) {
  j = enum_name(e);
}
template <NamedEnum E>
void from_json(const nlohmann::json& j, E& e) {
  e = enum_value<E>(j.get<std::string>(), "value");
}

/// A shape type: a prototype of mean width 1, and its share of the particles.
struct ShapeType {
  std::string name;
  Poly prototype;
  double share;
};

/// The allowed values of a numeric option: lo ≤ v ≤ hi, or lo < v where lo_open.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  [[nodiscard]] bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  [[nodiscard]] std::string text() const {
    const auto number = [](double v) {
      if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
      std::string s = std::to_string(v);
      s.erase(s.find_last_not_of('0') + 1);
      if (!s.empty() && s.back() == '.') s.pop_back();
      return s;
    };
    return std::string(lo_open ? "(" : "[") + number(lo) + ", " + number(hi) + (hi_open ? ")" : "]");
  }
};
inline constexpr Range positive{0, std::numeric_limits<double>::infinity(), true, false};
inline constexpr Range non_negative{0, std::numeric_limits<double>::infinity(), false, false};

/// How an option enters the table: its name (JSON key; the command line's flag is the name
/// with '-' for '_'), help, range, and whether it changes the packing.
struct Field {
  std::string_view name;
  std::string_view help;
  Range range = {};
  bool changes_result = true;
};

/// The piston as the pour runs it: with gravity, the lid never above the container's top, from a
/// reduced pressure of 1 (a loose fluid) to 1e6 (jammed).
inline PistonOptions pour_piston() {
  PistonOptions p;
  p.gravity = true;
  p.capped = true;
  p.start_pressure = 1;
  return p;
}

/// Monte Carlo as the pour runs it: the library's anneal (T 0.3 → 1e-4) over 8000 sweeps a round,
/// which keeps fraction 1's 2000³ µm box within a minute on two cores (docs/compaction.md: the
/// sweeps against the density).
inline MonteCarloOptions pour_monte_carlo() {
  MonteCarloOptions m;
  m.sweeps = 8000;
  return m;
}

/// The LP compaction as the pour runs it (units: mean Feret diameters): at most 30 steps of a
/// trust region of 0.01 per coordinate and 0.02 rad.
inline CompactionOptions pour_lp_compaction() {
  CompactionOptions c;
  c.max_steps = 30;
  c.step = 0.01;
  return c;
}

struct Options {
  std::vector<SizeClass> classes = duriagina2023_fraction(1);
  std::vector<ShapeType> types;  ///< empty: irregular_types() with the seed below
  Vec3<double> container{2000, 2000, 2000};

  std::uint64_t seed = 1;
  int trials = 20;  ///< g of algorithm S
  Solver solver = Solver::slsqp;
  Model model = Model::distance;
  double tolerance = 1e-12;
  int rounds = 6;
  double layer = 4;
  double step = 0.25;
  double turn = 0.6;
  int misses = 30;
  long max_particles = 0;
  DropRule drop = DropRule::fall;
  int evaluations = 120;
  int shake_threads = 2;
  int shakes = 2;
  int starts = 2;
  bool turn_trials = false;
  double margin = 1e-7;
  double screen = 0;
  Finish finish = Finish::level;
  int lid_misses = 100;
  double wall_pull = 0.3;
  double far_gap = 0.05;
  Compaction compact = Compaction::mc;
  int compact_rounds = 2;
  double compact_window = 4;
  double compact_margin = 0;  ///< both methods' margin (mean Feret diameters; 0: each method's own)
  /// Each round's Monte Carlo (`--compact mc`): sweeps and the anneal's start and final
  /// temperature; the pour sets its threads, movable particles, margin and seed.
  MonteCarloOptions monte_carlo = pour_monte_carlo();
  /// Each round's LP compaction (`--compact lp`): steps and the trust region; the pour sets the
  /// rest as for Monte Carlo.
  CompactionOptions lp_compaction = pour_lp_compaction();
  /// Each round's piston (`--compact npt`): the pressure's start and end; the sweeps and the
  /// anneal are Monte Carlo's, the pour sets the rest as for it.
  PistonOptions piston = pour_piston();
};

/// The table of Options' scalar fields: v(field, value) for each, in a fixed order. Works on a
/// const or a mutable Options (a visitor that writes takes `auto&`).
template <class O, class Visitor>
requires std::same_as<std::remove_const_t<O>, Options>
void describe(O& o, Visitor&& v) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  v(Field{"seed", "random seed (one std::mt19937_64 stream: the run is reproducible from the options)"}, o.seed);
  v(Field{"trials", "g: random drops per particle (algorithm S; Duriagina 2023: g in [1, 100])", {1, 100}}, o.trials);
  v(Field{"solver", "algorithm D's backend: slsqp (NLopt), ipopt, or none (S alone)"}, o.solver);
  v(Field{"model", "D's phi-functions: distance (the signed distance) or planes (Duriagina 2023's quasi-phi)"},
    o.model);
  v(Field{"tolerance", "algorithm D's relative x tolerance", positive}, o.tolerance);
  v(Field{"rounds", "at most this many D rounds per particle (D5: repeated while z falls)", {0, 100}}, o.rounds);
  v(Field{"layer", "active layer thickness Delta in largest bounding radii (Duriagina 2023: 4)", positive}, o.layer);
  v(Field{"step", "delta: D's move per round in each coordinate, in mean Feret diameters", positive}, o.step);
  v(Field{"turn", "D's change per round of each Euler angle, radians (and the shakes')", positive}, o.turn);
  v(Field{"misses", "stop after this many particles in a row find no room", {1, 100000}}, o.misses);
  v(Field{"max_particles", "stop after this many particles (0: until the container is full)", non_negative},
    o.max_particles);
  v(Field{"drop", "S: fall (first contact from above the pile) or lowest (Duriagina 2023's S5, cavities too)"}, o.drop);
  v(Field{"evaluations", "D: most evaluations (IPOPT: iterations) per NLP", {1, 100000}}, o.evaluations);
  v(Field{"shake_threads", "threads for D's starts and shakes (the result does not depend on it)", {1, 64}, false},
    o.shake_threads);
  v(Field{"shakes", "D: random turns of a settled particle, kept when it then settles lower", {0, 100}}, o.shakes);
  v(Field{"starts",
          "D: settle from this many of S's lowest landings side by side; the lowest wins (1: Duriagina "
          "2023; more than g: all landings)",
          {1, 100}},
    o.starts);
  v(Field{"turn_trials", "S: a new random orientation for every trial (Duriagina 2023: one per particle)"},
    o.turn_trials);
  v(Field{"margin", "rho kept between particles in D, mean Feret diameters (round-off head-room)", non_negative},
    o.margin);
  v(Field{"screen",
          "D: share of the turning reach screened into the NLP at once (1: all; the rest join on contact)",
          {0, 1}},
    o.screen);
  v(Field{"finish",
          "level (step 10, then refill the top under a flat lid at h) or cut (step 10 only: Duriagina "
          "2023)"},
    o.finish);
  v(Field{"lid_misses", "levelling stops after this many particles in a row find no room", {1, 100000}}, o.lid_misses);
  v(Field{"wall_pull",
          "D lowers z - pull x (2R - distance) to each side wall within 2R: particles there lean into "
          "the wall (0: Duriagina 2023's z alone)",
          {0, 1, false, true}},
    o.wall_pull);
  v(Field{"far_gap",
          "D: a neighbour this far along its last normal (mean Feret diameters) enters the NLP by that "
          "gap, a proven lower bound, without GJK (inf: GJK always)",
          {0, inf, true, false}},
    o.far_gap);
  v(Field{"compact",
          "once full under the lid, rounds of: lp (every particle at once, sequential LP; needs Clp), mc "
          "(annealed hard-particle Monte Carlo), both (mc then lp), npt (mc's anneal with the lid as a piston "
          "under a rising pressure), each followed by more levelling; or none (Duriagina 2023's algorithm alone)"},
    o.compact);
  v(Field{"compact_rounds", "compaction rounds, each followed by levelling", {1, 1000}}, o.compact_rounds);
  v(Field{"compact_steps", "most LP steps per compaction round", {1, 100000}}, o.lp_compaction.max_steps);
  v(Field{"compact_step", "the LP's trust region per coordinate of a move, mean Feret diameters", positive},
    o.lp_compaction.step);
  v(Field{"compact_turn", "the LP's trust region per coordinate of a turn, radians", {0, 0.5, false, true}},
    o.lp_compaction.turn);
  v(Field{"compact_sweeps", "Monte Carlo sweeps per round (a sweep: one trial move per particle)", {1, 1e9}},
    o.monte_carlo.sweeps);
  v(Field{"compact_temperature",
          "Monte Carlo start temperature: a lift of h is kept with probability exp(-h / (T R)), R the mean "
          "bounding radius, for a particle of mean volume",
          non_negative},
    o.monte_carlo.temperature);
  v(Field{"compact_final_temperature",
          "Monte Carlo temperature at the end of each round, reached by the same factor every sweep (at most "
          "the start temperature)",
          positive},
    o.monte_carlo.final_temperature);
  v(Field{"compact_pressure",
          "--compact npt: the piston's reduced pressure (beta P times the mean particle volume) at its start",
          positive},
    o.piston.start_pressure);
  v(Field{"compact_final_pressure", "--compact npt: the piston's reduced pressure at its end, reached geometrically",
          positive},
    o.piston.final_pressure);
  v(Field{"compact_window",
          "after the first round, only particles whose centre is this close under the lid move (mean Feret "
          "diameters; the levelling refills the top, the rest is compacted already); 0: every particle in "
          "every round",
          {0, inf, false, true}},
    o.compact_window);
  v(Field{"compact_margin",
          "gap a compaction move never brings a pair under, mean Feret diameters (0: 1e-7 of the mean bounding "
          "radius for mc, 2e-6 for lp)",
          {0, 0.1}},
    o.compact_margin);
}

/// The thorough search: more of everything that finds a lower place (S's drops, D's starts, the
/// shakes, the turn per round, the rounds), at about 2.5× the time per particle.
inline void thorough_search(Options& o) {
  o.trials = 100;
  o.starts = 4;
  o.shakes = 4;
  o.turn = 1.0;
  o.rounds = 8;
}

/// The scalar options as JSON (every field of the table; `result_only`: those that change the
/// packing).
inline nlohmann::json options_json(const Options& o, bool result_only = false) {
  nlohmann::json j = nlohmann::json::object();
  describe(o, [&](const Field& f, const auto& value) {
    if (result_only && !f.changes_result) return;
    j[std::string(f.name)] = value;
  });
  return j;
}

/// Reads the scalar options present in `j` into `o` (absent keys keep their values). A key that
/// names no option throws invalid_input naming it and the nearest option.
inline void read_options(const nlohmann::json& j, Options& o) {
  std::vector<std::string_view> known;
  describe(o, [&](const Field& f, const auto&) { known.push_back(f.name); });
  require_known_keys(j, known, "options");
  describe(o, [&](const Field& f, auto& value) {
    const std::string key(f.name);
    if (j.contains(key)) j.at(key).get_to(value);
  });
}

/// Options whose values lie outside the table's ranges throw std::invalid_argument with the name.
inline void check_ranges(const Options& o) {
  describe(o, [&](const Field& f, const auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (!f.range.contains(double(value)))
        throw std::invalid_argument(std::string(f.name) + " must be in " + f.range.text() + ", not " +
                                    nlohmann::json(value).dump());
    }
  });
}

/// Everything that changes the packing, as one line: a checkpoint resumes only under the same.
inline std::string fingerprint(const Options& o) {
  nlohmann::json j = options_json(o, true);
  for (const auto& c : o.classes) j["classes"].push_back({c.feret, c.share});
  for (const auto& t : o.types)
    j["types"].push_back({t.name, t.share, t.prototype.vertices().size(), t.prototype.volume()});
  j["container"] = {o.container[0], o.container[1], o.container[2]};
  return j.dump();
}

}  // namespace phipack::pour
