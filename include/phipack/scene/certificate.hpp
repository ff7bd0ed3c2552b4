// The certificate of a finished packing: every pair of objects that can touch checked with the
// signed distance, every object checked against the container. A packing is what a user reports
// in a paper or sends to a printer, so this is the check that the rest of the library answers to.
//
// Contract: the pairs are those whose bounding spheres come within options.reach (the minimum
// distance ρ a packing must keep; close_pairs finds them), so no pair that could be closer than
// the reach is skipped. A union is certified by its convex parts, each against every part of the
// other object; objects with one owner (members of one composed object) are not checked against
// each other. `min_distance` is the least *proven lower bound* of the signed distance over those
// pairs, never an estimate, and `worst_outside` a proven upper bound on how far any object is
// outside: a packing holds for ρ when min_distance ≥ ρ and worst_outside is 0, with no tolerance.
//
// In a periodic cell the pairs are pairs of images (periodic_close_pairs): each object against
// every image of every other, and against its own images; members of one composed object are
// exempt from each other only within one image.
#pragma once

#include "phipack/phi/containment.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/packing.hpp"

#include <limits>
#include <utility>
#include <vector>

namespace phipack {

template <class S = double>
struct CertifyOptions {
  S reach = S(0);    ///< pairs whose bounding spheres are at most this apart (ρ)
  S contact = S(0);  ///< a pair whose proven upper bound is below this touches
  S near = S(0);     ///< a pair whose proven upper bound is below this is a near contact (set reach ≥ near)
};

template <class S = double>
struct PackingCertificate {
  S min_distance = std::numeric_limits<S>::infinity();  ///< least proven lower bound over the pairs
  std::pair<int, int> closest{-1, -1};                  ///< the pair of objects that attains it
  ImageShift closest_shift{0, 0, 0};                    ///< in a periodic cell: the image of the second
  S worst_outside = S(0);  ///< proven bound on the largest containment violation (0: all inside, or no container)
  long pairs = 0;          ///< pairs of objects certified
  long contacts = 0;       ///< pairs closer than CertifyOptions::contact (each touches two objects)
  long near_contacts = 0;  ///< pairs closer than CertifyOptions::near

  /// True when every pair is proven to keep ρ (ρ = 0: no two interiors overlap) and every object
  /// is proven inside. There is no tolerance: an overlap however small fails.
  [[nodiscard]] bool holds(S rho = S(0)) const { return min_distance >= rho && worst_outside <= S(0); }
};

namespace detail {
/// A proven upper bound on how far the object is outside the container (0 or less: inside).
template <class Shape>
double outside(const Shape& shape, const Placement<double>& at, const Container& box) {
  return -wall_slack(shape, at, box.size, box.lid);
}

/// The proven lower and upper bounds of the distance of two objects: over their pairs of convex
/// parts, the least of each.
template <class Shape>
std::pair<double, double> distance_bounds(const Shape& a, const Placement<double>& pa, const Shape& b,
                                          const Placement<double>& pb) {
  double lower = std::numeric_limits<double>::infinity(), upper = lower;
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      const auto d = signed_distance(ca, wa, cb, wb);
      lower = std::min(lower, double(d.lower));
      upper = std::min(upper, double(d.upper));
    });
  });
  return {lower, upper};
}
/// f(i, j, shift, placement of j's image) for every pair of objects (of images, in a periodic
/// cell) whose bounding spheres come within `reach`, except members of one composed object
/// within one image: the broad phase of certify and of the order measures.
template <class Shape, class F>
void for_each_close_pair(const Packing<Shape>& packing, double reach, F&& f) {
  const std::size_t n = packing.size();
  std::vector<Vec3<double>> centres(n);
  std::vector<double> radii(n);
  for (std::size_t i = 0; i < n; ++i) {
    centres[i] = packing.placement(i).translation;
    radii[i] = radius_of(packing.shape(i));
  }
  if (const auto& cell = packing.periodic_cell()) {
    for (const auto& e : periodic_close_pairs(*cell, centres, radii, reach)) {
      if (e.shift == ImageShift{0, 0, 0} && packing.same_owner(std::size_t(e.i), std::size_t(e.j))) continue;
      Placement<double> at_j = packing.placement(std::size_t(e.j));
      at_j.translation = cell->image(at_j.translation, e.shift);
      f(e.i, e.j, e.shift, at_j);
    }
    return;
  }
  for (const auto& [i, j] : close_pairs(centres, radii, reach))
    if (!packing.same_owner(std::size_t(i), std::size_t(j)))
      f(i, j, ImageShift{0, 0, 0}, packing.placement(std::size_t(j)));
}
}  // namespace detail

/// Certifies every object of the packing against the container (if it has one) and every pair
/// of objects that can come within options.reach against each other.
template <class Shape>
PackingCertificate<double> certify(const Packing<Shape>& packing, const CertifyOptions<double>& options = {}) {
  PackingCertificate<double> c;
  if (packing.container())
    for (std::size_t i = 0; i < packing.size(); ++i)
      c.worst_outside =
          std::max(c.worst_outside, detail::outside(packing.shape(i), packing.placement(i), *packing.container()));
  detail::for_each_close_pair(
      packing, options.reach, [&](int i, int j, const ImageShift& shift, const Placement<double>& at_j) {
        const auto [lower, upper] = detail::distance_bounds(
            packing.shape(std::size_t(i)), packing.placement(std::size_t(i)), packing.shape(std::size_t(j)), at_j);
        ++c.pairs;
        if (lower < c.min_distance) c.min_distance = lower, c.closest = {i, j}, c.closest_shift = shift;
        if (upper < options.contact) ++c.contacts;
        if (upper < options.near) ++c.near_contacts;
      });
  return c;
}

}  // namespace phipack
