// Shape types for the pour: prototypes of mean width 1 that the size classes scale. Duriagina
// 2023 gives no particle shapes beyond "non-spherical, polyhedral" (hydrogenated-dehydrogenated
// titanium powder is blocky and irregular), so the default is irregular hulls; Platonic solids and
// a user's hull are the alternatives.
#pragma once

#include "phipack/pour/options.hpp"

#include <phipack/shapes/generators.hpp>

#include <fstream>
#include <random>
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
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read hull file " + path);
  std::vector<Vec3<double>> pts;
  double x, y, z;
  while (in >> x >> y >> z) pts.emplace_back(x, y, z);
  return {"hull=" + path, Poly::from_points(pts).centered().scaled_to_mean_width(1.0), share};
}

}  // namespace phipack::pour
