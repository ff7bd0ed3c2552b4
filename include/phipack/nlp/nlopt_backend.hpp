// NLopt backend for phipack::nlp::Problem. Needs NLopt (Debian: libnlopt-cxx-dev): link the
// component phipack::nlopt.
//
// NLopt wants c(x) ≤ 0 with a dense m × n Jacobian, so g(x) ≥ 0 is passed as −g(x) ≤ 0 and the
// sparse Jacobian is scattered into a dense one (fine for the small local problems of packing;
// use IPOPT for large sparse ones). Algorithms without equality constraints (MMA, CCSA) run inside
// NLopt's AUGLAG_EQ when the problem has equalities.
//
// Every solve builds its own nlopt::opt: no state is shared between calls, so independent
// problems can be solved on several threads. A callback that throws or returns NaN stops the
// solve with Status::callback_error or Status::numerical_error; it never escapes as a crash.
#pragma once

#include "phipack/nlp/problem.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <exception>

namespace phipack::nlp {

enum class NloptAlgorithm {
  slsqp,         ///< sequential quadratic programming (gradient)
  mma,           ///< method of moving asymptotes (gradient; inequalities only)
  ccsaq,         ///< conservative convex separable quadratic approximations (gradient; inequalities only)
  cobyla,        ///< linear approximations, derivative-free
  auglag_lbfgs,  ///< augmented Lagrangian with an L-BFGS inner solver (gradient)
};

inline const char* to_string(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::slsqp:
      return "SLSQP";
    case NloptAlgorithm::mma:
      return "MMA";
    case NloptAlgorithm::ccsaq:
      return "CCSAQ";
    case NloptAlgorithm::cobyla:
      return "COBYLA";
    case NloptAlgorithm::auglag_lbfgs:
      return "AUGLAG+LBFGS";
  }
  return "?";
}

struct NloptSolver {
  NloptAlgorithm algorithm = NloptAlgorithm::slsqp;
  double relative_x_tolerance = 1e-10;
  double relative_f_tolerance = 1e-12;
  double constraint_tolerance = 1e-9;
  int max_evaluations = 2000;
  double max_seconds = 0;  ///< 0: no limit

  [[nodiscard]] Result solve(const Problem& problem) const;
};

namespace detail {

struct NloptContext {
  const Problem& problem;
  std::vector<double> values;
  std::vector<double> jacobian;
  std::vector<JacobianEntry> structure;
  std::string error;
  bool nan = false;
};

inline double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<NloptContext*>(data);
  try {
    const double f =
        c.problem.objective(std::span<const double>(x, n), grad ? std::span<double>(grad, n) : std::span<double>{});
    if (!std::isfinite(f) || (grad && !finite_all(std::span<const double>(grad, n)))) {
      c.nan = true;
      throw nlopt::forced_stop();
    }
    return f;
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (const std::exception& e) {
    c.error = e.what();
    throw nlopt::forced_stop();
  }
}

/// Rows [first, first + count) of one kind, signed so that NLopt's c ≤ 0 means feasible.
struct NloptRows {
  NloptContext* context;
  ConstraintKind kind;
  double sign;  // −1: g ≥ 0 → −g ≤ 0;  +1: h = 0 as is
};

inline void nlopt_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto& rows = *static_cast<NloptRows*>(data);
  auto& c = *rows.context;
  try {
    const auto& problem = c.problem;
    const std::span<const double> xs(x, n);
    problem.constraints(xs, c.values, grad ? std::span<double>(c.jacobian) : std::span<double>{});
    if (!finite_all(c.values) || (grad && !finite_all(c.jacobian))) {
      c.nan = true;
      throw nlopt::forced_stop();
    }
    if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
    unsigned out = 0;
    for (std::size_t b = 0; b < problem.blocks().size(); ++b) {
      const auto& block = problem.blocks()[b];
      if (block.kind != rows.kind) continue;
      const int first = problem.first_row(b);
      for (int r = 0; r < block.rows; ++r)
        result[out + static_cast<unsigned>(r)] = rows.sign * c.values[static_cast<std::size_t>(first + r)];
      if (grad) {
        const int e0 = problem.first_entry(b);
        for (std::size_t k = 0; k < block.structure.size(); ++k) {
          const auto& e = block.structure[k];
          grad[(out + static_cast<unsigned>(e.row)) * n + static_cast<unsigned>(e.column)] +=
              rows.sign * c.jacobian[static_cast<std::size_t>(e0) + k];
        }
      }
      out += static_cast<unsigned>(block.rows);
    }
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (const std::exception& e) {
    c.error = e.what();
    throw nlopt::forced_stop();
  }
}

inline nlopt::algorithm nlopt_algorithm(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::slsqp:
      return nlopt::LD_SLSQP;
    case NloptAlgorithm::mma:
      return nlopt::LD_MMA;
    case NloptAlgorithm::ccsaq:
      return nlopt::LD_CCSAQ;
    case NloptAlgorithm::cobyla:
      return nlopt::LN_COBYLA;
    case NloptAlgorithm::auglag_lbfgs:
      return nlopt::LD_AUGLAG;
  }
  return nlopt::LD_SLSQP;
}

}  // namespace detail

