// The PLY file of a packing, for ParaView and MeshLab: each object's triangle mesh (shapes/mesh.hpp;
// round shapes by `segments` around, a drawing, not the geometry: the packing file holds that).
// ASCII PLY, one colour per object, coordinates to 9 digits.
#pragma once

#include "phipack/scene/objects.hpp"
#include "phipack/scene/packing.hpp"
#include "phipack/shapes/mesh.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

namespace phipack {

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
