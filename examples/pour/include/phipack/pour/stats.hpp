// Counters of a pour: what each algorithm did and how long it took (in the summary and the
// checkpoint; none of them changes the packing).
#pragma once

namespace phipack::pour {

struct Stats {
  long used_pairs = 0, evaluations = 0, placed = 0, attempts = 0, misses_total = 0, d_solves = 0, d_improved = 0,
       d_rejected = 0;
  long d_regenerated = 0;  ///< D rounds solved again with neighbours the screening had left out
  long cut = 0;            ///< particles deleted by step 10 before levelling
  long levelled = 0;       ///< particles placed under the lid
  double s_seconds = 0, d_seconds = 0;
  long compact_rounds = 0;  ///< compaction rounds done
  long compact_steps = 0;   ///< LP steps in them
  long compact_sweeps = 0;  ///< Monte Carlo sweeps in them
  double compact_seconds = 0;
  double compact_drop = 0;  ///< the volume-weighted mean drop of the centres they gave, normalised units

  /// Adds the counters of one D run (D runs side by side, each into its own Stats).
  void add_d(const Stats& s) {
    d_solves += s.d_solves;
    d_improved += s.d_improved;
    d_rejected += s.d_rejected;
    d_regenerated += s.d_regenerated;
    used_pairs += s.used_pairs;
    evaluations += s.evaluations;
  }
};

}  // namespace phipack::pour
