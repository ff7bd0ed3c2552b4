// Seed 001's regular-sectional arrangement of components on a 3D printer's build platform
// (Scheithauer et al. 2023, section 4), composed from phipack's shapes and signed distance.
//
//   Stage 1  lattices of identically oriented components, the first basis vector parallel to a
//            platform side; the spacings come from the 3D distance (an adjusted phi-function:
//            dist ≥ ρ), so inclined parts may overhang one another. A lattice is cut into
//            sections (strips of whole rows parallel to a platform side) of every row count, in
//            four section types per geometry: rows along X or Y × inclination along or across them.
//   Stage 2  sections combined across the platform: the gap between two sections is the smallest
//            offset that keeps every pair of their rows ρ apart in 3D whatever their alignment
//            along the rows, so the overhang of inclined tops over the next section is used.
//            Every sequence of section types is searched (each order, hence the paper's ordering by
//            non-decreasing inclination among them), row counts by exhaustive 1-D knapsack.
//   Stage 3  for demands and a ratio, platform configurations and a plan: greedy with weights by
//            the remaining demand, repeated for what is left unplaced.
//
// Units: mm. The platform is [0, X] × [0, Y] at z = 0; components stand on it.
#pragma once

#include <phipack/phipack.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace platform {

using phipack::Placement;
using phipack::Pose;
using phipack::Vec3;
using Shape = phipack::ShapeSet<phipack::Cylinder<double>, phipack::ObliqueCylinder<double>>;

/// A component geometry of seed 001: a cylinder of length and diameter, inclined to Z.
struct Geometry {
  std::string name;
  double length = 12.5, diameter = 3, inclination_deg = 0;
  /// "oblique": an oblique cylinder with bases parallel to the platform (the default, as in the
  /// authors' "Packing oblique 3D objects"); "tilted": a right cylinder whose axis is inclined.
  std::string model = "oblique";
  long demand = 1000;
  double ratio = 1;  ///< share in a mixed platform (equal mix: all 1)
};

struct Scene {
  double x = 102, y = 64, height = 100;  ///< building space (Lithoz CeraFab 8500 platform)
  double rho = 1;                        ///< minimum 3D distance between components
  std::vector<Geometry> geometries;
  double shift_step = 0.05;  ///< lattice parameter step: the row shift q is searched in steps of this
};

inline Scene seed001_scene() {
  Scene s;
  s.geometries = {{"CG1", 12.5, 3, 0}, {"CG2", 12.5, 3, 15}, {"CG3", 12.5, 4.5, 15}};
  return s;
}

inline void validate(const Scene& s) {
  const auto finite_positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!finite_positive(s.x) || !finite_positive(s.y) || !finite_positive(s.height))
    throw std::invalid_argument("the platform needs positive, finite sides and height");
  if (!(s.rho >= 0) || !std::isfinite(s.rho)) throw std::invalid_argument("rho must be zero or positive, and finite");
  if (!finite_positive(s.shift_step)) throw std::invalid_argument("the lattice step must be positive");
  if (s.geometries.empty()) throw std::invalid_argument("the scene has no component geometries");
  for (const auto& g : s.geometries) {
    if (!finite_positive(g.length) || !finite_positive(g.diameter))
      throw std::invalid_argument(g.name + ": length and diameter must be positive");
    if (!(g.inclination_deg >= 0 && g.inclination_deg < 80))
      throw std::invalid_argument(g.name + ": the inclination must be in [0, 80) degrees");
    if (g.model != "oblique" && g.model != "tilted")
      throw std::invalid_argument(g.name + ": model must be 'oblique' or 'tilted'");
    if (g.demand < 0) throw std::invalid_argument(g.name + ": the demand must be a whole number >= 0");
    if (!(g.ratio >= 0) || !std::isfinite(g.ratio)) throw std::invalid_argument(g.name + ": the ratio must be >= 0");
  }
}

/// A component in one orientation: its shape and rotation, and its exact extents.
struct Oriented {
  int geometry = 0;
  bool across = false;  ///< inclination across the rows (else along them)
  Shape shape = phipack::Cylinder<double>(1, 1);
  Pose<double> rotation;   ///< translation zero
  Vec3<double> low, high;  ///< support in −e_i and +e_i: the part spans centre − low .. centre + high
};

/// The shape of a geometry, inclined towards +x (its rotation turns it afterwards).
inline Shape make_shape(const Geometry& g) {
  const double a = g.inclination_deg * std::numbers::pi / 180;
  if (g.model == "oblique" || a == 0) {
    if (a == 0) return phipack::Cylinder<double>(g.diameter / 2, g.length);
    return phipack::ObliqueCylinder<double>::inclined(g.diameter / 2, g.length, a);
  }
  return phipack::Cylinder<double>(g.diameter / 2, g.length);
}

