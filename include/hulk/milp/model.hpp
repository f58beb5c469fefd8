#pragma once
/// @file
/// A linear or mixed-integer program as plain data in boxed form (after HiGHS's `HighsLp`):
///
///     minimize or maximize   c'x + offset
///     subject to             row_lower <= A x <= row_upper
///                            col_lower <=   x <= col_upper
///                            x_j integer for every j with integer[j]
///
/// Infinite bounds are `±hulk::infinity`. `A` is dense (Eigen): hulk's models are small
/// (subteam formation, routing inside a subteam) and dense kernels are fast at that size.

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hulk/core/units.hpp"

namespace hulk::milp {

enum class objective_sense { minimize, maximize };

struct model {
  std::string name;
  objective_sense sense = objective_sense::minimize;
  Eigen::VectorXd objective;      ///< c, one entry per column.
  double objective_offset = 0.0;  ///< Constant added to c'x.
  Eigen::MatrixXd matrix;         ///< A, rows x columns.
  Eigen::VectorXd row_lower;
  Eigen::VectorXd row_upper;
  Eigen::VectorXd col_lower;
  Eigen::VectorXd col_upper;
  std::vector<bool> integer;          ///< Integrality flag per column (empty = none integer).
  std::vector<std::string> col_names;  ///< Optional: empty or one per column.
  std::vector<std::string> row_names;  ///< Optional: empty or one per row.
  std::string objective_name;          ///< Optional: the objective row's name (MPS).

  [[nodiscard]] std::size_t num_cols() const noexcept {
    return static_cast<std::size_t>(objective.size());
  }
  [[nodiscard]] std::size_t num_rows() const noexcept {
    return static_cast<std::size_t>(row_lower.size());
  }
  [[nodiscard]] bool is_integer(std::size_t j) const noexcept {
    return j < integer.size() && integer[j];
  }
  [[nodiscard]] bool has_integers() const noexcept {
    for (bool b : integer)
      if (b) return true;
    return false;
  }
  /// c'x + offset in the model's own sense.
  [[nodiscard]] double evaluate(const Eigen::VectorXd& x) const {
    return objective.dot(x) + objective_offset;
  }
};

/// "column 'name'", or "column j" when column j has no name: how messages name a column.
[[nodiscard]] inline std::string describe_column(const model& m, Eigen::Index j) {
  std::string s = "column ";
  if (static_cast<std::size_t>(j) < m.col_names.size() && !m.col_names[j].empty())
    s.append("'").append(m.col_names[j]).append("'");
  else
    s.append(std::to_string(j));
  return s;
}

/// "row 'name'", or "row i" when row i has no name: how messages name a row.
[[nodiscard]] inline std::string describe_row(const model& m, Eigen::Index i) {
  std::string s = "row ";
  if (static_cast<std::size_t>(i) < m.row_names.size() && !m.row_names[i].empty())
    s.append("'").append(m.row_names[i]).append("'");
  else
    s.append(std::to_string(i));
  return s;
}

/// Checks the model's shape and numbers. Returns a sentence naming the first problem found
/// (sizes that do not match, NaN entries, a lower bound above its upper bound, a lower bound
/// of +inf), or nothing when the model is well formed. Solvers return `invalid_input` with
/// this sentence instead of solving.
[[nodiscard]] inline std::optional<std::string> check_model(const model& m) {
  const auto n = m.objective.size();
  const auto rows = m.row_lower.size();
  auto name_col = [&](Eigen::Index j) { return describe_column(m, j); };
  auto name_row = [&](Eigen::Index i) { return describe_row(m, i); };
  if (m.col_lower.size() != n || m.col_upper.size() != n)
    return "column bounds have " + std::to_string(m.col_lower.size()) + " and " +
           std::to_string(m.col_upper.size()) + " entries for " + std::to_string(n) + " columns";
  if (m.row_upper.size() != rows)
    return "row bounds have " + std::to_string(rows) + " lower and " +
           std::to_string(m.row_upper.size()) + " upper entries";
  if (m.matrix.rows() != rows || m.matrix.cols() != n)
    return "matrix is " + std::to_string(m.matrix.rows()) + "x" + std::to_string(m.matrix.cols()) +
           " for " + std::to_string(rows) + " rows and " + std::to_string(n) + " columns";
  if (!m.integer.empty() && m.integer.size() != static_cast<std::size_t>(n))
    return "integrality has " + std::to_string(m.integer.size()) + " flags for " +
           std::to_string(n) + " columns";
  if (!m.col_names.empty() && m.col_names.size() != static_cast<std::size_t>(n))
    return "there are " + std::to_string(m.col_names.size()) + " column names for " +
           std::to_string(n) + " columns";
  if (!m.row_names.empty() && m.row_names.size() != static_cast<std::size_t>(rows))
    return "there are " + std::to_string(m.row_names.size()) + " row names for " +
           std::to_string(rows) + " rows";
  if (!std::isfinite(m.objective_offset)) return "the objective offset is not finite";
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!std::isfinite(m.objective[j])) return name_col(j) + " has a non-finite cost";
    if (std::isnan(m.col_lower[j]) || std::isnan(m.col_upper[j]))
      return name_col(j) + " has a NaN bound";
    if (m.col_lower[j] > m.col_upper[j])
      return name_col(j) + " has lower bound " + std::to_string(m.col_lower[j]) +
             " above its upper bound " + std::to_string(m.col_upper[j]);
    if (m.col_lower[j] == infinity || m.col_upper[j] == -infinity)
      return name_col(j) + " has an infinite bound on the wrong side";
  }
  for (Eigen::Index i = 0; i < rows; ++i) {
    if (std::isnan(m.row_lower[i]) || std::isnan(m.row_upper[i]))
      return name_row(i) + " has a NaN bound";
    if (m.row_lower[i] > m.row_upper[i])
      return name_row(i) + " has lower bound " + std::to_string(m.row_lower[i]) +
             " above its upper bound " + std::to_string(m.row_upper[i]);
    if (m.row_lower[i] == infinity || m.row_upper[i] == -infinity)
      return name_row(i) + " has an infinite bound on the wrong side";
  }
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < rows; ++i)
      if (!std::isfinite(m.matrix(i, j)))
        return "the coefficient of " + name_col(j) + " in " + name_row(i) + " is not finite";
  return std::nullopt;
}

}  // namespace hulk::milp
