// The mixed-integer backend on COIN-OR Cbc (Debian's coinor-libcbc-dev): Cbc's branch and cut over
// Clp's LPs, for the small integer programs of planning (columns that take whole values, marked
// with LinearProgram::set_integer). A time limit stops the search with the best solution found,
// its status `feasible` and LpSolution::bound the best proven bound; a node limit does the same,
// reproducibly.
#pragma once

#include "phipack/lp/linear_program.hpp"

#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>
#include <string>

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
    // Cbc's standard driver (its presolve, heuristics and cut generators), cuts at the root only:
    // on a 20-type platform plan it found and proved 87 platforms within 100 000 nodes where bare
    // branch and bound stopped at 88 after 200 000; cuts at every node made each node dearer.
    CbcMain0(model);
    const std::string limit_seconds = std::to_string(seconds), limit_nodes = std::to_string(nodes),
                      limit_gap = std::to_string(gap), log = std::to_string(log_level);
    const char* argv[] = {"phipack",
                          "-log",
                          log.c_str(),
                          "-sec",
                          limit_seconds.c_str(),
                          "-maxNodes",
                          limit_nodes.c_str(),
                          "-ratioGap",
                          limit_gap.c_str(),
                          "-cuts",
                          "root",
                          "-solve",
                          "-quit"};
    CbcMain1(int(sizeof argv / sizeof argv[0]), argv, model);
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
