// The options of the LP compaction (compact(): trust region, floor, steps, blocks) and what it
// reports, step by step and in all.
#pragma once

#include "phipack/compact/compaction_scene.hpp"
#include "phipack/lp/linear_program.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace phipack {

/// Sequential linear programming's options (the container is the packing's; the rest of what
/// both compactions share is in CompactionSettings).
struct CompactionOptions : CompactionSettings {
  /// Trust region per translation coordinate, in the packing's length unit. 0 (default): 0.02 × the
  /// mean bounding radius.
  double step = 0;
  double turn = 0.02;   ///< trust region per rotation-vector coordinate, radians (default 0.02)
  double floor = 0.02;  ///< stop when the trust region has shrunk below this share of its start (default 0.02)
  int max_steps = 100;  ///< at most this many steps (default 100)
  /// Objects per block (about): larger packings are solved block by block, the rest fixed (an LP's
  /// cost grows faster than its size). 0: one LP over all. Default 400.
  int block_particles = 400;

  /// Throws invalid_input naming the first bad field.
  void validate(std::size_t objects) const {
    validate_settings(objects, "compact");
    if (!(step >= 0) || !std::isfinite(step)) throw invalid_input("phipack: compact: step must be finite and ≥ 0");
    if (!(turn >= 0) || !std::isfinite(turn)) throw invalid_input("phipack: compact: turn must be finite and ≥ 0");
    if (!(floor > 0 && floor <= 1)) throw invalid_input("phipack: compact: floor must lie in (0, 1]");
    if (max_steps < 0) throw invalid_input("phipack: compact: max_steps must be ≥ 0");
    if (block_particles < 0) throw invalid_input("phipack: compact: block_particles must be ≥ 0");
  }
};

struct CompactionStep {
  int step = 0;
  int moved = 0;       ///< particles whose move was kept in full
  int backed_off = 0;  ///< particles whose move was halved or undone
  std::size_t pairs = 0, rows = 0, columns = 0;
  double potential = 0;  ///< volume-weighted mean height of the centres (along −gravity) after the step
  double predicted = 0;  ///< the drop the LP predicted
  double drop = 0;       ///< the drop kept after backing off
  double step_size = 0, turn = 0;
  double lp_seconds = 0, distance_seconds = 0, seconds = 0;  ///< seconds: since the compaction began
  lp::LpStatus status = lp::LpStatus::optimal;               ///< of the last block whose LP failed, if any
  int lp_iterations = 0;
  int blocks = 0;         ///< LPs solved in the step
  int failed_blocks = 0;  ///< LPs the backend did not solve (their particles stay put)
};

/// Why a compaction ended.
enum class CompactionStop {
  converged,  ///< the trust region shrank below its floor
  max_steps,  ///< CompactionOptions::max_steps steps were taken
  time,       ///< the time limit was reached
};

struct CompactionReport {
  double potential_before = 0, potential_after = 0;
  std::vector<CompactionStep> steps;
  double seconds = 0;
  CompactionStop stopped = CompactionStop::converged;
};

}  // namespace phipack
