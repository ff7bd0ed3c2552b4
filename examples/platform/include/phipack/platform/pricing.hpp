// Platform layouts of greatest linear value Σ_g w_g n_g (n_g the parts of geometry g), the pricing
// problem of the cutting-stock plan and of the equal mix. Two levels, a two-stage guillotine:
//
// - a stack fills a strip of length `width` along the rows with sections across them; the best
//   stack is a dynamic programme over the depth whose state is the last section's kind and the
//   position of its last row, rounded up to a grid (rounding up only wastes room, so every stack
//   found fits at its exact positions);
// - the platform is cut across the rows into strips ρ apart along them, each holding a stack (an
//   unbounded knapsack over the platform side; a strip's parts lie inside its length, so parts of
//   two strips are at least ρ apart). One strip of the whole side is the one-direction layout of
//   Scheithauer 2023's stage 2.
//
// The swap is linear too: a section's slots go to the kind inside it when that is worth more.
#pragma once

#include "phipack/platform/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace phipack::platform {

struct PricingOptions {
  double grid = 0.05;  ///< mm: section positions are rounded up to it
  /// Strips across the rows (two levels); false: one strip of the whole platform side. On the
  /// scenes measured (examples/platform/README.md) two levels lowered the LP by at most 0.3 % at 2–5× the
  /// time, so one level is the default.
  bool two_level = false;
  int max_widths = 40;  ///< strip lengths tried (the snug lengths of the kinds, thinned evenly)
};

/// Sections in one strip, the first row's centre of the first at its kind's extent.
struct Stack {
  double width = 0;
  std::vector<Section> sections;
  std::vector<Swap> swaps;  ///< section indices local to the stack
  std::vector<int> counts;
  double value = 0;
};

namespace detail {

/// What a slot of kind k is worth under w: the kind itself or, by the swap, a kind inside it.
struct SlotValue {
  double value;
  int kind;  ///< the kind that takes the slots
};
inline std::vector<SlotValue> slot_values(const Combiner& c, const std::vector<double>& w) {
  std::vector<SlotValue> v;
  for (std::size_t k = 0; k < c.kinds().size(); ++k) v.push_back({w[std::size_t(c.kinds()[k].o.geometry)], int(k)});
  for (const auto& [big, small] : c.swaps()) {
    const double ws = w[std::size_t(c.kinds()[std::size_t(small)].o.geometry)];
    if (ws > v[std::size_t(big)].value) v[std::size_t(big)] = {ws, small};
  }
  return v;
}

}  // namespace detail

