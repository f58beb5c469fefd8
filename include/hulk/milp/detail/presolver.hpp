#pragma once
/// @file
/// The reductions of `presolve` and their `postsolve` (the documented entry point is
/// hulk/milp/presolve.hpp, which includes this file and adds `solve_presolved`). Kept apart
/// from the solver so that branch and bound can presolve its own sub-models (RINS) without
/// an include cycle: this file needs the model, never the search.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/milp/model.hpp"

namespace hulk::milp {

/// Which reductions `presolve` applies, how often, and how exactly. Defaults: all on.
struct presolve_options {
  bool empty_rows = true;      ///< Remove rows without active columns (or infeasible).
  bool singleton_rows = true;  ///< A row with one column becomes that column's bounds.
  bool fixed_columns = true;   ///< Substitute out columns with equal bounds.
  bool activity_rows = true;   ///< Infeasible, redundant and forcing rows (activity bounds).
  bool integer_bound_tightening = true;  ///< Integer column bounds implied by rows, rounded.
  bool coefficient_tightening = true;    ///< Integer coefficients in one-sided rows.
  bool duplicate_rows = true;            ///< Merge parallel rows.
  bool dual_fixing = true;               ///< Empty and dominated columns at a bound.
  bool column_singletons = true;         ///< Zero-cost slack and implied free column singletons.
  std::size_t max_passes = 20;           ///< Upper limit on the number of passes.
  /// A row side is dropped, a row declared forcing, or a column bound snapped only when the
  /// change is at most this, relative to max(1, |bound|).
  double feasibility_tolerance = 1e-9;
  /// Infeasibility is claimed only when a row or column misses by more than this, relative.
  double infeasibility_tolerance = 1e-6;
  /// Integer bounds are rounded inwards after allowing this much (relative) for round-off.
  double integrality_tolerance = 1e-9;
  /// Rows are parallel when every coefficient agrees to this relative tolerance.
  double parallel_tolerance = 1e-12;
  /// Integer bounds implied by rows are written back only up to this magnitude.
  double max_bound_magnitude = 1e9;
};

enum class presolve_status {
  unchanged,                ///< No reduction applied; `reduced` is a copy of the model.
  reduced,                  ///< `reduced` is smaller or tighter; postsolve its solutions.
  infeasible,               ///< Proven infeasible (see `message`).
  unbounded_or_infeasible,  ///< A column improves without limit if the model is feasible.
};

[[nodiscard]] constexpr const char* to_string(presolve_status s) noexcept {
  switch (s) {
    case presolve_status::unchanged:
      return "unchanged";
    case presolve_status::reduced:
      return "reduced";
    case presolve_status::infeasible:
      return "infeasible";
    case presolve_status::unbounded_or_infeasible:
      return "unbounded_or_infeasible";
  }
  return "unknown";
}

/// Counts for reporting.
struct presolve_stats {
  std::size_t removed_rows = 0;
  std::size_t removed_cols = 0;
  std::size_t tightened_bounds = 0;        ///< Integer bounds rounded or tightened.
  std::size_t tightened_coefficients = 0;  ///< Coefficient tightening steps.
  std::size_t passes = 0;
};

/// One reversible step. `fix`: column `col` takes `value`. `slack_singleton` and
/// `free_singleton`: column `col` with coefficient `coef` was the only column outside the
/// rest of its row (`row_cols`, `row_coefs`, the row's other active columns then) in
/// `row_lower <= coef x + rest <= row_upper`; a slack takes a value in its bounds
/// [`col_lower`, `col_upper`] that satisfies the row, a free singleton solves the equality.
struct postsolve_step {
  enum class kind { fix, slack_singleton, free_singleton };
  kind what = kind::fix;
  Eigen::Index col = 0;
  double value = 0.0;
  double coef = 0.0;
  double row_lower = 0.0, row_upper = 0.0;
  double col_lower = 0.0, col_upper = 0.0;
  std::vector<Eigen::Index> row_cols;
  std::vector<double> row_coefs;
};

/// What `postsolve` needs: reduced column k is original column `kept_cols[k]`; the steps
/// are undone last to first.
struct postsolve_record {
  Eigen::Index original_cols = 0;
  std::vector<Eigen::Index> kept_cols;
  std::vector<Eigen::Index> kept_rows;
  std::vector<postsolve_step> steps;
};

struct [[nodiscard]] presolve_result {
  presolve_status status = presolve_status::unchanged;
  std::string message;  ///< For infeasible / unbounded_or_infeasible: the row or column.
  model reduced;        ///< Same sense; its offset carries the substituted columns.
  postsolve_record record;
  presolve_stats stats;
};

namespace detail {

/// Activity bounds of one row over its active columns: the finite part of the smallest and
/// largest value of a'x on the column bounds and how many infinite contributions each has
/// (Andersen & Andersen 1995, "Presolving in linear programming", Math. Programming 71,
/// section on forcing and redundant constraints).
struct row_activity_bounds {
  double min = 0.0, max = 0.0;
  int min_inf = 0, max_inf = 0;
  double magnitude = 0.0;  ///< Sum of |finite contributions|, to size round-off.
  int count = 0;           ///< Active nonzeros.
  Eigen::Index last = -1;  ///< An active column (the only one when count == 1).
};

class presolver {
 public:
  presolver(const model& m, const presolve_options& o)
      : m_(m),
        o_(o),
        a_(m.matrix),
        rl_(m.row_lower),
        ru_(m.row_upper),
        cl_(m.col_lower),
        cu_(m.col_upper),
        c_(m.objective),
        offset_(m.objective_offset),
        row_on_(m.num_rows(), 1),
        col_on_(m.num_cols(), 1) {
    integer_.resize(m.num_cols());
    for (std::size_t j = 0; j < m.num_cols(); ++j) integer_[j] = m.is_integer(j) ? 1 : 0;
    sign_ = m.sense == objective_sense::minimize ? 1.0 : -1.0;
  }

