// What the scene layer asks of one object, whatever it is: a convex shape, a union of convex
// parts, or a member of a ShapeSet of either. Certify, both compactions and the pour see objects
// only through these, so a new kind of object needs no change in them.
#pragma once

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

/// The least slack of an object inside the cuboid [0, box] (negative: outside); `lid` false
/// leaves z = box[2] open.
template <class Shape>
double wall_slack(const Shape& shape, const Placement<double>& at, const Vec3<double>& box, bool lid) {
  double slack = std::numeric_limits<double>::infinity();
  for_each_convex(shape, at, [&](const auto& c, const Placement<double>& w) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3<double> e = Vec3<double>::Zero();
      e[axis] = 1;
      slack = std::min(slack, -support_value(c, w, Vec3<double>(-e)));  // the low wall at 0
      if (axis < 2 || lid) slack = std::min(slack, box[axis] - support_value(c, w, e));
    }
  });
  return slack;
}

}  // namespace phipack::detail
