#pragma once
/// @file
/// Receding-horizon branch-and-bound task assignment (paper, Sec. III-A.2, Alg. 1, eqs. 4-8).
///
/// A node nu = {C_k} gives each subteam k a sequence of tasks and a capacity vector m_k
/// (eq. 4). Expanding a node appends one ready pending task (every `before` predecessor
/// finished, executing, or already in nu) to one subteam, existing or new, or opens a new
/// subteam for it; a `together` group is placed as one unit, each member in a different
/// subteam, all starting at the same time. Existing subteams (assign/types.hpp) are fixed
/// prefixes the search may extend. The capacity update is eq. (6), m_k^a = max n_j over the
/// sequence (an extended existing subteam also holds its members); a node that breaks the
/// fleet bound eq. (7), sum_k m_k^a <= #usable agents capable of a, is not generated, nor
/// one that no subteam formation can serve (detail/formability.hpp: the exact test behind
/// eq. 7, which is only necessary once agents are multi-capable or cannot reach a region).
///
/// Times (eq. 8 with the task's own duration included):
///   t_e(w_k^l) = max(t_e(w_k^{l-1}) + T_nav(S_k^{l-1}, S_k^l), max_{pred} t_e(pred),
///                    ready time) + D(w_k^l, m_k),
/// where D is the estimated duration for the subteam's capacity (estimate.hpp), a new
/// subteam's first task starts once its m_k members can gather there (for each action a,
/// the m_k^a-th earliest arrival among capable usable agents, eq. 9, `hulk::arrival_time`
/// evaluated once in detail/problem.hpp), an existing subteam's first new task once its
/// executing task has ended and it has travelled there (and any recruits gathered), and
/// predecessors that are executing contribute their expected end.
///
/// Quality: xi(nu) = max_k t_e(w_k^{L_k}) + eta(nu), lower is better. The progress term
/// eta(nu) is our choice (the paper leaves it open): the agent-seconds of pending work that
/// nu leaves unassigned, divided by the number N of usable agents, i.e. the time the whole
/// fleet would still need for that work if it were perfectly parallel. With it, xi
/// estimates the completion time of all known work, and among assignments with equal
/// makespan the one that takes on more work wins.
///
/// Leaves are the nodes with H_eff = min(H, assignable pending tasks) tasks; if the fleet
/// bound or formability blocks every node before that depth, the deepest nodes reached are
/// the leaves. The search is exact: depth-first with the children ordered by their bounds,
/// generating each node once (a canonical insertion order: a node's parent is the node
/// without its highest-ranked removable task, so new subteams that hold the same tasks in
/// another labelling are never explored twice), and pruning a node when an admissible lower
/// bound on the xi of every leaf below it cannot beat the incumbent. The bound re-times the
/// node with the most capacity each subteam could still reach (durations only shrink with
/// capacity, gathering only grows), and adds, for the r tasks still to place, the r-th
/// smallest standalone earliest end and the r largest works. Alg. 1's loop over K is folded
/// into the same search: the best leaf for each exact number K of subteams receiving tasks
/// is recorded, and the answer is the best over K.

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "hulk/assign/detail/problem.hpp"
#include "hulk/assign/detail/searcher.hpp"
#include "hulk/assign/estimate.hpp"
#include "hulk/assign/types.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/concepts.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::assign {

namespace detail {

/// The search on a built problem (shared by `assign_tasks` and `plan`).
template <class P, StopCondition Stop, class Observer>
[[nodiscard]] assignment_result run_search(const search_problem<P>& p, const search_options& opt,
                                           const Stop& stop, Observer& obs) {
  stopwatch watch;
  const std::size_t horizon = opt.infinite_horizon ? p.tasks.size() : opt.horizon;
  std::size_t max_k = opt.max_subteams == 0 ? horizon : opt.max_subteams;
  if (opt.infinite_horizon && opt.max_subteams == 0) max_k = p.tasks.size();
  std::size_t target = std::min(horizon, p.tasks.size());
  assignment_result result;
  if (target == 0 || max_k == 0) {
    result.status = p.tasks.empty() && p.unassignable.empty() ? hulk::status::optimal
                                                              : hulk::status::infeasible;
    result.best.progress = p.pending_work / p.fleet_size;
    result.best.makespan = 0.0;
    result.best.xi = result.best.progress;
    result.unassignable = p.unassignable;
    result.best_per_k.assign(max_k, infinity);
    return result;
  }
  // Depth H_eff; if eq. (7) or formability blocks every node above some depth, the deepest
  // nodes reached are the leaves (and if none of them can ever start, the next shallower).
  search_statistics total;
  for (;;) {
    searcher<P> s(p, opt);
    result = s.run(target, max_k, stop, obs);
    total.nodes_expanded += result.stats.nodes_expanded;
    total.nodes_generated += result.stats.nodes_generated;
    total.nodes_pruned += result.stats.nodes_pruned;
    total.leaves += result.stats.leaves;
    total.formability_checks += result.stats.formability_checks;
    total.unformable += result.stats.unformable;
    if (!result.ranked.empty() || is_limit(result.status) || s.deepest() == 0) break;
    // Leaves at the target depth were all blocked (or could never start): go shallower.
    target = std::min(s.deepest(), target - 1);
    if (target == 0) break;
  }
  result.stats = total;
  result.stats.time_s = watch.elapsed();
  result.unassignable = p.unassignable;
  return result;
}

}  // namespace detail

/// Alg. 1, task assignment part: the best formable assignment of the next H pending tasks
/// to at most K subteams (existing ones extended, new ones opened). Throws
/// `hulk::invalid_argument` or `hulk::graph_error` for a malformed problem
/// (detail/problem.hpp). `stop` makes the search anytime (a limit status with the
/// incumbent); `observer` sees `node_expanded_event`, `node_pruned_event` and
/// `incumbent_event` (see `SearchObserver`).
template <Task T, Agent A, DurationFunction F, class Nav, StopCondition Stop = never_stop,
          class Observer = null_observer>
requires NavigationModel<Nav, A>
[[nodiscard]] assignment_result assign_tasks(const assignment_problem<T, A, F, Nav>& problem,
                                             const search_options& opt = {}, const Stop& stop = {},
                                             Observer&& observer = {}) {
  static_assert(
      SearchObserver<std::remove_cvref_t<Observer>>,
      "hulk::assign: the observer declares no known hook (on_node_expanded, on_node_pruned, "
      "on_incumbent), or one with the wrong parameter type; a misspelt hook would never be called");
  stopwatch watch;
  const auto p = detail::make_search_problem(problem, opt);
  assignment_result r = detail::run_search(p, opt, stop, observer);
  r.stats.time_s = watch.elapsed();
  return r;
}

}  // namespace hulk::assign
