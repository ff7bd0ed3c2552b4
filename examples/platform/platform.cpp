// phipack-platform: the regular-sectional arrangement of cylinders on a build platform of
// Scheithauer et al., "Potentials of Numerical Methods for Increasing the Productivity of Additive
// Manufacturing Processes", Ceramics 6:630–650, 2023, against the bounding-box arrangement of
// today's tools. The method is phipack::platform::plan (phipack/platform/planner.hpp); this
// program reads the scene, calls it, prints the figures and writes the outputs.
//
//   phipack-platform --out out/platform                 # the paper's scene: 102 × 64 mm, ρ = 1 mm
//   phipack-platform --scene my_scene.json --out DIR     # a scene file (phipack/platform/scene_file.hpp)
//
// Writes DIR/summary.json, DIR/plan.md (the plan as a table like the paper's Tables 3–5), and per
// distinct platform DIR/platform-K.json (the packing format of examples/common/packing_io.hpp),
// DIR/platform-K.3mf (a build plate for slicers), DIR/platform-K.stl, DIR/platform-K-top.svg and
// DIR/platform-K-side.svg.
#include "platform_output.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>

namespace platform = phipack::platform;

int main(int argc, char** argv) {
  CLI::App app("Arrange cylinders on a build platform by lattice sections (Scheithauer et al., Ceramics 6, 2023)");
  std::string scene_file, out = "platform-out", model;
  double step = 0;
  platform::PlanOptions options;
  bool stl = false;
  app.add_option("--scene", scene_file, "scene file (JSON); default: the paper's scene");
  app.add_option("--model", model,
                 "inclined cylinders as 'oblique' (bases parallel to the platform, default) or 'tilted'");
  app.add_option("--shift-step", step, "lattice parameter step in mm (default 0.05)")->check(CLI::PositiveNumber);
  app.add_option("--sections", options.max_sections, "most sections on a mixed platform")->check(CLI::Range(1, 6));
  app.add_option("--out", out, "output directory");
  app.add_flag("--two-level", options.two_level,
               "also price two-level layouts (strips across the rows, each a stack of sections); slower");
  app.add_option("--ip-nodes", options.ip_nodes,
                 "branch-and-bound nodes for the integer program of the plan (Cbc; a node limit gives the same plan on "
                 "every machine, and there is a 120 s limit as well)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--stl", stl, "also write every platform as binary STL (a few MB each)");
  CLI11_PARSE(app, argc, argv);

  const auto start = std::chrono::steady_clock::now();
  const auto since = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  platform::Scene scene;
  try {
    scene = scene_file.empty() ? platform::scheithauer2023_scene() : platform::read_scene(scene_file);
    if (!model.empty())
      for (auto& g : scene.geometries) g.model = platform::cylinder_model(model);
    if (step > 0) scene.shift_step = step;
    platform::require_fits(scene);
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-platform: {}\n", e.what());
    return 2;
  }
  const auto progress = [&](platform::PlanStage stage, const platform::PlanResult& r) {
    if (stage == platform::PlanStage::lattices)
      fmt::print(stderr, "phipack-platform: {} geometries, lattices in {:.2f} s\n", scene.geometries.size(), since());
    if (stage == platform::PlanStage::plans)
      fmt::print(stderr, "phipack-platform: single types{} and the {} plan ({} platforms) in {:.2f} s\n",
                 r.exhaustive ? ", the mix" : "", r.exhaustive ? "greedy" : "one-type", r.greedy.platforms, since());
    if (stage == platform::PlanStage::cutting_stock)
      fmt::print(stderr, "phipack-platform: cutting stock ({} columns, {} LP solves) in {:.2f} s\n",
                 r.cutting_stock->columns.size(), r.cutting_stock->iterations, since());
  };
  const platform::PlanResult r = platform::plan(scene, options, progress);

  std::filesystem::create_directories(out);
  nlohmann::json boards = nlohmann::json::array();
  for (std::size_t b = 0; b < r.boards.size(); ++b)
    boards.push_back(phipack_platform::write_board(scene, r.boards[b], b, out, stl));
  const double seconds = since();
  nlohmann::json summary;
  summary["seconds"] = seconds;
  summary["min_distance"] = r.min_distance;
  summary["rho"] = scene.rho;
  summary["certified"] = r.certified(scene.rho);
  summary["worst_outside"] = r.worst_outside;
  summary["platform"] = {scene.x, scene.y, scene.height};
  summary["shift_step"] = scene.shift_step;
  summary["geometries"] = phipack_platform::print_geometries(scene, r);
  const auto [table, jobs] = phipack_platform::plan_table(scene, r);
  summary["plan"] = jobs;
  summary["platforms"] = r.plan.platforms;
  summary["greedy_platforms"] = r.greedy.platforms;
  summary["greedy_kind"] = r.exhaustive ? "stage 3 (Scheithauer 2023)" : "one type per platform";
  summary["one_type_platforms"] = r.one_type.platforms;
  summary["cutting_stock"] = phipack_platform::cutting_stock_json(r);
  summary["baseline"] = {{"platforms_single_type", r.baseline.platforms}, {"mix_per_type", r.baseline.mix}};
  summary["boards"] = boards;
  phipack_examples::write_atomically(out + "/plan.md", table);
  phipack_examples::write_atomically(out + "/summary.json", summary.dump(2) + "\n");
  fmt::print("\nplan ({} platforms; bounding-box tool, one type per platform: {}):\n{}", r.plan.platforms,
             r.baseline.platforms, table);
  phipack_platform::print_cutting_stock(r);
  fmt::print("\nsmallest certified 3D distance {:.9f} mm (rho {}), worst containment violation {:.2e} mm, {:.2f} s\n",
             r.min_distance, scene.rho, r.worst_outside, seconds);
  return r.certified(scene.rho) ? 0 : 1;
}
