// A sparse linear program described once, for any LP backend (clp_backend.hpp is one):
//
//   minimise c·x  subject to  column_lower ≤ x ≤ column_upper,  row_lower ≤ A x ≤ row_upper
//
// A is given as (row, column, value) triplets; duplicates add up. The description knows nothing
// of the solver, and the solver is any callable LpSolution(const LinearProgram&) (the
// LinearProgramSolver concept), so the algorithms that build LPs (the collective compaction) never
// see a backend's types.
#pragma once

#include <concepts>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace phipack::lp {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

class LinearProgram {
 public:
  /// A new variable with objective coefficient `cost` and bounds lower..upper (±infinity allowed).
  int add_column(double cost, double lower, double upper) {
    if (!(lower <= upper)) throw std::invalid_argument("phipack::lp: a column's lower bound exceeds its upper bound");
    cost_.push_back(cost);
    column_lower_.push_back(lower);
    column_upper_.push_back(upper);
    integer_.push_back(false);
    return columns() - 1;
  }
  /// The column takes whole values only (a mixed-integer program; cbc_backend.hpp solves those,
  /// an LP backend solves the relaxation).
  void set_integer(int column) {
    if (column < 0 || column >= columns()) throw std::out_of_range("phipack::lp: no column " + std::to_string(column));
    integer_[std::size_t(column)] = true;
  }
  /// A new row lower ≤ (its entries)·x ≤ upper.
  int add_row(double lower, double upper) {
    if (!(lower <= upper)) throw std::invalid_argument("phipack::lp: a row's lower bound exceeds its upper bound");
    row_lower_.push_back(lower);
    row_upper_.push_back(upper);
    return rows() - 1;
  }
  /// A(row, column) += value.
  void add_entry(int row, int column, double value) {
    if (row < 0 || row >= rows() || column < 0 || column >= columns())
      throw std::out_of_range("phipack::lp: entry (" + std::to_string(row) + ", " + std::to_string(column) +
                              ") outside the program");
    entry_row_.push_back(row);
    entry_column_.push_back(column);
    entry_value_.push_back(value);
  }
  void clear() { *this = LinearProgram(); }

  [[nodiscard]] int columns() const { return int(cost_.size()); }
  [[nodiscard]] int rows() const { return int(row_lower_.size()); }
  [[nodiscard]] std::size_t entries() const { return entry_value_.size(); }
  [[nodiscard]] const std::vector<double>& cost() const { return cost_; }
  [[nodiscard]] const std::vector<double>& column_lower() const { return column_lower_; }
  [[nodiscard]] const std::vector<double>& column_upper() const { return column_upper_; }
  [[nodiscard]] const std::vector<double>& row_lower() const { return row_lower_; }
  [[nodiscard]] const std::vector<double>& row_upper() const { return row_upper_; }
  [[nodiscard]] const std::vector<int>& entry_row() const { return entry_row_; }
  [[nodiscard]] const std::vector<int>& entry_column() const { return entry_column_; }
  [[nodiscard]] const std::vector<double>& entry_value() const { return entry_value_; }
  [[nodiscard]] const std::vector<bool>& integer() const { return integer_; }

 private:
  std::vector<double> cost_, column_lower_, column_upper_, row_lower_, row_upper_;
  std::vector<int> entry_row_, entry_column_;
  std::vector<double> entry_value_;
  std::vector<bool> integer_;
};

/// `feasible`: a solution of a mixed-integer program whose optimality was not proven (a time or
/// node limit stopped the search; LpSolution::bound says how far it may be from optimal).
enum class LpStatus { optimal, feasible, infeasible, unbounded, failed };

inline const char* to_string(LpStatus s) {
  switch (s) {
    case LpStatus::optimal:
      return "optimal";
    case LpStatus::feasible:
      return "feasible (not proven optimal)";
    case LpStatus::infeasible:
      return "infeasible";
    case LpStatus::unbounded:
      return "unbounded";
    case LpStatus::failed:
      return "failed";
  }
  return "?";
}

struct LpSolution {
  LpStatus status = LpStatus::failed;
  std::vector<double> x;  ///< one value per column (empty unless optimal)
  /// One dual value per row (empty unless optimal): the objective's rate of change as the row's
  /// active bound moves up (≥ 0 on an active lower bound of a minimisation).
  std::vector<double> duals;
  double objective = 0;
  /// The best proven bound on the objective (a mixed-integer program's; an LP's is `objective`).
  double bound = 0;
  int iterations = 0;
};

template <class F>
concept LinearProgramSolver = requires(F& f, const LinearProgram& program) {
  { f(program) } -> std::convertible_to<LpSolution>;
};

}  // namespace phipack::lp
