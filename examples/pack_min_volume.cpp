// Duriagina 2023's model (3)–(4) for a few polyhedra: pack N given convex polyhedra into a cuboid of
// least volume l·w·h, with quasi-phi-functions between every pair that can touch and containment
// in [0, l] × [0, w] × [0, h]; then certify the result with the signed distance.
//
//   phipack-pack-box --count 6 --points 16 --seed 1 --backend ipopt
#include <phipack/nlp/nlopt_backend.hpp>
#include <phipack/nlp/packing_problem.hpp>
#include <phipack/phipack.hpp>
#if PHIPACK_WITH_IPOPT
#include <phipack/nlp/ipopt_backend.hpp>
#endif

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <map>

int main(int argc, char** argv) {
  using namespace phipack;
  CLI::App app("Pack N random convex polyhedra into a box of least volume (Duriagina et al. 2023, model (3)-(4))");
  int count = 6, points = 16;
  std::uint64_t seed = 1;
#if PHIPACK_WITH_IPOPT
  std::string backend = "ipopt";
#else
  std::string backend = "slsqp";
#endif
  double tolerance = 1e-9;
  app.add_option("--count", count, "number of polyhedra")->check(CLI::Range(1, 64));
  app.add_option("--points", points, "random points per polyhedron hull")->check(CLI::Range(4, 200));
  app.add_option("--seed", seed, "random seed");
  app.add_option("--backend", backend, "slsqp | mma | ccsaq | cobyla | auglag | ipopt");
  app.add_option("--tolerance", tolerance, "solver tolerance")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  // Particles of mean width 1, blocky and irregular, on a loose grid as the start.
  nlp::PackingProblem<ConvexPolyhedron<double>> packing;
  std::mt19937_64 rng(seed);
  const int side = static_cast<int>(std::ceil(std::cbrt(double(count))));
  double volume = 0;
  for (int i = 0; i < count; ++i) {
    RandomPolyhedronOptions<double> o;
    o.points = points;
    o.aspect = {1.0, 0.85, 0.7};
    const auto p = random_convex_polyhedron<double>(rng, o);
    volume += p.volume();
    const Vec3<double> at(0.8 + 1.6 * (i % side), 0.8 + 1.6 * ((i / side) % side), 0.8 + 1.6 * (i / (side * side)));
    packing.add_object(p, {at, {0.3 * i, 0.5, 0.2 * i}});
  }
  packing.add_pairs_within(1e9);  // every pair: objects travel far in a least-volume solve
  const double start = 1.6 * side;
  packing.set_variable_container({start, start, 1.6 * std::ceil(double(count) / (side * side))}, {0.5, 0.5, 0.5},
                                 {100, 100, 100});
  packing.minimise_container_volume();
  const nlp::Problem problem = packing.build();
  fmt::print("{} polyhedra ({} hull points each), {} pairs, {} variables, {} constraints\n", count, points,
             packing.pair_count(), problem.variable_count(), problem.constraint_count());

  nlp::Result r;
  if (backend == "ipopt") {
#if PHIPACK_WITH_IPOPT
    nlp::IpoptSolver s;
    s.tolerance = tolerance;
    r = s.solve(problem);
#else
    fmt::print(stderr, "this build has no IPOPT backend\n");
    return 2;
#endif
  } else {
    const std::map<std::string, nlp::NloptAlgorithm> algorithms{{"slsqp", nlp::NloptAlgorithm::slsqp},
                                                                {"mma", nlp::NloptAlgorithm::mma},
                                                                {"ccsaq", nlp::NloptAlgorithm::ccsaq},
                                                                {"cobyla", nlp::NloptAlgorithm::cobyla},
                                                                {"auglag", nlp::NloptAlgorithm::auglag_lbfgs}};
    const auto it = algorithms.find(backend);
    if (it == algorithms.end()) {
      fmt::print(stderr, "unknown backend '{}'\n", backend);
      return 2;
    }
    nlp::NloptSolver s;
    s.algorithm = it->second;
    s.relative_x_tolerance = tolerance;
    s.relative_f_tolerance = tolerance * 1e-2;
    s.max_evaluations = 20000;
    r = s.solve(problem);
  }

  const Vec3<double> box = packing.container(r.x);
  fmt::print("{}: {} after {} evaluations in {:.3f} s\n", backend, nlp::to_string(r.status), r.evaluations, r.seconds);
  fmt::print("box {:.4f} x {:.4f} x {:.4f}, volume {:.5f}, packing density {:.4f}\n", box[0], box[1], box[2],
             box.prod(), volume / box.prod());

  // Certificate: every pair's signed distance and every particle's containment slack.
  double closest = 1e300, slack = 1e300;
  for (int i = 0; i < packing.object_count(); ++i) {
    const auto pi = to_placement(packing.pose(r.x, i));
    slack = std::min(slack, containment_phi(packing.shape(i), pi, box));
    for (int j = i + 1; j < packing.object_count(); ++j) {
      closest = std::min(
          closest, signed_distance(packing.shape(i), pi, packing.shape(j), to_placement(packing.pose(r.x, j))).value);
    }
  }
  fmt::print("certified: smallest pair distance {:+.3e}, smallest containment slack {:+.3e}\n", closest, slack);
  return r.ok() && closest > -1e-6 && slack > -1e-6 ? 0 : 1;
}
