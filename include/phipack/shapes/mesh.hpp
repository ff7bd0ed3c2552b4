// Triangle meshes of shapes: a polyhedron by its faces, a sphere, a right or an oblique cylinder
// by `segments` around (inscribed: its vertices lie on the surface). For drawings (PLY) and for
// the clipped volumes of the density profiles.
#pragma once

#include "phipack/shapes/convex_polyhedron.hpp"
#include "phipack/shapes/cylinder.hpp"
#include "phipack/shapes/oblique_cylinder.hpp"
#include "phipack/shapes/sphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

namespace phipack {

/// A triangle mesh (local or world coordinates), triangles counter-clockwise seen from outside.
struct Mesh {
  std::vector<Vec3<double>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Appends b to a.
inline void append(Mesh& a, const Mesh& b) {
  const int base = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

/// A polyhedron's faces, fanned into triangles.
inline Mesh local_mesh(const ConvexPolyhedron<double>& p, int /*segments*/ = 0) {
  Mesh m{p.vertices(), {}};
  for (const auto& face : p.faces())
    for (std::size_t k = 1; k + 1 < face.size(); ++k) m.triangles.push_back({face[0], face[k], face[k + 1]});
  return m;
}

namespace detail {
/// Two discs (bottom centre b, top centre t, radius r, in planes z = const) joined by a side.
inline Mesh disc_pair_mesh(const Vec3<double>& b, const Vec3<double>& t, double r, int segments) {
  Mesh m;
  for (int ring = 0; ring < 2; ++ring) {
    const Vec3<double>& c = ring == 0 ? b : t;
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * std::numbers::pi * k / segments;
      m.vertices.push_back(c + Vec3<double>(r * std::cos(a), r * std::sin(a), 0));
    }
  }
  const int n = segments;
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    m.triangles.push_back({k, k1, n + k1});
    m.triangles.push_back({k, n + k1, n + k});
  }
  for (int k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});          // bottom, facing −z
    m.triangles.push_back({n, n + k, n + k + 1});  // top, facing +z
  }
  return m;
}
}  // namespace detail

inline Mesh local_mesh(const Cylinder<double>& c, int segments = 48) {
  return detail::disc_pair_mesh({0, 0, -c.length() / 2}, {0, 0, c.length() / 2}, c.radius(), segments);
}
inline Mesh local_mesh(const ObliqueCylinder<double>& c, int segments = 48) {
  const Vec3<double> t = c.top_center();
  return detail::disc_pair_mesh(-t, t, c.radius(), segments);
}
/// A sphere by `segments` meridians and half as many parallels.
inline Mesh local_mesh(const Sphere<double>& s, int segments = 48) {
  Mesh m;
  const int rings = std::max(2, segments / 2), around = std::max(3, segments);
  m.vertices.push_back({0, 0, -s.radius()});
  for (int i = 1; i < rings; ++i) {
    const double polar = std::numbers::pi * i / rings;
    for (int k = 0; k < around; ++k) {
      const double a = 2 * std::numbers::pi * k / around;
      m.vertices.push_back(
          s.radius() * Vec3<double>(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar)));
    }
  }
  m.vertices.push_back({0, 0, s.radius()});
  const int top = static_cast<int>(m.vertices.size()) - 1;
  const auto at = [&](int ring, int k) { return 1 + (ring - 1) * around + (k % around); };
  for (int k = 0; k < around; ++k) m.triangles.push_back({0, at(1, k + 1), at(1, k)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int k = 0; k < around; ++k) {
      m.triangles.push_back({at(i, k), at(i, k + 1), at(i + 1, k + 1)});
      m.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i + 1, k)});
    }
  for (int k = 0; k < around; ++k) m.triangles.push_back({top, at(rings - 1, k), at(rings - 1, k + 1)});
  return m;
}
template <class... Shapes>
Mesh local_mesh(const std::variant<Shapes...>& s, int segments = 48) {
  return std::visit([&](const auto& member) { return local_mesh(member, segments); }, s);
}

/// The mesh of a placed shape in world coordinates.
template <class Shape>
Mesh world_mesh(const Shape& shape, const Placement<double>& at, int segments = 48) {
  Mesh m = local_mesh(shape, segments);
  for (auto& v : m.vertices) v = at.to_world(v);
  return m;
}

}  // namespace phipack
