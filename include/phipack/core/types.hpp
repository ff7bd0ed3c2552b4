// Basic vector and matrix types, the library's exception, and input checks.
//
// Every geometric quantity in phipack is templated on its scalar type S (float, double,
// long double, or an automatic-differentiation scalar such as Eigen's AutoDiffScalar).
// Lengths are in the caller's unit; nothing in the library assumes millimetres or microns.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace phipack {

template <class S>
using Vec2 = Eigen::Matrix<S, 2, 1>;
template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

/// Thrown for input that has no meaningful geometric answer: non-finite numbers, degenerate
/// shapes, impossible containers. phipack never returns a silently wrong value instead.
class invalid_input : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {

using std::isfinite;

template <class T>
bool all_finite(const T& x) {
  using std::isfinite;
  if constexpr (std::is_base_of_v<Eigen::DenseBase<T>, T>) {
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if (!all_finite(x.data()[i])) {
        return false;
      }
    }
    return true;
  } else if constexpr (std::is_arithmetic_v<T>) {
    return isfinite(x);
  } else if constexpr (requires { x.value(); }) {  // automatic-differentiation scalars
    return all_finite(x.value());
  } else {
    return true;
  }
}

template <class T>
void require_finite(const T& x, const char* what) {
  if (!all_finite(x)) {
    throw invalid_input(std::string("phipack: ") + what + " is not finite");
  }
}

template <class S>
void require_positive(const S& x, const char* what) {
  require_finite(x, what);
  if (!(x > S(0))) {
    throw invalid_input(std::string("phipack: ") + what + " must be positive");
  }
}

/// The plain floating-point type underneath S (S itself for float/double/long double).
template <class S>
struct underlying {
  using type = S;
};
template <class S>
requires requires { typename S::Scalar; }
struct underlying<S> {
  using type = typename underlying<typename S::Scalar>::type;
};
template <class S>
using underlying_t = typename underlying<S>::type;

}  // namespace detail

/// Machine epsilon of the scalar's underlying floating-point type.
template <class S>
constexpr auto epsilon() {
  return std::numeric_limits<detail::underlying_t<S>>::epsilon();
}

}  // namespace phipack