  presolve_result run() {
    presolve_result out;
    out.record.original_cols = a_.cols();
    for (std::size_t pass = 0; pass < o_.max_passes && !verdict_; ++pass) {
      changed_ = false;
      ++stats_.passes;
      column_bounds_pass();
      if (!verdict_) rows_pass();
      if (!verdict_ && o_.duplicate_rows) duplicate_rows_pass();
      if (!verdict_) columns_pass();
      if (!changed_) break;
    }
    out.stats = stats_;
    if (verdict_) {
      out.status = *verdict_;
      out.message = message_;
      return out;
    }
    out.status = modified_ ? presolve_status::reduced : presolve_status::unchanged;
    build_reduced(out);
    return out;
  }

 private:
  [[nodiscard]] static double scale(double v) { return std::max(1.0, std::abs(v)); }
  [[nodiscard]] bool is_int(Eigen::Index j) const { return integer_[j] != 0; }

  [[nodiscard]] std::string col_name(Eigen::Index j) const { return describe_column(m_, j); }
  [[nodiscard]] std::string row_name(Eigen::Index i) const { return describe_row(m_, i); }

  void declare(presolve_status s, std::string why) {
    if (verdict_) return;
    verdict_ = s;
    message_ = std::move(why);
  }
  void mark_changed() { changed_ = modified_ = true; }

  [[nodiscard]] row_activity_bounds activity(Eigen::Index i) const {
    row_activity_bounds r;
    for (Eigen::Index j = 0; j < a_.cols(); ++j) {
      if (!col_on_[j]) continue;
      const double a = a_(i, j);
      if (a == 0.0) continue;
      ++r.count;
      r.last = j;
      const double lo = a > 0 ? cl_[j] : cu_[j];  // bound attaining the minimum
      const double hi = a > 0 ? cu_[j] : cl_[j];
      if (std::isinf(lo)) {
        ++r.min_inf;
      } else {
        r.min += a * lo;
        r.magnitude += std::abs(a * lo);
      }
      if (std::isinf(hi)) {
        ++r.max_inf;
      } else {
        r.max += a * hi;
        r.magnitude += std::abs(a * hi);
      }
    }
    return r;
  }

  void remove_row(Eigen::Index i) {
    row_on_[i] = 0;
    ++stats_.removed_rows;
    mark_changed();
  }

  /// Substitutes x_j = v out of the model (Andersen & Andersen 1995, fixed variables).
  void fix_column(Eigen::Index j, double v) {
    postsolve_step s;
    s.what = postsolve_step::kind::fix;
    s.col = j;
    s.value = v;
    steps_.push_back(std::move(s));
    offset_ += c_[j] * v;
    for (Eigen::Index i = 0; i < a_.rows(); ++i) {
      if (!row_on_[i] || a_(i, j) == 0.0) continue;
      const double shift = a_(i, j) * v;
      if (std::isfinite(rl_[i])) rl_[i] -= shift;
      if (std::isfinite(ru_[i])) ru_[i] -= shift;
    }
    cl_[j] = cu_[j] = v;
    col_on_[j] = 0;
    ++stats_.removed_cols;
    mark_changed();
  }

