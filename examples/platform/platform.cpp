// phipack-platform: the regular-sectional arrangement of cylinders on a build platform of
// Scheithauer et al., "Potentials of Numerical Methods for Increasing the Productivity of Additive
// Manufacturing Processes", Ceramics 6:630–650, 2023, against the bounding-box arrangement of
// today's tools. The method is the phipack::platform target; this program reads the scene, runs
// its three stages, certifies every platform and writes the outputs.
//
//   phipack-platform --out out/platform                 # the paper's scene: 102 × 64 mm, ρ = 1 mm
//   phipack-platform --scene my_scene.json --out DIR     # a scene file (phipack/platform/scene_file.hpp)
//
// Writes DIR/summary.json, DIR/plan.md (the plan as a table like the paper's Tables 3–5), and per
// distinct platform DIR/platform-K.json (the packing format of examples/common/packing_io.hpp),
// DIR/platform-K.3mf (a build plate for slicers), DIR/platform-K.stl, DIR/platform-K-top.svg and
// DIR/platform-K-side.svg.
#include "../common/packing_io.hpp"

#include <phipack/platform.hpp>
#if PHIPACK_WITH_CLP
#include <phipack/lp/clp_backend.hpp>
#endif
#if PHIPACK_WITH_CBC
#include <phipack/lp/cbc_backend.hpp>
#endif

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>

namespace {

using phipack::Vec3;
namespace platform = phipack::platform;

std::string counts_text(const std::vector<int>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) s += (i ? " / " : "") + std::to_string(c[i]);
  return s;
}

/// A part in the packing file: its shape, or for a union {"type": "union", "members": [{"shape",
/// "position", "rotation"}, …]} in the part's frame.
nlohmann::json part_json(const platform::Oriented& o) {
  const auto convex = [](const platform::Piece& p) {
    return std::visit([](const auto& s) { return phipack_examples::shape_json(s); }, p.shape);
  };
  if (o.pieces.size() == 1) return convex(o.pieces.front());
  nlohmann::json members = nlohmann::json::array();
  for (const auto& p : o.pieces)
    members.push_back({{"shape", convex(p)},
                       {"position", phipack_examples::to_json(p.local.translation)},
                       {"rotation", phipack_examples::to_json(p.local.rotation)}});
  return {{"type", "union"}, {"members", members}};
}

