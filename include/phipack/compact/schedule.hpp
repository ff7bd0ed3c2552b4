// A value that changes over a run's sweeps: the pressure of a compression (npt_compress,
// piston_compress), the temperature of an anneal (monte_carlo_compact, a piston under gravity).
// One type for all of them: knots (sweep, value), geometric between two knots, held before the
// first and after the last. Geometric, because what a compression or an anneal does depends on
// the ratio of pressures or temperatures, not on their difference: a decade takes as many sweeps
// at 10 as at 10⁵. The presets the library's own runs use are named values.
#pragma once

#include "phipack/core/types.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack {

class Schedule {
 public:
  /// One knot: the value at a sweep (0-based).
  struct Knot {
    long sweep = 0;
    double value = 0;
  };

  Schedule() = default;
  /// The value at every sweep.
  static Schedule constant(double value) { return Schedule().then(0, value); }
  /// `from` at sweep 0, `to` at sweep `over`, geometric in between (a from of 0 stays 0).
  static Schedule geometric(double from, double to, long over) { return Schedule().then(0, from).then(over, to); }

  /// Adds a knot after the others (at the same sweep as the last, it replaces it from there on:
  /// a step).
  Schedule& then(long sweep, double value) {
    knots_.push_back({sweep, value});
    return *this;
  }

  /// The value at sweep k: geometric between the knots around it, the first knot's before it,
  /// the last's after the last.
  [[nodiscard]] double at(long k) const {
    if (knots_.empty()) return 0;
    // The last knot at or before k: of two at one sweep, the later one is the step's value.
    const auto next = std::upper_bound(knots_.begin(), knots_.end(), k,
                                       [](long sweep, const Knot& knot) { return sweep < knot.sweep; });
    if (next == knots_.begin()) return knots_.front().value;
    const Knot& from = *(next - 1);
    if (next == knots_.end() || from.value == 0) return from.value;
    return from.value * std::pow(next->value / from.value, double(k - from.sweep) / double(next->sweep - from.sweep));
  }

  /// The schedule of a text "SWEEP:VALUE,SWEEP:VALUE,..." (knots in order, as `then` takes them:
  /// "0:20,40000:200,79999:1e6" is slow_ramp()). Throws invalid_input naming the knot it cannot
  /// read; the values are checked by validate.
  static Schedule parse(const std::string& text) {
    Schedule s;
    std::size_t at = 0;
    for (int knot = 0; at <= text.size(); ++knot) {
      const std::size_t end = std::min(text.find(',', at), text.size());
      const std::string item = text.substr(at, end - at);
      const std::size_t colon = item.find(':');
      long sweep = 0;
      double value = 0;
      bool read = colon != std::string::npos;
      try {
        std::size_t used_sweep = 0, used_value = 0;
        if (read) sweep = std::stol(item.substr(0, colon), &used_sweep);
        if (read) value = std::stod(item.substr(colon + 1), &used_value);
        read = read && used_sweep == colon && used_value == item.size() - colon - 1;
      } catch (const std::exception&) {
        read = false;
      }
      if (!read)
        throw invalid_input("phipack: schedule: knot " + std::to_string(knot) + " (\"" + item +
                            "\") is not SWEEP:VALUE, as in \"0:20,40000:200\"");
      s.then(sweep, value);
      at = end + 1;
    }
    return s;
  }

  [[nodiscard]] const std::vector<Knot>& knots() const { return knots_; }
  [[nodiscard]] bool empty() const { return knots_.empty(); }

  /// Throws invalid_input, naming `who` and `name`, unless there is a knot, sweeps are ≥ 0 and
  /// non-decreasing, and values are finite and > 0 (or ≥ 0 with `zero_allowed`; a geometric
  /// segment cannot rise from 0, so a 0 is followed by 0s, or by a step at its own sweep).
  void validate(const std::string& who, const std::string& name, bool zero_allowed = false) const {
    const std::string what = "phipack: " + who + ": " + name;
    if (knots_.empty()) throw invalid_input(what + " has no knot");
    for (std::size_t i = 0; i < knots_.size(); ++i) {
      const Knot& k = knots_[i];
      const std::string at = " (knot " + std::to_string(i) + ")";
      if (k.sweep < 0 || (i > 0 && k.sweep < knots_[i - 1].sweep))
        throw invalid_input(what + ": sweeps must be ≥ 0 and in order" + at);
      if (!std::isfinite(k.value) || !(k.value > 0 || (zero_allowed && k.value == 0)))
        throw invalid_input(what + (zero_allowed ? " must be finite and ≥ 0" : " must be finite and > 0") + at);
      if (i > 0 && knots_[i - 1].value == 0 && k.value != 0 && k.sweep != knots_[i - 1].sweep)
        throw invalid_input(what + ": a geometric schedule cannot rise from 0" + at);
    }
  }

  /// The jam's slow protocol (NptOptions::slow_ramp, phipack-jam --protocol slow): βP·v̄ from 20 to 200 over
  /// 40 000 sweeps, where the fluid still rearranges, then to 10⁶ at sweep 79 999.
  static Schedule slow_ramp() { return Schedule().then(0, 20).then(40000, 200).then(79999, 1e6); }
  /// The jam's pressure from a dilute fluid (NptOptions::dilute_ramp, phipack-jam's default) over a run of `sweeps`:
  /// βP·v̄ from 5 to 50 over its first half, where the fluid is compressed by the pressure
  /// rather than by quick compression, 200 at three quarters and 10⁶ at its last sweep.
  static Schedule dilute_ramp(long sweeps = 160000) {
    return Schedule().then(0, 5).then(sweeps / 2, 50).then(3 * sweeps / 4, 200).then(std::max(0L, sweeps - 1), 1e6);
  }
  /// The pour's anneal (MonteCarloOptions' defaults): the temperature from 0.3, a dense fluid at
  /// the top of a pile, to 10⁻⁴, nearly frozen, over 14 000 sweeps.
  static Schedule anneal() { return geometric(0.3, 1e-4, 14000); }

 private:
  std::vector<Knot> knots_;
};

}  // namespace phipack
