// Checkpoints of a pour: the whole state between two particles as text (the random stream, the
// active layer, the counters and every particle's pose in hexadecimal floating point), so a run
// killed at any moment resumes bit for bit. The options are not in it: a caller stores
// fingerprint(options) beside it and resumes only under the same (phipack-pour does).
#pragma once

#include "phipack/pour/pouring.hpp"

#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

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
inline void load_checkpoint(Pouring& p, const std::string& text) {
  std::istringstream s(text);
  std::string magic;
  int version = 0;
  s >> magic >> version;
  if (magic != "phipack-pour-state" || version < 1 || version > 3)
    throw std::runtime_error("not a phipack-pour checkpoint");
  auto& st = p.stats_;
  s >> p.rng_;
  s >> p.layer_.h_max >> p.layer_.delta >> p.misses_in_row_ >> p.done_;
  p.room_.lid = false;
  if (version >= 2) s >> p.room_.lid >> st.cut >> st.levelled >> st.d_regenerated;
  s >> st.placed >> st.attempts >> st.misses_total >> st.d_solves >> st.d_improved >> st.d_rejected >> st.s_seconds >>
      st.d_seconds >> st.used_pairs >> st.evaluations;
  p.stages_.clear();
  if (version >= 3) {
    std::size_t stages = 0;
    s >> st.compact_rounds >> st.compact_steps >> st.compact_sweeps >> st.compact_seconds >> st.compact_drop >> stages;
    p.stages_.resize(stages);
    for (auto& g : p.stages_) s >> g.what >> g.particles >> g.filling_factor >> g.seconds;
  }
  std::size_t n = 0;
  s >> n;
  p.pile_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    int shape = 0;
    std::string v[6];
    s >> shape;
    for (auto& x : v) s >> x;
    if (!s || shape < 0 || shape >= int(p.shapes().size())) throw std::runtime_error("checkpoint is damaged");
    Pose<double> pose;
    for (int k = 0; k < 3; ++k) pose.translation[k] = std::strtod(v[k].c_str(), nullptr);
    for (int k = 0; k < 3; ++k) pose.euler[k] = std::strtod(v[3 + k].c_str(), nullptr);
    p.pile_.add(p.pile_.make_particle(shape, pose));
  }
}

}  // namespace phipack::pour
