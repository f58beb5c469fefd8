#pragma once
/// @file
/// `solve`: LP-based branch and bound for mixed-integer models (Land & Doig 1960), with
///
/// - dual-simplex warm starts: a child re-solves from its parent's optimal basis, which stays
///   dual feasible after a bound change;
/// - best-bound node selection with depth-first dives: after branching the search dives into
///   one child, and returns to the open node of smallest bound when the dive ends;
/// - reliability branching (Achterberg, Koch & Martin, "Branching rules revisited", 2005):
///   pseudo-costs, initialised by strong branching until a variable has enough observations;
///   `most_fractional` and plain `pseudo_cost` are available for comparison;
/// - root cuts: Gomory mixed-integer cuts (Gomory 1960; Balas, Ceria, Cornuejols & Natraj
///   1996) read off the explicit basis inverse, lifted knapsack covers and complemented MIR
///   on single rows (detail/cuts.hpp), selected by efficacy and parallelism and stopped when
///   the bound stalls (`add_root_cuts`);
/// - reduced-cost bound tightening, objective-integrality pruning, and rounding and
///   fractional-diving heuristics for early incumbents (with cuts in the LP also the
///   rounding of nearly integral points, `try_near_integral`).
///
/// Every incumbent is checked against the original (unscaled) model before it is accepted.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <queue>
#include <span>
#include <utility>
#include <vector>

#include "hulk/core/concepts.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/milp/detail/cuts.hpp"
#include "hulk/milp/detail/dense_simplex.hpp"
#include "hulk/milp/detail/presolver.hpp"
#include "hulk/milp/detail/scaled_model.hpp"
#include "hulk/milp/events.hpp"
#include "hulk/milp/lp.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/result.hpp"

namespace hulk::milp {

namespace detail {

struct bound_change {
  int col;
  double lower;
  double upper;
};

/// The bound changes of one node, frozen when it branches, shared by its subtree. A node's
/// bounds are the root's intersected with every change on its chain to the root, so an open
/// node costs memory for its own changes only (copying the whole list into every child made
/// a long search hold gigabytes).
struct change_chunk {
  std::vector<bound_change> changes;
  std::shared_ptr<const change_chunk> parent;

  change_chunk(std::vector<bound_change> own, std::shared_ptr<const change_chunk> up)
      : changes(std::move(own)), parent(std::move(up)) {}
  change_chunk(const change_chunk&) = delete;
  change_chunk& operator=(const change_chunk&) = delete;
  /// Unlinks the chain iteratively: a deep tree must not recurse once per level.
  ~change_chunk() {
    std::shared_ptr<const change_chunk> up = std::move(parent);
    while (up && up.use_count() == 1) {
      // Take the next link out before the last owner of `up` goes.
      auto next = std::move(const_cast<change_chunk&>(*up).parent);
      up = std::move(next);
    }
  }
};

struct bb_node {
  std::vector<bound_change> changes;  ///< This node's own changes (its branch, fixings).
  std::shared_ptr<const change_chunk> inherited;  ///< Its ancestors' changes.
  double bound = -infinity;                       ///< Lower bound (internal, minimisation).
  int depth = 0;
  std::shared_ptr<const basis_statuses> basis;  ///< Warm start: the parent's optimal basis.
  int branch_col = -1;                          ///< For the pseudo-cost update.
  bool branch_up = false;
  double branch_frac = 0.0;
  double parent_objective = 0.0;
};

struct node_order {
  bool operator()(const std::unique_ptr<bb_node>& a, const std::unique_ptr<bb_node>& b) const {
    if (a->bound != b->bound) return a->bound > b->bound;
    return a->depth < b->depth;
  }
};

/// Pseudo-cost bookkeeping (per unit of fractionality).
class pseudo_costs {
 public:
  explicit pseudo_costs(int n)
      : sum_(2 * static_cast<std::size_t>(n), 0.0), count_(2 * static_cast<std::size_t>(n), 0) {}
  void record(int col, bool up, double gain_per_unit) {
    const std::size_t k = index(col, up);
    sum_[k] += std::max(gain_per_unit, 0.0);
    ++count_[k];
    total_sum_[up] += std::max(gain_per_unit, 0.0);
    ++total_count_[up];
  }
  [[nodiscard]] double value(int col, bool up) const {
    const std::size_t k = index(col, up);
    if (count_[k] > 0) return sum_[k] / static_cast<double>(count_[k]);
    return total_count_[up] > 0 ? total_sum_[up] / static_cast<double>(total_count_[up]) : 1.0;
  }
  [[nodiscard]] std::size_t count(int col, bool up) const { return count_[index(col, up)]; }

 private:
  static std::size_t index(int col, bool up) {
    return 2 * static_cast<std::size_t>(col) + (up ? 1 : 0);
  }
  std::vector<double> sum_;
  std::vector<std::size_t> count_;
  double total_sum_[2] = {0.0, 0.0};
  std::size_t total_count_[2] = {0, 0};
};

inline double product_score(double down, double up) {
  constexpr double eps = 1e-6;
  return std::max(down, eps) * std::max(up, eps);
}

/// Cuts kept per root cut round (the most efficacious, see `add_root_cuts`); the memory
/// budget counts `cut_rounds` times this many extra rows (solve.hpp, `check_budget`).
inline constexpr std::size_t max_cuts_per_round = 50;

/// `try_near_integral`: how far from integers an LP point may be, and how often it runs.
inline constexpr double near_integral_distance = 1e-3;
inline constexpr std::size_t near_integral_attempts = 20;
/// Integer columns within this of integers are taken as exactly integral by `try_integral`;
/// farther (up to the integrality tolerance) the continuous columns are recomputed.
inline constexpr double exact_integrality = 1e-9;
/// Row violation (relative to 1 + |activity|) below which `offer_incumbent` takes a point
/// as it is; above it, and within the acceptance tolerance 1e-6, continuous columns are
/// recomputed by the clean-up LP.
inline constexpr double exact_feasibility = 1e-9;

/// The branch-and-bound search over one scaled model.
template <class Stop, class Observer>
class branch_and_bound {
 public:
  branch_and_bound(const model& mdl, const milp_options& opt, const Stop& stop, Observer& obs)
      : mdl_(mdl),
        opt_(opt),
        stop_(stop),
        obs_(obs),
        s_(make_scaled_model(mdl, opt.lp.scale, opt.lp.scale_rows)),
        lp_(s_.a, s_.cost, s_.lower, s_.upper, opt.lp),
        pc_(s_.n) {
    n_ = s_.n;
    for (int j = 0; j < n_; ++j)
      if (mdl_.is_integer(static_cast<std::size_t>(j))) int_cols_.push_back(j);
    root_lb_ = s_.lower.head(n_);
    root_ub_ = s_.upper.head(n_);
    objective_step_ = detect_objective_step();
    if (opt.cutoff) cutoff_ = s_.sign * (*opt.cutoff - mdl.objective_offset);
    lp_.set_interrupt([this] { return check_stop(); });
  }

  /// Makes this search a sub-search (RINS): at most `max_nodes` nodes (then `node_limit`),
  /// and no events reach the observer.
  void limit_as_sub_search(std::size_t max_nodes) {
    node_cap_ = max_nodes;
    quiet_ = true;
  }

