// What phipack-platform writes of a plan: per distinct platform the packing file
// (examples/common/packing_io.hpp's format), a 3MF build plate, optionally STL, and SVG views;
// for the whole plan summary.json, plan.md and the table printed beside the paper's figures.
#pragma once

#include "../common/packing_io.hpp"

#include <phipack/io/packing_file.hpp>

#include <phipack/platform.hpp>

#include <fmt/core.h>

#include <map>
#include <string>

namespace phipack_platform {

namespace platform = phipack::platform;
using phipack::Vec3;

inline std::string counts_text(const std::vector<int>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) s += (i ? " / " : "") + std::to_string(c[i]);
  return s;
}

/// A part in the packing file: its shape, or for a union {"type": "union", "members": [{"shape",
/// "position", "rotation"}, …]} in the part's frame.
inline nlohmann::json part_json(const platform::Oriented& o) {
  const auto convex = [](const platform::Member& p) { return phipack::shape_json(p.shape); };
  if (o.members.size() == 1) return convex(o.members.front());
  std::vector<nlohmann::json> shapes;
  std::vector<phipack::Placement<double>> locals;
  for (const auto& p : o.members) {
    shapes.push_back(convex(p));
    locals.push_back(p.local);
  }
  return phipack::union_json(shapes, locals);
}

/// The mesh of a part placed at `at` (the identity: in its own frame), its members' meshes together.
inline phipack_examples::Mesh part_mesh(const platform::Oriented& o, const phipack::Placement<double>& at,
                                        int segments) {
  phipack_examples::Mesh m;
  for (const auto& p : o.members)
    phipack_examples::append(
        m, std::visit([&](const auto& s) { return phipack_examples::world_mesh(s, at.compose(p.local), segments); },
                      p.shape));
  return m;
}

/// Writes board b (1-based file number b + 1) and returns its entry in summary.json's "boards".
inline nlohmann::json write_board(const platform::Scene& scene, const platform::CertifiedBoard& cb, std::size_t b,
                                  const std::string& out, bool stl) {
  nlohmann::json shapes = nlohmann::json::array();
  std::vector<phipack::FileObject> objects;
  std::vector<phipack_examples::Mesh> meshes;
  std::vector<std::array<int, 3>> colours;
  std::map<const platform::Oriented*, int> index;
  std::vector<platform::PartMesh> part_meshes;
  std::vector<platform::BuildItem> items;
  for (const auto& p : cb.parts) {
    auto [it, fresh] = index.try_emplace(p.o, int(shapes.size()));
    if (fresh) {
      shapes.push_back(part_json(*p.o));
      const auto local = part_mesh(*p.o, phipack::Placement<double>::identity(), 48);
      part_meshes.push_back({scene.geometries[std::size_t(p.geometry)].name, local.vertices, local.triangles});
    }
    auto at = phipack::to_placement(p.o->rotation);
    at.translation = p.position;
    items.push_back({it->second, at});
    objects.push_back({it->second, at, {{"geometry", scene.geometries[std::size_t(p.geometry)].name}}});
    meshes.push_back(part_mesh(*p.o, at, 24));
    colours.push_back(phipack_examples::palette(std::size_t(p.geometry)));
  }
  const Vec3<double> box(scene.x, scene.y, scene.height);
  const std::string stem = fmt::format("{}/platform-{}", out, b + 1);
  phipack::write_file_json(stem + ".json", phipack::file_json(phipack::container_json(phipack::Container{box, true}),
                                                              shapes, objects, "mm"));
  if (stl) platform::write_stl(stem + ".stl", part_meshes, items);
#if PHIPACK_WITH_3MF
  platform::write_3mf(stem + ".3mf", part_meshes, items);
#endif
  const auto& cert = cb.certificate;
  const std::string caption = fmt::format("{}: {} ({})", cb.name, counts_text(cb.board.layout.counts),
                                          fmt::format("min distance {:.6f} mm", cert.min_distance));
  phipack_examples::write_svg(stem + "-top.svg", meshes, colours, box, {0, 1, 2, true, caption + ", top view"}, 900);
  // The side view frames the lowest 20 mm of the building space: the parts are 12.5 mm tall.
  phipack_examples::write_svg(stem + "-side.svg", meshes, colours, Vec3<double>(scene.x, scene.y, 20),
                              {0, 2, 1, false, caption + ", side view"}, 900);
  return {{"name", cb.name},
          {"file", stem + ".json"},
          {"counts", cb.board.layout.counts},
          {"rows_along_x", cb.board.layout.rows_along_x},
          {"sections", cb.board.layout.sections.size()},
          {"min_distance", cert.min_distance},
          {"pairs_certified", cert.pairs},
          {"worst_outside", cert.worst_outside}};
}

