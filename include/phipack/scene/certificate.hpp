// The certificate of a finished packing: every pair of objects that can touch checked with the
// signed distance, every object checked against the container. A packing is what a user reports
// in a paper or sends to a printer, so this is the check that the rest of the library answers to.
//
// Contract: object i is shapes[shape_of[i]] at placements[i] (world frame); shapes are convex
// shapes or members of a ShapeSet. Pairs are those whose bounding spheres come within
// options.reach (the minimum distance ρ a packing must keep; close_pairs finds them), so no pair
// that could be closer than the reach is skipped. `min_distance` is the least *proven lower bound*
// of the signed distance over those pairs, never an estimate: a packing holds for ρ when
// min_distance ≥ ρ (up to the tolerance the caller accepts) and worst_outside is 0.
#pragma once

#include "phipack/phi/containment.hpp"
#include "phipack/scene/close_pairs.hpp"
#include "phipack/scene/shape_set.hpp"

#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace phipack {

template <class S = double>
struct CertifyOptions {
  S reach = S(0);                    ///< pairs whose bounding spheres are at most this apart (ρ)
  std::optional<Vec3<S>> container;  ///< the cuboid [0, l] × [0, w] × [0, h], if any
  S contact = S(0);                  ///< a pair whose proven upper bound is below this touches
  S near = S(0);  ///< a pair whose proven upper bound is below this is a near contact (set reach ≥ near)
};

template <class S = double>
struct PackingCertificate {
  S min_distance = std::numeric_limits<S>::infinity();  ///< least proven lower bound over the pairs
  std::pair<int, int> closest{-1, -1};                  ///< the pair that attains it
  S worst_outside = S(0);  ///< largest containment violation (0: all inside, or no container)
  long pairs = 0;          ///< pairs certified
  long contacts = 0;       ///< pairs closer than CertifyOptions::contact (each touches two objects)
  long near_contacts = 0;  ///< pairs closer than CertifyOptions::near

  /// True when every pair keeps ρ and every object is inside, both up to `tolerance`.
  [[nodiscard]] bool holds(S rho, S tolerance) const {
    return min_distance >= rho - tolerance && worst_outside <= tolerance;
  }
};

namespace detail {
template <class Shape>
auto radius_of(const Shape& shape) {
  if constexpr (AnyShapeSet<Shape>)
    return bounding_radius(shape);
  else
    return shape.bounding_radius();
}
}  // namespace detail

/// Certifies object i = shapes[shape_of[i]] at placements[i], for every i. With `owner` (one
/// entry per placement), the convex pieces of composed objects are certified: pieces with the
/// same owner belong to one object and are not checked against each other (they may overlap),
/// and `closest` names the two pieces.
template <class Shape, class S>
PackingCertificate<S> certify(const std::vector<Shape>& shapes, const std::vector<int>& shape_of,
                              const std::vector<Placement<S>>& placements, const CertifyOptions<S>& options = {},
                              const std::vector<int>& owner = {}) {
  if (shape_of.size() != placements.size()) throw invalid_input("phipack: certify needs one shape index per placement");
  if (!owner.empty() && owner.size() != placements.size())
    throw invalid_input("phipack: certify needs one owner per placement (or none)");
  PackingCertificate<S> c;
  std::vector<Vec3<double>> centres(placements.size());
  std::vector<double> radii(placements.size());
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const auto k = shape_of[i];
    if (k < 0 || std::size_t(k) >= shapes.size())
      throw invalid_input("phipack: certify: a shape index is out of range");
    const auto& shape = shapes[std::size_t(k)];
    centres[i] = placements[i].translation.template cast<double>();
    radii[i] = double(detail::radius_of(shape));
    if (options.container)
      c.worst_outside = std::max(c.worst_outside, -containment_phi(shape, placements[i], *options.container));
  }
  for (const auto& [i, j] : close_pairs(centres, radii, double(options.reach))) {
    if (!owner.empty() && owner[std::size_t(i)] == owner[std::size_t(j)]) continue;
    const auto d = signed_distance(shapes[std::size_t(shape_of[std::size_t(i)])], placements[std::size_t(i)],
                                   shapes[std::size_t(shape_of[std::size_t(j)])], placements[std::size_t(j)]);
    ++c.pairs;
    if (d.lower < c.min_distance) c.min_distance = d.lower, c.closest = {i, j};
    if (d.upper < options.contact) ++c.contacts;
    if (d.upper < options.near) ++c.near_contacts;
  }
  return c;
}

}  // namespace phipack
