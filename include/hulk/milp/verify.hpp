#pragma once
/// @file
/// Checks of a point against a model in the model's own units: what `optimal` means.
///
/// The simplex works on a scaled copy of the model (detail/scaling.hpp) with absolute
/// tolerances there. On a row whose coefficients span many orders of magnitude
/// (`1e16 x + y <= 4`) a tolerance of 1e-7 in scaled units can be several units in the
/// model's, so a scaled-feasible point can violate the row it came from. `solve_lp` and
/// `solve` therefore check every point they call optimal with `check_point`, re-solve without
/// scaling when the check fails (or when a badly scaled model came out infeasible), and
/// report `numerical_error` when no verified point results (see solve.hpp).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "hulk/core/status.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/result.hpp"

namespace hulk::milp {

/// Tolerances of `check_point`, relative to the size of what is compared.
struct point_tolerances {
  /// A row may be violated by this times 1 + the largest of its bound's magnitude and its
  /// terms' magnitudes |a_ij x_j| (the size of the floating-point sum), a column bound by
  /// this times 1 + |bound|.
  double feasibility = 1e-6;
  double integrality = 1e-6;  ///< |x_j - round(x_j)| allowed for integer columns.
};

/// Returns a sentence naming the worst violation of `x` in `mdl` (a bound, a row or the
/// integrality of a column, with its amount), or nothing when `x` satisfies every row, bound
/// and integrality constraint within `tol`. A vector of the wrong size or with a non-finite
/// entry is a violation too.
[[nodiscard]] inline std::optional<std::string> check_point(const model& mdl,
                                                           const Eigen::VectorXd& x,
                                                           const point_tolerances& tol = {}) {
  const Eigen::Index n = mdl.objective.size(), m = mdl.row_lower.size();
  if (x.size() != n)
    return std::string("the point has ") + std::to_string(x.size()) + " entries for " +
           std::to_string(n) + " columns";
  auto col_name = [&](Eigen::Index j) { return describe_column(mdl, j); };
  auto row_name = [&](Eigen::Index i) { return describe_row(mdl, i); };
  double worst = 0.0;  // violation divided by its allowance; > 1 fails
  std::string what;
  auto offer = [&](double amount, double allowance, std::string where) {
    if (!(amount <= allowance)) {  // NaN fails too
      const double ratio = std::isnan(amount) ? INFINITY : amount / allowance;
      if (what.empty() || ratio > worst) {
        worst = ratio;
        std::ostringstream os;
        os.precision(6);
        os << where << " is violated by " << amount;
        what = os.str();
      }
    }
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    const double v = x[j];
    if (!std::isfinite(v)) return col_name(j) + " has a non-finite value";
    const double lo = mdl.col_lower[j], up = mdl.col_upper[j];
    if (v < lo) offer(lo - v, tol.feasibility * (1.0 + std::abs(lo)), "the lower bound of " + col_name(j));
    if (v > up) offer(v - up, tol.feasibility * (1.0 + std::abs(up)), "the upper bound of " + col_name(j));
    if (mdl.is_integer(static_cast<std::size_t>(j)))
      offer(std::abs(v - std::round(v)), tol.integrality, "the integrality of " + col_name(j));
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    double activity = 0.0, size = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const double term = mdl.matrix(i, j) * x[j];
      activity += term;
      size = std::max(size, std::abs(term));
    }
    const double lo = mdl.row_lower[i], up = mdl.row_upper[i];
    if (activity < lo)
      offer(lo - activity, tol.feasibility * (1.0 + std::max(std::abs(lo), size)),
            "the lower bound of " + row_name(i));
    if (activity > up)
      offer(activity - up, tol.feasibility * (1.0 + std::max(std::abs(up), size)),
            "the upper bound of " + row_name(i));
  }
  if (what.empty()) return std::nullopt;
  return what;
}

