// A packing as one value: the shapes, which shape each object is, where each object is, which
// objects are members of one composed object, and the container. Certify, both compactions, the
// pour and the platform planner take and return it, so a packing built by one is the input of
// the next, and it is checked once, here, rather than by every algorithm again.
//
// The container is the cuboid [0, l] × [0, w] × [0, h] with walls (Container) or a periodic cell
// (PeriodicCell: no walls, every object repeated by the lattice); a packing with neither is a set
// of objects in free space. An algorithm states which it accepts (require_container,
// require_periodic_cell).
#pragma once

#include "phipack/core/placement.hpp"
#include "phipack/scene/objects.hpp"
#include "phipack/scene/periodic_cell.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phipack {

/// The cuboid [0, size.x] × [0, size.y] × [0, size.z] with walls; `lid` false leaves the top
/// (z = size.z) open, as a pour fills a box before the lid goes on.
struct Container {
  Vec3<double> size = Vec3<double>::Zero();
  bool lid = true;
};

/// Object i is shapes()[shape_index(i)] at placement(i). Objects that share an owner are the
/// members of one composed object: they may overlap each other and are not checked against each
/// other. Shape is a convex shape, a union of shapes or a ShapeSet of them.
template <class Shape>
class Packing {
 public:
  using shape_type = Shape;

  Packing() = default;
  /// Throws invalid_input, naming what is wrong, unless there is one shape index in range and one
  /// owner (or none at all) per placement, every placement is finite with a proper rotation, and
  /// the container, if any, has finite positive sides.
  Packing(std::vector<Shape> shapes, std::vector<int> shape_of, std::vector<Placement<double>> placements,
          std::optional<Container> container = std::nullopt, std::vector<int> owner = {})
      : shapes_(std::move(shapes)),
        shape_of_(std::move(shape_of)),
        placements_(std::move(placements)),
        owner_(std::move(owner)),
        container_(std::move(container)) {
    if (shape_of_.size() != placements_.size())
      throw invalid_input("phipack: a packing needs one shape index per placement (" +
                          std::to_string(shape_of_.size()) + " indices, " + std::to_string(placements_.size()) +
                          " placements)");
    if (!owner_.empty() && owner_.size() != placements_.size())
      throw invalid_input("phipack: a packing needs one owner per placement, or none (" +
                          std::to_string(owner_.size()) + " owners, " + std::to_string(placements_.size()) +
                          " placements)");
    for (std::size_t i = 0; i < shape_of_.size(); ++i)
      if (shape_of_[i] < 0 || std::size_t(shape_of_[i]) >= shapes_.size())
        throw invalid_input("phipack: object " + std::to_string(i) + " of a packing has shape index " +
                            std::to_string(shape_of_[i]) + ", and there are " + std::to_string(shapes_.size()) +
                            " shapes");
    for (const auto& p : placements_) check_placement(p, "a placement of a packing");
    if (container_) check_container(*container_);
  }
  /// The same in a periodic cell: object i is at placement(i) and at each of its images.
  Packing(std::vector<Shape> shapes, std::vector<int> shape_of, std::vector<Placement<double>> placements,
          PeriodicCell cell, std::vector<int> owner = {})
      : Packing(std::move(shapes), std::move(shape_of), std::move(placements), std::nullopt, std::move(owner)) {
    cell_ = std::move(cell);
  }

  [[nodiscard]] std::size_t size() const { return placements_.size(); }
  [[nodiscard]] bool empty() const { return placements_.empty(); }
  [[nodiscard]] const std::vector<Shape>& shapes() const { return shapes_; }
  [[nodiscard]] const std::vector<int>& shape_of() const { return shape_of_; }
  [[nodiscard]] int shape_index(std::size_t i) const { return shape_of_[i]; }
  /// The shape of object i.
  [[nodiscard]] const Shape& shape(std::size_t i) const { return shapes_[std::size_t(shape_of_[i])]; }
  [[nodiscard]] const std::vector<Placement<double>>& placements() const { return placements_; }
  [[nodiscard]] const Placement<double>& placement(std::size_t i) const { return placements_[i]; }
  /// One owner per object, or empty when every object is its own.
  [[nodiscard]] const std::vector<int>& owner() const { return owner_; }
  [[nodiscard]] bool same_owner(std::size_t i, std::size_t j) const {
    return !owner_.empty() && owner_[i] == owner_[j];
  }
  [[nodiscard]] const std::optional<Container>& container() const { return container_; }
  /// The periodic cell, when the packing is periodic (then it has no container).
  [[nodiscard]] const std::optional<PeriodicCell>& periodic_cell() const { return cell_; }

  /// The container, or invalid_input naming `who` when the packing has none.
  [[nodiscard]] const Container& require_container(const char* who) const {
    if (!container_) throw invalid_input(std::string("phipack: ") + who + " needs a packing with a container");
    return *container_;
  }
  /// The periodic cell, or invalid_input naming `who` when the packing is not periodic.
  [[nodiscard]] const PeriodicCell& require_periodic_cell(const char* who) const {
    if (!cell_) throw invalid_input(std::string("phipack: ") + who + " needs a packing in a periodic cell");
    return *cell_;
  }

  /// Moves object i (checked as the constructor checks).
  void set_placement(std::size_t i, const Placement<double>& p) {
    check_placement(p, "a placement of a packing");
    placements_.at(i) = p;
  }
  /// Every object at once: one placement per object, each checked.
  void set_placements(std::vector<Placement<double>> placements) {
    if (placements.size() != placements_.size())
      throw invalid_input("phipack: set_placements needs one placement per object of the packing");
    for (const auto& p : placements) check_placement(p, "a placement of a packing");
    placements_ = std::move(placements);
  }
  /// Walls (or none): a periodic cell the packing had is dropped.
  void set_container(std::optional<Container> container) {
    if (container) check_container(*container);
    container_ = std::move(container);
    cell_.reset();
  }
  /// A periodic cell (checked when it was made): a container the packing had is dropped.
  void set_periodic_cell(PeriodicCell cell) {
    cell_ = std::move(cell);
    container_.reset();
  }

 private:
  static void check_container(const Container& c) {
    detail::require_finite(c.size, "a packing's container");
    if (!(c.size.array() > 0).all()) throw invalid_input("phipack: a packing's container needs positive sides");
  }

  std::vector<Shape> shapes_;
  std::vector<int> shape_of_;
  std::vector<Placement<double>> placements_;
  std::vector<int> owner_;
  std::optional<Container> container_;
  std::optional<PeriodicCell> cell_;
};

/// The share of the container's or the periodic cell's volume its objects fill (members of one
/// composed object counted each); invalid_input for a packing with neither.
template <class Shape>
double density(const Packing<Shape>& packing) {
  double volume = 0;
  for (std::size_t i = 0; i < packing.size(); ++i) volume += detail::volume_of(packing.shape(i));
  if (packing.periodic_cell()) return volume / packing.periodic_cell()->volume();
  const auto& box = packing.require_container("density");
  return volume / box.size.prod();
}

}  // namespace phipack
