// What the scene layer asks of one object, whatever it is: a convex shape, a union of convex
// parts, or a member of a ShapeSet of either. Certify, both compactions and the pour see objects
// only through these, so a new kind of object needs no change in them.
#pragma once

#include "phipack/phi/containment.hpp"
#include "phipack/scene/shape_set.hpp"

#include <limits>
#include <variant>

namespace phipack::detail {

/// f(convex part, its world placement) for each convex part of the object at `at`: the shape
/// itself, each part of a union, or those of the ShapeSet member it holds.
template <class Shape, class F>
void for_each_convex(const Shape& shape, const Placement<double>& at, F&& f) {
  if constexpr (AnyShapeSet<Shape>) {
    std::visit([&](const auto& member) { for_each_convex(member, at, f); }, shape);
  } else if constexpr (ConvexShape<Shape>) {
    f(shape, at);
  } else {
    shape.for_each_part([&](const auto& part) { for_each_convex(part.shape, at.compose(part.placement), f); });
  }
}

template <class Shape>
double volume_of(const Shape& shape) {
  if constexpr (AnyShapeSet<Shape>)
    return std::visit([](const auto& member) { return double(member.volume()); }, shape);
  else
    return double(shape.volume());
}

/// The radius of a ball about the object's origin that holds it (the broad phase's reach).
template <class Shape>
double radius_of(const Shape& shape) {
  if constexpr (AnyShapeSet<Shape>)
    return double(bounding_radius(shape));
  else
    return double(shape.bounding_radius());
}

/// A proven lower bound on the least slack of an object inside the cuboid [0, box] (negative: it
/// may be outside), over its convex parts (proven_face_slacks); `lid` false leaves z = box[2] open.
template <class Shape>
double wall_slack(const Shape& shape, const Placement<double>& at, const Vec3<double>& box, bool lid) {
  double slack = std::numeric_limits<double>::infinity();
  for_each_convex(shape, at, [&](const auto& c, const Placement<double>& w) {
    const auto faces = proven_face_slacks(c, w, box);
    for (std::size_t f = 0; f < 6; ++f)
      if (f != 5 || lid) slack = std::min(slack, faces[f]);
  });
  return slack;
}

}  // namespace phipack::detail
