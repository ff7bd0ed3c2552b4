// phipack-platform: seed 001's regular-sectional arrangement of cylinders on a build platform,
// against the bounding-box arrangement of today's tools.
//
//   phipack-platform --out out/platform                 # seed 001's scene: 102 × 64 mm, ρ = 1 mm
//   phipack-platform --scene my_scene.json --out DIR     # a scene file (see README)
//
// Writes DIR/summary.json, DIR/plan.md (the plan as a table like the paper's Tables 3–5), and per
// distinct platform DIR/platform-K.json (the packing format of examples/common/packing_io.hpp),
// DIR/platform-K-top.svg and DIR/platform-K-side.svg.
#include "platform.hpp"
#include "../common/packing_io.hpp"

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>

namespace {

using phipack::Vec3;
using platform::Combiner;
using platform::Layout;
using platform::Scene;

Scene read_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read scene file " + path);
  const auto j = nlohmann::json::parse(in);
  Scene s;
  const auto get = [](const nlohmann::json& o, const char* key, double fallback) {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_number()) throw std::invalid_argument(std::string("scene: '") + key + "' must be a number");
    return o[key].get<double>();
  };
  if (j.contains("platform")) {
    s.x = get(j["platform"], "x", s.x);
    s.y = get(j["platform"], "y", s.y);
    s.height = get(j["platform"], "height", s.height);
  }
  s.rho = get(j, "rho", s.rho);
  s.shift_step = get(j, "shift_step", s.shift_step);
  if (!j.contains("components") || !j["components"].is_array())
    throw std::invalid_argument("scene: 'components' must be a list");
  for (const auto& c : j["components"]) {
    platform::Geometry g;
    g.name = c.value("name", fmt::format("G{}", s.geometries.size() + 1));
    g.length = get(c, "length", g.length);
    g.diameter = get(c, "diameter", g.diameter);
    g.inclination_deg = get(c, "inclination_deg", g.inclination_deg);
    g.model = c.value("model", g.model);
    if (c.contains("demand")) {
      const auto& d = c["demand"];
      if (!d.is_number_integer() && !(d.is_number() && d.get<double>() == std::floor(d.get<double>())))
        throw std::invalid_argument("scene: " + g.name + ": the demand must be a whole number");
      g.demand = d.get<long>();
    }
    g.ratio = get(c, "ratio", g.ratio);
    s.geometries.push_back(g);
  }
  return s;
}

/// The best layout over both platform directions.
template <class Score>
std::pair<Layout, const Combiner*> best_layout(const std::array<Combiner, 2>& c, const std::vector<bool>& allowed,
                                               Score&& score, int max_sections = 3) {
  std::optional<Layout> best;
  const Combiner* owner = nullptr;
  double best_score = -1e300;
  for (const auto& comb : c) {
    auto l = comb.best(allowed, score, max_sections);
    if (l && score(l->counts) > best_score) best_score = score(l->counts), best = l, owner = &comb;
  }
  if (!best) throw std::runtime_error("no arrangement fits: is a part larger than the platform?");
  return {*best, owner};
}

