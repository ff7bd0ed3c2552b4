// The LP backend on COIN-OR Clp (Debian's coinor-libclp-dev): dual simplex on a sparse matrix.
// It is the one header that sees Clp's types; include it only where the program links the
// component phipack::lp (built when CMake finds Clp: PHIPACK_WITH_CLP).
#pragma once

#include "phipack/lp/linear_program.hpp"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

namespace phipack::lp {

struct ClpSolver {
  int log_level = 0;  ///< Clp's own printing: 0 silent, 1 a line per solve, up to 4
  enum class Method { dual, primal, barrier, barrier_no_crossover, automatic };
  /// The interior-point method (with Clp's crossover to a vertex) is the default: on the
  /// compaction's programs (tens of thousands of sparse rows) it took 0.5–1 s a step where the dual
  /// simplex took 9–13 s and the primal 2–4 s. automatic is Clp's initialSolve, which chooses.
  Method method = Method::barrier;

  LpSolution operator()(const LinearProgram& program) const {
    LpSolution out;
    CoinPackedMatrix matrix(true, program.entry_row().data(), program.entry_column().data(),
                            program.entry_value().data(), CoinBigIndex(program.entries()));
    // Trailing empty rows or columns would be lost by the triplet constructor.
    matrix.setDimensions(program.rows(), program.columns());
    ClpSimplex model;
    model.setLogLevel(log_level);
    model.loadProblem(matrix, program.column_lower().data(), program.column_upper().data(), program.cost().data(),
                      program.row_lower().data(), program.row_upper().data());
    model.setOptimizationDirection(1);  // minimise
    switch (method) {
      case Method::dual:
        model.dual();
        break;
      case Method::primal:
        model.primal();
        break;
      case Method::barrier: {
        ClpSolve how;
        how.setSolveType(ClpSolve::useBarrier);
        model.initialSolve(how);
        break;
      }
      case Method::barrier_no_crossover: {
        ClpSolve how;
        how.setSolveType(ClpSolve::useBarrierNoCross);
        model.initialSolve(how);
        break;
      }
      case Method::automatic:
        model.initialSolve();
        break;
    }
    out.iterations = model.numberIterations();
    if (model.isProvenOptimal()) {
      out.status = LpStatus::optimal;
      const double* x = model.primalColumnSolution();
      out.x.assign(x, x + program.columns());
      const double* y = model.dualRowSolution();
      out.duals.assign(y, y + program.rows());
      out.objective = model.objectiveValue();
      out.bound = out.objective;
    } else if (model.isProvenPrimalInfeasible()) {
      out.status = LpStatus::infeasible;
    } else if (model.isProvenDualInfeasible()) {
      out.status = LpStatus::unbounded;
    } else {
      out.status = LpStatus::failed;
    }
    return out;
  }
};

}  // namespace phipack::lp
