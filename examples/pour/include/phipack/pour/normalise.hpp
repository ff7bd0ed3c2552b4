// Step 1 of the pour (Duriagina 2023): the options checked, lengths normalised by the
// number-weighted mean Feret diameter r, and the particle shapes in those units.
#pragma once

#include "phipack/pour/options.hpp"
#include "phipack/pour/pile.hpp"
#include "phipack/pour/shape_types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack::pour {

/// Step 1 and the input checks: throws std::invalid_argument saying what is wrong, fills in the
/// default shape types, and returns r, the number-weighted mean Feret diameter (the unit of the
/// normalised lengths). `max_room` bounds the container in cubed mean Feret diameters.
inline double normalise(Options& o, double max_room) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (o.classes.empty()) throw std::invalid_argument("no size classes");
  double sum = 0;
  for (const auto& c : o.classes) {
    if (!positive(c.feret) || !(c.share >= 0) || !std::isfinite(c.share))
      throw std::invalid_argument("a size class needs a positive Feret diameter and a share >= 0");
    sum += c.share;
  }
  if (std::abs(sum - 1) > 1e-6)
    throw std::invalid_argument("the size-class shares sum to " + std::to_string(sum) + ", not 1");
  if (o.types.empty()) o.types = irregular_types(o.seed);
  sum = 0;
  for (const auto& t : o.types) {
    if (!(t.share >= 0) || !std::isfinite(t.share)) throw std::invalid_argument("a shape share must be >= 0");
    sum += t.share;
  }
  if (std::abs(sum - 1) > 1e-6)
    throw std::invalid_argument("the shape-type shares sum to " + std::to_string(sum) + ", not 1");
  if (!positive(o.container[0]) || !positive(o.container[1]) || !positive(o.container[2]))
    throw std::invalid_argument("the container needs three positive, finite sides");
  check_ranges(o);
#if !PHIPACK_WITH_IPOPT
  if (o.solver == Solver::ipopt) throw std::invalid_argument("this build has no IPOPT backend");
#endif
#if !PHIPACK_WITH_CLP
  if (o.compact == Compaction::lp || o.compact == Compaction::both)
    throw std::invalid_argument("this build has no Clp: --compact lp and both need it");
#endif
  if (o.compact != Compaction::none && o.finish != Finish::level)
    throw std::invalid_argument(
        "compaction needs the levelling finish (it refills the room it opens): --finish cut, Duriagina 2023's "
        "step 10 alone, goes with --compact none");
  if (o.monte_carlo.temperature > 0 && o.monte_carlo.final_temperature > o.monte_carlo.temperature)
    throw std::invalid_argument("compact_final_temperature: at most compact_temperature (the anneal cools)");
  double r = 0;
  for (const auto& c : o.classes) r += c.feret * c.share;
  // Checked before anything is allocated: the room in mean Feret diameters cubed bounds the
  // particle count and the cell grid's size.
  const double room = (o.container[0] / r) * (o.container[1] / r) * (o.container[2] / r);
  if (!(room <= max_room)) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "the container %g x %g x %g is too large: %.3g cubed mean Feret diameters (%g), and at most %g "
                  "(about that many particles) is allowed",
                  o.container[0], o.container[1], o.container[2], room, r, max_room);
    throw std::invalid_argument(text);
  }
  return r;
}

/// The shapes in normalised units, type by type and in each type class by class (shape index
/// type · classes + class); throws std::invalid_argument when a particle that may be drawn does not
/// fit in the room.
inline std::vector<Poly> normalised_shapes(const Options& o, double r, const Room& room) {
  std::vector<Poly> shapes;
  for (const auto& t : o.types) {
    for (const auto& c : o.classes) shapes.push_back(t.prototype.scaled_to_mean_width(c.feret / r));
  }
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const auto& s = shapes[k];
    if (o.classes[k % o.classes.size()].share > 0 && o.types[k / o.classes.size()].share > 0 &&
        2 * s.bounding_radius() >= std::min({room.L, room.W, room.H})) {
      std::ostringstream what;
      what << "the container is smaller than a particle (" << o.types[k / o.classes.size()].name << ", Feret "
           << o.classes[k % o.classes.size()].feret << ", bounding diameter " << 2 * s.bounding_radius() * r << ")";
      throw std::invalid_argument(what.str());
    }
  }
  return shapes;
}

}  // namespace phipack::pour