/// The stack of greatest Σ_g w_g n_g in a strip of length `width` (a dynamic programme over the
/// depth; sections of any kinds in any order, any number of them).
inline Stack best_stack(const Combiner& c, double width, const std::vector<double>& w, double grid) {
  const auto& kinds = c.kinds();
  const int K = int(kinds.size());
  const double depth = c.depth();
  const int P = int(std::ceil(depth / grid)) + 2;
  const auto slot = detail::slot_values(c, w);
  const auto counts = c.counts_for(width);
  const auto cell = [&](double y) { return int(std::ceil(y / grid - 1e-9)); };
  constexpr double none = -std::numeric_limits<double>::infinity();
  // Two layers of states per kind b and grid cell i: open[b][i], a section of b may start its
  // first row at i; done[b][i], a section of b has its last row at i. A section of r rows takes
  // open → done; a gap(a, b) takes done[a] → open[b]. O(K·P·(K + rows)) for K kinds, P cells.
  struct From {
    int kind = -1, at = -1, rows = 0;  // done: the open state and the rows; open: the done state
  };
  const std::size_t KP = std::size_t(K) * std::size_t(P);
  std::vector<double> open(KP, none), done(KP, none);
  std::vector<From> open_from(KP), done_from(KP);
  const auto idx = [P](int k, int i) { return std::size_t(k) * std::size_t(P) + std::size_t(i); };
  std::vector<bool> useful(static_cast<std::size_t>(K), false);
  for (int b = 0; b < K; ++b) useful[std::size_t(b)] = slot[std::size_t(b)].value > 0;
  // The first section's first row at its kind's extent (exactly: its cell holds the exact start).
  std::vector<double> first_y(static_cast<std::size_t>(K), 0.0);
  for (int b = 0; b < K; ++b) {
    if (!useful[std::size_t(b)]) continue;
    first_y[std::size_t(b)] = kinds[std::size_t(b)].o.low[1];
    const int i = cell(first_y[std::size_t(b)]);
    if (i < P) open[idx(b, i)] = 0, open_from[idx(b, i)] = {-1, -1, 0};
  }
  int best_k = -1, best_i = -1;
  double best = 0;
  for (int i = 0; i < P; ++i) {
    for (int b = 0; b < K; ++b) {  // sections starting here
      const double v = open[idx(b, i)];
      if (v == none) continue;
      const auto& kb = kinds[std::size_t(b)];
      // The first section starts at its exact extent, later ones at the (rounded-up) cell.
      const double y_first = open_from[idx(b, i)].kind < 0 ? first_y[std::size_t(b)] : i * grid;
      for (int r = 1; r <= c.max_rows(b); ++r) {
        const double y_last = y_first + (r - 1) * kb.lattice.s;
        if (y_last + kb.o.high[1] > depth + 1e-12) break;
        const int n = counts[std::size_t(b)][std::size_t(r)];
        if (n == 0) continue;
        const int j = std::max(i, cell(y_last));
        if (j >= P) break;
        const double w = v + n * slot[std::size_t(b)].value;
        if (w > done[idx(b, j)]) done[idx(b, j)] = w, done_from[idx(b, j)] = {b, i, r};
      }
    }
    for (int a = 0; a < K; ++a) {  // sections ending here: the best so far, and the next section
      const double v = done[idx(a, i)];
      if (v == none) continue;
      if (v > best + 1e-12) best = v, best_k = a, best_i = i;
      for (int b = 0; b < K; ++b) {
        if (!useful[std::size_t(b)]) continue;
        const int j = std::max(i + 1, cell(i * grid + c.gap(a, b)));
        if (j < P && v > open[idx(b, j)]) open[idx(b, j)] = v, open_from[idx(b, j)] = {a, i, 0};
      }
    }
  }
  Stack out;
  out.width = width;
  out.counts.assign(w.size(), 0);
  std::vector<std::pair<int, int>> chain;  // (kind, rows), last first
  for (int k = best_k, i = best_i; k >= 0;) {
    const From& d = done_from[idx(k, i)];  // the section ending at i
    chain.push_back({k, d.rows});
    const From& o = open_from[idx(k, d.at)];  // the section before it
    k = o.kind;
    i = o.at;
  }
  std::reverse(chain.begin(), chain.end());
  double y = 0;
  for (std::size_t j = 0; j < chain.size(); ++j) {
    const auto [k, r] = chain[j];
    const auto& kk = kinds[std::size_t(k)];
    y = j == 0 ? kk.o.low[1]
               : y + (chain[j - 1].second - 1) * kinds[std::size_t(chain[j - 1].first)].lattice.s +
                     c.gap(chain[j - 1].first, k);
    out.sections.push_back({k, r, y, 0, width});
    const int n = counts[std::size_t(k)][std::size_t(r)];
    const int taker = slot[std::size_t(k)].kind;
    if (taker != k) out.swaps.push_back({int(j), taker, n});
    out.counts[std::size_t(kinds[std::size_t(taker)].o.geometry)] += n;
  }
  for (std::size_t g = 0; g < w.size(); ++g) out.value += w[g] * out.counts[g];
  return out;
}

/// The strip lengths worth trying: where some kind's row gains a part (its extent plus whole
/// spacings, with and without the row shift), and the whole side; thinned evenly to `most`.
inline std::vector<double> strip_widths(const Combiner& c, const std::vector<double>& w, int most) {
  const double side = c.width();
  std::vector<double> out{side};
  const auto slot = detail::slot_values(c, w);
  for (std::size_t k = 0; k < c.kinds().size(); ++k) {
    if (slot[k].value <= 0) continue;
    const auto& kind = c.kinds()[k];
    const double extent = kind.o.low[0] + kind.o.high[0];
    for (double shift : {0.0, std::fmod(kind.lattice.q, kind.lattice.p)}) {
      for (int n = 0;; ++n) {
        const double width = extent + n * kind.lattice.p + shift + 1e-9;
        if (width > side) break;
        out.push_back(width);
      }
      if (kind.lattice.q == 0) break;
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double a, double b) { return b - a < 1e-7; }), out.end());
  if (int(out.size()) > most) {
    std::vector<double> thin;
    for (int i = 0; i < most; ++i) thin.push_back(out[std::size_t(i) * (out.size() - 1) / std::size_t(most - 1)]);
    thin.erase(std::unique(thin.begin(), thin.end()), thin.end());
    out = thin;
  }
  return out;
}

