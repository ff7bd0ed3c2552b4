// What a finished pour gives: step 10 applied, the particles in container units, the filling
// factor (overall and in the interior, away from the walls), and the certificate of the packing.
// `pour(options)` is the whole algorithm as one call.
#pragma once

#include "phipack/pour/covered_fraction.hpp"
#include "phipack/pour/pouring.hpp"

#include <phipack/scene/certificate.hpp>

#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

namespace phipack::pour {

struct PourResult {
  /// The kept particles in the lidded container, container units; shape index = Particle::shape.
  Packing<Poly> packing;
  std::vector<int> kept;      ///< indices into Pouring::particles() that step 10 kept
  double filling_factor = 0;  ///< volume of the kept particles / container volume
  /// The filling factor of the box one largest particle diameter away from every wall and the lid
  /// (what a bulk density measured in a large vessel compares with); empty for small containers.
  std::optional<double> interior;
  double interior_margin = 0;  ///< that distance, container units
  int interior_lattice = 100;  ///< lattice points per side measuring it (error about 5e-4)
  std::vector<long> per_class, per_type;
  PackingCertificate<double> certificate;  ///< container units; contacts within 1e-5 mean sizes
  /// Every pair proven apart (the least proven lower bound of their distances ≥ 0) and every
  /// particle proven inside: no overlap, however small, and no tolerance.
  [[nodiscard]] bool certified() const { return certificate.holds(); }
  /// Mean number of touching neighbours per particle (coordination number).
  [[nodiscard]] double mean_contacts() const {
    return 2.0 * double(certificate.contacts) / double(std::max<std::size_t>(1, kept.size()));
  }
  /// Mean number of neighbours closer than 1 % of the mean Feret diameter.
  [[nodiscard]] double mean_near_contacts() const {
    return 2.0 * double(certificate.near_contacts) / double(std::max<std::size_t>(1, kept.size()));
  }
};

/// Step 10, the measures and the certificate of a pour (usually a finished one).
inline PourResult summarise(const Pouring& p, bool measure_interior = true) {
  PourResult r;
  const auto& o = p.options();
  const double unit = p.unit();
  std::vector<Poly> shapes;
  std::vector<int> shape_of;
  std::vector<Placement<double>> placements;
  for (std::size_t k = 0; k < p.shapes().size(); ++k) shapes.push_back(p.shape_in_container_units(int(k)));
  r.per_class.assign(o.classes.size(), 0);
  r.per_type.assign(o.types.size(), 0);
  const Vec3<double> box = o.container;
  double volume = 0;
  for (int i : p.inside()) {
    // Step 10 once more on the geometry as it is written, in container units: the scaling rounds.
    const int s = p.particles()[std::size_t(i)].shape;
    const auto at = to_placement(p.pose_in_container_units(i));
    const auto slack = proven_face_slacks(shapes[std::size_t(s)], at, box);
    if (!(*std::min_element(slack.begin(), slack.end()) >= 0)) continue;
    r.kept.push_back(i);
    volume += p.shapes()[std::size_t(s)].volume() * std::pow(unit, 3);
    ++r.per_class[std::size_t(p.shape_class(s))];
    ++r.per_type[std::size_t(p.shape_type(s))];
    shape_of.push_back(s);
    placements.push_back(at);
  }
  r.packing = Packing(std::move(shapes), std::move(shape_of), std::move(placements), Container{box, true});
  r.filling_factor = volume / box.prod();
  CertifyOptions<double> c;
  c.contact = 1e-5 * unit;
  // Packings that Monte Carlo moved last rest a little apart (no force holds them together): the
  // near contacts, closer than 1 % of the mean size, are their coordination number.
  c.near = 1e-2 * unit;
  c.reach = c.near;
  r.certificate = certify(r.packing, c);
  double largest = 0;
  for (std::size_t k = 0; k < r.packing.size(); ++k) largest = std::max(largest, r.packing.shape(k).bounding_radius());
  r.interior_margin = 2 * largest;
  if (measure_interior && (box.array() > 2 * r.interior_margin).all()) {
    std::vector<PlacedPolyhedron> placed;
    placed.reserve(r.kept.size());
    for (std::size_t k = 0; k < r.packing.size(); ++k) placed.push_back({&r.packing.shape(k), r.packing.placement(k)});
    const Vec3<double> lo = Vec3<double>::Constant(r.interior_margin), hi = box - lo;
    r.interior = covered_fraction(placed, lo, hi, r.interior_lattice);
  }
  return r;
}

/// The whole pour in one call: Duriagina 2023's algorithm with the given options until the
/// container is full, then step 10 and the certificate. `progress` is called after each particle.
inline PourResult pour(const Options& options, const std::function<void(const Pouring&)>& progress = {}) {
  Pouring p(options);
  p.run(progress);
  return summarise(p);
}

}  // namespace phipack::pour
