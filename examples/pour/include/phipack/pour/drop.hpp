// Algorithm S of Duriagina 2023, the drop: where a particle comes to rest on the vertical line
// through a random (x, y), orientation fixed. Both variants are exact: against each neighbour
// the signed distance along the line is convex, so the first contact is found by Newton's method
// from the feasible side (phipack::contact_along) and no iterate overlaps.
//
//   fall    the first contact falling straight down from above the pile (physical pouring);
//   lowest  S5: the lowest feasible z on the line, cavities included.
#pragma once

#include "phipack/pour/active_layer.hpp"
#include "phipack/pour/pile.hpp"

#include <phipack/distance/contact_along.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace phipack::pour {

struct Drop {
  const Pile& pile;
  const ActiveLayer& layer;
  double margin;  ///< ρ of algorithm D: a drop stops 1.5–3 ρ short of contact

  /// The lowest z reached by falling straight down from a feasible pose, x, y and angles fixed:
  /// first contact with a particle whose x-y extent overlaps (S4's Ξ), the floor or the layer's
  /// lower limit.
  [[nodiscard]] double fall(const Poly& s, const Pose<double>& pose) const {
    std::vector<int> near;
    std::vector<std::pair<double, int>> order;
    const double R = s.bounding_radius();
    const double below = support_value(s, to_placement(Pose<double>{{0, 0, 0}, pose.euler}), Vec3<double>(0, 0, -1));
    const double z0 = pose.translation[2];
    double fall = std::max(0.0, z0 - std::max(below, layer.z_floor(R)));
    column(pose, R, near);
    for (int j : near) order.push_back({pile[j].top, j});
    std::sort(order.begin(), order.end(), std::greater<>());
    for (const auto& [top, j] : order) {
      // The particle's lowest point reaches j's top only after falling z0 − below − top.
      const double earliest = z0 - below - top;
      if (earliest >= fall) break;  // sorted by top: no later j can stop the fall sooner
      fall = std::min(fall, first_contact(s, pose, pile[j], std::max(0.0, earliest), fall));
    }
    return z0 - fall;
  }

  /// S5: the lowest feasible z on the vertical line through (x, y), cavities included. Along the
  /// line, each neighbour's overlap is an interval (convexity); the lowest point left uncovered is
  /// found bottom-up: a candidate inside some interval jumps to that interval's upper end, found by
  /// Newton's method from above, until no neighbour covers it.
  [[nodiscard]] double lowest_feasible(const Poly& s, Pose<double> pose) const {
    std::vector<int> near;
    const double R = s.bounding_radius();
    const auto at0 = to_placement(Pose<double>{{0, 0, 0}, pose.euler});
    const double below = support_value(s, at0, Vec3<double>(0, 0, -1));
    const double above = support_value(s, at0, Vec3<double>(0, 0, 1));
    const double limit = pose.translation[2];
    double c = std::max(below, layer.z_floor(R));
    column(pose, R, near);
    for (std::size_t jumps = 0; jumps <= 4 * near.size() + 4 && c < limit; ++jumps) {
      bool covered = false;
      for (int j : near) {
        const auto& q = pile[j];
        if (c - below > q.top || c + above < q.bottom) continue;  // the extents in z do not meet
        pose.translation[2] = c;
        if ((pose.translation - q.pose.translation).squaredNorm() > std::pow(R + q.radius + margin, 2)) continue;
        if (signed_distance(s, to_placement(pose), pile.shape(q.shape), to_placement(q.pose)).value >= margin) continue;
        // Inside j's interval (or closer than ρ): jump to its upper end, reached from above j.
        pose.translation[2] = q.top + below;
        const double t = first_contact(s, pose, q, 0, pose.translation[2] - c);
        c = std::max(std::nextafter(c, 1e300), q.top + below - t);
        covered = true;
        break;
      }
      if (!covered) return c;
    }
    pose.translation[2] = limit;  // no gap below the start: fall from above as a fallback
    return fall(s, pose);
  }

  /// How far the particle falls from `pose` before it is within 3ρ of `other` (aiming at 1.5ρ,
  /// so that D starts feasible for its own margin ρ), starting at fall t, at most `limit`.
  [[nodiscard]] double first_contact(const Poly& s, const Pose<double>& pose, const Particle& other, double t,
                                     double limit) const {
    ContactAlongOptions<double> o;
    o.target = 1.5 * margin;
    o.slack = 1.5 * margin;
    o.start = t;
    o.limit = limit;
    o.max_iterations = 60;
    return contact_along(s, to_placement(pose), pile.shape(other.shape), to_placement(other.pose),
                         Vec3<double>(0, 0, -1), o)
        .travel;
  }

 private:
  void column(const Pose<double>& pose, double R, std::vector<int>& out) const {
    pile.column(pose.translation[0], pose.translation[1], R, layer.lower_limit(), layer.h_max, out);
  }
};

}  // namespace phipack::pour
