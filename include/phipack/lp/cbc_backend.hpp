// The mixed-integer backend on COIN-OR Cbc (Debian's coinor-libcbc-dev): branch and bound over
// Clp's LPs, for the small integer programs of planning (columns that take whole values, marked
// with LinearProgram::set_integer). A time limit stops the search with the best solution found,
// its status `feasible` and LpSolution::bound the best proven bound; a node limit does the same,
// reproducibly.
#pragma once

#include "phipack/lp/linear_program.hpp"

#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>

namespace phipack::lp {

struct CbcSolver {
  int log_level = 0;    ///< Cbc's own printing: 0 silent
  double seconds = 10;  ///< the search stops after this (then status feasible if a solution exists)
  /// The search stops after this many branch-and-bound nodes: unlike the time limit, the same
  /// result on every machine.
  int nodes = 1 << 30;
  double gap = 1e-9;  ///< relative gap at which a solution counts as optimal

  LpSolution operator()(const LinearProgram& program) const {
    LpSolution out;
    CoinPackedMatrix matrix(true, program.entry_row().data(), program.entry_column().data(),
                            program.entry_value().data(), CoinBigIndex(program.entries()));
    matrix.setDimensions(program.rows(), program.columns());
    OsiClpSolverInterface lp;
    lp.messageHandler()->setLogLevel(0);
    lp.loadProblem(matrix, program.column_lower().data(), program.column_upper().data(), program.cost().data(),
                   program.row_lower().data(), program.row_upper().data());
    for (int j = 0; j < program.columns(); ++j)
      if (program.integer()[std::size_t(j)]) lp.setInteger(j);
    lp.setObjSense(1);  // minimise
    CbcModel model(lp);
    model.setLogLevel(log_level);
    model.messageHandler()->setLogLevel(log_level);
    model.setMaximumSeconds(seconds);
    model.setMaximumNodes(nodes);
    model.setAllowableFractionGap(gap);
    model.branchAndBound();
    out.iterations = model.getIterationCount();
    const double* x = model.bestSolution();
    if (x != nullptr) {
      out.x.assign(x, x + program.columns());
      out.objective = model.getObjValue();
      out.bound = model.getBestPossibleObjValue();
      out.status = model.isProvenOptimal() ? LpStatus::optimal : LpStatus::feasible;
    } else if (model.isProvenInfeasible()) {
      out.status = LpStatus::infeasible;
    } else if (model.isContinuousUnbounded()) {
      out.status = LpStatus::unbounded;
    } else {
      out.status = LpStatus::failed;
    }
    return out;
  }
};

}  // namespace phipack::lp
