// How phipack-pour runs one pour: with a progress line, a checkpoint every few seconds (and at
// the end), and a resume from the last checkpoint of the same options.
#pragma once

#include "pour_output.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

namespace phipack_pour {

/// One progress line per run, printed together: rewritten in place on a terminal, every ten
/// seconds into a log.
struct ProgressBoard {
  std::mutex mutex;
  std::vector<std::string> lines;
  std::chrono::steady_clock::time_point last{};
  bool tty = isatty(2) != 0;
  bool quiet = false;
  void update(std::size_t k, std::string text, bool force = false) {
    if (quiet) return;
    std::lock_guard lock(mutex);
    lines[k] = std::move(text);
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last < std::chrono::milliseconds(tty ? 250 : 10000)) return;
    last = now;
    std::string all;
    for (const auto& l : lines) all += (all.empty() ? "" : " | ") + l;
    if (tty)
      fmt::print(stderr, "\r{:<150}", all);
    else
      fmt::print(stderr, "{}\n", all);
  }
};

inline std::string bar(double fraction, int width = 20) {
  const int full = std::clamp(int(fraction * width + 0.5), 0, width);
  return "[" + std::string(std::size_t(full), '#') + std::string(std::size_t(width - full), '.') + "]";
}

/// A stage's pace for the progress line: its rate over the last two minutes, and the time left
/// at that rate. `done` and `total` are in the stage's own units (a pour's height, a round's
/// sweeps), `count` what is counted alongside (particles); the recent window follows a stage
/// whose cost per unit changes as it goes (a pour's first layers fall into an empty box).
class Pace {
 public:
  using Clock = std::chrono::steady_clock;
  /// Starts (or restarts) the stage at `done` of its units and `count`.
  void start(double done, double count = 0) {
    samples_.clear();
    samples_.push_back({Clock::now(), done, count});
  }
  /// Records the stage at `done` and `count`, at most one sample a second.
  void update(double done, double count = 0) {
    const auto now = Clock::now();
    if (samples_.empty() || now - samples_.back().time >= std::chrono::seconds(1)) {
      samples_.push_back({now, done, count});
    } else {
      samples_.back().done = done, samples_.back().count = count;  // the newest state, its time kept
    }
    while (samples_.size() > 2 && now - samples_[1].time > window) samples_.pop_front();
  }
  /// The seconds left to reach `total`, at the window's rate; NaN before 2 s of progress.
  [[nodiscard]] double seconds_left(double total) const {
    const Span r = recent();
    if (!(r.done > 0) || r.seconds < 2) return std::numeric_limits<double>::quiet_NaN();
    return std::max(0.0, r.seconds * (total - samples_.back().done) / r.done);
  }
  /// Seconds a unit of `count` over the window; NaN before any.
  [[nodiscard]] double seconds_per_count() const {
    const Span r = recent();
    return r.count > 0 ? r.seconds / r.count : std::numeric_limits<double>::quiet_NaN();
  }
  /// Units counted a second over the window; NaN before a second of it.
  [[nodiscard]] double rate() const {
    const Span r = recent();
    return r.seconds >= 1 ? r.done / r.seconds : std::numeric_limits<double>::quiet_NaN();
  }

  std::chrono::seconds window{120};

 private:
  struct Sample {
    Clock::time_point time;
    double done, count;
  };
  struct Span {
    double seconds, done, count;
  };
  /// What the window holds: seconds, progress and count from its oldest sample to its newest.
  [[nodiscard]] Span recent() const {
    if (samples_.size() < 2) return {0, 0, 0};
    const Sample &a = samples_.front(), &b = samples_.back();
    return {std::chrono::duration<double>(b.time - a.time).count(), b.done - a.done, b.count - a.count};
  }
  std::deque<Sample> samples_;
};

/// `value` with `digits` decimals; "?" for NaN.
inline std::string number_text(double value, int digits) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, digits) : "?";
}

/// "1 h 05 min", "12 min", "3 min 20 s", "40 s"; "?" for NaN.
inline std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{} h {:02} min", s / 3600, (s % 3600) / 60);
  if (s >= 600) return fmt::format("{} min", (s + 30) / 60);
  if (s >= 60) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} s", s);
}