  /// Rounds an implied bound of an integer column inwards (Savelsbergh 1994, "Preprocessing
  /// and probing techniques for mixed integer programming problems", ORSA J. Computing 6,
  /// bound improvement), allowing `slack` for round-off.
  [[nodiscard]] double round_up(double v, double slack) const {
    return std::ceil(v - o_.integrality_tolerance * scale(v) - slack);
  }
  [[nodiscard]] double round_down(double v, double slack) const {
    return std::floor(v + o_.integrality_tolerance * scale(v) + slack);
  }

  /// Applies new bounds [lo, hi] to column j (already rounded for integers). Crossing bounds
  /// within the feasibility tolerance snap to one value; beyond the infeasibility tolerance
  /// the model is infeasible; in between nothing is written.
  /// Returns false when nothing was written because of the tolerances or infeasibility.
  bool tighten(Eigen::Index j, double lo, double hi, const std::string& source) {
    lo = std::max(lo, cl_[j]);
    hi = std::min(hi, cu_[j]);
    if (lo > hi) {
      const double gap = lo - hi;
      if (gap > o_.infeasibility_tolerance * scale(lo)) {
        std::string why = col_name(j);
        why += " has no feasible value (";
        why += source;
        why += ")";
        declare(presolve_status::infeasible, std::move(why));
        return false;
      }
      if (gap > o_.feasibility_tolerance * scale(lo) || is_int(j)) return false;
      // Snap to the original bound that is crossed, so the column stays inside its bounds.
      if (lo > cl_[j])
        lo = hi;
      else
        hi = lo;
    }
    if (lo > cl_[j] || hi < cu_[j]) {
      if (is_int(j)) ++stats_.tightened_bounds;
      cl_[j] = lo;
      cu_[j] = hi;
      mark_changed();
    }
    return true;
  }

  // Step 1 of a pass.
  void column_bounds_pass() {
    for (Eigen::Index j = 0; j < a_.cols() && !verdict_; ++j) {
      if (!col_on_[j]) continue;
      if (is_int(j)) {
        const double lo = std::isfinite(cl_[j]) ? round_up(cl_[j], 0.0) : cl_[j];
        const double hi = std::isfinite(cu_[j]) ? round_down(cu_[j], 0.0) : cu_[j];
        if (lo > hi) {
          declare(presolve_status::infeasible, col_name(j) + " has no integer value in its bounds");
          return;
        }
        if (lo != cl_[j] || hi != cu_[j]) {
          ++stats_.tightened_bounds;
          cl_[j] = lo;
          cu_[j] = hi;
          mark_changed();
        }
      }
      if (o_.fixed_columns && cl_[j] == cu_[j]) fix_column(j, cl_[j]);
    }
  }

  // Step 2 of a pass.
  void rows_pass() {
    for (Eigen::Index i = 0; i < a_.rows() && !verdict_; ++i) {
      if (!row_on_[i]) continue;
      row_activity_bounds act = activity(i);
      if (act.count == 0) {
        if (o_.empty_rows) empty_row(i);
        continue;
      }
      if (std::isinf(rl_[i]) && std::isinf(ru_[i])) {
        if (o_.activity_rows) remove_row(i);  // a free row constrains nothing
        continue;
      }
      if (act.count == 1 && o_.singleton_rows) {
        singleton_row(i, act.last);
        continue;
      }
      if (o_.activity_rows && activity_row(i, act)) continue;
      if (o_.integer_bound_tightening) tighten_integer_bounds(i, act);
      if (o_.coefficient_tightening && !verdict_) tighten_coefficients(i, act);
    }
  }

  /// Andersen & Andersen 1995, empty rows: 0 must lie in [row_lower, row_upper].
  void empty_row(Eigen::Index i) {
    if (rl_[i] > o_.infeasibility_tolerance * scale(rl_[i]) ||
        ru_[i] < -o_.infeasibility_tolerance * scale(ru_[i])) {
      declare(presolve_status::infeasible, row_name(i) + " has no columns left and excludes 0");
      return;
    }
    if (rl_[i] > o_.feasibility_tolerance * scale(rl_[i]) ||
        ru_[i] < -o_.feasibility_tolerance * scale(ru_[i]))
      return;  // between the tolerances: leave it to the solver
    remove_row(i);
  }

