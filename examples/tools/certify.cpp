// phipack-certify: certifies any packing file (docs/packing_format.md) — every pair of objects (of
// images, in a periodic cell) whose bounding spheres come within --rho by the signed distance's
// proven lower bound, every object against the container by its walls' proven slacks — and says
// whether it holds, with no tolerance.
//
//   phipack-certify FILE [--rho R] [--near D] [--json]
//
// Prints the objects, the pairs certified, the least proven distance and the pair (and image)
// that attains it, the pairs closer than --near (default 1e-3 of the mean object size), and the
// worst containment violation. Exit 0: it holds (every pair proven at least R apart, every object
// proven inside); 1: it does not; 2: the file cannot be read (with a sentence saying why).
#include <phipack/io/packing_file.hpp>
#include <phipack/scene/certificate.hpp>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

int main(int argc, char** argv) {
  CLI::App app{"Certify a packing file: every pair and wall, proven, with no tolerance"};
  std::string input;
  double rho = 0, near = -1;
  bool json = false;
  app.add_option("packing", input, "a packing file (docs/packing_format.md)")->required();
  app.add_option("--rho", rho, "the distance every pair must be proven to keep (default 0: no overlap)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--near", near, "count pairs closer than this (default: 1e-3 of the mean bounding diameter)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", json, "print the result as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  phipack::PackingFile file;
  try {
    file = phipack::read_packing(input);
  } catch (const std::exception& e) {
    fmt::print(stderr, "phipack-certify: {}\n", e.what());
    return 2;
  }
  const auto& packing = file.packing;
  double size = 0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    size += 2 * phipack::bounding_radius(packing.shape(i)) / double(packing.size());
  if (near < 0) near = 1e-3 * size;
  phipack::CertifyOptions<double> options;
  options.reach = std::max(rho, near);
  options.near = near;
  const auto c = phipack::certify(packing, options);
  const bool holds = c.holds(rho);
  // Objects are named by the file's index (a union's members by the union's).
  const auto named = [&](int i) { return i < 0 ? -1 : file.file_object[std::size_t(i)]; };
  const auto& s = c.closest_shift;
  if (json) {
    nlohmann::json out{{"file", input},
                       {"objects", packing.size()},
                       {"pairs", c.pairs},
                       {"min_distance", c.pairs > 0 ? nlohmann::json(c.min_distance) : nlohmann::json(nullptr)},
                       {"closest", {named(c.closest.first), named(c.closest.second)}},
                       {"closest_image", {s[0], s[1], s[2]}},
                       {"near", near},
                       {"near_pairs", c.near_contacts},
                       {"worst_outside", c.worst_outside},
                       {"rho", rho},
                       {"holds", holds}};
    fmt::print("{}\n", out.dump(2));
  } else {
    fmt::print("{}: {} objects{}, {} pairs certified\n", input, packing.size(),
               packing.periodic_cell() ? " in a periodic cell" : "", c.pairs);
    if (c.pairs > 0)
      fmt::print("least proven distance {:.6e} {}, objects {} and {}{}\n", c.min_distance, file.units,
                 named(c.closest.first), named(c.closest.second),
                 s == phipack::ImageShift{0, 0, 0} ? "" : fmt::format(" (image {} {} {})", s[0], s[1], s[2]));
    fmt::print("{} pairs closer than {:.3g} {}; worst containment violation {:.3e} {}\n", c.near_contacts, near,
               file.units, c.worst_outside, file.units);
    if (holds)
      fmt::print("holds: every pair proven at least {} apart, every object proven inside\n", rho);
    else if (c.min_distance < rho)
      fmt::print("DOES NOT HOLD: objects {} and {} are not proven {} apart (proven distance {:.3e})\n",
                 named(c.closest.first), named(c.closest.second), rho, c.min_distance);
    else
      fmt::print("DOES NOT HOLD: an object is not proven inside the container (by up to {:.3e})\n", c.worst_outside);
  }
  return holds ? 0 : 1;
}