  solve_result run() {
    // Integer bounds are rounded inwards; crossing bounds mean no integer point exists.
    for (int j : int_cols_) {
      root_lb_[j] = std::ceil(root_lb_[j] - opt_.integrality_tolerance);
      root_ub_[j] = std::floor(root_ub_[j] + opt_.integrality_tolerance);
      if (root_lb_[j] > root_ub_[j]) return finish(hulk::status::infeasible);
      lp_.set_bounds(j, root_lb_[j], root_ub_[j]);
    }
    // Root.
    lp_outcome root = lp_.solve();
    nodes_ = 1;
    if (root == lp_outcome::interrupted) return finish(stop_status_);
    if (root == lp_outcome::infeasible) return finish(hulk::status::infeasible);
    if (root == lp_outcome::unbounded) {
      message_ = "the LP relaxation is unbounded (the model is unbounded or infeasible)";
      return finish(hulk::status::unbounded);
    }
    if (root != lp_outcome::optimal) {
      message_ = "the root LP relaxation failed numerically";
      return finish(root == lp_outcome::iteration_limit ? hulk::status::iteration_limit
                                                        : hulk::status::numerical_error);
    }
    double root_obj = lp_.objective();
    final_bound_ = root_obj;  // reported if a limit stops the search before any branching
    if (cutoff_ < infinity && root_obj >= cutoff_ - tolerance(cutoff_))
      return finish(hulk::status::infeasible);
    try_integral("root");
    if (opt_.cuts && !int_cols_.empty()) {
      bool fixed = false;
      if (!probe_binaries(fixed)) return finish(hulk::status::infeasible);
      if (fixed) {
        const lp_outcome o = lp_.solve();
        if (o == lp_outcome::interrupted) return finish(stop_status_);
        if (o == lp_outcome::infeasible) return finish(hulk::status::infeasible);
        if (o != lp_outcome::optimal) {
          message_ = "the root LP relaxation failed numerically";
          return finish(hulk::status::numerical_error);
        }
        root_obj = std::max(root_obj, lp_.objective());
        try_integral("root");
      }
    }
    const double probed = probe_objective(root_obj);
    root_obj = probed;
    final_bound_ = root_obj;
    if (cutoff_ < infinity && root_obj >= cutoff_ - tolerance(cutoff_))
      return finish(hulk::status::infeasible);
    // A stop inside the probes may have left the root LP unsolved; their bound holds.
    if (stopped_) return finish(stop_status_);
    if (opt_.cuts && !int_cols_.empty()) {
      const cut_result cr = add_root_cuts(root_obj);
      root_cuts_ = cuts_in_lp_;
      if (cr.outcome == lp_outcome::interrupted) return finish(stop_status_);
      if (cr.outcome != lp_outcome::optimal) {
        // The cut loop lost the LP (numerically, or cuts made it infeasible, which valid
        // cuts only do for integer-infeasible models). Never trust that: restart the root
        // without cuts; branch and bound then decides.
        rebuild_engine();
        const lp_outcome again = lp_.solve();
        if (again == lp_outcome::interrupted) return finish(stop_status_);
        if (again != lp_outcome::optimal) {
          message_ = "the root LP relaxation failed numerically";
          return finish(hulk::status::numerical_error);
        }
        root_obj = std::max(probed, lp_.objective());
      } else {
        root_obj = std::max(probed, cr.objective);
      }
      final_bound_ = root_obj;
    }
    if (opt_.heuristics) {
      simple_rounding();
      dive_heuristic(dive_rule::coefficient);
      if (!has_incumbent_) dive_heuristic(dive_rule::fractional);
      rins();
      rins_interval_ = opt_.rins_frequency;
      next_rins_ = opt_.rins_frequency;
    }
    reduced_cost_tightening(true);

    auto root_node = std::make_unique<bb_node>();
    root_node->bound = root_obj;
    notify_node(*root_node, 0);
    // Search.
    std::priority_queue<std::unique_ptr<bb_node>, std::vector<std::unique_ptr<bb_node>>, node_order>
        open;
    std::unique_ptr<bb_node> current = std::move(root_node);
    bool current_solved = true;  // the root LP is already solved in the engine
    hulk::status stop_reason = hulk::status::optimal;
    while (current || !open.empty()) {
      if (!current) {
        current = std::move(const_cast<std::unique_ptr<bb_node>&>(open.top()));
        open.pop();
        current_solved = false;
      }
      if (prunable(current->bound)) {
        current.reset();
        continue;
      }
      if (check_stop()) {
        stop_reason = stop_status_;
        open.push(std::move(current));
        break;
      }
      if (!current_solved) {
        const node_outcome o =
            apply_node(*current) ? solve_node(*current, open.size()) : node_outcome::dropped;
        if (o == node_outcome::interrupted) {
          stop_reason = stop_status_;
          open.push(std::move(current));
          break;
        }
        if (o == node_outcome::dropped) {
          current.reset();
          continue;
        }
      }
      current_solved = false;
      if (prunable(current->bound)) {
        current.reset();
        continue;
      }
      if (close_if_integral()) {
        current.reset();
        continue;
      }
      try_near_integral();
      if (opt_.heuristics && opt_.heuristic_frequency > 0 &&
          nodes_ % opt_.heuristic_frequency == 0) {
        simple_rounding();
        if (nodes_ % (opt_.heuristic_frequency * 5) == 0)
          dive_heuristic(++dives_ % 2 == 0 ? dive_rule::fractional : dive_rule::coefficient);
        if (opt_.rins_frequency > 0 && nodes_ >= next_rins_) {
          // Success-driven frequency: a sub-search that improved the incumbent runs again
          // after half the interval (not below `heuristic_frequency`); one that did not
          // doubles it, up to `rins_frequency`.
          const double before = incumbent_;
          rins();
          rins_interval_ = incumbent_ < before
                               ? std::max(opt_.heuristic_frequency, rins_interval_ / 2)
                               : std::min(opt_.rins_frequency, 2 * rins_interval_);
          next_rins_ = nodes_ + rins_interval_;
        }
        if (prunable(current->bound)) {
          current.reset();
          continue;
        }
      }
      reduced_cost_tightening(false, current.get());
      // Branch.
      const branch_choice choice = select_branch(*current);
      if (choice.interrupted) {
        stop_reason = stop_status_;
        open.push(std::move(current));
        break;
      }
      if (choice.node_infeasible) {
        current.reset();
        continue;
      }
      if (choice.resolved_integral) {
        current.reset();
        continue;
      }
      if (choice.col < 0) {  // the LP was re-solved after fixings; handle again
        current_solved = true;
        continue;
      }
      const double value = lp_.values()[choice.col];
      const double down_ub = std::floor(value), up_lb = std::ceil(value);
      const double frac = value - down_ub;
      auto basis = std::make_shared<const basis_statuses>(lp_.statuses());
      std::shared_ptr<const change_chunk> inherited = current->inherited;
      if (!current->changes.empty())
        inherited =
            std::make_shared<change_chunk>(std::move(current->changes), std::move(inherited));
      auto make_child = [&](bool up) {
        auto child = std::make_unique<bb_node>();
        child->inherited = inherited;
        const double lo = up ? up_lb : lp_.lower()[choice.col];
        const double hi = up ? lp_.upper()[choice.col] : down_ub;
        child->changes.push_back({choice.col, lo, hi});
        child->bound = current->bound;
        child->depth = current->depth + 1;
        child->basis = basis;
        child->branch_col = choice.col;
        child->branch_up = up;
        child->branch_frac = up ? 1.0 - frac : frac;
        child->parent_objective = lp_.objective();
        return child;
      };
      const bool up_first = choice.up_first;
      auto first = make_child(up_first);
      auto second = make_child(!up_first);
      second->bound = std::max(second->bound, choice.bound_if(!up_first));
      first->bound = std::max(first->bound, choice.bound_if(up_first));
      open.push(std::move(second));
      // Dive: the first child re-solves from the current engine state directly.
      current = std::move(first);
      {
        const auto& ch = current->changes.back();
        lp_.set_bounds(ch.col, ch.lower, ch.upper);
        applied_.push_back(ch.col);
        const node_outcome o = solve_node(*current, open.size());
        if (o == node_outcome::interrupted) {
          stop_reason = stop_status_;
          open.push(std::move(current));
          break;
        }
        if (o == node_outcome::dropped) {
          current.reset();
          continue;
        }
        current_solved = true;
        // Abandon the dive when this child is far worse than the best open node.
        if (!open.empty() && has_incumbent_ &&
            current->bound > open.top()->bound + 0.5 * (incumbent_ - open.top()->bound)) {
          current->basis = std::make_shared<const basis_statuses>(lp_.statuses());
          open.push(std::move(current));
          current_solved = false;
        }
      }
    }
    double best_open = infinity;
    if (current) best_open = std::min(best_open, current->bound);
    // The heap gives no iteration; drain it for the best bound.
    while (!open.empty()) {
      best_open = std::min(best_open, open.top()->bound);
      open.pop();
    }
    // A stop that fired anywhere (a heuristic, a trial solve) may have cut work short, even
    // if the queue ran empty afterwards: only a search that never stopped proves anything.
    if (stopped_) stop_reason = stop_status_;
    if (stop_reason == hulk::status::optimal)
      return finish(has_incumbent_ ? hulk::status::optimal : hulk::status::infeasible);
    final_bound_ = has_incumbent_ ? std::min(best_open, incumbent_) : best_open;
    return finish(stop_reason);
  }

 private:
  struct branch_choice {
    int col = -1;
    bool up_first = true;
    bool node_infeasible = false;
    bool resolved_integral = false;
    bool interrupted = false;  ///< a stop fired inside; keep the node open
    double down_bound = -infinity, up_bound = -infinity;
    [[nodiscard]] double bound_if(bool up) const { return up ? up_bound : down_bound; }
  };

  // ---- bookkeeping ---------------------------------------------------------------------
  bool check_stop() {
    if (stopped_) return true;
    if (nodes_ >= node_cap_) {  // a RINS sub-search's own limit (`limit_as_sub_search`)
      stopped_ = true;
      stop_status_ = hulk::status::node_limit;
      return true;
    }
    if (stop_.should_stop(search_progress{nodes_, lp_.iterations()})) {
      stopped_ = true;
      stop_status_ = stop_.reason();
      return true;
    }
    return false;
  }

  [[nodiscard]] double tolerance(double v) const {
    return std::max(opt_.absolute_gap, opt_.relative_gap * std::max(1.0, std::abs(v)));
  }

  /// True when a node of this lower bound cannot hold a better solution.
  [[nodiscard]] bool prunable(double bound) const {
    const double limit = std::min(incumbent_, cutoff_);
    if (!(limit < infinity)) return false;
    // With an objective on a lattice (`objective_step_`) no point in the subtree is better
    // than the bound rounded up to it.
    if (objective_step_ > 0.0)
      bound = objective_step_ * std::ceil(bound / objective_step_ - 1e-6);
    return bound >= limit - tolerance(limit);
  }

  /// The largest g > 0 with every value a multiple of g (to 1e-9 relative), for values with
  /// at most six decimals: the integer gcd of the values times 10^p for the first p that
  /// makes them all integral. 0 when there is none, or when every value is 0.
  [[nodiscard]] static double lattice_gcd(const std::vector<double>& values) {
    double scale = 1.0;
    for (int p = 0; p <= 6; ++p, scale *= 10.0) {
      std::int64_t g = 0;
      bool integral = true;
      for (double v : values) {
        const double w = std::abs(v) * scale;
        if (w == 0.0) continue;
        if (w > 1e15 || std::abs(w - std::round(w)) > 1e-9 * std::max(1.0, w)) {
          integral = false;
          break;
        }
        g = std::gcd(g, static_cast<std::int64_t>(std::round(w)));
      }
      if (integral) return g == 0 ? 0.0 : static_cast<double>(g) / scale;
    }
    return 0.0;
  }

  /// The objective's step: a g > 0 such that every integer-feasible point can be moved,
  /// without a worse objective, to one whose (internal) objective is a multiple of g; 0 when
  /// none is found. Integer columns give their costs. A continuous column with a cost is
  /// pushed by it towards one side; if every row that stops it there (and its own bound)
  /// holds it on a lattice, that is, has only integer columns besides it, with coefficients
  /// and the right-hand side multiples of g_j times its own, then it can be moved to that
  /// row's limit, a multiple of g_j, and gives cost times g_j (the min-max makespan T >=
  /// t_ik b_ik with times in tenths: g = 0.1). The step is the lattice gcd of all of them.
  /// It generalizes the usual integral-objective test (integer columns with integral costs
  /// only): `prunable` closes nodes whose bound rounds up to the incumbent, and propagation
  /// asks for a whole step of improvement.
  [[nodiscard]] double detect_objective_step() const {
    if (int_cols_.empty()) return 0.0;
    std::vector<double> terms;
    const auto rows = static_cast<Eigen::Index>(mdl_.num_rows());
    for (int j = 0; j < n_; ++j) {
      const double c = s_.sign * mdl_.objective[j];
      if (c == 0.0) continue;
      if (mdl_.is_integer(static_cast<std::size_t>(j))) {
        terms.push_back(c);
        continue;
      }
      // Pushed down (c > 0) the column is stopped by its lower bound and by rows where it
      // has a positive coefficient and a finite lower side, or a negative one and a finite
      // upper side; pushed up, the mirror.
      const bool down = c > 0.0;
      std::vector<double> lattice;
      const double own = down ? mdl_.col_lower[j] : mdl_.col_upper[j];
      if (std::isfinite(own)) lattice.push_back(own);
      bool stopped = std::isfinite(own);
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double a = mdl_.matrix(i, j);
        if (a == 0.0) continue;
        const double side = (a > 0.0) == down ? mdl_.row_lower[i] : mdl_.row_upper[i];
        if (!std::isfinite(side)) continue;
        stopped = true;
        lattice.push_back(side / a);
        for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(n_); ++k) {
          const double b = mdl_.matrix(i, k);
          if (k == j || b == 0.0) continue;
          if (!mdl_.is_integer(static_cast<std::size_t>(k))) return 0.0;
          lattice.push_back(b / a);
        }
      }
      if (!stopped) return 0.0;
      const double g = lattice_gcd(lattice);
      if (g == 0.0) {
        // Every limit is 0: moved there the column adds nothing.
        bool all_zero = true;
        for (double v : lattice) all_zero = all_zero && v == 0.0;
        if (!all_zero) return 0.0;
        continue;
      }
      terms.push_back(c * g);
    }
    const double step = lattice_gcd(terms);
    return step >= 1e-6 ? step : 0.0;
  }

  void notify_node(const bb_node& node, std::size_t open_nodes) {
    if constexpr (requires(node_event e) { obs_.on_node(e); }) {
      if (quiet_) return;
      node_event e{nodes_, node.depth, to_model_objective(node.bound),
                   has_incumbent_ ? to_model_objective(incumbent_) : std::nan(""), open_nodes};
      obs_.on_node(e);
    }
  }

  [[nodiscard]] double to_model_objective(double internal) const {
    return s_.sign * internal + mdl_.objective_offset;
  }

