// phipack-pour: the pouring of polyhedral powder into a cuboid of Duriagina et al., "Optimized
// Packing Titanium Alloy Powder Particles", Computation 11(2):22, 2023, predicting the filling
// factor. The algorithm is phipack::pour::Pouring (the phipack::pour target); this program reads the command
// line, runs pours side by side with progress and checkpoints (pour_run.hpp), and writes the outputs
// (pour_output.hpp).
//
//   phipack-pour --fraction 1 --out out/pour            # Table 1's fraction 1 in 2000³ µm
//   phipack-pour --fraction 1 2 3 --threads 2 --out out  # three runs, two at a time
//
// Every run writes DIR/summary.json, DIR/packing.json (the format of examples/common/packing_io.hpp),
// DIR/packing.ply (ParaView, MeshLab), DIR/front.svg and DIR/top.svg, and checkpoints its state to
// DIR/checkpoint.state: the same command after a kill continues where it stopped.
#include "pour_cli.hpp"
#include "pour_run.hpp"

#include <phipack/core/thread_crew.hpp>

#include <atomic>

namespace pour = phipack::pour;

int main(int argc, char** argv) {
  CLI::App app(
      "Pour polyhedral powder into a cuboid and measure its filling factor (Duriagina et al., Computation 11(2):22, "
      "2023)");
  std::vector<int> fractions;
  std::string classes_text, shapes_text = "irregular:1", out = "pour-out";
  std::vector<double> container{2000, 2000, 2000};
  pour::Options base;
  pour::IrregularOptions irregular;
  phipack_pour::RunSettings settings;
  phipack_pour::ProgressBoard board;
  int threads = 1;
  bool thorough = false;
  app.add_option("--fraction", fractions, "Table 1 fractions to pour (1, 2, 3); default 1")->check(CLI::Range(1, 3));
  app.add_option("--classes", classes_text, "own size classes instead: feret:share,... (shares sum to 1)");
  app.add_option("--container", container, "container l w h (one value: a cube)")->expected(1, 3);
  app.add_option("--shapes", shapes_text,
                 "shape types name:share,... with names irregular, tetrahedron, cube, octahedron, dodecahedron, "
                 "icosahedron, hull=FILE (x y z per line)");
  app.add_option("--irregular-types", irregular.types, "irregular prototypes")->check(CLI::Range(1, 1000));
  app.add_option("--irregular-aspect", irregular.aspect,
                 "irregular hulls: the two shorter semi-axes are drawn in [this, 1]")
      ->check(CLI::Range(0.05, 1.0));
  app.add_option("--irregular-points", irregular.points, "random points per irregular hull")
      ->check(CLI::Range(4, 1000));
  phipack_pour::add_options(app, base);
  app.add_flag(
      "--thorough", thorough,
      "search harder, at about 2.5x the time: --trials 100 --starts 4 --shakes 4 --turn 1 --rounds 8 (each unless "
      "given)");
  app.add_option("--threads", threads, "independent runs at a time")->check(CLI::Range(1, 64));
  app.add_option("--checkpoint-seconds", settings.checkpoint_seconds, "seconds between checkpoints")
      ->check(CLI::PositiveNumber);
  app.add_option("--out", out, "output directory");
  app.add_flag("--fresh", settings.fresh, "ignore an existing checkpoint and start again");
  app.add_flag("--quiet", board.quiet, "no progress bar");
  app.add_option("--kill-after", settings.kill_after, "testing: exit (code 3) after this many particles, as if killed")
      ->group("");
  CLI11_PARSE(app, argc, argv);

  if (thorough) phipack_pour::apply_thorough(app, base);
  std::vector<phipack_pour::Run> runs;
  try {
    if (container.size() == 1) container = {container[0], container[0], container[0]};
    if (container.size() != 3) throw std::invalid_argument("--container takes one or three values");
    base.container = {container[0], container[1], container[2]};
    base.types = pour::shape_types_from_list(shapes_text, base.seed, irregular);
    if (!classes_text.empty()) {
      if (!fractions.empty()) throw std::invalid_argument("give either --fraction or --classes");
      base.classes = pour::size_classes_from_list(classes_text);
      runs.push_back({"own classes", base, out, 0});
    }
    if (classes_text.empty() && fractions.empty()) fractions = {1};
    for (int f : fractions) {
      pour::Options o = base;
      o.classes = pour::duriagina2023_fraction(f);
      const std::filesystem::path dir = fractions.size() == 1
                                            ? std::filesystem::path(out)
                                            : std::filesystem::path(out) / fmt::format("fraction-{}", f);
      runs.push_back({fmt::format("fraction {}", f), o, dir, f});
    }
    for (const auto& r : runs) pour::Pouring check(r.options);  // every error before any work
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-pour: {}\n", e.what());
    return 2;
  }

  board.lines.resize(runs.size(), "waiting");
  std::vector<nlohmann::json> summaries(runs.size());
  std::atomic<int> failures{0}, killed{0};
  phipack::ThreadCrew crew(std::min<int>(threads, int(runs.size())));
  crew.for_each(runs.size(), [&](std::size_t k, int) {
    try {
      auto summary = phipack_pour::pour_with_checkpoints(runs[k], k, settings, board);
      if (summary)
        summaries[k] = std::move(*summary);
      else
        killed = 1;
    } catch (const std::exception& e) {
      fmt::print(stderr, "\nphipack-pour: {}: {}\n", runs[k].name, e.what());
      ++failures;
    }
  });
  if (!board.quiet) fmt::print(stderr, "\n");
  if (killed) return 3;
  return phipack_pour::print_table(runs, summaries) && failures == 0 ? 0 : 1;
}
