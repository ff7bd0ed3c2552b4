// Algorithm S of Duriagina 2023: g random drops of a particle (x, y and orientation random, S2–S7),
// each falling onto the pile (drop.hpp), and the lowest landings kept. The draws come from the
// caller's stream in the paper's order; the drops are independent and run side by side.
#pragma once

#include "phipack/pour/active_layer.hpp"
#include "phipack/pour/drop.hpp"
#include "phipack/pour/options.hpp"
#include "phipack/pour/pile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace phipack::pour {

/// Euler angles of a uniformly random rotation (z-x-z: cos θ2 uniform).
template <class Uniform>
Vec3<double> random_orientation(const Uniform& uniform) {
  const double a = 2 * std::numbers::pi * uniform();
  const double b = std::acos(std::clamp(2 * uniform() - 1, -1.0, 1.0));
  const double c = 2 * std::numbers::pi * uniform();
  return {a, b, c};
}

/// The lowest of the g landings first, then the next lowest, up to Options::starts of them. When
/// no landing is feasible, one particle with z = +∞.
template <class Uniform, class Parallel>
std::vector<Particle> algorithm_s(const Pile& pile, const ActiveLayer& layer, const Room& room, const Options& o,
                                  int shape, const Uniform& uniform, const Parallel& in_parallel) {
  const auto& s = pile.shape(shape);
  const double R = s.bounding_radius();
  // The draws come first, in Duriagina 2023's order; the drops are independent and run side by side.
  std::vector<Pose<double>> drops;
  Vec3<double> euler = random_orientation(uniform);                   // S2: the angles are fixed for all trials...
  for (int k = 0; k < o.trials; ++k) {                                // S3–S7
    if (k > 0 && o.turn_trials) euler = random_orientation(uniform);  // ...unless asked to draw them per trial
    const auto at0 = to_placement(Pose<double>{Vec3<double>::Zero(), euler});
    // Exact x, y ranges that keep the particle between the walls in this orientation.
    const double x0 = support_value(s, at0, Vec3<double>(-1, 0, 0));
    const double x1 = room.L - support_value(s, at0, Vec3<double>(1, 0, 0));
    const double y0 = support_value(s, at0, Vec3<double>(0, -1, 0));
    const double y1 = room.W - support_value(s, at0, Vec3<double>(0, 1, 0));
    const double below = support_value(s, at0, Vec3<double>(0, 0, -1));
    const double x = x0 + (x1 - x0) * uniform();
    const double y = y0 + (y1 - y0) * uniform();
    drops.push_back({{x, y, std::max(layer.h_max + R, std::max(below, layer.z_floor(R)))}, euler});  // above all
  }
  const Drop d{pile, layer, o.margin};
  in_parallel(drops.size(), [&](std::size_t k) {
    drops[k].translation[2] = o.drop == DropRule::lowest ? d.lowest_feasible(s, drops[k]) : d.fall(s, drops[k]);
  });
  std::vector<Pose<double>> landed;
  for (const auto& p : drops)
    if (std::isfinite(p.translation[2])) landed.push_back(p);
  // Stable, so equal heights keep the order they were drawn in.
  std::stable_sort(landed.begin(), landed.end(),
                   [](const auto& a, const auto& b) { return a.translation[2] < b.translation[2]; });
  std::vector<Particle> out;
  for (std::size_t k = 0; k < landed.size() && int(k) < o.starts; ++k)
    out.push_back(pile.make_particle(shape, landed[k]));
  if (out.empty()) {
    Particle none{shape, {}, R, 0, 0};
    none.pose.translation[2] = std::numeric_limits<double>::infinity();
    out.push_back(none);
  }
  return out;
}

}  // namespace phipack::pour
