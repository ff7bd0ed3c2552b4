// Stage 2 of Scheithauer 2023: sections (strips of whole lattice rows parallel to a platform
// side, of every row count, in four section types per geometry: rows along X or Y × inclination
// along or across them) combined across the platform. The gap between two sections is the least
// offset that keeps every pair of their rows ρ apart in 3D whatever their alignment along the
// rows, so the overhang of inclined tops over the next section is used. Every sequence of section
// types is searched (each order, hence the paper's order by non-decreasing inclination among
// them), row counts by an exhaustive 1-D knapsack over the depth, and the paper's swap hands slots
// of a section to a smaller geometry that fits inside the larger part.
#pragma once

#include "phipack/platform/lattice.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

namespace phipack::platform {

/// The least offset along +y (rows along x) at which b's row keeps ρ from a's row whatever their
/// relative position along x. For unions, the greatest such offset over their members' pairs.
inline double row_gap(const Oriented& a, const Oriented& b, double rho) {
  const double far = a.high[1] + b.low[1] + rho + 1;
  const double reach = a.high[0] + a.low[0] + b.high[0] + b.low[0] + rho;
  const double dz = b.low[2] - a.low[2];  // both stand on the platform: their centres differ in height
  double gap = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.members.size(); ++i)
    for (std::size_t j = 0; j < b.members.size(); ++j) {
      // s(ξ) = the least y offset for the two members at x offset ξ: concave in ξ (a planar
      // section of a convex set), so a scan and a golden-section refinement find its maximum.
      // (For a union the maximum over pairs is not concave: hence one search per pair.)
      const auto s = [&](double xi) {
        const double t = approach(a, i, b, j, {xi, far, dz}, {0, 1, 0}, rho);
        return std::isfinite(t) ? far - t : -std::numeric_limits<double>::infinity();
      };
      int best = 0;
      const int n = 48;
      std::vector<double> v(n + 1);
      for (int k = 0; k <= n; ++k) {
        v[std::size_t(k)] = s(-reach + 2 * reach * k / n);
        if (v[std::size_t(k)] > v[std::size_t(best)]) best = k;
      }
      double lo = -reach + 2 * reach * std::max(0, best - 1) / n, hi = -reach + 2 * reach * std::min(n, best + 1) / n;
      const double g = (std::sqrt(5.0) - 1) / 2;
      for (int it = 0; it < 50; ++it) {
        const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
        if (s(m1) < s(m2))
          lo = m1;
        else
          hi = m2;
      }
      gap = std::max({gap, v[std::size_t(best)], s((lo + hi) / 2)});
    }
  return gap + 1e-7;  // head-room for the search's own error
}

/// A section kind: one oriented component and its lattice, rows along the platform side `along`.
struct SectionKind {
  Oriented o;
  Lattice lattice;
};

/// Row r of a section starts at x = low + phase_r with phase_r = (u + r·q) mod p ∈ [0, p): the
/// lattice may slide along the rows by u. Snapped so that round-off never loses a part at the end.
inline double row_phase(const Lattice& L, double u, int r) {
  const double v = u + r * L.q;
  double phase = v - L.p * std::floor(v / L.p + 1e-9);
  return phase < 0 ? 0 : phase;
}
inline int row_count(const SectionKind& k, double width, double phase) {
  const double room = width - k.o.low[0] - phase - k.o.high[0];
  return room < -1e-12 ? 0 : int(std::floor((room + 1e-12) / k.lattice.p)) + 1;
}
/// The best slide u (among those that start some row right at the edge) and the section's count.
inline std::pair<double, int> section_best(const SectionKind& k, double width, int rows) {
  std::pair<double, int> best{0, -1};
  for (int first = 0; first < std::max(1, rows); ++first) {
    const double u = row_phase(k.lattice, 0, -first);  // row `first` starts at the edge
    int n = 0;
    for (int r = 0; r < rows; ++r) n += row_count(k, width, row_phase(k.lattice, u, r));
    if (n > best.second) best = {u, n};
    if (k.lattice.q == 0) break;
  }
  return best;
}
inline int section_count(const SectionKind& k, double width, int rows) { return section_best(k, width, rows).second; }