  /// Andersen & Andersen 1995, singleton rows: lo <= a x_j <= hi is a bound on x_j.
  void singleton_row(Eigen::Index i, Eigen::Index j) {
    const double a = a_(i, j);
    double lo = a > 0 ? rl_[i] / a : ru_[i] / a;
    double hi = a > 0 ? ru_[i] / a : rl_[i] / a;
    if (is_int(j)) {
      if (std::isfinite(lo)) lo = round_up(lo, 0.0);
      if (std::isfinite(hi)) hi = round_down(hi, 0.0);
      if (lo > hi) {
        declare(presolve_status::infeasible,
                row_name(i) + " leaves " + col_name(j) + " no integer value");
        return;
      }
    }
    // Not written (a crossing between the tolerances): the row stays for the solver.
    if (tighten(j, lo, hi, row_name(i))) remove_row(i);
  }

  /// Infeasible, redundant and forcing rows from activity bounds (Andersen & Andersen 1995;
  /// Achterberg, Bixby, Gu, Rothberg, Weninger 2020, "Presolve reductions in mixed integer
  /// programming", INFORMS J. Computing 32, redundant and forcing constraints). Returns true
  /// when the row is gone.
  bool activity_row(Eigen::Index i, const row_activity_bounds& act) {
    const bool min_finite = act.min_inf == 0, max_finite = act.max_inf == 0;
    const double roundoff = 1e-14 * act.magnitude;
    if (min_finite && std::isfinite(ru_[i]) &&
        act.min > ru_[i] + o_.infeasibility_tolerance * scale(ru_[i]) + roundoff) {
      declare(presolve_status::infeasible, row_name(i) + " cannot reach its upper bound");
      return true;
    }
    if (max_finite && std::isfinite(rl_[i]) &&
        act.max < rl_[i] - o_.infeasibility_tolerance * scale(rl_[i]) - roundoff) {
      declare(presolve_status::infeasible, row_name(i) + " cannot reach its lower bound");
      return true;
    }
    // Forcing: the row's bound can only be met with every column at one of its bounds.
    const auto forcing = [&](bool at_min) {
      for (Eigen::Index j = 0; j < a_.cols(); ++j) {
        if (!col_on_[j] || a_(i, j) == 0.0) continue;
        const bool lower = (a_(i, j) > 0) == at_min;
        fix_column(j, lower ? cl_[j] : cu_[j]);
      }
      remove_row(i);
    };
    if (min_finite && std::isfinite(ru_[i]) &&
        std::abs(act.min - ru_[i]) <= o_.feasibility_tolerance * scale(ru_[i]) - roundoff) {
      forcing(true);
      return true;
    }
    if (max_finite && std::isfinite(rl_[i]) &&
        std::abs(act.max - rl_[i]) <= o_.feasibility_tolerance * scale(rl_[i]) - roundoff) {
      forcing(false);
      return true;
    }
    // Redundant sides.
    if (min_finite && std::isfinite(rl_[i]) &&
        act.min >= rl_[i] - o_.feasibility_tolerance * scale(rl_[i]) + roundoff) {
      rl_[i] = -infinity;
      mark_changed();
    }
    if (max_finite && std::isfinite(ru_[i]) &&
        act.max <= ru_[i] + o_.feasibility_tolerance * scale(ru_[i]) - roundoff) {
      ru_[i] = infinity;
      mark_changed();
    }
    if (std::isinf(rl_[i]) && std::isinf(ru_[i])) {
      remove_row(i);
      return true;
    }
    return false;
  }

  /// Bounds of integer columns implied by the row (Savelsbergh 1994, bound improvement;
  /// Achterberg et al. 2020, bound strengthening), rounded inwards. Continuous columns are
  /// left alone (see the file comment).
  void tighten_integer_bounds(Eigen::Index i, row_activity_bounds& act) {
    for (Eigen::Index j = 0; j < a_.cols() && !verdict_; ++j) {
      if (!col_on_[j] || !is_int(j) || a_(i, j) == 0.0) continue;
      const double a = a_(i, j);
      const double lo_b = a > 0 ? cl_[j] : cu_[j];  // attains the row minimum
      const double hi_b = a > 0 ? cu_[j] : cl_[j];
      // Minimum and maximum activity of the rest of the row.
      const bool rest_min_finite = act.min_inf == 0 || (act.min_inf == 1 && std::isinf(lo_b));
      const bool rest_max_finite = act.max_inf == 0 || (act.max_inf == 1 && std::isinf(hi_b));
      const double rest_min = std::isinf(lo_b) ? act.min : act.min - a * lo_b;
      const double rest_max = std::isinf(hi_b) ? act.max : act.max - a * hi_b;
      const double slack = 1e-14 * act.magnitude / std::abs(a);
      double lo = -infinity, hi = infinity;
      // a x_j <= ru - rest_min and a x_j >= rl - rest_max.
      if (rest_min_finite && std::isfinite(ru_[i])) {
        const double v = (ru_[i] - rest_min) / a;
        if (a > 0)
          hi = round_down(v, slack);
        else
          lo = round_up(v, slack);
      }
      if (rest_max_finite && std::isfinite(rl_[i])) {
        const double v = (rl_[i] - rest_max) / a;
        if (a > 0)
          lo = round_up(v, slack);
        else
          hi = round_down(v, slack);
      }
      if (std::abs(lo) > o_.max_bound_magnitude) lo = -infinity;
      if (std::abs(hi) > o_.max_bound_magnitude) hi = infinity;
      if (lo > cl_[j] || hi < cu_[j]) {
        tighten(j, lo, hi, row_name(i));
        act = activity(i);
      }
    }
  }

