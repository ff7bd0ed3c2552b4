#include <catch2/catch.hpp>
#include <phipack/nlp/ipopt_backend.hpp>
#include <phipack/nlp/packing_problem.hpp>
#include <phipack/phipack.hpp>

#include "support/hs_problems.hpp"

using namespace phipack;
using namespace phipack::nlp;

TEST_CASE("IPOPT backend solves Hock-Schittkowski 35, 71 and 76 to their published optima", "[nlp][ipopt]") {
  struct Case {
    const char* name;
    Problem (*make)();
    double optimum;
  };
  for (const Case& c : {Case{"HS35", hs::hs35, 1.0 / 9.0}, Case{"HS71", hs::hs71, 17.0140172891},
                        Case{"HS76", hs::hs76, -4.6818181818}}) {
    const Result r = IpoptSolver{}.solve(c.make());
    CAPTURE(c.name, to_string(r.status), r.objective, r.max_violation, r.iterations, r.message);
    REQUIRE(r.status == Status::converged);
    REQUIRE(r.objective == Approx(c.optimum).epsilon(1e-6));
    REQUIRE(r.max_violation < 1e-7);
  }
}

TEST_CASE("IPOPT backend: failures are statuses", "[nlp][ipopt][errors]") {
  Problem p = hs::hs35();
  p.set_objective([](std::span<const double>, std::span<double>) -> double { throw std::runtime_error("boom"); });
  const Result r = IpoptSolver{}.solve(p);
  REQUIRE(r.status == Status::callback_error);
  REQUIRE(r.message == "boom");
  IpoptSolver limited;
  limited.max_iterations = 2;
  REQUIRE(limited.solve(hs::hs71()).status == Status::iteration_limit);
  REQUIRE(IpoptSolver{}.solve(Problem{}).status == Status::invalid_problem);
}

TEST_CASE("IPOPT packs two unit spheres into the box of volume 16", "[nlp][ipopt][packing]") {
  PackingProblem<Sphere<double>> pk;
  pk.add_object(Sphere<double>(1.0), {{1.1, 1.2, 1.1}, {0, 0.3, 0}});
  pk.add_object(Sphere<double>(1.0), {{3.3, 1.0, 1.2}, {0, 0.3, 0}});
  pk.add_pairs_within(10);
  pk.set_variable_container({4.6, 2.6, 2.5}, {1, 1, 1}, {20, 20, 20});
  pk.minimise_container_volume();
  const Result r = IpoptSolver{}.solve(pk.build());
  CAPTURE(to_string(r.status), r.objective, r.iterations);
  REQUIRE(r.ok());
  REQUIRE(r.objective == Approx(16.0).epsilon(1e-6));
}
