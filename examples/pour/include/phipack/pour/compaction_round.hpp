// A compaction round of the pour (Options::compact; not in Duriagina 2023): the pile under the lid
// compacted by phipack's compactions — annealed hard-particle Monte Carlo, the piston, sequential
// LP, or Monte Carlo then LP — and proven again afterwards. The pour rebuilds its pile from the
// placements a round returns and goes on levelling in the room it opened.
#pragma once

#include "phipack/pour/options.hpp"
#include "phipack/pour/pile.hpp"

#include <phipack/compact/compaction.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/compact/piston.hpp>
#include <phipack/scene/certificate.hpp>
#if PHIPACK_WITH_CLP
#include <phipack/lp/clp_backend.hpp>
#endif

#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

namespace phipack::pour {

/// An LP step of a compaction round, for progress output.
struct CompactionStepInfo {
  int round;
  const char* method;  ///< "lp" (an LP step), "mc" or "npt" (every 50th sweep)
  long step;
  double potential;  ///< volume-weighted mean height of the centres (lp, mc) or the lid's (npt), normalised units
  long steps = 0;    ///< the round's sweeps (mc, npt) or its LP steps at most (lp)
};

/// What a round did: the potential before and after it, and its sweeps and LP steps.
struct RoundReport {
  double before = 0, after = 0;
  long sweeps = 0, steps = 0;
};

/// The volume-weighted mean height of the centres: what a compaction lowers (the potential of
/// monte_carlo_compact and compact, for the piston too).
inline double mean_height(const Packing<Poly>& packing) {
  double weighted = 0, volume = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double v = packing.shape(i).volume();
    weighted += v * packing.placement(i).translation[2];
    volume += v;
  }
  return volume > 0 ? weighted / volume : 0.0;
}

/// Round `round` of the compaction the options name, on the pile `packing` (in its lidded box;
/// its placements change). `movable` as CompactionSettings::movable. Each method draws from its
/// own stream (the seed plus the round): the pour's is untouched.
inline RoundReport compact_pile(const Options& o, Packing<Poly>& packing, int round, const std::vector<char>& movable,
                                const std::function<void(const CompactionStepInfo&)>& progress) {
  RoundReport r;
  if (o.compact == Compaction::mc || o.compact == Compaction::both) {
    MonteCarloOptions m = o.monte_carlo;
    m.threads = o.shake_threads;
    m.movable = movable;
    m.margin = o.compact_margin;
    m.seed = o.seed + std::uint64_t(round);
    const MonteCarloReport report = monte_carlo_compact(packing, m, [&](const MonteCarloSweep& w) {
      if (progress && w.sweep % 50 == 0) progress({round, "mc", long(w.sweep), w.potential, m.sweeps});
    });
    r.before = report.potential_before;
    r.after = report.potential_after;
    r.sweeps += long(report.sweeps.size());
  }
  if (o.compact == Compaction::npt) {
    // The piston: the Monte Carlo anneal under gravity with the lid pressing, capped at the
    // room's height; the room it opens is left for the levelling.
    r.before = mean_height(packing);
    const Container room = *packing.container();
    PistonOptions p = o.piston;
    p.sweeps = o.monte_carlo.sweeps;
    p.temperature = o.monte_carlo.temperature;
    p.final_temperature = o.monte_carlo.final_temperature;
    p.threads = o.shake_threads;
    p.margin = o.compact_margin;
    p.seed = o.seed + std::uint64_t(round);
    const PistonReport report = piston_compress(packing, p, [&](const PistonSweep& w) {
      if (progress && w.sweep % 50 == 0) progress({round, "npt", w.sweep, w.lid, p.sweeps});
    });
    r.sweeps += long(report.sweeps.size());
    packing.set_container(room);
    r.after = mean_height(packing);
  }
#if PHIPACK_WITH_CLP
  if (o.compact == Compaction::lp || o.compact == Compaction::both) {
    CompactionOptions c = o.lp_compaction;
    c.threads = o.shake_threads;
    c.movable = movable;
    c.margin = o.compact_margin;
    const CompactionReport report = compact(packing, c, lp::ClpSolver{}, [&](const CompactionStep& step) {
      if (progress) progress({round, "lp", long(step.step), step.potential, long(c.max_steps)});
    });
    if (o.compact == Compaction::lp) r.before = report.potential_before;
    r.after = report.potential_after;
    r.steps += long(report.steps.size());
  }
#endif
  return r;
}

/// The particle at `at` as the pile keeps it, by Euler angles. They hold the rotation to
/// round-off, so a particle touching a wall may come out by that much: it is moved back in by as
/// much (the compaction keeps every pair apart by far more).
inline Particle particle_inside(const Pile& pile, const Room& room, int shape, const Placement<double>& at) {
  Pose<double> pose{at.translation, euler_zxz_from_matrix(at.rotation)};
  const auto& s = pile.shape(shape);
  const auto placed = to_placement(pose);
  const Vec3<double> box(room.L, room.W, room.H);
  for (int a = 0; a < 3; ++a) {
    Vec3<double> e = Vec3<double>::Zero();
    e[a] = 1;
    const double low = -support_value(s, placed, Vec3<double>(-e)), high = support_value(s, placed, e) - box[a];
    const double tiny = 8 * std::numeric_limits<double>::epsilon() * (box[a] + s.bounding_radius());
    if (low < 0 && -low < tiny) pose.translation[a] += -low + tiny;
    if (high > 0 && high < tiny) pose.translation[a] -= high + tiny;
  }
  return pile.make_particle(shape, pose);
}

/// After a round the pile holds the compaction's placements as Euler angles, which hold the
/// rotation only to round-off: every pair and wall is proven again (certify), and a pile that is
/// not proven apart and inside is an error, never a packing to go on with.
inline void require_proven(const Packing<Poly>& pile, int round) {
  const auto c = certify(pile);
  if (c.holds()) return;
  char text[300];
  std::snprintf(text, sizeof text,
                "phipack::pour: compaction round %d left particles %d and %d at a proven distance of %.3g and a "
                "particle up to %.3g outside (normalised units)",
                round, c.closest.first, c.closest.second, c.min_distance, c.worst_outside);
  throw std::logic_error(text);
}

}  // namespace phipack::pour
