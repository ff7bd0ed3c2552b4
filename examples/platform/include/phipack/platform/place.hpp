// A platform's layout in the world frame: the placed components of a Layout, and their
// certificate (every pair at least ρ apart in 3D, every part inside the building space).
#pragma once

#include "phipack/platform/sections.hpp"

#include <phipack/scene/certificate.hpp>

#include <algorithm>
#include <vector>

namespace phipack::platform {

/// A placed component on a platform (world frame).
struct Placed {
  int geometry;
  const Oriented* o;
  Vec3<double> position;
};

/// World positions of a layout (a section's local x along the rows, y across).
inline std::vector<Placed> place(const Combiner& c, const Layout& l, std::vector<Oriented>& turned) {
  std::vector<Placed> out;
  turned.clear();
  turned.reserve(c.kinds().size());
  for (const auto& k : c.kinds()) {
    Oriented o = k.o;
    if (!l.rows_along_x) {
      // Rows along y: the section's x is the platform's y and vice versa — a quarter turn (and a
      // mirror of the section, harmless: a lattice mirrored is a lattice) maps local to world.
      o.rotation.euler[0] += std::numbers::pi / 2;
    }
    turned.push_back(o);
  }
  for (std::size_t si = 0; si < l.sections.size(); ++si) {
    const auto& s = l.sections[si];
    const auto& k = c.kinds()[std::size_t(s.kind)];
    const auto positions = section_positions(k, s.width < 0 ? c.width() : s.width, s.rows);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const auto& p = positions[i];
      const Vec3<double> local(p[0] + s.x0, p[1] + s.y, p[2]);
      // A quarter turn maps local (x, y) to world (−y, x); shift back into the platform.
      const Vec3<double> world = l.rows_along_x ? local : Vec3<double>(-local[1], local[0], local[2]);
      int kind = s.kind;
      std::size_t handed = 0;  // the section's last slots go to the swapped-in kinds
      for (const auto& w : l.swaps) {
        if (w.section != int(si)) continue;
        handed += std::size_t(w.count);
        if (i + handed >= positions.size()) {
          kind = w.kind;
          break;
        }
      }
      // The swapped-in part sits at the same centre: its bottom is at the same height only if
      // its extent below the centre is the same (true for the oblique cylinders of Scheithauer 2023).
      Vec3<double> at = world;
      at[2] += c.kinds()[std::size_t(kind)].o.low[2] - k.o.low[2];
      out.push_back({c.kinds()[std::size_t(kind)].o.geometry, &turned[std::size_t(kind)], at});
    }
  }
  if (!l.rows_along_x) {
    // The quarter turn put the section at x ≤ 0: every part moves by the same amount, just enough
    // to bring the lowest extent to x = wall_headroom (the certificate checks the rest).
    double shift = 0;
    for (const auto& p : out) {
      const double low = support(*p.o, placement_of(*p.o, Vec3<double>::Zero()), Vec3<double>(-1, 0, 0));
      shift = std::max(shift, low + wall_headroom - p.position[0]);
    }
    for (auto& p : out) p.position[0] += shift;
  }
  return out;
}

/// One platform as a phipack::Packing in the building space: an object per convex member of each
/// part (a convex part is one), the members of a part sharing its index as owner, so they are not
/// checked against each other (a union's members may overlap).
inline phipack::Packing<Shape> packing_of(const Scene& scene, const std::vector<Placed>& parts) {
  std::vector<Shape> shapes;
  std::vector<const Shape*> kinds;
  std::vector<int> shape_of, part_of;
  std::vector<Placement<double>> at;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const auto whole = placement_of(*p.o, p.position);
    for (const auto& member : p.o->members) {
      auto k = std::find(kinds.begin(), kinds.end(), &member.shape);
      if (k == kinds.end()) {
        kinds.push_back(&member.shape);
        shapes.push_back(member.shape);
        k = kinds.end() - 1;
      }
      shape_of.push_back(int(k - kinds.begin()));
      part_of.push_back(int(i));
      at.push_back(whole.compose(member.local));
    }
  }
  return {std::move(shapes), std::move(shape_of), std::move(at), Container{{scene.x, scene.y, scene.height}, true},
          std::move(part_of)};
}

/// The certificate of one platform (phipack::certify on packing_of): the least proven 3D distance
/// between two parts over all pairs that could come within ρ, and the worst violation of the
/// building space.
inline PackingCertificate<double> certify(const Scene& scene, const phipack::Packing<Shape>& packing) {
  CertifyOptions<double> options;
  options.reach = scene.rho;
  return phipack::certify(packing, options);
}
inline PackingCertificate<double> certify(const Scene& scene, const std::vector<Placed>& parts) {
  return certify(scene, packing_of(scene, parts));
}
}  // namespace phipack::platform
