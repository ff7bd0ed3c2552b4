// phipack-pour: the pouring of polyhedral powder into a cuboid of Duriagina et al., "Optimized
// Packing Titanium Alloy Powder Particles", Computation 11(2):22, 2023, predicting the filling
// factor. The algorithm is the phipack::pour target; this program reads the command line, runs
// pours side by side with progress and checkpoints, and writes the outputs.
//
//   phipack-pour --fraction 1 --out out/pour            # Table 1's fraction 1 in 2000³ µm
//   phipack-pour --fraction 1 2 3 --threads 2 --out out  # three runs, two at a time
//
// Every run writes DIR/summary.json, DIR/packing.json (the format of examples/common/packing_io.hpp),
// DIR/packing.ply (ParaView, MeshLab), DIR/front.svg and DIR/top.svg, and checkpoints its state to
// DIR/checkpoint.state: the same command after a kill continues where it stopped.
#include "../common/packing_io.hpp"

#include <phipack/pour.hpp>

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
namespace pour = phipack::pour;

struct Run {
  std::string name;
  pour::Options options;
  std::filesystem::path dir;
  int fraction = 0;  ///< Table 1's fraction, or 0 for user classes
};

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
      out.push_back(pour::platonic_type(platonic.at(name), name, share));
    } else if (name.rfind("hull=", 0) == 0) {  // a user's convex hull: a text file of x y z lines
      out.push_back(pour::hull_type(name.substr(5), share));
    } else {
      throw std::invalid_argument("unknown shape '" + name +
                                  "' (irregular, tetrahedron, cube, octahedron, dodecahedron, icosahedron, hull=FILE)");
    }
  }
  return out;
}

