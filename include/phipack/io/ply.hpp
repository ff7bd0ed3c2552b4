// Triangle meshes of placed shapes and the PLY file of a packing, for ParaView and MeshLab: a
// polyhedron by its faces, round shapes by `segments` around (a drawing, not the geometry: the
// packing file holds that). ASCII PLY, one colour per object, coordinates to 9 digits.
#pragma once

#include "phipack/scene/objects.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"
#include "phipack/shapes/cylinder.hpp"
#include "phipack/shapes/oblique_cylinder.hpp"
#include "phipack/shapes/sphere.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <string>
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

/// ASCII PLY with one colour per mesh (`colours[k]` for the triangles of mesh k, RGB 0–255).
inline void write_ply(const std::string& path, const std::vector<Mesh>& meshes,
                      const std::vector<std::array<int, 3>>& colours) {
  std::ofstream out(path);
  if (!out) throw invalid_input(path + ": cannot be written");
  std::size_t nv = 0, nf = 0;
  for (const auto& m : meshes) {
    nv += m.vertices.size();
    nf += m.triangles.size();
  }
  out << "ply\nformat ascii 1.0\ncomment phipack packing\nelement vertex " << nv
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nelement face "
      << nf << "\nproperty list uchar int vertex_indices\nend_header\n"
      << std::setprecision(9);
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const auto& c = k < colours.size() ? colours[k] : std::array<int, 3>{200, 200, 200};
    for (const auto& v : meshes[k].vertices)
      out << v[0] << ' ' << v[1] << ' ' << v[2] << ' ' << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  }
  std::size_t base = 0;
  for (const auto& m : meshes) {
    for (const auto& t : m.triangles) out << "3 " << t[0] + base << ' ' << t[1] + base << ' ' << t[2] + base << '\n';
    base += m.vertices.size();
  }
  if (!out.flush()) throw invalid_input(path + ": cannot be written");
}

/// A colour per index (shape, size class, geometry) from a fixed palette of nine.
inline std::array<int, 3> palette(std::size_t k) {
  static constexpr std::array<std::array<int, 3>, 9> colours{{{31, 119, 180},
                                                              {255, 127, 14},
                                                              {44, 160, 44},
                                                              {214, 39, 40},
                                                              {148, 103, 189},
                                                              {140, 86, 75},
                                                              {227, 119, 194},
                                                              {127, 127, 127},
                                                              {188, 189, 34}}};
  return colours[k % colours.size()];
}

/// The PLY of a packing: every object's convex parts, coloured by its shape index (palette).
template <class Shape>
void write_ply(const std::string& path, const Packing<Shape>& packing, int segments = 48) {
  std::vector<Mesh> meshes;
  std::vector<std::array<int, 3>> colours;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    Mesh m;
    detail::for_each_convex(packing.shape(i), packing.placement(i), [&](const auto& part, const Placement<double>& at) {
      append(m, world_mesh(part, at, segments));
    });
    meshes.push_back(std::move(m));
    colours.push_back(palette(std::size_t(packing.shape_index(i))));
  }
  write_ply(path, meshes, colours);
}

}  // namespace phipack
