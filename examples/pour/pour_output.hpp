// What phipack-pour writes of a finished run: DIR/packing.json (the format of
// examples/common/packing_io.hpp), DIR/packing.ply (ParaView, MeshLab), DIR/front.svg, DIR/top.svg
// and DIR/summary.json; and the table of all runs beside the paper's figures.
#pragma once

#include "../common/packing_io.hpp"

#include <phipack/io/packing_file.hpp>
#include <phipack/pour.hpp>

#include <fmt/core.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace phipack_pour {

using phipack::Vec3;
namespace pour = phipack::pour;

/// One pour of the command line.
struct Run {
  std::string name;
  pour::Options options;
  std::filesystem::path dir;
  int fraction = 0;  ///< Table 1's fraction, or 0 for user classes
};

/// Writes every output of a finished run and returns its summary.
inline nlohmann::json finish(const Run& run, const pour::Pouring& p, double seconds) {
  using phipack_examples::to_json;
  const auto& o = p.options();
  const pour::PourResult r = pour::summarise(p);
  const Vec3<double> box = o.container;
  std::vector<phipack_examples::Mesh> meshes;
  std::vector<std::array<int, 3>> colours;
  phipack::PackingFileExtras extras{"um", {}};
  for (std::size_t k = 0; k < r.kept.size(); ++k) {
    const int s = r.packing.shape_index(k);
    extras.size_class.push_back(p.shape_class(s));
    meshes.push_back(phipack_examples::world_mesh(r.packing.shapes()[std::size_t(s)], r.packing.placement(k)));
    colours.push_back(phipack_examples::palette(std::size_t(p.shape_class(s))));
  }
  phipack::write_packing((run.dir / "packing.json").string(), r.packing, extras);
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
                         {"min_proven_distance", r.certificate.min_distance},
                         {"max_containment_violation", r.certificate.worst_outside},
                         {"certified_pairs", r.certificate.pairs},
                         {"mean_contacts_per_particle", r.mean_contacts()},
                         {"near_contacts_per_particle", r.mean_near_contacts()},
                         {"certified", r.certified()},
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

/// The table of the runs beside Duriagina 2023's figures; true if every run is certified.
inline bool print_table(const std::vector<Run>& runs, const std::vector<nlohmann::json>& summaries) {
  fmt::print(
      "| run | particles | filling factor | interior | paper experimental | paper computed | time | max overlap | "
      "certified |\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  bool all_certified = true;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& s = summaries[k];
    if (s.is_null()) continue;
    const bool ok = s["certified"].get<bool>();
    all_certified = all_certified && ok;
    const auto percent = [](const nlohmann::json& v) { return fmt::format("{:.2f} %", 100 * v.get<double>()); };
    const std::string exp = s.contains("paper") ? percent(s["paper"]["experimental_filling_factor"]) : "-";
    const std::string cmp = s.contains("paper") ? percent(s["paper"]["computed_filling_factor"]) : "-";
    const std::string interior = s["interior"].is_null() ? "-" : percent(s["interior"]["filling_factor"]);
    fmt::print("| {} | {} | {:.2f} % | {} | {} | {} | {:.1f} s | {:.2e} | {} |\n", runs[k].name,
               s["particles"].get<long>(), 100 * s["filling_factor"].get<double>(), interior, exp, cmp,
               s["seconds"].get<double>(), s["max_overlap"].get<double>(), ok ? "yes" : "NO");
  }
  return all_certified;
}

}  // namespace phipack_pour
