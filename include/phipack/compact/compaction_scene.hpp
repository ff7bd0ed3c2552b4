// What both compactions share: the settings every method has (CompactionSettings), the scene as
// they measure it once they have checked it (CompactionScene), and a placement moved by a
// displacement and a rotation vector.
#pragma once

#include "phipack/core/thread_crew.hpp"
#include "phipack/scene/packing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

namespace phipack {

/// The settings of every compaction method (CompactionOptions, MonteCarloOptions). The container
/// and its lid are the packing's.
struct CompactionSettings {
  /// The direction the potential falls along (any length but 0). Default: down, −z.
  Vec3<double> gravity{0, 0, -1};
  /// The gap every pair keeps, in the packing's length unit. 0 (default): the method's own, a
  /// multiple of the mean bounding radius R̄ — 2e-6 R̄ for the LP (its rows are first order and
  /// its solver meets them to about 1e-9 of its unit), 1e-7 R̄ for Monte Carlo (each move is
  /// proven exactly).
  double margin = 0;
  /// Per object, 1 if it may move. Default (empty): every object.
  std::vector<char> movable;
  /// Wall-time limit in seconds, checked between steps or sweeps. Default: none.
  double seconds = std::numeric_limits<double>::infinity();
  /// Threads for the distances (LP) or the cells of one colour (Monte Carlo); the result does not
  /// depend on it. Default 1.
  int threads = 1;

  /// Throws invalid_input naming the first bad field (`who` names the method).
  void validate_settings(std::size_t objects, const std::string& who) const {
    detail::require_finite(gravity, (who + ": gravity").c_str());
    if (!(gravity.norm() > 0)) throw invalid_input("phipack: " + who + ": gravity must not be zero");
    if (!(margin >= 0) || !std::isfinite(margin))
      throw invalid_input("phipack: " + who + ": margin must be finite and ≥ 0");
    if (!movable.empty() && movable.size() != objects)
      throw invalid_input("phipack: " + who + ": movable needs one entry per object (" +
                          std::to_string(movable.size()) + " for " + std::to_string(objects) + ")");
    if (!(seconds >= 0)) throw invalid_input("phipack: " + who + ": seconds must be ≥ 0");
    if (threads < 1) throw invalid_input("phipack: " + who + ": threads must be ≥ 1");
  }
  [[nodiscard]] bool is_movable(std::size_t i) const { return movable.empty() || movable[i] != 0; }
};

namespace detail {

/// The scene as both compactions measure it: bounding radius and volume per object, their
/// totals, and the unit vector against gravity.
struct CompactionScene {
  std::vector<double> radius, volume;  ///< bounding radius and volume per object
  double total_volume = 0, mean_radius = 0, largest_radius = 0;
  int shape_count = 0;  ///< 1 + the largest shape index used
  Vec3<double> up;      ///< against gravity, unit
  Container box;

  /// The volume-weighted mean height of the centres.
  [[nodiscard]] double potential(const std::vector<Placement<double>>& at) const {
    double p = 0;
    for (std::size_t i = 0; i < at.size(); ++i) p += volume[i] * up.dot(at[i].translation);
    return p / total_volume;
  }
};

template <class Shape>
CompactionScene compaction_scene(const Packing<Shape>& packing, const CompactionSettings& settings,
                                 const std::string& who) {
  settings.validate_settings(packing.size(), who);
  CompactionScene scene;
  scene.box = packing.require_container(who.c_str());
  const std::size_t n = packing.size();
  scene.radius.resize(n);
  scene.volume.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    scene.radius[i] = radius_of(packing.shape(i));
    scene.volume[i] = volume_of(packing.shape(i));
    scene.total_volume += scene.volume[i];
    scene.mean_radius += scene.radius[i];
    scene.largest_radius = std::max(scene.largest_radius, scene.radius[i]);
    scene.shape_count = std::max(scene.shape_count, packing.shape_index(i) + 1);
  }
  if (n > 0) scene.mean_radius /= double(n);
  scene.up = -settings.gravity.normalized();
  return scene;
}

/// What the compactions in a periodic cell need of the objects' sizes.
struct ParticleSizes {
  std::vector<double> radius;  ///< each object's bounding radius
  double largest = 0, mean = 0;
  double volume = 0;  ///< of all objects
};

template <class Shape>
ParticleSizes particle_sizes(const Packing<Shape>& packing) {
  ParticleSizes s;
  const std::size_t n = packing.size();
  s.radius.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.radius[i] = radius_of(packing.shape(i));
    s.largest = std::max(s.largest, s.radius[i]);
    s.mean += s.radius[i] / double(n);
    s.volume += volume_of(packing.shape(i));
  }
  return s;
}

/// Seconds since it was made.
class Stopwatch {
 public:
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// What a compaction's run works on: the packing, the placements it changes (written back to the
/// packing at the end), the scene as measured, and the threads.
template <class Shape>
struct CompactionContext {
  const Packing<Shape>& packing;
  std::vector<Placement<double>>& at;
  const CompactionScene& scene;
  ThreadCrew& crew;
  std::size_t n;  ///< objects
};

/// The scene and the options checked (invalid_input naming the first bad field), and the
/// placements to work on.
template <class Shape, class Options>
std::pair<CompactionScene, std::vector<Placement<double>>> prepare_compaction(const Packing<Shape>& packing,
                                                                              const Options& options,
                                                                              const std::string& who) {
  CompactionScene scene = compaction_scene(packing, options, who);
  options.validate(packing.size());
  return {std::move(scene), packing.placements()};
}

/// The placement moved by s·(Δx, ω): translation + s·Δx, rotation exp(s·ω) · rotation.
inline Placement<double> moved(const Placement<double>& p, const Vec3<double>& dx, const Vec3<double>& w, double s) {
  Placement<double> q = p;
  q.translation += s * dx;
  const double angle = s * w.norm();
  if (angle > 0) {
    q.rotation = Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix() * p.rotation;
    // Re-orthonormalise: many small turns must not let the rotation drift from SO(3).
    const Eigen::Quaterniond qq(q.rotation);
    q.rotation = qq.normalized().toRotationMatrix();
  }
  return q;
}

}  // namespace detail
}  // namespace phipack