/// The largest ratio max|a_ij| / min|a_ij| over the nonzeros of one row or one column of
/// `mdl` (1 for an empty matrix): how badly scaled the model is.
[[nodiscard]] inline double coefficient_spread(const model& mdl) {
  const Eigen::Index m = mdl.matrix.rows(), n = mdl.matrix.cols();
  Eigen::VectorXd row_lo = Eigen::VectorXd::Constant(m, INFINITY), row_hi = Eigen::VectorXd::Zero(m);
  double spread = 1.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    double lo = INFINITY, hi = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double v = std::abs(mdl.matrix(i, j));
      if (v == 0.0) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      row_lo[i] = std::min(row_lo[i], v);
      row_hi[i] = std::max(row_hi[i], v);
    }
    if (hi > 0.0) spread = std::max(spread, hi / lo);
  }
  for (Eigen::Index i = 0; i < m; ++i)
    if (row_hi[i] > 0.0) spread = std::max(spread, row_hi[i] / row_lo[i]);
  return spread;
}

/// For an LP result with duals (`solve_lp`): returns a sentence naming the worst violation of
/// optimality in the model's own units, or nothing. The reduced costs are recomputed as
/// d = c - A'y from `result.row_duals`. For a minimization (signs flip for a maximization) a
/// column at its lower bound needs d_j >= 0, at its upper bound d_j <= 0, strictly between
/// them d_j = 0, and a row's dual has the sign of the bound it sits at (conventions in
/// result.hpp). A wrong sign counts by what it could gain: |d_j| times the distance the
/// column can still move (for a row, |y_i| times the distance its activity can move within
/// the column bounds), which must stay within `tol` (1 + |objective|). A row with a huge
/// coefficient has a tiny dual that still hides a large gain, and this is what catches it.
/// Without a finite distance the allowance is `tol` times 1 + the largest term of d_j
/// (rows: of the costs).
[[nodiscard]] inline std::optional<std::string> check_duals(const model& mdl,
                                                           const solve_result& result,
                                                           double tol = 1e-6) {
  const Eigen::Index n = mdl.objective.size(), m = mdl.row_lower.size();
  if (result.x.size() != n || result.row_duals.size() != m || result.row_activity.size() != m)
    return std::string("the result has no duals to check");
  const double sign = mdl.sense == objective_sense::maximize ? -1.0 : 1.0;
  const double gain_allowance = tol * (1.0 + std::abs(mdl.objective.dot(result.x)));
  auto at = [&](double v, double bound) {
    return std::isfinite(bound) && std::abs(v - bound) <= 1e-6 * (1.0 + std::abs(bound));
  };
  double worst = 0.0;
  std::string what;
  // `wrong`: the size of the wrong-signed reduced cost; `room`: how far it could move.
  auto offer = [&](double wrong, double room, double allowance, const std::string& where) {
    if (!(wrong > 0.0)) return;
    const double ratio = std::isfinite(room) ? wrong * room / gain_allowance : wrong / allowance;
    if (ratio <= 1.0 || (!what.empty() && ratio <= worst)) return;
    worst = ratio;
    std::ostringstream os;
    os.precision(6);
    os << where << " has a reduced cost or dual of the wrong sign: " << wrong;
    if (std::isfinite(room)) os << " over a distance of " << room;
    what = os.str();
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = mdl.objective[j], size = std::abs(d);
    for (Eigen::Index i = 0; i < m; ++i) {
      const double term = mdl.matrix(i, j) * result.row_duals[i];
      d -= term;
      size = std::max(size, std::abs(term));
    }
    d *= sign;
    const double x = result.x[j], l = mdl.col_lower[j], u = mdl.col_upper[j];
    const bool lo = at(x, l), up = at(x, u);
    const double allowance = tol * (1.0 + size);
    const std::string where = describe_column(mdl, j);
    if (lo && up) continue;
    if (lo) offer(-d, u - x, allowance, where);
    else if (up) offer(d, x - l, allowance, where);
    else offer(std::abs(d), d < 0.0 ? u - x : x - l, allowance, where);
  }
  const double cost_size = n > 0 ? mdl.objective.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index i = 0; i < m; ++i) {
    double act_lo = 0.0, act_hi = 0.0;  // the row's activity range over the column bounds
    for (Eigen::Index j = 0; j < n; ++j) {
      const double a = mdl.matrix(i, j);
      if (a == 0.0) continue;
      act_lo += a > 0 ? a * mdl.col_lower[j] : a * mdl.col_upper[j];
      act_hi += a > 0 ? a * mdl.col_upper[j] : a * mdl.col_lower[j];
    }
    const double y = sign * result.row_duals[i];
    const double act = result.row_activity[i];
    const bool lo = at(act, mdl.row_lower[i]), up = at(act, mdl.row_upper[i]);
    const double allowance = tol * (1.0 + cost_size);
    const std::string where = describe_row(mdl, i);
    if (lo && up) continue;
    const double room_up = std::min(act_hi, mdl.row_upper[i]) - act;
    const double room_down = act - std::max(act_lo, mdl.row_lower[i]);
    if (lo) offer(-y, room_up, allowance, where);
    else if (up) offer(y, room_down, allowance, where);
    else offer(std::abs(y), y > 0.0 ? room_down : room_up, allowance, where);
  }
  if (what.empty()) return std::nullopt;
  return what;
}

