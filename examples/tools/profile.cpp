// phipack-profile: the solid fraction against the distance from each wall of a walled packing (a
// pour's packing.json, a platform's, any file of docs/packing_format.md), in bins of a share of
// the mean Feret diameter d, each slab over the cross-section that keeps --skin from the other
// walls. Prints a Markdown table (one row a bin, one column a wall, the four side walls also
// averaged), the box's and the interior's fractions, and with --json writes the same as JSON.
//
//   phipack-profile packing.json [--bin 0.25] [--slabs 12] [--skin 2] [--json profile.json]
#include <phipack/io/packing_file.hpp>

#include <phipack/scene/profile.hpp>
#include <phipack/scene/shape_set.hpp>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  CLI::App app{"Solid fraction against the distance from each wall of a walled packing"};
  std::string input, json_out;
  double bin = 0.25;
  int slabs = 12;
  double skin = 2;
  app.add_option("packing", input, "a packing file (docs/packing_format.md) with a cuboid container")->required();
  app.add_option("--bin", bin, "bin width in mean Feret diameters (default 0.25)")->check(CLI::PositiveNumber);
  app.add_option("--slabs", slabs, "bins from each wall (default 12)")->check(CLI::Range(1, 100000));
  app.add_option("--skin", skin, "distance kept from the other walls, mean Feret diameters (default 2)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--json", json_out, "also write the profile as JSON");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto packing = phipack::read_packing(input).packing;
    if (!packing.container()) throw std::invalid_argument(input + " is not a walled packing");
    double d = 0;  // the mean Feret diameter of the objects: the mean of their mean widths
    for (std::size_t i = 0; i < packing.size(); ++i)
      d += phipack::mean_width(packing.shape(i)) / double(packing.size());
    const auto profile = phipack::packing_profile(packing, bin * d, slabs, skin * d);
    fmt::print("{} objects, mean Feret diameter {:.4g}, bins of {} d\n\n| from the wall (d) |", packing.size(), d, bin);
    for (const auto& w : profile.walls) fmt::print(" {} |", w.wall);
    fmt::print(" side walls, mean |\n|---|");
    for (std::size_t k = 0; k <= profile.walls.size(); ++k) fmt::print("---:|");
    fmt::print("\n");
    nlohmann::json j = {{"mean_feret_diameter", d},
                        {"bin", bin},
                        {"skin", skin},
                        {"box", profile.box},
                        {"interior", profile.interior},
                        {"walls", nlohmann::json::object()}};
    for (const auto& w : profile.walls) j["walls"][w.wall] = w.fraction;
    for (int k = 0; k < slabs; ++k) {
      fmt::print("| {:.2f}–{:.2f} |", k * bin, (k + 1) * bin);
      double side = 0;
      for (std::size_t w = 0; w < profile.walls.size(); ++w) {
        fmt::print(" {:.3f} |", profile.walls[w].fraction[std::size_t(k)]);
        if (w < 4) side += profile.walls[w].fraction[std::size_t(k)] / 4;
      }
      fmt::print(" {:.3f} |\n", side);
    }
    fmt::print("\nbox {:.4f}, interior (over {} d from every wall) {:.4f}\n", profile.box, skin, profile.interior);
    if (!json_out.empty()) std::ofstream(json_out) << j.dump(1) << "\n";
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-profile: {}\n", e.what());
    return 2;
  }
}
