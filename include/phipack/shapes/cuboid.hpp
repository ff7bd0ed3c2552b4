// The cuboid container Ω = [0, l] × [0, w] × [0, h] of Duriagina 2023 (a fixed size here; the
// containment phi-function also takes l, w, h as variables).
#pragma once

#include "phipack/core/types.hpp"

namespace phipack {

template <class S = double>
class Cuboid {
 public:
  using scalar_type = S;

  Cuboid(S length, S width, S height) : size_(length, width, height) {
    detail::require_positive(length, "container length");
    detail::require_positive(width, "container width");
    detail::require_positive(height, "container height");
  }
  explicit Cuboid(const Vec3<S>& size) : Cuboid(size[0], size[1], size[2]) {}

  [[nodiscard]] const Vec3<S>& size() const { return size_; }
  [[nodiscard]] S length() const { return size_[0]; }
  [[nodiscard]] S width() const { return size_[1]; }
  [[nodiscard]] S height() const { return size_[2]; }
  [[nodiscard]] S volume() const { return size_.prod(); }

 private:
  Vec3<S> size_;
};

}  // namespace phipack