  // ---- nodes ---------------------------------------------------------------------------
  /// Moves the engine's bounds to this node's: root bounds intersected with the node's
  /// changes. Only columns whose bounds differ are touched, and the basic values are
  /// recomputed once at the next solve.
  bool apply_node(const bb_node& node) {
    ++stamp_;
    if (target_stamp_.size() != static_cast<std::size_t>(n_)) {
      target_stamp_.assign(static_cast<std::size_t>(n_), 0);
      target_lo_.resize(n_);
      target_hi_.resize(n_);
    }
    std::vector<int> touched;
    auto target = [&](int j) {
      if (target_stamp_[static_cast<std::size_t>(j)] != stamp_) {
        target_stamp_[static_cast<std::size_t>(j)] = stamp_;
        target_lo_[j] = root_lb_[j];
        target_hi_[j] = root_ub_[j];
        touched.push_back(j);
      }
    };
    for (int j : applied_) target(j);
    // Intersection is order-free, so the chain may be walked leaf to root.
    auto take = [&](const std::vector<bound_change>& changes) {
      for (const bound_change& c : changes) {
        target(c.col);
        target_lo_[c.col] = std::max(target_lo_[c.col], c.lower);
        target_hi_[c.col] = std::min(target_hi_[c.col], c.upper);
      }
    };
    take(node.changes);
    for (const change_chunk* up = node.inherited.get(); up != nullptr; up = up->parent.get())
      take(up->changes);
    applied_.clear();
    bool feasible = true;
    for (int j : touched) {
      double lo = target_lo_[j], hi = target_hi_[j];
      if (lo > hi) {  // the node is empty; keep the engine's bounds consistent
        feasible = false;
        lo = root_lb_[j];
        hi = root_ub_[j];
      }
      if (lo != lp_.lower()[j] || hi != lp_.upper()[j]) lp_.set_bounds(j, lo, hi, false);
      if (lo != root_lb_[j] || hi != root_ub_[j]) applied_.push_back(j);
    }
    if (!feasible) return false;
    // Any basis optimal for an earlier node stays dual feasible under new bounds (the costs
    // do not change), so the dual simplex can start from the engine's current basis. With
    // an explicit dense inverse that beats re-installing the parent's basis, which costs a
    // refactorization; `restore_parent_basis` chooses the latter.
    if (opt_.restore_parent_basis && node.basis) lp_.set_basis(*node.basis);
    return true;
  }

  /// Domain propagation (activity-based bound tightening; Achterberg, "Constraint Integer
  /// Programming", 2007, Sec. 7.1) over every row and the objective cutoff row
  /// c'x <= incumbent. Integer columns get the tightened bounds (as changes of `node`);
  /// continuous ones are tightened only inside the propagation, to chain inferences.
  /// Returns false when a row cannot be satisfied within the bounds.
  bool propagate(bb_node& node) {
    if (!opt_.propagation) return true;
    std::vector<int> changed;
    if (!propagate_engine(changed)) return false;
    for (int j : changed) {
      node.changes.push_back({j, lp_.lower()[j], lp_.upper()[j]});
      applied_.push_back(j);
    }
    return true;
  }

  /// The propagation of `propagate` on the engine's current bounds: the tightened bounds of
  /// integer columns are set in the engine and their columns appended to `changed`; false
  /// if some row (or the cutoff row) cannot be met.
  bool propagate_engine(std::vector<int>& changed) {
    Eigen::VectorXd lo = lp_.lower().head(n_), hi = lp_.upper().head(n_);
    const double limit = std::min(incumbent_, cutoff_);
    double obj_upper = infinity;
    if (limit < infinity) {
      obj_upper = limit - tolerance(limit);
      if (objective_step_ > 0.0)
        obj_upper = objective_step_ * (std::ceil(obj_upper / objective_step_ - 1e-9) - 1.0 + 1e-6);
    }
    if (!propagate_bounds(lo, hi, obj_upper, opt_.propagation_passes)) return false;
    for (int j : int_cols_) {
      if (lo[j] == lp_.lower()[j] && hi[j] == lp_.upper()[j]) continue;
      lp_.set_bounds(j, std::min(lo[j], hi[j]), hi[j]);
      changed.push_back(j);
    }
    return true;
  }

