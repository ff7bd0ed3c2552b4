// The pile: the particles poured so far, their shapes (normalised units) and the incremental cell
// grid that finds a particle's neighbours. Algorithms S and D read it; only the pouring adds to it.
#pragma once

#include "phipack/pour/options.hpp"

#include <phipack/core/placement.hpp>
#include <phipack/distance/signed_distance.hpp>
#include <phipack/phi/containment.hpp>
#include <phipack/scene/cell_grid.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace phipack::pour {

struct Particle {
  int shape;  ///< index into Pile::shapes()
  Pose<double> pose;
  double radius;  ///< bounding radius, normalised units
  double bottom;  ///< lowest point (exact), normalised units
  double top;     ///< highest point (exact)
};

/// The normalised container: l × w × h in units of the mean Feret diameter, with or without the
/// lid of levelling.
struct Room {
  double L = 1, W = 1, H = 1;
  bool lid = false;
  /// Ω*'s height for a particle of bounding radius R: Duriagina 2023's H + 2R, or h under the lid.
  [[nodiscard]] double top(double R) const { return lid ? H : H + 2 * R; }
};

class Pile {
 public:
  Pile() = default;
  /// An empty pile of particles of `shapes` in `room`: cells of side 2·(largest bounding radius)
  /// over the container and above it.
  Pile(std::vector<Poly> shapes, const Room& room) : shapes_(std::move(shapes)) {
    for (const auto& s : shapes_) max_radius_ = std::max(max_radius_, s.bounding_radius());
    const double cell = 2 * max_radius_;
    grid_ = CellGrid<double>(Vec3<double>::Zero(), cell,
                             CellGrid<double>::checked_counts({std::ceil(room.L / cell), std::ceil(room.W / cell),
                                                               std::ceil((room.H + 4 * max_radius_) / cell) + 1}));
  }

  [[nodiscard]] const std::vector<Poly>& shapes() const { return shapes_; }
  [[nodiscard]] const Poly& shape(int k) const { return shapes_[std::size_t(k)]; }
  [[nodiscard]] const std::vector<Particle>& particles() const { return particles_; }
  [[nodiscard]] const Particle& operator[](int i) const { return particles_[std::size_t(i)]; }
  [[nodiscard]] double max_radius() const { return max_radius_; }

  /// A particle of shape `shape` at `pose`, with its exact lowest and highest points.
  [[nodiscard]] Particle make_particle(int shape, const Pose<double>& pose) const {
    const auto& s = shapes_[std::size_t(shape)];
    const auto at = to_placement(pose);
    const Vec3<double> up(0, 0, 1);
    // support_value of a placed shape includes n·v: the lowest point is −h(−e_z), the highest h(e_z).
    return {shape, pose, s.bounding_radius(), -support_value(s, at, Vec3<double>(-up)), support_value(s, at, up)};
  }

  void add(const Particle& p) {
    grid_.insert(int(particles_.size()), p.pose.translation);
    particles_.push_back(p);
  }
  /// Empties the pile (the shapes and the grid's shape stay).
  void clear() {
    particles_.clear();
    grid_.clear();
  }

  /// Particles whose centre lies within `radius` (per coordinate) of c, skipping those whose top
  /// is below `above` (the frozen ones).
  void query(const Vec3<double>& c, double radius, double above, std::vector<int>& out) const {
    const Vec3<double> r = Vec3<double>::Constant(radius);
    for_each_active(c - r, c + r, above, [&](int id) {
      if ((particles_[std::size_t(id)].pose.translation - c).cwiseAbs().maxCoeff() <= radius) out.push_back(id);
    });
  }

  /// Duriagina 2023's Ξ of algorithm S: active particles (top not below `above`) whose x-y extent
  /// overlaps that of a particle of radius R at (x, y), with centres up to `up_to` + the largest radius.
  void column(double x, double y, double R, double above, double up_to, std::vector<int>& out) const {
    const double reach = R + max_radius_;
    for_each_active({x - reach, y - reach, -1e300}, {x + reach, y + reach, up_to + max_radius_}, above, [&](int id) {
      const auto& q = particles_[std::size_t(id)];
      if (std::abs(q.pose.translation[0] - x) < R + q.radius && std::abs(q.pose.translation[1] - y) < R + q.radius)
        out.push_back(id);
    });
  }

 private:
  /// Calls f(id) for every particle in the cells that hold centres in lo..hi whose top is not below
  /// `above`: cells wholly below the layer are never visited.
  template <class F>
  void for_each_active(const Vec3<double>& lo, const Vec3<double>& hi, double above, F&& f) const {
    const Vec3<double> from(lo[0], lo[1], std::max(lo[2], above - max_radius_));
    grid_.for_each_in_box(from, hi, [&](int id) {
      if (particles_[std::size_t(id)].top >= above) f(id);
    });
  }

  std::vector<Poly> shapes_;
  double max_radius_ = 0;
  CellGrid<double> grid_;
  std::vector<Particle> particles_;
};

/// Step 10: the particles of the pile proven wholly inside the room (by the walls' proven slacks,
/// with no tolerance), by index.
inline std::vector<int> proven_inside(const Pile& pile, const Room& room) {
  std::vector<int> keep;
  const auto& all = pile.particles();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& p = all[i];
    const auto slack =
        proven_face_slacks(pile.shape(p.shape), to_placement(p.pose), Vec3<double>(room.L, room.W, room.H));
    if (*std::min_element(slack.begin(), slack.end()) >= 0) keep.push_back(int(i));
  }
  return keep;
}

}  // namespace phipack::pour
