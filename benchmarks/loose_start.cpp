// monte_carlo_compact from a loose start: 60 random hulls (mean width 1) on dilute_walled_packing's
// lattice (3 × 3 columns), settled under gravity for a few sweep counts and tuner targets. Prints
// one Markdown row per run: the mean centre height before and after, the highest point, the pile's
// solid fraction below 0.8 of it (density_in_box), the time, and whether it is certified.
//   phipack-loose-start [objects]
#include <phipack/phipack.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  using namespace phipack;
  const std::size_t n = argc > 1 ? std::size_t(std::atol(argv[1])) : 60;
  std::mt19937_64 rng(1);
  std::vector<ConvexPolyhedron<double>> shapes;
  for (int k = 0; k < 3; ++k) shapes.push_back(random_convex_polyhedron<double>(rng).scaled_to_mean_width(1.0));
  struct Run {
    long sweeps;
    double temperature, acceptance;
  };
  const std::vector<Run> runs{{400, 0.3, 0.3},  {2000, 0.3, 0.3}, {8000, 0.3, 0.3},  {400, 0.0, 0.3},
                              {2000, 0.0, 0.3}, {400, 0.3, 0.15}, {2000, 0.3, 0.15}, {8000, 0.3, 0.15}};
  std::printf("%zu hulls from dilute_walled_packing (3 x 3 columns)\n\n", n);
  std::printf(
      "| sweeps | temperature | acceptance | mean height | top | solid below 0.8 top | seconds | certified |\n");
  std::printf("|---:|---:|---:|---|---:|---:|---:|---|\n");
  for (const Run& run : runs) {
    auto p = dilute_walled_packing(
        shapes, n, [](std::size_t k) { return k % 3; }, 1, 1.05, 3);
    MonteCarloOptions o;
    o.sweeps = run.sweeps;
    o.temperature = run.temperature;
    o.acceptance = run.acceptance;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = monte_carlo_compact(p, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      top = std::max(top, p.placement(i).translation.z() + p.shape(i).bounding_radius());
    const Vec3<double> below(p.container()->size.x(), p.container()->size.y(), 0.8 * top);
    std::printf("| %ld | %.1f | %.2f | %.3f → %.3f | %.2f | %.1f %% | %.2f | %s |\n", run.sweeps, run.temperature,
                run.acceptance, r.potential_before, r.potential_after, top,
                100 * density_in_box(p, Vec3<double>::Zero(), below), s, certify(p).holds() ? "yes" : "no");
  }
}