std::string counts_text(const std::vector<int>& c) {
  std::string s;
  for (std::size_t i = 0; i < c.size(); ++i) s += (i ? " / " : "") + std::to_string(c[i]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Arrange cylinders on a build platform by lattice sections (seed 001)");
  std::string scene_file, out = "platform-out", model;
  double step = 0;
  int mix_sections = 3;
  app.add_option("--scene", scene_file, "scene file (JSON); default: seed 001's scene");
  app.add_option("--model", model,
                 "inclined cylinders as 'oblique' (bases parallel to the platform, default) or 'tilted'");
  app.add_option("--shift-step", step, "lattice parameter step in mm (default 0.05)")->check(CLI::PositiveNumber);
  app.add_option("--sections", mix_sections, "most sections on a mixed platform")->check(CLI::Range(1, 6));
  app.add_option("--out", out, "output directory");
  CLI11_PARSE(app, argc, argv);

  const auto start = std::chrono::steady_clock::now();
  Scene scene;
  try {
    scene = scene_file.empty() ? platform::seed001_scene() : read_scene(scene_file);
    if (!model.empty())
      for (auto& g : scene.geometries) g.model = model;
    if (step > 0) scene.shift_step = step;
    platform::validate(scene);
    for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
      const auto o = platform::orient(scene, int(g), false);
      const double w = o.low[0] + o.high[0], d = o.low[1] + o.high[1];
      if (std::min(w, d) > std::min(scene.x, scene.y) || std::max(w, d) > std::max(scene.x, scene.y) ||
          o.low[2] + o.high[2] > scene.height)
        throw std::invalid_argument(scene.geometries[g].name + " is larger than the building space");
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-platform: {}\n", e.what());
    return 2;
  }
  const int G = int(scene.geometries.size());
  const std::array<Combiner, 2> comb{Combiner(scene, true), Combiner(scene, false)};

  // Single-type maxima, and the mix at the scene's ratio (equal mix by default).
  std::vector<int> single(std::size_t(G), 0);
  std::vector<std::pair<Layout, const Combiner*>> singles;
  for (int g = 0; g < G; ++g) {
    std::vector<bool> allowed(std::size_t(G), false);
    allowed[std::size_t(g)] = true;
    singles.push_back(best_layout(comb, allowed, [g](const std::vector<int>& c) { return double(c[std::size_t(g)]); }));
    single[std::size_t(g)] = singles.back().first.counts[std::size_t(g)];
  }
  const auto mix_score = [&](const std::vector<int>& c) {
    double m = 1e300, total = 0;
    for (int g = 0; g < G; ++g) {
      const double r = scene.geometries[std::size_t(g)].ratio;
      if (r > 0) m = std::min(m, c[std::size_t(g)] / r);
      total += c[std::size_t(g)];
    }
    return m + 1e-6 * total;
  };
  const auto mix = best_layout(comb, std::vector<bool>(std::size_t(G), true), mix_score, mix_sections);

  // Stage 3: the plan. Some platforms of one type each (their best single-type layout), then the
  // rest greedy with weights: each further platform covers as much remaining demand as it can
  // (weighted by the share still missing), repeated while it fits, until nothing is left. Every
  // number of single-type platforms is tried; the plan with the fewest platforms wins.
  struct Job {
    Layout layout;
    const Combiner* owner;
    int copies;
  };
  long demand_total = 0;
  for (const auto& g : scene.geometries) demand_total += g.demand;
  const auto greedy = [&](std::vector<long> remaining, std::vector<Job>& jobs) {
    for (int guard = 0; guard < 1000 && *std::max_element(remaining.begin(), remaining.end()) > 0; ++guard) {
      const auto score = [&](const std::vector<int>& c) {
        double covered = 0, excess = 0;
        for (int g = 0; g < G; ++g) {
          const double r = double(remaining[std::size_t(g)]);
          covered += std::min<double>(c[std::size_t(g)], r) * (1 + r / double(std::max(1L, demand_total)));
          excess += std::max<double>(0, c[std::size_t(g)] - r);
        }
        return covered - 1e-6 * excess;
      };
      auto [l, owner] = best_layout(comb, std::vector<bool>(std::size_t(G), true), score, mix_sections);
      int copies = 0;
      bool fits = true;
      while (fits && *std::max_element(remaining.begin(), remaining.end()) > 0) {
        ++copies;
        for (int g = 0; g < G; ++g)
          remaining[std::size_t(g)] = std::max<long>(0, remaining[std::size_t(g)] - l.counts[std::size_t(g)]);
        for (int g = 0; g < G; ++g)
          if (l.counts[std::size_t(g)] > 0 && l.counts[std::size_t(g)] > remaining[std::size_t(g)]) fits = false;
      }
      jobs.push_back({l, owner, copies});
    }
  };
  std::vector<Job> plan;
  int platforms = 1 << 30;
  long over = 0;
  std::vector<int> n(std::size_t(G), 0);
  const auto enumerate = [&](auto&& self, int g) -> void {
    if (g == G) {
      std::vector<long> remaining(static_cast<std::size_t>(G), 0);
      std::vector<Job> jobs;
      for (int t = 0; t < G; ++t) {
        remaining[std::size_t(t)] = scene.geometries[std::size_t(t)].demand;
        if (n[std::size_t(t)] > 0)
          jobs.push_back({singles[std::size_t(t)].first, singles[std::size_t(t)].second, n[std::size_t(t)]});
      }
      for (const auto& j : jobs)
        for (int t = 0; t < G; ++t)
          remaining[std::size_t(t)] =
              std::max<long>(0, remaining[std::size_t(t)] - long(j.copies) * j.layout.counts[std::size_t(t)]);
      greedy(remaining, jobs);
      // The same layout twice in a plan is one row of the table with more copies.
      std::vector<Job> merged;
      for (const auto& j : jobs) {
        auto same = std::find_if(merged.begin(), merged.end(), [&](const Job& m) {
          return m.layout.counts == j.layout.counts && m.layout.sections.size() == j.layout.sections.size() &&
                 m.layout.rows_along_x == j.layout.rows_along_x && m.layout.swaps.size() == j.layout.swaps.size();
        });
        if (same != merged.end())
          same->copies += j.copies;
        else
          merged.push_back(j);
      }
      jobs = merged;
      int total = 0;
      long made = 0;
      for (const auto& j : jobs) {
        total += j.copies;
        for (int t = 0; t < G; ++t) made += long(j.copies) * j.layout.counts[std::size_t(t)];
      }
      if (total < platforms || (total == platforms && made - demand_total < over))
        platforms = total, over = made - demand_total, plan = jobs;
      return;
    }
    const auto& geo = scene.geometries[std::size_t(g)];
    // Around demand / single: the fewest and most single-type platforms worth trying.
    const int most =
        single[std::size_t(g)] > 0 ? int((geo.demand + single[std::size_t(g)] - 1) / single[std::size_t(g)]) : 0;
    for (int k = std::max(0, most - 2); k <= most; ++k) {
      n[std::size_t(g)] = k;
      self(self, g + 1);
    }
  };
  enumerate(enumerate, 0);
  std::vector<long> produced(std::size_t(G), 0);
  for (const auto& j : plan)
    for (int g = 0; g < G; ++g) produced[std::size_t(g)] += long(j.copies) * j.layout.counts[std::size_t(g)];

  // Certify and write every distinct platform: singles, the mix, the plan's.
  std::filesystem::create_directories(out);
  double min_distance = 1e300, worst_outside = 0;
  std::vector<std::pair<std::string, std::pair<Layout, const Combiner*>>> boards;
  for (int g = 0; g < G; ++g)
    boards.push_back({"single " + scene.geometries[std::size_t(g)].name, singles[std::size_t(g)]});
  boards.push_back({"mix", mix});
  for (std::size_t k = 0; k < plan.size(); ++k)
    boards.push_back({fmt::format("plan {}", k + 1), {plan[k].layout, plan[k].owner}});
  nlohmann::json boards_json = nlohmann::json::array();
  for (std::size_t b = 0; b < boards.size(); ++b) {
    const auto& [name, lo] = boards[b];
    std::vector<platform::Oriented> turned;
    const auto parts = platform::place(*lo.second, lo.first, turned);
    const auto cert = platform::certify(scene, parts);
    min_distance = std::min(min_distance, cert.min_distance);
    worst_outside = std::max(worst_outside, cert.worst_outside);
    nlohmann::json shapes = nlohmann::json::array(), objects = nlohmann::json::array();
    std::vector<phipack_examples::Mesh> meshes;
    std::vector<std::array<int, 3>> colours;
    std::map<const platform::Oriented*, int> index;
    for (const auto& p : parts) {
      auto [it, fresh] = index.try_emplace(p.o, int(shapes.size()));
      if (fresh)
        shapes.push_back(std::visit([](const auto& s) { return phipack_examples::shape_json(s); }, p.o->shape));
      auto at = phipack::to_placement(p.o->rotation);
      at.translation = p.position;
      objects.push_back({{"shape", it->second},
                         {"position", phipack_examples::to_json(at.translation)},
                         {"rotation", phipack_examples::to_json(at.rotation)},
                         {"geometry", scene.geometries[std::size_t(p.geometry)].name}});
      meshes.push_back(std::visit([&](const auto& s) { return phipack_examples::world_mesh(s, at, 24); }, p.o->shape));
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
    const std::string caption = fmt::format("{}: {} ({})", name, counts_text(lo.first.counts),
                                            fmt::format("min distance {:.6f} mm", cert.min_distance));
    phipack_examples::write_svg(stem + "-top.svg", meshes, colours, box, {0, 1, 2, true, caption + ", top view"}, 900);
    // The side view frames the lowest 20 mm of the building space: the parts are 12.5 mm tall.
    phipack_examples::write_svg(stem + "-side.svg", meshes, colours, Vec3<double>(scene.x, scene.y, 20),
                                {0, 2, 1, false, caption + ", side view"}, 900);
    boards_json.push_back({{"name", name},
                           {"file", stem + ".json"},
                           {"counts", lo.first.counts},
                           {"rows_along_x", lo.first.rows_along_x},
                           {"sections", lo.first.sections.size()},
                           {"min_distance", cert.min_distance},
                           {"worst_outside", cert.worst_outside}});
  }

  // Bounding-box baseline (seed 001, Figures 3–6) and bounds.
  std::vector<int> box_single(std::size_t(G), 0);
  std::vector<double> best_cell(std::size_t(G), 1e300);
  for (int g = 0; g < G; ++g) {
    for (bool across : {false, true}) {
      const auto o = platform::orient(scene, g, across);
      for (bool swap : {false, true})
        box_single[std::size_t(g)] = std::max(box_single[std::size_t(g)], platform::boxes_per_platform(scene, o, swap));
    }
    for (const auto& c : comb)
      for (const auto& k : c.kinds())
        if (k.o.geometry == g) best_cell[std::size_t(g)] = std::min(best_cell[std::size_t(g)], k.lattice.cell());
  }
  // Baseline equal mix: strips of box rows, one type per strip, on the better side.
  int box_mix = 0;
  for (bool swap : {false, true}) {
    const double X = swap ? scene.y : scene.x, Y = swap ? scene.x : scene.y;
    std::vector<int> per_row(static_cast<std::size_t>(G), 0);
    std::vector<double> depth(static_cast<std::size_t>(G), 0.0);
    for (int g = 0; g < G; ++g) {
      const auto o = platform::orient(scene, g, false);
      per_row[std::size_t(g)] = int(std::floor((X - scene.rho) / (o.low[0] + o.high[0] + scene.rho)));
      depth[std::size_t(g)] = o.low[1] + o.high[1] + scene.rho;
    }
    std::vector<int> rows(std::size_t(G), 0);
    const auto rec = [&](auto&& self, int g, double used) -> void {
      if (g == G) {
        int m = 1 << 30;
        for (int t = 0; t < G; ++t)
          if (scene.geometries[std::size_t(t)].ratio > 0)
            m = std::min(m, rows[std::size_t(t)] * per_row[std::size_t(t)]);
        box_mix = std::max(box_mix, m);
        return;
      }
      for (int r = 0; used + r * depth[std::size_t(g)] <= Y - scene.rho + 1e-9; ++r) {
        rows[std::size_t(g)] = r;
        self(self, g + 1, used + r * depth[std::size_t(g)]);
      }
    };
    rec(rec, 0, 0);
  }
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
    const int bound = int(std::floor(area / best_cell[std::size_t(g)]));
    const int mix_bound = int(std::floor(area / mix_cell * geo.ratio));
    fmt::print("| {} | {} | {} | {} | {} | {} (bound {}) | {} |\n", geo.name,
               geo.inclination_deg > 0 ? geo.model : "right", single[std::size_t(g)], bound, box_single[std::size_t(g)],
               mix.first.counts[std::size_t(g)], mix_bound, box_mix);
    summary["geometries"].push_back({{"name", geo.name},
                                     {"model", geo.model},
                                     {"single_type_max", single[std::size_t(g)]},
                                     {"single_type_lattice_area_bound", bound},
                                     {"mix_count", mix.first.counts[std::size_t(g)]},
                                     {"mix_lattice_area_bound", mix_bound},
                                     {"produced", produced[std::size_t(g)]},
                                     {"demand", geo.demand},
                                     {"baseline_single_type", box_single[std::size_t(g)]},
                                     {"baseline_mix", box_mix}});
  }
  std::string table = "| platform | copies | ";
  for (const auto& g : scene.geometries) table += g.name + " | ";
  table += "\n|---|---:|";
  for (int g = 0; g < G; ++g) table += "---:|";
  table += "\n";
  for (std::size_t k = 0; k < plan.size(); ++k) {
    table += fmt::format("| plan {} | {} | ", k + 1, plan[k].copies);
    for (int g = 0; g < G; ++g) table += std::to_string(plan[k].layout.counts[std::size_t(g)]) + " | ";
    table += "\n";
    summary["plan"].push_back({{"platform_file", fmt::format("platform-{}.json", G + 2 + int(k))},
                               {"copies", plan[k].copies},
                               {"counts", plan[k].layout.counts}});
  }
  table += fmt::format("| **total** | **{}** | ", platforms);
  for (int g = 0; g < G; ++g) table += std::to_string(produced[std::size_t(g)]) + " | ";
  table += "\n";
  summary["platforms"] = platforms;
  summary["baseline"] = {{"platforms_single_type", box_platforms}, {"mix_per_type", box_mix}};
  summary["boards"] = boards_json;
  phipack_examples::write_atomically(out + "/plan.md", table);
  phipack_examples::write_atomically(out + "/summary.json", summary.dump(2) + "\n");
  fmt::print("\nplan ({} platforms; bounding-box tool, one type per platform: {}):\n{}", platforms, box_platforms,
             table);
  fmt::print("\nsmallest certified 3D distance {:.9f} mm (rho {}), worst containment violation {:.2e} mm, {:.2f} s\n",
             min_distance, scene.rho, worst_outside, seconds);
  return summary["certified"].get<bool>() ? 0 : 1;
}
