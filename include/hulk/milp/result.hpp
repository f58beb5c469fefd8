#pragma once
/// @file
/// Options and results of hulk's LP and MILP solvers.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>

#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/milp/budget.hpp"

namespace hulk::milp {

/// Simplex options. Tolerances apply to the scaled model.
struct lp_options {
  double primal_feasibility_tolerance = 1e-7;  ///< Bound violation accepted as feasible.
  double dual_feasibility_tolerance = 1e-7;    ///< Reduced-cost sign violation accepted.
  double pivot_tolerance = 1e-7;   ///< Smallest |pivot| accepted in a ratio test.
  double zero_tolerance = 1e-11;   ///< Entries below this are treated as zero.
  /// Basis updates between refactorizations; 0: max(64, rows / 2) (detail/dense_simplex.hpp).
  std::size_t refactor_interval = 0;
  std::size_t max_iterations = 1000000;   ///< Per simplex call.
  /// Consecutive degenerate pivots after which pricing falls back to Bland's rule
  /// (smallest index), which cannot cycle.
  std::size_t bland_after_degenerate = 200;
  bool scale = true;  ///< Geometric-mean row/column scaling before solving.
  /// With `scale`: scale rows too (false: columns only, so that row tolerances stay in the
  /// model's units; the retry of a badly scaled model, see `detail::solve_verified`).
  bool scale_rows = true;
  /// Relative size of the random bound and cost perturbations that break degeneracy
  /// (0 disables them). Perturbations are removed before the final answer.
  double perturbation = 1e-7;
  unsigned seed = 1;  ///< Seed of the perturbation.
  /// Memory budget of one solve in bytes (default 1 GiB). Before allocating anything the
  /// solver estimates its peak from the model's sizes (`dense_solve_bytes` in budget.hpp:
  /// its two working copies of A, A's compressed rows and columns, the m x m basis inverse
  /// and a refactorization's workspace, about 40 m n + 32 m^2 bytes for a dense m x n model)
  /// and refuses a model over the budget: status `invalid_input` with the message "too large
  /// for the dense model: <m> x <n> needs <X> MiB, budget <Y> MiB". At the default a dense
  /// square LP of up to about 3,800 rows fits (2000 x 2000: 276 MiB).
  std::size_t memory_budget = default_memory_budget;
  /// `optimal` means a point checked in the model's own units (`check_point` in verify.hpp):
  /// rows within this times 1 + the larger of the bound and the largest term |a_ij x_j|,
  /// column bounds within this times 1 + |bound|, integer columns within this of an integer.
  double verify_tolerance = 1e-6;
  /// A scaled solve that comes out infeasible (or loses accuracy) on a model whose
  /// `coefficient_spread` (largest max/min |a_ij| of a row or column) reaches this is checked
  /// by a solve without scaling (see `detail::solve_verified`).
  double badly_scaled_spread = 1e10;
};

enum class branching_rule {
  most_fractional,  ///< Variable whose fractional part is closest to 1/2.
  pseudo_cost,      ///< Product of estimated down/up objective gains (pseudo-costs).
  reliability,      ///< Pseudo-costs, initialised by strong branching until reliable.
};

/// Branch-and-bound options.
struct milp_options {
  lp_options lp{};
  double integrality_tolerance = 1e-6;
  double relative_gap = 1e-9;  ///< Stop when (incumbent - bound) <= this * max(1, |incumbent|).
  double absolute_gap = 1e-9;
  /// Only solutions strictly better than this objective (in the model's sense) are of
  /// interest; the search prunes everything else and may end `infeasible`.
  std::optional<double> cutoff{};
  branching_rule branching = branching_rule::reliability;
  std::size_t reliability_threshold = 4;  ///< Strong-branch a candidate until this many updates.
  std::size_t strong_branching_candidates = 8;
  std::size_t strong_branching_iterations = 40;  ///< Dual simplex pivots per strong branch.
  /// Rounding, diving (coefficient and fractional, with propagation and one backtrack) and
  /// RINS for early incumbents.
  bool heuristics = true;
  /// Rounding every this many nodes; a dive every five times that (the two dive rules take
  /// turns); RINS is asked at these nodes too.
  std::size_t heuristic_frequency = 20;
  /// RINS (branch_and_bound.hpp, `rins`): a sub-search over the integer columns on which
  /// the incumbent and the LP point disagree, at the root and then at most every this many
  /// nodes (0: never; after a call that improved the incumbent, the interval halves, down to
  /// `heuristic_frequency`, and doubles back after one that did not), of at most
  /// `rins_nodes` nodes, when at least `rins_min_fixed` of the integer columns agree.
  std::size_t rins_frequency = 100;
  std::size_t rins_nodes = 500;
  double rins_min_fixed = 0.3;
  bool cuts = true;                 ///< Gomory mixed-integer cuts at the root.
  /// Root cut rounds at most (the stall rule of `add_root_cuts` usually ends the loop first;
  /// pp08a, modglob and vpm2 need 15 to 25 rounds).
  std::size_t cut_rounds = 30;
  /// Activity-based bound propagation at every node, including the objective cutoff row.
  bool propagation = true;
  std::size_t propagation_passes = 3;
  /// Objective probing at the root (branch_and_bound.hpp, `probe_objective`): at most this
  /// many propagations with a trial cap on the objective (0: off).
  std::size_t objective_probe_steps = 60;
  /// Probing on binary columns at the root, with cuts on (branch_and_bound.hpp,
  /// `probe_binaries`): fixings and implied-bound cuts, at most this many row-nonzero
  /// visits in all (0: off).
  std::size_t probing_work = 20000000;
  /// Warm-start a node from its parent's optimal basis (refactorizes) instead of from the
  /// engine's current basis (see branch_and_bound.hpp).
  bool restore_parent_basis = false;
  // Root cut loop (branch_and_bound.hpp, `add_root_cuts`): separators and stop rules.
  bool gomory_cuts = true;          ///< Gomory mixed-integer cuts from the tableau rows.
  bool cover_cuts = true;           ///< Lifted knapsack cover cuts (detail/cuts.hpp).
  bool mir_cuts = true;             ///< Complemented MIR cuts on single rows (detail/cuts.hpp).
  /// Stall: the loop ends when the last `cut_stall_rounds` rounds together raised the root
  /// bound by less than this fraction of the gap to the incumbent (of max(1, |bound|)
  /// without one).
  double cut_stall_fraction = 1e-3;
  std::size_t cut_stall_rounds = 2;
  double cut_min_efficacy = 1e-4;    ///< Violation / ||coefficients|| a cut needs (scaled).
  double cut_max_dynamism = 1e6;     ///< Largest max |coef| / min |coef| of a kept cut.
  /// A cut may have nonzeros on at most this fraction of the columns (and 20 at least).
  double cut_max_density = 0.5;
  double cut_max_parallelism = 0.999;  ///< Largest cosine between two cuts of a round.
  /// Cuts held in the root LP at once at most this times the model's rows (and 20 at least);
  /// cuts that stop binding leave after each round. With 1, pp08a's bound stalled at 6306
  /// (optimum 7350) for want of room; with 5 it reaches 7220 and closes in about 3 s.
  double cut_max_rows_factor = 5.0;
  /// Aggregated complemented MIR cuts (detail/cuts.hpp, `aggregated_mir`; Marchand & Wolsey
  /// 2001): rows combined to eliminate continuous columns, with variable-bound substitution.
  bool aggregated_mir_cuts = true;
  /// Rows added to a start row at most by `aggregated_mir_cuts` (0: single rows, with
  /// variable-bound substitution only).
  std::size_t mir_max_aggregations = 5;
};

/// Outcome of a solve. `status` first: `invalid_input` means the model did not pass
/// `check_model` (see `message`) and nothing ran; otherwise the solve ran and `status` is
/// its outcome. Objective values are in the model's own sense and include the offset.
struct [[nodiscard]] solve_result {
  hulk::status status = hulk::status::invalid_input;
  std::string message;               ///< Why, for invalid_input and numerical_error.
  double objective = 0.0;            ///< Of `x`, when `has_solution(status)` or at a limit.
  double bound = 0.0;                ///< Proven bound on the optimum (MILP).
  /// |objective - bound| / max(1, |objective|); infinity when a MILP search stopped before
  /// any incumbent.
  double gap = 0.0;
  bool has_incumbent = false;        ///< `x` holds a feasible point.
  Eigen::VectorXd x;                 ///< Column values.
  Eigen::VectorXd row_activity;      ///< A x.
  /// LP only: row duals y and reduced costs d with c = A'y + d (in the model's sense):
  /// for a minimization y_i >= 0 when the row sits at its lower bound, <= 0 at its upper.
  Eigen::VectorXd row_duals;
  Eigen::VectorXd reduced_costs;
  std::size_t iterations = 0;  ///< Simplex pivots, all nodes together.
  std::size_t nodes = 0;       ///< Branch-and-bound nodes solved (0 for a pure LP).
  std::size_t root_cuts = 0;   ///< Cuts in the root LP when branching began (MILP).
  duration time_s = 0.0;       ///< Wall-clock time of the call.
};

}  // namespace hulk::milp
