// The plan as a cutting-stock problem (Gilmore–Gomory): columns are platform layouts, the master
// LP covers every demand with the fewest platforms,
//
//   minimise Σ_p x_p  subject to  Σ_p n_gp x_p ≥ d_g for every geometry g,  x ≥ 0,
//
// and a new column is the layout that the duals π_g of the demand rows value most (the pricing
// problem): the two-level dynamic programme of pricing.hpp with the score Σ_g π_g n_g and, where
// there are few kinds, stage 2's exhaustive search as well. When no layout is worth more than one
// platform, the LP is solved over all layouts the pricing searches: ⌈z_LP⌉ is then a lower bound
// on the platforms of any plan made of such layouts, printed beside the plan so that the gap to
// optimal is visible. The integer plan is the fewest platforms of: the LP rounded down with the
// rest covered greedily; a residual plan (the LP rounded down, column generation again for what
// is left); one type per platform while one fills with the leftovers stacked by first fit; and,
// when an integer solver is given, the integer program over every column the others generated.
#pragma once

#include "phipack/platform/plan.hpp"
#include "phipack/platform/pricing.hpp"

#include <phipack/lp/linear_program.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

namespace phipack::platform {

struct CuttingStockOptions {
  PricingOptions pricing;
  /// Also price with stage 2's exhaustive search (sequences of up to `max_sections` kinds) when a
  /// platform direction has at most this many kinds; its layouts then fall under the bound too.
  int exhaustive_kinds = 8;
  int max_sections = 3;
  int max_columns = 400;
  int capped_rounds = 4;  ///< the residual plan's capped pricings per step
};

struct CuttingStock {
  std::vector<Board> columns;  ///< the layouts generated
  std::vector<double> x;       ///< the first LP's copies of each column (of the columns it had)
  double lp_platforms = 0;     ///< z_LP
  int lower_bound = 0;         ///< ⌈z_LP − 1e-9⌉: no plan of stage 2's layouts needs fewer
  bool proven = false;         ///< the pricing found no improving layout (else the bound is not proven)
  int iterations = 0;
  Plan plan;                    ///< the fewest platforms of the plans below
  int rounded_platforms = 0;    ///< the LP rounded down, the rest covered greedily
  int residual_platforms = 0;   ///< the LP rounded down, the rest planned by column generation again
  int leftover_platforms = 0;   ///< one type per platform while one fills, the leftovers stacked (first fit)
  int integer_platforms = 0;    ///< the integer program over the columns (0: not solved)
  bool integer_proven = false;  ///< the integer program over all columns for the whole demand was solved to optimality
};

namespace detail {
/// The cutting-stock master: minimise Σ_p x_p subject to Σ_p n_gp x_p ≥ d_g, x ≥ 0 (whole if
/// `integer`).
inline lp::LinearProgram cover_program(const std::vector<Board>& columns, const std::vector<long>& d, bool integer) {
  lp::LinearProgram master;
  for (std::size_t p = 0; p < columns.size(); ++p) {
    const int x = master.add_column(1, 0, lp::infinity);
    if (integer) master.set_integer(x);
  }
  for (std::size_t g = 0; g < d.size(); ++g) {
    const int row = master.add_row(double(d[g]), lp::infinity);
    for (std::size_t p = 0; p < columns.size(); ++p)
      if (columns[p].layout.counts[g] > 0) master.add_entry(row, int(p), double(columns[p].layout.counts[g]));
  }
  return master;
}

/// Adds `copies` of a layout to a plan (one job per distinct layout) and takes what they make
/// off the demand left.
inline void take_copies(Plan& plan, const Board& board, int copies, std::vector<long>& left) {
  if (copies <= 0) return;
  auto same = std::find_if(plan.jobs.begin(), plan.jobs.end(),
                           [&](const Job& j) { return j.board.layout.counts == board.layout.counts; });
  if (same != plan.jobs.end())
    same->copies += copies;
  else
    plan.jobs.push_back({board, copies});
  for (std::size_t g = 0; g < left.size(); ++g)
    left[g] = std::max<long>(0, left[g] - long(copies) * board.layout.counts[g]);
}

/// Appends a layout to the columns unless one with the same counts is there; true if appended.
inline bool add_column(std::vector<Board>& columns, const Board& board) {
  if (std::any_of(columns.begin(), columns.end(),
                  [&](const Board& b) { return b.layout.counts == board.layout.counts; }))
    return false;
  columns.push_back(board);
  return true;
}
}  // namespace detail

namespace detail {
/// A section of a leftover stack: `rows` rows of kind `kind`, `depth` deep across the rows.
struct StackItem {
  int kind, rows;
  double depth;
};

/// The first-row positions of a stack of sections, or an empty vector when it does not fit the
/// platform's depth (the gaps depend on the neighbours).
inline std::vector<double> stack_positions(const Combiner& comb, const std::vector<StackItem>& stack) {
  const auto& kinds = comb.kinds();
  std::vector<double> y;
  for (std::size_t j = 0; j < stack.size(); ++j) {
    const auto& k = kinds[std::size_t(stack[j].kind)];
    y.push_back(j == 0 ? k.o.low[1]
                       : y.back() + (stack[j - 1].rows - 1) * kinds[std::size_t(stack[j - 1].kind)].lattice.s +
                             comb.gap(stack[j - 1].kind, stack[j].kind));
  }
  const auto& last = kinds[std::size_t(stack.back().kind)];
  if (y.back() + (stack.back().rows - 1) * last.lattice.s + last.o.high[1] > comb.depth() + 1e-12) y.clear();
  return y;
}

/// Each geometry's leftover as the shallowest section (of its kinds, rows along the platform
/// side) that holds it, or the fullest one, repeated while some is left; deepest first. Empty
/// when a geometry fits in no section.
inline std::vector<StackItem> leftover_sections(const Combiner& comb, const std::vector<std::vector<int>>& counts,
                                                int G, std::vector<long> rest) {
  const auto& kinds = comb.kinds();
  std::vector<StackItem> items;
  for (int guard = 0; guard < 100 && *std::max_element(rest.begin(), rest.end()) > 0; ++guard) {
    for (int g = 0; g < G; ++g) {
      if (rest[std::size_t(g)] <= 0) continue;
      StackItem pick{-1, 0, 1e300};
      StackItem most{-1, 0, 0};
      int most_n = 0;
      for (int k = 0; k < int(kinds.size()); ++k) {
        if (kinds[std::size_t(k)].o.geometry != g) continue;
        for (int r = 1; r <= comb.max_rows(k); ++r) {
          const int n = counts[std::size_t(k)][std::size_t(r)];
          const double d = (r - 1) * kinds[std::size_t(k)].lattice.s + kinds[std::size_t(k)].o.low[1] +
                           kinds[std::size_t(k)].o.high[1];
          if (n >= rest[std::size_t(g)] && d < pick.depth) pick = {k, r, d};
          if (n > most_n) most_n = n, most = {k, r, d};
        }
      }
      if (pick.kind < 0) pick = most;
      if (pick.kind < 0) return {};
      items.push_back(pick);
      rest[std::size_t(g)] -= counts[std::size_t(pick.kind)][std::size_t(pick.rows)];
    }
  }
  std::sort(items.begin(), items.end(), [](const StackItem& a, const StackItem& b) { return a.depth > b.depth; });
  return items;
}

/// First fit decreasing of the sections into stacks (platforms): each tried at every place in
/// every open stack. With `split`, a section that fits nowhere gives as many rows as fit to an
/// open stack and the rest is placed again (whole if it fits, else split further, else in a new
/// stack).
inline std::vector<std::vector<StackItem>> stack_sections(const Combiner& comb,
                                                          const std::vector<std::vector<int>>& counts,
                                                          const std::vector<StackItem>& items,
                                                          const std::vector<long>& left, bool split) {
  const auto& kinds = comb.kinds();
  std::vector<std::vector<StackItem>> bins;
  const auto fits_whole = [&](const StackItem& item) {
    for (auto& bin : bins)
      for (std::size_t at = 0; at <= bin.size(); ++at) {
        auto trial = bin;
        trial.insert(trial.begin() + std::ptrdiff_t(at), item);
        if (!stack_positions(comb, trial).empty()) {
          bin = std::move(trial);
          return true;
        }
      }
    return false;
  };
  for (const StackItem& whole : items) {
    if (fits_whole(whole)) continue;
    if (!split) {
      bins.push_back({whole});
      continue;
    }
    const int g = kinds[std::size_t(whole.kind)].o.geometry;
    long need = std::min<long>(counts[std::size_t(whole.kind)][std::size_t(whole.rows)], left[std::size_t(g)]);
    StackItem item = whole;
    for (int guard = 0; guard < 100 && need > 0; ++guard) {
      if (fits_whole(item)) break;
      int best_rows = 0;
      std::size_t best_bin = 0, best_at = 0;
      for (std::size_t b = 0; b < bins.size(); ++b)
        for (std::size_t at = 0; at <= bins[b].size(); ++at)
          for (int r = item.rows - 1; r > best_rows; --r) {
            auto trial = bins[b];
            trial.insert(trial.begin() + std::ptrdiff_t(at), StackItem{item.kind, r, 0});
            if (!stack_positions(comb, trial).empty()) {
              best_rows = r, best_bin = b, best_at = at;
              break;
            }
          }
      if (best_rows == 0) {
        bins.push_back({item});
        break;
      }
      bins[best_bin].insert(bins[best_bin].begin() + std::ptrdiff_t(best_at), StackItem{item.kind, best_rows, 0});
      need -= counts[std::size_t(item.kind)][std::size_t(best_rows)];
      if (need <= 0) break;
      // The shallowest section of the same kind holding what is still needed.
      int r = 1;
      while (r < comb.max_rows(item.kind) && counts[std::size_t(item.kind)][std::size_t(r)] < need) ++r;
      item.rows = r;
    }
  }
  return bins;
}
}  // namespace detail

/// The leftovers of a plan packed into mixed platforms by first fit decreasing: each geometry's
/// leftover becomes the shallowest section (of its kinds, rows along the platform side) that
/// holds it, and the sections are stacked into as few platforms as fit, each tried at every place
/// in every open platform (the gaps depend on the neighbours); with `split`, a section that fits
/// nowhere gives as many rows as fit to an open platform and the rest is placed again. Both
/// platform directions are tried; the fewer platforms win.
inline std::vector<Board> leftover_layouts(const Combiners& c, const Scene& scene, const std::vector<long>& left,
                                           bool split = true) {
  const int G = int(scene.geometries.size());
  std::vector<Board> best;
  for (const auto& comb : c.directions) {
    const auto counts = comb.counts_for(comb.width());
    const auto items = detail::leftover_sections(comb, counts, G, left);
    if (items.empty() && *std::max_element(left.begin(), left.end()) > 0) return {};  // fits in no section
    std::vector<Board> boards;
    for (const auto& bin : detail::stack_sections(comb, counts, items, left, split)) {
      const auto y = detail::stack_positions(comb, bin);
      if (y.empty()) return {};  // a single section deeper than the platform: cannot happen
      Layout l;
      l.rows_along_x = comb.rows_along_x();
      l.counts.assign(std::size_t(G), 0);
      for (std::size_t j = 0; j < bin.size(); ++j) {
        l.sections.push_back({bin[j].kind, bin[j].rows, y[j]});
        l.counts[std::size_t(comb.kinds()[std::size_t(bin[j].kind)].o.geometry)] +=
            counts[std::size_t(bin[j].kind)][std::size_t(bin[j].rows)];
      }
      boards.push_back({l, &comb});
    }
    if (best.empty() || boards.size() < best.size()) best = std::move(boards);
  }
  return best;
}

namespace detail {
/// A plan's platforms and what it produces of each geometry, from its jobs.
inline void count_plan(Plan& p, int G) {
  p.platforms = 0;
  p.produced.assign(std::size_t(G), 0);
  for (const auto& j : p.jobs) {
    p.platforms += j.copies;
    for (int g = 0; g < G; ++g) p.produced[std::size_t(g)] += long(j.copies) * j.board.layout.counts[std::size_t(g)];
  }
}

inline bool covers(const Plan& p, const std::vector<long>& demand) {
  for (std::size_t g = 0; g < demand.size(); ++g)
    if (p.produced[g] < demand[g]) return false;
  return true;
}

/// Column generation for the demands d: the master LP over the columns, then the layouts its
/// duals π value most (pricing, one per platform direction) as new columns, until none is worth
/// more than a platform (reduced cost 1 − Σ π_g n_g ≥ 0) or there are max_columns. Returns the
/// last LP's solution and whether the pricing proved it optimal.
template <class Solver>
std::pair<lp::LpSolution, bool> generate_columns(const Combiners& c, const Scene& scene, const std::vector<long>& d,
                                                 Solver& solve, const CuttingStockOptions& options, CuttingStock& out) {
  const int G = int(scene.geometries.size());
  while (true) {
    lp::LpSolution solution = solve(cover_program(out.columns, d, false));
    ++out.iterations;
    if (solution.status != lp::LpStatus::optimal)
      throw std::runtime_error(std::string("the cutting-stock LP is ") + lp::to_string(solution.status) +
                               ": a geometry that no layout holds?");
    if (int(out.columns.size()) >= options.max_columns) return {solution, false};
    std::vector<double> weights(static_cast<std::size_t>(G), 0.0);
    for (int g = 0; g < G; ++g) weights[std::size_t(g)] = std::max(0.0, solution.duals[std::size_t(g)]);
    const auto value = [&](const std::vector<int>& n) {
      double v = 0;
      for (int g = 0; g < G; ++g) v += weights[std::size_t(g)] * n[std::size_t(g)];
      return v;
    };
    bool added = false;
    double best = 0;
    for (const auto& comb : c.directions) {
      auto [layout, v] = best_linear_layout(comb, weights, scene.rho, options.pricing);
      Board next{layout, &comb};
      if (int(comb.kinds().size()) <= options.exhaustive_kinds) {
        auto l = comb.best(std::vector<bool>(std::size_t(G), true), value, options.max_sections);
        if (l && value(l->counts) > value(next.layout.counts) + 1e-9) next = {*l, &comb};
      }
      best = std::max(best, value(next.layout.counts));
      if (value(next.layout.counts) <= 1 + 1e-9) continue;
      // The same layout again is round-off, not a new column.
      if (add_column(out.columns, next)) added = true;
    }
    if (!added) return {solution, best <= 1 + 1e-6};
  }
}

/// ⌊x⌋ copies of each column, then the column covering most of what is left, repeated.
inline Plan rounded_plan(const CuttingStock& out, const std::vector<long>& demand) {
  const std::size_t G = demand.size();
  Plan plan;
  std::vector<long> remaining = demand;
  for (std::size_t p = 0; p < out.columns.size(); ++p)
    take_copies(plan, out.columns[p], int(std::floor(out.x[p] + 1e-9)), remaining);
  while (*std::max_element(remaining.begin(), remaining.end()) > 0) {
    std::size_t best = 0;
    long best_cover = -1;
    for (std::size_t p = 0; p < out.columns.size(); ++p) {
      long cover = 0;
      for (std::size_t g = 0; g < G; ++g) cover += std::min<long>(remaining[g], out.columns[p].layout.counts[g]);
      if (cover > best_cover) best_cover = cover, best = p;
    }
    if (best_cover <= 0) throw std::runtime_error("no layout covers the demand left");
    take_copies(plan, out.columns[best], 1, remaining);
  }
  count_plan(plan, int(G));
  return plan;
}

/// One type per platform while a platform fills, the leftovers stacked into mixed platforms
/// (which join the columns).
inline Plan one_type_then_leftovers(const Combiners& c, const Scene& scene, const std::vector<long>& demand,
                                    CuttingStock& out) {
  const int G = int(demand.size());
  Plan p;
  std::vector<long> left = demand;
  for (int g = 0; g < G; ++g) {
    const Board* single = nullptr;
    for (const auto& b : out.columns) {
      bool only = true;
      for (int t = 0; t < G; ++t) only = only && (t == g || b.layout.counts[std::size_t(t)] == 0);
      if (only && (single == nullptr || b.layout.counts[std::size_t(g)] > single->layout.counts[std::size_t(g)]))
        single = &b;
    }
    if (single == nullptr || single->layout.counts[std::size_t(g)] == 0) continue;
    const long copies = left[std::size_t(g)] / single->layout.counts[std::size_t(g)];
    if (copies > 0) p.jobs.push_back({*single, int(copies)});
    left[std::size_t(g)] -= copies * single->layout.counts[std::size_t(g)];
  }
  for (const auto& b : leftover_layouts(c, scene, left)) {
    p.jobs.push_back({b, 1});
    add_column(out.columns, b);
  }
  count_plan(p, G);
  return p;
}

/// A layout priced by the duals w may hold more of a geometry than is left: its weight is scaled
/// down by the share used and the layout priced again, up to capped_rounds times; every layout
/// joins the columns.
inline void add_capped_columns(const Combiners& c, const Scene& scene, std::vector<double> w,
                               const std::vector<long>& left, const CuttingStockOptions& options, CuttingStock& out) {
  for (int round = 0; round < options.capped_rounds; ++round) {
    Board b = best_linear(c, w, scene.rho, options.pricing);
    bool over = false;
    for (std::size_t g = 0; g < left.size(); ++g) {
      const long n = b.layout.counts[g];
      if (n > left[g]) over = true, w[g] *= double(left[g]) / double(n);
    }
    add_column(out.columns, b);
    if (!over) break;
  }
}

/// The residual plan's columns of one step: ⌊x⌋ copies of the LP's columns, or, when every x is
/// below one, one copy of the column that covers the most of what is left (valued by the duals).
inline std::vector<std::pair<std::size_t, int>> residual_picks(const lp::LpSolution& sol, const CuttingStock& out,
                                                               const std::vector<long>& left) {
  std::vector<std::pair<std::size_t, int>> picks;
  for (std::size_t q = 0; q < sol.x.size(); ++q) {
    const int copies = int(std::floor(sol.x[q] + 1e-9));
    if (copies > 0) picks.push_back({q, copies});
  }
  if (!picks.empty()) return picks;
  std::size_t best = 0;
  double best_cover = -1;
  for (std::size_t q = 0; q < out.columns.size(); ++q) {
    double cover = 0;
    for (std::size_t g = 0; g < left.size(); ++g)
      cover += std::max(0.0, sol.duals[g]) * double(std::min<long>(left[g], out.columns[q].layout.counts[g]));
    if (cover > best_cover) best_cover = cover, best = q;
  }
  return {{best, 1}};
}

/// The residual plan: the picks of the LP for the demand left, then column generation again for
/// what is still left, until none is; after every step the demand left stacked as leftovers is
/// tried as well (the small remainders that the LP spreads over many columns fit a few mixed
/// platforms exactly). Nothing when neither covers the demand.
template <class Solver>
std::optional<Plan> residual_plan(const Combiners& c, const Scene& scene, const std::vector<long>& demand,
                                  Solver& solve, const CuttingStockOptions& options, CuttingStock& out) {
  const int G = int(demand.size());
  Plan p;
  std::vector<long> left = demand;
  const auto any_left = [&] { return *std::max_element(left.begin(), left.end()) > 0; };
  std::optional<Plan> stacked;  // the fewest platforms of "the plan so far, the rest stacked"
  for (int guard = 0; guard < 1000 && any_left(); ++guard) {
    if (guard > 0) {
      Plan q = p;
      std::vector<long> rest = left;
      for (const auto& b : leftover_layouts(c, scene, left)) {
        take_copies(q, b, 1, rest);
        add_column(out.columns, b);
      }
      count_plan(q, G);
      if (*std::max_element(rest.begin(), rest.end()) <= 0 && (!stacked || q.platforms < stacked->platforms))
        stacked = std::move(q);
    }
    const lp::LpSolution sol = generate_columns(c, scene, left, solve, options, out).first;
    std::vector<double> w(static_cast<std::size_t>(G), 0.0);
    for (int g = 0; g < G; ++g)
      w[std::size_t(g)] = left[std::size_t(g)] > 0 ? std::max(0.0, sol.duals[std::size_t(g)]) : 0;
    add_capped_columns(c, scene, w, left, options, out);
    for (const auto& [q, copies] : residual_picks(sol, out, left)) take_copies(p, out.columns[q], copies, left);
  }
  count_plan(p, G);
  const bool covered = !any_left();
  if (stacked && (!covered || stacked->platforms < p.platforms)) return stacked;
  if (covered) return p;
  return std::nullopt;
}

/// The integer program over every column generated: the fewest platforms covering the demand,
/// asked for fewer than the best plan so far (a cut-off that prunes most of the search: proving
/// that no such plan exists is then proving the best plan optimal over the columns). The plan and
/// whether it is proven optimal; nothing when the solver gave no plan that covers the demand.
template <class IntegerSolver>
std::optional<std::pair<Plan, bool>> integer_plan(const std::vector<long>& demand, IntegerSolver& integer,
                                                  const CuttingStock& out) {
  lp::LinearProgram program = cover_program(out.columns, demand, true);
  const int fewer = program.add_row(-lp::infinity, double(out.plan.platforms - 1));
  for (std::size_t q = 0; q < out.columns.size(); ++q) program.add_entry(fewer, int(q), 1);
  const lp::LpSolution solved = integer(program);
  if (solved.status == lp::LpStatus::infeasible) return std::pair{out.plan, true};
  if (solved.status != lp::LpStatus::optimal && solved.status != lp::LpStatus::feasible) return std::nullopt;
  Plan plan;
  for (std::size_t q = 0; q < out.columns.size(); ++q) {
    const int copies = int(std::lround(solved.x[q]));
    if (copies > 0) plan.jobs.push_back({out.columns[q], copies});
  }
  count_plan(plan, int(demand.size()));
  if (!covers(plan, demand)) return std::nullopt;
  return std::pair{plan, solved.status == lp::LpStatus::optimal};
}
}  // namespace detail

/// Column generation from `start` (the single-type layouts, say) until no layout improves the LP,
/// or `max_columns` layouts; then the integer plan. `integer` is an integer-program solver
/// (LinearProgramSolver honouring set_integer), or nullptr_t for the rounded plan alone.
template <lp::LinearProgramSolver Solver, class IntegerSolver = std::nullptr_t>
CuttingStock cutting_stock(const Combiners& c, const Scene& scene, const std::vector<Board>& start, Solver&& solve,
                           const CuttingStockOptions& options = {}, IntegerSolver&& integer = nullptr) {
  const int G = int(scene.geometries.size());
  CuttingStock out;
  out.columns = start;
  std::vector<long> demand(static_cast<std::size_t>(G), 0L);
  for (int g = 0; g < G; ++g) demand[std::size_t(g)] = scene.geometries[std::size_t(g)].demand;
  const auto [solution, proven] = detail::generate_columns(c, scene, demand, solve, options, out);
  out.proven = proven;
  out.x = solution.x;
  out.lp_platforms = solution.objective;
  out.lower_bound = int(std::ceil(solution.objective - 1e-9));

  out.plan = detail::rounded_plan(out, demand);
  out.rounded_platforms = out.plan.platforms;
  Plan leftovers = detail::one_type_then_leftovers(c, scene, demand, out);
  if (detail::covers(leftovers, demand)) {
    out.leftover_platforms = leftovers.platforms;
    if (leftovers.platforms < out.plan.platforms) out.plan = std::move(leftovers);
  }
  if (auto residual = detail::residual_plan(c, scene, demand, solve, options, out)) {
    out.residual_platforms = residual->platforms;
    if (residual->platforms < out.plan.platforms) out.plan = std::move(*residual);
  }
  if constexpr (!std::is_same_v<std::remove_cvref_t<IntegerSolver>, std::nullptr_t>) {
    if (auto p = detail::integer_plan(demand, integer, out)) {
      out.integer_platforms = p->first.platforms;
      out.integer_proven = p->second;
      if (p->first.platforms < out.plan.platforms) out.plan = std::move(p->first);
    }
  }
  return out;
}

}  // namespace phipack::platform