/// Positions (section-local: rows along x in [0, width], first row's centre at y = 0) of a
/// section of `rows` rows.
inline std::vector<Vec3<double>> section_positions(const SectionKind& k, double width, int rows) {
  std::vector<Vec3<double>> out;
  const double z = k.o.low[2];  // standing on the platform
  const double u = section_best(k, width, rows).first;
  for (int r = 0; r < rows; ++r) {
    const double x0 = k.o.low[0] + row_phase(k.lattice, u, r);
    const int n = row_count(k, width, row_phase(k.lattice, u, r));
    for (int i = 0; i < n; ++i) out.push_back({x0 + i * k.lattice.p, r * k.lattice.s, z});
  }
  return out;
}

/// One platform: sections stacked across the rows, each a kind and a row count.
struct Section {
  int kind;
  int rows;
  double y;           ///< first row's centre, across the rows
  double x0 = 0;      ///< start of the section's strip along the rows
  double width = -1;  ///< the strip's length along the rows (< 0: the whole platform side)
};
/// The swap technique of Scheithauer 2023: a part may take the slot of a larger one that contains it (in
/// the same orientation), so slots of a section can go to a smaller geometry.
struct Swap {
  int section;  ///< index into Layout::sections
  int kind;     ///< the smaller part's kind
  int count;    ///< slots given to it (the section's last ones)
};
struct Layout {
  bool rows_along_x = true;  ///< rows parallel to the platform's x side (else to y)
  std::vector<Section> sections;
  std::vector<Swap> swaps;
  std::vector<int> counts;  ///< per geometry
};

/// True if b, standing on the platform in a's slot (same x, y), lies inside a (support functions
/// compared over many directions); the certificate re-checks every layout made with it.
inline bool contains(const Oriented& a, const Oriented& b) {
  // Support functions see the convex hull: a union's slot is not its hull's.
  if (a.members.size() != 1) return false;
  const auto pa = placement_of(a, Vec3<double>::Zero());
  const auto pb = placement_of(b, Vec3<double>(0, 0, b.low[2] - a.low[2]));  // both stand at z = 0
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    const double z = -1 + 2.0 * i / n, r = std::sqrt(std::max(0.0, 1 - z * z));
    for (int j = 0; j < 2 * n; ++j) {
      const double t = std::numbers::pi * j / n;
      const Vec3<double> d(r * std::cos(t), r * std::sin(t), z);
      const double ha = support(a, pa, d), hb = support(b, pb, d);
      if (hb > ha + 1e-12) return false;
    }
  }
  return a.geometry != b.geometry;
}

/// Stage 2 for one platform direction: every sequence of distinct kinds (up to `max_sections`)
/// and every row count; `score` picks the best count vector (higher is better).
class Combiner {
 public:
  /// `same_kinds`: a combiner of the other platform direction whose kinds, lattices and gaps
  /// (which do not depend on the direction) are reused.
  Combiner(const Scene& scene, bool rows_along_x, const Combiner* same_kinds = nullptr)
      : scene_(scene), along_x_(rows_along_x) {
    width_ = rows_along_x ? scene.x : scene.y;
    depth_ = rows_along_x ? scene.y : scene.x;
    if (same_kinds != nullptr) {
      kinds_ = same_kinds->kinds_;
      swaps_ = same_kinds->swaps_;
      gap_ = same_kinds->gap_;
      counts_ = counts_for(width_);
      return;
    }
    for (int g = 0; g < int(scene.geometries.size()); ++g) {
      const auto& geo = scene.geometries[std::size_t(g)];
      for (int orientation = 0; orientation < std::max<int>(1, int(geo.orientations.size())); ++orientation)
        for (bool across : {false, true}) {
          if (geo.shape == PartShape::cylinder && geo.inclination_deg == 0 && across) continue;  // the same part
          SectionKind k{orient(scene, g, across, orientation), {}};
          // An orientation taller than the building space is no kind (a footprint too large for
          // one platform direction holds no row there).
          if (k.o.low[2] + k.o.high[2] > scene.height + 1e-12) continue;
          k.lattice = best_lattice(k.o, scene.rho, scene.shift_step);
          kinds_.push_back(std::move(k));
        }
    }
    for (std::size_t a = 0; a < kinds_.size(); ++a)
      for (std::size_t b = 0; b < kinds_.size(); ++b)
        if (contains(kinds_[a].o, kinds_[b].o)) swaps_.push_back({int(a), int(b)});
    // Stage 1's section sizes: the count of every section of every kind, once.
    counts_ = counts_for(width_);
    gap_.assign(kinds_.size(), std::vector<double>(kinds_.size(), 0));
    for (std::size_t a = 0; a < kinds_.size(); ++a)
      for (std::size_t b = 0; b < kinds_.size(); ++b) gap_[a][b] = row_gap(kinds_[a].o, kinds_[b].o, scene.rho);
    close_gaps(scene.rho);
  }

