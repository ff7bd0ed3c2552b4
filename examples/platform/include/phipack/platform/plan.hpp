// Stage 3 of Scheithauer 2023: from the section combinations of stage 2, the best platform of one
// geometry each, the mix at the scene's ratio, and a plan that meets every demand. The plan tries
// a number of single-type platforms for each geometry, around demand / maximum, and fills the
// rest greedily with weights: each further platform covers as much remaining demand as it can
// (weighted by the share still missing), repeated while it fits, until nothing is left. The plan
// with the fewest platforms (then the least over-production) wins.
#pragma once

#include "phipack/platform/sections.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace phipack::platform {

/// Stage 2 in both platform directions: rows along x, and rows along y.
struct Combiners {
  std::array<Combiner, 2> directions;
  explicit Combiners(const Scene& scene) : directions{make(scene)} {}

 private:
  static std::array<Combiner, 2> make(const Scene& scene) {
    Combiner x(scene, true);
    Combiner y(scene, false, &x);
    return {std::move(x), std::move(y)};
  }
};

/// A layout and the combiner (platform direction) that made it.
struct Board {
  Layout layout;
  const Combiner* owner = nullptr;
};

/// The best layout over both platform directions.
template <class Score>
Board best_layout(const Combiners& c, const std::vector<bool>& allowed, Score&& score, int max_sections = 3) {
  std::optional<Layout> best;
  const Combiner* owner = nullptr;
  double best_score = -1e300;
  for (const auto& comb : c.directions) {
    auto l = comb.best(allowed, score, max_sections);
    if (l && score(l->counts) > best_score) best_score = score(l->counts), best = l, owner = &comb;
  }
  if (!best) throw std::runtime_error("no arrangement fits: is a part larger than the platform?");
  return {*best, owner};
}

/// The most parts of geometry g on one platform (only g allowed).
inline Board single_type(const Combiners& c, const Scene& scene, int g) {
  std::vector<bool> allowed(scene.geometries.size(), false);
  allowed[std::size_t(g)] = true;
  return best_layout(c, allowed, [g](const std::vector<int>& n) { return double(n[std::size_t(g)]); });
}

/// The mix at the scene's ratios: the most complete sets (counts / ratio), then the most parts.
inline Board mix(const Combiners& c, const Scene& scene, int max_sections = 3) {
  const std::size_t G = scene.geometries.size();
  const auto score = [&](const std::vector<int>& n) {
    double m = 1e300, total = 0;
    for (std::size_t g = 0; g < G; ++g) {
      const double r = scene.geometries[g].ratio;
      if (r > 0) m = std::min(m, n[g] / r);
      total += n[g];
    }
    return m + 1e-6 * total;
  };
  return best_layout(c, std::vector<bool>(G, true), score, max_sections);
}

struct Job {
  Board board;
  int copies = 0;
};

struct Plan {
  std::vector<Job> jobs;
  int platforms = 0;
  std::vector<long> produced;  ///< per geometry
};

