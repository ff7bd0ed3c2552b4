// Move sizes tuned towards an acceptance, and the counts they are tuned from: the pieces every
// Monte Carlo loop of compact/ shares (particle translations and turns per shape type, the
// periodic cell's moves, the piston's lid), after HOOMD-blue's tune::MoveSize and HPMCCounters.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace phipack {

/// Moves tried and kept over a sweep or a run.
struct MoveTally {
  long tried = 0, kept = 0;
  /// kept / tried, 0 before any trial.
  [[nodiscard]] double acceptance() const { return tried > 0 ? double(kept) / double(tried) : 0.0; }
  MoveTally& operator+=(const MoveTally& o) {
    tried += o.tried, kept += o.kept;
    return *this;
  }
};

namespace detail {

/// Moves tried and kept per (shape type, move kind), and the pair tests they cost: one thread's
/// counts in a sweep, a cache line apart from the next thread's (they are written per move).
struct alignas(64) MoveCounters {
  std::size_t kinds = 2;
  std::vector<long> tried, kept;  ///< at type · kinds + kind
  long pair_tests = 0;

  MoveCounters() = default;
  MoveCounters(std::size_t types, std::size_t kinds_of_move) { reset(types, kinds_of_move); }
  void reset(std::size_t types, std::size_t kinds_of_move) {
    kinds = kinds_of_move;
    tried.assign(types * kinds, 0);
    kept.assign(types * kinds, 0);
    pair_tests = 0;
  }
  void trial(std::size_t type, std::size_t kind) { ++tried[type * kinds + kind]; }
  void keep(std::size_t type, std::size_t kind) { ++kept[type * kinds + kind]; }
  /// The moves of every type and kind.
  [[nodiscard]] MoveTally total() const {
    MoveTally t;
    for (std::size_t k = 0; k < tried.size(); ++k) t.tried += tried[k], t.kept += kept[k];
    return t;
  }
  /// The moves of one kind, over every type.
  [[nodiscard]] MoveTally of_kind(std::size_t kind) const {
    MoveTally t;
    for (std::size_t k = kind; k < tried.size(); k += kinds) t.tried += tried[k], t.kept += kept[k];
    return t;
  }
};

/// Move sizes per (shape type, move kind). Once a size has been tried `every` times since it was
/// last tuned, it is scaled by its acceptance over the target, within [0.5, 1.5], and capped: too
/// many kept moves make it larger, too few smaller (a rare shape waits several sweeps).
class MoveSizes {
 public:
  /// `types` × kinds sizes; kind k starts at start[k] and stays at most cap[k].
  MoveSizes(std::size_t types, std::vector<double> start, std::vector<double> cap, double target, long every = 50)
      : kinds_(start.size()),
        cap_(std::move(cap)),
        target_(target),
        every_(every),
        tried_(types * kinds_, 0),
        kept_(types * kinds_, 0) {
    size_.reserve(types * kinds_);
    for (std::size_t t = 0; t < types; ++t) size_.insert(size_.end(), start.begin(), start.end());
  }
  [[nodiscard]] double size(std::size_t type, std::size_t kind) const { return size_[type * kinds_ + kind]; }
  [[nodiscard]] std::size_t types() const { return kinds_ > 0 ? size_.size() / kinds_ : 0; }
  void count(std::size_t type, std::size_t kind, long tried, long kept) {
    tried_[type * kinds_ + kind] += tried;
    kept_[type * kinds_ + kind] += kept;
  }
  /// Counts one thread's moves (their kinds are this tuner's).
  void count(const MoveCounters& c) {
    for (std::size_t k = 0; k < c.tried.size(); ++k) tried_[k] += c.tried[k], kept_[k] += c.kept[k];
  }
  void tune() {
    for (std::size_t k = 0; k < size_.size(); ++k) {
      if (tried_[k] < every_) continue;
      const double rate = double(kept_[k]) / double(tried_[k]);
      size_[k] = std::min(cap_[k % kinds_], size_[k] * std::clamp(rate / target_, 0.5, 1.5));
      tried_[k] = kept_[k] = 0;
    }
  }
  /// The mean size of a kind over the shape types.
  [[nodiscard]] double mean(std::size_t kind) const {
    const auto n = double(types());
    double sum = 0;
    for (std::size_t t = 0; t < types(); ++t) sum += size(t, kind) / n;
    return sum;
  }

 private:
  std::size_t kinds_;
  std::vector<double> size_, cap_;
  double target_;
  long every_;
  std::vector<long> tried_, kept_;
};

}  // namespace detail
}  // namespace phipack
