// Polyhedra to pack: the five Platonic solids, and random irregular convex polyhedra for powder
// particles (the hull of random points on an ellipsoid), each centred on its centroid.
//
// Random generation depends only on the 64-bit Mersenne Twister's output (std::mt19937_64 is
// fully specified by the standard) and on our own mapping of it to directions, so a seed gives
// the same particle with every compiler and standard library.
#pragma once

#include "phipack/core/random.hpp"
#include "phipack/shapes/convex_polyhedron.hpp"

#include <cstdint>
#include <random>

namespace phipack {

enum class PlatonicSolid { tetrahedron, cube, octahedron, dodecahedron, icosahedron };

/// A Platonic solid with the given edge length, centred at the origin.
template <class S = double>
ConvexPolyhedron<S> platonic_solid(PlatonicSolid kind, S edge = S(1)) {
  detail::require_positive(edge, "edge length");
  const S phi = (S(1) + std::sqrt(S(5))) / S(2);
  std::vector<Vec3<S>> p;
  S unit_edge = S(2);
  switch (kind) {
    case PlatonicSolid::tetrahedron:
      p = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
      unit_edge = S(2) * std::sqrt(S(2));
      break;
    case PlatonicSolid::cube:
      for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      break;
    case PlatonicSolid::octahedron:
      p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      unit_edge = std::sqrt(S(2));
      break;
    case PlatonicSolid::dodecahedron:
      for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      for (int i = 0; i < 4; ++i) {
        const S a = (i & 1 ? S(1) : S(-1)) / phi, b = (i & 2 ? S(1) : S(-1)) * phi;
        p.emplace_back(0, a, b);
        p.emplace_back(a, b, 0);
        p.emplace_back(b, 0, a);
      }
      unit_edge = S(2) / phi;
      break;
    case PlatonicSolid::icosahedron:
      for (int i = 0; i < 4; ++i) {
        const S a = i & 1 ? S(1) : S(-1), b = (i & 2 ? S(1) : S(-1)) * phi;
        p.emplace_back(0, a, b);
        p.emplace_back(a, b, 0);
        p.emplace_back(b, 0, a);
      }
      break;
  }
  for (auto& v : p) v *= edge / unit_edge;
  return ConvexPolyhedron<S>::from_points(p);
}

/// Options for random irregular convex polyhedra.
template <class S = double>
struct RandomPolyhedronOptions {
  int points = 20;                    ///< points sampled on the ellipsoid (the hull may use fewer)
  Vec3<S> aspect = Vec3<S>(1, 1, 1);  ///< ellipsoid semi-axes, up to scale
  S mean_width = S(1);                ///< exact mean width of the result
};

/// Convex hull of random points on an ellipsoid (directions uniform on the sphere, then scaled by
/// the semi-axes), centred on its centroid and scaled to exactly the requested mean width.
template <class S = double>
ConvexPolyhedron<S> random_convex_polyhedron(std::mt19937_64& rng, const RandomPolyhedronOptions<S>& options = {}) {
  if (options.points < 4) throw invalid_input("phipack: a random polyhedron needs at least four points");
  detail::require_positive(options.aspect.minCoeff(), "ellipsoid semi-axis");
  detail::require_positive(options.mean_width, "mean width");
  std::vector<Vec3<S>> p;
  p.reserve(static_cast<std::size_t>(options.points));
  for (int i = 0; i < options.points; ++i) {
    const double z = 2.0 * unit_uniform(rng) - 1.0;
    const double a = 2.0 * std::numbers::pi * unit_uniform(rng);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    p.emplace_back(S(r * std::cos(a)) * options.aspect[0], S(r * std::sin(a)) * options.aspect[1],
                   S(z) * options.aspect[2]);
  }
  return ConvexPolyhedron<S>::from_points(p).centered().scaled_to_mean_width(options.mean_width);
}

template <class S = double>
ConvexPolyhedron<S> random_convex_polyhedron(std::uint64_t seed, const RandomPolyhedronOptions<S>& options = {}) {
  std::mt19937_64 rng(seed);
  return random_convex_polyhedron<S>(rng, options);
}

}  // namespace phipack
