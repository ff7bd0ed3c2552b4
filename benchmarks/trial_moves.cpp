// Hard-particle Monte Carlo trial moves per second on a dense packing, timed at 1 and at 2
// threads, rounds interleaved; medians printed. Scenes:
//   hulls       N random 16-vertex hulls of unit mean width (12 kinds) in a periodic cell (default)
//   octahedra   N regular octahedra of unit mean width in a periodic cell
//   fraction-3  Duriagina 2023's fraction-3 powder (Table 1's nine sizes, 12 hull kinds each) in a
//               periodic cell: the size disparity of a real powder
//   walled      the hulls in a box with walls (the periodic packing in a box a bounding diameter
//               wider, so at a lower density), moved by monte_carlo_compact (gravity made
//               negligible by a high temperature)
// The periodic scenes are quick-compressed to the density and timed on NPT sweeps of particle
// moves only (no cell moves). With a sixth argument the scene's packing is written there first
// (phipack's packing file), for HOOMD-blue's HPMC to time the same scene
// (benchmarks/hpmc_trial_moves.py). Figures: docs/results/trial_moves.md.
//
//   phipack-trial-moves [N=1000] [density=0.6] [sweeps=200] [rounds=3] [scene=hulls] [scene.json]
#include <phipack/compact/monte_carlo.hpp>
#include <phipack/compact/npt.hpp>
#include <phipack/shapes/generators.hpp>
#if __has_include(<phipack/pour/duriagina2023.hpp>)
#include <phipack/pour/duriagina2023.hpp>
constexpr bool with_fraction_3 = true;
#else
constexpr bool with_fraction_3 = false;
#endif
#if __has_include(<nlohmann/json.hpp>)
#include <phipack/io/packing_file.hpp>
constexpr bool with_io = true;
#else
constexpr bool with_io = false;
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using Poly = phipack::ConvexPolyhedron<double>;

/// The 12 hull kinds of the default scene, of unit mean width.
std::vector<Poly> hull_kinds() {
  std::vector<Poly> shapes;
  for (std::uint64_t k = 0; k < 12; ++k) {
    phipack::RandomPolyhedronOptions<double> o;
    o.points = 16;
    o.aspect = {1.0, 0.8, 0.7};
    shapes.push_back(phipack::random_convex_polyhedron<double>(100 + k, o).centered().scaled_to_mean_width(1.0));
  }
  return shapes;
}

/// The scene's shapes, and each object's shape (a function of the seed 1).
struct Powder {
  std::vector<Poly> shapes;
  std::vector<int> shape_of;
};

Powder powder(const std::string& scene, long n) {
  Powder p;
  if (scene == "octahedra") {
    p.shapes = {
        phipack::platonic_solid<double>(phipack::PlatonicSolid::octahedron).centered().scaled_to_mean_width(1.0)};
    p.shape_of.assign(std::size_t(n), 0);
  } else if (scene == "fraction-3") {
#if __has_include(<phipack/pour/duriagina2023.hpp>)
    // Table 1's sizes relative to their mean, each size class a copy of the 12 kinds.
    const auto classes = phipack::pour::duriagina2023_fraction(3);
    double mean = 0;
    for (const auto& c : classes) mean += c.share * c.feret;
    const auto kinds = hull_kinds();
    for (const auto& c : classes)
      for (const auto& k : kinds) p.shapes.push_back(k.scaled_to_mean_width(c.feret / mean));
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u;
    for (long i = 0; i < n; ++i) {
      double draw = u(rng), below = 0;
      std::size_t c = 0;
      while (c + 1 < classes.size() && draw >= below + classes[c].share) below += classes[c++].share;
      p.shape_of.push_back(int(c * kinds.size() + std::size_t(u(rng) * double(kinds.size())) % kinds.size()));
    }
#endif
  } else {
    p.shapes = hull_kinds();
    for (long i = 0; i < n; ++i) p.shape_of.push_back(int(i % 12));
  }
  return p;
}

