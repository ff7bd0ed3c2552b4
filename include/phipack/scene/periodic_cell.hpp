// A periodic cell: space tiled by copies of one parallelepiped, so a packing has no walls and an
// object at p is also at each of its images p + i·a + j·b + k·c. Bulk properties of a packing —
// the density of a jammed state, its order — are measured in such a cell, because walls order
// the layers next to them (docs/compaction.md measures by how much).
//
// The lattice is a 3 × 3 matrix whose rows are the lattice vectors a, b, c, sheared or not. A
// point's fractional coordinates f are those with p = f_a·a + f_b·b + f_c·c; the cell's widths
// are the distances between its opposite faces, and no lattice vector is shorter than the least
// of them, which is what bounds how many images of an object can come near another.
#pragma once

#include "phipack/scene/close_pairs.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace phipack {

/// An image offset i·a + j·b + k·c, as the integers (i, j, k).
using ImageShift = std::array<int, 3>;

class PeriodicCell {
 public:
  /// Rows are the lattice vectors. Throws invalid_input for non-finite entries or a cell of no
  /// volume (vectors that do not span space, relative to their lengths).
  explicit PeriodicCell(const Mat3<double>& lattice) : lattice_(lattice) {
    for (int r = 0; r < 3; ++r) detail::require_finite(Vec3<double>(lattice.row(r).transpose()), "a lattice vector");
    const double det = lattice.determinant();
    const double scale = lattice.row(0).norm() * lattice.row(1).norm() * lattice.row(2).norm();
    if (!(std::abs(det) > 1e-12 * scale) || !std::isfinite(det))
      throw invalid_input("phipack: a periodic cell's lattice vectors must span space (their determinant is " +
                          std::to_string(det) + ")");
    inverse_ = lattice.inverse();
  }
  /// The box l × w × h with lattice vectors along the axes.
  static PeriodicCell box(const Vec3<double>& sides) { return PeriodicCell(Mat3<double>(sides.asDiagonal())); }

  /// Rows a, b, c.
  [[nodiscard]] const Mat3<double>& lattice() const { return lattice_; }
  [[nodiscard]] Vec3<double> vector(int k) const { return lattice_.row(k).transpose(); }
  [[nodiscard]] double volume() const { return std::abs(lattice_.determinant()); }

  /// f with p = Σ f_k · (row k).
  [[nodiscard]] Vec3<double> fractional(const Vec3<double>& p) const { return inverse_.transpose() * p; }
  [[nodiscard]] Vec3<double> cartesian(const Vec3<double>& f) const { return lattice_.transpose() * f; }
  /// p + i·a + j·b + k·c.
  [[nodiscard]] Vec3<double> image(const Vec3<double>& p, const ImageShift& s) const {
    return p + cartesian(Vec3<double>(s[0], s[1], s[2]));
  }
  /// The image of p in the cell's own parallelepiped (fractional coordinates in [0, 1)), and
  /// the shift that takes p there.
  [[nodiscard]] std::pair<Vec3<double>, ImageShift> wrapped(const Vec3<double>& p) const {
    const Vec3<double> f = fractional(p);
    ImageShift s{};
    for (int k = 0; k < 3; ++k) s[std::size_t(k)] = -int(std::floor(f[k]));
    return {image(p, s), s};
  }
  /// The distance between the two faces of the cell that are spanned by the other two vectors:
  /// V / |b × c| for a, and so on.
  [[nodiscard]] Vec3<double> widths() const {
    const double v = volume();
    Vec3<double> w;
    for (int k = 0; k < 3; ++k) w[k] = v / vector((k + 1) % 3).cross(vector((k + 2) % 3)).norm();
    return w;
  }

