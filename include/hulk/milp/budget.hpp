#pragma once
/// @file
/// Memory budgets of hulk's dense model and solver: how many bytes a model of a given size
/// needs, and the sentence that refuses one over its budget. Everything here is computed from
/// the sizes before anything is allocated, so that a well-formed but huge input stops with a
/// clear message instead of exhausting memory (issue 11).
///
/// The estimates count doubles (8 bytes) and, for the engine's compressed copies of A, one
/// int and one double per nonzero, column-wise and row-wise. They are upper bounds of the
/// peak, not exact figures: small vectors are counted generously.

#include <cstddef>
#include <limits>
#include <string>

namespace hulk::milp {

/// The default memory budget of one solve (`lp_options::memory_budget`) and the size limit of
/// a model read from MPS: 1 GiB.
inline constexpr std::size_t default_memory_budget = std::size_t{1} << 30;

namespace detail {

/// Bytes of `count` doubles as a double, so that no size product can overflow.
[[nodiscard]] constexpr double doubles_bytes(double count) noexcept { return 8.0 * count; }

[[nodiscard]] inline std::size_t saturate_bytes(double bytes) noexcept {
  constexpr auto most = std::numeric_limits<std::size_t>::max();
  return bytes >= static_cast<double>(most) ? most : static_cast<std::size_t>(bytes);
}

}  // namespace detail

/// Bytes of a `milp::model`'s dense arrays: the rows x cols matrix and the cost, bound and
/// row-bound vectors.
[[nodiscard]] inline std::size_t dense_model_bytes(std::size_t rows, std::size_t cols) noexcept {
  const double m = static_cast<double>(rows), n = static_cast<double>(cols);
  return detail::saturate_bytes(detail::doubles_bytes(m * n + 3.0 * n + 2.0 * m));
}

/// Peak bytes that one solve by hulk's dense solver allocates beyond the caller's model, for
/// m = `rows`, n = `cols` and `nonzeros` nonzero entries of A:
///
/// - the scaled copy of A and the simplex engine's own copy: 2 m n doubles;
/// - the engine's compressed columns and rows of A: 2 x (int + double) per nonzero;
/// - the explicit basis inverse (m x m) and a refactorization's workspace (the basis kernel,
///   its LU factors and its inverse, each at most m x m): 4 m^2 doubles;
/// - vectors over the m + n variables: 32 (m + n) doubles.
///
/// Branch and bound (`milp`) appends up to `cut_rows` Gomory cuts to the rows (m' = m +
/// cut_rows, each cut dense over the n columns), copies A once more while it appends them
/// (m' n) and keeps one saved engine state for strong branching (m'^2 more).
[[nodiscard]] inline std::size_t dense_solve_bytes(std::size_t rows, std::size_t cols,
                                                   std::size_t nonzeros, bool milp = false,
                                                   std::size_t cut_rows = 0) noexcept {
  const double rows_used = static_cast<double>(rows) + (milp ? static_cast<double>(cut_rows) : 0.0);
  const double m = rows_used, n = static_cast<double>(cols);
  const double nnz =
      static_cast<double>(nonzeros) + (milp ? static_cast<double>(cut_rows) * n : 0.0);
  double doubles = 2.0 * m * n + 4.0 * m * m + 32.0 * (m + n);
  if (milp) doubles += m * n + m * m;
  return detail::saturate_bytes(detail::doubles_bytes(doubles) + 2.0 * (4.0 + 8.0) * nnz);
}

/// "too large for the dense model: 12000 x 12000 needs 1100 MiB, budget 1024 MiB" (sizes
/// in MiB, rounded up).
[[nodiscard]] inline std::string too_large_message(std::size_t rows, std::size_t cols,
                                                   std::size_t needed_bytes,
                                                   std::size_t budget_bytes) {
  constexpr std::size_t mib = std::size_t{1} << 20;
  auto in_mib = [](std::size_t bytes) { return bytes / mib + (bytes % mib != 0 ? 1 : 0); };
  return "too large for the dense model: " + std::to_string(rows) + " x " +
         std::to_string(cols) + " needs " + std::to_string(in_mib(needed_bytes)) +
         " MiB, budget " + std::to_string(in_mib(budget_bytes)) + " MiB";
}

}  // namespace hulk::milp