  [[nodiscard]] const std::vector<SectionKind>& kinds() const { return kinds_; }
  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double depth() const { return depth_; }
  [[nodiscard]] bool rows_along_x() const { return along_x_; }
  [[nodiscard]] const std::vector<std::pair<int, int>>& swaps() const { return swaps_; }
  /// Parts in a section of kind k with 0…max_rows(k) rows along a strip of length `width`
  /// (section_count for every row count: for each first row at the edge, prefix sums over the
  /// rows, in O(rows²) per kind).
  [[nodiscard]] std::vector<std::vector<int>> counts_for(double width) const {
    std::vector<std::vector<int>> out(kinds_.size());
    for (std::size_t k = 0; k < kinds_.size(); ++k) {
      const auto& kind = kinds_[k];
      const int rows = max_rows(int(k));
      out[k].assign(std::size_t(rows) + 1, 0);
      const int firsts = kind.lattice.q == 0 ? 1 : std::max(1, rows);
      for (int first = 0; first < firsts; ++first) {
        const double u = row_phase(kind.lattice, 0, -first);
        int n = 0;
        for (int r = 0; r < rows; ++r) {
          n += row_count(kind, width, row_phase(kind.lattice, u, r));
          if (first <= r) out[k][std::size_t(r) + 1] = std::max(out[k][std::size_t(r) + 1], n);
        }
      }
    }
    return out;
  }
  /// The offset from the last row of a section of kind a to the first row of the next, of kind b.
  /// Sections further apart keep ρ too: gap(a, b) + gap(b, c) ≥ gap(a, c) for all kinds.
  [[nodiscard]] double gap(int a, int b) const { return gap_[std::size_t(a)][std::size_t(b)]; }
  [[nodiscard]] int max_rows(int k) const {
    const auto& s = kinds_[std::size_t(k)];
    const double room = depth_ - s.o.low[1] - s.o.high[1];
    return room < 0 ? 0 : int(std::floor(room / s.lattice.s + 1e-12)) + 1;
  }

  /// The best layout by `score` over sequences of kinds whose geometries are allowed.
  template <class Score>
  std::optional<Layout> best(const std::vector<bool>& allowed, Score&& score, int max_sections = 3) const {
    if (max_sections < 1) throw std::invalid_argument("a platform needs at least one section");
    std::optional<Layout> best;
    double best_score = -std::numeric_limits<double>::infinity();
    std::vector<int> seq;
    const auto visit = [&](auto&& self) -> void {
      if (!seq.empty()) search_rows(seq, score, best, best_score);
      if (int(seq.size()) == max_sections) return;
      for (int k = 0; k < int(kinds_.size()); ++k) {
        if (!allowed[std::size_t(kinds_[std::size_t(k)].o.geometry)]) continue;
        if (std::find(seq.begin(), seq.end(), k) != seq.end()) continue;
        seq.push_back(k);
        self(self);
        seq.pop_back();
      }
    };
    visit(visit);
    return best;
  }

 private:
  /// Row counts for a sequence: all but the last enumerated, the last as many as fit (the 1-D
  /// knapsack over the depth, exhaustively: there are few kinds and few rows).
  template <class Score>
  void search_rows(const std::vector<int>& seq, Score& score, std::optional<Layout>& best, double& best_score) const {
    std::vector<int> rows(seq.size(), 1);
    const int G = int(scene_.geometries.size());
    const auto recurse = [&](auto&& self, std::size_t i, double y) -> void {
      const auto& k = kinds_[std::size_t(seq[i])];
      const double first = i == 0 ? k.o.low[1] : y;  // centre of this section's first row
      const double room = depth_ - k.o.high[1] - first;
      if (room < -1e-12) return;
      const int most = int(std::floor((room + 1e-12) / k.lattice.s)) + 1;
      if (i + 1 == seq.size()) {
        rows[i] = most;
        Layout l;
        l.rows_along_x = along_x_;
        l.counts.assign(std::size_t(G), 0);
        double yy = 0;
        for (std::size_t j = 0; j < seq.size(); ++j) {
          const auto& kj = kinds_[std::size_t(seq[j])];
          yy = j == 0 ? kj.o.low[1]
                      : yy + (rows[j - 1] - 1) * kinds_[std::size_t(seq[j - 1])].lattice.s + gap(seq[j - 1], seq[j]);
          l.sections.push_back({seq[j], rows[j], yy});
          l.counts[std::size_t(kj.o.geometry)] += counts_[std::size_t(seq[j])][std::size_t(rows[j])];
        }
        apply_swaps(l, score);
        const double v = score(l.counts);
        if (v > best_score) best_score = v, best = l;
        return;
      }
      for (int r = 1; r <= most; ++r) {
        rows[i] = r;
        self(self, i + 1, first + (r - 1) * k.lattice.s + gap(seq[i], seq[i + 1]));
      }
    };
    recurse(recurse, 0, 0);
  }