/// summary.json's "cutting_stock" (null without it).
inline nlohmann::json cutting_stock_json(const platform::PlanResult& r) {
  if (!r.cutting_stock) return nullptr;
  const auto& cs = *r.cutting_stock;
  return {{"lp_platforms", cs.lp_platforms},
          {"lower_bound", cs.lower_bound},
          {"bound_proven", cs.proven},
          {"columns", cs.columns.size()},
          {"lp_solves", cs.iterations},
          {"rounded_plan_platforms", cs.rounded_platforms},
          {"residual_plan_platforms", cs.residual_platforms},
          {"leftover_plan_platforms", cs.leftover_platforms},
          {"integer_plan_platforms", cs.integer_platforms},
          {"integer_plan_proven", cs.integer_proven}};
}

/// Prints the table beside the paper's (single types, bounds, boxes, the mix) and returns
/// summary.json's "geometries".
inline nlohmann::json print_geometries(const platform::Scene& scene, const platform::PlanResult& r) {
  const auto& base = r.baseline;
  const double area = scene.x * scene.y;
  nlohmann::json out = nlohmann::json::array();
  fmt::print(
      "| geometry | model | single type (ours) | lattice area bound | bounding boxes | mix (ours) | boxes mix |\n");
  fmt::print("|---|---|---:|---:|---:|---:|---:|\n");
  for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
    const auto& geo = scene.geometries[g];
    const int single = r.singles[g].layout.counts[g];
    const int bound = int(std::floor(area / base.best_cell[g]));
    const int mix_bound = int(std::floor(area / base.mix_cell * geo.ratio));
    fmt::print("| {} | {} | {} | {} | {} | {} (bound {}) | {} |\n", geo.name,
               geo.shape != platform::PartShape::cylinder ? platform::to_string(geo.shape)
               : geo.inclination_deg > 0                  ? platform::to_string(geo.model)
                                                          : "right",
               single, bound, base.single[g], r.mix ? std::to_string(r.mix->layout.counts[g]) : "-", mix_bound,
               base.mix);
    out.push_back({{"name", geo.name},
                   {"model", platform::to_string(geo.model)},
                   {"single_type_max", single},
                   {"single_type_lattice_area_bound", bound},
                   {"mix_count", r.mix ? nlohmann::json(r.mix->layout.counts[g]) : nlohmann::json()},
                   {"mix_lattice_area_bound", mix_bound},
                   {"produced", r.plan.produced[g]},
                   {"demand", geo.demand},
                   {"baseline_single_type", base.single[g]},
                   {"baseline_mix", base.mix}});
  }
  return out;
}

/// The plan as a table like the paper's Tables 3–5 (plan.md), and summary.json's "plan".
inline std::pair<std::string, nlohmann::json> plan_table(const platform::Scene& scene, const platform::PlanResult& r) {
  const std::size_t G = scene.geometries.size();
  nlohmann::json jobs;
  std::string table = "| platform | copies | ";
  for (const auto& g : scene.geometries) table += g.name + " | ";
  table += "\n|---|---:|";
  for (std::size_t g = 0; g < G; ++g) table += "---:|";
  table += "\n";
  for (std::size_t k = 0; k < r.plan.jobs.size(); ++k) {
    const auto& job = r.plan.jobs[k];
    table += fmt::format("| plan {} | {} | ", k + 1, job.copies);
    for (std::size_t g = 0; g < G; ++g) table += std::to_string(job.board.layout.counts[g]) + " | ";
    table += "\n";
    jobs.push_back({{"platform_file", fmt::format("platform-{}.json", r.first_plan_board + k + 1)},
                    {"copies", job.copies},
                    {"counts", job.board.layout.counts}});
  }
  table += fmt::format("| **total** | **{}** | ", r.plan.platforms);
  for (std::size_t g = 0; g < G; ++g) table += std::to_string(r.plan.produced[g]) + " | ";
  table += "\n";
  return {table, jobs};
}

/// The line on the cutting-stock LP's bound and its plans.
inline void print_cutting_stock(const platform::PlanResult& r) {
  if (!r.cutting_stock) return;
  const auto& cs = *r.cutting_stock;
  fmt::print(
      "cutting-stock LP over the priced layouts: {:.3f} platforms, so no plan of them has fewer than {}{} ({} "
      "columns); {} plan {}, LP rounded {}, residual {}, leftovers stacked {}, integer program {}{}\n",
      cs.lp_platforms, cs.lower_bound, cs.proven ? "" : " (column generation stopped early: not proven)",
      cs.columns.size(), r.exhaustive ? "greedy" : "one-type", r.greedy.platforms, cs.rounded_platforms,
      cs.residual_platforms, cs.leftover_platforms, cs.integer_platforms,
      cs.integer_proven ? " (optimal over the columns)" : "");
}

}  // namespace phipack_platform