  /// Coefficient tightening (Savelsbergh 1994, coefficient reduction; Achterberg et al.
  /// 2020, coefficient strengthening) for integer columns with u = l + 1 in a row with one
  /// finite side, written as s a'x <= b (s = +1 for a <= row, -1 for a >= row). If the row
  /// is slack by d > 0 whenever x_j sits at the bound where its term is smallest, moving the
  /// coefficient d towards zero and the right-hand side with it keeps every integer point
  /// and cuts LP points off.
  void tighten_coefficients(Eigen::Index i, row_activity_bounds& act) {
    if (std::isfinite(rl_[i]) == std::isfinite(ru_[i])) return;
    const double s = std::isfinite(ru_[i]) ? 1.0 : -1.0;
    for (Eigen::Index j = 0; j < a_.cols(); ++j) {
      if (!col_on_[j] || !is_int(j) || a_(i, j) == 0.0) continue;
      if (!(std::isfinite(cl_[j]) && std::isfinite(cu_[j]) && cu_[j] - cl_[j] == 1.0)) continue;
      if ((s > 0 ? act.max_inf : act.min_inf) != 0) return;
      const double a = s * a_(i, j);
      const double b = s * (s > 0 ? ru_[i] : rl_[i]);
      const double row_max = s > 0 ? act.max : -act.min;  // max of s a'x
      const double big = a > 0 ? cu_[j] : cl_[j];         // bound where s a_j x_j is largest
      const double small = a > 0 ? cl_[j] : cu_[j];
      const double rest_max = row_max - a * big;
      const double d = b - (rest_max + a * small);
      const double tol = o_.feasibility_tolerance * scale(b) + 1e-14 * act.magnitude;
      if (!(d > tol) || !(d < std::abs(a) - tol)) continue;
      // a > 0: (a - d) x_j + rest <= b - d u_j; a < 0: (a + d) x_j + rest <= b + d l_j.
      const double new_a = a > 0 ? a - d : a + d;
      const double new_b = a > 0 ? b - d * cu_[j] : b + d * cl_[j];
      a_(i, j) = s * new_a;
      if (s > 0)
        ru_[i] = new_b;
      else
        rl_[i] = -new_b;
      ++stats_.tightened_coefficients;
      mark_changed();
      act = activity(i);
    }
  }

  /// Parallel rows (Andersen & Andersen 1995, duplicate rows; Achterberg et al. 2020,
  /// parallel rows): a_q = lambda a_p, so row q is a bound on a_p'x; intersect and drop q.
  /// Candidates are grouped by a hash of the support and the normalized coefficients, then
  /// compared exactly.
  void duplicate_rows_pass() {
    std::vector<std::pair<std::uint64_t, Eigen::Index>> keys;
    for (Eigen::Index i = 0; i < a_.rows(); ++i) {
      if (!row_on_[i]) continue;
      double first = 0.0, biggest = 0.0;
      int count = 0;
      for (Eigen::Index j = 0; j < a_.cols(); ++j) {
        if (!col_on_[j] || a_(i, j) == 0.0) continue;
        if (first == 0.0) first = a_(i, j);
        biggest = std::max(biggest, std::abs(a_(i, j)));
        ++count;
      }
      if (count < 2) continue;
      const double norm = (first > 0 ? 1.0 : -1.0) / biggest;
      std::uint64_t h = 1469598103934665603ull;
      for (Eigen::Index j = 0; j < a_.cols(); ++j) {
        if (!col_on_[j] || a_(i, j) == 0.0) continue;
        const auto q = static_cast<std::int64_t>(std::llround(a_(i, j) * norm * 1e6));
        h = (h ^ static_cast<std::uint64_t>(j)) * 1099511628211ull;
        h = (h ^ static_cast<std::uint64_t>(q)) * 1099511628211ull;
      }
      keys.emplace_back(h, i);
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t g = 0; g < keys.size() && !verdict_;) {
      std::size_t e = g;
      while (e < keys.size() && keys[e].first == keys[g].first) ++e;
      for (std::size_t p = g; p < e && !verdict_; ++p) {
        if (!row_on_[keys[p].second]) continue;
        for (std::size_t q = p + 1; q < e && !verdict_; ++q)
          if (row_on_[keys[q].second]) merge_if_parallel(keys[p].second, keys[q].second);
      }
      g = e;
    }
  }

