// What the fuzz targets share: a failed contract ends the run with the input's description
// (libFuzzer then saves the input as a crash file), and shapes drawn from bytes.
#pragma once

#include <phipack/phipack.hpp>

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fuzz {

using phipack::Mat3;
using phipack::Placement;
using phipack::Vec3;

/// Ends the run: the contract `what` failed on the pair or input described by `detail`.
[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "contract failed: %s\n%s\n", what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

inline double log_uniform(FuzzedDataProvider& in, double lo_exponent, double hi_exponent) {
  return std::pow(10.0, in.ConsumeFloatingPointInRange(lo_exponent, hi_exponent));
}

inline Mat3<double> rotation(FuzzedDataProvider& in) {
  const double a = in.ConsumeFloatingPointInRange(0.0, 6.283185307179586);
  const double b = in.ConsumeFloatingPointInRange(0.0, 3.141592653589793);
  const double c = in.ConsumeFloatingPointInRange(0.0, 6.283185307179586);
  return phipack::euler_zxz(Vec3<double>(a, b, c));
}

/// The library's families, from bytes: hulls of 4–16 points on an ellipsoid, boxes, cylinders,
/// oblique cylinders and spheres, `unit` across, with aspects (shortest to longest) to 1e6.
using Shape = std::variant<phipack::ConvexPolyhedron<double>, phipack::Cylinder<double>,
                           phipack::ObliqueCylinder<double>, phipack::Sphere<double>>;

inline Shape shape(FuzzedDataProvider& in, double unit) {
  const int kind = in.ConsumeIntegralInRange(0, 4);
  const double thin = unit / log_uniform(in, 0, 6);  // a second extent, down to 1e-6 of the first
  switch (kind) {
    case 0: {  // hull of points on an ellipsoid with semi-axes unit, y, z
      const Vec3<double> axes(unit, in.ConsumeBool() ? thin : unit, in.ConsumeBool() ? thin : unit);
      std::vector<Vec3<double>> p;
      const int n = in.ConsumeIntegralInRange(4, 16);
      for (int i = 0; i < n; ++i) {
        const double z = in.ConsumeFloatingPointInRange(-1.0, 1.0), a = in.ConsumeFloatingPointInRange(0.0, 6.3);
        const double r = std::sqrt(std::max(0.0, 1 - z * z));
        p.emplace_back(axes[0] * r * std::cos(a), axes[1] * r * std::sin(a), axes[2] * z);
      }
      return phipack::ConvexPolyhedron<double>::from_points(p);
    }
    case 1: {  // a box unit × y × z
      const double y = in.ConsumeBool() ? thin : unit, z = in.ConsumeBool() ? thin : unit;
      std::vector<Vec3<double>> p;
      for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? unit : -unit, i & 2 ? y : -y, i & 4 ? z : -z);
      return phipack::ConvexPolyhedron<double>::from_points(p);
    }
    case 2:  // a needle or a disc
      return in.ConsumeBool() ? phipack::Cylinder<double>(thin, unit) : phipack::Cylinder<double>(unit, thin);
    case 3:
      return phipack::ObliqueCylinder<double>::inclined(in.ConsumeBool() ? thin : unit, in.ConsumeBool() ? thin : unit,
                                                        in.ConsumeFloatingPointInRange(0.0, 1.3));
    default:
      return phipack::Sphere<double>(unit);
  }
}

/// Two shapes of the families at sizes 1e-9 … 1e9 (B up to 1e3 times A's unit either way), the
/// sum of their bounding radii, and A placed at an offset of 1e-3 … 1e8 of that sum.
struct ShapePair {
  Shape a, b;
  double size;
  Placement<double> pa;
};

inline ShapePair shape_pair(FuzzedDataProvider& in) {
  const double unit = log_uniform(in, -9, 9);
  Shape a = shape(in, unit);
  Shape b = shape(in, unit * log_uniform(in, -3, 3));
  const double size = std::visit([](const auto& s) { return double(s.bounding_radius()); }, a) +
                      std::visit([](const auto& s) { return double(s.bounding_radius()); }, b);
  const Vec3<double> offset = rotation(in).col(0) * size * log_uniform(in, -3, 8);
  const Placement<double> pa{offset, rotation(in)};
  return {std::move(a), std::move(b), size, pa};
}

inline std::string describe(const Placement<double>& p) {
  char text[400];
  const auto& r = p.rotation;
  std::snprintf(text, sizeof text,
                "translation %.17g %.17g %.17g rotation %.17g %.17g %.17g; %.17g %.17g %.17g; %.17g %.17g %.17g",
                p.translation[0], p.translation[1], p.translation[2], r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1),
                r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return text;
}

}  // namespace fuzz
