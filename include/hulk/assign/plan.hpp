#pragma once
/// @file
/// Alg. 1 of the paper end to end: the receding-horizon task assignment (search.hpp) over
/// formable assignments only, subteam formation (team/formation.hpp, Sec. III-A.3) of the
/// best one, new subteam ids, and each member's task plan xi_i (eq. 10).
///
/// The search and the formation read one problem: the same usable fleet, the same eq. (9)
/// arrivals (detail/problem.hpp), the same reading of capacities (`formation_options::
/// semantics`, copied into the search's options), and the search only returns assignments
/// a formation exists for. So `plan` is infeasible exactly when no assignment of any pending
/// task within the horizon can be formed.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <map>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/assign/detail/problem.hpp"
#include "hulk/assign/search.hpp"
#include "hulk/assign/types.hpp"
#include "hulk/core/concepts.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/team/formation.hpp"

namespace hulk::assign {

namespace detail {

/// The formation input of assignment `a` over the usable fleet of `p`: t_ik is the arrival
/// at k's first new task (eq. 9, the search's own matrix); existing subteams pin their
/// members.
template <class P>
[[nodiscard]] team::formation_input formation_of(const search_problem<P>& p, const assignment& a,
                                                 const std::map<task_id, int>& search_index) {
  team::formation_input in;
  in.num_actions = p.num_actions;
  for (const auto& ag : p.agents) {
    in.ids.push_back(ag.id);
    in.caps.push_back(ag.caps);
  }
  in.start.resize(static_cast<Eigen::Index>(p.agents.size()),
                  static_cast<Eigen::Index>(a.subteams.size()));
  for (std::size_t k = 0; k < a.subteams.size(); ++k) {
    const planned_subteam& s = a.subteams[k];
    const int first = search_index.at(s.tasks.front());
    in.start.col(static_cast<Eigen::Index>(k)) = p.arrival.col(first);
    team::subteam_request r;
    r.lower = s.capacity;
    if (s.existing)
      for (const auto& e : p.subteams)
        if (e.id == s.id) r.pinned = e.members;
    in.requests.push_back(std::move(r));
  }
  return in;
}

}  // namespace detail

/// Runs Alg. 1 (see the file comment). Throws like `assign_tasks` for a malformed problem.
/// The status is the search's (optimal, or a limit status with its incumbent) once its best
/// assignment is formed; infeasible when nothing pending can be assigned (`unassignable`
/// names the tasks beyond the fleet); optimal with no subteams when nothing is pending.
template <Task T, Agent A, DurationFunction F, class Nav, StopCondition Stop = never_stop,
          class Observer = null_observer>
requires NavigationModel<Nav, A>
[[nodiscard]] plan_result<position_of<A>> plan(const assignment_problem<T, A, F, Nav>& problem,
                                               const plan_options& opt = {}, const Stop& stop = {},
                                               Observer&& observer = {}) {
  static_assert(
      SearchObserver<std::remove_cvref_t<Observer>>,
      "hulk::assign: the observer declares no known hook (on_node_expanded, on_node_pruned, "
      "on_incumbent), or one with the wrong parameter type; a misspelt hook would never be called");
  using P = position_of<A>;
  plan_result<P> out;
  stopwatch watch;
  search_options sopt = opt.search;
  sopt.semantics = opt.formation.semantics;
  const auto p = detail::make_search_problem(problem, sopt);
  const assignment_result search = detail::run_search(p, sopt, stop, observer);
  out.stats.search = search.stats;
  out.stats.search_time_s = watch.elapsed();
  out.unassignable = search.unassignable;
  out.best_per_k = search.best_per_k;
  watch.restart();
  std::map<task_id, int> search_index;
  for (std::size_t t = 0; t < p.tasks.size(); ++t)
    search_index.emplace(p.tasks[t].id, static_cast<int>(t));
  if (search.ranked.empty()) {
    out.status = search.status;
    if (out.status == hulk::status::optimal)
      out.chosen = search.best;  // nothing pending
    else
      out.message = p.tasks.empty() ? "no pending task can be served by the usable fleet"
                                    : "no assignment of the pending tasks can be formed";
    return out;
  }
  // The search only returns formable assignments; the first ranked one forms unless the
  // formation's exact subproblems fail numerically, in which case the next one is tried.
  for (const assignment& a : search.ranked) {
    team::formation_result f =
        team::form_subteams(detail::formation_of(p, a, search_index), opt.formation);
    out.stats.formation_milp_solves += f.milp_solves;
    if (f.status != hulk::status::optimal) {
      out.message = f.message;
      continue;
    }
    out.status = search.status;
    out.chosen = a;
    team_id next = problem.first_new_team;
    for (std::size_t k = 0; k < a.subteams.size(); ++k) {
      formed_subteam<P> s;
      s.schedule = a.subteams[k];
      if (!s.schedule.existing) {
        s.schedule.id = next;
        next = team_id{next.value() + 1};
      }
      out.chosen.subteams[k].id = s.schedule.id;
      for (task_id t : s.schedule.tasks)
        s.regions.push_back(p.tasks[static_cast<std::size_t>(search_index.at(t))].center);
      s.members = f.subteams[k];
      for (const team::member& m : s.members)
        if (!m.redundant) s.gathered = std::max(s.gathered, m.start);
      for (const team::member& m : s.members) {
        task_plan<P> tp;
        tp.agent = m.agent;
        tp.subteam = s.schedule.id;
        tp.tasks = s.schedule.tasks;
        tp.regions = s.regions;
        out.plans.push_back(std::move(tp));
      }
      out.subteams.push_back(std::move(s));
    }
    std::sort(out.plans.begin(), out.plans.end(),
              [](const task_plan<P>& x, const task_plan<P>& y) { return x.agent < y.agent; });
    out.formation = std::move(f);
    out.message.clear();
    break;
  }
  if (out.subteams.empty() && out.status != hulk::status::numerical_error && !out.message.empty())
    out.status = hulk::status::numerical_error;
  out.stats.formation_time_s = watch.elapsed();
  return out;
}

}  // namespace hulk::assign