/// Stage 3: the plan with the fewest platforms that meets every geometry's demand. `singles[g]` is
/// single_type(c, scene, g).
inline Plan greedy_plan(const Combiners& c, const Scene& scene, const std::vector<Board>& singles,
                        int max_sections = 3) {
  const int G = int(scene.geometries.size());
  long demand_total = 0;
  for (const auto& g : scene.geometries) demand_total += g.demand;
  const auto greedy = [&](std::vector<long> remaining, std::vector<Job>& jobs) {
    for (int guard = 0; guard < 1000 && *std::max_element(remaining.begin(), remaining.end()) > 0; ++guard) {
      const auto score = [&](const std::vector<int>& n) {
        double covered = 0, excess = 0;
        for (int g = 0; g < G; ++g) {
          const double r = double(remaining[std::size_t(g)]);
          covered += std::min<double>(n[std::size_t(g)], r) * (1 + r / double(std::max(1L, demand_total)));
          excess += std::max<double>(0, n[std::size_t(g)] - r);
        }
        return covered - 1e-6 * excess;
      };
      Board b = best_layout(c, std::vector<bool>(std::size_t(G), true), score, max_sections);
      int copies = 0;
      bool fits = true;
      while (fits && *std::max_element(remaining.begin(), remaining.end()) > 0) {
        ++copies;
        for (int g = 0; g < G; ++g)
          remaining[std::size_t(g)] = std::max<long>(0, remaining[std::size_t(g)] - b.layout.counts[std::size_t(g)]);
        for (int g = 0; g < G; ++g)
          if (b.layout.counts[std::size_t(g)] > 0 && b.layout.counts[std::size_t(g)] > remaining[std::size_t(g)])
            fits = false;
      }
      jobs.push_back({b, copies});
    }
  };
  Plan best;
  best.platforms = 1 << 30;
  long over = 0;
  std::vector<int> n(std::size_t(G), 0);
  const auto enumerate = [&](auto&& self, int g) -> void {
    if (g == G) {
      std::vector<long> remaining(static_cast<std::size_t>(G), 0);
      std::vector<Job> jobs;
      for (int t = 0; t < G; ++t) {
        remaining[std::size_t(t)] = scene.geometries[std::size_t(t)].demand;
        if (n[std::size_t(t)] > 0) jobs.push_back({singles[std::size_t(t)], n[std::size_t(t)]});
      }
      for (const auto& j : jobs)
        for (int t = 0; t < G; ++t)
          remaining[std::size_t(t)] =
              std::max<long>(0, remaining[std::size_t(t)] - long(j.copies) * j.board.layout.counts[std::size_t(t)]);
      greedy(remaining, jobs);
      // The same layout twice in a plan is one row of the table with more copies.
      std::vector<Job> merged;
      for (const auto& j : jobs) {
        auto same = std::find_if(merged.begin(), merged.end(), [&](const Job& m) {
          return m.board.layout.counts == j.board.layout.counts &&
                 m.board.layout.sections.size() == j.board.layout.sections.size() &&
                 m.board.layout.rows_along_x == j.board.layout.rows_along_x &&
                 m.board.layout.swaps.size() == j.board.layout.swaps.size();
        });
        if (same != merged.end())
          same->copies += j.copies;
        else
          merged.push_back(j);
      }
      int total = 0;
      long made = 0;
      for (const auto& j : merged) {
        total += j.copies;
        for (int t = 0; t < G; ++t) made += long(j.copies) * j.board.layout.counts[std::size_t(t)];
      }
      if (total < best.platforms || (total == best.platforms && made - demand_total < over))
        best.platforms = total, over = made - demand_total, best.jobs = merged;
      return;
    }
    const auto& geo = scene.geometries[std::size_t(g)];
    const int most_single = singles[std::size_t(g)].layout.counts[std::size_t(g)];
    // Around demand / single: the fewest and most single-type platforms worth trying.
    const int most = most_single > 0 ? int((geo.demand + most_single - 1) / most_single) : 0;
    for (int k = std::max(0, most - 2); k <= most; ++k) {
      n[std::size_t(g)] = k;
      self(self, g + 1);
    }
  };
  enumerate(enumerate, 0);
  best.produced.assign(std::size_t(G), 0);
  for (const auto& j : best.jobs)
    for (int g = 0; g < G; ++g) best.produced[std::size_t(g)] += long(j.copies) * j.board.layout.counts[std::size_t(g)];
  return best;
}

/// One type per platform: ⌈d_g / single-type maximum⌉ platforms of each geometry (what a print
/// farm does without mixing; the baseline where stage 3's search is too large).
inline Plan single_type_plan(const Scene& scene, const std::vector<Board>& singles) {
  const int G = int(scene.geometries.size());
  Plan p;
  p.produced.assign(std::size_t(G), 0);
  for (int g = 0; g < G; ++g) {
    const long d = scene.geometries[std::size_t(g)].demand;
    const int most = singles[std::size_t(g)].layout.counts[std::size_t(g)];
    if (d == 0) continue;
    if (most <= 0) throw std::runtime_error(scene.geometries[std::size_t(g)].name + " does not fit on the platform");
    const int copies = int((d + most - 1) / most);
    p.jobs.push_back({singles[std::size_t(g)], copies});
    p.platforms += copies;
    p.produced[std::size_t(g)] = long(copies) * most;
  }
  return p;
}

}  // namespace phipack::platform