  /// For each section whose kind has a smaller kind inside it, the number of slots handed over
  /// that scores best (one section after the other).
  template <class Score>
  void apply_swaps(Layout& l, Score& score) const {
    for (std::size_t i = 0; i < l.sections.size(); ++i) {
      for (const auto& [big, small] : swaps_) {
        if (l.sections[i].kind != big) continue;
        const int gb = kinds_[std::size_t(big)].o.geometry, gs = kinds_[std::size_t(small)].o.geometry;
        const int slots = counts_[std::size_t(big)][std::size_t(l.sections[i].rows)];
        int best_k = 0;
        double best_v = score(l.counts);
        auto c = l.counts;
        for (int k = 1; k <= slots; ++k) {
          --c[std::size_t(gb)];
          ++c[std::size_t(gs)];
          const double v = score(c);
          if (v > best_v) best_v = v, best_k = k;
        }
        if (best_k > 0) {
          l.counts[std::size_t(gb)] -= best_k;
          l.counts[std::size_t(gs)] += best_k;
          l.swaps.push_back({int(i), small, best_k});
        }
      }
    }
  }

  const Scene& scene_;
  bool along_x_;
  double width_, depth_;
  std::vector<SectionKind> kinds_;
  std::vector<std::vector<double>> gap_;

  // Sections two apart must keep ρ as well: a thin section between two of overhanging parts
  // (pins under the caps of mushrooms, each cap's row 3.5 mm from the pins' but 8 mm needed
  // from the next caps) would otherwise bring them too close. The gaps are raised until
  // gap(a, b) + gap(b, c) ≥ gap(a, c) for every a, b, c; then every chain of sections spans at
  // least the gap between its ends (by induction), whatever lies between. A deficit is shared
  // between the two transitions in proportion to their head-room below the bounding-box gaps
  // (high_a + low_b + ρ across the rows, which satisfy the inequality themselves), so no gap
  // passes its bounding-box gap and the raising ends.
  void close_gaps(double rho) {
    const std::size_t K = kinds_.size();
    std::vector<std::vector<double>> box(K, std::vector<double>(K));
    for (std::size_t a = 0; a < K; ++a)
      for (std::size_t b = 0; b < K; ++b)
        box[a][b] = std::max(gap_[a][b], kinds_[a].o.high[1] + kinds_[b].o.low[1] + rho + 1e-7);
    for (int pass = 0; pass < 1000; ++pass) {
      bool raised = false;
      for (std::size_t a = 0; a < K; ++a)
        for (std::size_t b = 0; b < K; ++b)
          for (std::size_t c = 0; c < K; ++c) {
            const double deficit = gap_[a][c] - gap_[a][b] - gap_[b][c];
            if (deficit <= 1e-9) continue;
            const double room_ab = box[a][b] - gap_[a][b], room_bc = box[b][c] - gap_[b][c];
            const double share = room_ab + room_bc > 0 ? room_ab / (room_ab + room_bc) : 0.5;
            gap_[a][b] = std::min(box[a][b], gap_[a][b] + deficit * share + 1e-9);
            gap_[b][c] = std::min(box[b][c], gap_[b][c] + deficit * (1 - share) + 1e-9);
            raised = true;
          }
      if (!raised) return;
    }
    // Not settled (it always has in practice): the bounding-box gaps hold without a doubt.
    gap_ = box;
  }
  std::vector<std::vector<int>> counts_;    // [kind][rows]
  std::vector<std::pair<int, int>> swaps_;  // (larger kind, smaller kind inside it)
};

}  // namespace phipack::platform
