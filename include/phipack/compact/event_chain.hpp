// The collision prediction of event-chain Monte Carlo: how far an object can travel along a
// direction before it comes within a gap of another (both possibly unions of convex parts), and
// the pressure the chains measure. The chains themselves run inside npt_compress
// (NptOptions::chains), which owns the neighbour grid they search.
//
// Event chains (Bernard, Krauth & Wilson, Phys. Rev. E 80, 056704, 2009; for hard polyhedra
// Klement, Lee, Anderson & Engel, J. Chem. Theory Comput. 17, 4686, 2021) move one object
// along a direction until it meets another, which then moves on along the same direction for
// what is left of the chain's length: no move is rejected, and a chain pushes a row of objects
// rather than waiting for the closest pair to open.
#pragma once

#include "phipack/distance/contact_along.hpp"
#include "phipack/distance/ray_cast.hpp"
#include "phipack/distance/signed_distance.hpp"
#include "phipack/scene/objects.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phipack {

/// What event chains did and the pressure they measure (Michel, Kapfer & Krauth, J. Chem. Phys.
/// 140, 054116, 2014): βP/ρ = 1 + Σ_lifts (x_j − x_i)·e / Σ travel, the sum over every lift from
/// i to j of their centres' separation along the chain's direction e.
struct ChainCounts {
  long chains = 0;     ///< chains run
  long events = 0;     ///< straight stretches (a lift or the end of a search range each)
  long lifts = 0;      ///< the moving object handed on to the one it met
  long shortened = 0;  ///< stretches shortened because the proof of the new place failed
  double travel = 0;   ///< total travel, lengths of the packing
  double lifted = 0;   ///< Σ (x_j − x_i)·e over the lifts
  /// βP/ρ of the sampled state (meaningful at a fixed density); NaN before any travel.
  [[nodiscard]] double pressure_over_density() const {
    return travel > 0 ? 1 + lifted / travel : std::numeric_limits<double>::quiet_NaN();
  }
  void add(const ChainCounts& o) {
    chains += o.chains, events += o.events, lifts += o.lifts, shortened += o.shortened;
    travel += o.travel, lifted += o.lifted;
  }
};

namespace detail {

/// The travel t in [0, limit] at which object a (at pa), moving along the unit direction u,
/// first comes within `gap` of object b (at pb): the least over their convex parts' pairs, each
/// by a GJK ray cast aiming at 2·gap with half a gap of head-room (so the place reached keeps a
/// gap a proof by `gap` can certify), and by contact_along where the cast stalls. `limit` when they do not meet before
/// it. A pair already closer than 2·gap counts as met at 0 only while it approaches: a chain must not hand on to an
/// object behind it. `met` tells whether the answer is a contact (rather than the limit, or a
/// point short of a contact where the cast's iterations ran out, which is feasible and ends the
/// stretch).
template <class SA, class SB>
double first_contact(const SA& a, const Placement<double>& pa, const SB& b, const Placement<double>& pb,
                     const Vec3<double>& u, double gap, double limit, bool& met) {
  met = false;
  double best = limit;
  for_each_convex(a, pa, [&](const auto& ca, const Placement<double>& wa) {
    for_each_convex(b, pb, [&](const auto& cb, const Placement<double>& wb) {
      const auto c = ray_cast(ca, wa, cb, wb, u, 2 * gap, 0.5 * gap, best);
      if (c.status == RayCastStatus::none || c.status == RayCastStatus::beyond_limit) return;
      double travel = c.travel;
      bool contact = c.status != RayCastStatus::iteration_limit && c.status != RayCastStatus::undecided;
      if (!contact) {
        // The cast stalls in round-off where a pair starts within a few gaps (mostly at its
        // start): Newton on the certified signed distance goes on from the feasible point.
        ContactAlongOptions<double> o;
        o.target = 2 * gap;
        o.slack = 0.5 * gap;
        o.start = travel;
        o.limit = best;
        const auto k = contact_along(ca, wa, cb, wb, u, o);
        if (k.status == ContactStatus::none_before_limit) return;
        travel = k.travel;
        contact = k.status == ContactStatus::contact;
      }
      if (!(travel < best)) return;
      if (contact && travel == 0) {
        const auto d = signed_distance(ca, wa, cb, wb);
        if (!(d.normal.dot(u) > 0)) return;  // moving away from it (or along its face)
      }
      best = travel;
      met = contact;
    });
  });
  return best;
}

/// The travel along the unit direction u from the origin at which a sphere of radius `reach`
/// centred at r is first entered, 0 when the origin is inside it; infinity when the ray misses
/// it or it lies behind.
inline double sphere_entry(const Vec3<double>& r, const Vec3<double>& u, double reach) {
  const double along = r.dot(u), across2 = r.squaredNorm() - along * along;
  if (across2 >= reach * reach) return std::numeric_limits<double>::infinity();
  const double half = std::sqrt(reach * reach - across2);
  if (along + half <= 0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, along - half);
}

}  // namespace detail
}  // namespace phipack
