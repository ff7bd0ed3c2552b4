// The baseline of Scheithauer 2023 (Figures 3–6): the bounding-box arrangement of today's
// tools, each part's axis-aligned footprint on a grid, ρ between boxes and from the platform's
// edge (with that edge rule CG1 gives the paper's 25 × 15 = 375).
#pragma once

#include "phipack/platform/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace phipack::platform {

/// The bounding-box arrangement of today's tools (Scheithauer 2023, Figures 3–6): each part's axis-aligned
/// box (its footprint) on a grid, ρ between boxes and ρ from the platform's edge (with that edge
/// rule CG1 gives the paper's 25 × 15 = 375).
inline int boxes_per_platform(const Scene& scene, const Oriented& o, bool swap_sides) {
  const double w = o.low[0] + o.high[0], d = o.low[1] + o.high[1];
  const double X = swap_sides ? scene.y : scene.x, Y = swap_sides ? scene.x : scene.y;
  if (w > X || d > Y) return 0;
  return int(std::floor((X - scene.rho) / (w + scene.rho) + 1e-12)) *
         int(std::floor((Y - scene.rho) / (d + scene.rho) + 1e-12));
}

/// The most parts of geometry g per platform with bounding boxes (either orientation, either side).
inline int boxes_single_type(const Scene& scene, int g) {
  int best = 0;
  for (bool across : {false, true}) {
    const auto o = orient(scene, g, across);
    for (bool swap : {false, true}) best = std::max(best, boxes_per_platform(scene, o, swap));
  }
  return best;
}

/// The baseline's mix: strips of box rows, one geometry per strip, on the better side; the count
/// of the scarcest geometry (of those with a ratio above 0).
inline int boxes_mix(const Scene& scene) {
  const int G = int(scene.geometries.size());
  int box_mix = 0;
  for (bool swap : {false, true}) {
    const double X = swap ? scene.y : scene.x, Y = swap ? scene.x : scene.y;
    std::vector<int> per_row(static_cast<std::size_t>(G), 0);
    std::vector<double> depth(static_cast<std::size_t>(G), 0.0);
    for (int g = 0; g < G; ++g) {
      const auto o = orient(scene, g, false);
      per_row[std::size_t(g)] = int(std::floor((X - scene.rho) / (o.low[0] + o.high[0] + scene.rho)));
      depth[std::size_t(g)] = o.low[1] + o.high[1] + scene.rho;
    }
    std::vector<int> rows(std::size_t(G), 0);
    const auto rec = [&](auto&& self, int g, double used) -> void {
      if (g == G) {
        int m = 1 << 30;
        for (int t = 0; t < G; ++t)
          if (scene.geometries[std::size_t(t)].ratio > 0)
            m = std::min(m, rows[std::size_t(t)] * per_row[std::size_t(t)]);
        box_mix = std::max(box_mix, m);
        return;
      }
      for (int r = 0; used + r * depth[std::size_t(g)] <= Y - scene.rho + 1e-9; ++r) {
        rows[std::size_t(g)] = r;
        self(self, g + 1, used + r * depth[std::size_t(g)]);
      }
    };
    rec(rec, 0, 0);
  }
  return box_mix;
}

}  // namespace phipack::platform