namespace detail {

/// Solves `mdl` with `solve_with(lp_options)` and makes sure that what comes out as a point
/// is one: the verification step of `solve_lp` and `solve`.
///
/// - A model whose `coefficient_spread` reaches `options.badly_scaled_spread` is solved with
///   its columns scaled but not its rows (`scale_rows` false), so that the row tolerances stay
///   in the model's units (a row scaled by 1e-8 lets a 1e-7 tolerance grow to 10).
/// - Any incumbent is checked with `check_point`; with `with_duals` an optimal LP is also
///   checked with `check_duals` (a scaled cost below the dual tolerance can hide a better
///   vertex).
/// - A point that fails, or `infeasible` / `numerical_error` on a badly scaled model, is
///   followed by a solve without scaling. A verified point of that solve is returned, and so
///   is an infeasibility the two solves agree on; otherwise the result is `numerical_error`
///   with the reason in `message` (`x` then keeps the rejected point and `has_incumbent` is
///   false). So `optimal` always means a point checked in the model's own units.
template <class Solve>
[[nodiscard]] solve_result solve_verified(const model& mdl, const lp_options& options,
                                          bool with_duals, Solve&& solve_with) {
  const point_tolerances tol{options.verify_tolerance, options.verify_tolerance};
  const bool badly_scaled = coefficient_spread(mdl) >= options.badly_scaled_spread;
  lp_options first_options = options;
  if (badly_scaled) first_options.scale_rows = false;
  solve_result first = solve_with(first_options);
  if (first.status == hulk::status::invalid_input) return first;
  auto problem = [&](const solve_result& r) -> std::optional<std::string> {
    if (!r.has_incumbent) return std::nullopt;
    if (auto v = check_point(mdl, r.x, tol)) return "the point fails the check in the model's units: " + *v;
    if (with_duals && r.status == hulk::status::optimal)
      if (auto d = check_duals(mdl, r, options.verify_tolerance))
        return "the point is not optimal in the model's units: " + *d;
    return std::nullopt;
  };
  auto reject = [](solve_result r, std::string why) {
    r.status = hulk::status::numerical_error;
    r.has_incumbent = false;
    r.message = std::move(why);
    return r;
  };
  const auto first_problem = problem(first);
  const bool suspicious =
      options.scale && badly_scaled &&
      (first.status == hulk::status::infeasible || first.status == hulk::status::numerical_error);
  if (!first_problem && !suspicious) return first;
  const std::string first_why =
      first_problem ? *first_problem
                    : std::string("the scaled model came out ") + std::string(hulk::to_string(first.status));
  if (!options.scale) return reject(std::move(first), first_why);
  lp_options unscaled = options;
  unscaled.scale = false;
  solve_result second = solve_with(unscaled);
  second.iterations += first.iterations;
  second.nodes += first.nodes;
  if (second.status == hulk::status::invalid_input) return second;
  if (const auto second_problem = problem(second))
    return reject(std::move(second), first_why + "; without scaling: " + *second_problem);
  if (second.has_incumbent || is_limit(second.status) || second.status == hulk::status::unbounded)
    return second;
  if (second.status == hulk::status::infeasible && first.status == hulk::status::infeasible)
    return second;
  return reject(std::move(second),
                first_why + "; without scaling: " + std::string(hulk::to_string(second.status)));
}

}  // namespace detail

}  // namespace hulk::milp
