// The scene of the build-platform reference: U. Scheithauer, T. Romanova, O. Pankratov,
// E. Schwarzer-Fischer, M. Schwentenwein, F. Ertl, A. Fischer, "Potentials of Numerical Methods
// for Increasing the Productivity of Additive Manufacturing Processes", Ceramics 6:630–650, 2023,
// doi:10.3390/ceramics6010038 ("Scheithauer 2023" below): cylinders of three geometries on the
// 102 × 64 mm platform of a Lithoz CeraFab 8500, at least ρ = 1 mm apart in 3D.
//
// Units: mm. The platform is [0, X] × [0, Y] at z = 0; components stand on it.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack::platform {

/// How an inclined cylinder is shaped: an oblique cylinder with bases parallel to the platform
/// (as in the authors' "Packing oblique 3D objects"), or a right cylinder whose axis is tilted.
enum class CylinderModel { oblique, tilted };

inline const char* to_string(CylinderModel m) { return m == CylinderModel::oblique ? "oblique" : "tilted"; }
inline CylinderModel cylinder_model(const std::string& name) {
  if (name == "oblique") return CylinderModel::oblique;
  if (name == "tilted") return CylinderModel::tilted;
  throw std::invalid_argument("model must be 'oblique' or 'tilted', not '" + name + "'");
}

/// What a component is: a cylinder (Scheithauer 2023's parts), a right prism over a regular
/// polygon, or the convex hull of given points.
enum class PartShape { cylinder, prism, polyhedron };

inline const char* to_string(PartShape s) {
  return s == PartShape::cylinder ? "cylinder" : s == PartShape::prism ? "prism" : "polyhedron";
}
inline PartShape part_shape(const std::string& name) {
  if (name == "cylinder") return PartShape::cylinder;
  if (name == "prism") return PartShape::prism;
  if (name == "polyhedron") return PartShape::polyhedron;
  throw std::invalid_argument("shape must be 'cylinder', 'prism' or 'polyhedron', not '" + name + "'");
}

/// A component geometry: Scheithauer 2023's cylinder of length and diameter inclined to Z, or a
/// prism (`sides`-gon of circumscribed diameter `diameter`, height `length`; inclined by tilting),
/// or a convex polyhedron (the hull of `points`, in its own frame; inclined by tilting).
struct Geometry {
  std::string name;
  double length = 12.5, diameter = 3, inclination_deg = 0;
  CylinderModel model = CylinderModel::oblique;
  PartShape shape = PartShape::cylinder;
  int sides = 6;
  std::vector<std::array<double, 3>> points{};
  /// Allowed orientations of a prism or polyhedron before it stands on the platform (z-x-z Euler
  /// angles in degrees; empty: as given). Each is also tried turned a quarter about z.
  std::vector<std::array<double, 3>> orientations{};
  long demand = 1000;
  double ratio = 1;  ///< share in a mixed platform (equal mix: all 1)
};

struct Scene {
  double x = 102, y = 64, height = 100;  ///< building space (Lithoz CeraFab 8500 platform)
  double rho = 1;                        ///< minimum 3D distance between components
  std::vector<Geometry> geometries;
  double shift_step = 0.05;  ///< lattice parameter step: the row shift q is searched in steps of this
};

/// Scheithauer 2023's scene: CG1 (d 3 mm, upright), CG2 (d 3 mm, 15°), CG3 (d 4.5 mm, 15°), all
/// 12.5 mm long, 1000 of each.
inline Scene scheithauer2023_scene() {
  Scene s;
  s.geometries = {{"CG1", 12.5, 3, 0}, {"CG2", 12.5, 3, 15}, {"CG3", 12.5, 4.5, 15}};
  return s;
}

inline void validate(const Scene& s) {
  const auto finite_positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!finite_positive(s.x) || !finite_positive(s.y) || !finite_positive(s.height))
    throw std::invalid_argument("the platform needs positive, finite sides and height");
  if (!(s.rho >= 0) || !std::isfinite(s.rho)) throw std::invalid_argument("rho must be zero or positive, and finite");
  if (!finite_positive(s.shift_step)) throw std::invalid_argument("the lattice step must be positive");
  if (s.geometries.empty()) throw std::invalid_argument("the scene has no component geometries");
  for (const auto& g : s.geometries) {
    if (g.shape != PartShape::polyhedron && (!finite_positive(g.length) || !finite_positive(g.diameter)))
      throw std::invalid_argument(g.name + ": length and diameter must be positive");
    if (g.shape == PartShape::prism && g.sides < 3)
      throw std::invalid_argument(g.name + ": a prism needs 3 sides or more");
    for (const auto& e : g.orientations)
      if (!std::isfinite(e[0]) || !std::isfinite(e[1]) || !std::isfinite(e[2]))
        throw std::invalid_argument(g.name + ": an orientation is not finite");
    if (!g.orientations.empty() && g.shape == PartShape::cylinder)
      throw std::invalid_argument(g.name + ": orientations are for prisms and polyhedra (a cylinder has its model)");
    if (g.shape == PartShape::polyhedron) {
      if (g.points.size() < 4) throw std::invalid_argument(g.name + ": a polyhedron needs 4 points or more");
      for (const auto& p : g.points)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          throw std::invalid_argument(g.name + ": a point is not finite");
    }
    if (!(g.inclination_deg >= 0 && g.inclination_deg < 80))
      throw std::invalid_argument(g.name + ": the inclination must be in [0, 80) degrees");
    if (g.demand < 0) throw std::invalid_argument(g.name + ": the demand must be a whole number >= 0");
    if (!(g.ratio >= 0) || !std::isfinite(g.ratio)) throw std::invalid_argument(g.name + ": the ratio must be >= 0");
  }
}

}  // namespace phipack::platform