/// The mesh of a part placed at `at` (the identity: in its own frame), its pieces' meshes together.
phipack_examples::Mesh part_mesh(const platform::Oriented& o, const phipack::Placement<double>& at, int segments) {
  phipack_examples::Mesh m;
  for (const auto& p : o.pieces)
    phipack_examples::append(
        m, std::visit([&](const auto& s) { return phipack_examples::world_mesh(s, at.compose(p.local), segments); },
                      p.shape));
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Arrange cylinders on a build platform by lattice sections (Scheithauer et al., Ceramics 6, 2023)");
  std::string scene_file, out = "platform-out", model;
  double step = 0;
  int mix_sections = 3;
  app.add_option("--scene", scene_file, "scene file (JSON); default: the paper's scene");
  app.add_option("--model", model,
                 "inclined cylinders as 'oblique' (bases parallel to the platform, default) or 'tilted'");
  app.add_option("--shift-step", step, "lattice parameter step in mm (default 0.05)")->check(CLI::PositiveNumber);
  app.add_option("--sections", mix_sections, "most sections on a mixed platform")->check(CLI::Range(1, 6));
  app.add_option("--out", out, "output directory");
  bool stl = false, two_level = false;
  app.add_flag("--two-level", two_level,
               "also price two-level layouts (strips across the rows, each a stack of sections); slower");
  int ip_nodes = 20000;
  app.add_option("--ip-nodes", ip_nodes,
                 "branch-and-bound nodes for the integer program of the plan (Cbc; a node limit gives the same plan on "
                 "every machine, and there is a 120 s limit as well)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--stl", stl, "also write every platform as binary STL (a few MB each)");
  CLI11_PARSE(app, argc, argv);

  const auto start = std::chrono::steady_clock::now();
  platform::Scene scene;
  try {
    scene = scene_file.empty() ? platform::scheithauer2023_scene() : platform::read_scene(scene_file);
    if (!model.empty())
      for (auto& g : scene.geometries) g.model = platform::cylinder_model(model);
    if (step > 0) scene.shift_step = step;
    platform::validate(scene);
    for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
      bool fits = false;  // in some allowed orientation
      for (int k = 0; k < std::max<int>(1, int(scene.geometries[g].orientations.size())); ++k) {
        const auto o = platform::orient(scene, int(g), false, k);
        const double w = o.low[0] + o.high[0], d = o.low[1] + o.high[1];
        fits = fits || (std::min(w, d) <= std::min(scene.x, scene.y) && std::max(w, d) <= std::max(scene.x, scene.y) &&
                        o.low[2] + o.high[2] <= scene.height);
      }
      if (!fits) throw std::invalid_argument(scene.geometries[g].name + " is larger than the building space");
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-platform: {}\n", e.what());
    return 2;
  }
  const int G = int(scene.geometries.size());
  const platform::Combiners comb(scene);  // stages 1 and 2
  const auto since = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  fmt::print(stderr, "phipack-platform: {} geometries, lattices in {:.2f} s\n", G, since());

  // Single-type maxima: stage 2's search or the two-level dynamic programme, the more parts.
  std::vector<platform::Board> singles;
  for (int g = 0; g < G; ++g) {
    platform::Board b = platform::single_type(comb, scene, g);
    std::vector<double> w(std::size_t(G), 0);
    w[std::size_t(g)] = 1;
    platform::PricingOptions pricing;
    pricing.two_level = two_level;
    platform::Board d = platform::best_linear(comb, w, scene.rho, pricing);
    if (d.layout.counts[std::size_t(g)] > b.layout.counts[std::size_t(g)]) b = d;
    singles.push_back(b);
  }
  // The mix at the scene's ratio and stage 3's greedy plan search sequences of kinds exhaustively:
  // for more than four geometries the baseline is one type per platform.
  const bool exhaustive = G <= 4;
  std::optional<platform::Board> mix;
  if (exhaustive) mix = platform::mix(comb, scene, mix_sections);
  const platform::Plan greedy =
      exhaustive ? platform::plan(comb, scene, singles, mix_sections) : platform::single_type_plan(scene, singles);
  const platform::Plan one_type = platform::single_type_plan(scene, singles);
  platform::Plan plan = greedy;
  fmt::print(stderr, "phipack-platform: single types{} and the {} plan ({} platforms) in {:.2f} s\n",
             exhaustive ? ", the mix" : "", exhaustive ? "greedy" : "one-type", greedy.platforms, since());
  nlohmann::json cutting_stock = nullptr;
#if PHIPACK_WITH_CLP
  // The cutting-stock LP over every layout the pricing searches (column generation): its bound,
  // and its integer plan where that needs fewer platforms than the greedy one.
  std::vector<platform::Board> columns = singles;
  if (mix) columns.push_back(*mix);
  platform::CuttingStockOptions cs_options;
  cs_options.max_sections = mix_sections;
  cs_options.pricing.two_level = two_level;
#if PHIPACK_WITH_CBC
  phipack::lp::CbcSolver integer;
  integer.seconds = 120;
  integer.nodes = ip_nodes;
#else
  std::nullptr_t integer = nullptr;
#endif
  const platform::CuttingStock cs =
      platform::cutting_stock(comb, scene, columns, phipack::lp::ClpSolver{}, cs_options, integer);
  if (cs.plan.platforms < plan.platforms) plan = cs.plan;
  cutting_stock = {{"lp_platforms", cs.lp_platforms},
                   {"lower_bound", cs.lower_bound},
                   {"bound_proven", cs.proven},
                   {"columns", cs.columns.size()},
                   {"lp_solves", cs.iterations},
                   {"rounded_plan_platforms", cs.rounded_platforms},
                   {"residual_plan_platforms", cs.residual_platforms},
                   {"leftover_plan_platforms", cs.leftover_platforms},
                   {"integer_plan_platforms", cs.integer_platforms},
                   {"integer_plan_proven", cs.integer_proven}};
  fmt::print(stderr, "phipack-platform: cutting stock ({} columns, {} LP solves) in {:.2f} s\n", cs.columns.size(),
             cs.iterations, since());
#endif

  // Certify and write every distinct platform: singles, the mix, the plan's.
  std::filesystem::create_directories(out);
  double min_distance = 1e300, worst_outside = 0;
  std::vector<std::pair<std::string, platform::Board>> boards;
  for (int g = 0; g < G; ++g)
    boards.push_back({"single " + scene.geometries[std::size_t(g)].name, singles[std::size_t(g)]});
  if (mix) boards.push_back({"mix", *mix});
  const std::size_t first_plan_board = boards.size();
  for (std::size_t k = 0; k < plan.jobs.size(); ++k)
    boards.push_back({fmt::format("plan {}", k + 1), plan.jobs[k].board});
  nlohmann::json boards_json = nlohmann::json::array();
  for (std::size_t b = 0; b < boards.size(); ++b) {
    const auto& [name, board] = boards[b];
    std::vector<platform::Oriented> turned;
    const auto parts = platform::place(*board.owner, board.layout, turned);
    const auto cert = platform::certify(scene, parts);
    min_distance = std::min(min_distance, cert.min_distance);
    worst_outside = std::max(worst_outside, cert.worst_outside);
    nlohmann::json shapes = nlohmann::json::array(), objects = nlohmann::json::array();
    std::vector<phipack_examples::Mesh> meshes;
    std::vector<std::array<int, 3>> colours;
    std::map<const platform::Oriented*, int> index;
    std::vector<platform::PartMesh> part_meshes;
    std::vector<platform::BuildItem> items;
    for (const auto& p : parts) {
      auto [it, fresh] = index.try_emplace(p.o, int(shapes.size()));
      if (fresh) {
        shapes.push_back(part_json(*p.o));
        const auto local = part_mesh(*p.o, phipack::Placement<double>::identity(), 48);
        part_meshes.push_back({scene.geometries[std::size_t(p.geometry)].name, local.vertices, local.triangles});
      }
      auto at = phipack::to_placement(p.o->rotation);
      at.translation = p.position;
      items.push_back({it->second, at});
      objects.push_back({{"shape", it->second},
                         {"position", phipack_examples::to_json(at.translation)},
                         {"rotation", phipack_examples::to_json(at.rotation)},
                         {"geometry", scene.geometries[std::size_t(p.geometry)].name}});
      meshes.push_back(part_mesh(*p.o, at, 24));
      colours.push_back(phipack_examples::palette(std::size_t(p.geometry)));
    }
    const Vec3<double> box(scene.x, scene.y, scene.height);
    const nlohmann::json packing{{"format", "phipack-packing"},
                                 {"version", 1},
                                 {"units", "mm"},
                                 {"container", {{"type", "cuboid"}, {"size", phipack_examples::to_json(box)}}},
                                 {"shapes", shapes},
                                 {"objects", objects}};
    const std::string stem = fmt::format("{}/platform-{}", out, b + 1);
    phipack_examples::write_atomically(stem + ".json", packing.dump());
    if (stl) platform::write_stl(stem + ".stl", part_meshes, items);
#if PHIPACK_WITH_3MF
    platform::write_3mf(stem + ".3mf", part_meshes, items);
#endif
    const std::string caption = fmt::format("{}: {} ({})", name, counts_text(board.layout.counts),
                                            fmt::format("min distance {:.6f} mm", cert.min_distance));
    phipack_examples::write_svg(stem + "-top.svg", meshes, colours, box, {0, 1, 2, true, caption + ", top view"}, 900);
    // The side view frames the lowest 20 mm of the building space: the parts are 12.5 mm tall.
    phipack_examples::write_svg(stem + "-side.svg", meshes, colours, Vec3<double>(scene.x, scene.y, 20),
                                {0, 2, 1, false, caption + ", side view"}, 900);
    boards_json.push_back({{"name", name},
                           {"file", stem + ".json"},
                           {"counts", board.layout.counts},
                           {"rows_along_x", board.layout.rows_along_x},
                           {"sections", board.layout.sections.size()},
                           {"min_distance", cert.min_distance},
                           {"pairs_certified", cert.pairs},
                           {"worst_outside", cert.worst_outside}});
  }

  // Bounding-box baseline (Scheithauer 2023, Figures 3–6) and the lattice area bounds.
  std::vector<int> box_single(std::size_t(G), 0);
  std::vector<double> best_cell(std::size_t(G), 1e300);
  for (int g = 0; g < G; ++g) {
    box_single[std::size_t(g)] = platform::boxes_single_type(scene, g);
    for (const auto& c : comb.directions)
      for (const auto& k : c.kinds())
        if (k.o.geometry == g) best_cell[std::size_t(g)] = std::min(best_cell[std::size_t(g)], k.lattice.cell());
  }
  const int box_mix = exhaustive ? platform::boxes_mix(scene) : -1;
  double mix_cell = 0;
  for (int g = 0; g < G; ++g) mix_cell += scene.geometries[std::size_t(g)].ratio > 0 ? best_cell[std::size_t(g)] : 0;
  const double area = scene.x * scene.y;
  int box_platforms = 0;
  for (int g = 0; g < G; ++g)
    if (box_single[std::size_t(g)] > 0)
      box_platforms += int(std::ceil(double(scene.geometries[std::size_t(g)].demand) / box_single[std::size_t(g)]));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Report.
  nlohmann::json summary;
  summary["seconds"] = seconds;
  summary["min_distance"] = min_distance;
  summary["rho"] = scene.rho;
  summary["certified"] = min_distance >= scene.rho - 1e-9 && worst_outside <= 1e-9;
  summary["worst_outside"] = worst_outside;
  summary["platform"] = {scene.x, scene.y, scene.height};
  summary["shift_step"] = scene.shift_step;
  fmt::print(
      "| geometry | model | single type (ours) | lattice area bound | bounding boxes | mix (ours) | boxes mix |\n");
  fmt::print("|---|---|---:|---:|---:|---:|---:|\n");
  for (int g = 0; g < G; ++g) {
    const auto& geo = scene.geometries[std::size_t(g)];
    const int single = singles[std::size_t(g)].layout.counts[std::size_t(g)];
    const int bound = int(std::floor(area / best_cell[std::size_t(g)]));
    const int mix_bound = int(std::floor(area / mix_cell * geo.ratio));
    fmt::print("| {} | {} | {} | {} | {} | {} (bound {}) | {} |\n", geo.name,
               geo.shape != platform::PartShape::cylinder ? platform::to_string(geo.shape)
               : geo.inclination_deg > 0                  ? platform::to_string(geo.model)
                                                          : "right",
               single, bound, box_single[std::size_t(g)],
               mix ? std::to_string(mix->layout.counts[std::size_t(g)]) : "-", mix_bound, box_mix);
    summary["geometries"].push_back(
        {{"name", geo.name},
         {"model", platform::to_string(geo.model)},
         {"single_type_max", single},
         {"single_type_lattice_area_bound", bound},
         {"mix_count", mix ? nlohmann::json(mix->layout.counts[std::size_t(g)]) : nlohmann::json()},
         {"mix_lattice_area_bound", mix_bound},
         {"produced", plan.produced[std::size_t(g)]},
         {"demand", geo.demand},
         {"baseline_single_type", box_single[std::size_t(g)]},
         {"baseline_mix", box_mix}});
  }
  std::string table = "| platform | copies | ";
  for (const auto& g : scene.geometries) table += g.name + " | ";
  table += "\n|---|---:|";
  for (int g = 0; g < G; ++g) table += "---:|";
  table += "\n";
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    const auto& job = plan.jobs[k];
    table += fmt::format("| plan {} | {} | ", k + 1, job.copies);
    for (int g = 0; g < G; ++g) table += std::to_string(job.board.layout.counts[std::size_t(g)]) + " | ";
    table += "\n";
    summary["plan"].push_back({{"platform_file", fmt::format("platform-{}.json", first_plan_board + k + 1)},
                               {"copies", job.copies},
                               {"counts", job.board.layout.counts}});
  }
  table += fmt::format("| **total** | **{}** | ", plan.platforms);
  for (int g = 0; g < G; ++g) table += std::to_string(plan.produced[std::size_t(g)]) + " | ";
  table += "\n";
  summary["platforms"] = plan.platforms;
  summary["greedy_platforms"] = greedy.platforms;
  summary["greedy_kind"] = exhaustive ? "stage 3 (Scheithauer 2023)" : "one type per platform";
  summary["one_type_platforms"] = one_type.platforms;
  summary["cutting_stock"] = cutting_stock;
  summary["baseline"] = {{"platforms_single_type", box_platforms}, {"mix_per_type", box_mix}};
  summary["boards"] = boards_json;
  phipack_examples::write_atomically(out + "/plan.md", table);
  phipack_examples::write_atomically(out + "/summary.json", summary.dump(2) + "\n");
  fmt::print("\nplan ({} platforms; bounding-box tool, one type per platform: {}):\n{}", plan.platforms, box_platforms,
             table);
  if (!cutting_stock.is_null())
    fmt::print(
        "cutting-stock LP over the priced layouts: {:.3f} platforms, so no plan of them has fewer than {}{} ({} "
        "columns); {} plan {}, LP rounded {}, residual {}, leftovers stacked {}, integer program {}{}\n",
        cutting_stock["lp_platforms"].get<double>(), cutting_stock["lower_bound"].get<int>(),
        cutting_stock["bound_proven"].get<bool>() ? "" : " (column generation stopped early: not proven)",
        cutting_stock["columns"].get<std::size_t>(), exhaustive ? "greedy" : "one-type", greedy.platforms,
        cutting_stock["rounded_plan_platforms"].get<int>(), cutting_stock["residual_plan_platforms"].get<int>(),
        cutting_stock["leftover_plan_platforms"].get<int>(), cutting_stock["integer_plan_platforms"].get<int>(),
        cutting_stock["integer_plan_proven"].get<bool>() ? " (optimal over the columns)" : "");
  fmt::print("\nsmallest certified 3D distance {:.9f} mm (rho {}), worst containment violation {:.2e} mm, {:.2f} s\n",
             min_distance, scene.rho, worst_outside, seconds);
  return summary["certified"].get<bool>() ? 0 : 1;
}
