// phipack-pour: seed 000's pouring of polyhedral powder into a cuboid, predicting its filling factor.
//
//   phipack-pour --fraction 1 --out out/pour            # Table 1's fraction 1 in 2000³ µm
//   phipack-pour --fraction 1 2 3 --threads 2 --out out  # three runs, two at a time
//
// Every run writes DIR/summary.json, DIR/packing.json (the format of examples/common/packing_io.hpp),
// DIR/packing.ply (ParaView, MeshLab), DIR/front.svg and DIR/top.svg, and checkpoints its state to
// DIR/checkpoint.state: the same command after a kill continues where it stopped.
#include "../common/covered_fraction.hpp"
#include "../common/packing_io.hpp"
#include "pouring.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

namespace {

using phipack::Vec3;
using pour::Options;
using pour::Poly;
using pour::Pouring;

struct Run {
  std::string name;
  Options options;
  std::filesystem::path dir;
  int fraction = 0;  ///< Table 1's fraction, or 0 for user classes
};

/// Table 2 of seed 000 (experimental, paper's computed), %.
const std::map<int, std::pair<double, double>> table2{{1, {62.07, 59.43}}, {2, {67.18, 62.21}}, {3, {73.56, 68.77}}};

std::vector<std::pair<std::string, double>> parse_list(const std::string& text, const std::string& what) {
  std::vector<std::pair<std::string, double>> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto colon = item.rfind(':');
    if (colon == std::string::npos) throw std::invalid_argument(what + " item '" + item + "' is not name:share");
    std::size_t used = 0;
    const std::string number = item.substr(colon + 1);
    const double v = std::stod(number, &used);
    if (used != number.size()) throw std::invalid_argument(what + " item '" + item + "' has a bad share");
    out.push_back({item.substr(0, colon), v});
  }
  if (out.empty()) throw std::invalid_argument(what + " is empty");
  return out;
}

std::vector<pour::ShapeType> parse_shapes(const std::string& text, std::uint64_t seed, int variants, int points,
                                          double aspect) {
  static const std::map<std::string, phipack::PlatonicSolid> platonic{
      {"tetrahedron", phipack::PlatonicSolid::tetrahedron},
      {"cube", phipack::PlatonicSolid::cube},
      {"octahedron", phipack::PlatonicSolid::octahedron},
      {"dodecahedron", phipack::PlatonicSolid::dodecahedron},
      {"icosahedron", phipack::PlatonicSolid::icosahedron}};
  std::vector<pour::ShapeType> out;
  for (const auto& [name, share] : parse_list(text, "--shapes")) {
    if (name == "irregular") {
      for (auto& t : pour::irregular_types(seed, variants, points, share, aspect)) out.push_back(std::move(t));
    } else if (platonic.count(name)) {
      out.push_back(
          {name, phipack::platonic_solid<double>(platonic.at(name)).centered().scaled_to_mean_width(1.0), share});
    } else if (name.rfind("hull=", 0) == 0) {  // a user's convex hull: a text file of x y z lines
      std::ifstream in(name.substr(5));
      if (!in) throw std::invalid_argument("cannot read hull file " + name.substr(5));
      std::vector<phipack::Vec3<double>> pts;
      double x, y, z;
      while (in >> x >> y >> z) pts.emplace_back(x, y, z);
      out.push_back({name, Poly::from_points(pts).centered().scaled_to_mean_width(1.0), share});
    } else {
      throw std::invalid_argument("unknown shape '" + name +
                                  "' (irregular, tetrahedron, cube, octahedron, dodecahedron, icosahedron, hull=FILE)");
    }
  }
  return out;
}

/// Each shape type's name, share and the volume of its prototype (mean width 1).
nlohmann::json shape_names(const Options& o) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& t : o.types)
    j.push_back({{"name", t.name}, {"share", t.share}, {"volume_at_unit_mean_width", t.prototype.volume()}});
  return j;
}

