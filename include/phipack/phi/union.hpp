// Phi-functions of composed objects (unions of convex parts, Scheithauer 2023, Appendix A.4): the minimum
// over all pairs of parts, Φ^{AB} = min_{i,j} Φ_{ij}; the adjusted versions the same way.
//
// A quasi-phi-function of unions needs one separating plane per pair of parts, indexed
// i · (parts of B) + j (a convex shape counts as a union of one part). Containment of a union is
// the minimum over its parts. Gradients are those of the active pair, with respect to the two
// objects' poses and that pair's plane.
//
// Input: non-finite values throw invalid_input. Rotations are taken as given (they must be proper:
// check_placement() checks one), and a plane's normal must be unit.
#pragma once

#include "phipack/phi/containment.hpp"
#include "phipack/phi/quasi_phi.hpp"
#include "phipack/shapes/shape_union.hpp"

#include <span>

namespace phipack {

namespace detail {
/// Calls f(part_shape, part_placement_in_object_frame) for each convex part of an object.
template <class Object, class F>
void for_each_convex_part(const Object& object, F&& f) {
  if constexpr (ComposedShape<Object>) {
    object.for_each_part([&](const auto& part) { f(part.shape, part.placement); });
  } else {
    f(object, Placement<scalar_of<Object>>::identity());
  }
}
template <class Object>
constexpr std::size_t part_count() {
  if constexpr (ComposedShape<Object>) {
    return Object::size;
  } else {
    return 1;
  }
}
}  // namespace detail

template <class T>
concept PackableObject = ConvexShape<T> || ComposedShape<T>;

template <class A, class B>
concept InvolvesUnion = PackableObject<A> && PackableObject<B> &&(ComposedShape<A> || ComposedShape<B>);

/// Number of separating planes a pair of objects needs.
template <PackableObject A, PackableObject B>
constexpr std::size_t plane_count() {
  return detail::part_count<A>() * detail::part_count<B>();
}

template <class A, class B>
requires InvolvesUnion<A, B>
typename A::scalar_type quasi_phi(const A& a, const Placement<typename A::scalar_type>& pa, const B& b,
                                  const Placement<typename A::scalar_type>& pb,
                                  std::span<const Plane<typename A::scalar_type>> planes,
                                  const typename A::scalar_type& rho = typename A::scalar_type(0)) {
  using S = typename A::scalar_type;
  if (planes.size() != plane_count<A, B>())
    throw invalid_input("phipack: a union pair needs one plane per pair of parts");
  S result = std::numeric_limits<detail::underlying_t<S>>::max();
  std::size_t k = 0;
  detail::for_each_convex_part(a, [&](const auto& sa, const Placement<S>& la) {
    detail::for_each_convex_part(b, [&](const auto& sb, const Placement<S>& lb) {
      result = std::min<S>(result, quasi_phi(sa, pa.compose(la), sb, pb.compose(lb), planes[k++], rho));
    });
  });
  return result;
}

template <class S>
struct UnionQuasiPhiGradient : QuasiPhiGradient<S> {
  std::size_t plane;  ///< index of the active pair's plane
};

template <class A, class B>
requires InvolvesUnion<A, B> UnionQuasiPhiGradient<typename A::scalar_type> quasi_phi_gradient(
    const A& a, const DifferentiablePlacement<typename A::scalar_type>& pa, const B& b,
    const DifferentiablePlacement<typename A::scalar_type>& pb,
    std::span<const SeparatingPlane<typename A::scalar_type>> planes,
    const typename A::scalar_type& rho = typename A::scalar_type(0)) {
  using S = typename A::scalar_type;
  if (planes.size() != plane_count<A, B>())
    throw invalid_input("phipack: a union pair needs one plane per pair of parts");
  UnionQuasiPhiGradient<S> best{};
  bool first = true;
  std::size_t k = 0;
  detail::for_each_convex_part(a, [&](const auto& sa, const Placement<S>& la) {
    detail::for_each_convex_part(b, [&](const auto& sb, const Placement<S>& lb) {
      const auto g = detail::quasi_phi_gradient_from(detail::local_support_of(sa, la), pa,
                                                     detail::local_support_of(sb, lb), pb, planes[k], rho);
      if (first || g.value < best.value) {
        static_cast<QuasiPhiGradient<S>&>(best) = g;
        best.plane = k;
        first = false;
      }
      ++k;
    });
  });
  return best;
}

template <ComposedShape U>
typename U::scalar_type containment_phi(const U& object, const Placement<typename U::scalar_type>& at,
                                        const Vec3<typename U::scalar_type>& size,
                                        const typename U::scalar_type& rho = typename U::scalar_type(0)) {
  using S = typename U::scalar_type;
  S result = std::numeric_limits<detail::underlying_t<S>>::max();
  object.for_each_part([&](const auto& part) {
    result = std::min<S>(result, containment_phi(part.shape, at.compose(part.placement), size, rho));
  });
  return result;
}

template <ComposedShape U>
typename U::scalar_type containment_phi(const U& object, const Placement<typename U::scalar_type>& at,
                                        const Cuboid<typename U::scalar_type>& box,
                                        const typename U::scalar_type& rho = typename U::scalar_type(0)) {
  return containment_phi(object, at, box.size(), rho);
}

template <ComposedShape U>
ContainmentGradient<typename U::scalar_type> containment_phi_gradient(
    const U& object, const DifferentiablePlacement<typename U::scalar_type>& at,
    const Vec3<typename U::scalar_type>& size, const typename U::scalar_type& rho = typename U::scalar_type(0)) {
  using S = typename U::scalar_type;
  ContainmentGradient<S> best{};
  bool first = true;
  object.for_each_part([&](const auto& part) {
    const auto local = detail::local_support_of(part.shape, part.placement);
    for (int face = 0; face < 6; ++face) {
      const auto g = detail::containment_face<S>(local, at, size, face, rho);
      if (first || g.value < best.value) {
        best = g;
        first = false;
      }
    }
  });
  return best;
}

}  // namespace phipack
