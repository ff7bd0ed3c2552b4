// Checkpoints of a pour: the whole state between two particles as text (the random stream, the
// active layer, the counters and every particle's pose in hexadecimal floating point), so a run
// killed at any moment resumes bit for bit. The options are not in it: a caller stores
// fingerprint(options) beside it and resumes only under the same (phipack-pour does).
#pragma once

#include "phipack/pour/pouring.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace phipack::pour {

inline std::string save_checkpoint(const Pouring& p) {
  std::ostringstream s;
  s.precision(17);
  const auto& st = p.stats_;
  s << "phipack-pour-state 3\n" << p.rng_ << '\n';
  s << p.layer_.h_max << ' ' << p.layer_.delta << ' ' << p.misses_in_row_ << ' ' << p.done_ << ' ' << p.room_.lid << ' '
    << st.cut << ' ' << st.levelled << ' ' << st.d_regenerated << '\n';
  s << st.placed << ' ' << st.attempts << ' ' << st.misses_total << ' ' << st.d_solves << ' ' << st.d_improved << ' '
    << st.d_rejected << ' ' << st.s_seconds << ' ' << st.d_seconds << ' ' << st.used_pairs << ' ' << st.evaluations
    << '\n';
  s << st.compact_rounds << ' ' << st.compact_steps << ' ' << st.compact_sweeps << ' ' << st.compact_seconds << ' '
    << st.compact_drop << ' ' << p.stages_.size() << '\n';
  for (const auto& g : p.stages_)
    s << g.what << ' ' << g.particles << ' ' << g.filling_factor << ' ' << g.seconds << '\n';
  s << p.particles().size() << '\n';
  for (const auto& q : p.particles()) {
    s << q.shape;
    for (int k = 0; k < 3; ++k) s << ' ' << std::hexfloat << q.pose.translation[k];
    for (int k = 0; k < 3; ++k) s << ' ' << q.pose.euler[k];
    s << std::defaultfloat << '\n';
  }
  return s.str();
}

/// Restores a state written by save_checkpoint into a Pouring made from the same options.
/// A text that is not such a state (damaged, truncated, counts beyond what the container can
/// hold, non-finite poses, shapes the options do not have) throws invalid_input and leaves the
/// pour as it was: everything is read first and taken over only once all of it is good.
inline void load_checkpoint(Pouring& p, const std::string& text) {
  std::istringstream s(text);
  std::string magic;
  int version = 0;
  s >> magic >> version;
  if (magic != "phipack-pour-state" || version < 1 || version > 3) throw invalid_input("not a phipack-pour checkpoint");
  const auto damaged = [](const char* what) { throw invalid_input(std::string("checkpoint is damaged: ") + what); };
  auto rng = p.rng_;
  auto layer = p.layer_;
  auto misses_in_row = p.misses_in_row_;
  auto done = p.done_;
  auto st = p.stats_;
  bool lid = false;
  s >> rng;
  s >> layer.h_max >> layer.delta >> misses_in_row >> done;
  if (version >= 2) s >> lid >> st.cut >> st.levelled >> st.d_regenerated;
  s >> st.placed >> st.attempts >> st.misses_total >> st.d_solves >> st.d_improved >> st.d_rejected >> st.s_seconds >>
      st.d_seconds >> st.used_pairs >> st.evaluations;
  if (!s || !std::isfinite(layer.h_max) || !std::isfinite(layer.delta)) damaged("its counters");
  // No count is trusted before it is compared with what the container can hold.
  const double most = 10 * Pouring::max_room;
  std::vector<Stage> stages;
  if (version >= 3) {
    std::size_t count = 0;
    s >> st.compact_rounds >> st.compact_steps >> st.compact_sweeps >> st.compact_seconds >> st.compact_drop >> count;
    if (!s || double(count) > most) damaged("its stage count");
    for (std::size_t k = 0; k < count; ++k) {
      Stage g;
      s >> g.what >> g.particles >> g.filling_factor >> g.seconds;
      if (!s) damaged("a stage");
      stages.push_back(g);
    }
  }
  std::size_t n = 0;
  s >> n;
  if (!s || double(n) > most) damaged("its particle count");
  std::vector<std::pair<int, Pose<double>>> particles;
  for (std::size_t i = 0; i < n; ++i) {
    int shape = 0;
    std::string v[6];
    s >> shape;
    for (auto& x : v) s >> x;
    if (!s || shape < 0 || shape >= int(p.shapes().size())) damaged("a particle's shape");
    Pose<double> pose;
    for (int k = 0; k < 3; ++k) pose.translation[k] = std::strtod(v[k].c_str(), nullptr);
    for (int k = 0; k < 3; ++k) pose.euler[k] = std::strtod(v[3 + k].c_str(), nullptr);
    if (!pose.translation.allFinite() || !pose.euler.allFinite()) damaged("a particle's pose");
    particles.emplace_back(shape, pose);
  }
  p.rng_ = rng;
  p.layer_ = layer;
  p.misses_in_row_ = misses_in_row;
  p.done_ = done;
  p.room_.lid = lid;
  p.stats_ = st;
  p.stages_ = std::move(stages);
  p.pile_.clear();
  for (const auto& [shape, pose] : particles) p.pile_.add(p.pile_.make_particle(shape, pose));
}

}  // namespace phipack::pour
