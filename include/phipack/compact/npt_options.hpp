// The options of npt_compress (the pressure schedule, quick compression, cell moves, event
// chains, the margin, threads and seed) and what it reports, sweep by sweep and in all.
#pragma once

#include "phipack/compact/event_chain.hpp"
#include "phipack/compact/schedule.hpp"
#include "phipack/core/types.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace phipack {

/// The options of npt_compress. Pressures are reduced: βP·v̄, v̄ the mean particle volume.
struct NptOptions {
  // The pressure schedule of the NPT sweeps that follow the quick compression: they start from a
  // dense state, so from a pressure that holds it (a pressure near 1 would melt it again).
  double start_pressure = 100;  ///< at the first NPT sweep (default 100)
  double ramp_pressure = 1000;  ///< reached after ramp_sweeps (default 1000)
  long ramp_sweeps = 1000;      ///< the first, geometric ramp (default 1000 sweeps)
  double final_pressure = 1e6;  ///< reached at the last sweep, geometrically from ramp_pressure (default 1e6: jammed)
  long sweeps = 40000;          ///< NPT sweeps in all, the ramp's included (default 40 000)
  /// A pressure schedule of its own, in place of start → ramp → final (default none).
  std::optional<Schedule> pressures;
  double acceptance = 0.3;        ///< the acceptance particle moves are tuned to (default 0.3)
  double cell_acceptance = 0.25;  ///< the acceptance cell moves are tuned to (default 0.25)
  int cell_moves = 10;            ///< cell moves tried after each sweep (default 10)
  bool shear = true;              ///< whether cell moves include shears (default true)
  /// After each sweep, compress isotropically by greedy_share of the proven strain bound (when
  /// the pressure favours it): far faster than random cell moves, which the closest pair limits.
  bool greedy = true;         ///< (default true)
  double greedy_share = 0.9;  ///< in (0, 1) (default 0.9)
  /// Quick compression first (HOOMD-blue's QuickCompress, made a jamming protocol): the volume
  /// shrunk by a share, overlaps removed by soft sweeps, the share grown by half after a step
  /// that held and halved after one that did not, until it is below quick_min_step or
  /// quick_sweeps have been spent. 0 quick_sweeps: none.
  long quick_sweeps = 40000;
  double quick_step = 0.02;      ///< the first share of the volume (default 2 %)
  double quick_min_step = 1e-5;  ///< the share below which it stops (default 0.001 %)
  long quick_relax = 100;        ///< soft sweeps a step may take (default 100)
  double quick_density = 1;      ///< quick compression stops at this density (default 1: none)
  bool squeeze = true;           ///< end with the largest isotropic compression that stays apart (default true)
  /// Every this many NPT sweeps, the pressure the packing holds is measured by the scale
  /// distribution (scale_histogram) into NptReport::pressures; 0 (default): never. It reads the
  /// state only: the run is the same with or without it.
  long measure_every = 0;
  /// Event chains after each NPT sweep's particle moves (compact/event_chain.hpp): a random
  /// object travels along a random direction, handing the rest of the travel on to each object
  /// it meets, chain_length mean radii in all. Collective and never rejected, where a particle
  /// move waits for its closest neighbour. Counts and the pressure they measure go to
  /// NptReport::chains. 0 (default): none.
  long chains = 0;
  double chain_length = 2;  ///< each chain's travel, mean radii (default 2)
  /// The gap every pair of images keeps; 0 (default): 1e-7 of the mean bounding radius.
  double margin = 0;
  double seconds = std::numeric_limits<double>::infinity();  ///< wall-time limit (default none)
  int threads = 1;                                           ///< the result does not depend on it (default 1)
  std::uint64_t seed = 1;                                    ///< the result is a function of the seed

  /// Throws invalid_input naming the first bad field.
  void validate() const {
    const std::string who = "phipack: npt_compress: ";
    const auto positive = [&](double v, const char* name) {
      if (!(v > 0) || !std::isfinite(v)) throw invalid_input(who + name + " must be finite and > 0");
    };
    positive(start_pressure, "start_pressure");
    positive(ramp_pressure, "ramp_pressure");
    positive(final_pressure, "final_pressure");
    if (ramp_sweeps < 0) throw invalid_input(who + "ramp_sweeps must be ≥ 0");
    if (sweeps < 0) throw invalid_input(who + "sweeps must be ≥ 0");
    if (!(acceptance > 0 && acceptance < 1)) throw invalid_input(who + "acceptance must lie in (0, 1)");
    if (!(cell_acceptance > 0 && cell_acceptance < 1)) throw invalid_input(who + "cell_acceptance must lie in (0, 1)");
    if (cell_moves < 0) throw invalid_input(who + "cell_moves must be ≥ 0");
    if (quick_sweeps < 0) throw invalid_input(who + "quick_sweeps must be ≥ 0");
    if (!(quick_step > 0 && quick_step <= 0.5)) throw invalid_input(who + "quick_step must lie in (0, 0.5]");
    if (!(quick_min_step > 0 && quick_min_step <= quick_step))
      throw invalid_input(who + "quick_min_step must lie in (0, quick_step]");
    if (quick_relax < 1) throw invalid_input(who + "quick_relax must be ≥ 1");
    if (!(quick_density > 0) || !std::isfinite(quick_density))
      throw invalid_input(who + "quick_density must be finite and > 0");
    if (!(greedy_share > 0 && greedy_share < 1)) throw invalid_input(who + "greedy_share must lie in (0, 1)");
    if (!(margin >= 0) || !std::isfinite(margin)) throw invalid_input(who + "margin must be finite and ≥ 0");
    if (!(seconds >= 0)) throw invalid_input(who + "seconds must be ≥ 0");
    if (threads < 1) throw invalid_input(who + "threads must be ≥ 1");
    if (measure_every < 0) throw invalid_input(who + "measure_every must be ≥ 0");
    if (chains < 0) throw invalid_input(who + "chains must be ≥ 0");
    positive(chain_length, "chain_length");
    if (pressures) pressures->validate("npt_compress", "pressures");
  }