  /// f(shift, d + shift) for every image shift whose offset d + i·a + j·b + k·c is at most
  /// `reach` long: every image of a point at offset d (from another) within reach of it.
  template <class F>
  void for_each_image(const Vec3<double>& d, double reach, F&& f) const {
    // An offset of length at most reach has a fractional coordinate of at most reach / width.
    const Vec3<double> fd = fractional(d), w = widths();
    std::array<int, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
      lo[std::size_t(k)] = int(std::ceil(-fd[k] - reach / w[k]));
      hi[std::size_t(k)] = int(std::floor(-fd[k] + reach / w[k]));
    }
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k) {
          const ImageShift s{i, j, k};
          const Vec3<double> x = image(d, s);
          if (x.squaredNorm() <= reach * reach) f(s, x);
        }
  }

 private:
  Mat3<double> lattice_;
  Mat3<double> inverse_;
};

/// A pair of objects in a periodic cell: j's image by `shift` comes near i.
struct ImagePair {
  int i, j;
  ImageShift shift;
  auto operator<=>(const ImagePair&) const = default;
};

/// Every pair of spheres (centres[i], radii[i]) in the cell, with every image of j whose gap to
/// i is at most `reach`: i < j, or i == j with a non-zero shift whose first non-zero entry is
/// positive (an object near its own image). Each pair of images is listed once, sorted.
inline std::vector<ImagePair> periodic_close_pairs(const PeriodicCell& cell, const std::vector<Vec3<double>>& centres,
                                                   const std::vector<double>& radii, double reach) {
  if (centres.size() != radii.size()) throw invalid_input("phipack: periodic_close_pairs needs one radius per centre");
  if (!std::isfinite(reach)) throw invalid_input("phipack: the reach of periodic_close_pairs must be finite");
  const std::size_t n = centres.size();
  double largest = 0;
  for (double r : radii) largest = std::max(largest, r);
  const double cut = std::max(0.0, 2 * largest + reach);
  // The objects wrapped into the cell, and beside them every image within `cut` of the cell,
  // as plain spheres for close_pairs; a pair of which one is in the cell is a pair of images.
  std::vector<Vec3<double>> points;
  std::vector<double> point_radius;
  std::vector<std::pair<int, ImageShift>> source;  // object, and its shift from the given centre
  const Vec3<double> w = cell.widths();
  std::array<int, 3> layers{};
  for (int k = 0; k < 3; ++k) layers[std::size_t(k)] = int(std::ceil(cut / w[k]));
  std::vector<char> inside;
  for (std::size_t i = 0; i < n; ++i) {
    detail::require_finite(centres[i], "centre in periodic_close_pairs");
    const auto [home, to_home] = cell.wrapped(centres[i]);
    const Vec3<double> f = cell.fractional(home);
    for (int a = -layers[0]; a <= layers[0]; ++a)
      for (int b = -layers[1]; b <= layers[1]; ++b)
        for (int c = -layers[2]; c <= layers[2]; ++c) {
          const Vec3<double> g = f + Vec3<double>(a, b, c);
          bool near = true;
          for (int k = 0; k < 3; ++k) near = near && g[k] >= -cut / w[k] && g[k] <= 1 + cut / w[k];
          if (!near) continue;
          points.push_back(cell.image(home, {a, b, c}));
          point_radius.push_back(radii[i]);
          source.push_back({int(i), {to_home[0] + a, to_home[1] + b, to_home[2] + c}});
          inside.push_back(a == 0 && b == 0 && c == 0);
        }
  }
  std::vector<ImagePair> out;
  for (const auto& [p, q] : close_pairs(points, point_radius, reach)) {
    if (!inside[std::size_t(p)] && !inside[std::size_t(q)]) continue;
    const auto& [i, si] = source[std::size_t(p)];
    const auto& [j, sj] = source[std::size_t(q)];
    ImagePair e{i, j, {sj[0] - si[0], sj[1] - si[1], sj[2] - si[2]}};
    const auto negate = [](ImageShift s) { return ImageShift{-s[0], -s[1], -s[2]}; };
    if (e.i > e.j) e = {e.j, e.i, negate(e.shift)};
    if (e.i == e.j && e.shift < ImageShift{0, 0, 0}) e.shift = negate(e.shift);
    if (e.i == e.j && e.shift == ImageShift{0, 0, 0}) continue;
    out.push_back(e);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace phipack
