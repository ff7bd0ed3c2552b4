// Time per particle of one collective compaction step (sequential LP, block by block) and of one
// Monte Carlo sweep, against the particle count: both must stay near linear (blocks of bounded
// size, cell lists). The packing is a cubic lattice of random hulls of unit mean width, turned at
// random, their bounding spheres 0.02 apart; the LP's trust region (0.05 per coordinate, 0.05 rad)
// reaches most lattice neighbours, so most pairs have rows, as in a dense packing.
// (A lattice of aligned cubes is a degenerate LP on which Clp's interior-point method is slow:
// 22 s for one step of 1000 cubes, against 0.66 s by the dual simplex.)
//
// usage: phipack-compaction-scaling [largest count = 100000] [threads = 2]
#include <phipack/compact/compaction.hpp>
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/lp/clp_backend.hpp>
#include <phipack/phipack.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace phipack;

namespace {

phipack::Packing<ConvexPolyhedron<double>> lattice(long count, std::uint64_t seed) {
  std::vector<ConvexPolyhedron<double>> shapes;
  std::vector<int> shape_of;
  std::vector<Placement<double>> at;
  std::mt19937_64 rng(seed);
  double largest = 0;
  for (int k = 0; k < 8; ++k) {
    shapes.push_back(random_convex_polyhedron<double>(rng).scaled_to_mean_width(1.0));
    largest = std::max(largest, shapes.back().bounding_radius());
  }
  const long side = long(std::ceil(std::cbrt(double(count))));
  const double pitch = 2 * largest + 0.02;
  std::normal_distribution<double> g;
  for (long k = 0; k < count; ++k) {
    const long x = k % side, y = (k / side) % side, z = k / (side * side);
    const Vec3<double> c((double(x) + 0.5) * pitch, (double(y) + 0.5) * pitch, (double(z) + 0.5) * pitch);
    at.push_back({c, Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix()});
    shape_of.push_back(int(rng() % shapes.size()));
  }
  return {shapes, shape_of, at, Container{Vec3<double>::Constant(double(side) * pitch)}};
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int main(int argc, char** argv) {
  const long largest = argc > 1 ? std::atol(argv[1]) : 100000;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  std::printf(
      "| particles | LP step: s | µs per particle | LP blocks | MC sweep: s | µs per particle | acceptance |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|\n");
  std::fflush(stdout);
  for (long n = 1000; n <= largest; n *= 10) {
    auto lp_packing = lattice(n, 1), mc_packing = lp_packing;
    CompactionOptions c;
    c.max_steps = 1;
    c.step = 0.05;
    c.turn = 0.05;
    c.threads = threads;
    auto t0 = std::chrono::steady_clock::now();
    lp::ClpSolver solver;
    if (const char* m = std::getenv("PHIPACK_CLP_METHOD")) solver.method = lp::ClpSolver::Method(std::atoi(m));
    const auto report = compact(lp_packing, c, solver);
    const double lp_seconds = seconds_since(t0);
    MonteCarloOptions m;
    m.sweeps = 3;
    m.temperature = 0;
    m.threads = threads;
    t0 = std::chrono::steady_clock::now();
    const auto mc = monte_carlo_compact(mc_packing, m);
    const double mc_seconds = seconds_since(t0) / 3;
    std::printf("| %ld | %.2f | %.1f | %d | %.3f | %.2f | %.2f |\n", n, lp_seconds, 1e6 * lp_seconds / double(n),
                report.steps.empty() ? 0 : report.steps.front().blocks, mc_seconds, 1e6 * mc_seconds / double(n),
                double(mc.kept) / double(std::max(1L, mc.tried)));
    std::fflush(stdout);
  }
}
