// IPOPT backend for phipack::nlp::Problem (Debian: coinor-libipopt-dev): link the component
// phipack::ipopt (built when CMake finds IPOPT; PHIPACK_WITH_IPOPT is then 1 for the tests).
//
// IPOPT reads the sparse Jacobian structure as declared; the Hessian is approximated by
// limited-memory BFGS (the problem supplies none). Bounds of ±∞ become IPOPT's ±1e20.
//
// WARNING: Debian's IPOPT uses the sequential MUMPS, which is not thread-safe; solves through this
// backend are therefore serialised by a process-wide mutex (NLopt solves run in parallel freely).
#pragma once

#include "phipack/nlp/problem.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cmath>
#include <mutex>

namespace phipack::nlp {

struct IpoptSolver {
  double tolerance = 1e-9;             ///< IPOPT's `tol`
  double constraint_tolerance = 1e-9;  ///< `constr_viol_tol`
  int max_iterations = 3000;
  double max_seconds = 0;  ///< 0: no limit (`max_cpu_time`)
  int print_level = 0;

  [[nodiscard]] Result solve(const Problem& problem) const;
};

namespace detail {

class IpoptProblem : public Ipopt::TNLP {
 public:
  IpoptProblem(const Problem& p, Result& r) : problem_(p), result_(r), structure_(p.jacobian_structure()) {
    values_.resize(static_cast<std::size_t>(p.constraint_count()));
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = problem_.variable_count();
    m = problem_.constraint_count();
    nnz_jac = static_cast<Ipopt::Index>(structure_.size());
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    const auto clip = [](double v) { return std::isinf(v) ? (v > 0 ? 1e20 : -1e20) : v; };
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = clip(problem_.lower()[static_cast<std::size_t>(i)]);
      xu[i] = clip(problem_.upper()[static_cast<std::size_t>(i)]);
    }
    for (std::size_t b = 0; b < problem_.blocks().size(); ++b) {
      const auto& block = problem_.blocks()[b];
      for (int r = 0; r < block.rows; ++r) {
        const auto row = static_cast<std::size_t>(problem_.first_row(b) + r);
        gl[row] = 0;
        gu[row] = block.kind == ConstraintKind::inequality ? 1e20 : 0;
      }
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = problem_.start()[static_cast<std::size_t>(i)];
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    return guarded([&] {
      f = problem_.objective(std::span<const double>(x, static_cast<std::size_t>(n)));
      return std::isfinite(f);
    });
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    return guarded([&] {
      problem_.objective(std::span<const double>(x, static_cast<std::size_t>(n)),
                         std::span<double>(g, static_cast<std::size_t>(n)));
      return finite(std::span<const double>(g, static_cast<std::size_t>(n)));
    });
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    return guarded([&] {
      problem_.constraints(std::span<const double>(x, static_cast<std::size_t>(n)),
                           std::span<double>(g, static_cast<std::size_t>(m)));
      return finite(std::span<const double>(g, static_cast<std::size_t>(m)));
    });
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele; ++k) {
        rows[k] = structure_[static_cast<std::size_t>(k)].row;
        cols[k] = structure_[static_cast<std::size_t>(k)].column;
      }
      return true;
    }
    return guarded([&] {
      problem_.constraints(std::span<const double>(x, static_cast<std::size_t>(n)), values_,
                           std::span<double>(values, static_cast<std::size_t>(nele)));
      return finite(std::span<const double>(values, static_cast<std::size_t>(nele)));
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.iterations = iter;
    return result_.message.empty();  // a callback error stops the solve
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x.assign(x, x + n);
  }

  int evaluations = 0;
  bool nan = false;

 private:
  template <class F>
  bool guarded(F&& f) {
    ++evaluations;
    try {
      const bool ok = f();
      nan = nan || !ok;
      return ok;
    } catch (const std::exception& e) {
      if (result_.message.empty()) result_.message = e.what();
      return false;
    }
  }
  static bool finite(std::span<const double> v) { return finite_all(v); }

  const Problem& problem_;
  Result& result_;
  std::vector<JacobianEntry> structure_;
  std::vector<double> values_;
};

inline std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace detail

inline Result IpoptSolver::solve(const Problem& problem) const {
  const auto t0 = std::chrono::steady_clock::now();
  Result result;
  if (!detail::start_result(problem, result)) return result;
  std::lock_guard lock(detail::ipopt_mutex());
  Ipopt::SmartPtr<detail::IpoptProblem> tnlp = new detail::IpoptProblem(problem, result);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", constraint_tolerance);
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  if (max_seconds > 0) app->Options()->SetNumericValue("max_cpu_time", max_seconds);
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  result.evaluations = tnlp->evaluations;
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      result.status = Status::converged;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
      result.status = Status::iteration_limit;
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      result.status = Status::time_limit;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      result.status = Status::infeasible;
      break;
    case Ipopt::Invalid_Number_Detected:
      result.status = Status::numerical_error;
      break;
    case Ipopt::User_Requested_Stop:
      result.status = result.message.empty() ? Status::failure : Status::callback_error;
      break;
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      result.status = Status::invalid_problem;
      break;
    default:
      result.status = Status::failure;
      break;
  }
  if (!result.message.empty() && result.status != Status::converged) result.status = Status::callback_error;
  if (tnlp->nan && result.status != Status::converged && result.message.empty())
    result.status = Status::numerical_error;
  detail::finish_result(problem, result, constraint_tolerance, t0);
  return result;
}

static_assert(Backend<IpoptSolver>);

}  // namespace phipack::nlp
