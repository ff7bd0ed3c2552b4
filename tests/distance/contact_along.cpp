// First contact along a line against closed forms: spheres and boxes slid into each other, and a
// direction that never approaches.
#include <phipack/distance/contact_along.hpp>
#include <phipack/scene/shape_set.hpp>
#include <phipack/shapes/cylinder.hpp>
#include <phipack/shapes/generators.hpp>
#include <phipack/shapes/sphere.hpp>

#include <catch2/catch.hpp>

using phipack::ContactStatus;
using phipack::Placement;
using phipack::Vec3;

TEST_CASE("contact_along: two spheres meet where their gap reaches the target", "[distance][contact_along]") {
  const phipack::Sphere<double> a(1.0), b(0.5);
  const auto pb = Placement<double>::translated({5, 0, 0});
  phipack::ContactAlongOptions<double> o;
  o.target = 0.1;
  o.slack = 1e-12;
  const auto c = phipack::contact_along(a, Placement<double>{}, b, pb, Vec3<double>(1, 0, 0), o);
  REQUIRE(c.status == ContactStatus::contact);
  CHECK(c.travel == Approx(5 - 1.5 - 0.1).margin(1e-9));
  CHECK(c.travel <= 5 - 1.5 - 0.1 + 1e-12);  // never past the target: every iterate is feasible
  // At an angle, the closed form is the root of |(5, 0) − t·u| = 1.6.
  const Vec3<double> u = Vec3<double>(1, 0.2, 0).normalized();
  const auto d = phipack::contact_along(a, Placement<double>{}, b, pb, u, o);
  const double ux = u[0], uy = u[1];
  const double t = 5 * ux - std::sqrt(1.6 * 1.6 - 25 * uy * uy);
  CHECK(d.travel == Approx(t).margin(1e-9));
  // B moving towards A instead: the same travel.
  o.moving = phipack::MovingShape::b;
  const auto e = phipack::contact_along(a, Placement<double>{}, b, pb, Vec3<double>(-u), o);
  CHECK(e.travel == Approx(t).margin(1e-9));
}

TEST_CASE("contact_along: no contact ahead, a limit, and shape sets", "[distance][contact_along]") {
  const auto cube = phipack::platonic_solid<double>(phipack::PlatonicSolid::cube, 1.0);
  const auto pb = Placement<double>::translated({3, 0, 0});
  phipack::ContactAlongOptions<double> o;
  const auto away = phipack::contact_along(cube, Placement<double>{}, cube, pb, Vec3<double>(-1, 0, 0), o);
  CHECK(away.status == ContactStatus::none_before_limit);
  CHECK(std::isinf(away.travel));
  o.limit = 1.5;
  const auto limited = phipack::contact_along(cube, Placement<double>{}, cube, pb, Vec3<double>(1, 0, 0), o);
  CHECK(limited.status == ContactStatus::none_before_limit);
  CHECK(limited.travel == 1.5);
  o.limit = std::numeric_limits<double>::infinity();
  const auto hit = phipack::contact_along(cube, Placement<double>{}, cube, pb, Vec3<double>(1, 0, 0), o);
  CHECK(hit.travel == Approx(2).margin(1e-12));
  // Members of a shape set: a cylinder falling onto a sphere along −z.
  using Set = phipack::ShapeSet<phipack::Cylinder<double>, phipack::Sphere<double>>;
  const Set cylinder = phipack::Cylinder<double>(0.5, 2.0), ball = phipack::Sphere<double>(1.0);
  const auto fall = phipack::contact_along(cylinder, Placement<double>::translated({0, 0, 10}), ball,
                                           Placement<double>{}, Vec3<double>(0, 0, -1), o);
  CHECK(fall.travel == Approx(10 - 1 - 1).margin(1e-9));
}