/// Rows run along the lattice's first axis (local x of the section). `across`: the inclination
/// points across the rows. For a tilted right cylinder the tilt is a rotation about y by the angle.
inline Oriented orient(const Scene& scene, int geometry, bool across) {
  const auto& g = scene.geometries[std::size_t(geometry)];
  Oriented o;
  o.geometry = geometry;
  o.across = across;
  o.shape = make_shape(g);
  const double a = g.inclination_deg * std::numbers::pi / 180;
  const double turn = across ? std::numbers::pi / 2 : 0;  // about z
  // z-x-z Euler angles: a tilt about y is Rz(π/2)·Rx(a)·Rz(−π/2); the turn adds to the first angle.
  o.rotation.euler = (g.model == "tilted" && a != 0)
                         ? Vec3<double>(turn + std::numbers::pi / 2, a, -std::numbers::pi / 2)
                         : Vec3<double>(turn, 0, 0);
  const auto at = phipack::to_placement(o.rotation);
  for (int i = 0; i < 3; ++i) {
    Vec3<double> e = Vec3<double>::Zero();
    e[i] = 1;
    o.high[i] = std::visit([&](const auto& s) { return phipack::support_value(s, at, e); }, o.shape);
    o.low[i] = std::visit([&](const auto& s) { return phipack::support_value(s, at, Vec3<double>(-e)); }, o.shape);
  }
  return o;
}

inline double distance(const Oriented& a, const Vec3<double>& pa, const Oriented& b, const Vec3<double>& pb) {
  auto A = phipack::to_placement(a.rotation), B = phipack::to_placement(b.rotation);
  A.translation = pa;
  B.translation = pb;
  return phipack::signed_distance(a.shape, A, b.shape, B).value;
}

/// The smallest t ≥ 0 such that b at start − t·u is still ρ from a, start being ρ-feasible: Newton
/// on the convex t ↦ dist from the feasible side never passes the root. +∞ if never closer than ρ.
inline double approach(const Oriented& a, const Oriented& b, const Vec3<double>& start, const Vec3<double>& u,
                       double rho) {
  auto A = phipack::to_placement(a.rotation), B = phipack::to_placement(b.rotation);
  double t = 0;
  for (int it = 0; it < 80; ++it) {
    B.translation = start - t * u;
    const auto d = phipack::signed_distance(a.shape, A, b.shape, B);
    const double excess = d.value - rho;
    if (excess <= 1e-12) return t;
    const double slope = d.normal.dot(u);  // d dist/dt = −n·(−u): moving b towards a along −u
    if (!(slope > 1e-12)) return std::numeric_limits<double>::infinity();
    t += excess / slope;
  }
  return t;
}

