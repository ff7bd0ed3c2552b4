// The pressure of a hard-particle packing in a periodic cell, measured rather than imposed: the
// scale distribution function (Eppenga & Frenkel, Mol. Phys. 52, 1303, 1984; as HOOMD-blue's
// HPMC computes it, Anderson et al., Comput. Phys. Commun. 2016).
//
// Scale every centre by 1 − x about any point, orientations fixed: a pair touches at the least x
// its surfaces meet, x_ij. Per object, the density s(x) of those x (each pair counted for both its
// objects) at x → 0⁺ gives the pressure by the virial theorem for hard bodies: βP = ρ (1 + s(0⁺) /
// 2d), ρ = N / V, d = 3; in the reduced units of the compactions βP·v̄ = φ (1 + s(0⁺) / 6).
// HOOMD-blue histograms each object's least x instead; at 0⁺ the two densities are the same (two
// contacts within dx are a chance of order dx²), but the pairs' density is nearly flat in x where
// the least x's decays like e^(−s(0⁺)·x), so a quadratic through all its bins extrapolates with
// far less noise. A pair's x is the travel at first contact when one centre moves towards the
// other along their difference (contact_along, each convex part of a union against each). One
// packing's histogram is noisy; the sum of many (a run's snapshots) is the measurement.
#pragma once

#include "phipack/distance/contact_along.hpp"
#include "phipack/scene/certificate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace phipack {

/// The scale distribution of one packing or the sum of several.
struct ScaleHistogram {
  double max_scale = 0.02;   ///< x of the right edge of the last bin
  std::vector<long> counts;  ///< pairs whose x falls in each bin, each counted for both its objects
  long objects = 0;          ///< objects counted, over every packing added
  long unresolved = 0;       ///< pairs whose contact search stopped early (not counted)
  double density_sum = 0;    ///< Σ φ over the packings added
  long packings = 0;

  [[nodiscard]] double bin() const { return max_scale / double(counts.size()); }
  /// s(x) at each bin's centre: counts per object per unit x.
  [[nodiscard]] std::vector<double> density() const {
    std::vector<double> s(counts.size(), 0.0);
    if (objects == 0) return s;
    for (std::size_t k = 0; k < counts.size(); ++k) s[k] = double(counts[k]) / (double(objects) * bin());
    return s;
  }
  /// Adds another histogram of the same bins (an empty one, default-made, takes the other's).
  void add(const ScaleHistogram& other) {
    if (packings == 0 && counts.empty()) {
      *this = other;
      return;
    }
    if (other.counts.size() != counts.size() || other.max_scale != max_scale)
      throw invalid_input("phipack: ScaleHistogram::add needs histograms of the same bins");
    for (std::size_t k = 0; k < counts.size(); ++k) counts[k] += other.counts[k];
    objects += other.objects;
    unresolved += other.unresolved;
    density_sum += other.density_sum;
    packings += other.packings;
  }
  /// s(0⁺): a least-squares quadratic through every bin, evaluated at 0. NaN without objects.
  [[nodiscard]] double at_zero() const {
    if (objects == 0 || counts.size() < 3) return std::numeric_limits<double>::quiet_NaN();
    const auto s = density();
    const std::size_t window = counts.size();
    // Normal equations of s ≈ c0 + c1 x + c2 x² in x / bin (well scaled).
    std::array<std::array<double, 4>, 3> m{};
    for (std::size_t k = 0; k < window; ++k) {
      const double x = double(k) + 0.5;
      const std::array<double, 3> row{1, x, x * x};
      for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) m[r][c] += row[r] * row[c];
        m[r][3] += row[r] * s[k];
      }
    }
    for (std::size_t p = 0; p < 3; ++p) {  // Gaussian elimination; the matrix is positive definite
      for (std::size_t r = p + 1; r < 3; ++r) {
        const double f = m[r][p] / m[p][p];
        for (std::size_t c = p; c < 4; ++c) m[r][c] -= f * m[p][c];
      }
    }
    std::array<double, 3> c{};
    for (std::size_t p = 3; p-- > 0;) {
      double v = m[p][3];
      for (std::size_t q = p + 1; q < 3; ++q) v -= m[p][q] * c[q];
      c[p] = v / m[p][p];
    }
    return c[0];
  }
  /// βP·v̄ = φ̄ (1 + s(0⁺) / 6), φ̄ the mean density of the packings added.
  [[nodiscard]] double reduced_pressure() const {
    if (packings == 0) return std::numeric_limits<double>::quiet_NaN();
    return density_sum / double(packings) * (1 + at_zero() / 6);
  }
};

namespace detail {

/// The least x at which the pair touches when b's centre moves to pa + (1 − x)(pb − pa), or ∞
/// beyond max_scale; `stopped` is set when a contact search ran out of iterations.
template <class Shape>
double contact_scale(const Shape& a, const Placement<double>& pa, const Shape& b, const Placement<double>& pb,
                     double max_scale, bool& stopped) {
  const Vec3<double> u = pa.translation - pb.translation;  // travel x moves b by x·u
  double least = std::numeric_limits<double>::infinity();
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      ContactAlongOptions<double> o;
      o.moving = MovingShape::b;
      o.limit = std::min(max_scale, least);
      o.slack = 1e-9 * (radius_of(a) + radius_of(b));
      const auto c = contact_along(ca, wa, cb, wb, u, o);
      if (c.status == ContactStatus::contact) least = std::min(least, c.travel);
      if (c.status == ContactStatus::iteration_limit) stopped = true;
    });
  });
  return least;
}

}  // namespace detail

/// The scale distribution of a packing in a periodic cell, in `bins` bins up to max_scale (a
/// share of the centre distances; 0.02 suits a fluid, jammed packings need less).
template <class Shape>
ScaleHistogram scale_histogram(const Packing<Shape>& packing, double max_scale = 0.02, int bins = 100) {
  if (!(max_scale > 0 && max_scale < 1)) throw invalid_input("phipack: scale_histogram needs max_scale in (0, 1)");
  if (bins < 3) throw invalid_input("phipack: scale_histogram needs at least 3 bins");
  if (!packing.periodic_cell())
    throw invalid_input(
        "phipack: scale_histogram needs a periodic cell (against walls the virial has their contacts too)");
  auto owners = packing.owner();
  std::sort(owners.begin(), owners.end());
  if (std::adjacent_find(owners.begin(), owners.end()) != owners.end())
    throw invalid_input(
        "phipack: scale_histogram scales every object's centre, so objects that share an owner would not move as "
        "one body: give a composed object as one ShapeUnion");
  ScaleHistogram h;
  h.max_scale = max_scale;
  h.counts.assign(std::size_t(bins), 0);
  const std::size_t n = packing.size();
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, detail::radius_of(packing.shape(i)));
  // A pair can touch by x only if its bounding spheres do: |d|(1 − x) ≤ r_i + r_j.
  const double reach = 2 * largest * max_scale / (1 - max_scale);
  detail::for_each_close_pair(packing, reach, [&](int i, int j, const ImageShift&, const Placement<double>& at_j) {
    const auto a = std::size_t(i), b = std::size_t(j);
    bool stopped = false;
    const double x =
        detail::contact_scale(packing.shape(a), packing.placement(a), packing.shape(b), at_j, max_scale, stopped);
    if (stopped) ++h.unresolved;
    if (x < max_scale) h.counts[std::min(h.counts.size() - 1, std::size_t(x / h.bin()))] += 2;
  });
  h.objects = long(n);
  h.density_sum = density(packing);
  h.packings = 1;
  return h;
}

}  // namespace phipack