/// Options that change the result (the checkpoint must match them to resume).
std::string fingerprint(const Options& o) {
  nlohmann::json j;
  for (const auto& c : o.classes) j["classes"].push_back({c.feret, c.share});
  for (const auto& t : o.types)
    j["types"].push_back({t.name, t.share, t.prototype.vertices().size(), t.prototype.volume()});
  j["container"] = phipack_examples::to_json(o.container);
  j["seed"] = o.seed;
  j["trials"] = o.trials;
  j["solver"] = o.solver;
  j["tolerance"] = o.tolerance;
  j["rounds"] = o.rounds;
  j["layer"] = o.layer;
  j["step"] = o.step;
  j["turn"] = o.turn;
  j["model"] = o.model;
  j["drop"] = o.drop;
  j["turn_trials"] = o.turn_trials;
  j["shakes"] = o.shakes;
  j["evaluations"] = o.evaluations;
  j["misses"] = o.misses;
  j["max_particles"] = o.max_particles;
  j["margin"] = o.margin;
  j["finish"] = o.finish;
  j["lid_misses"] = o.lid_misses;
  j["screen"] = o.screen;
  j["wall_pull"] = o.wall_pull;
  j["starts"] = o.starts;
  j["far_gap"] = o.far_gap;
  return j.dump();
}

struct ProgressBoard {
  std::mutex mutex;
  std::vector<std::string> lines;
  std::chrono::steady_clock::time_point last{};
  bool tty = isatty(2) != 0;
  void update(std::size_t k, std::string text, bool force = false) {
    std::lock_guard lock(mutex);
    lines[k] = std::move(text);
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last < std::chrono::milliseconds(tty ? 250 : 10000)) return;
    last = now;
    std::string all;
    for (const auto& l : lines) all += (all.empty() ? "" : " | ") + l;
    if (tty)
      fmt::print(stderr, "\r{:<150}", all);
    else
      fmt::print(stderr, "{}\n", all);
  }
};

std::string bar(double fraction, int width = 20) {
  const int full = std::clamp(int(fraction * width + 0.5), 0, width);
  return "[" + std::string(std::size_t(full), '#') + std::string(std::size_t(width - full), '.') + "]";
}