  /// The reduced pressure of each NPT sweep: `pressures`, or geometric from start to ramp over
  /// ramp_sweeps, then geometric from ramp to final at the last sweep.
  [[nodiscard]] Schedule pressure_schedule() const {
    if (pressures) return *pressures;
    Schedule s = Schedule().then(0, start_pressure).then(ramp_sweeps, ramp_pressure);
    if (sweeps - ramp_sweeps > 1) s.then(sweeps - 1, final_pressure);
    return s;
  }
  /// The reduced pressure of sweep k (0-based).
  [[nodiscard]] double pressure(long k) const { return pressure_schedule().at(k); }

  /// The slow ramp (phipack-jam --protocol slow): quick compression only into the fluid (0.55),
  /// then βP·v̄ held under 200 for 40 000 sweeps, where the fluid still rearranges, before the
  /// climb to 10⁶ over 40 000 more (the pressures of Schedule::slow_ramp()). Denser than the
  /// defaults, which jam in quick compression (docs/compaction.md).
  [[nodiscard]] static NptOptions slow_ramp() {
    NptOptions o;
    o.quick_density = 0.55;
    o.start_pressure = 20;
    o.ramp_pressure = 200;
    o.ramp_sweeps = 40000;
    o.sweeps = 80000;
    return o;
  }
  /// From a dilute fluid (phipack-jam's default): quick compression only to 0.40, then the
  /// pressures of Schedule::dilute_ramp() over 160 000 sweeps. Shapes that quick compression
  /// arrests well below their jamming density, tetrahedra most, come to it by the pressure
  /// instead, with moves still large (docs/results/jamming.md).
  [[nodiscard]] static NptOptions dilute_ramp() {
    NptOptions o;
    o.quick_density = 0.40;
    o.sweeps = 160000;
    o.pressures = Schedule::dilute_ramp(o.sweeps);
    return o;
  }
};

struct NptSweep {
  long sweep = 0;
  double pressure = 0;         ///< reduced, βP·v̄
  double density = 0;          ///< after the sweep's cell moves
  double acceptance = 0;       ///< particle moves kept / tried in this sweep
  double cell_acceptance = 0;  ///< cell moves kept / tried, over the run so far
  double seconds = 0;          ///< since the compression began
  /// This sweep's translations and turns kept / tried apart, over every shape type, and the
  /// move sizes as tuned after it: the translation's in mean bounding radii, the turn's in
  /// radians, each the mean over the shape types (0 for quick compression's steps).
  double translation_acceptance = 0, turn_acceptance = 0;
  double translation_size = 0, turn_size = 0;
};

/// The pressure a packing holds, measured after an NPT sweep, beside the one imposed.
struct NptPressure {
  long sweep = 0;       ///< numbered as NptSweep::sweep (quick compression's sweeps first)
  double imposed = 0;   ///< βP·v̄ of the sweep
  double measured = 0;  ///< βP·v̄ by the scale distribution
  double density = 0;
};

enum class NptStop { sweeps, time };

struct NptReport {
  double density_before = 0, density_after = 0;
  double density_before_squeeze = 0;  ///< density_after less the squeeze's gain
  /// The jamming density extrapolated from the sweeps at pressures of at least 100: the
  /// intercept of density against density / pressure (the free-volume equation of state
  /// βP·v̄ = d·φ / (φ_J − φ)), and its slope d. NaN when fewer than 10 sweeps qualify.
  double extrapolated_density = std::numeric_limits<double>::quiet_NaN();
  double extrapolation_slope = std::numeric_limits<double>::quiet_NaN();
  double final_pressure = 0;
  std::vector<NptSweep> sweeps;        ///< the NPT sweeps
  std::vector<NptSweep> quick;         ///< after each quick-compression step (pressure infinite)
  std::vector<NptPressure> pressures;  ///< every measure_every sweeps
  long quick_steps = 0, quick_kept = 0;
  double density_after_quick = 0;
  long tried = 0, kept = 0, cell_tried = 0, cell_kept = 0, pair_tests = 0;
  /// The event chains' counts; at a fixed density (no cell moves) βP·v̄ is
  /// density_after · chains.pressure_over_density().
  ChainCounts chains;
  double seconds = 0;
  NptStop stopped = NptStop::sweeps;
};

}  // namespace phipack
