// Hard-particle Monte Carlo trial moves per second on a dense packing: N random 16-vertex hulls
// in a periodic cell, quick-compressed to a density (default 0.6), then NPT sweeps of particle
// moves only (no cell moves), timed at 1 and at 2 threads, rounds interleaved; medians printed.
// HOOMD-blue's HPMC reaches about 0.8–1.5 M trial moves a second a core on convex polyhedra
// (Anderson et al., Comput. Phys. Commun. 2016).
//
//   phipack-trial-moves [N=1000] [density=0.6] [sweeps=200] [rounds=3]
#include <phipack/compact/npt.hpp>
#include <phipack/shapes/generators.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  using Poly = phipack::ConvexPolyhedron<double>;
  const long n = argc > 1 ? std::atol(argv[1]) : 1000;
  const double density = argc > 2 ? std::atof(argv[2]) : 0.6;
  const long sweeps = argc > 3 ? std::atol(argv[3]) : 200;
  const int rounds = argc > 4 ? std::atoi(argv[4]) : 3;
  if (n < 1 || !(density > 0 && density < 1) || sweeps < 1 || rounds < 1) {
    std::fprintf(stderr, "usage: phipack-trial-moves [N ≥ 1] [density in (0, 1)] [sweeps ≥ 1] [rounds ≥ 1]\n");
    return 2;
  }
  std::vector<Poly> shapes;
  for (std::uint64_t k = 0; k < 12; ++k) {
    phipack::RandomPolyhedronOptions<double> o;
    o.points = 16;
    o.aspect = {1.0, 0.8, 0.7};
    shapes.push_back(phipack::random_convex_polyhedron<double>(100 + k, o).centered().scaled_to_mean_width(1.0));
  }
  auto packing = phipack::dilute_packing<Poly>(
      shapes, std::size_t(n), [](std::size_t k) { return int(k % 12); }, 1);
  phipack::NptOptions prepare;
  prepare.quick_density = density;
  prepare.sweeps = 0;
  prepare.squeeze = false;
  const auto made = phipack::npt_compress(packing, prepare);
  std::printf("%ld hulls of 16 points (12 kinds), quick-compressed to density %.4f in %.1f s\n", n,
              phipack::density(packing), made.seconds);
  std::vector<double> rate[2];
  for (int round = 0; round < rounds; ++round)
    for (int threads = 1; threads <= 2; ++threads) {
      auto p = packing;
      phipack::NptOptions o;
      o.quick_sweeps = 0;
      o.sweeps = sweeps;
      o.cell_moves = 0;
      o.greedy = false;
      o.squeeze = false;
      o.start_pressure = o.ramp_pressure = o.final_pressure = 1e4;
      o.threads = threads;
      const auto start = std::chrono::steady_clock::now();
      const auto r = phipack::npt_compress(p, o);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rate[threads - 1].push_back(double(r.tried) / seconds);
      std::printf("round %d, %d thread%s: %.3f M trial moves/s (acceptance %.2f, %.1f pair tests a move)\n", round + 1,
                  threads, threads > 1 ? "s" : "", double(r.tried) / seconds / 1e6, double(r.kept) / double(r.tried),
                  double(r.pair_tests) / double(r.tried));
    }
  for (auto& r : rate) std::sort(r.begin(), r.end());
  const double one = rate[0][rate[0].size() / 2], two = rate[1][rate[1].size() / 2];
  std::printf("median: 1 thread %.3f M/s, 2 threads %.3f M/s (%.2fx); HPMC about 0.8-1.5 M/s a core\n", one / 1e6,
              two / 1e6, two / one);
}
