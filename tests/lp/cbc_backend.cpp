// The mixed-integer backend (Cbc): small programs whose integer optimum differs from the LP's.
#include <catch2/catch.hpp>
#include <phipack/lp/cbc_backend.hpp>
#include <phipack/lp/clp_backend.hpp>

using namespace phipack::lp;

namespace {
// maximise 5x + 4y (minimise its negative)  s.t.  6x + 4y ≤ 24,  x + 2y ≤ 6: the LP's corner is
// (3, 1.5) with 21; the integer optimum is (4, 0) with 20.
LinearProgram knapsack(bool integer) {
  LinearProgram p;
  const int x = p.add_column(-5, 0, infinity), y = p.add_column(-4, 0, infinity);
  if (integer) {
    p.set_integer(x);
    p.set_integer(y);
  }
  const int r0 = p.add_row(-infinity, 24), r1 = p.add_row(-infinity, 6);
  p.add_entry(r0, x, 6);
  p.add_entry(r0, y, 4);
  p.add_entry(r1, x, 1);
  p.add_entry(r1, y, 2);
  return p;
}
}  // namespace

TEST_CASE("Cbc finds the integer optimum where the LP's corner is fractional", "[lp]") {
  const LpSolution lp = ClpSolver{}(knapsack(false));
  REQUIRE(lp.status == LpStatus::optimal);
  CHECK(lp.objective == Approx(-21).margin(1e-7));
  const LpSolution ip = CbcSolver{}(knapsack(true));
  REQUIRE(ip.status == LpStatus::optimal);
  CHECK(ip.objective == Approx(-20).margin(1e-7));
  CHECK(ip.x[0] == Approx(4).margin(1e-7));
  CHECK(ip.x[1] == Approx(0).margin(1e-7));
  CHECK(ip.bound <= ip.objective + 1e-7);  // a bound of a minimisation lies below
  // Without integer columns Cbc solves the relaxation.
  CHECK(CbcSolver{}(knapsack(false)).objective == Approx(-21).margin(1e-6));
}

TEST_CASE("Cbc says when an integer program has no solution", "[lp]") {
  LinearProgram p;  // 2x = 1 with x whole
  const int x = p.add_column(0, 0, 10);
  p.set_integer(x);
  const int r = p.add_row(1, 1);
  p.add_entry(r, x, 2);
  CHECK(CbcSolver{}(p).status == LpStatus::infeasible);
  CHECK_THROWS(p.set_integer(3));
}

TEST_CASE("Cbc proves that no integer point beats a cut-off the relaxation still meets", "[lp]") {
  // 5x + 4y ≥ 20.5 on the knapsack: the LP's corner (value 21) meets it, no integer point does;
  // the cutting-stock plan asks for "fewer platforms than the best plan" this way.
  for (const bool integer : {true, false}) {
    LinearProgram p = knapsack(integer);
    const int better = p.add_row(-infinity, -20.5);
    p.add_entry(better, 0, -5);
    p.add_entry(better, 1, -4);
    CHECK(CbcSolver{}(p).status == (integer ? LpStatus::infeasible : LpStatus::optimal));
  }
}