  void merge_if_parallel(Eigen::Index p, Eigen::Index q) {
    double lambda = 0.0;
    for (Eigen::Index j = 0; j < a_.cols(); ++j) {
      if (!col_on_[j]) continue;
      const double ap = a_(p, j), aq = a_(q, j);
      if ((ap == 0.0) != (aq == 0.0)) return;
      if (ap == 0.0) continue;
      if (lambda == 0.0) lambda = aq / ap;
      if (std::abs(aq - lambda * ap) > o_.parallel_tolerance * std::abs(aq)) return;
    }
    if (lambda == 0.0) return;
    double lo = lambda > 0 ? rl_[q] / lambda : ru_[q] / lambda;
    double hi = lambda > 0 ? ru_[q] / lambda : rl_[q] / lambda;
    lo = std::max(lo, rl_[p]);
    hi = std::min(hi, ru_[p]);
    if (lo > hi) {
      const double gap = lo - hi;
      if (gap > o_.infeasibility_tolerance * scale(lo)) {
        declare(presolve_status::infeasible,
                row_name(p) + " and " + row_name(q) + " are parallel with disjoint bounds");
        return;
      }
      if (gap > o_.feasibility_tolerance * scale(lo)) return;
      lo = hi = 0.5 * (lo + hi);
    }
    rl_[p] = lo;
    ru_[p] = hi;
    remove_row(q);
  }

  // Step 4 of a pass.
  void columns_pass() {
    for (Eigen::Index j = 0; j < a_.cols() && !verdict_; ++j) {
      if (!col_on_[j]) continue;
      int count = 0, down_locks = 0, up_locks = 0;
      Eigen::Index row = -1;
      for (Eigen::Index i = 0; i < a_.rows(); ++i) {
        if (!row_on_[i] || a_(i, j) == 0.0) continue;
        ++count;
        row = i;
        const bool pos = a_(i, j) > 0;
        // Decreasing x_j can violate a finite lower side (a > 0) or upper side (a < 0).
        if (pos ? std::isfinite(rl_[i]) : std::isfinite(ru_[i])) ++down_locks;
        if (pos ? std::isfinite(ru_[i]) : std::isfinite(rl_[i])) ++up_locks;
      }
      const double cost = sign_ * c_[j];  // in minimization sense
      if (o_.dual_fixing && dual_fix(j, cost, count, down_locks, up_locks)) continue;
      if (o_.column_singletons && count == 1 && !is_int(j)) column_singleton(j, row, cost);
    }
  }

  /// Empty columns (Andersen & Andersen 1995) and dual fixing of dominated columns
  /// (Achterberg et al. 2020, dual fixing): when no row stops x_j from moving in the
  /// direction its cost prefers (cost 0: either), x_j sits at that bound in some optimum.
  /// If that bound is infinite and the cost is not zero, the model is unbounded if it is
  /// feasible at all. Returns true when the column is gone.
  bool dual_fix(Eigen::Index j, double cost, int count, int down_locks, int up_locks) {
    const bool down_free = down_locks == 0, up_free = up_locks == 0;
    if (cost > 0 && down_free) {
      if (std::isinf(cl_[j])) {
        declare(presolve_status::unbounded_or_infeasible,
                col_name(j) + " improves the objective without limit");
        return true;
      }
      fix_column(j, cl_[j]);
      return true;
    }
    if (cost < 0 && up_free) {
      if (std::isinf(cu_[j])) {
        declare(presolve_status::unbounded_or_infeasible,
                col_name(j) + " improves the objective without limit");
        return true;
      }
      fix_column(j, cu_[j]);
      return true;
    }
    if (cost == 0) {
      double v = 0.0;
      if (down_free && std::isfinite(cl_[j]))
        v = cl_[j];
      else if (up_free && std::isfinite(cu_[j]))
        v = cu_[j];
      else if (count == 0)
        v = std::clamp(0.0, cl_[j], cu_[j]);
      else
        return false;
      fix_column(j, v);
      return true;
    }
    return false;
  }

