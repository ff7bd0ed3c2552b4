// A nonlinear program described once, for any backend (Ceres-style: the problem knows nothing of
// the solver that reads it):
//
//   minimise f(x)  subject to  lower ≤ x ≤ upper,  g(x) ≥ 0 (inequalities),  h(x) = 0 (equalities)
//
// Constraints come in blocks, each with a fixed number of rows and a sparse Jacobian structure
// declared up front (the (row, column) pairs that may be non-zero); its callback fills the values
// and, when asked, the Jacobian entries in the declared order. Geometry stays out of this header:
// phi-function constraints are added by the packing builder on top of it.
//
// WARNING: callbacks must be safe to call from the thread that calls the backend's solve(); the
// problem holds no global state, so independent problems can be solved on different threads.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <concepts>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack::nlp {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// One possibly non-zero Jacobian entry: constraint row (within its block, or global) and variable.
struct JacobianEntry {
  int row;
  int column;
};

enum class ConstraintKind { inequality /* g(x) ≥ 0 */, equality /* h(x) = 0 */ };

struct ConstraintBlock {
  ConstraintKind kind = ConstraintKind::inequality;
  int rows = 0;
  std::vector<JacobianEntry> structure;  ///< rows local to the block, columns global
  /// Fills values[0..rows) and, if jacobian is not empty, jacobian[k] for structure[k].
  std::function<void(std::span<const double> x, std::span<double> values, std::span<double> jacobian)> evaluate;
};

/// Objective value; fills gradient (dense, one entry per variable) when it is not empty.
using Objective = std::function<double(std::span<const double> x, std::span<double> gradient)>;

class Problem {
 public:
  /// Adds a variable and returns its index.
  int add_variable(double start, double lower = -infinity, double upper = infinity) {
    if (!(lower <= upper))
      throw std::invalid_argument("phipack::nlp: a variable's lower bound exceeds its upper bound");
    if (!(start == start)) throw std::invalid_argument("phipack::nlp: a variable's start is not a number");
    start_.push_back(start);
    lower_.push_back(lower);
    upper_.push_back(upper);
    return static_cast<int>(start_.size()) - 1;
  }
  void set_start(int i, double x) { start_.at(static_cast<std::size_t>(i)) = x; }
  void set_bounds(int i, double lower, double upper) {
    lower_.at(static_cast<std::size_t>(i)) = lower;
    upper_.at(static_cast<std::size_t>(i)) = upper;
  }
  void set_objective(Objective f) { objective_ = std::move(f); }

  /// Adds a block of constraints and returns the global index of its first row.
  int add_constraints(ConstraintBlock block) {
    for (const auto& e : block.structure) {
      if (e.row < 0 || e.row >= block.rows || e.column < 0 || e.column >= variable_count()) {
        throw std::invalid_argument("phipack::nlp: a Jacobian entry lies outside its block or the variables");
      }
    }
    if (!block.evaluate) throw std::invalid_argument("phipack::nlp: a constraint block has no callback");
    const int first = constraint_count();
    first_row_.push_back(first);
    first_entry_.push_back(nonzero_count());
    rows_ += block.rows;
    nonzeros_ += static_cast<int>(block.structure.size());
    blocks_.push_back(std::move(block));
    return first;
  }

  [[nodiscard]] int variable_count() const { return static_cast<int>(start_.size()); }
  [[nodiscard]] int constraint_count() const { return rows_; }
  [[nodiscard]] int nonzero_count() const { return nonzeros_; }
  [[nodiscard]] const std::vector<double>& start() const { return start_; }
  [[nodiscard]] const std::vector<double>& lower() const { return lower_; }
  [[nodiscard]] const std::vector<double>& upper() const { return upper_; }
  [[nodiscard]] const std::vector<ConstraintBlock>& blocks() const { return blocks_; }
  [[nodiscard]] int first_row(std::size_t block) const { return first_row_[block]; }
  [[nodiscard]] int first_entry(std::size_t block) const { return first_entry_[block]; }
  [[nodiscard]] bool has_objective() const { return static_cast<bool>(objective_); }

  double objective(std::span<const double> x, std::span<double> gradient = {}) const { return objective_(x, gradient); }

