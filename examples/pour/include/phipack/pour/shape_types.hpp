// Shape types for the pour: prototypes of mean width 1 that the size classes scale. Duriagina
// 2023 gives no particle shapes beyond "non-spherical, polyhedral" (hydrogenated-dehydrogenated
// titanium powder is blocky and irregular), so the default is irregular hulls; Platonic solids and
// a user's hull are the alternatives.
#pragma once

#include "phipack/pour/options.hpp"

#include <phipack/io/point_file.hpp>
#include <phipack/shapes/generators.hpp>

#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace phipack::pour {

/// `count` irregular blocky prototypes: hulls of `points` random points on ellipsoids whose two
/// shorter semi-axes are drawn in [aspect, 1], sharing `share` equally.
inline std::vector<ShapeType> irregular_types(std::uint64_t seed, int count = 12, int points = 16, double share = 1,
                                              double aspect = 0.7) {
  std::mt19937_64 rng(seed ^ 0x5eed0000u);
  std::vector<ShapeType> out;
  for (int k = 0; k < count; ++k) {
    RandomPolyhedronOptions<double> o;
    o.points = points;
    const double b = aspect + (1 - aspect) * unit_uniform(rng);
    o.aspect = {1.0, b, aspect + (1 - aspect) * unit_uniform(rng)};
    out.push_back({"irregular-" + std::to_string(k), random_convex_polyhedron<double>(rng, o), share / count});
  }
  return out;
}

/// A Platonic solid as a shape type.
inline ShapeType platonic_type(PlatonicSolid solid, std::string name, double share) {
  return {std::move(name), platonic_solid<double>(solid).centered().scaled_to_mean_width(1.0), share};
}

/// The convex hull of a text file of "x y z" lines as a shape type.
inline ShapeType hull_type(const std::string& path, double share) {
  return {"hull=" + path, Poly::from_points(read_point_file(path)).centered().scaled_to_mean_width(1.0), share};
}

/// How irregular prototypes are drawn when a shape list names "irregular".
struct IrregularOptions {
  int types = 12;       ///< prototypes (1–1000; default 12)
  int points = 16;      ///< random points per hull (4–1000; default 16)
  double aspect = 0.7;  ///< the two shorter semi-axes are drawn in [aspect, 1] (0.05–1; default 0.7)
};

/// "name:share,name:share,…" as (name, share) pairs; `what` names the list in errors.
inline std::vector<std::pair<std::string, double>> parse_shares(const std::string& text, const std::string& what) {
  std::vector<std::pair<std::string, double>> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto colon = item.rfind(':');
    if (colon == std::string::npos) throw std::invalid_argument(what + " item '" + item + "' is not name:share");
    std::size_t used = 0;
    const std::string number = item.substr(colon + 1);
    double v = 0;
    try {
      v = std::stod(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != number.size()) throw std::invalid_argument(what + " item '" + item + "' has a bad share");
    out.push_back({item.substr(0, colon), v});
  }
  if (out.empty()) throw std::invalid_argument(what + " is empty");
  return out;
}

/// Shape types from a list "name:share,…" with names irregular (IrregularOptions' prototypes
/// sharing the share), tetrahedron, cube, octahedron, dodecahedron, icosahedron, or hull=FILE (a
/// text file of x y z lines).
inline std::vector<ShapeType> shape_types_from_list(const std::string& text, std::uint64_t seed,
                                                    const IrregularOptions& irregular = {}) {
  static const std::map<std::string, PlatonicSolid> platonic{{"tetrahedron", PlatonicSolid::tetrahedron},
                                                             {"cube", PlatonicSolid::cube},
                                                             {"octahedron", PlatonicSolid::octahedron},
                                                             {"dodecahedron", PlatonicSolid::dodecahedron},
                                                             {"icosahedron", PlatonicSolid::icosahedron}};
  std::vector<ShapeType> out;
  for (const auto& [name, share] : parse_shares(text, "the shape list")) {
    if (name == "irregular") {
      for (auto& t : irregular_types(seed, irregular.types, irregular.points, share, irregular.aspect))
        out.push_back(std::move(t));
    } else if (platonic.count(name)) {
      out.push_back(platonic_type(platonic.at(name), name, share));
    } else if (name.rfind("hull=", 0) == 0) {
      out.push_back(hull_type(name.substr(5), share));
    } else {
      throw std::invalid_argument("unknown shape '" + name +
                                  "' (irregular, tetrahedron, cube, octahedron, dodecahedron, icosahedron, hull=FILE)");
    }
  }
  return out;
}

/// Size classes from a list "feret:share,…" (mean Feret diameters in µm; shares sum to 1).
inline std::vector<SizeClass> size_classes_from_list(const std::string& text) {
  std::vector<SizeClass> out;
  for (const auto& [d, share] : parse_shares(text, "the size classes")) {
    std::size_t used = 0;
    double feret = 0;
    try {
      feret = std::stod(d, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != d.size()) throw std::invalid_argument("the size class '" + d + "' is not a number");
    out.push_back({feret, share});
  }
  return out;
}

}  // namespace phipack::pour
