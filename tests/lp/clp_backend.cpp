#include <catch2/catch.hpp>
#include <phipack/lp/clp_backend.hpp>

using namespace phipack::lp;

namespace {
// minimise −x − y  s.t.  x + 2y ≤ 4,  3x + y ≤ 6,  x, y ≥ 0: the optimum is the corner (1.6, 1.2).
LinearProgram corner_program() {
  LinearProgram p;
  const int x = p.add_column(-1, 0, infinity), y = p.add_column(-1, 0, infinity);
  const int r0 = p.add_row(-infinity, 4), r1 = p.add_row(-infinity, 6);
  p.add_entry(r0, x, 1);
  p.add_entry(r0, y, 2);
  p.add_entry(r1, x, 3);
  p.add_entry(r1, y, 1);
  return p;
}
}  // namespace

TEST_CASE("Clp solves a small LP by every method to its corner", "[lp]") {
  for (auto method :
       {ClpSolver::Method::dual, ClpSolver::Method::primal, ClpSolver::Method::barrier, ClpSolver::Method::automatic}) {
    ClpSolver solve;
    solve.method = method;
    const LpSolution s = solve(corner_program());
    REQUIRE(s.status == LpStatus::optimal);
    REQUIRE(s.x.size() == 2);
    CHECK(s.x[0] == Approx(1.6).margin(1e-7));
    CHECK(s.x[1] == Approx(1.2).margin(1e-7));
    CHECK(s.objective == Approx(-2.8).margin(1e-7));
    // Both rows are active: the duals solve y·A = c, (−0.2, −0.4) for (x + 2y ≤ 4, 3x + y ≤ 6).
    REQUIRE(s.duals.size() == 2);
    CHECK(s.duals[0] == Approx(-0.4).margin(1e-7));
    CHECK(s.duals[1] == Approx(-0.2).margin(1e-7));
  }
}

TEST_CASE("Clp reports an infeasible and an unbounded LP, and keeps trailing empty columns", "[lp]") {
  LinearProgram infeasible;
  const int x = infeasible.add_column(1, 0, 1);
  infeasible.add_entry(infeasible.add_row(2, infinity), x, 1);  // x ≥ 2 with x ≤ 1
  CHECK(ClpSolver{}(infeasible).status == LpStatus::infeasible);

  LinearProgram unbounded;
  const int u = unbounded.add_column(-1, 0, infinity);
  unbounded.add_entry(unbounded.add_row(0, infinity), u, 1);
  ClpSolver primal;
  primal.method = ClpSolver::Method::primal;
  CHECK(primal(unbounded).status == LpStatus::unbounded);

  LinearProgram p = corner_program();
  p.add_column(1, -3, 5);  // in no row: its optimum is its lower bound
  const LpSolution s = ClpSolver{}(p);
  REQUIRE(s.status == LpStatus::optimal);
  REQUIRE(s.x.size() == 3);
  CHECK(s.x[2] == Approx(-3));
}

TEST_CASE("a linear program rejects entries outside it and inverted bounds", "[lp]") {
  LinearProgram p;
  CHECK_THROWS_AS(p.add_column(0, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(p.add_row(1, 0), std::invalid_argument);
  p.add_column(0, 0, 1);
  p.add_row(0, 1);
  CHECK_THROWS_AS(p.add_entry(1, 0, 1.0), std::out_of_range);
  CHECK_THROWS_AS(p.add_entry(0, 1, 1.0), std::out_of_range);
}
