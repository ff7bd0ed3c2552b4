// The print-farm planner of Scheithauer 2023 as one call: platform::plan(scene, options) checks
// that every part fits, runs stages 1 and 2 (lattices and their section combinations), finds the
// most parts of each geometry on one platform and the mix at the scene's ratio, plans the demand
// (stage 3's greedy search where it is small enough, one type per platform otherwise, and the
// cutting-stock LP with Clp, its integer plan with Cbc, when they are present), certifies every
// distinct platform in 3D and measures the bounding-box baseline of today's tools beside it.
#pragma once

#include "phipack/platform/baseline.hpp"
#include "phipack/platform/cutting_stock.hpp"
#include "phipack/platform/place.hpp"
#include "phipack/platform/plan.hpp"

#if PHIPACK_WITH_CLP
#include <phipack/lp/clp_backend.hpp>
#endif
#if PHIPACK_WITH_CBC
#include <phipack/lp/cbc_backend.hpp>
#endif

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phipack::platform {

struct PlanOptions {
  int max_sections = 3;  ///< most sections on a mixed platform (1–6; default 3)
  /// Also price two-level layouts (strips across the rows, each a stack of sections): slower.
  bool two_level = false;
  /// Stage 3's greedy search tries every sequence of kinds; above this many geometries the plan
  /// it is compared with is one type per platform (default 4).
  int exhaustive_geometries = 4;
  bool cutting_stock = true;  ///< the cutting-stock LP and its plans (needs Clp; default on)
  /// Branch-and-bound nodes for the integer program of the plan (Cbc): a node limit gives the
  /// same plan on every machine (default 20 000).
  int ip_nodes = 20000;
  double ip_seconds = 120;  ///< and a time limit on it, seconds (default 120)

  /// Throws invalid_input naming the first bad field.
  void validate() const {
    if (max_sections < 1 || max_sections > 6) throw invalid_input("phipack::platform: max_sections must lie in [1, 6]");
    if (exhaustive_geometries < 0) throw invalid_input("phipack::platform: exhaustive_geometries must be ≥ 0");
    if (ip_nodes < 0) throw invalid_input("phipack::platform: ip_nodes must be ≥ 0");
    if (!(ip_seconds > 0)) throw invalid_input("phipack::platform: ip_seconds must be > 0");
  }
};

/// One distinct platform of a plan, its parts placed and certified.
struct CertifiedBoard {
  std::string name;  ///< "single G", "mix" or "plan K"
  Board board;
  std::shared_ptr<const std::vector<Oriented>> turned;  ///< parts turned a quarter (parts point into it)
  std::vector<Placed> parts;
  Packing<Shape> packing;  ///< the parts' convex members in the building space (packing_of)
  PackingCertificate<double> certificate;
};

/// The bounding-box arrangement of today's tools (Scheithauer 2023, Figures 3–6) and the lattice
/// area bounds.
struct BoxBaseline {
  std::vector<int> single;        ///< per geometry, bounding boxes of one type on a platform
  int mix = -1;                   ///< per type on a mixed platform (-1: not computed)
  int platforms = 0;              ///< one type per platform for the whole demand
  std::vector<double> best_cell;  ///< per geometry, the smallest lattice cell (area per part)
  double mix_cell = 0;            ///< Σ best cells over the geometries of the mix
};

/// What stage 3's plans, the cutting stock and the certificates give.
struct PlanResult {
  std::shared_ptr<const Combiners> combiners;      ///< stages 1 and 2 (the boards point into it)
  std::vector<Board> singles;                      ///< the most parts of each geometry alone
  std::optional<Board> mix;                        ///< the mix at the scene's ratio (when exhaustive)
  bool exhaustive = false;                         ///< stage 3's greedy search was run
  Plan greedy;                                     ///< stage 3's plan, or one type per platform
  Plan one_type;                                   ///< one type per platform
  Plan plan;                                       ///< the fewest platforms of all plans
  std::optional<CuttingStock> cutting_stock;       ///< when Clp is present and asked for
  std::vector<CertifiedBoard> boards;              ///< singles, the mix, then the plan's platforms
  std::size_t first_plan_board = 0;                ///< boards[first_plan_board + k] is the plan's job k
  double min_distance = 1e300, worst_outside = 0;  ///< over every board
  BoxBaseline baseline;

  /// Every board is proven to keep ρ and to lie in the building space, with no tolerance.
  [[nodiscard]] bool certified(double rho) const { return min_distance >= rho && worst_outside <= 0; }
};

/// The stages plan() reports as it finishes each.
enum class PlanStage { lattices, plans, cutting_stock, certified };

/// Validates the scene and throws invalid_input naming a geometry that fits the building space in
/// none of its allowed orientations.
inline void require_fits(const Scene& scene) {
  validate(scene);
  for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
    bool fits = false;
    for (int k = 0; k < std::max<int>(1, int(scene.geometries[g].orientations.size())); ++k) {
      const auto o = orient(scene, int(g), false, k);
      const double w = o.low[0] + o.high[0], d = o.low[1] + o.high[1];
      fits = fits || (std::min(w, d) <= std::min(scene.x, scene.y) && std::max(w, d) <= std::max(scene.x, scene.y) &&
                      o.low[2] + o.high[2] <= scene.height);
    }
    if (!fits) throw invalid_input(scene.geometries[g].name + " is larger than the building space");
  }
}

