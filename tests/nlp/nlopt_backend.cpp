#include <catch2/catch.hpp>
#include <phipack/nlp/nlopt_backend.hpp>

#include "support/hs_problems.hpp"

#include <thread>

using namespace phipack::nlp;
using namespace hs;

namespace {

const NloptAlgorithm all_algorithms[] = {NloptAlgorithm::slsqp, NloptAlgorithm::mma, NloptAlgorithm::ccsaq,
                                         NloptAlgorithm::cobyla, NloptAlgorithm::auglag_lbfgs};
}  // namespace

TEST_CASE("NLopt backend solves Hock-Schittkowski 35, 71 and 76 to their published optima", "[nlp][nlopt]") {
  struct Case {
    const char* name;
    Problem (*make)();
    double optimum;
  };
  for (const Case& c :
       {Case{"HS35", hs35, 1.0 / 9.0}, Case{"HS71", hs71, 17.0140172891}, Case{"HS76", hs76, -4.6818181818}}) {
    for (const auto algorithm : all_algorithms) {
      // MMA and CCSAQ have no equality constraints: the backend puts them inside AUGLAG_EQ with
      // a tight dual tolerance, which is what makes HS71 reachable for MMA.
      NloptSolver solver;
      solver.algorithm = algorithm;
      solver.max_evaluations = 20000;
      const Problem p = c.make();
      const Result r = solver.solve(p);
      CAPTURE(c.name, to_string(algorithm), to_string(r.status), r.objective, r.max_violation, r.evaluations,
              r.message);
      // COBYLA reaches HS71's optimum to 1e-10 but its step-size test never fires on the sphere
      // equality (measured: still going after 20000 evaluations), so there it may run out.
      if (algorithm == NloptAlgorithm::cobyla && c.make == hs71) {
        REQUIRE((r.status == Status::converged || r.status == Status::iteration_limit));
      } else {
        REQUIRE(r.status == Status::converged);
      }
      REQUIRE(r.objective == Approx(c.optimum).epsilon(1e-5));
      REQUIRE(r.max_violation < 1e-6);
    }
  }
}

TEST_CASE("NLopt backend: failures are statuses", "[nlp][nlopt][errors]") {
  NloptSolver solver;
  {
    Problem p = hs35();
    p.set_objective([](std::span<const double>, std::span<double>) -> double { throw std::runtime_error("boom"); });
    const Result r = solver.solve(p);
    REQUIRE(r.status == Status::callback_error);
    REQUIRE(r.message == "boom");
  }
  {
    Problem p = hs35();
    p.set_objective([](std::span<const double>, std::span<double>) { return std::nan(""); });
    REQUIRE(solver.solve(p).status == Status::numerical_error);
  }
  {
    NloptSolver limited;
    limited.max_evaluations = 3;
    REQUIRE(limited.solve(hs71()).status == Status::iteration_limit);
  }
  {
    // x ≥ 2 by a constraint and x ≤ 1 by its bound: nothing is feasible.
    Problem p;
    p.add_variable(0.0, -10.0, 1.0);
    p.set_objective([](std::span<const double> x, std::span<double> g) {
      if (!g.empty()) g[0] = 1;
      return x[0];
    });
    p.add_constraints({ConstraintKind::inequality,
                       1,
                       {{0, 0}},
                       [](std::span<const double> x, std::span<double> v, std::span<double> j) {
                         v[0] = x[0] - 2;
                         if (!j.empty()) j[0] = 1;
                       }});
    const Result r = solver.solve(p);
    REQUIRE(r.status != Status::converged);
    REQUIRE(r.max_violation > 0.5);
  }
  {
    // Derivative-free COBYLA on HS71 needs thousands of evaluations; a microsecond is not enough.
    NloptSolver hurried;
    hurried.algorithm = NloptAlgorithm::cobyla;
    hurried.max_evaluations = 1000000;
    hurried.max_seconds = 1e-6;
    REQUIRE(hurried.solve(hs71()).status == Status::time_limit);
  }
  {
    // Unbounded: minimise x with nothing to stop it: a status, not a crash or a wrong "infeasible".
    Problem p;
    p.add_variable(0.0);
    p.set_objective([](std::span<const double> x, std::span<double> g) {
      if (!g.empty()) g[0] = 1;
      return x[0];
    });
    NloptSolver limited;
    limited.max_evaluations = 200;
    const Result r = limited.solve(p);
    CAPTURE(to_string(r.status), r.objective);
    REQUIRE((r.status == Status::numerical_error || r.status == Status::iteration_limit));
  }
  REQUIRE(solver.solve(Problem{}).status == Status::invalid_problem);
  Problem bad;
  REQUIRE_THROWS_AS(bad.add_variable(0.0, 1.0, -1.0), std::invalid_argument);
  bad.add_variable(0.0);
  REQUIRE_THROWS_AS(bad.add_constraints({ConstraintKind::inequality, 1, {{0, 3}}, [](auto, auto, auto) {}}),
                    std::invalid_argument);
}

TEST_CASE("NLopt solves are reentrant: two threads, same answers", "[nlp][nlopt]") {
  Result a, b;
  std::thread t1([&] { a = NloptSolver{}.solve(hs71()); });
  std::thread t2([&] { b = NloptSolver{}.solve(hs71()); });
  t1.join();
  t2.join();
  REQUIRE(a.ok());
  REQUIRE(a.x == b.x);
}
