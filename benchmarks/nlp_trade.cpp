// The speed–accuracy trade of the NLP backends on the same packing instances: for each backend,
// algorithm and tolerance, the wall time, final objective, largest constraint violation (measured
// afresh), certified overlap and status; then how time grows with the number of pairs.
//   ./build/benchmarks/phipack-nlp-trade
#include <phipack/nlp/nlopt_backend.hpp>
#include <phipack/nlp/packing_problem.hpp>
#include <phipack/phipack.hpp>
#if PHIPACK_WITH_IPOPT
#include <phipack/nlp/ipopt_backend.hpp>
#endif

#include <fmt/core.h>

#include <functional>

namespace {
using namespace phipack;
using ProblemOf = nlp::PackingProblem<ConvexPolyhedron<double>, Sphere<double>>;

struct Instance {
  std::string name;
  std::function<ProblemOf()> make;
  double optimum;  // NaN when unknown
};

ProblemOf spheres(int n) {
  ProblemOf pk;
  for (int i = 0; i < n; ++i)
    pk.add_object(Sphere<double>(1.0), {{1.1 + 2.2 * (i % 2), 1.1 + 2.2 * (i / 2), 1.1 + 0.05 * i}, {0, 0.3, 0}});
  pk.add_pairs_within(1e9);
  pk.set_variable_container({4.6, n > 2 ? 4.6 : 2.6, 2.6}, {1, 1, 1}, {50, 50, 50});
  pk.minimise_container_volume();
  return pk;
}

ProblemOf cubes8() {
  ProblemOf pk;
  const auto cube = platonic_solid<double>(PlatonicSolid::cube, 1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int i = 0; i < 8; ++i) {
    pk.add_object(cube, {{0.6 + 1.2 * (i & 1), 0.6 + 1.2 * ((i >> 1) & 1), 0.6 + 1.2 * ((i >> 2) & 1)},
                         {jitter(rng), jitter(rng), jitter(rng)}});
  }
  pk.add_pairs_within(1e9);
  pk.set_variable_container({2.5, 2.5, 2.5}, {1, 1, 1}, {10, 10, 10});
  pk.minimise_container_volume();
  return pk;
}

/// n random polyhedra (mean width 1) in a row, pressed down one after the other: the pairs grow
/// with n while every local problem stays alike.
ProblemOf polyhedra(int n, bool all_pairs = true) {
  ProblemOf pk;
  std::mt19937_64 rng(7);
  const int side = static_cast<int>(std::ceil(std::cbrt(double(n))));
  for (int i = 0; i < n; ++i) {
    RandomPolyhedronOptions<double> o;
    o.points = 16;
    o.aspect = {1.0, 0.85, 0.7};
    pk.add_object(random_convex_polyhedron<double>(rng, o),
                  {{0.8 + 1.6 * (i % side), 0.8 + 1.6 * ((i / side) % side), 0.8 + 1.6 * (i / (side * side))},
                   {0.3 * i, 0.5, 0.2 * i}});
  }
  pk.add_pairs_within(all_pairs ? 1e9 : 0.5);
  pk.set_variable_container({1.6 * side, 1.6 * side, 1.6 * std::ceil(double(n) / (side * side))}, {0.5, 0.5, 0.5},
                            {100, 100, 100});
  pk.minimise_container_volume();
  return pk;
}

double overlap(const ProblemOf& pk, std::span<const double> x) {
  double closest = 1e300;
  for (int i = 0; i < pk.object_count(); ++i)
    for (int j = i + 1; j < pk.object_count(); ++j) {
      closest = std::min(
          closest, std::visit(
                       [&](const auto& a, const auto& b) {
                         return signed_distance(a, to_placement(pk.pose(x, i)), b, to_placement(pk.pose(x, j))).value;
                       },
                       pk.shape(i), pk.shape(j)));
    }
  return std::max(0.0, -closest);
}

struct Row {
  std::string backend;
  std::function<nlp::Result(const nlp::Problem&)> solve;
};

std::vector<Row> backends(double tol) {
  std::vector<Row> rows;
  for (auto a : {nlp::NloptAlgorithm::slsqp, nlp::NloptAlgorithm::mma, nlp::NloptAlgorithm::ccsaq,
                 nlp::NloptAlgorithm::cobyla, nlp::NloptAlgorithm::auglag_lbfgs}) {
    rows.push_back({fmt::format("NLopt {}", nlp::to_string(a)), [a, tol](const nlp::Problem& p) {
                      nlp::NloptSolver s;
                      s.algorithm = a;
                      s.relative_x_tolerance = tol;
                      s.relative_f_tolerance = tol * 1e-2;
                      s.max_evaluations = 20000;
                      s.max_seconds = 30;
                      return s.solve(p);
                    }});
  }
#if PHIPACK_WITH_IPOPT
  rows.push_back({"IPOPT", [tol](const nlp::Problem& p) {
                    nlp::IpoptSolver s;
                    s.tolerance = tol;
                    s.max_seconds = 30;
                    return s.solve(p);
                  }});
#endif
  return rows;
}
}  // namespace

int main() {
  const std::vector<Instance> instances = {{"2 spheres", [] { return spheres(2); }, 16.0},
                                           {"4 spheres", [] { return spheres(4); }, 32.0},
                                           {"8 cubes", cubes8, 8.0},
                                           {"6 polyhedra", [] { return polyhedra(6); }, std::nan("")}};
  fmt::print(
      "| instance | backend | tol | status | seconds | evaluations | objective | rel. gap to optimum | max violation | "
      "certified overlap |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& inst : instances) {
    for (double tol : {1e-6, 1e-9}) {
      for (const auto& b : backends(tol)) {
        const ProblemOf pk = inst.make();
        const nlp::Problem p = pk.build();
        const nlp::Result r = b.solve(p);
        const std::string gap =
            std::isnan(inst.optimum) ? "—" : fmt::format("{:.1e}", (r.objective - inst.optimum) / inst.optimum);
        fmt::print("| {} | {} | {:.0e} | {} | {:.3f} | {} | {:.6f} | {} | {:.1e} | {:.1e} |\n", inst.name, b.backend,
                   tol, nlp::to_string(r.status), r.seconds, r.evaluations, r.objective, gap, r.max_violation,
                   overlap(pk, r.x));
      }
    }
  }
  fmt::print(
      "\nTime against the number of pairs (random polyhedra, all pairs, IPOPT if present else SLSQP, tol 1e-6):\n\n");
  fmt::print(
      "| polyhedra | pairs | variables | constraints | status | seconds | evaluations "
      "|\n|---|---|---|---|---|---|---|\n");
  for (int n : {2, 4, 8, 12, 16}) {
    const ProblemOf pk = polyhedra(n);
    const nlp::Problem p = pk.build();
    const auto rows = backends(1e-6);
    const nlp::Result r = rows.back().solve(p);
    fmt::print("| {} | {} | {} | {} | {} | {:.3f} | {} |\n", n, pk.pair_count(), p.variable_count(),
               p.constraint_count(), nlp::to_string(r.status), r.seconds, r.evaluations);
  }
  return 0;
}
