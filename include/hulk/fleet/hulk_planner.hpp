#pragma once
/// @file
/// HULK's method as a fleet planner (paper, Alg. 1 and Sec. III-A): the receding-horizon
/// branch and bound over formable assignments and the covering subteam formation
/// (`assign::plan`). The paper's baselines Inf-H and Greedy are its options
/// (`search_options::infinite_horizon`, `max_tasks_per_subteam = 1`).
///
/// Budgets are counted in work (search nodes), not wall time, so that a replay does not
/// depend on the machine's load; a wall-clock limit is available as an option.

#include <cstddef>
#include <optional>

#include "hulk/assign/plan.hpp"
#include "hulk/assign/types.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/fleet/problem.hpp"
#include "hulk/fleet/types.hpp"

namespace hulk::fleet {

struct hulk_planner_options {
  assign::plan_options plan{};
  /// Search nodes per planning call; the incumbent is used when it is reached (anytime).
  std::size_t node_budget = 20000;
  /// Optional wall-clock limit per call (off by default: it makes runs depend on load).
  std::optional<duration> time_limit{};
};

/// Models `FleetPlanner`.
class hulk_planner {
 public:
  hulk_planner() = default;
  explicit hulk_planner(hulk_planner_options options) : opt_(std::move(options)) {}

  template <class T, class A, class F, class Nav>
  [[nodiscard]] fleet_plan plan(const assign::assignment_problem<T, A, F, Nav>& problem) const {
    if (opt_.time_limit) {
      return convert(assign::plan(problem, opt_.plan,
                                  any_of(node_limit{opt_.node_budget}, time_limit(*opt_.time_limit))));
    }
    return convert(assign::plan(problem, opt_.plan, node_limit{opt_.node_budget}));
  }

  [[nodiscard]] const hulk_planner_options& options() const noexcept { return opt_; }

 private:
  template <class P>
  static fleet_plan convert(const assign::plan_result<P>& r) {
    fleet_plan out;
    out.status = r.status;
    out.message = r.message;
    out.unassignable = r.unassignable;
    out.work = r.stats.search.nodes_expanded;
    out.predicted_makespan = r.chosen.makespan;
    for (const auto& s : r.subteams) {
      planned_team t;
      t.id = s.schedule.id;
      t.existing = s.schedule.existing;
      t.tasks = s.schedule.tasks;
      t.start = s.schedule.start;
      t.end = s.schedule.end;
      for (const auto& m : s.members) t.members.push_back(m.agent);
      out.teams.push_back(std::move(t));
    }
    return out;
  }

  hulk_planner_options opt_{};
};

}  // namespace hulk::fleet
