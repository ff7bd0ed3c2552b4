// A user's own convex shape, written against the ConvexShape concept only, works with every
// phi-function and the signed distance without further code.
#include <catch2/catch.hpp>
#include <phipack/phipack.hpp>

#include "support/reference.hpp"

namespace user {
/// An axis-aligned ellipsoid with semi-axes a, b, c: h(n) = |diag(a,b,c) n|.
struct Ellipsoid {
  using scalar_type = double;
  phipack::Vec3<double> axes;
  phipack::Vec3<double> support(const phipack::Vec3<double>& n) const {
    const phipack::Vec3<double> an = axes.cwiseProduct(n);
    const double len = an.norm();
    return len > 0 ? phipack::Vec3<double>(axes.cwiseProduct(an) / len) : phipack::Vec3<double>::Zero();
  }
  double volume() const { return 4.0 / 3.0 * 3.141592653589793 * axes.prod(); }
  double mean_width() const {
    return ref::numeric_mean_width([&](const phipack::Vec3<double>& n) { return n.dot(support(n)); }, 20000);
  }
  double bounding_radius() const { return axes.maxCoeff(); }
};
}  // namespace user

using namespace phipack;

TEST_CASE("a user's convex shape works with every phi-function", "[shapes][concept]") {
  static_assert(ConvexShape<user::Ellipsoid>);
  const user::Ellipsoid e{{1.0, 0.5, 0.25}};
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  const auto at = [](double x, double y, double z) { return Placement<double>::translated({x, y, z}); };
  // Along x the ellipsoid reaches 1.0, the cube 0.5.
  REQUIRE(signed_distance(e, at(0, 0, 0), cube, at(2.0, 0, 0)).value == Approx(0.5).margin(1e-9));
  REQUIRE(signed_distance(e, at(0, 0, 0), cube, at(1.4, 0, 0)).value == Approx(-0.1).margin(1e-8));
  REQUIRE(phi(e, at(0, 0, 0), e, at(0, 1.2, 0)) == Approx(0.2).margin(1e-9));
  REQUIRE(containment_phi(e, at(1.5, 1, 1), Vec3<double>(3, 2, 2)) == Approx(0.5));
  const auto d = signed_distance(e, at(0, 0, 0), cube, at(2.0, 0.3, 0.1));
  REQUIRE(quasi_phi(e, at(0, 0, 0), cube, at(2.0, 0.3, 0.1),
                    separating_plane(e, at(0, 0, 0), cube, at(2.0, 0.3, 0.1), d).plane()) ==
          Approx(d.value / 2).margin(1e-10));
  const auto g =
      quasi_phi_gradient(e, differentiable(Pose<double>{}), cube, differentiable(Pose<double>{{2.0, 0.3, 0.1}, {}}),
                         SeparatingPlane<double>{0.3, 1.4, 0.2});
  REQUIRE(std::isfinite(g.value));
  REQUIRE(piece_count(e) == 1);  // no pieces declared: the shape is its own single piece
  REQUIRE(e.mean_width() ==
          Approx(ref::numeric_mean_width([&](const Vec3<double>& n) { return n.dot(e.support(n)); })).epsilon(1e-4));
}