struct RunSettings {
  double checkpoint_seconds = 20;
  bool fresh = false;   ///< ignore a checkpoint and start again
  long kill_after = 0;  ///< testing: stop after this many particles, as if killed
};

/// Seconds spent by earlier, interrupted runs, after loading the checkpoint into p (0 without one).
inline double resume(pour::Pouring& p, const std::filesystem::path& state, const std::string& print) {
  std::ifstream in(state);
  std::string saved_print, seconds_line;
  std::getline(in, saved_print);
  std::getline(in, seconds_line);
  if (saved_print != print) throw std::runtime_error(state.string() + " belongs to other options; use --fresh");
  const double before = std::stod(seconds_line);
  std::stringstream rest;
  rest << in.rdbuf();
  pour::load_checkpoint(p, rest.str());
  return before;
}

/// Pours run k to the end and writes its outputs, returning its summary; nothing when it was
/// stopped by kill_after (its checkpoint written).
inline std::optional<nlohmann::json> pour_with_checkpoints(const Run& run, std::size_t k, const RunSettings& settings,
                                                           ProgressBoard& board) {
  std::filesystem::create_directories(run.dir);
  pour::Pouring p(run.options);
  const auto state = run.dir / "checkpoint.state";
  const std::string print = pour::fingerprint(run.options);
  double before = 0;
  if (!settings.fresh && std::filesystem::exists(state)) {
    before = resume(p, state, print);
    board.update(k, fmt::format("{}: resumed at {} particles", run.name, p.particles().size()), true);
  }
  const auto start = std::chrono::steady_clock::now();
  auto last_save = start;
  const auto elapsed = [&] {
    return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const auto save = [&] {
    phipack_examples::write_atomically(
        state.string(), print + "\n" + fmt::format("{:.17g}", elapsed()) + "\n" + pour::save_checkpoint(p));
  };
  // The pour's pace is by the height still to fill, a round's by its sweeps (or LP steps).
  Pace pour_pace, round_pace;
  pour_pace.start(p.height_reached(), double(p.particles().size()));
  int round = -1;
  p.on_compaction_step = [&](const pour::CompactionStepInfo& c) {
    if (c.round != round) round = c.round, round_pace.start(double(c.step));  // its first report
    round_pace.update(double(c.step));
    board.update(
        k, fmt::format("{} compaction round {}/{}, {} {} {}/{} ({}/s, {} left): {} {:.2f}, {:.0f} s", run.name, c.round,
                       run.options.compact_rounds, c.method, c.method[0] == 'l' ? "step" : "sweep", c.step, c.steps,
                       number_text(round_pace.rate(), 1), duration_text(round_pace.seconds_left(double(c.steps))),
                       c.method[0] == 'n' ? "lid" : "mean centre height", c.potential * p.unit(), elapsed()));
  };
  while (!p.done()) {
    p.step();
    pour_pace.update(p.height_reached(), double(p.particles().size()));
    const double each = 1e3 * pour_pace.seconds_per_count();
    const std::string pace = p.levelling()
                                 ? ", levelling"
                                 : fmt::format(", {} ms a particle, {} left", number_text(each, 1),
                                               duration_text(pour_pace.seconds_left(run.options.container[2])));
    board.update(k, fmt::format("{} {} {:>6} particles, height {:.0f}/{:.0f}{}, {:.0f} s", run.name,
                                bar(p.height_reached() / run.options.container[2]), p.particles().size(),
                                p.height_reached(), run.options.container[2], pace, elapsed()));
    const auto now = std::chrono::steady_clock::now();
    if (now - last_save > std::chrono::duration<double>(settings.checkpoint_seconds)) {
      save();
      last_save = now;
    }
    if (settings.kill_after > 0 && long(p.particles().size()) >= settings.kill_after) {
      save();
      return std::nullopt;
    }
  }
  save();
  auto summary = finish(run, p, elapsed());
  board.update(k, fmt::format("{}: done", run.name), true);
  return summary;
}

}  // namespace phipack_pour