  /// Continuous column singletons (Andersen & Andersen 1995, free and implied free column
  /// singletons; Achterberg et al. 2020, column singletons). Without cost, x_j is a slack:
  /// the row keeps the rest of its terms within its bounds widened by a_j [l_j, u_j]. In an
  /// equality row whose other columns' bounds keep x_j inside its own bounds, x_j is
  /// substituted out: x_j = (b - rest) / a_j, its cost moves to the rest of the row.
  void column_singleton(Eigen::Index j, Eigen::Index i, double cost) {
    const double a = a_(i, j);
    postsolve_step s;
    s.col = j;
    s.coef = a;
    s.row_lower = rl_[i];
    s.row_upper = ru_[i];
    s.col_lower = cl_[j];
    s.col_upper = cu_[j];
    for (Eigen::Index k = 0; k < a_.cols(); ++k) {
      if (k == j || !col_on_[k] || a_(i, k) == 0.0) continue;
      s.row_cols.push_back(k);
      s.row_coefs.push_back(a_(i, k));
    }
    if (cost == 0.0) {
      const double term_min = a > 0 ? a * cl_[j] : a * cu_[j];
      const double term_max = a > 0 ? a * cu_[j] : a * cl_[j];
      s.what = postsolve_step::kind::slack_singleton;
      if (std::isfinite(rl_[i])) rl_[i] = std::isinf(term_max) ? -infinity : rl_[i] - term_max;
      if (std::isfinite(ru_[i])) ru_[i] = std::isinf(term_min) ? infinity : ru_[i] - term_min;
    } else {
      if (rl_[i] != ru_[i] || std::isinf(rl_[i])) return;
      const row_activity_bounds act = activity(i);
      const double lo_b = a > 0 ? cl_[j] : cu_[j], hi_b = a > 0 ? cu_[j] : cl_[j];
      const bool rest_min_finite = act.min_inf == 0 || (act.min_inf == 1 && std::isinf(lo_b));
      const bool rest_max_finite = act.max_inf == 0 || (act.max_inf == 1 && std::isinf(hi_b));
      const double rest_min = std::isinf(lo_b) ? act.min : act.min - a * lo_b;
      const double rest_max = std::isinf(hi_b) ? act.max : act.max - a * hi_b;
      const double b = rl_[i];
      // x_j = (b - rest) / a ranges over [imp_lo, imp_hi] as rest ranges over its bounds.
      const double v1 = rest_max_finite ? (b - rest_max) / a : (a > 0 ? -infinity : infinity);
      const double v2 = rest_min_finite ? (b - rest_min) / a : (a > 0 ? infinity : -infinity);
      const double imp_lo = std::min(v1, v2), imp_hi = std::max(v1, v2);
      const double slack = 1e-14 * act.magnitude / std::abs(a);
      if (std::isfinite(cl_[j]) &&
          !(imp_lo >= cl_[j] - o_.feasibility_tolerance * scale(cl_[j]) + slack))
        return;
      if (std::isfinite(cu_[j]) &&
          !(imp_hi <= cu_[j] + o_.feasibility_tolerance * scale(cu_[j]) - slack))
        return;
      s.what = postsolve_step::kind::free_singleton;
      const double ratio = c_[j] / a;
      offset_ += ratio * b;
      for (std::size_t t = 0; t < s.row_cols.size(); ++t)
        c_[s.row_cols[t]] -= ratio * s.row_coefs[t];
      row_on_[i] = 0;
      ++stats_.removed_rows;
    }
    steps_.push_back(std::move(s));
    col_on_[j] = 0;
    ++stats_.removed_cols;
    mark_changed();
  }

