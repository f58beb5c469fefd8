#pragma once
/// @file
/// The vocabulary of the assignment level (paper, Sec. III-A.2 and III-A.3, Alg. 1), as plain
/// data: what Alg. 1 is given (an `assignment_problem`: the clock, the task graph's tasks
/// with their states, the fleet, the agents that are out, the subteams that exist already,
/// the duration function and the navigation model), its options, and what it returns (the
/// assignment nu with its estimated schedule, and after formation the subteams with their
/// members and each agent's task plan, eq. 10).
///
/// Unavailable agents, one notion for search and formation: an agent is *usable* when it
/// is not listed in `unavailable` (failed, or reserved by the caller) and its availability
/// time is finite. Unusable agents are invisible to Alg. 1: they are not counted in eq. 7,
/// not in the progress term's N, never gathered and never recruited. An agent whose
/// travel time to a region is infinite is not counted for that region.
///
/// Existing subteams (Alg. 1: "the assignment of executing tasks remains unchanged"): a
/// subteam formed by an earlier plan that executes a task keeps its identity (`team_id`),
/// its members and that task. The search may append pending tasks to it (a fixed prefix it
/// extends); its members then stay with it (pinned), count toward its capacity in eq. 7,
/// and more agents may be recruited into it. A subteam that receives nothing is dissolved
/// when its task ends: its members return to the pool from their expected release. No
/// agent is ever taken off an executing task: a member of an existing subteam is available
/// at max(its own `available_time`, the executing task's expected end) and, when its own
/// availability is earlier than that end, at that task's region.

#include <Eigen/Core>

#include <concepts>
#include <cstddef>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "hulk/assign/estimate.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/mission_poset.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/team/types.hpp"

namespace hulk::assign {

/// Where a task stands when the search runs (the task graph's states). Only pending and
/// executing tasks matter; finished, failed and cancelled ones constrain nothing.
using task_state = hulk::task::task_state;

/// One task of the task graph as the search consumes it.
template <class T>
struct task_entry {
  task_id id{};
  const T* task = nullptr;  ///< Never null for pending and executing tasks.
  task_state state = task_state::pending;
  /// Executing tasks: when they are expected to be done (required, finite; an estimate in
  /// the past means "any moment now" and is read as `now`). Ignored otherwise.
  time_point expected_end = infinity;
  std::vector<task_id> before{};  ///< Tasks that must finish before this one starts.
  int together_group = -1;        ///< Pending tasks with the same group id start together.
};

/// A subteam formed by an earlier plan, executing a task (see the file comment).
struct active_subteam {
  team_id id{};
  std::vector<agent_id> members{};  ///< Its members; unavailable ones are dropped.
  task_id executing{};              ///< The executing entry it works on.
};

/// Everything Alg. 1 is given, as a non-owning view (the spans must outlive the call); the
/// duration function and the navigation model are held by value. Validated once by the
/// problem builder (detail/problem.hpp), with an exception naming the bad field.
template <class T, class A, class F = saturating_duration, class Nav = straight_line_navigation>
struct assignment_problem {
  using task_type = T;
  using agent_type = A;
  using duration_function = F;
  using navigation_model = Nav;