/// A packing of the scene: quick-compressed to the density in a periodic cell; for the walled box,
/// the periodic packing's objects (centres wrapped into the cell) in a box wider than the cell by a
/// bounding diameter, so that every object is inside and every pair still apart, at a lower density.
phipack::Packing<Poly> dense(const std::string& scene, long n, double density) {
  const Powder p = powder(scene, n);
  auto packing = phipack::dilute_packing<Poly>(
      p.shapes, std::size_t(n), [&](std::size_t k) { return p.shape_of[k]; }, 1);
  phipack::NptOptions prepare;
  prepare.quick_density = density;
  prepare.sweeps = 0;
  prepare.squeeze = false;
  phipack::npt_compress(packing, prepare);
  if (scene != "walled") return packing;
  double r = 0;
  for (const auto& s : p.shapes) r = std::max(r, s.bounding_radius());
  const phipack::PeriodicCell cell = *packing.periodic_cell();
  std::vector<phipack::Placement<double>> at = packing.placements();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  for (auto& a : at) {
    a.translation = cell.wrapped(a.translation).first + Eigen::Vector3d::Constant(r);
    hi = hi.cwiseMax(a.translation);
  }
  return {p.shapes, p.shape_of, at, phipack::Container{hi + Eigen::Vector3d::Constant(r), true}};
}

/// Trial moves and seconds of `sweeps` sweeps on `threads` threads.
struct Timed {
  long tried = 0, kept = 0, pair_tests = 0;
  double seconds = 0;
};

Timed time_sweeps(const std::string& scene, phipack::Packing<Poly> p, long sweeps, int threads) {
  Timed t;
  const auto start = std::chrono::steady_clock::now();
  if (scene == "walled") {
    phipack::MonteCarloOptions o;
    o.temperature = o.final_temperature = 1e9;  // gravity's lifts are all kept: hard particles only
    o.sweeps = sweeps;
    o.threads = threads;
    const auto r = phipack::monte_carlo_compact(p, o);
    t = {r.tried, r.kept, r.pair_tests, 0};
  } else {
    phipack::NptOptions o;
    o.quick_sweeps = 0;
    o.sweeps = sweeps;
    o.cell_moves = 0;
    o.greedy = false;
    o.squeeze = false;
    o.start_pressure = o.ramp_pressure = o.final_pressure = 1e4;
    o.threads = threads;
    const auto r = phipack::npt_compress(p, o);
    t = {r.tried, r.kept, r.pair_tests, 0};
  }
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 1000;
  const double density = argc > 2 ? std::atof(argv[2]) : 0.6;
  const long sweeps = argc > 3 ? std::atol(argv[3]) : 200;
  const int rounds = argc > 4 ? std::atoi(argv[4]) : 3;
  const std::string scene = argc > 5 ? argv[5] : "hulls";
  const std::string out = argc > 6 ? argv[6] : "";
  const bool known =
      scene == "hulls" || scene == "octahedra" || scene == "walled" || (scene == "fraction-3" && with_fraction_3);
  if (n < 1 || !(density > 0 && density < 1) || sweeps < 1 || rounds < 1 || !known || argc > 7 ||
      (!out.empty() && !with_io)) {
    std::fprintf(stderr,
                 "usage: phipack-trial-moves [N ≥ 1] [density in (0, 1)] [sweeps ≥ 1] [rounds ≥ 1] "
                 "[scene: hulls, octahedra, walled%s]%s\n",
                 with_fraction_3 ? ", fraction-3" : "", with_io ? " [scene.json]" : "");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const phipack::Packing<Poly> packing = dense(scene, n, density);
  std::printf("scene %s: %ld objects of %zu shapes at density %.4f (made in %.1f s)\n", scene.c_str(), n,
              packing.shapes().size(), phipack::density(packing),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if constexpr (with_io) {
    if (!out.empty()) {
      phipack::write_packing(out, packing);
      std::printf("scene written to %s\n", out.c_str());
    }
  }
  std::vector<double> rate[2];
  for (int round = 0; round < rounds; ++round)
    for (int threads = 1; threads <= 2; ++threads) {
      const Timed t = time_sweeps(scene, packing, sweeps, threads);
      rate[threads - 1].push_back(double(t.tried) / t.seconds);
      std::printf("round %d, %d thread%s: %.3f M trial moves/s (acceptance %.2f, %.1f pair tests a move)\n", round + 1,
                  threads, threads > 1 ? "s" : "", double(t.tried) / t.seconds / 1e6, double(t.kept) / double(t.tried),
                  double(t.pair_tests) / double(t.tried));
    }
  for (auto& r : rate) std::sort(r.begin(), r.end());
  const double one = rate[0][rate[0].size() / 2], two = rate[1][rate[1].size() / 2];
  std::printf("median: 1 thread %.3f M/s, 2 threads %.3f M/s\n", one / 1e6, two / 1e6);
}