/// The least offset along +y (rows along x) at which b's row keeps ρ from a's row whatever their
/// relative position along x; rows with period `period` (0: one part) in b.
inline double row_gap(const Oriented& a, const Oriented& b, double rho) {
  const double far = a.high[1] + b.low[1] + rho + 1;
  const double reach = a.high[0] + a.low[0] + b.high[0] + b.low[0] + rho;
  const double dz = b.low[2] - a.low[2];  // both stand on the platform: their centres differ in height
  // s(ξ) = the least y offset for the pair at x offset ξ: concave in ξ (a planar section of a
  // convex set), so a scan and a golden-section refinement find its maximum.
  const auto s = [&](double xi) {
    const double t = approach(a, b, {xi, far, dz}, {0, 1, 0}, rho);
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
  return std::max(v[std::size_t(best)], s((lo + hi) / 2)) + 1e-7;  // head-room for the search's own error
}

/// A lattice {i·(p, 0) + j·(q, s)} of one oriented component (rows along local x).
struct Lattice {
  double p = 0, q = 0, s = 0;
  [[nodiscard]] double cell() const { return p * s; }
};

/// Stage 1: the densest lattice with first vector along the rows: p the least spacing in a row,
/// then for every shift q (step `step`) the least row distance s keeping all near lattice
/// neighbours ρ apart; the q with the least cell area wins.
inline Lattice best_lattice(const Oriented& o, double rho, double step) {
  const double far = o.high[0] + o.low[0] + rho + 1;
  Lattice L;
  L.p = far - approach(o, o, {far, 0, 0}, {1, 0, 0}, rho) + 1e-8;  // head-room for round-off
  const double fy = o.high[1] + o.low[1] + rho + 1;
  const auto rows = [&](double q) {
    double s = 0;
    for (int m = -3; m <= 3; ++m) {
      const double t = approach(o, o, {q + m * L.p, fy, 0}, {0, 1, 0}, rho);
      if (std::isfinite(t)) s = std::max(s, fy - t);
    }
    return s + 1e-8;
  };
  L.q = 0;
  L.s = rows(0);
  for (double q = step; q < L.p; q += step) {
    const double s = rows(q);
    if (s < L.s - 1e-12) L.s = s, L.q = q;
  }
  // Rows two apart must be ρ apart as well (they are, unless the parts are very long).
  for (int m = -3; m <= 3; ++m) {
    const double t = approach(o, o, {2 * L.q + m * L.p, 2 * L.s + o.high[1] + o.low[1] + rho + 1, 0}, {0, 1, 0}, rho);
    if (std::isfinite(t)) L.s = std::max(L.s, (2 * L.s + o.high[1] + o.low[1] + rho + 1 - t) / 2 + 1e-9);
  }
  return L;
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
  double y;  ///< first row's centre, across the rows
};
/// The swap technique of seed 001: a part may take the slot of a larger one that contains it (in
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
  const auto pa = phipack::to_placement(a.rotation);
  auto pb = phipack::to_placement(b.rotation);
  pb.translation[2] = b.low[2] - a.low[2];  // both stand at z = 0
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    const double z = -1 + 2.0 * i / n, r = std::sqrt(std::max(0.0, 1 - z * z));
    for (int j = 0; j < 2 * n; ++j) {
      const double t = std::numbers::pi * j / n;
      const Vec3<double> d(r * std::cos(t), r * std::sin(t), z);
      const double ha = std::visit([&](const auto& s) { return phipack::support_value(s, pa, d); }, a.shape);
      const double hb = std::visit([&](const auto& s) { return phipack::support_value(s, pb, d); }, b.shape);
      if (hb > ha + 1e-12) return false;
    }
  }
  return a.geometry != b.geometry;
}

/// Stage 2 for one platform direction: every sequence of distinct kinds (up to `max_sections`)
/// and every row count; `score` picks the best count vector (higher is better).
class Combiner {
 public:
  Combiner(const Scene& scene, bool rows_along_x) : scene_(scene), along_x_(rows_along_x) {
    width_ = rows_along_x ? scene.x : scene.y;
    depth_ = rows_along_x ? scene.y : scene.x;
    for (int g = 0; g < int(scene.geometries.size()); ++g) {
      for (bool across : {false, true}) {
        if (scene.geometries[std::size_t(g)].inclination_deg == 0 && across) continue;  // the same part
        SectionKind k{orient(scene, g, across), {}};
        k.lattice = best_lattice(k.o, scene.rho, scene.shift_step);
        kinds_.push_back(std::move(k));
      }
    }
    for (std::size_t a = 0; a < kinds_.size(); ++a)
      for (std::size_t b = 0; b < kinds_.size(); ++b)
        if (contains(kinds_[a].o, kinds_[b].o)) swaps_.push_back({int(a), int(b)});
    // Stage 1's section sizes: the count of every section of every kind, once.
    counts_.resize(kinds_.size());
    for (std::size_t k = 0; k < kinds_.size(); ++k) {
      counts_[k].push_back(0);
      for (int r = 1; r <= max_rows(int(k)); ++r) counts_[k].push_back(section_count(kinds_[k], width_, r));
    }
    gap_.assign(kinds_.size(), std::vector<double>(kinds_.size(), 0));
    for (std::size_t a = 0; a < kinds_.size(); ++a)
      for (std::size_t b = 0; b < kinds_.size(); ++b) gap_[a][b] = row_gap(kinds_[a].o, kinds_[b].o, scene.rho);
  }

  [[nodiscard]] const std::vector<SectionKind>& kinds() const { return kinds_; }
  [[nodiscard]] double width() const { return width_; }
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
  std::vector<std::vector<int>> counts_;    // [kind][rows]
  std::vector<std::pair<int, int>> swaps_;  // (larger kind, smaller kind inside it)
};

/// A placed component on a platform (world frame).
struct Placed {
  int geometry;
  const Oriented* o;
  Vec3<double> position;
};