  /// Activity-based bound tightening of the structural bounds `lo`, `hi` over every row of
  /// the engine and, when `obj_upper` is finite, the row c'x <= obj_upper, for at most
  /// `passes` passes (fewer once a pass changes nothing). False when some row cannot be met
  /// within the bounds (up to the feasibility tolerance 1e-6).
  bool propagate_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi, double obj_upper,
                        std::size_t passes) const {
    const int rows = lp_.rows();
    const double feas = 1e-6;
    // One row as (columns, values) over [begin, end): returns -1 infeasible, 1 changed, 0.
    auto process = [&](const int* cols, const double* vals, int count, double lower,
                       double upper) -> int {
      double min_fin = 0.0, max_fin = 0.0;
      int min_inf = 0, max_inf = 0;
      for (int q = 0; q < count; ++q) {
        const int j = cols[q];
        const double a = vals[q];
        const double cmin = a > 0.0 ? a * lo[j] : a * hi[j];
        const double cmax = a > 0.0 ? a * hi[j] : a * lo[j];
        if (std::isfinite(cmin))
          min_fin += cmin;
        else
          ++min_inf;
        if (std::isfinite(cmax))
          max_fin += cmax;
        else
          ++max_inf;
      }
      if (min_inf == 0 && min_fin > upper + feas * (1.0 + std::abs(upper))) return -1;
      if (max_inf == 0 && max_fin < lower - feas * (1.0 + std::abs(lower))) return -1;
      // Nothing to infer when both sides are far from binding.
      if ((min_inf > 1 || !std::isfinite(upper)) && (max_inf > 1 || !std::isfinite(lower)))
        return 0;
      int changed = 0;
      for (int q = 0; q < count; ++q) {
        const int j = cols[q];
        const double a = vals[q];
        const double cmin = a > 0.0 ? a * lo[j] : a * hi[j];
        const double cmax = a > 0.0 ? a * hi[j] : a * lo[j];
        const bool integral = mdl_.is_integer(static_cast<std::size_t>(j));
        double new_lo = lo[j], new_hi = hi[j];
        if (std::isfinite(upper)) {
          double rest = -infinity;
          if (min_inf == 0)
            rest = min_fin - cmin;
          else if (min_inf == 1 && !std::isfinite(cmin))
            rest = min_fin;
          if (std::isfinite(rest)) {
            const double b = (upper - rest) / a;  // a x_j <= upper - rest
            if (a > 0.0)
              new_hi = std::min(new_hi, b);
            else
              new_lo = std::max(new_lo, b);
          }
        }
        if (std::isfinite(lower)) {
          double rest = infinity;
          if (max_inf == 0)
            rest = max_fin - cmax;
          else if (max_inf == 1 && !std::isfinite(cmax))
            rest = max_fin;
          if (std::isfinite(rest)) {
            const double b = (lower - rest) / a;  // a x_j >= lower - rest
            if (a > 0.0)
              new_lo = std::max(new_lo, b);
            else
              new_hi = std::min(new_hi, b);
          }
        }
        if (integral) {
          new_lo = std::ceil(new_lo - 1e-6);
          new_hi = std::floor(new_hi + 1e-6);
        }
        // Of the finite bounds only: an infinite one made the threshold infinite (or NaN),
        // so a column unbounded on a side was never bounded there (the makespan T of a
        // min-max model under the cutoff, whose cap then fixes the far assignments).
        const double scale = 1.0 + std::max(std::isfinite(lo[j]) ? std::abs(lo[j]) : 0.0,
                                            std::isfinite(hi[j]) ? std::abs(hi[j]) : 0.0);
        if (new_lo > lo[j] + 1e-7 * scale) {
          lo[j] = integral ? new_lo : new_lo - 1e-9 * scale;
          changed = 1;
        }
        if (new_hi < hi[j] - 1e-7 * scale) {
          hi[j] = integral ? new_hi : new_hi + 1e-9 * scale;
          changed = 1;
        }
        if (lo[j] > hi[j] + feas * scale) return -1;
      }
      return changed;
    };
    std::vector<int> obj_cols;
    std::vector<double> obj_vals;
    if (std::isfinite(obj_upper))
      for (int j = 0; j < n_; ++j)
        if (lp_.cost()[j] != 0.0) {
          obj_cols.push_back(j);
          obj_vals.push_back(lp_.cost()[j]);
        }
    const auto& rc = lp_.row_columns();
    const auto& rv = lp_.row_values();
    for (std::size_t pass = 0; pass < passes; ++pass) {
      bool changed = false;
      for (int r = 0; r < rows; ++r) {
        const int b = lp_.row_begin(r);
        const int st = process(rc.data() + b, rv.data() + b, lp_.row_end(r) - b,
                               lp_.lower()[n_ + r], lp_.upper()[n_ + r]);
        if (st < 0) return false;
        changed = changed || st > 0;
      }
      if (std::isfinite(obj_upper)) {
        const int st = process(obj_cols.data(), obj_vals.data(), static_cast<int>(obj_cols.size()),
                               -infinity, obj_upper);
        if (st < 0) return false;
        changed = changed || st > 0;
      }
      if (!changed) break;
    }
    return true;
  }

  /// Objective probing: bound propagation with the objective row c'x <= U (as for a
  /// cutoff at U) is monotone in U, so the largest U at which it fails bounds every
  /// integer-feasible point from below (obj > U), often far above the LP relaxation: in the
  /// min-max assignment T >= t_ik b_ik, a cap T <= U fixes every b_ik with t_ik > U to 0,
  /// and a subteam's capability row then fails (the LP spreads fractions of far robots
  /// instead). Found by doubling U from the LP bound until propagation holds, then
  /// bisecting (at most `objective_probe_steps` propagations). When the objective is one
  /// column, its bound moves to match and the root LP is re-solved; otherwise the bound is
  /// kept as the root's. Returns the new root objective (engine space), or `lp_bound`.
  double probe_objective(double lp_bound) {
    if (!opt_.propagation || opt_.objective_probe_steps == 0 || int_cols_.empty() ||
        !std::isfinite(lp_bound))
      return lp_bound;
    const Eigen::VectorXd lo0 = lp_.lower().head(n_), hi0 = lp_.upper().head(n_);
    const std::size_t passes = std::max<std::size_t>(opt_.propagation_passes, 10);
    std::size_t steps = 0;
    // A stop ends the search for U early; what was refuted so far stays a valid bound.
    auto holds = [&](double u) {
      if (check_stop()) steps = opt_.objective_probe_steps;
      ++steps;
      Eigen::VectorXd lo = lo0, hi = hi0;
      return propagate_bounds(lo, hi, u, passes);
    };
    if (holds(lp_bound)) {
      return lp_bound;
    }
    double refuted = lp_bound, held = infinity;
    const double limit = std::min(incumbent_, cutoff_);
    for (double width = std::max(1.0, std::abs(lp_bound));
         steps < opt_.objective_probe_steps && std::isfinite(width); width *= 4.0) {
      const double u = std::min(refuted + width, limit);
      if (holds(u)) {
        held = u;
        break;
      }
      refuted = u;
      if (u >= limit) break;
    }
    if (held == infinity) {
      // Propagation fails up to the incumbent (or cutoff): nothing better exists.
      if (refuted >= limit) return std::max(lp_bound, limit);
      held = refuted;  // out of steps: keep what was refuted
    }
    const double resolution = std::max(tolerance(held), 0.01 * objective_step_);
    while (steps < opt_.objective_probe_steps && held - refuted > resolution) {
      const double mid = 0.5 * (refuted + held);
      if (holds(mid))
        held = mid;
      else
        refuted = mid;
    }
    if (!(refuted > lp_bound + tolerance(lp_bound))) return lp_bound;
    // One objective column: obj > refuted is a bound on that column.
    int only = -1;
    for (int j = 0; j < n_; ++j) {
      if (lp_.cost()[j] == 0.0) continue;
      if (only >= 0) return refuted;
      only = j;
    }
    if (only < 0) return refuted;
    const double c = lp_.cost()[only];
    double lo = lo0[only], hi = hi0[only];
    if (c > 0.0)
      lo = std::max(lo, refuted / c);
    else
      hi = std::min(hi, refuted / c);
    if (mdl_.is_integer(static_cast<std::size_t>(only))) {
      lo = std::ceil(lo - opt_.integrality_tolerance);
      hi = std::floor(hi + opt_.integrality_tolerance);
    }
    if (lo > hi) return refuted;
    lp_.set_bounds(only, lo, hi);
    root_lb_[only] = lo;
    root_ub_[only] = hi;
    if (lp_.solve() != lp_outcome::optimal) {
      // Leave the engine as it was; the bound stays valid for the root.
      lp_.set_bounds(only, lo0[only], hi0[only]);
      root_lb_[only] = lo0[only];
      root_ub_[only] = hi0[only];
      (void)lp_.solve();
      return refuted;
    }
    return std::max(refuted, lp_.objective());
  }

  /// Probing on binary columns at the root (Savelsbergh, "Preprocessing and probing
  /// techniques for mixed integer programming problems", ORSA J. Computing 6 (1994)): each
  /// binary y is fixed to 0 and to 1 in turn and the root bounds propagated
  /// (`propagate_bounds`). A side that fails fixes y to the other one (both: the model has
  /// no integer point). Every bound the propagation moves is kept as an implication
  /// "y = s implies x <= v" (or >= v), from which `separate_cuts` makes implied-bound cuts:
  /// x <= u - (u - v) y for s = 1 and x <= v + (u - v) y for s = 0 (u the global bound;
  /// lower bounds alike). On a big-M row x <= M y whose x other rows cap at v < M once y = 1
  /// this is the tighter x <= v y. Work is bounded by `probing_work` row-nonzero visits.
  /// Returns false when the model has no integer point; `fixed` tells whether some column
  /// was fixed (the root LP must then be re-solved).
  bool probe_binaries(bool& fixed_any) {
    implications_.clear();
    fixed_any = false;
    if (!opt_.propagation || opt_.probing_work == 0) return true;
    // Activity arithmetic loses the small terms of a row whose coefficients span many
    // orders (1e16 x + 1e-300 y): bounds inferred there are noise, and cuts made from
    // them cut off optima (MilpBadlyScaledProperty). Such models are not probed.
    std::size_t nnz = 0;
    const auto& rv = lp_.row_values();
    for (int r = 0; r < lp_.rows(); ++r) {
      double big = 0.0, small = infinity;
      for (int q = lp_.row_begin(r); q < lp_.row_end(r); ++q) {
        const double a = std::abs(rv[static_cast<std::size_t>(q)]);
        big = std::max(big, a);
        small = std::min(small, a);
      }
      if (big > probing_max_dynamism * small) return true;
      nnz += static_cast<std::size_t>(lp_.row_end(r) - lp_.row_begin(r));
    }
    constexpr std::size_t passes = 5;
    const std::size_t per_probe = std::max<std::size_t>(1, passes * (nnz + n_));
    std::size_t work = 0;
    Eigen::VectorXd lo, hi;
    for (int y : int_cols_) {
      if (work + 2 * per_probe > opt_.probing_work || check_stop()) break;
      if (lp_.lower()[y] != 0.0 || lp_.upper()[y] != 1.0) continue;
      const Eigen::VectorXd lo0 = lp_.lower().head(n_), hi0 = lp_.upper().head(n_);
      bool side_ok[2] = {false, false};
      for (int side = 0; side < 2; ++side) {
        work += per_probe;
        lo = lo0;
        hi = hi0;
        lo[y] = hi[y] = side;
        side_ok[side] = propagate_bounds(lo, hi, infinity, passes);
        if (!side_ok[side]) continue;
        for (int x = 0; x < n_; ++x) {
          if (x == y || implications_.size() >= max_implications) continue;
          const double scale = 1.0 + std::max(std::isfinite(lo0[x]) ? std::abs(lo0[x]) : 0.0,
                                              std::isfinite(hi0[x]) ? std::abs(hi0[x]) : 0.0);
          if (hi[x] < hi0[x] - 1e-6 * scale && std::isfinite(hi0[x]))
            implications_.push_back({y, x, side == 1, true, hi[x]});
          if (lo[x] > lo0[x] + 1e-6 * scale && std::isfinite(lo0[x]))
            implications_.push_back({y, x, side == 1, false, lo[x]});
        }
      }
      if (!side_ok[0] && !side_ok[1]) return false;
      if (!side_ok[0] || !side_ok[1]) {
        const double v = side_ok[1] ? 1.0 : 0.0;
        lp_.set_bounds(y, v, v);
        root_lb_[y] = root_ub_[y] = v;
        fixed_any = true;
      }
    }
    if (fixed_any) {
      // Implications of a column fixed since are void; the others stay valid.
      std::erase_if(implications_, [&](const implication& im) {
        return lp_.lower()[im.y] == lp_.upper()[im.y];
      });
    }
    return true;
  }

  enum class node_outcome { solved, dropped, interrupted };

  /// Propagates and solves the node whose bounds are in the engine; on success records its
  /// pseudo-cost observation, raises its bound and notifies the observer.
  node_outcome solve_node(bb_node& node, std::size_t open_nodes) {
    if (!propagate(node)) return node_outcome::dropped;
    const lp_outcome o = solve_node_lp();
    ++nodes_;
    if (o == lp_outcome::interrupted) return node_outcome::interrupted;
    if (o != lp_outcome::optimal) return node_outcome::dropped;
    record_pseudo_cost(node);
    node.bound = std::max(node.bound, lp_.objective());
    notify_node(node, open_nodes);
    return node_outcome::solved;
  }

  lp_outcome solve_node_lp() {
    const double limit = std::min(incumbent_, cutoff_);
    lp_.set_cutoff(limit < infinity ? limit + tolerance(limit) : infinity);
    const lp_outcome o = lp_.solve();
    lp_.set_cutoff(infinity);
    return o;
  }

  void record_pseudo_cost(const bb_node& node) {
    if (node.branch_col < 0 || node.branch_frac <= 0.0) return;
    const double gain = lp_.objective() - node.parent_objective;
    pc_.record(node.branch_col, node.branch_up, gain / node.branch_frac);
  }

  // ---- integrality and incumbents ------------------------------------------------------
  [[nodiscard]] double fractionality(double v) const { return std::abs(v - std::round(v)); }

  /// If the engine's solution is integral, offers it as an incumbent. Returns true if so.
  /// A point integral within the tolerance whose rounding violates the model (1.6e-10 for a
  /// column with coefficient 4e10: rounded to 0 the row fails) is not, when some column can
  /// still be branched on where its rounding matters (`strict_integrality_`): the node is
  /// then branched instead of being closed, which made a feasible model "infeasible".
  /// `rejected_integral_` records that the point was rejected.
  bool try_integral(const char* source) {
    const auto& x = lp_.values();
    strict_integrality_ = false;
    inexact_integrality_ = false;
    rejected_integral_ = false;
    for (int j : int_cols_)
      if (fractionality(x[j]) > opt_.integrality_tolerance) return false;
    Eigen::VectorXd xs = x.head(n_);
    bool exact = true;
    for (int j : int_cols_) {
      exact = exact && fractionality(xs[j]) <= exact_integrality;
      xs[j] = std::round(xs[j]);
    }
    if (exact || static_cast<int>(int_cols_.size()) == n_) {
      offer_incumbent(s_.unscale_x(xs), source);
    } else if (auto completed = complete_continuous(s_.unscale_x(xs))) {
      // Integers a hair off (a cut's safety margin, LP tolerances): the LP's continuous
      // values belong to that relaxed point and could score a hair better than any
      // feasible point; the clean-up LP gives the continuous columns for the rounded
      // integers instead. If that point scores worse than the node's bound, the node may
      // hold a better one (another integer point the relaxed vertex sits next to): it is
      // branched on its inexact columns rather than closed (`inexact_integrality_`).
      offer_incumbent(*completed, source);
      const double value = s_.sign * mdl_.objective.dot(*completed);
      if (!last_offer_infeasible_ && value > lp_.objective() + tolerance(value)) {
        for (int j : int_cols_)
          if (fractionality(x[j]) > exact_integrality && branchable(j, x[j])) {
            inexact_integrality_ = true;
            return false;
          }
      }
    } else {
      last_offer_infeasible_ = true;
    }
    if (last_offer_infeasible_) {
      rejected_integral_ = true;
      for (int j : int_cols_)
        if (rounding_matters(j, x[j]) && branchable(j, x[j])) {
          strict_integrality_ = true;
          return false;
        }
    }
    return true;
  }
  /// `try_integral` at a node: when it closes the node on a rejected point, nothing proves
  /// that the node holds no better solution; such nodes are counted and their smallest bound
  /// kept, and `finish` reports `numerical_error` if they could hold a better one.
  bool close_if_integral() {
    const bool closed = try_integral("node");
    if (closed && rejected_integral_) {
      ++unresolved_nodes_;
      unresolved_bound_ = std::min(unresolved_bound_, lp_.objective());
    }
    return closed;
  }
  /// Whether rounding column j from `v` moves some row by more than the feasibility
  /// tolerance: its fractional part times its largest coefficient (in model units; integer
  /// columns are never scaled). Noise of 1e-10 on a column of ordinary coefficients does not.
  [[nodiscard]] bool rounding_matters(int j, double v) const {
    const double f = fractionality(v);
    if (f <= 1e-13) return false;
    const double a = mdl_.matrix.col(j).cwiseAbs().maxCoeff();
    return f * a > 1e-7;
  }
  /// Whether both branches of column j at `v` are within its current bounds.
  [[nodiscard]] bool branchable(int j, double v) const {
    const double lo = lp_.lower()[j], hi = lp_.upper()[j];
    return lo < hi && std::floor(v) >= lo - 1e-9 && std::ceil(v) <= hi + 1e-9;
  }
  /// Whether column j is a branching candidate at value `v` (see `try_integral`).
  [[nodiscard]] bool branch_candidate(int j, double v) const {
    return fractionality(v) > opt_.integrality_tolerance ||
           (strict_integrality_ && rounding_matters(j, v) && branchable(j, v)) ||
           (inexact_integrality_ && fractionality(v) > exact_integrality && branchable(j, v));
  }

  /// An LP point whose integer columns are all within `near_integral_distance` of integers
  /// (cuts lowered by their safety margin leave vertices a hair off the integer values they
  /// pass through) is rounded, and with the integers fixed one LP over the model's own rows
  /// gives the continuous columns: an incumbent that the exact test of `try_integral`
  /// misses. At most `near_integral_attempts` times per solve, since each costs an LP.
  void try_near_integral() {
    if (near_integral_tries_ >= near_integral_attempts || cuts_in_lp_ == 0) return;
    const auto& x = lp_.values();
    for (int j : int_cols_)
      if (fractionality(x[j]) > near_integral_distance) return;
    ++near_integral_tries_;
    Eigen::VectorXd xs = x.head(n_);
    for (int j : int_cols_) xs[j] = std::round(xs[j]);
    const Eigen::VectorXd rounded = s_.unscale_x(xs);
    // The LP's continuous values belong to the relaxed point, feasible only within the
    // acceptance tolerance, and could report an objective a hair better than the optimum:
    // only a pure integer point is offered as rounded.
    if (static_cast<int>(int_cols_.size()) == n_) {
      offer_incumbent(rounded, "near-integral");
      return;
    }
    if (auto completed = complete_continuous(rounded)) offer_incumbent(*completed, "near-integral");
  }

  /// The clean-up LP: with the integer columns fixed at `rounded` (model units), one LP over
  /// the model's own rows (no cuts) gives the best continuous columns; nothing if that LP is
  /// not solved to optimality (the rounded integers admit no feasible point). It runs on an
  /// engine of its own, built once and warm-started from its last basis, so that a clean-up
  /// costs a few dual simplex pivots rather than a solve from scratch.
  [[nodiscard]] std::optional<Eigen::VectorXd> complete_continuous(
      const Eigen::VectorXd& rounded) {
    if (!cleanup_lp_) {
      cleanup_lp_.emplace(s_.a, s_.cost, s_.lower, s_.upper, opt_.lp);
      cleanup_lp_->set_interrupt([this] { return check_stop(); });
    }
    dense_simplex& lp = *cleanup_lp_;
    for (int j : int_cols_) {
      const double v = std::round(rounded[j]);  // integer columns are never scaled
      if (v < s_.lower[j] || v > s_.upper[j]) return std::nullopt;
      lp.set_bounds(j, v, v);
    }
    if (lp.solve() != lp_outcome::optimal) return std::nullopt;
    Eigen::VectorXd completed = s_.unscale_x(lp.values().head(n_));
    for (int j : int_cols_) completed[j] = std::round(rounded[j]);
    return completed;
  }

  /// Accepts a point (in model units) if it is feasible for the original model and better.
  bool offer_incumbent(const Eigen::VectorXd& x, const char* source) {
    const double feas_tol = 1e-6;
    last_offer_infeasible_ = true;
    for (int j = 0; j < n_; ++j) {
      const double scale = 1.0 + std::abs(x[j]);
      if (x[j] < mdl_.col_lower[j] - feas_tol * scale ||
          x[j] > mdl_.col_upper[j] + feas_tol * scale)
        return false;
      if (mdl_.is_integer(static_cast<std::size_t>(j)) && std::abs(x[j] - std::round(x[j])) > 1e-9)
        return false;
    }
    const Eigen::VectorXd act = mdl_.matrix * x;
    bool exact = true;
    for (Eigen::Index i = 0; i < act.size(); ++i) {
      const double scale = 1.0 + std::abs(act[i]);
      const double tol = feas_tol * scale;
      if (act[i] < mdl_.row_lower[i] - tol || act[i] > mdl_.row_upper[i] + tol) return false;
      exact = exact && act[i] >= mdl_.row_lower[i] - exact_feasibility * scale &&
              act[i] <= mdl_.row_upper[i] + exact_feasibility * scale;
    }
    // A point that meets some row only within the loose tolerance (rounded integers next to
    // continuous values of the unrounded LP point) can score a hair better than every
    // feasible point; with continuous columns, the clean-up LP recomputes them for its
    // integers and that point is offered instead.
    if (!exact && static_cast<int>(int_cols_.size()) < n_ && !cleaning_up_) {
      cleaning_up_ = true;
      const auto completed = complete_continuous(x);
      const bool accepted = completed && offer_incumbent(*completed, source);
      cleaning_up_ = false;
      if (!completed) last_offer_infeasible_ = true;
      return accepted;
    }
    last_offer_infeasible_ = false;
    const double value = s_.sign * mdl_.objective.dot(x);
    if (has_incumbent_ && value >= incumbent_ - 1e-12 * std::max(1.0, std::abs(incumbent_)))
      return false;
    if (value >= cutoff_) return false;
    incumbent_ = value;
    incumbent_x_ = x;
    has_incumbent_ = true;
    if constexpr (requires(incumbent_event e) { obs_.on_incumbent(e); }) {
      if (quiet_) return true;
      incumbent_event e{to_model_objective(value), nodes_, source};
      obs_.on_incumbent(e);
    }
    return true;
  }

  /// Rounds the LP point's integer columns and keeps the continuous ones.
  void simple_rounding() {
    Eigen::VectorXd xs = lp_.values().head(n_);
    for (int j : int_cols_) xs[j] = std::round(xs[j]);
    offer_incumbent(s_.unscale_x(xs), "rounding");
  }

  /// RINS, relaxation induced neighbourhood search (Danna, Rothberg & Le Pape, "Exploring
  /// relaxation induced neighborhoods to improve MIP solutions", Math. Program. 102 (2005)):
  /// the integer columns on which the incumbent and the current LP point agree are fixed,
  /// and a sub-search (this branch and bound, without RINS, at most `rins_nodes` nodes)
  /// looks for a better point in the rest, with the incumbent as cutoff. It runs only when
  /// at least `rins_min_fixed` of the integer columns are fixed, and its nodes in all stay
  /// within half the main search's plus `rins_nodes` (a sub-search never costs more than
  /// it can give). A point it finds is offered like any other (checked on the model).
  void rins() {
    if (opt_.rins_frequency == 0 || !has_incumbent_ || int_cols_.empty() || stopped_) return;
    if (rins_nodes_ > nodes_ / 2 + opt_.rins_nodes) return;
    const Eigen::VectorXd lp_x = s_.unscale_x(lp_.values().head(n_));
    model sub = mdl_;
    std::size_t fixed = 0;
    for (int j : int_cols_) {
      const double v = incumbent_x_[j];
      if (std::abs(lp_x[j] - v) <= opt_.integrality_tolerance) {
        sub.col_lower[j] = v;
        sub.col_upper[j] = v;
        ++fixed;
      } else {
        sub.col_lower[j] = std::max(sub.col_lower[j], root_lb_[j]);
        sub.col_upper[j] = std::min(sub.col_upper[j], root_ub_[j]);
      }
    }
    if (fixed == int_cols_.size() ||
        static_cast<double>(fixed) < opt_.rins_min_fixed * static_cast<double>(int_cols_.size()))
      return;
    // The same neighbourhood twice finds nothing new.
    if (fixed == last_rins_fixed_ && incumbent_ == last_rins_incumbent_) return;
    last_rins_fixed_ = fixed;
    last_rins_incumbent_ = incumbent_;
    milp_options o = opt_;
    o.rins_frequency = 0;
    o.cut_rounds = std::min<std::size_t>(o.cut_rounds, 2);
    o.cutoff = to_model_objective(incumbent_ - tolerance(incumbent_));
    // Most integer columns are fixed: presolve drops the rows they settle, so the
    // sub-search's LP is a fraction of this one's, or presolve proves the neighbourhood
    // empty (vpm2's first four: 129 x 182 -> 97 x 122 down to 69 x 80).
    const presolve_result pre = presolve(sub);
    if (pre.status == presolve_status::infeasible) return;
    const bool reduced = pre.status == presolve_status::reduced;
    // The same type as this search (no second instantiation per Stop and Observer; CI's
    // build time did not measurably change with it), with its own node limit and no events.
    branch_and_bound search(reduced ? pre.reduced : sub, o, stop_, obs_);
    search.limit_as_sub_search(opt_.rins_nodes);
    const solve_result r = search.run();
    rins_nodes_ += r.nodes;
    if (!r.has_incumbent) return;
    const Eigen::VectorXd x = reduced ? postsolve(pre, r.x) : r.x;
    if (x.size() == n_) offer_incumbent(x, "rins");
  }

  enum class dive_rule { fractional, coefficient };

  /// Diving (Achterberg, "Constraint Integer Programming", 2007, Sec. 9.1): from the current
  /// LP point, repeatedly bounds one fractional integer column to an integer, propagates
  /// (`propagate_engine`) and re-solves, until the point is integral (offered), the LP is
  /// worse than the incumbent, or a change fails twice. Fractional diving rounds the least
  /// fractional column to its nearest integer; coefficient diving takes the column with the
  /// fewest locks in one direction (rows that the rounding can violate) and rounds it that
  /// way, the least fractional among equals. A change whose propagation or LP fails is
  /// undone and the other direction tried, once per dive (single backtracking). The
  /// engine's state is restored afterwards.
  void dive_heuristic(dive_rule rule) {
    if (int_cols_.empty() || stopped_) return;
    const auto saved = lp_.save_state();
    const std::size_t saved_limit = std::numeric_limits<std::size_t>::max();
    const std::size_t max_depth = int_cols_.size() + 10;
    lp_.set_iteration_limit(std::max<std::size_t>(200, 2 * static_cast<std::size_t>(lp_.rows())));
    // Locks: rows that decreasing (down) or increasing (up) a column can violate.
    std::vector<int> down_locks, up_locks;
    if (rule == dive_rule::coefficient) {
      down_locks.assign(static_cast<std::size_t>(n_), 0);
      up_locks.assign(static_cast<std::size_t>(n_), 0);
      const auto& rc = lp_.row_columns();
      const auto& rv = lp_.row_values();
      for (int r = 0; r < lp_.rows(); ++r) {
        const bool has_lower = std::isfinite(lp_.lower()[n_ + r]);
        const bool has_upper = std::isfinite(lp_.upper()[n_ + r]);
        for (int q = lp_.row_begin(r); q < lp_.row_end(r); ++q) {
          const auto j = static_cast<std::size_t>(rc[static_cast<std::size_t>(q)]);
          const bool positive = rv[static_cast<std::size_t>(q)] > 0.0;
          if (positive ? has_lower : has_upper) ++down_locks[j];
          if (positive ? has_upper : has_lower) ++up_locks[j];
        }
      }
    }
    std::vector<int> changed;
    bool backtracked = false;
    for (std::size_t depth = 0; depth < max_depth; ++depth) {
      const auto& x = lp_.values();
      int best = -1;
      bool best_up = false;
      double best_f = 2.0;
      int best_locks = std::numeric_limits<int>::max();
      for (int j : int_cols_) {
        const double v = x[j];
        const double f = fractionality(v);
        if (f <= opt_.integrality_tolerance) continue;
        if (rule == dive_rule::fractional) {
          if (f < best_f) {
            best_f = f;
            best = j;
            best_up = std::round(v) > v;
          }
          continue;
        }
        const auto u = static_cast<std::size_t>(j);
        const double up_frac = std::ceil(v) - v, down_frac = v - std::floor(v);
        const bool up = up_locks[u] < down_locks[u] ||
                        (up_locks[u] == down_locks[u] && up_frac < down_frac);
        const int locks = up ? up_locks[u] : down_locks[u];
        const double moved = up ? up_frac : down_frac;
        if (locks < best_locks || (locks == best_locks && moved < best_f)) {
          best_locks = locks;
          best_f = moved;
          best = j;
          best_up = up;
        }
      }
      if (best < 0) {
        try_integral("diving");
        break;
      }
      const double v = x[best];
      const Eigen::VectorXd lo_before = lp_.lower().head(n_), hi_before = lp_.upper().head(n_);
      bool ok = false;
      for (int attempt = 0; attempt < 2 && !ok; ++attempt) {
        const bool up = attempt == 0 ? best_up : !best_up;
        const double lo = up ? std::ceil(v) : lo_before[best];
        const double hi = up ? hi_before[best] : std::floor(v);
        if (lo > hi) continue;
        lp_.set_bounds(best, lo, hi);
        changed.clear();
        bool feasible = !opt_.propagation || propagate_engine(changed);
        lp_outcome o = lp_outcome::infeasible;
        if (feasible) {
          o = solve_node_lp();
          feasible = o == lp_outcome::optimal && !prunable(lp_.objective());
        }
        ok = feasible;
        if (ok || o == lp_outcome::interrupted || backtracked) break;
        // Undo every bound this change and its propagation moved, then try the other way.
        for (int j = 0; j < n_; ++j)
          if (lp_.lower()[j] != lo_before[j] || lp_.upper()[j] != hi_before[j])
            lp_.set_bounds(j, lo_before[j], hi_before[j]);
        backtracked = attempt == 0;
      }
      if (!ok) break;
    }
    lp_.set_iteration_limit(saved_limit);
    lp_.restore_state(saved);
  }

  /// Reduced-cost tightening: a nonbasic integer column at a bound with reduced cost d can
  /// move k units only if bound + d * k stays below the incumbent. At the root the result is
  /// global; at a node it is recorded as a change of that node. The base is the engine's LP
  /// objective, never a node bound above it (the root's objective probe): obj >= z_LP + d k
  /// holds for the LP whose reduced costs these are, and does not for a larger base.
  void reduced_cost_tightening(bool global, bb_node* node = nullptr) {
    if (!has_incumbent_ && cutoff_ == infinity) return;
    const double limit = std::min(incumbent_, cutoff_);
    const double node_bound = lp_.objective();
    const double slack = limit - node_bound;
    if (!(slack >= 0.0)) return;
    const auto& d = lp_.reduced_costs();
    const auto& st = lp_.statuses();
    for (int j : int_cols_) {
      const double lo = lp_.lower()[j], hi = lp_.upper()[j];
      if (lo == hi) continue;
      double new_lo = lo, new_hi = hi;
      if (st[j] == var_status::at_lower && d[j] > 1e-9 && std::isfinite(lo)) {
        const double reach = std::floor(slack / d[j] + 1e-9);
        if (lo + reach < hi) new_hi = lo + reach;
      } else if (st[j] == var_status::at_upper && d[j] < -1e-9 && std::isfinite(hi)) {
        const double reach = std::floor(slack / -d[j] + 1e-9);
        if (hi - reach > lo) new_lo = hi - reach;
      } else {
        continue;
      }
      if (new_lo == lo && new_hi == hi) continue;
      lp_.set_bounds(j, new_lo, new_hi);
      if (global) {
        root_lb_[j] = new_lo;
        root_ub_[j] = new_hi;
      } else if (node != nullptr) {
        node->changes.push_back({j, new_lo, new_hi});
        applied_.push_back(j);
      }
    }
  }

  // ---- branching -----------------------------------------------------------------------
  branch_choice select_branch(bb_node& node) {
    branch_choice choice;
    for (int round = 0; round < 4; ++round) {
      const auto& x = lp_.values();
      std::vector<int> cands;
      for (int j : int_cols_)
        if (branch_candidate(j, x[j])) cands.push_back(j);
      if (cands.empty() && !close_if_integral())  // a rejected point: branch on tiny parts
        for (int j : int_cols_)
          if (branch_candidate(j, x[j])) cands.push_back(j);
      if (cands.empty()) {
        choice.resolved_integral = true;
        return choice;
      }
      if (opt_.branching == branching_rule::most_fractional) {
        int best = cands.front();
        for (int j : cands)
          if (fractionality(x[j]) > fractionality(x[best]) + 1e-12) best = j;
        choice.col = best;
        choice.up_first = x[best] - std::floor(x[best]) >= 0.5;
        return choice;
      }
      // Pseudo-cost scores.
      std::vector<std::pair<double, int>> scored;
      scored.reserve(cands.size());
      for (int j : cands) {
        const double f = x[j] - std::floor(x[j]);
        scored.emplace_back(product_score(f * pc_.value(j, false), (1.0 - f) * pc_.value(j, true)),
                            j);
      }
      std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
      });
      int best = scored.front().second;
      double best_score = scored.front().first;
      double best_down = -infinity, best_up = -infinity;
      bool fixed_any = false;
      if (opt_.branching == branching_rule::reliability) {
        const double parent = lp_.objective();
        const auto saved = lp_.save_state();
        std::size_t tried = 0, since_best = 0;
        {
          // Trial solves skip the engine's final re-verification; restored on every exit.
          struct verify_guard {
            dense_simplex& lp;
            explicit verify_guard(dense_simplex& e) : lp(e) { lp.set_verify(false); }
            ~verify_guard() { lp.set_verify(true); }
            verify_guard(const verify_guard&) = delete;
            verify_guard& operator=(const verify_guard&) = delete;
          } guard(lp_);
          best_score = -1.0;
          for (const auto& scored_cand : scored) {
            const double score0 = scored_cand.first;
            const int j = scored_cand.second;  // a plain variable: lambdas below capture it
            if (tried >= opt_.strong_branching_candidates || since_best >= 4) break;
            const bool reliable =
                std::min(pc_.count(j, false), pc_.count(j, true)) >= opt_.reliability_threshold;
            if (reliable) {
              if (score0 > best_score) {
                best_score = score0;
                best = j;
                // Strong-branch bounds belong to the column they were computed for: a
                // reliable column chosen on pseudo-costs has none (keeping the previous
                // best's gave its children a wrong bound and pruned the optimum).
                best_down = -infinity;
                best_up = -infinity;
                since_best = 0;
              } else {
                ++since_best;
              }
              continue;
            }
            ++tried;
            const double v = x[j];
            const double f = v - std::floor(v);
            const double lo = lp_.lower()[j], hi = lp_.upper()[j];
            auto trial = [&](double tlo, double thi, double& obj) {
              lp_.set_bounds(j, tlo, thi);
              lp_.set_iteration_limit(opt_.strong_branching_iterations);
              const lp_outcome o = solve_node_lp();
              lp_.set_iteration_limit(std::numeric_limits<std::size_t>::max());
              obj = lp_.objective();
              if (o == lp_outcome::optimal) try_integral("strong branching");
              lp_.restore_state(saved);
              return o;
            };
            double down_obj = parent, up_obj = parent;
            const lp_outcome od = trial(lo, std::floor(v), down_obj);
            if (od == lp_outcome::interrupted) break;
            const lp_outcome ou = trial(std::ceil(v), hi, up_obj);
            if (ou == lp_outcome::interrupted) break;
            const bool down_dead = od == lp_outcome::infeasible || od == lp_outcome::cutoff ||
                                   (od == lp_outcome::optimal && prunable(down_obj));
            const bool up_dead = ou == lp_outcome::infeasible || ou == lp_outcome::cutoff ||
                                 (ou == lp_outcome::optimal && prunable(up_obj));
            if (od == lp_outcome::optimal || od == lp_outcome::iteration_limit)
              pc_.record(j, false, std::max(down_obj - parent, 0.0) / std::max(f, 1e-9));
            if (ou == lp_outcome::optimal || ou == lp_outcome::iteration_limit)
              pc_.record(j, true, std::max(up_obj - parent, 0.0) / std::max(1.0 - f, 1e-9));
            if (down_dead && up_dead) {
              choice.node_infeasible = true;
              return choice;
            }
            if (down_dead || up_dead) {
              // Fix the column to the surviving side for this node and its subtree.
              const double nlo = down_dead ? std::ceil(v) : lo;
              const double nhi = down_dead ? hi : std::floor(v);
              lp_.set_bounds(j, nlo, nhi);
              node.changes.push_back({j, nlo, nhi});
              applied_.push_back(j);
              fixed_any = true;
              break;
            }
            const double dgain = od == lp_outcome::optimal || od == lp_outcome::iteration_limit
                                     ? down_obj - parent
                                     : 0.0;
            const double ugain = ou == lp_outcome::optimal || ou == lp_outcome::iteration_limit
                                     ? up_obj - parent
                                     : 0.0;
            const double score = product_score(dgain, ugain);
            if (score > best_score) {
              best_score = score;
              best = j;
              best_down = od == lp_outcome::optimal ? down_obj : -infinity;
              best_up = ou == lp_outcome::optimal ? up_obj : -infinity;
              since_best = 0;
            } else {
              ++since_best;
            }
          }
        }                // trial solves end here
        if (stopped_) {  // a trial was interrupted: the node goes back to the queue
          choice.interrupted = true;
          return choice;
        }
        if (fixed_any) {
          const lp_outcome o = solve_node_lp();
          if (o == lp_outcome::interrupted) {
            choice.interrupted = true;
            return choice;
          }
          if (o != lp_outcome::optimal) {
            choice.node_infeasible = true;
            return choice;
          }
          node.bound = std::max(node.bound, lp_.objective());
          if (prunable(node.bound)) {
            choice.node_infeasible = true;
            return choice;
          }
          if (close_if_integral()) {
            choice.resolved_integral = true;
            return choice;
          }
          continue;  // select again on the new LP point
        }
        if (best_score < 0.0) best = scored.front().second;
      }
      choice.col = best;
      choice.down_bound = best_down;
      choice.up_bound = best_up;
      const double f = x[best] - std::floor(x[best]);
      // Dive towards the side with the smaller estimated degradation.
      choice.up_first = (1.0 - f) * pc_.value(best, true) <= f * pc_.value(best, false);
      return choice;
    }
    choice.col = -1;
    return choice;
  }

  // ---- cuts ----------------------------------------------------------------------------
  struct cut_result {
    double objective;
    lp_outcome outcome;  ///< optimal: the engine holds the root LP with the kept cuts
  };

  /// A fresh engine over the model's own rows with the current root bounds.
  void rebuild_engine() {
    lp_ = dense_simplex(s_.a, s_.cost, s_.lower, s_.upper, opt_.lp);
    lp_.set_interrupt([this] { return check_stop(); });
    for (int j = 0; j < n_; ++j) lp_.set_bounds(j, root_lb_[j], root_ub_[j]);
    applied_.clear();
    cuts_in_lp_ = 0;
    root_cuts_ = 0;
  }

  /// The root cut loop. Each round separates Gomory mixed-integer cuts from the tableau rows
  /// of fractional integer columns, and lifted cover and complemented MIR cuts from the
  /// model's rows (detail/cuts.hpp); every cut passes `finish_cut` (dynamism, density,
  /// efficacy). Selection follows Achterberg 2007, Sec. 8.9: by efficacy, skipping a cut
  /// nearly parallel to one already taken this round or in the LP, at most
  /// `max_cuts_per_round` a round.
  ///
  /// The pool is aged as in Achterberg 2007, Sec. 8.9 (there with an age limit; here of
  /// one round): after each round's LP, the cuts that are not binding (basic, with slack)
  /// leave the LP, so `cut_max_rows_factor` bounds the cuts held at once, not those ever
  /// tried, and later rounds still have room where the bound keeps rising.
  ///
  /// Stop rules (so that cuts never cost more than they give): `cut_rounds` rounds; no cut
  /// found; `cut_rounds * max_cuts_per_round` cuts added in all; no room left in the LP; the
  /// bound stalled (see `stalled`).
  cut_result add_root_cuts(double root_obj) {
    const int n = n_;
    double obj = root_obj;
    std::vector<double> history{obj};
    const std::size_t total_limit = opt_.cut_rounds * max_cuts_per_round;
    const std::size_t held_limit = std::max<std::size_t>(
        20, static_cast<std::size_t>(opt_.cut_max_rows_factor * original_rows()));
    // Unit normals of the cuts in the LP, in the order of their rows (row original_rows() + k).
    std::vector<Eigen::VectorXd> directions;
    std::size_t added = 0;
    for (std::size_t round = 0; round < opt_.cut_rounds; ++round) {
      if (check_stop()) break;
      const std::size_t room = std::min({max_cuts_per_round, total_limit - added,
                                         held_limit - std::min(held_limit, directions.size())});
      if (room == 0) break;
      std::vector<cut_candidate> cuts = separate_cuts();
      if (cuts.empty()) break;
      std::stable_sort(
          cuts.begin(), cuts.end(),
          [](const cut_candidate& a, const cut_candidate& b) { return a.efficacy > b.efficacy; });
      std::vector<std::size_t> chosen;
      for (std::size_t k = 0; k < cuts.size() && chosen.size() < room; ++k) {
        const Eigen::VectorXd dir = cuts[k].coef / cuts[k].coef.norm();
        bool parallel = false;
        for (const Eigen::VectorXd& d : directions)
          if (std::abs(d.dot(dir)) > opt_.cut_max_parallelism) {
            parallel = true;
            break;
          }
        if (parallel) continue;
        directions.push_back(dir);
        chosen.push_back(k);
      }
      if (chosen.empty()) break;
      const auto keep = static_cast<Eigen::Index>(chosen.size());
      Eigen::MatrixXd rows(keep, n);
      Eigen::VectorXd lo(keep), hi(keep);
      for (Eigen::Index k = 0; k < keep; ++k) {
        const cut_candidate& c = cuts[chosen[static_cast<std::size_t>(k)]];
        rows.row(k) = c.coef.transpose();
        lo[k] = c.rhs;
        hi[k] = infinity;
        notify_cut(c, round);
      }
      added += chosen.size();
      lp_.add_rows(rows, lo, hi);
      cuts_in_lp_ = directions.size();
      const lp_outcome o = lp_.solve();
      if (o != lp_outcome::optimal) return {obj, o};
      const double new_obj = lp_.objective();
      if (!try_integral("root cuts")) try_near_integral();
      obj = std::max(obj, new_obj);
      history.push_back(obj);
      if (stalled(history)) break;
      if (round + 1 < opt_.cut_rounds) {
        const lp_outcome r = drop_slack_cuts(directions);
        if (r != lp_outcome::optimal) return {obj, r};
      }
    }
    const lp_outcome r = drop_slack_cuts(directions, true);
    if (r != lp_outcome::optimal) return {obj, r};
    return {std::max(obj, lp_.objective()), lp_outcome::optimal};
  }

  /// Removes the cuts that are not binding at the current LP point (basic, with a slack
  /// above 1e-6 relative) and re-solves (the point stays optimal: a basic row with slack
  /// carries no dual). With `all_basic` (after the last round, before branching) the tight
  /// cuts whose slack is basic go too when they are a twentieth of the rows or more: the
  /// basis stays optimal, and every node LP is that much smaller (vpm2: 111 -> 82 cuts,
  /// 17.5k -> 13.7k nodes). `directions` (one per cut row, in row order) shrinks with them.
  lp_outcome drop_slack_cuts(std::vector<Eigen::VectorXd>& directions, bool all_basic = false) {
    const int n = n_;
    std::vector<int> inactive;
    std::vector<char> dropped(directions.size(), 0);
    const auto& x = lp_.values();
    for (int i = original_rows(); i < lp_.rows(); ++i) {
      const int slack = n + i;
      if (lp_.statuses()[static_cast<std::size_t>(slack)] == var_status::basic &&
          (all_basic ||
           x[slack] > lp_.lower()[slack] + 1e-6 * (1.0 + std::abs(lp_.lower()[slack])))) {
        inactive.push_back(i);
        const auto k = static_cast<std::size_t>(i - original_rows());
        if (k < dropped.size()) dropped[k] = 1;
      }
    }
    if (all_basic) {
      // Tight basic cuts carry no dual either, but they may bind again below the root; they
      // go only when they are many (a twentieth of the LP's rows or more: each row costs
      // every pivot of every node LP). On bell5, dropping its 4 of 108 rows tripled the tree.
      std::size_t tight = 0;
      for (int i : inactive) {
        const int slack = n + i;
        if (!(x[slack] > lp_.lower()[slack] + 1e-6 * (1.0 + std::abs(lp_.lower()[slack]))))
          ++tight;
      }
      if (20 * tight < static_cast<std::size_t>(lp_.rows())) {
        std::vector<int> slack_only;
        for (int i : inactive) {
          const int slack = n + i;
          if (x[slack] > lp_.lower()[slack] + 1e-6 * (1.0 + std::abs(lp_.lower()[slack])))
            slack_only.push_back(i);
          else
            dropped[static_cast<std::size_t>(i - original_rows())] = 0;
        }
        inactive = std::move(slack_only);
      }
    }
    if (inactive.empty() || !lp_.remove_rows(inactive)) return lp_outcome::optimal;
    std::vector<Eigen::VectorXd> kept;
    for (std::size_t k = 0; k < directions.size(); ++k)
      if (!dropped[k]) kept.push_back(std::move(directions[k]));
    directions = std::move(kept);
    cuts_in_lp_ = static_cast<std::size_t>(lp_.rows() - original_rows());
    return lp_.solve();
  }

  /// The stall rule of `add_root_cuts` over the bounds after each round (history[0]: before
  /// any cut): the last `cut_stall_rounds` rounds together raised the bound by less than
  /// `cut_stall_fraction` of the gap to the incumbent; without an incumbent, of the whole
  /// gain of the loop so far (a round that adds less than that fraction of what cuts have
  /// already given is not worth its LP), and of 1e-6 max(1, |bound|) at least.
  [[nodiscard]] bool stalled(const std::vector<double>& history) const {
    const std::size_t k = std::max<std::size_t>(1, opt_.cut_stall_rounds);
    const double now = history.back();
    const double floor_ref = 1e-6 * std::max(1.0, std::abs(now));
    const double reference =
        has_incumbent_ ? incumbent_ - now : std::max(now - history.front(), floor_ref);
    if (!(reference > tolerance(now))) return true;  // the gap is closed
    if (history.size() <= k) {
      // Fewer rounds than the window: a round that gained nothing at all still stops.
      return history.back() - history[history.size() - 2] <= 1e-9 * reference;
    }
    return now - history[history.size() - 1 - k] < opt_.cut_stall_fraction * reference;
  }

  /// One round's candidates from every enabled separator (unsorted).
  std::vector<cut_candidate> separate_cuts() {
    const int n = n_;
    std::vector<cut_candidate> cuts;
    const auto& x = lp_.values();
    const cut_context ctx{lp_.lower(), lp_.upper(), x, mdl_.integer, n};
    cut_limits lim;
    lim.min_efficacy = opt_.cut_min_efficacy;
    lim.max_dynamism = opt_.cut_max_dynamism;
    lim.max_nonzeros =
        std::max<std::size_t>(20, static_cast<std::size_t>(opt_.cut_max_density * n));
    if (opt_.gomory_cuts) {
      const auto& st = lp_.statuses();
      const auto& head = lp_.basic_variables();
      Eigen::VectorXd row;
      for (int p = 0; p < lp_.rows(); ++p) {
        const int b = head[static_cast<std::size_t>(p)];
        if (b >= n || !mdl_.is_integer(static_cast<std::size_t>(b))) continue;
        const double f0 = x[b] - std::floor(x[b]);
        if (f0 < 0.005 || f0 > 0.995) continue;
        lp_.tableau_row(p, row);
        if (auto c = gomory_cut(row, f0, st, ctx, lim)) cuts.push_back(std::move(*c));
      }
    }
    if (opt_.cover_cuts || opt_.mir_cuts) {
      const auto& rc = lp_.row_columns();
      const auto& rv = lp_.row_values();
      std::vector<double> negated;
      for (int r = 0; r < original_rows(); ++r) {
        const int begin = lp_.row_begin(r);
        const int count = lp_.row_end(r) - begin;
        const int* cols = rc.data() + begin;
        const double* vals = rv.data() + begin;
        negated.assign(vals, vals + count);
        for (double& v : negated) v = -v;
        const double lower = lp_.lower()[n + r], upper = lp_.upper()[n + r];
        for (int side = 0; side < 2; ++side) {
          const double bound = side == 0 ? upper : lower;
          if (!std::isfinite(bound)) continue;
          const cut_row one{cols, side == 0 ? vals : negated.data(), count,
                            side == 0 ? upper : -lower};
          if (opt_.cover_cuts)
            if (auto c = knapsack_cover(one, ctx, lim)) cuts.push_back(std::move(*c));
          if (opt_.mir_cuts)
            if (auto c = complemented_mir(one, ctx, lim)) cuts.push_back(std::move(*c));
        }
      }
    }
    if (opt_.aggregated_mir_cuts) separate_aggregated_mir(ctx, lim, cuts);
    if (!implications_.empty()) separate_implied_bounds(ctx, lim, cuts);
    return cuts;
  }

  /// Implied-bound cuts from the implications of `probe_binaries`, when the LP point
  /// violates them by more than 1e-6 (see there for their form). Only the
  /// `max_cuts_per_round` most efficacious become dense candidates (a round takes no more).
  void separate_implied_bounds(const cut_context& ctx, const cut_limits& lim,
                               std::vector<cut_candidate>& cuts) const {
    const auto& x = ctx.x;
    struct violated {
      double efficacy;
      int x, y;
      double coef_x, coef_y, rhs;
    };
    std::vector<violated> found;
    for (const implication& im : implications_) {
      const double l = ctx.lower[im.x], u = ctx.upper[im.x];
      if (ctx.lower[im.y] == ctx.upper[im.y]) continue;
      // coef_x x + coef_y y >= rhs
      double coef_x = 0.0, coef_y = 0.0, rhs = 0.0;
      if (im.upper) {
        if (!std::isfinite(u) || !(im.value < u)) continue;
        coef_x = -1.0;
        coef_y = im.when_one ? -(u - im.value) : (u - im.value);
        rhs = im.when_one ? -u : -im.value;
      } else {
        if (!std::isfinite(l) || !(im.value > l)) continue;
        coef_x = 1.0;
        coef_y = im.when_one ? -(im.value - l) : (im.value - l);
        rhs = im.when_one ? l : im.value;
      }
      const double violation = rhs - coef_x * x[im.x] - coef_y * x[im.y];
      if (!(violation > 1e-6 * (1.0 + std::abs(rhs)))) continue;
      found.push_back({violation / std::hypot(coef_x, coef_y), im.x, im.y, coef_x, coef_y, rhs});
    }
    const std::size_t keep = std::min(found.size(), max_cuts_per_round);
    std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(keep),
                      found.end(), [](const violated& a, const violated& b) {
                        return a.efficacy > b.efficacy;
                      });
    for (std::size_t k = 0; k < keep; ++k) {
      const violated& v = found[k];
      Eigen::VectorXd coef = Eigen::VectorXd::Zero(ctx.n);
      coef[v.x] = v.coef_x;
      coef[v.y] = v.coef_y;
      if (auto c = finish_cut(std::move(coef), v.rhs, ctx, lim, "implied_bound"))
        cuts.push_back(std::move(*c));
    }
  }

  /// Aggregated c-MIR cuts (detail/cuts.hpp, `aggregated_mir`) from start rows that have a
  /// fractional integer column or a continuous column strictly inside its bounds, at most
  /// `start_limit` row sides a round, so that separation stays cheap next to the LP.
  void separate_aggregated_mir(const cut_context& ctx, const cut_limits& lim,
                               std::vector<cut_candidate>& cuts) const {
    constexpr std::size_t start_limit = 500;
    const int n = n_, m = original_rows();
    std::vector<int> begin(static_cast<std::size_t>(m) + 1);
    std::vector<double> lower(static_cast<std::size_t>(m)), upper(static_cast<std::size_t>(m));
    for (int r = 0; r < m; ++r) {
      begin[static_cast<std::size_t>(r)] = lp_.row_begin(r);
      begin[static_cast<std::size_t>(r) + 1] = lp_.row_end(r);
      lower[static_cast<std::size_t>(r)] = lp_.lower()[n + r];
      upper[static_cast<std::size_t>(r)] = lp_.upper()[n + r];
    }
    const aggregation_rows rows =
        make_aggregation_rows(lp_.row_columns().data(), lp_.row_values().data(),
                              std::move(begin), std::move(lower), std::move(upper), ctx);
    std::size_t starts = 0;
    for (int r = 0; r < m && starts < start_limit; ++r) {
      bool interesting = false;
      const auto ru = static_cast<std::size_t>(r);
      for (int q = rows.begin[ru]; q < rows.begin[ru + 1] && !interesting; ++q) {
        const int j = rows.cols[q];
        const double xj = ctx.x[j], lo = ctx.lower[j], hi = ctx.upper[j];
        if (ctx.is_integer(j)) {
          const double f = xj - std::floor(xj);
          interesting = f > 0.005 && f < 0.995;
        } else {
          interesting = xj - lo > 1e-6 && hi - xj > 1e-6;
        }
      }
      if (!interesting) continue;
      for (int side = 0; side < 2 && starts < start_limit; ++side) {
        if (!std::isfinite(side == 0 ? rows.upper[ru] : rows.lower[ru])) continue;
        ++starts;
        if (auto c = aggregated_mir(rows, r, side == 0, ctx, lim, opt_.mir_max_aggregations,
                                    opt_.mir_cuts))
          cuts.push_back(std::move(*c));
      }
    }
  }

  /// Reports a cut in the model's units: the engine's column j is x_j / col_j.
  void notify_cut(const cut_candidate& c, std::size_t round) {
    if constexpr (requires(cut_event e) { obs_.on_cut(e); }) {
      if (quiet_) return;
      std::vector<double> coef(static_cast<std::size_t>(n_));
      for (int j = 0; j < n_; ++j)
        coef[static_cast<std::size_t>(j)] = c.coef[j] / s_.factors.col[j];
      const cut_event e{std::span<const double>(coef), c.rhs, c.separator, round};
      obs_.on_cut(e);
    }
  }

  [[nodiscard]] int original_rows() const { return s_.m; }

  /// The Gomory mixed-integer cut of one tableau row x_b + sum g_j t_j = x_b* (t_j >= 0 the
  /// distance of nonbasic j from its bound), expressed over the structural columns.
  std::optional<cut_candidate> gomory_cut(const Eigen::VectorXd& row, double f0,
                                          const basis_statuses& st, const cut_context& ctx,
                                          const cut_limits& lim) const {
    const int n = n_;
    const int total = n + lp_.rows();
    Eigen::VectorXd coef = Eigen::VectorXd::Zero(n);
    double rhs = 1.0;  // sum pi_j t_j >= 1
    for (int j = 0; j < total; ++j) {
      if (st[static_cast<std::size_t>(j)] == var_status::basic) continue;
      const double a = row[j];
      if (std::abs(a) < 1e-12) continue;
      const var_status s = st[static_cast<std::size_t>(j)];
      if (s == var_status::at_zero) return std::nullopt;
      const double lo = lp_.lower()[j], hi = lp_.upper()[j];
      if (lo == hi) continue;  // fixed: t_j = 0
      const bool at_upper = s == var_status::at_upper;
      const double g = at_upper ? -a : a;
      const bool integral = j < n && mdl_.is_integer(static_cast<std::size_t>(j));
      double pi;
      if (integral) {
        const double fj = g - std::floor(g);
        pi = fj <= f0 ? fj / f0 : (1.0 - fj) / (1.0 - f0);
      } else {
        pi = g > 0.0 ? g / f0 : -g / (1.0 - f0);
      }
      if (pi == 0.0) continue;
      // t_j = x_j - lo (at lower) or hi - x_j (at upper); logicals are rows of A x.
      const double sgn = at_upper ? -1.0 : 1.0;
      const double bound = at_upper ? hi : lo;
      rhs += pi * sgn * bound;
      if (j < n) {
        coef[j] += pi * sgn;
      } else {
        coef += (pi * sgn) * lp_.a().row(j - n).transpose();
      }
    }
    return finish_cut(std::move(coef), rhs, ctx, lim, "gomory");
  }

  // ---- result --------------------------------------------------------------------------
  /// Incumbents from heuristics keep the continuous values of an LP point, feasible only up
  /// to the acceptance tolerance. With the integers fixed, one LP gives the exact best
  /// continuous completion (a vertex), so reported objectives carry no tolerance noise.
  void polish_incumbent() {
    if (static_cast<int>(int_cols_.size()) == n_) return;
    model fixed = mdl_;
    for (int j : int_cols_) {
      fixed.col_lower[j] = incumbent_x_[j];
      fixed.col_upper[j] = incumbent_x_[j];
    }
    fixed.integer.clear();
    const solve_result lp = solve_lp(fixed, opt_.lp);
    if (lp.status != hulk::status::optimal) return;
    const double value = s_.sign * mdl_.objective.dot(lp.x);
    if (value > incumbent_ + 1e-6 * std::max(1.0, std::abs(incumbent_))) return;
    incumbent_x_ = lp.x;
    for (int j : int_cols_) incumbent_x_[j] = std::round(incumbent_x_[j]);
    incumbent_ = std::min(incumbent_, value);
  }

  solve_result finish(hulk::status st) {
    if (unresolved_nodes_ > 0 && (st == hulk::status::optimal || st == hulk::status::infeasible) &&
        (!has_incumbent_ || unresolved_bound_ < incumbent_ - tolerance(incumbent_))) {
      st = hulk::status::numerical_error;
      message_ = std::to_string(unresolved_nodes_) +
                 " node(s) closed on an LP point that is integral within the tolerance but "
                 "violates the model once rounded; nothing is proven about them";
    }
    solve_result r;
    r.status = st;
    r.message = message_;
    r.nodes = nodes_;
    r.root_cuts = root_cuts_;
    r.iterations = lp_.iterations();
    if (has_incumbent_) {
      polish_incumbent();
      r.has_incumbent = true;
      r.x = incumbent_x_;
      r.row_activity = mdl_.matrix * r.x;
      r.objective = mdl_.evaluate(r.x);
    }
    double bound = final_bound_;
    if (st == hulk::status::optimal) bound = incumbent_;
    if (st == hulk::status::infeasible) bound = infinity;
    r.bound = std::isfinite(bound) ? to_model_objective(bound) : s_.sign * bound;
    if (r.has_incumbent)
      r.gap = std::isfinite(r.bound)
                  ? std::abs(r.objective - r.bound) / std::max(1.0, std::abs(r.objective))
                  : infinity;
    else if (st != hulk::status::infeasible)
      r.gap = infinity;  // stopped before any incumbent: nothing bounds the gap
    return r;
  }

  const model& mdl_;
  const milp_options& opt_;
  const Stop& stop_;
  Observer& obs_;
  scaled_model s_;
  dense_simplex lp_;
  std::optional<dense_simplex> cleanup_lp_;  ///< See `complete_continuous`
  pseudo_costs pc_;
  int n_ = 0;
  std::vector<int> int_cols_;
  /// "Binary y = when_one implies x <= value (upper) or x >= value", from `probe_binaries`.
  struct implication {
    int y, x;
    bool when_one, upper;
    double value;
  };
  std::vector<implication> implications_;
  static constexpr std::size_t max_implications = 100000;
  static constexpr double probing_max_dynamism = 1e7;
  std::vector<int> applied_;
  std::vector<std::uint32_t> target_stamp_;
  std::uint32_t stamp_ = 0;
  Eigen::VectorXd target_lo_, target_hi_;
  Eigen::VectorXd root_lb_, root_ub_;
  double objective_step_ = 0.0;  ///< See `detect_objective_step`; 0: none.
  double cutoff_ = infinity;
  bool last_offer_infeasible_ = false;  ///< The last offered point failed the model's rows/bounds
  bool strict_integrality_ = false;     ///< See `try_integral`
  bool inexact_integrality_ = false;    ///< See `try_integral`
  bool cleaning_up_ = false;            ///< In `offer_incumbent`'s clean-up offer
  std::size_t root_cuts_ = 0;           ///< Cuts in the root LP after the cut loop
  std::size_t dives_ = 0;  ///< Tree dives so far (their rules take turns)
  std::size_t rins_nodes_ = 0;          ///< Nodes of all RINS sub-searches (`rins`)
  std::size_t node_cap_ = std::numeric_limits<std::size_t>::max();  ///< See `limit_as_sub_search`
  bool quiet_ = false;                                              ///< See `limit_as_sub_search`
  std::size_t rins_interval_ = 0;  ///< Nodes between tree RINS calls (set in run)
  std::size_t next_rins_ = 0;      ///< Node count of the next tree RINS call
  std::size_t last_rins_fixed_ = 0;     ///< Columns fixed by the last RINS call
  double last_rins_incumbent_ = infinity;
  bool rejected_integral_ = false;      ///< See `try_integral`
  std::size_t unresolved_nodes_ = 0;    ///< See `close_if_integral`
  double unresolved_bound_ = infinity;
  double incumbent_ = infinity;
  Eigen::VectorXd incumbent_x_;
  bool has_incumbent_ = false;
  std::size_t nodes_ = 0;
  std::size_t near_integral_tries_ = 0;
  std::size_t cuts_in_lp_ = 0;  ///< Cut rows added to the engine (root cut loop).
  bool stopped_ = false;
  double final_bound_ = -infinity;
  std::string message_;
  hulk::status stop_status_ = hulk::status::interrupted;
};

}  // namespace detail

}  // namespace hulk::milp
