#pragma once
/// @file
/// `presolve`: reversible reductions of a `model` before it is solved, `postsolve` back to
/// primal values of the original columns, and `solve_presolved`, which chains the three.
///
/// The reductions, each switchable in `presolve_options`, run in passes until a pass changes
/// nothing or `max_passes` is reached. One pass, in this order:
///  1. column bounds: integer bounds rounded inwards; crossed bounds are infeasible; a
///     column with equal bounds is fixed and substituted out (`fixed_columns`);
///  2. every row, on the activity bounds of its active columns: empty rows, free rows,
///     singleton rows turned into column bounds, infeasible rows, redundant sides dropped,
///     forcing rows (all columns fixed at the bound that attains the row's bound), bounds of
///     integer columns tightened from the row, coefficient tightening of 0/1-range integer
///     columns in one-sided rows;
///  3. duplicate (parallel) rows merged into one;
///  4. every column: empty columns and dominated columns fixed at the bound their cost
///     prefers (dual fixing), zero-cost continuous column singletons folded into their row,
///     continuous column singletons of an equality row that the row keeps inside their bounds
///     substituted out (implied free column singletons).
///
/// Every reduction keeps at least one optimum of the mixed-integer program (none cuts off an
/// integer point that could be optimal) and records what `postsolve` needs to rebuild the
/// removed columns' values. Only primal values are postsolved: row duals and reduced costs
/// of the original LP are not rebuilt (`solve_presolved` leaves them empty).
///
/// Tolerances: a reduction that would change the feasible set by more than
/// `feasibility_tolerance` (relative to max(1, |bound|)) is not made, infeasibility is
/// claimed only beyond `infeasibility_tolerance`, and a case in between is left to the
/// solver. Bounds that a row implies for a continuous column are never written back (they
/// make the LP degenerate); redundancy and forcing are decided on the columns' own bounds.
/// Integer columns get their implied bounds, rounded inwards. A singleton row is the one
/// case where a continuous column's bounds change: the row is that bound.
///
/// Measured on tests/data/milp_instances (36 files; rows x columns before -> after): e.g.
/// bore3d 233 x 315 -> 80 x 102, vtp.base 198 x 203 -> 50 x 79, vpm2 234 x 378 -> 129 x 182,
/// woodinfe proved infeasible; enigma, pp08a, rgn, stein27 and infeasible-mip1 unchanged.

#include <Eigen/Core>

#include <string>
#include <utility>

#include "hulk/core/concepts.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/milp/detail/presolver.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/result.hpp"
#include "hulk/milp/solve.hpp"

namespace hulk::milp {

/// Presolves `mdl`, solves the reduced model with `solve`, and postsolves. The returned
/// `x`, `objective` and `row_activity` are those of the original model; `bound` and `gap`
/// come from the reduced model (same objective, offset included); `iterations` and `nodes`
/// are the reduced solve's. Row duals and reduced costs are left empty whenever a reduced
/// model was solved (they are not postsolved). When presolve changes nothing, proves nothing,
/// finds the model unbounded or infeasible without telling which, or the reduced solve ends
/// `unbounded` or `numerical_error`, the original model is solved instead, and its result is
/// returned as `solve` gives it. A model that presolve proves infeasible is `infeasible`
/// with presolve's sentence in `message`.
///
/// `observer` receives the events of whichever model is searched: a `cut_event`'s
/// coefficients are then over the reduced model's columns (`presolve_result::reduced`), not
/// the original ones, and a `node_event`'s bound is the reduced model's (same objective).
template <StopCondition Stop = never_stop, class Observer = null_observer>
[[nodiscard]] solve_result solve_presolved(const model& mdl, const milp_options& options = {},
                                           const Stop& stop = {},
                                           const presolve_options& presolve_opts = {},
                                           Observer&& observer = {}) {
  stopwatch watch;
  auto solve_original = [&] {
    solve_result r = solve(mdl, options, stop, observer);
    r.time_s = watch.elapsed();
    return r;
  };
  if (check_model(mdl)) return solve_original();
  const presolve_result pre = presolve(mdl, presolve_opts);
  if (pre.status == presolve_status::unchanged ||
      pre.status == presolve_status::unbounded_or_infeasible)
    return solve_original();
  const bool minimize = mdl.sense == objective_sense::minimize;
  solve_result out;
  if (pre.status == presolve_status::infeasible) {
    out.status = hulk::status::infeasible;
    out.message = "presolve: ";
    out.message += pre.message;
    out.bound = minimize ? infinity : -infinity;
    out.gap = infinity;
    out.time_s = watch.elapsed();
    return out;
  }
  const model& red = pre.reduced;
  if (red.num_cols() == 0) {
    // Rows left without columns (the pass limit was hit) must contain 0.
    for (Eigen::Index i = 0; i < red.row_lower.size(); ++i) {
      if (red.row_lower[i] >
              options.lp.primal_feasibility_tolerance * std::max(1.0, std::abs(red.row_lower[i])) ||
          red.row_upper[i] < -options.lp.primal_feasibility_tolerance *
                                 std::max(1.0, std::abs(red.row_upper[i]))) {
        out.status = hulk::status::infeasible;
        out.bound = minimize ? infinity : -infinity;
        out.gap = infinity;
        out.time_s = watch.elapsed();
        return out;
      }
    }
    out.status = hulk::status::optimal;
    out.x = postsolve(pre, Eigen::VectorXd(0));
    out.objective = mdl.evaluate(out.x);
    out.bound = out.objective;
    out.has_incumbent = true;
    if (options.cutoff &&
        !(minimize ? out.objective < *options.cutoff : out.objective > *options.cutoff)) {
      out.status = hulk::status::infeasible;
      out.has_incumbent = false;
    }
  } else {
    solve_result inner = solve(red, options, stop, observer);
    if (inner.status == hulk::status::unbounded || inner.status == hulk::status::numerical_error)
      return solve_original();
    out.status = inner.status;
    out.message = std::move(inner.message);
    out.bound = inner.bound;
    out.has_incumbent = inner.has_incumbent;
    out.iterations = inner.iterations;
    out.nodes = inner.nodes;
    out.root_cuts = inner.root_cuts;
    out.objective = inner.objective;
    if (inner.has_incumbent && inner.x.size() == static_cast<Eigen::Index>(red.num_cols())) {
      out.x = postsolve(pre, inner.x);
      out.objective = mdl.evaluate(out.x);
      // The reduced solve's bound is of its own (tolerance-feasible) point; on the exact
      // postsolved point it cannot claim more than the objective itself.
      if (out.status == hulk::status::optimal && !red.has_integers()) out.bound = out.objective;
      out.bound =
          minimize ? std::min(out.bound, out.objective) : std::max(out.bound, out.objective);
    }
  }
  if (out.has_incumbent) {
    out.row_activity = mdl.matrix * out.x;
    out.gap = std::isfinite(out.bound)
                  ? std::abs(out.objective - out.bound) / std::max(1.0, std::abs(out.objective))
                  : infinity;
  } else if (out.status != hulk::status::infeasible) {
    out.gap = infinity;  // stopped before any incumbent: nothing bounds the gap
  }
  out.time_s = watch.elapsed();
  return out;
}

}  // namespace hulk::milp
