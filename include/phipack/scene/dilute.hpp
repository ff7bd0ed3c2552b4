// Loose starts: objects on a simple cubic lattice, far enough apart that none can touch, in random
// orientations, in a periodic cell (for npt_compress) or in a walled box (for the walled
// compactions: monte_carlo_compact, piston_compress). Any scene: one shape, several, a shape set.
#pragma once

#include "phipack/core/rotation.hpp"
#include "phipack/scene/objects.hpp"
#include "phipack/scene/packing.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace phipack {

namespace detail {
/// `count` objects on the lattice of `sites` (x, y, z counts) and spacing `step`, at sites drawn at
/// random (the rest left empty), in random orientations; shape_of(k) for object k.
template <class Shape, class ShapeOf, class Region>
Packing<Shape> lattice_start(std::vector<Shape> shapes, std::size_t count, ShapeOf&& shape_of, std::uint64_t seed,
                             const std::array<std::size_t, 3>& sites, double step, Region region) {
  const std::size_t total = sites[0] * sites[1] * sites[2];
  std::vector<std::size_t> order(total);
  for (std::size_t k = 0; k < total; ++k) order[k] = k;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::sort(order.begin(), order.begin() + std::ptrdiff_t(count));
  std::vector<int> kinds(count);
  std::vector<Placement<double>> at(count);
  std::normal_distribution<double> gauss;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t s = order[k];
    at[k].translation = step * Vec3<double>(double(s % sites[0]) + 0.5, double(s / sites[0] % sites[1]) + 0.5,
                                            double(s / sites[0] / sites[1]) + 0.5);
    std::array<double, 4> g{};
    for (auto& x : g) x = gauss(rng);  // one after another: the order of a call's arguments is not fixed
    const Eigen::Quaterniond q(g[0], g[1], g[2], g[3]);
    at[k].rotation = rotation_from_quaternion(q.normalized());
    kinds[k] = int(shape_of(k));
  }
  return Packing<Shape>(std::move(shapes), std::move(kinds), std::move(at), std::move(region));
}

template <class Shape>
double lattice_step(const std::vector<Shape>& shapes, double spacing, const char* who) {
  if (shapes.empty()) throw invalid_input(std::string("phipack: ") + who + " needs a shape");
  if (!(spacing >= 1) || !std::isfinite(spacing))
    throw invalid_input(std::string("phipack: ") + who + " needs a spacing ≥ 1");
  double largest = 0;
  for (const auto& s : shapes) largest = std::max(largest, detail::radius_of(s));
  return 2 * largest * spacing;
}
}  // namespace detail

/// A dilute start for npt_compress: `count` objects, shape `shape_of(k)` of `shapes` for object
/// k, on a simple cubic lattice of spacing `spacing` × the largest bounding diameter (at least 1,
/// so no two can touch), in random orientations, the lattice sites left empty spread at random;
/// the periodic cell is the lattice's cube.
template <class Shape, class ShapeOf>
Packing<Shape> dilute_packing(std::vector<Shape> shapes, std::size_t count, ShapeOf&& shape_of, std::uint64_t seed,
                              double spacing = 1.05) {
  const double step = detail::lattice_step(shapes, spacing, "dilute_packing");
  const auto side = std::size_t(std::ceil(std::cbrt(double(count)) - 1e-9));
  return detail::lattice_start(
      std::move(shapes), count, shape_of, seed, {side, side, side}, step,
      PeriodicCell::box(Vec3<double>::Constant(step * double(std::max<std::size_t>(side, 1)))));
}

/// A loose start in a walled box for the walled compactions: the same lattice, `columns` × `columns`
/// sites across the floor (0: as many as a cube of sites needs) and as many layers as `count`
/// needs; the box is the lattice's, so every object keeps at least (spacing − 1) × its bounding
/// radius from every wall and every other object (spacing 1 may leave a ball touching a wall).
template <class Shape, class ShapeOf>
Packing<Shape> dilute_walled_packing(std::vector<Shape> shapes, std::size_t count, ShapeOf&& shape_of,
                                     std::uint64_t seed, double spacing = 1.05, std::size_t columns = 0) {
  const double step = detail::lattice_step(shapes, spacing, "dilute_walled_packing");
  const std::size_t side =
      columns > 0 ? columns : std::max<std::size_t>(1, std::size_t(std::ceil(std::cbrt(double(count)) - 1e-9)));
  const std::size_t layers = std::max<std::size_t>(1, (count + side * side - 1) / (side * side));
  const Vec3<double> box = step * Vec3<double>(double(side), double(side), double(layers));
  return detail::lattice_start(std::move(shapes), count, shape_of, seed, {side, side, layers}, step, Container{box});
}

}  // namespace phipack