  time_point now = 0.0;
  std::size_t num_actions = 0;  ///< Size of the action table (capability indices below it)
  std::span<const task_entry<T>> tasks{};
  std::span<const A> agents{};
  std::span<const agent_id> unavailable{};     ///< Failed or reserved agents
  std::span<const active_subteam> subteams{};  ///< Existing subteams
  /// Ids of new subteams are first_new_team, first_new_team + 1, ...; every existing
  /// subteam's id must be below it (one id authority: the caller's counter).
  team_id first_new_team{0u};
  F eta{};    ///< eta, for tasks without their own duration function (eq. 1)
  Nav nav{};  ///< T_nav of eqs. (8) and (9)
};

/// Search options (Alg. 1 and the paper's baselines V and VI as parameters).
struct search_options {
  std::size_t horizon = 6;  ///< H (paper, Sec. V): pending tasks to assign
  /// Largest number of subteams K that receive tasks; 0 means H (Alg. 1: K in 1..H).
  std::size_t max_subteams = 0;
  /// At most this many new tasks per subteam; 0 = no limit, 1 = the Greedy baseline (VI).
  std::size_t max_tasks_per_subteam = 0;
  /// Assign every known pending task (the Inf-H baseline, V).
  bool infinite_horizon = false;
  /// Leaves kept in order of quality (`assignment_result::ranked`).
  std::size_t keep_best = 3;
  /// Prune per number of subteams, so that `best_per_k` is exact for every K (Alg. 1's
  /// literal loop); otherwise only the overall best is exact (same answer, faster).
  bool exact_per_k = false;
  /// m/s, the travel of a subteam between task regions with a speed-only navigation model:
  /// the lower of this and the slowest usable agent's speed. With an agent-aware model a
  /// subteam travels as the slowest usable agent does.
  double nominal_speed = 1.5;
  /// The reading of capacities the search assumes; `plan` sets it from its formation
  /// options so that the estimate, the formability test and formation agree.
  team::formation_semantics semantics = team::formation_semantics::covering;
  estimate_options estimate{};
};

/// Options of `plan` (Alg. 1 end to end).
struct plan_options {
  search_options search{};
  team::formation_options formation{};
};

/// One subteam C_k of an assignment (eq. 4) with its estimated schedule.
struct planned_subteam {
  /// The existing subteam's id; for a new subteam, invalid in a search result and the
  /// allocated id (`first_new_team` + j) in a plan.
  team_id id{};
  bool existing = false;
  std::vector<task_id>
      tasks{};                 ///< The new sequence w_k^1 .. w_k^{L_k} (executing prefix excluded)
  capacity_vector capacity{};  ///< m_k (eq. 6) over the new tasks
  std::vector<time_point> start{};  ///< Estimated start of each task
  std::vector<time_point> end{};    ///< Estimated end t_e of each task
};

struct assignment {
  std::vector<planned_subteam> subteams{};
  double xi = infinity;        ///< eq. (8)
  double makespan = infinity;  ///< max_k t_e(w_k^{L_k})
  double progress = 0.0;       ///< eta(nu)
  [[nodiscard]] std::size_t num_tasks() const {
    std::size_t n = 0;
    for (const auto& s : subteams) n += s.tasks.size();
    return n;
  }
};

struct search_statistics {
  std::size_t nodes_expanded = 0;
  std::size_t nodes_generated = 0;
  std::size_t nodes_pruned = 0;
  std::size_t leaves = 0;
  std::size_t formability_checks = 0;  ///< Nodes whose formability was decided (not cached)
  std::size_t unformable = 0;          ///< Nodes cut because no formation exists
  duration time_s = 0.0;
};

/// Result of the search. `status`: optimal (the tree was searched), a limit status (the
/// incumbent, if any, is returned, not proven best), infeasible (no formable assignment of
/// any pending task exists). Malformed input throws instead.
struct [[nodiscard]] assignment_result {
  hulk::status status = hulk::status::infeasible;
  assignment best{};
  std::vector<assignment> ranked{};  ///< Best first, up to `keep_best`.
  /// For K = 1..max_subteams: xi of the best leaf with exactly K subteams receiving tasks
  /// (infinity if none). Exact for every K only with `exact_per_k`.
  std::vector<double> best_per_k{};
  /// Pending tasks no formable assignment can hold within the fleet (more than the usable
  /// agents can cover, or after such a task), by increasing id.
  std::vector<task_id> unassignable{};
  search_statistics stats{};
};

/// eq. (10): the timed sequence of (region, task) an agent follows.
template <class P = Eigen::Vector2d>
struct task_plan {
  agent_id agent{};
  team_id subteam{};
  std::vector<task_id> tasks{};  ///< w_k^1 .. w_k^{L_k}
  std::vector<P> regions{};      ///< centres of S_k^1 .. S_k^{L_k}
};

/// A subteam of the plan: its schedule and its members.
template <class P = Eigen::Vector2d>
struct formed_subteam {
  planned_subteam schedule{};
  std::vector<P> regions{};             ///< Centres of its tasks' regions, in order
  std::vector<team::member> members{};  ///< By increasing agent row
  time_point gathered = 0.0;            ///< Latest start t_ik of its required members
};

struct [[nodiscard]] plan_statistics {
  search_statistics search{};
  std::size_t formation_milp_solves = 0;
  duration search_time_s = 0.0;     ///< Wall clock of the search (problem building included)
  duration formation_time_s = 0.0;  ///< Wall clock of the final formation
};

/// Alg. 1's answer. `status`: the search's (optimal, or a limit status with its incumbent)
/// when a formable assignment was found and formed; infeasible when nothing pending can be
/// assigned (see `unassignable`); optimal with no subteams when nothing is pending.
template <class P = Eigen::Vector2d>
struct [[nodiscard]] plan_result {
  hulk::status status = hulk::status::infeasible;
  std::vector<formed_subteam<P>> subteams{};  ///< Existing ones first, in the problem's order
  std::vector<task_plan<P>> plans{};          ///< One per member, by agent id
  assignment chosen{};                        ///< The assignment formed (search order)
  team::formation_result formation{};         ///< The formation of `chosen`
  std::vector<task_id> unassignable{};
  std::vector<double> best_per_k{};
  plan_statistics stats{};
  std::string message{};
};

/// Events reported to the observer.
struct node_expanded_event {
  std::size_t depth;
  double lower_bound;
};
struct node_pruned_event {
  std::size_t depth;
  double lower_bound;
  double incumbent;
};
struct incumbent_event {
  double xi;
  std::size_t subteams;
  std::size_t nodes_expanded;
};

namespace detail {
template <class O, class E>
concept calls_node_expanded = requires(O& o, const E& e) {
  o.on_node_expanded(e);
};
template <class O>
concept names_node_expanded = requires {
  &O::on_node_expanded;
};
template <class O, class E>
concept calls_node_pruned = requires(O& o, const E& e) {
  o.on_node_pruned(e);
};
template <class O>
concept names_node_pruned = requires {
  &O::on_node_pruned;
};
template <class O, class E>
concept calls_incumbent = requires(O& o, const E& e) {
  o.on_incumbent(e);
};
template <class O>
concept names_incumbent = requires {
  &O::on_incumbent;
};
}  // namespace detail

/// An observer of the assignment search (Boost.Graph-style visitor).
///
/// *Syntactic*: `hulk::null_observer`, or a type declaring at least one of
/// `on_node_expanded(const node_expanded_event&)`, `on_node_pruned(const node_pruned_event&)`,
/// `on_incumbent(const incumbent_event&)`, and every one of these names it declares takes its
/// event. So a misspelt hook (an observer with no known hook) or a hook with the wrong
/// parameter is a compile error instead of an observer that silently sees nothing.
/// *Semantic*: hooks may record but must not throw.
/// *Models*: `null_observer`; tests/unit/assign's counting observers.
template <class O>
concept SearchObserver = std::same_as<std::remove_cvref_t<O>, null_observer> ||
    ((!detail::names_node_expanded<O> || detail::calls_node_expanded<O, node_expanded_event>)&&(
        !detail::names_node_pruned<O> ||
        detail::calls_node_pruned<
            O, node_pruned_event>)&&(!detail::names_incumbent<O> ||
                                     detail::calls_incumbent<
                                         O, incumbent_event>)&&(detail::
                                                                    calls_node_expanded<
                                                                        O, node_expanded_event> ||
                                                                detail::calls_node_pruned<
                                                                    O, node_pruned_event> ||
                                                                detail::calls_incumbent<
                                                                    O, incumbent_event>));

}  // namespace hulk::assign