/// The best stacks for every strip length worth trying, keeping only those worth more than every
/// shorter one.
inline std::vector<Stack> best_stacks(const Combiner& c, const std::vector<double>& w, const PricingOptions& o) {
  std::vector<Stack> out;
  const std::vector<double> widths = o.two_level ? strip_widths(c, w, o.max_widths) : std::vector<double>{c.width()};
  for (const double width : widths) {
    Stack s = best_stack(c, width, w, o.grid);
    if (s.sections.empty()) continue;
    if (out.empty() || s.value > out.back().value + 1e-9) out.push_back(std::move(s));
  }
  return out;
}

/// Strips side by side along the rows, ρ apart: the layout of one platform direction.
inline Layout join_strips(const Combiner& c, const std::vector<const Stack*>& strips, double rho) {
  Layout l;
  l.rows_along_x = c.rows_along_x();
  double x0 = 0;
  for (const Stack* s : strips) {
    const int base = int(l.sections.size());
    for (Section sec : s->sections) {
      sec.x0 = x0;
      l.sections.push_back(sec);
    }
    for (Swap sw : s->swaps) {
      sw.section += base;
      l.swaps.push_back(sw);
    }
    if (l.counts.size() < s->counts.size()) l.counts.resize(s->counts.size(), 0);
    for (std::size_t g = 0; g < s->counts.size(); ++g) l.counts[g] += s->counts[g];
    x0 += s->width + rho;
  }
  return l;
}

/// The layout of greatest Σ_g w_g n_g in one platform direction: the knapsack of strips.
inline std::pair<Layout, double> best_linear_layout(const Combiner& c, const std::vector<double>& w, double rho,
                                                    const PricingOptions& o) {
  const auto stacks = best_stacks(c, w, o);
  Layout empty;
  empty.rows_along_x = c.rows_along_x();
  empty.counts.assign(w.size(), 0);
  if (stacks.empty()) return {empty, 0.0};
  // Room along the rows: Σ (width + ρ) ≤ side + ρ, in grid cells rounded so that it fits.
  const int C = int(std::floor((c.width() + rho) / o.grid + 1e-9));
  std::vector<double> best(std::size_t(C) + 1, 0);
  std::vector<int> take(std::size_t(C) + 1, -1);
  std::vector<int> size;
  for (const auto& s : stacks) size.push_back(int(std::ceil((s.width + rho) / o.grid - 1e-9)));
  for (int cap = 1; cap <= C; ++cap) {
    best[std::size_t(cap)] = best[std::size_t(cap) - 1];
    take[std::size_t(cap)] = -2;  // one cell unused
    for (std::size_t j = 0; j < stacks.size(); ++j) {
      if (size[j] > cap) continue;
      const double v = best[std::size_t(cap - size[j])] + stacks[j].value;
      if (v > best[std::size_t(cap)] + 1e-12) best[std::size_t(cap)] = v, take[std::size_t(cap)] = int(j);
    }
  }
  std::vector<const Stack*> chosen;
  for (int cap = C; cap > 0;) {
    const int j = take[std::size_t(cap)];
    if (j == -2) {
      --cap;
      continue;
    }
    if (j < 0) break;
    chosen.push_back(&stacks[std::size_t(j)]);
    cap -= size[std::size_t(j)];
  }
  // Widest strips first: the one-direction layout is the single strip at x0 = 0.
  std::sort(chosen.begin(), chosen.end(), [](const Stack* a, const Stack* b) { return a->width > b->width; });
  Layout l = join_strips(c, chosen, rho);
  l.counts.resize(w.size(), 0);
  return {l, best[std::size_t(C)]};
}

/// The best layout of both platform directions by Σ_g w_g n_g.
inline Board best_linear(const Combiners& c, const std::vector<double>& w, double rho, const PricingOptions& o = {}) {
  Board out;
  double best = -1;
  for (const auto& comb : c.directions) {
    auto [l, v] = best_linear_layout(comb, w, rho, o);
    if (v > best) best = v, out = {l, &comb};
  }
  return out;
}

}  // namespace phipack::platform