inline Result NloptSolver::solve(const Problem& problem) const {
  const auto t0 = std::chrono::steady_clock::now();
  Result result;
  if (!detail::start_result(problem, result)) return result;
  const auto n = static_cast<unsigned>(problem.variable_count());
  detail::NloptContext context{problem,
                               std::vector<double>(static_cast<std::size_t>(problem.constraint_count())),
                               std::vector<double>(static_cast<std::size_t>(problem.nonzero_count())),
                               {},
                               {},
                               false};
  unsigned inequalities = 0, equalities = 0;
  for (const auto& b : problem.blocks())
    (b.kind == ConstraintKind::inequality ? inequalities : equalities) += static_cast<unsigned>(b.rows);
  const bool splits_equalities = algorithm == NloptAlgorithm::mma || algorithm == NloptAlgorithm::ccsaq;

  detail::NloptRows ineq{&context, ConstraintKind::inequality, -1.0};
  detail::NloptRows eq_plus{&context, ConstraintKind::equality, +1.0};
  try {
    // MMA and CCSA handle no equalities: they become the inner solver of NLopt's AUGLAG_EQ,
    // which puts only the equalities into its augmented Lagrangian.
    const bool wrap_equalities = splits_equalities && equalities > 0;
    nlopt::opt opt(wrap_equalities ? nlopt::LD_AUGLAG_EQ : detail::nlopt_algorithm(algorithm), n);
    // MMA and CCSA solve a dual subproblem per step to NLopt's default 1e-9; on a curved equality
    // such as HS71's sphere that is too loose for the outer penalty to settle (MMA stopped at
    // 17.0725 or 28.96 instead of 17.0140, measured), and 1e-14 reaches the optimum.
    const auto tighten_dual = [&](nlopt::opt& o) {
      if (splits_equalities) o.set_param("dual_ftol_rel", 1e-14);
    };
    if (!wrap_equalities) tighten_dual(opt);  // else opt is AUGLAG_EQ, and its inner solver gets it
    if (wrap_equalities) {
      nlopt::opt inner(detail::nlopt_algorithm(algorithm), n);
      inner.set_xtol_rel(std::max(relative_x_tolerance, 1e-8));
      inner.set_ftol_rel(std::max(relative_f_tolerance, 1e-8));
      inner.set_maxeval(max_evaluations);
      tighten_dual(inner);
      opt.set_local_optimizer(inner);
    }
    if (algorithm == NloptAlgorithm::auglag_lbfgs) {
      // The inner solves need not be tighter than the outer one; too tight and L-BFGS reports
      // a generic failure that AUGLAG passes on although the iterate is optimal (HS35, HS76).
      nlopt::opt inner(nlopt::LD_LBFGS, n);
      inner.set_xtol_rel(std::max(relative_x_tolerance, 1e-8));
      inner.set_ftol_rel(std::max(relative_f_tolerance, 1e-8));
      inner.set_maxeval(max_evaluations);
      opt.set_local_optimizer(inner);
    }
    opt.set_lower_bounds(problem.lower());
    opt.set_upper_bounds(problem.upper());
    opt.set_min_objective(detail::nlopt_objective, &context);
    if (inequalities > 0)
      opt.add_inequality_mconstraint(detail::nlopt_constraints, &ineq,
                                     std::vector<double>(inequalities, constraint_tolerance));
    if (equalities > 0) {
      opt.add_equality_mconstraint(detail::nlopt_constraints, &eq_plus,
                                   std::vector<double>(equalities, constraint_tolerance));
    }
    opt.set_xtol_rel(relative_x_tolerance);
    opt.set_ftol_rel(relative_f_tolerance);
    opt.set_maxeval(max_evaluations);
    if (max_seconds > 0) opt.set_maxtime(max_seconds);
    // NLopt rejects a start outside the bounds; clamp it, as every backend would.
    for (std::size_t i = 0; i < result.x.size(); ++i)
      result.x[i] = std::clamp(result.x[i], problem.lower()[i], problem.upper()[i]);
    double f = 0;
    nlopt::result r = nlopt::FAILURE;
    try {
      r = opt.optimize(result.x, f);
    } catch (const nlopt::roundoff_limited&) {
      r = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      r = nlopt::FORCED_STOP;
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::runtime_error& e) {  // NLopt's generic failure: still report what was spent
      r = nlopt::FAILURE;
      result.message = e.what();
    }
    result.evaluations = opt.get_numevals();
    result.iterations = result.evaluations;
    switch (r) {
      case nlopt::SUCCESS:
      case nlopt::STOPVAL_REACHED:
      case nlopt::FTOL_REACHED:
      case nlopt::XTOL_REACHED:
        result.status = Status::converged;
        break;
      case nlopt::MAXEVAL_REACHED:
        result.status = Status::iteration_limit;
        break;
      case nlopt::MAXTIME_REACHED:
        result.status = Status::time_limit;
        break;
      case nlopt::ROUNDOFF_LIMITED:
        result.status = Status::numerical_error;
        break;
      case nlopt::FORCED_STOP:
        result.status = context.nan ? Status::numerical_error : Status::callback_error;
        result.message = context.nan ? "a callback returned a non-finite value" : context.error;
        break;
      default:
        result.status = Status::failure;
        break;
    }
  } catch (const std::invalid_argument& e) {
    result.status = Status::invalid_problem;
    result.message = e.what();
  } catch (const std::exception& e) {
    result.status = Status::failure;
    result.message = e.what();
  }
  detail::finish_result(problem, result, constraint_tolerance, t0);
  return result;
}

static_assert(Backend<NloptSolver>);

}  // namespace phipack::nlp
