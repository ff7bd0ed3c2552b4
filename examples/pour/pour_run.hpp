// How phipack-pour runs one pour: with a progress line, a checkpoint every few seconds (and at
// the end), and a resume from the last checkpoint of the same options.
#pragma once

#include "pour_output.hpp"

#include <unistd.h>

#include <chrono>
#include <fstream>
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
  p.on_compaction_step = [&](const pour::CompactionStepInfo& c) {
    board.update(k, fmt::format("{} compaction round {}, {} {} {}: {} {:.2f}, {:.0f} s", run.name, c.round, c.method,
                                c.method[0] == 'l' ? "step" : "sweep", c.step,
                                c.method[0] == 'n' ? "lid" : "mean centre height", c.potential * p.unit(), elapsed()));
  };
  while (!p.done()) {
    p.step();
    board.update(
        k, fmt::format("{} {} {:>6} particles, height {:.0f}/{:.0f}{}, {:.0f} s", run.name,
                       bar(p.height_reached() / run.options.container[2]), p.particles().size(), p.height_reached(),
                       run.options.container[2], p.levelling() ? ", levelling" : "", elapsed()));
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
