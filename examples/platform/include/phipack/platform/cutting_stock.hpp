// The plan as a cutting-stock problem (Gilmore–Gomory): columns are platform layouts, the master
// LP covers every demand with the fewest platforms,
//
//   minimise Σ_p x_p  subject to  Σ_p n_gp x_p ≥ d_g for every geometry g,  x ≥ 0,
//
// and a new column is the layout that the duals π_g of the demand rows value most, found by
// stage 2's own search with the score Σ_g π_g n_g (the pricing problem). When no layout is worth
// more than one platform, the LP is solved over all layouts stage 2 can make: ⌈z_LP⌉ is then a
// lower bound on the platforms of any plan made of such layouts, printed beside the plan so that
// the gap to optimal is visible. The integer plan rounds the LP down and covers what is left
// greedily with the generated columns.
#pragma once

#include "phipack/platform/plan.hpp"

#include <phipack/lp/linear_program.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phipack::platform {

struct CuttingStock {
  std::vector<Board> columns;  ///< the layouts generated
  std::vector<double> x;       ///< the LP's copies of each
  double lp_platforms = 0;     ///< z_LP
  int lower_bound = 0;         ///< ⌈z_LP − 1e-9⌉: no plan of stage 2's layouts needs fewer
  bool proven = false;         ///< the pricing found no improving layout (else the bound is not proven)
  int iterations = 0;
  Plan plan;  ///< the LP rounded down, the rest covered greedily
};

/// Column generation from the single-type layouts (and `start`, if any) until no layout improves
/// the LP, or `max_columns` layouts.
template <lp::LinearProgramSolver Solver>
CuttingStock cutting_stock(const Combiners& c, const Scene& scene, const std::vector<Board>& start, Solver&& solve,
                           int max_sections = 3, int max_columns = 200) {
  const int G = int(scene.geometries.size());
  CuttingStock out;
  for (const auto& b : start) out.columns.push_back(b);
  lp::LpSolution solution;
  while (true) {
    lp::LinearProgram master;
    for (std::size_t p = 0; p < out.columns.size(); ++p) master.add_column(1, 0, lp::infinity);
    for (int g = 0; g < G; ++g) {
      const int row = master.add_row(double(scene.geometries[std::size_t(g)].demand), lp::infinity);
      for (std::size_t p = 0; p < out.columns.size(); ++p)
        if (out.columns[p].layout.counts[std::size_t(g)] > 0)
          master.add_entry(row, int(p), double(out.columns[p].layout.counts[std::size_t(g)]));
    }
    solution = solve(master);
    ++out.iterations;
    if (solution.status != lp::LpStatus::optimal)
      throw std::runtime_error(std::string("the cutting-stock LP is ") + lp::to_string(solution.status) +
                               ": a geometry that no layout holds?");
    const std::vector<double>& pi = solution.duals;
    const auto value = [&](const std::vector<int>& n) {
      double v = 0;
      for (int g = 0; g < G; ++g) v += std::max(0.0, pi[std::size_t(g)]) * n[std::size_t(g)];
      return v;
    };
    if (int(out.columns.size()) >= max_columns) break;
    Board next = best_layout(c, std::vector<bool>(std::size_t(G), true), value, max_sections);
    // The reduced cost of the new column is 1 − Σ π_g n_g: no layout below zero, no better LP.
    if (value(next.layout.counts) <= 1 + 1e-9) {
      out.proven = true;
      break;
    }
    const bool known = std::any_of(out.columns.begin(), out.columns.end(),
                                   [&](const Board& b) { return b.layout.counts == next.layout.counts; });
    if (known) {  // round-off: the same layout again
      out.proven = true;
      break;
    }
    out.columns.push_back(next);
  }
  out.x = solution.x;
  out.lp_platforms = solution.objective;
  out.lower_bound = int(std::ceil(solution.objective - 1e-9));

  // The integer plan: ⌊x⌋ copies of each column, then the column covering most of what is left,
  // repeated.
  std::vector<long> remaining(static_cast<std::size_t>(G), 0L);
  for (int g = 0; g < G; ++g) remaining[std::size_t(g)] = scene.geometries[std::size_t(g)].demand;
  const auto take = [&](std::size_t p, int copies) {
    if (copies <= 0) return;
    auto same = std::find_if(out.plan.jobs.begin(), out.plan.jobs.end(),
                             [&](const Job& j) { return j.board.layout.counts == out.columns[p].layout.counts; });
    if (same != out.plan.jobs.end())
      same->copies += copies;
    else
      out.plan.jobs.push_back({out.columns[p], copies});
    for (int g = 0; g < G; ++g)
      remaining[std::size_t(g)] =
          std::max<long>(0, remaining[std::size_t(g)] - long(copies) * out.columns[p].layout.counts[std::size_t(g)]);
  };
  for (std::size_t p = 0; p < out.columns.size(); ++p) take(p, int(std::floor(out.x[p] + 1e-9)));
  while (*std::max_element(remaining.begin(), remaining.end()) > 0) {
    std::size_t best = 0;
    long best_cover = -1;
    for (std::size_t p = 0; p < out.columns.size(); ++p) {
      long cover = 0;
      for (int g = 0; g < G; ++g)
        cover += std::min<long>(remaining[std::size_t(g)], out.columns[p].layout.counts[std::size_t(g)]);
      if (cover > best_cover) best_cover = cover, best = p;
    }
    if (best_cover <= 0) throw std::runtime_error("no layout covers the demand left");
    take(best, 1);
  }
  out.plan.produced.assign(std::size_t(G), 0);
  for (const auto& j : out.plan.jobs) {
    out.plan.platforms += j.copies;
    for (int g = 0; g < G; ++g)
      out.plan.produced[std::size_t(g)] += long(j.copies) * j.board.layout.counts[std::size_t(g)];
  }
  return out;
}

}  // namespace phipack::platform