/// The most parts of each geometry on one platform: stage 2's search or the two-level dynamic
/// programme, the more parts.
inline std::vector<Board> single_type_maxima(const Combiners& comb, const Scene& scene, const PlanOptions& options) {
  const int G = int(scene.geometries.size());
  std::vector<Board> singles;
  for (int g = 0; g < G; ++g) {
    Board b = single_type(comb, scene, g);
    std::vector<double> w(std::size_t(G), 0);
    w[std::size_t(g)] = 1;
    PricingOptions pricing;
    pricing.two_level = options.two_level;
    Board d = best_linear(comb, w, scene.rho, pricing);
    if (d.layout.counts[std::size_t(g)] > b.layout.counts[std::size_t(g)]) b = d;
    singles.push_back(b);
  }
  return singles;
}

#if PHIPACK_WITH_CLP
/// The cutting-stock LP over every layout the pricing searches (column generation) from the
/// singles and the mix: its bound, and its integer plan (with Cbc, when present).
inline CuttingStock cutting_stock_plan(const Combiners& comb, const Scene& scene, const PlanResult& r,
                                       const PlanOptions& options) {
  std::vector<Board> columns = r.singles;
  if (r.mix) columns.push_back(*r.mix);
  CuttingStockOptions cs;
  cs.max_sections = options.max_sections;
  cs.pricing.two_level = options.two_level;
#if PHIPACK_WITH_CBC
  lp::CbcSolver integer;
  integer.seconds = options.ip_seconds;
  integer.nodes = options.ip_nodes;
#else
  std::nullptr_t integer = nullptr;
#endif
  return cutting_stock(comb, scene, columns, lp::ClpSolver{}, cs, integer);
}
#endif

/// Places and certifies every distinct platform: the singles, the mix, the plan's.
inline void certify_boards(const Scene& scene, PlanResult& r) {
  const auto add = [&](std::string name, const Board& board) {
    auto turned = std::make_shared<std::vector<Oriented>>();
    auto parts = place(*board.owner, board.layout, *turned);
    auto packing = packing_of(scene, parts);
    const auto certificate = certify(scene, packing);
    r.min_distance = std::min(r.min_distance, certificate.min_distance);
    r.worst_outside = std::max(r.worst_outside, certificate.worst_outside);
    r.boards.push_back({std::move(name), board, std::move(turned), std::move(parts), std::move(packing), certificate});
  };
  for (std::size_t g = 0; g < r.singles.size(); ++g) add("single " + scene.geometries[g].name, r.singles[g]);
  if (r.mix) add("mix", *r.mix);
  r.first_plan_board = r.boards.size();
  for (std::size_t k = 0; k < r.plan.jobs.size(); ++k) add("plan " + std::to_string(k + 1), r.plan.jobs[k].board);
}

/// The bounding-box baseline and the smallest lattice cells.
inline BoxBaseline box_baseline(const Combiners& comb, const Scene& scene, bool with_mix) {
  const int G = int(scene.geometries.size());
  BoxBaseline b;
  b.single.assign(std::size_t(G), 0);
  b.best_cell.assign(std::size_t(G), 1e300);
  for (int g = 0; g < G; ++g) {
    b.single[std::size_t(g)] = boxes_single_type(scene, g);
    for (const auto& c : comb.directions)
      for (const auto& k : c.kinds())
        if (k.o.geometry == g) b.best_cell[std::size_t(g)] = std::min(b.best_cell[std::size_t(g)], k.lattice.cell());
  }
  b.mix = with_mix ? boxes_mix(scene) : -1;
  for (int g = 0; g < G; ++g)
    b.mix_cell += scene.geometries[std::size_t(g)].ratio > 0 ? b.best_cell[std::size_t(g)] : 0;
  for (int g = 0; g < G; ++g)
    if (b.single[std::size_t(g)] > 0)
      b.platforms += int(std::ceil(double(scene.geometries[std::size_t(g)].demand) / b.single[std::size_t(g)]));
  return b;
}

/// Plans the scene's demand (see the header's comment). `progress` is called as each stage ends.
inline PlanResult plan(const Scene& scene, const PlanOptions& options = {},
                       const std::function<void(PlanStage, const PlanResult&)>& progress = {}) {
  options.validate();
  require_fits(scene);
  const auto report = [&](PlanStage s, const PlanResult& r) {
    if (progress) progress(s, r);
  };
  PlanResult r;
  r.combiners = std::make_shared<const Combiners>(scene);  // stages 1 and 2
  const Combiners& comb = *r.combiners;
  report(PlanStage::lattices, r);
  r.singles = single_type_maxima(comb, scene, options);
  r.exhaustive = int(scene.geometries.size()) <= options.exhaustive_geometries;
  if (r.exhaustive) r.mix = mix(comb, scene, options.max_sections);
  r.one_type = single_type_plan(scene, r.singles);
  r.greedy = r.exhaustive ? greedy_plan(comb, scene, r.singles, options.max_sections) : r.one_type;
  r.plan = r.greedy;
  report(PlanStage::plans, r);
#if PHIPACK_WITH_CLP
  if (options.cutting_stock) {
    r.cutting_stock = cutting_stock_plan(comb, scene, r, options);
    if (r.cutting_stock->plan.platforms < r.plan.platforms) r.plan = r.cutting_stock->plan;
    report(PlanStage::cutting_stock, r);
  }
#endif
  certify_boards(scene, r);
  r.baseline = box_baseline(comb, scene, r.exhaustive);
  report(PlanStage::certified, r);
  return r;
}

}  // namespace phipack::platform
