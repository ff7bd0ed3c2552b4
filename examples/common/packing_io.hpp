// The meshes and pictures made from a packing for the example programs (PLY for ParaView and
// MeshLab, SVG views), and the small JSON helpers they share. The packing file itself is read and
// written by the library, phipack/io/packing_file.hpp (docs/packing_format.md). Nothing here is
// part of the library: the examples need nlohmann-json, the library's geometry does not.
#pragma once

#include <phipack/io/packing_file.hpp>
#include <phipack/io/ply.hpp>
#include <phipack/phipack.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack_examples {

using phipack::Mat3;
using phipack::Placement;
using phipack::Vec3;

// The meshes, the palette and the PLY writer are the library's (phipack/io/ply.hpp), and so is the
// atomic write (phipack/io/packing_file.hpp); the pictures draw the meshes.
using phipack::append;
using phipack::Mesh;
using phipack::palette;
using phipack::world_mesh;
using phipack::write_atomically;
using phipack::write_ply;

inline nlohmann::json to_json(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }
inline nlohmann::json to_json(const Mat3<double>& m) {
  return {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
}

/// Convex hull of 2-D points (monotone chain), counter-clockwise.
inline std::vector<std::array<double, 2>> hull_2d(std::vector<std::array<double, 2>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<std::array<double, 2>> h(2 * p.size());
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// An SVG of meshes projected on a plane: `u`, `v` pick the world axes drawn right and up, `depth`
/// the axis towards the viewer (drawn last = in front). Each object is its projected outline.
struct SvgView {
  int u = 0, v = 2, depth = 1;
  bool depth_towards_viewer = false;  ///< true: larger depth coordinate is nearer
  std::string title;
};
inline void write_svg(const std::string& path, const std::vector<Mesh>& meshes,
                      const std::vector<std::array<int, 3>>& colours, const Vec3<double>& box, const SvgView& view,
                      double pixels = 800) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  const double W = box[view.u], H = box[view.v];
  const double scale = pixels / std::max(W, H), margin = 20;
  const double width = W * scale + 2 * margin, height = H * scale + 2 * margin + 20;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"" << margin << "\" y=\"16\" font-family=\"sans-serif\" font-size=\"13\">" << view.title
      << "</text>\n";
  out << "<rect x=\"" << margin << "\" y=\"" << margin + 20 << "\" width=\"" << W * scale << "\" height=\"" << H * scale
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    double d = 0;
    for (const auto& p : meshes[k].vertices) d += p[view.depth];
    d /= std::max<std::size_t>(1, meshes[k].vertices.size());
    order.push_back({view.depth_towards_viewer ? d : -d, k});
  }
  std::sort(order.begin(), order.end());  // far first
  for (const auto& [d, k] : order) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : meshes[k].vertices) pts.push_back({p[view.u], p[view.v]});
    const auto h = hull_2d(pts);
    out << "<polygon fill=\"rgb(" << colours[k][0] << ',' << colours[k][1] << ',' << colours[k][2]
        << ")\" stroke=\"black\" stroke-width=\"0.4\" points=\"";
    for (const auto& q : h) out << margin + q[0] * scale << ',' << margin + 20 + (H - q[1]) * scale << ' ';
    out << "\"/>\n";
  }
  out << "</svg>\n";
}

}  // namespace phipack_examples
