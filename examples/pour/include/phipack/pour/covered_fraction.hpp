// The share of a box that placed convex polyhedra cover, measured on a regular lattice of points:
// the interior filling factor of a packing, away from the walls whose ordering lowers the density
// next to them (what a bulk density measured in a large vessel compares with).
//
// A point is inside a placed polyhedron when it is behind every face plane; candidates come from a
// grid of bounding spheres. The lattice has n³ cell centres, so the answer is deterministic. For
// randomly turned particles its error is about that of as many random points, √(f(1 − f)/n³):
// 5e-4 for n = 100. A face lying along the lattice planes is the worst case, off by up to about
// (surface / volume) · h / 4 of that particle's volume for lattice spacing h (tested).
#pragma once

#include <array>
#include <phipack/shapes/convex_polyhedron.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phipack::pour {

struct PlacedPolyhedron {
  const phipack::ConvexPolyhedron<double>* shape;
  phipack::Placement<double> at;
};

inline double covered_fraction(const std::vector<PlacedPolyhedron>& objects, const phipack::Vec3<double>& lo,
                               const phipack::Vec3<double>& hi, int n) {
  using phipack::Vec3;
  if (!(n > 0) || !((hi - lo).minCoeff() > 0)) throw std::invalid_argument("covered_fraction: an empty box");
  // Face planes in each object's local frame: n_f · x ≤ d_f inside.
  struct Planes {
    std::vector<Vec3<double>> normal;
    std::vector<double> offset;
  };
  std::vector<Planes> planes(objects.size());
  double largest = 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& s = *objects[i].shape;
    for (std::size_t f = 0; f < s.faces().size(); ++f) {
      planes[i].normal.push_back(s.face_normal(f));
      planes[i].offset.push_back(s.face_normal(f).dot(s.vertices()[std::size_t(s.faces()[f][0])]));
    }
    largest = std::max(largest, s.bounding_radius());
  }
  // Objects binned by centre in cells of side 2·largest radius over the box (and one cell around).
  const double cell = std::max(2 * largest, 1e-12 * (hi - lo).maxCoeff());
  const Vec3<double> origin = lo - Vec3<double>::Constant(cell);
  std::array<int, 3> dims{};
  for (int a = 0; a < 3; ++a) dims[std::size_t(a)] = int(std::ceil((hi[a] - lo[a]) / cell)) + 2;
  const std::size_t cells = std::size_t(dims[0]) * std::size_t(dims[1]) * std::size_t(dims[2]);
  std::vector<std::vector<std::size_t>> bins(cells);
  const auto index = [&](const Vec3<double>& p, int a) {
    return std::clamp(int(std::floor((p[a] - origin[a]) / cell)), 0, dims[std::size_t(a)] - 1);
  };
  const auto flat = [&](int x, int y, int z) {
    return (std::size_t(z) * std::size_t(dims[1]) + std::size_t(y)) * std::size_t(dims[0]) + std::size_t(x);
  };
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Vec3<double>& c = objects[i].at.translation;
    if (((c - lo).array() < -cell).any() || ((c - hi).array() > cell).any()) continue;  // cannot reach the box
    bins[flat(index(c, 0), index(c, 1), index(c, 2))].push_back(i);
  }
  long covered = 0;
  const Vec3<double> h = (hi - lo) / double(n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3<double> p = lo + Vec3<double>((i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]);
        const int x = index(p, 0), y = index(p, 1), z = index(p, 2);
        bool inside = false;
        for (int cz = std::max(0, z - 1); !inside && cz <= std::min(dims[2] - 1, z + 1); ++cz)
          for (int cy = std::max(0, y - 1); !inside && cy <= std::min(dims[1] - 1, y + 1); ++cy)
            for (int cx = std::max(0, x - 1); !inside && cx <= std::min(dims[0] - 1, x + 1); ++cx)
              for (const std::size_t o : bins[flat(cx, cy, cz)]) {
                const auto& at = objects[o].at;
                const Vec3<double> d = p - at.translation;
                const double r = objects[o].shape->bounding_radius();
                if (d.squaredNorm() > r * r) continue;
                const Vec3<double> local = at.rotation.transpose() * d;
                bool behind_all = true;
                for (std::size_t f = 0; behind_all && f < planes[o].offset.size(); ++f)
                  behind_all = planes[o].normal[f].dot(local) <= planes[o].offset[f];
                if (behind_all) {
                  inside = true;
                  break;
                }
              }
        covered += inside;
      }
  return double(covered) / (double(n) * double(n) * double(n));
}

}  // namespace phipack::pour
