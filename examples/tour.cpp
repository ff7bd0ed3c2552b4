// A tour of phipack: a few placed shapes, their phi-function values and signed distances.
//
// Build and run:  cmake --build build --target phipack-tour && ./build/examples/phipack-tour
#include <phipack/phipack.hpp>

#include <fmt/core.h>

#include <numbers>

int main() {
  using namespace phipack;
  using S = double;
  const double pi = std::numbers::pi;

  const auto cube = platonic_solid<S>(PlatonicSolid::cube, 1.0);  // unit cube, centred
  const Cylinder<S> rod(0.5, 2.0);
  const auto cg2 = ObliqueCylinder<S>::inclined(1.5, 12.5, 15.0 * pi / 180.0);
  const Sphere<S> ball(0.5);

  fmt::print("shape            volume      mean width  bounding radius\n");
  fmt::print("cube             {:<11.6g} {:<11.6g} {:.6g}\n", cube.volume(), cube.mean_width(), cube.bounding_radius());
  fmt::print("cylinder         {:<11.6g} {:<11.6g} {:.6g}\n", rod.volume(), rod.mean_width(), rod.bounding_radius());
  fmt::print("oblique cylinder {:<11.6g} {:<11.6g} {:.6g}\n", cg2.volume(), cg2.mean_width(), cg2.bounding_radius());
  fmt::print("sphere           {:<11.6g} {:<11.6g} {:.6g}\n\n", ball.volume(), ball.mean_width(),
             ball.bounding_radius());

  // Two cubes face to face with a gap of 0.25, then overlapping by 0.1.
  const auto at = [](double x, double y, double z) { return to_placement(Pose<S>{{x, y, z}, {0, 0, 0}}); };
  for (double x : {1.25, 0.9}) {
    const auto d = signed_distance(cube, at(0, 0, 0), cube, at(x, 0, 0));
    const auto plane = separating_plane(cube, at(0, 0, 0), cube, at(x, 0, 0), d);
    fmt::print("cubes at dx = {:<5}: signed distance {:+.12f}  (bounds [{:+.3e}, {:+.3e}], {} iterations)\n", x,
               d.value, d.lower - d.value, d.upper - d.value, d.iterations);
    fmt::print("                    quasi-phi with its best plane {:+.12f}, adjusted (rho = 0.1) {:+.12f}\n",
               quasi_phi(cube, at(0, 0, 0), cube, at(x, 0, 0), plane.plane()),
               quasi_phi(cube, at(0, 0, 0), cube, at(x, 0, 0), plane.plane(), 0.1));
  }

  // A cube turned 45° about z beside a cylinder lying along x; a sphere on top of the cube.
  const auto turned = to_placement(Pose<S>{{0, 0, 0}, {pi / 4, 0, 0}});
  const auto lying = to_placement(Pose<S>{{0, 2.0, 0}, {pi / 2, pi / 2, 0}});
  fmt::print("\nturned cube – lying cylinder: signed distance {:+.12f} (exact {:+.12f})\n",
             signed_distance(cube, turned, rod, lying).value, 2.0 - std::sqrt(0.5) - 0.5);
  fmt::print("cube – sphere above it:       phi {:+.12f} (exact 0.25)\n", phi(cube, at(0, 0, 0), ball, at(0, 0, 1.25)));
  fmt::print("sphere – sphere (closed form): phi {:+.12f}\n", phi(ball, at(0, 0, 0), ball, at(0, 0, 1.5)));

  // Containment in a 3 × 3 × 3 container.
  const Cuboid<S> box(3, 3, 3);
  fmt::print("\ncube at (0.6, 1.5, 1.5) in a 3^3 box: containment phi {:+.6f} (0.1 from the wall)\n",
             containment_phi(cube, at(0.6, 1.5, 1.5), box));

  // A composed object: a dumbbell of two spheres on a rod.
  const Union<Cylinder<S>, Sphere<S>, Sphere<S>> dumbbell(
      Part<Cylinder<S>>{Cylinder<S>(0.1, 2.0), {}},
      Part<Sphere<S>>{Sphere<S>(0.3), Placement<S>::translated({0, 0, 1})},
      Part<Sphere<S>>{Sphere<S>(0.3), Placement<S>::translated({0, 0, -1})});
  fmt::print("dumbbell – cube beside its top ball: phi {:+.6f} (exact 0.2), mean width {:.4f}\n",
             phi(dumbbell, at(0, 0, 0), cube, at(1.0, 0, 1.0)), dumbbell.mean_width());
  return 0;
}