/// The command line's flag of an option: its name with '-' for '_'.
std::string flag(std::string_view name) {
  std::string f = "--" + std::string(name);
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

/// One command-line option per field of pour::describe, with its help and range.
void add_options(CLI::App& app, pour::Options& o) {
  pour::describe(o, [&](const pour::Field& f, auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    const std::string help(f.help);
    if constexpr (std::is_same_v<T, bool>) {
      app.add_flag(flag(f.name), value, help);
    } else if constexpr (pour::NamedEnum<T>) {
      std::map<std::string, T> names;
      for (const auto& [v, name] : pour::EnumNames<T>::values) names.emplace(std::string(name), v);
      app.add_option(flag(f.name), value, help)->transform(CLI::CheckedTransformer(names));
    } else {
      const pour::Range range = f.range;
      app.add_option(flag(f.name), value, help + " " + range.text())
          ->check(CLI::Validator(
              [range](const std::string& text) {
                double v = 0;
                return CLI::detail::lexical_cast(text, v) && range.contains(v) ? std::string()
                                                                               : "must be in " + range.text();
              },
              range.text()));
    }
  });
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

/// Writes every output of a finished run and returns its summary.
nlohmann::json finish(const Run& run, const pour::Pouring& p, double seconds) {
  using phipack_examples::to_json;
  const auto& o = p.options();
  const pour::PourResult r = pour::summarise(p);
  const Vec3<double> box = o.container;
  std::vector<phipack_examples::Mesh> meshes;
  std::vector<std::array<int, 3>> colours;
  nlohmann::json shapes = nlohmann::json::array(), objects = nlohmann::json::array();
  std::map<int, int> shape_index;
  for (std::size_t k = 0; k < r.kept.size(); ++k) {
    const int s = r.shape_of[k];
    const auto& at = r.placements[k];
    auto [it, fresh] = shape_index.try_emplace(s, int(shapes.size()));
    if (fresh) shapes.push_back(phipack_examples::shape_json(r.shapes[std::size_t(s)]));
    objects.push_back({{"shape", it->second},
                       {"position", to_json(at.translation)},
                       {"rotation", to_json(at.rotation)},
                       {"size_class", p.shape_class(s)}});
    meshes.push_back(phipack_examples::world_mesh(r.shapes[std::size_t(s)], at));
    colours.push_back(phipack_examples::palette(std::size_t(p.shape_class(s))));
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
      fmt::format("{}: {} particles, filling factor {:.2f} %", run.name, r.kept.size(), 100 * r.filling_factor);
  phipack_examples::write_svg((run.dir / "front.svg").string(), meshes, colours, box,
                              {0, 2, 1, false, caption + " (front view, x right, z up)"});
  phipack_examples::write_svg((run.dir / "top.svg").string(), meshes, colours, box,
                              {0, 1, 2, true, caption + " (top view, x right, y up)"});

  nlohmann::json classes = nlohmann::json::array();
  for (std::size_t m = 0; m < o.classes.size(); ++m)
    classes.push_back({{"feret", o.classes[m].feret}, {"share", o.classes[m].share}, {"count", r.per_class[m]}});
  nlohmann::json types = nlohmann::json::array();
  for (std::size_t t = 0; t < o.types.size(); ++t)
    types.push_back({{"name", o.types[t].name},
                     {"share", o.types[t].share},
                     {"count", r.per_type[t]},
                     {"vertices", o.types[t].prototype.vertices().size()},
                     {"volume_at_unit_mean_width", o.types[t].prototype.volume()}});
  const auto& st = p.stats();
  nlohmann::json interior = nullptr;
  if (r.interior)
    interior = {{"filling_factor", *r.interior}, {"margin", r.interior_margin}, {"lattice", r.interior_lattice}};
  nlohmann::json summary{{"run", run.name},
                         {"filling_factor", r.filling_factor},
                         {"interior", interior},
                         {"particles", r.kept.size()},
                         {"poured", p.particles().size()},
                         {"deleted_outside", long(p.particles().size()) - long(r.kept.size())},
                         {"seconds", seconds},
                         {"size_classes", classes},
                         {"shape_types", types},
                         {"max_overlap", std::max(0.0, -r.certificate.min_distance)},
                         {"max_containment_violation", r.certificate.worst_outside},
                         {"certified_pairs", r.certificate.pairs},
                         {"mean_contacts_per_particle", r.mean_contacts()},
                         {"near_contacts_per_particle", r.mean_near_contacts()},
                         {"certified", r.certified()},
                         {"tolerance_used_for_certificate", r.tolerance},
                         {"mean_feret", p.unit()},
                         {"container", to_json(box)},
                         {"options", pour::options_json(o)},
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
                           {"seconds_d", st.d_seconds},
                           {"compaction_rounds", st.compact_rounds},
                           {"compaction_steps", st.compact_steps},
                           {"compaction_sweeps", st.compact_sweeps},
                           {"compaction_drop", st.compact_drop * p.unit()},
                           {"seconds_compaction", st.compact_seconds}}}};
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& g : p.stages())
    stages.push_back(
        {{"stage", g.what}, {"particles", g.particles}, {"filling_factor", g.filling_factor}, {"seconds", g.seconds}});
  summary["stages"] = stages;
  if (run.fraction != 0) {
    const auto paper = pour::duriagina2023_filling_factor(run.fraction);
    summary["paper"] = {{"experimental_filling_factor", paper.experimental},
                        {"computed_filling_factor", paper.computed}};
  }
  phipack_examples::write_atomically((run.dir / "summary.json").string(), summary.dump(2) + "\n");
  return summary;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "Pour polyhedral powder into a cuboid and measure its filling factor (Duriagina et al., Computation 11(2):22, "
      "2023)");
  std::vector<int> fractions;
  std::string classes_text, shapes_text = "irregular:1";
  std::vector<double> container{2000, 2000, 2000};
  pour::Options base;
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
  add_options(app, base);
  app.add_flag(
      "--thorough", thorough,
      "search harder, at about 2.5x the time: --trials 100 --starts 4 --shakes 4 --turn 1 --rounds 8 (each unless "
      "given)");
  app.add_option("--threads", threads, "independent runs at a time")->check(CLI::Range(1, 64));
  app.add_option("--checkpoint-seconds", checkpoint_seconds, "seconds between checkpoints")->check(CLI::PositiveNumber);
  app.add_option("--out", out, "output directory");
  app.add_flag("--fresh", fresh, "ignore an existing checkpoint and start again");
  app.add_flag("--quiet", quiet, "no progress bar");
  app.add_option("--kill-after", kill_after, "testing: exit (code 3) after this many particles, as if killed")
      ->group("");
  CLI11_PARSE(app, argc, argv);

  if (thorough) {  // the preset fills in what the command line leaves open
    pour::Options t = base;
    pour::thorough_search(t);
    nlohmann::json preset = pour::options_json(t), given = pour::options_json(base);
    for (auto& [key, value] : preset.items())
      if (app.count(flag(key)) == 0) given[key] = value;
    pour::read_options(given, base);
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
        pour::Options o = base;
        o.classes = pour::duriagina2023_fraction(f);
        const std::filesystem::path dir = fractions.size() == 1
                                              ? std::filesystem::path(out)
                                              : std::filesystem::path(out) / fmt::format("fraction-{}", f);
        runs.push_back({fmt::format("fraction {}", f), o, dir, f});
      }
    }
    for (const auto& r : runs) pour::Pouring check(r.options);  // every error before any work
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
        pour::Pouring p(run.options);
        const auto state = run.dir / "checkpoint.state";
        const std::string print = pour::fingerprint(run.options);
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
          pour::load_checkpoint(p, rest.str());
          if (!quiet) board.update(k, fmt::format("{}: resumed at {} particles", run.name, p.particles().size()), true);
        }
        const auto start = std::chrono::steady_clock::now();
        auto last_save = start;
        const auto elapsed = [&] {
          return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        };
        const auto save = [&] {
          phipack_examples::write_atomically(
              state.string(), print + "\n" + fmt::format("{:.17g}", elapsed()) + "\n" + pour::save_checkpoint(p));
        };
        p.on_compaction_step = [&](const pour::CompactionStepInfo& c) {
          if (!quiet)
            board.update(k, fmt::format("{} compaction round {}, {} {} {}: mean centre height {:.2f}, {:.0f} s",
                                        run.name, c.round, c.method, c.method[0] == 'l' ? "step" : "sweep", c.step,
                                        c.potential * p.unit(), elapsed()));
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
