#pragma once
/// @file
/// Runs one subteam on one task of a `world` under a local coordination strategy (paper,
/// Sec. III-B): the strategy plans, the world steps, the strategy is told the step's events
/// and may replan, until the strategy reports the task complete, reports `infeasible`
/// (replanning trigger (III) of Sec. III-C, handed back to the caller), or time runs out.
/// The subteam is assigned to the task first (`world::assign`), so that its agents sense for
/// the task's hidden subtasks. Records the events it passed on (the trace), the time-averaged
/// T/W/X agent counts of the paper's Table I and the strategy's planning times.

#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/sim/world.hpp"
#include "hulk/task/duration.hpp"

namespace hulk::sim {

struct run_options {
  time_point time_limit = 600.0;     ///< s (docs/scenario.md)
  bool stop_when_infeasible = true;  ///< Return as soon as the strategy reports infeasible
  /// The not-before start of every local problem of the run (absolute; -infinity: none): the
  /// common start Alg. 1 gives the subteams of a group that must start together.
  time_point not_before = -infinity;
};

enum class run_outcome {
  complete,    ///< The strategy reported the task complete
  infeasible,  ///< The strategy reported that the subteam cannot finish
  time_limit,
};

[[nodiscard]] constexpr std::string_view to_string(run_outcome o) noexcept {
  switch (o) {
    case run_outcome::complete:
      return "complete";
    case run_outcome::infeasible:
      return "infeasible";
    case run_outcome::time_limit:
      return "time_limit";
  }
  return "unknown";
}

/// Time-averaged number of subteam agents in each activity (Table I's T/W/X agents).
struct activity_averages {
  double travelling = 0.0;
  double waiting = 0.0;
  double executing = 0.0;
  double idle = 0.0;
  friend bool operator==(const activity_averages&, const activity_averages&) = default;
};

struct [[nodiscard]] local_run_result {
  run_outcome outcome = run_outcome::time_limit;
  hulk::status last_status = hulk::status::feasible;  ///< Of the strategy's last answer
  time_point started_at = 0.0;
  time_point finished_at = 0.0;
  duration makespan = 0.0;                 ///< finished_at - started_at
  duration predicted_makespan = infinity;  ///< The first plan's prediction, if any
  std::size_t steps = 0;
  std::size_t replans = 0;  ///< Answers with new plans, the first one included
  coordinate::planning_stats planning{};
  activity_averages activity{};
  std::vector<coordinate::event> trace{};  ///< Every event passed to the strategy
};

/// What an observer's `on_step` receives after each step (and after the strategy's answer).
template <class World>
struct step_event {
  const World& world;
  std::span<const coordinate::event> events;
  const coordinate::coordination_result<World::problem_type::dimension>& answer;
};

/// Runs `strategy` for `subteam` on `task` (see the file comment). The strategy sees the
/// world's navigation model and user agents (`world<F, Dim, Nav, Data>::problem_type`) and
/// `opt.not_before`. The observer may declare `on_step(const step_event<World>&)` (after every
/// step) and `on_replan(const coordinate::coordination_result<Dim>&)` (after every later
/// answer with new plans).
template <class Strategy, DurationFunction F, int Dim, class Nav, class Data,
          class Observer = null_observer>
requires coordinate::CoordinationStrategy<Strategy, coordinate::local_problem<F, Dim, Nav, Data>>
[[nodiscard]] local_run_result run_local(world<F, Dim, Nav, Data>& w, task_id task,
                                         std::span<const agent_id> subteam, Strategy& strategy,
                                         const run_options& opt = {}, Observer&& obs = {}) {
  using world_type = world<F, Dim, Nav, Data>;
  local_run_result out;
  out.started_at = w.now();
  problem_buffers<Dim, Data> buf;
  std::vector<char> member(w.agents().size(), 0);
  for (agent_id a : subteam) member.at(a.index()) = 1;
  for (agent_id a : subteam) w.assign(a, task);

  coordinate::coordination_result<Dim> answer =
      strategy.plan(w.view(task, subteam, buf, opt.not_before));
  w.apply(answer);
  out.replans = 1;
  out.predicted_makespan = answer.makespan;
  out.last_status = answer.status;
  std::vector<coordinate::event> local;
  double sum_t = 0.0, sum_w = 0.0, sum_x = 0.0, sum_i = 0.0;
  const time_point tol = w.options().time_tolerance;
  while (true) {
    if (answer.task_complete && w.known_done(task)) {
      out.outcome = run_outcome::complete;
      break;
    }
    if (answer.status == hulk::status::infeasible && opt.stop_when_infeasible) {
      out.outcome = run_outcome::infeasible;
      break;
    }
    if (w.now() >= opt.time_limit - tol) {
      out.outcome = run_outcome::time_limit;
      break;
    }
    local.clear();
    for (const world_event& e : w.step()) {
      const bool mine = e.task.valid() ? e.task == task
                                       : (e.event.agent.valid() && member[e.event.agent.index()]);
      if (mine) local.push_back(e.event);
    }
    answer = strategy.update(w.view(task, subteam, buf, opt.not_before), local);
    w.apply(answer);
    if (answer.replanned) {
      ++out.replans;
      if constexpr (requires { obs.on_replan(answer); }) obs.on_replan(answer);
    }
    out.last_status = answer.status;
    ++out.steps;
    for (agent_id a : subteam) {
      switch (w.agent(a).activity) {
        case coordinate::agent_activity::travelling:
          sum_t += 1.0;
          break;
        case coordinate::agent_activity::waiting:
          sum_w += 1.0;
          break;
        case coordinate::agent_activity::executing:
          sum_x += 1.0;
          break;
        case coordinate::agent_activity::idle:
          sum_i += 1.0;
          break;
        case coordinate::agent_activity::failed:
          break;
      }
    }
    out.trace.insert(out.trace.end(), local.begin(), local.end());
    if constexpr (requires { obs.on_step(step_event<world_type>{w, local, answer}); })
      obs.on_step(step_event<world_type>{w, local, answer});
  }
  out.finished_at = w.now();
  out.makespan = out.finished_at - out.started_at;
  if (out.steps > 0) {
    const double n = static_cast<double>(out.steps);
    out.activity = {sum_t / n, sum_w / n, sum_x / n, sum_i / n};
  }
  out.planning = strategy.stats();
  return out;
}

}  // namespace hulk::sim