/// Certifies, writes every output of a finished run and returns its summary.
nlohmann::json finish(const Run& run, const Pouring& p, double seconds) {
  using phipack_examples::to_json;
  const auto& o = p.options();
  const double size_tol = 1e-6 * p.unit();           // 1e-6 of the mean particle size
  const std::vector<int> keep = p.inside(size_tol);  // step 10
  double volume = 0;
  std::vector<long> per_class(o.classes.size(), 0), per_type(o.types.size(), 0);
  for (int i : keep) {
    const int s = p.particles()[std::size_t(i)].shape;
    volume += p.shapes()[std::size_t(s)].volume() * std::pow(p.unit(), 3);
    ++per_class[std::size_t(p.shape_class(s))];
    ++per_type[std::size_t(p.shape_type(s))];
  }
  // Certificate, in container units: every close pair's signed distance, every particle's slack.
  double max_overlap = 0, max_violation = 0;
  long pairs = 0, contacts = 0;
  p.for_each_close_pair(keep, [&](int i, int j) {
    const auto& a = p.particles()[std::size_t(i)];
    const auto& b = p.particles()[std::size_t(j)];
    const auto d = phipack::signed_distance(p.shapes()[std::size_t(a.shape)], phipack::to_placement(a.pose),
                                            p.shapes()[std::size_t(b.shape)], phipack::to_placement(b.pose));
    max_overlap = std::max(max_overlap, -d.lower * p.unit());
    ++pairs;
    if (d.upper < 1e-5) contacts += 2;  // touching, to 1e-5 of the mean size
  });
  const Vec3<double> box = o.container;
  std::vector<phipack_examples::Mesh> meshes;
  std::vector<std::array<int, 3>> colours;
  nlohmann::json shapes = nlohmann::json::array(), objects = nlohmann::json::array();
  std::map<int, int> shape_index;
  std::map<int, Poly> scaled;
  for (int i : keep) {
    const int s = p.particles()[std::size_t(i)].shape;
    auto cached = scaled.find(s);  // one scaled copy per shape, not per particle
    if (cached == scaled.end()) cached = scaled.emplace(s, p.shape_in_container_units(s)).first;
    const Poly& shape = cached->second;
    const auto pose = p.pose_in_container_units(i);
    const auto at = phipack::to_placement(pose);
    max_violation = std::max(max_violation, -phipack::containment_phi(shape, at, box));
    auto [it, fresh] = shape_index.try_emplace(s, int(shapes.size()));
    if (fresh) shapes.push_back(phipack_examples::shape_json(shape));
    objects.push_back({{"shape", it->second},
                       {"position", to_json(at.translation)},
                       {"rotation", to_json(at.rotation)},
                       {"size_class", p.shape_class(s)}});
    meshes.push_back(phipack_examples::world_mesh(shape, at));
    colours.push_back(phipack_examples::palette(std::size_t(p.shape_class(s))));
  }
  // The interior: the box one largest particle diameter away from every wall and the lid.
  std::vector<phipack_examples::PlacedPolyhedron> placed;
  placed.reserve(keep.size());
  for (int i : keep)
    placed.push_back(
        {&scaled.at(p.particles()[std::size_t(i)].shape), phipack::to_placement(p.pose_in_container_units(i))});
  double largest = 0;
  for (const auto& [k, shape] : scaled) largest = std::max(largest, shape.bounding_radius());
  const double margin = 2 * largest;
  nlohmann::json interior = nullptr;
  if ((box.array() > 2 * margin).all()) {
    constexpr int lattice = 100;
    const Vec3<double> lo = Vec3<double>::Constant(margin), hi = box - Vec3<double>::Constant(margin);
    interior = {{"filling_factor", phipack_examples::covered_fraction(placed, lo, hi, lattice)},
                {"margin", margin},
                {"lattice", lattice}};
  }
  nlohmann::json packing{{"format", "phipack-packing"},
                         {"version", 1},
                         {"units", "um"},
                         {"container", {{"type", "cuboid"}, {"size", to_json(box)}}},
                         {"shapes", shapes},
                         {"objects", objects}};
  phipack_examples::write_atomically((run.dir / "packing.json").string(), packing.dump());
  phipack_examples::write_ply((run.dir / "packing.ply").string(), meshes, colours);
  const std::string caption =
      fmt::format("{}: {} particles, filling factor {:.2f} %", run.name, keep.size(), 100 * volume / box.prod());
  phipack_examples::write_svg((run.dir / "front.svg").string(), meshes, colours, box,
                              {0, 2, 1, false, caption + " (front view, x right, z up)"});
  phipack_examples::write_svg((run.dir / "top.svg").string(), meshes, colours, box,
                              {0, 1, 2, true, caption + " (top view, x right, y up)"});

  nlohmann::json classes = nlohmann::json::array();
  for (std::size_t m = 0; m < o.classes.size(); ++m)
    classes.push_back({{"feret", o.classes[m].feret}, {"share", o.classes[m].share}, {"count", per_class[m]}});
  const auto& st = p.stats();
  nlohmann::json summary{
      {"run", run.name},
      {"filling_factor", volume / box.prod()},
      {"interior", interior},
      {"particles", keep.size()},
      {"poured", p.particles().size()},
      {"deleted_outside", long(p.particles().size()) - long(keep.size())},
      {"seconds", seconds},
      {"size_classes", classes},
      {"max_overlap", max_overlap},
      {"max_containment_violation", max_violation},
      {"certified_pairs", pairs},
      {"mean_contacts_per_particle", double(contacts) / double(std::max<std::size_t>(1, keep.size()))},
      {"certified", max_overlap <= size_tol && max_violation <= size_tol},
      {"tolerance_used_for_certificate", size_tol},
      {"mean_feret", p.unit()},
      {"container", to_json(box)},
      {"algorithm",
       {{"seed", o.seed},
        {"trials_g", o.trials},
        {"solver", o.solver},
        {"tolerance", o.tolerance},
        {"rounds", o.rounds},
        {"layer", o.layer},
        {"step", o.step},
        {"turn", o.turn},
        {"model", o.model},
        {"drop", o.drop},
        {"finish", o.finish},
        {"lid_misses", o.lid_misses},
        {"screen", o.screen},
        {"wall_pull", o.wall_pull},
        {"starts", o.starts},
        {"far_gap", o.far_gap},
        {"shakes", o.shakes},
        {"evaluations", o.evaluations},
        {"turn_trials", o.turn_trials},
        {"shape_types", o.types.size()},
        {"vertices_per_type", o.types.front().prototype.vertices().size()},
        {"shape_names", shape_names(o)}}},
      {"stats",
       {{"attempts", st.attempts},
        {"misses", st.misses_total},
        {"cut_before_levelling", st.cut},
        {"levelled", st.levelled},
        {"d_solves", st.d_solves},
        {"d_improved", st.d_improved},
        {"d_pairs_per_solve", double(st.used_pairs) / double(std::max(1L, st.d_solves))},
        {"d_evaluations_per_solve", double(st.evaluations) / double(std::max(1L, st.d_solves))},
        {"d_rejected_by_certificate", st.d_rejected},
        {"d_rounds_regenerated", st.d_regenerated},
        {"seconds_s", st.s_seconds},
        {"seconds_d", st.d_seconds}}}};
  if (run.fraction != 0) {
    summary["paper"] = {{"experimental_filling_factor", table2.at(run.fraction).first / 100},
                        {"computed_filling_factor", table2.at(run.fraction).second / 100}};
  }
  phipack_examples::write_atomically((run.dir / "summary.json").string(), summary.dump(2) + "\n");
  return summary;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Pour polyhedral powder into a cuboid and measure its filling factor (seed 000)");
  std::vector<int> fractions;
  std::string classes_text, shapes_text = "irregular:1";
  std::vector<double> container{2000, 2000, 2000};
  Options base;
  int variants = 12, points = 16, threads = 1;
  double aspect = 0.7;
  double checkpoint_seconds = 20;
  long kill_after = 0;
  bool fresh = false, quiet = false, thorough = false;
  std::string out = "pour-out";
  app.add_option("--fraction", fractions, "Table 1 fractions to pour (1, 2, 3); default 1")->check(CLI::Range(1, 3));
  app.add_option("--classes", classes_text, "own size classes instead: feret:share,... (shares sum to 1)");
  app.add_option("--container", container, "container l w h (one value: a cube)")->expected(1, 3);
  app.add_option("--shapes", shapes_text,
                 "shape types name:share,... with names irregular, tetrahedron, cube, octahedron, dodecahedron, "
                 "icosahedron, hull=FILE (x y z per line)");
  app.add_option("--irregular-types", variants, "irregular prototypes")->check(CLI::Range(1, 1000));
  app.add_option("--irregular-aspect", aspect, "irregular hulls: the two shorter semi-axes are drawn in [this, 1]")
      ->check(CLI::Range(0.05, 1.0));
  app.add_option("--irregular-points", points, "random points per irregular hull")->check(CLI::Range(4, 1000));
  app.add_option("--seed", base.seed, "random seed");
  app.add_option("--trials", base.trials, "g: random drops per particle (algorithm S)")->check(CLI::Range(1, 100));
  app.add_option("--solver", base.solver, "algorithm D's backend: slsqp, ipopt or none");
  app.add_option("--tolerance", base.tolerance, "algorithm D's relative tolerance")->check(CLI::PositiveNumber);
  app.add_option("--rounds", base.rounds, "at most this many D rounds per particle")->check(CLI::Range(0, 100));
  app.add_option("--layer", base.layer, "active layer thickness in largest bounding radii (seed 000: 4)")
      ->check(CLI::PositiveNumber);
  app.add_option("--step", base.step, "D's move per round per coordinate, in mean sizes")->check(CLI::PositiveNumber);
  app.add_option("--drop", base.drop,
                 "S: lowest (seed 000: lowest feasible z, cavities too) or fall (first contact from above)");
  app.add_flag("--turn-trials", base.turn_trials,
               "S: a new random orientation for every trial (seed 000: one per particle)");
  app.add_option("--evaluations", base.evaluations, "D: most evaluations per NLP")->check(CLI::Range(1, 100000));
  app.add_option("--shake-threads", base.shake_threads, "threads for the shakes (same result for any number)")
      ->check(CLI::Range(1, 64));
  app.add_option("--shakes", base.shakes, "D: random turns of a settled particle, kept if it settles lower")
      ->check(CLI::Range(0, 100));
  app.add_option("--turn", base.turn, "D's change per round of each Euler angle, radians")->check(CLI::PositiveNumber);
  app.add_option("--starts", base.starts,
                 "D: settle from this many of S's lowest landings, side by side; the lowest result wins (1: seed 000)")
      ->check(CLI::Range(1, 100));
  app.add_option("--wall-pull", base.wall_pull,
                 "D lowers z - pull x (2R - distance) to each side wall within 2R: particles there lean into the wall "
                 "(0: seed 000's z alone)");
  app.add_option("--far-gap", base.far_gap,
                 "D: a neighbour this far (units of the mean Feret diameter) along its last normal enters the NLP by "
                 "that gap, without GJK (inf: GJK always)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            double v = 0;
            return CLI::detail::lexical_cast(text, v) && v > 0 ? std::string() : "must be positive (inf: GJK always)";
          },
          "POSITIVE"));
  app.add_option("--screen", base.screen,
                 "D: share of the turning reach screened into the NLP at once (1: all; the rest join on contact)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--model", base.model,
                 "D's phi-functions: distance (signed distance) or planes (seed 000's quasi-phi)");
  app.add_option("--misses", base.misses, "stop after this many particles in a row find no room")
      ->check(CLI::Range(1, 100000));
  app.add_option("--finish", base.finish,
                 "level (step 10, then refill the top under a flat lid at h) or cut (step 10 only: seed 000)");
  app.add_option("--lid-misses", base.lid_misses, "levelling stops after this many particles in a row find no room")
      ->check(CLI::Range(1, 100000));
  app.add_flag(
      "--thorough", thorough,
      "search harder, at about 2.5x the time: --trials 100 --starts 4 --shakes 4 --turn 1 --rounds 8 (each unless "
      "given)");
  app.add_option("--max-particles", base.max_particles, "stop after this many particles (0: until full)");
  app.add_option("--threads", threads, "independent runs at a time")->check(CLI::Range(1, 64));
  app.add_option("--checkpoint-seconds", checkpoint_seconds, "seconds between checkpoints")->check(CLI::PositiveNumber);
  app.add_option("--out", out, "output directory");
  app.add_flag("--fresh", fresh, "ignore an existing checkpoint and start again");
  app.add_flag("--quiet", quiet, "no progress bar");
  app.add_option("--kill-after", kill_after, "testing: exit (code 3) after this many particles, as if killed")
      ->group("");
  CLI11_PARSE(app, argc, argv);

  if (thorough) {  // the preset fills in what the command line leaves open
    Options t = base;
    pour::thorough_search(t);
    if (app.count("--trials") == 0) base.trials = t.trials;
    if (app.count("--starts") == 0) base.starts = t.starts;
    if (app.count("--shakes") == 0) base.shakes = t.shakes;
    if (app.count("--turn") == 0) base.turn = t.turn;
    if (app.count("--rounds") == 0) base.rounds = t.rounds;
  }

  std::vector<Run> runs;
  try {
    if (container.size() == 1) container = {container[0], container[0], container[0]};
    if (container.size() != 3) throw std::invalid_argument("--container takes one or three values");
    base.container = {container[0], container[1], container[2]};
    base.types = parse_shapes(shapes_text, base.seed, variants, points, aspect);
    if (!classes_text.empty()) {
      if (!fractions.empty()) throw std::invalid_argument("give either --fraction or --classes");
      base.classes.clear();
      for (const auto& [d, share] : parse_list(classes_text, "--classes"))
        base.classes.push_back({std::stod(d), share});
      runs.push_back({"own classes", base, out, 0});
    } else {
      if (fractions.empty()) fractions = {1};
      for (int f : fractions) {
        Options o = base;
        o.classes = pour::table1_fraction(f);
        const std::filesystem::path dir = fractions.size() == 1
                                              ? std::filesystem::path(out)
                                              : std::filesystem::path(out) / fmt::format("fraction-{}", f);
        runs.push_back({fmt::format("fraction {}", f), o, dir, f});
      }
    }
    for (const auto& r : runs) Pouring check(r.options);  // every error before any work
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-pour: {}\n", e.what());
    return 2;
  }

  ProgressBoard board;
  board.lines.resize(runs.size(), "waiting");
  std::vector<nlohmann::json> summaries(runs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> failures{0}, killed{0};
  const auto worker = [&] {
    for (std::size_t k; (k = next++) < runs.size();) {
      const Run& run = runs[k];
      try {
        std::filesystem::create_directories(run.dir);
        Pouring p(run.options);
        const auto state = run.dir / "checkpoint.state";
        const std::string print = fingerprint(run.options);
        double before = 0;  // seconds spent by earlier, interrupted runs
        if (!fresh && std::filesystem::exists(state)) {
          std::ifstream in(state);
          std::string saved_print, seconds_line;
          std::getline(in, saved_print);
          std::getline(in, seconds_line);
          if (saved_print != print) throw std::runtime_error(state.string() + " belongs to other options; use --fresh");
          before = std::stod(seconds_line);
          std::stringstream rest;
          rest << in.rdbuf();
          p.load(rest.str());
          if (!quiet) board.update(k, fmt::format("{}: resumed at {} particles", run.name, p.particles().size()), true);
        }
        const auto start = std::chrono::steady_clock::now();
        auto last_save = start;
        const auto elapsed = [&] {
          return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        };
        const auto save = [&] {
          phipack_examples::write_atomically(state.string(),
                                             print + "\n" + fmt::format("{:.17g}", elapsed()) + "\n" + p.save());
        };
        while (!p.done()) {
          p.step();
          if (!quiet) {
            board.update(k, fmt::format("{} {} {:>6} particles, height {:.0f}/{:.0f}{}, {:.0f} s", run.name,
                                        bar(p.height_reached() / run.options.container[2]), p.particles().size(),
                                        p.height_reached(), run.options.container[2],
                                        p.levelling() ? ", levelling" : "", elapsed()));
          }
          const auto now = std::chrono::steady_clock::now();
          if (now - last_save > std::chrono::duration<double>(checkpoint_seconds)) {
            save();
            last_save = now;
          }
          if (kill_after > 0 && long(p.particles().size()) >= kill_after) {
            save();
            killed = 1;
            return;
          }
        }
        save();
        summaries[k] = finish(run, p, elapsed());
        if (!quiet) board.update(k, fmt::format("{}: done", run.name), true);
      } catch (const std::exception& e) {
        fmt::print(stderr, "\nphipack-pour: {}: {}\n", run.name, e.what());
        ++failures;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(threads, int(runs.size())); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (!quiet) fmt::print(stderr, "\n");
  if (killed) return 3;

  fmt::print(
      "| run | particles | filling factor | interior | paper experimental | paper computed | time | max overlap | "
      "certified |\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  bool all_certified = failures == 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& s = summaries[k];
    if (s.is_null()) continue;
    const bool ok = s["certified"].get<bool>();
    all_certified = all_certified && ok;
    const std::string exp = s.contains("paper")
                                ? fmt::format("{:.2f} %", 100 * s["paper"]["experimental_filling_factor"].get<double>())
                                : "-";
    const std::string cmp =
        s.contains("paper") ? fmt::format("{:.2f} %", 100 * s["paper"]["computed_filling_factor"].get<double>()) : "-";
    const std::string interior =
        s["interior"].is_null() ? "-" : fmt::format("{:.2f} %", 100 * s["interior"]["filling_factor"].get<double>());
    fmt::print("| {} | {} | {:.2f} % | {} | {} | {} | {:.1f} s | {:.2e} | {} |\n", runs[k].name,
               s["particles"].get<long>(), 100 * s["filling_factor"].get<double>(), interior, exp, cmp,
               s["seconds"].get<double>(), s["max_overlap"].get<double>(), ok ? "yes" : "NO");
  }
  return all_certified ? 0 : 1;
}