  /// All constraint values (rows in block order) and, if jacobian is not empty, all Jacobian
  /// values in the order of jacobian_structure().
  void constraints(std::span<const double> x, std::span<double> values, std::span<double> jacobian = {}) const {
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const auto& block = blocks_[b];
      block.evaluate(x, values.subspan(static_cast<std::size_t>(first_row_[b]), static_cast<std::size_t>(block.rows)),
                     jacobian.empty()
                         ? std::span<double>{}
                         : jacobian.subspan(static_cast<std::size_t>(first_entry_[b]), block.structure.size()));
    }
  }

  /// The global (row, column) of every Jacobian value, in the order constraints() writes them.
  [[nodiscard]] std::vector<JacobianEntry> jacobian_structure() const {
    std::vector<JacobianEntry> out;
    out.reserve(static_cast<std::size_t>(nonzeros_));
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      for (const auto& e : blocks_[b].structure) out.push_back({e.row + first_row_[b], e.column});
    }
    return out;
  }

  /// Largest violation of bounds and constraints at x (0 when feasible).
  [[nodiscard]] double max_violation(std::span<const double> x) const {
    double worst = 0;
    for (std::size_t i = 0; i < start_.size(); ++i) {
      worst = std::max({worst, lower_[i] - x[i], x[i] - upper_[i]});
    }
    std::vector<double> g(static_cast<std::size_t>(rows_));
    constraints(x, g);
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      for (int r = 0; r < blocks_[b].rows; ++r) {
        const double v = g[static_cast<std::size_t>(first_row_[b] + r)];
        worst = std::max(worst, blocks_[b].kind == ConstraintKind::inequality ? -v : std::abs(v));
      }
    }
    return worst;
  }

 private:
  std::vector<double> start_, lower_, upper_;
  Objective objective_;
  std::vector<ConstraintBlock> blocks_;
  std::vector<int> first_row_, first_entry_;
  int rows_ = 0;
  int nonzeros_ = 0;
};

/// How a solve ended. Failures are statuses, never crashes.
enum class Status {
  converged,        ///< a tolerance was met
  iteration_limit,  ///< evaluation or iteration limit
  time_limit,
  infeasible,       ///< stopped without meeting the constraints
  numerical_error,  ///< NaN or round-off stopped the backend
  callback_error,   ///< a callback threw; the message says what
  invalid_problem,  ///< the backend refused the problem (e.g. an algorithm without equality support)
  failure,          ///< any other backend failure
};

/// The neutral result every backend returns.
struct Result {
  Status status = Status::failure;
  std::vector<double> x;
  double objective = std::numeric_limits<double>::quiet_NaN();
  double max_violation = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;   ///< backend iterations where it reports them, else evaluations
  int evaluations = 0;  ///< objective evaluations
  double seconds = 0;
  std::string message;

  [[nodiscard]] bool ok() const { return status == Status::converged; }
};

inline const char* to_string(Status s) {
  switch (s) {
    case Status::converged:
      return "converged";
    case Status::iteration_limit:
      return "iteration limit";
    case Status::time_limit:
      return "time limit";
    case Status::infeasible:
      return "infeasible";
    case Status::numerical_error:
      return "numerical error";
    case Status::callback_error:
      return "callback error";
    case Status::invalid_problem:
      return "invalid problem";
    case Status::failure:
      return "failure";
  }
  return "?";
}

namespace detail {
inline bool finite_all(std::span<const double> v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

/// The result every backend starts from; false (and status invalid_problem) when there is
/// nothing to solve.
inline bool start_result(const Problem& problem, Result& result) {
  result.x = problem.start();
  if (problem.variable_count() > 0 && problem.has_objective()) return true;
  result.status = Status::invalid_problem;
  result.message = "phipack::nlp: a problem needs variables and an objective";
  return false;
}

/// Fills the neutral figures afresh at result.x, not from the backend's own report. Backends may
/// stop a little outside the constraint tolerance they were given (NLopt's MMA: 2e-7 on HS76 for
/// 1e-9 asked), so only a violation beyond a thousand times it turns `converged` into `infeasible`.
inline void finish_result(const Problem& problem, Result& result, double constraint_tolerance,
                          std::chrono::steady_clock::time_point started) {
  try {
    if (!finite_all(result.x)) {  // the iterates ran away: an unbounded problem, or worse
      result.status = Status::numerical_error;
      result.message = "phipack::nlp: the iterates diverged (is the problem unbounded?)";
    }
    result.objective = problem.objective(result.x);
    result.max_violation = problem.max_violation(result.x);
    if (result.status == Status::converged && !(result.max_violation <= 1e3 * constraint_tolerance)) {
      result.status = Status::infeasible;
    }
  } catch (const std::exception& e) {
    if (result.message.empty()) result.message = e.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}
}  // namespace detail

/// A backend is anything with solve(problem) → Result.
template <class B>
concept Backend = requires(const B& backend, const Problem& problem) {
  { backend.solve(problem) } -> std::same_as<Result>;
};

}  // namespace phipack::nlp