/// World positions of a layout (a section's local x along the rows, y across).
inline std::vector<Placed> place(const Combiner& c, const Layout& l, std::vector<Oriented>& turned) {
  std::vector<Placed> out;
  turned.clear();
  turned.reserve(c.kinds().size());
  for (const auto& k : c.kinds()) {
    Oriented o = k.o;
    if (!l.rows_along_x) {
      // Rows along y: the section's x is the platform's y and vice versa — a quarter turn (and a
      // mirror of the section, harmless: a lattice mirrored is a lattice) maps local to world.
      o.rotation.euler[0] += std::numbers::pi / 2;
    }
    turned.push_back(o);
  }
  for (std::size_t si = 0; si < l.sections.size(); ++si) {
    const auto& s = l.sections[si];
    const auto& k = c.kinds()[std::size_t(s.kind)];
    const auto positions = section_positions(k, c.width(), s.rows);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const auto& p = positions[i];
      const Vec3<double> local(p[0], p[1] + s.y, p[2]);
      // A quarter turn maps local (x, y) to world (−y, x); shift back into the platform.
      const Vec3<double> world = l.rows_along_x ? local : Vec3<double>(-local[1], local[0], local[2]);
      int kind = s.kind;
      std::size_t handed = 0;  // the section's last slots go to the swapped-in kinds
      for (const auto& w : l.swaps) {
        if (w.section != int(si)) continue;
        handed += std::size_t(w.count);
        if (i + handed >= positions.size()) {
          kind = w.kind;
          break;
        }
      }
      // The swapped-in part sits at the same centre: its bottom is at the same height only if
      // its extent below the centre is the same (true for the oblique cylinders of seed 001).
      Vec3<double> at = world;
      at[2] += c.kinds()[std::size_t(kind)].o.low[2] - k.o.low[2];
      out.push_back({c.kinds()[std::size_t(kind)].o.geometry, &turned[std::size_t(kind)], at});
    }
  }
  if (!l.rows_along_x) {
    // The quarter turn put the section at x ≤ 0: every part moves by the same amount, just enough
    // to bring the lowest extent to x = 0 (the certificate checks the rest).
    double shift = 0;
    for (const auto& p : out) {
      const auto at = phipack::to_placement(p.o->rotation);
      const double low = std::visit(
          [&](const auto& sh) { return phipack::support_value(sh, at, Vec3<double>(-1, 0, 0)); }, p.o->shape);
      shift = std::max(shift, low - p.position[0]);
    }
    for (auto& p : out) p.position[0] += shift;
  }
  return out;
}

/// The certificate of one platform: the least 3D distance between two components (all close
/// pairs) and the worst violation of the building space.
struct Certificate {
  double min_distance = std::numeric_limits<double>::infinity();
  double worst_outside = 0;
  long pairs = 0;
};
inline Certificate certify(const Scene& scene, const std::vector<Placed>& parts) {
  Certificate c;
  const Vec3<double> box(scene.x, scene.y, scene.height);
  std::vector<double> radius(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    auto at = phipack::to_placement(parts[i].o->rotation);
    at.translation = parts[i].position;
    const double slack =
        std::visit([&](const auto& s) { return phipack::containment_phi(s, at, box); }, parts[i].o->shape);
    c.worst_outside = std::max(c.worst_outside, -slack);
    radius[i] = std::visit([](const auto& s) { return s.bounding_radius(); }, parts[i].o->shape);
  }
  // Sorted by x, a sweep keeps the pair search near linear.
  std::vector<std::size_t> order(parts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return parts[a].position[0] < parts[b].position[0]; });
  const double rmax = radius.empty() ? 0 : *std::max_element(radius.begin(), radius.end());
  for (std::size_t a = 0; a < order.size(); ++a) {
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const auto i = order[a], j = order[b];
      if (parts[j].position[0] - parts[i].position[0] > 2 * rmax + scene.rho) break;
      if ((parts[i].position - parts[j].position).norm() > radius[i] + radius[j] + scene.rho) continue;
      ++c.pairs;
      c.min_distance =
          std::min(c.min_distance, distance(*parts[i].o, parts[i].position, *parts[j].o, parts[j].position));
    }
  }
  return c;
}

/// The bounding-box arrangement of today's tools (seed 001, Figures 3–6): each part's axis-aligned
/// box (its footprint) on a grid, ρ between boxes and ρ from the platform's edge (with that edge
/// rule CG1 gives the paper's 25 × 15 = 375).
inline int boxes_per_platform(const Scene& scene, const Oriented& o, bool swap_sides) {
  const double w = o.low[0] + o.high[0], d = o.low[1] + o.high[1];
  const double X = swap_sides ? scene.y : scene.x, Y = swap_sides ? scene.x : scene.y;
  if (w > X || d > Y) return 0;
  return int(std::floor((X - scene.rho) / (w + scene.rho) + 1e-12)) *
         int(std::floor((Y - scene.rho) / (d + scene.rho) + 1e-12));
}

}  // namespace platform
