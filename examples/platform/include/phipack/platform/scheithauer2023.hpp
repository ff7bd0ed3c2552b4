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
/// polygon, the convex hull of given points, or a union of such members (a composed part,
/// Scheithauer 2023, Appendix A.4).
enum class PartShape { cylinder, prism, polyhedron, composed };

inline const char* to_string(PartShape s) {
  switch (s) {
    case PartShape::cylinder:
      return "cylinder";
    case PartShape::prism:
      return "prism";
    case PartShape::polyhedron:
      return "polyhedron";
    case PartShape::composed:
      return "union";
  }
  return "?";
}
inline PartShape part_shape(const std::string& name) {
  if (name == "cylinder") return PartShape::cylinder;
  if (name == "prism") return PartShape::prism;
  if (name == "polyhedron") return PartShape::polyhedron;
  if (name == "union") return PartShape::composed;
  throw std::invalid_argument("shape must be 'cylinder', 'prism', 'polyhedron' or 'union', not '" + name + "'");
}

/// A component geometry: Scheithauer 2023's cylinder of length and diameter inclined to Z, or a
/// prism (`sides`-gon of circumscribed diameter `diameter`, height `length`; inclined by tilting),
/// or a convex polyhedron (the hull of `points`, in its own frame; inclined by tilting), or the
/// union of `members` (each a cylinder, prism or polyhedron placed in the part's frame by
/// `position` and `rotation_deg`; inclined by tilting).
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
  double ratio = 1;                 ///< share in a mixed platform (equal mix: all 1)
  std::vector<Geometry> members{};  ///< a union's convex members
  /// A member's place in the union's frame: its centre, and z-x-z Euler angles in degrees.
  std::array<double, 3> position{}, rotation_deg{};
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
  const auto finite = [](const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
  };
  // The convex members of a union and the plain parts share their checks.
  const auto check_convex = [&](const Geometry& g, const std::string& name) {
    if (g.shape != PartShape::polyhedron && (!finite_positive(g.length) || !finite_positive(g.diameter)))
      throw std::invalid_argument(name + ": length and diameter must be positive");
    if (g.shape == PartShape::prism && (g.sides < 3 || g.sides > 4096))
      throw std::invalid_argument(name + ": a prism needs 3 to 4096 sides");
    if (g.shape == PartShape::polyhedron) {
      if (g.points.size() < 4) throw std::invalid_argument(name + ": a polyhedron needs 4 points or more");
      for (const auto& p : g.points)
        if (!finite(p)) throw std::invalid_argument(name + ": a point is not finite");
    }
  };
  for (const auto& g : s.geometries) {
    if (g.shape == PartShape::composed) {
      if (g.members.empty()) throw std::invalid_argument(g.name + ": a union needs 'members'");
      for (std::size_t m = 0; m < g.members.size(); ++m) {
        const auto& member = g.members[m];
        const std::string name = g.name + " member " + std::to_string(m + 1);
        if (member.shape == PartShape::composed) throw std::invalid_argument(name + ": a member must be convex");
        check_convex(member, name);
        if (!finite(member.position) || !finite(member.rotation_deg))
          throw std::invalid_argument(name + ": its position or rotation is not finite");
        if (member.inclination_deg != 0 &&
            !(member.shape == PartShape::cylinder && member.model == CylinderModel::oblique))
          throw std::invalid_argument(name +
                                      ": only an oblique cylinder member is inclined (turn others by rotation_deg)");
        if (!(member.inclination_deg >= 0 && member.inclination_deg < 80))
          throw std::invalid_argument(name + ": the inclination must be in [0, 80) degrees");
      }
    } else {
      if (!g.members.empty()) throw std::invalid_argument(g.name + ": only a union has members");
      check_convex(g, g.name);
    }
    for (const auto& e : g.orientations)
      if (!finite(e)) throw std::invalid_argument(g.name + ": an orientation is not finite");
    if (!g.orientations.empty() && g.shape == PartShape::cylinder)
      throw std::invalid_argument(g.name +
                                  ": orientations are for prisms, polyhedra and unions (a cylinder has its model)");
    if (!(g.inclination_deg >= 0 && g.inclination_deg < 80))
      throw std::invalid_argument(g.name + ": the inclination must be in [0, 80) degrees");
    if (g.demand < 0) throw std::invalid_argument(g.name + ": the demand must be a whole number >= 0");
    if (!(g.ratio >= 0) || !std::isfinite(g.ratio)) throw std::invalid_argument(g.name + ": the ratio must be >= 0");
  }
}

}  // namespace phipack::platform