  void build_reduced(presolve_result& out) const {
    postsolve_record& rec = out.record;
    for (Eigen::Index j = 0; j < a_.cols(); ++j)
      if (col_on_[j]) rec.kept_cols.push_back(j);
    for (Eigen::Index i = 0; i < a_.rows(); ++i)
      if (row_on_[i]) rec.kept_rows.push_back(i);
    rec.steps = steps_;
    const auto n = static_cast<Eigen::Index>(rec.kept_cols.size());
    const auto m = static_cast<Eigen::Index>(rec.kept_rows.size());
    model& r = out.reduced;
    r.name = m_.name;
    r.sense = m_.sense;
    r.objective_name = m_.objective_name;
    r.objective_offset = offset_;
    r.objective.resize(n);
    r.col_lower.resize(n);
    r.col_upper.resize(n);
    r.matrix.resize(m, n);
    r.row_lower.resize(m);
    r.row_upper.resize(m);
    const bool any_integer = !m_.integer.empty();
    if (any_integer) r.integer.assign(static_cast<std::size_t>(n), false);
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Index j = rec.kept_cols[k];
      r.objective[k] = c_[j];
      r.col_lower[k] = cl_[j];
      r.col_upper[k] = cu_[j];
      if (any_integer) r.integer[k] = is_int(j);
      if (!m_.col_names.empty()) r.col_names.push_back(m_.col_names[j]);
      for (Eigen::Index t = 0; t < m; ++t) r.matrix(t, k) = a_(rec.kept_rows[t], j);
    }
    for (Eigen::Index t = 0; t < m; ++t) {
      const Eigen::Index i = rec.kept_rows[t];
      r.row_lower[t] = rl_[i];
      r.row_upper[t] = ru_[i];
      if (!m_.row_names.empty()) r.row_names.push_back(m_.row_names[i]);
    }
  }

  const model& m_;
  const presolve_options& o_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd rl_, ru_, cl_, cu_, c_;
  double offset_;
  std::vector<char> row_on_, col_on_, integer_;
  double sign_ = 1.0;
  std::vector<postsolve_step> steps_;
  presolve_stats stats_;
  std::optional<presolve_status> verdict_;
  std::string message_;
  bool changed_ = false;
  bool modified_ = false;
};

}  // namespace detail

/// Presolves `mdl` (see the file comment for the reductions and their order). Throws
/// `hulk::invalid_model` when `check_model(mdl)` reports a problem.
[[nodiscard]] inline presolve_result presolve(const model& mdl,
                                              const presolve_options& options = {}) {
  if (auto problem = check_model(mdl)) throw invalid_model(*problem);
  return detail::presolver(mdl, options).run();
}

/// Primal values of the original model's columns from values of the reduced model's
/// columns: kept columns copied, removed ones rebuilt from the steps, last to first. Throws
/// `hulk::invalid_argument` when `pre` holds no reduced model (infeasible or
/// unbounded_or_infeasible) or `reduced_x` has the wrong size.
[[nodiscard]] inline Eigen::VectorXd postsolve(const presolve_result& pre,
                                               const Eigen::VectorXd& reduced_x) {
  if (pre.status == presolve_status::infeasible ||
      pre.status == presolve_status::unbounded_or_infeasible)
    throw invalid_argument("postsolve needs a reduced or unchanged presolve result");
  const postsolve_record& rec = pre.record;
  if (reduced_x.size() != static_cast<Eigen::Index>(rec.kept_cols.size())) {
    std::string s = "postsolve got ";
    s += std::to_string(reduced_x.size());
    s += " values for ";
    s += std::to_string(rec.kept_cols.size());
    s += " reduced columns";
    throw invalid_argument(s);
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rec.original_cols);
  for (std::size_t k = 0; k < rec.kept_cols.size(); ++k)
    x[rec.kept_cols[k]] = reduced_x[static_cast<Eigen::Index>(k)];
  for (auto it = rec.steps.rbegin(); it != rec.steps.rend(); ++it) {
    const postsolve_step& s = *it;
    if (s.what == postsolve_step::kind::fix) {
      x[s.col] = s.value;
      continue;
    }
    double rest = 0.0;
    for (std::size_t t = 0; t < s.row_cols.size(); ++t) rest += s.row_coefs[t] * x[s.row_cols[t]];
    if (s.what == postsolve_step::kind::free_singleton) {
      x[s.col] = (s.row_lower - rest) / s.coef;
      continue;
    }
    // Slack: a value in [col_lower, col_upper] with coef x in [row_lower - rest, row_upper -
    // rest]; the bound nearest zero when the row allows it.
    const double v1 = (s.row_lower - rest) / s.coef, v2 = (s.row_upper - rest) / s.coef;
    const double lo = std::max(s.col_lower, std::min(v1, v2));
    const double hi = std::min(s.col_upper, std::max(v1, v2));
    if (lo <= hi)
      x[s.col] = std::clamp(std::clamp(0.0, s.col_lower, s.col_upper), lo, hi);
    else
      x[s.col] = lo > s.col_upper ? s.col_upper : s.col_lower;  // round-off: nearest bound
  }
  return x;
}

}  // namespace hulk::milp
