// libFuzzer target: bytes → a point set (raw doubles, NaN and infinities included, or points on
// flat, thin and huge or tiny ellipsoids) → ConvexPolyhedron::from_points. The contract: refused
// input throws phipack::invalid_input; a polyhedron it returns has a positive, finite volume,
// mean width and bounding radius, and holds every input point (its support function is at
// least every point's projection, within Qhull's round-off carried sideways on thin sets).
#include "fuzz_contract.hpp"

#include <limits>

using fuzz::Vec3;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const bool raw = in.ConsumeBool();
  const double unit = fuzz::log_uniform(in, -12, 12);
  const Vec3<double> axes(unit, unit / fuzz::log_uniform(in, 0, 9), unit / fuzz::log_uniform(in, 0, 9));
  const Vec3<double> shift =
      Vec3<double>(in.ConsumeFloatingPointInRange(-1.0, 1.0), 0, 0) * fuzz::log_uniform(in, -3, 9) * unit;
  std::vector<Vec3<double>> points;
  const int n = in.ConsumeIntegralInRange(0, 64);
  for (int i = 0; i < n; ++i) {
    if (raw) {
      points.emplace_back(in.ConsumeFloatingPoint<double>(), in.ConsumeFloatingPoint<double>(),
                          in.ConsumeFloatingPoint<double>());
    } else {
      const Vec3<double> u(in.ConsumeFloatingPointInRange(-1.0, 1.0), in.ConsumeFloatingPointInRange(-1.0, 1.0),
                           in.ConsumeFloatingPointInRange(-1.0, 1.0));
      points.push_back(shift + u.cwiseProduct(axes));
      if (in.ConsumeBool() && !points.empty()) points.push_back(points[std::size_t(in.ConsumeIntegralInRange(0, i))]);
    }
  }
  try {
    const auto p = phipack::ConvexPolyhedron<double>::from_points(points);
    const auto text = [&] {
      std::string t = std::to_string(points.size()) + " points:";
      char x[80];
      for (const auto& q : points) {
        std::snprintf(x, sizeof x, " (%.17g %.17g %.17g)", q[0], q[1], q[2]);
        t += x;
      }
      return t;
    };
    double extent = 0;
    for (const auto& q : points) extent = std::max(extent, q.cwiseAbs().maxCoeff());
    if (p.vertices().size() < 4) fuzz::fail("at least four vertices", text());
    // The volume is +inf (documented) where the cube of the size overflows, and may be 0 where
    // it underflows; lengths hold to 1e300.
    if (!(p.volume() > 0) && std::isnormal(extent * extent * extent)) fuzz::fail("a positive volume", text());
    if (std::isnan(p.volume())) fuzz::fail("a volume that is a number", text());
    if (extent < 1e300) {
      if (!(p.mean_width() > 0) || !std::isfinite(p.mean_width())) fuzz::fail("a positive, finite mean width", text());
      if (!(p.bounding_radius() > 0) || !std::isfinite(p.bounding_radius()))
        fuzz::fail("a positive, finite bounding radius", text());
    }
    // Qhull treats a point as coplanar within its round-off of a facet; on a thin set (width w)
    // the rim's facets are nearly parallel, so a point may stand out sideways by about
    // round-off × extent / w (1e-7 of the extent on a set 1e-7 thick): docs/accuracy.md.
    double width = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < p.faces().size(); ++f) {
      const Vec3<double>& n = p.face_normal(f);
      width = std::min(width, p.support_value(n) + p.support_value(Vec3<double>(-n)));
    }
    const double slack = std::max(1e-9 * extent, 1e3 * 2.220446049250313e-16 * extent * extent / width);
    for (const Vec3<double>& d :
         {Vec3<double>(1, 0, 0), Vec3<double>(0, -1, 0), Vec3<double>(0.6, 0.8, 0), Vec3<double>(-0.48, 0.6, 0.64)}) {
      const double h = p.support_value(d);
      for (const auto& q : points)
        if (!(h >= d.dot(q) - slack)) fuzz::fail("the hull holds every input point", text());
    }
  } catch (const phipack::invalid_input&) {
    // refused: fewer than four points, non-finite, or (nearly) flat in this precision
  }
  return 0;
}
