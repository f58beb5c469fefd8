#pragma once
/// @file
/// Runs a scenario end to end (paper, Sec. V): the headless world (hulk::sim) executes, the
/// online coordinator (hulk::fleet) plans, missions are released at their times, agents fail
/// with probability alpha, until every mission is over or the time limit. Measures the
/// paper's metrics (Table I): response time, planning time of assignment + formation calls
/// and of local calls, time-averaged travelling / waiting / executing agents, success rate.
///
/// Each step, in order: missions due are released (their tasks enter the world under the
/// ids the coordinator gives them); the coordinator updates on the world's last events and
/// its commands are applied (local plans, which task each agent senses for); the world steps.
///
/// What the planner sees of a task with hidden subtasks (static_unknown) is an estimate:
/// `run_options::unknown_estimate` subtasks of n = 1 with the task's action, at the region's
/// centre; the coordinator replaces it with what its agents detect.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/fleet/concepts.hpp"
#include "hulk/fleet/coordinator.hpp"
#include "hulk/fleet/hulk_planner.hpp"
#include "hulk/scenario/fleet.hpp"
#include "hulk/scenario/releases.hpp"
#include "hulk/scenario/scenario.hpp"
#include "hulk/sim/world.hpp"

namespace hulk::scenario {

struct run_options {
  std::optional<double> alpha{};          ///< Overrides the scenario's failure probability
  std::optional<std::uint64_t> seed{};    ///< Overrides the scenario's seed (targets, failures)
  std::optional<double> time_limit{};     ///< Overrides the scenario's time limit (s)
  std::size_t node_budget = 20000;        ///< Search nodes per planning call (work, not time)
  std::optional<duration> plan_time_limit{};  ///< Optional wall-clock limit per planning call
  std::size_t unknown_estimate = 15;      ///< Planned subtasks of a hidden task (paper: about 15)
  double progress_every = 1.0;            ///< s of simulated time between progress reports
};

/// Table I's metrics of one run, and what the run was.
struct run_metrics {
  std::size_t agents = 0, missions = 0, missions_done = 0, missions_failed = 0;
  std::size_t tasks = 0, tasks_done = 0, tasks_failed = 0, subtasks = 0;
  std::size_t failures = 0, replans = 0;
  std::map<fleet::trigger, std::size_t> replans_by_trigger{};
  double response_time = 0.0;       ///< s, mean over the missions done
  double response_time_max = 0.0;
  std::vector<double> response_times{};  ///< Per mission done, in release order
  double plan_time_mean = 0.0, plan_time_max = 0.0;  ///< s, assignment + formation calls
  std::size_t plan_calls = 0;
  std::size_t plan_calls_at_limit = 0;  ///< Calls that stopped on their budget (incumbent used)
  double local_plan_time_mean = 0.0, local_plan_time_max = 0.0;  ///< s, local strategy calls
  double travelling = 0.0, waiting = 0.0, executing = 0.0;       ///< time-averaged agents
  /// Per agent type, in `scenario::fleet` order: time-averaged travelling, waiting, executing.
  std::vector<std::array<double, 3>> by_type{};
  double success_rate = 0.0;  ///< % of released tasks finished
  double end_time = 0.0;      ///< s simulated
  duration wall_time = 0.0;   ///< s, the whole run, simulation included
  bool all_accepted = true;   ///< Every mission done had its start order accepted
  bool complete = false;      ///< Every task finished
};

/// What an observer may see while a scenario runs (see `run`).
template <class World, class Coordinator>
struct run_view {
  const scenario& spec;
  const World& world;
  const Coordinator& coordinator;
  std::size_t released = 0;  ///< Missions released so far
};

namespace detail {

/// Forwards the coordinator's trace records to the user's observer.
template <class Observer>
struct forward {
  Observer* user = nullptr;
  std::size_t* limit_calls = nullptr;  ///< Planning calls that ended on their budget
  void on_trace(const fleet::trace_record& r) {
    if (r.what == fleet::trace_record::kind::replan && limit_calls != nullptr && is_limit(r.status)) ++*limit_calls;
    if constexpr (requires { user->on_trace(r); }) user->on_trace(r);
  }
  template <class Problem>
  void on_planning_problem(const Problem& p) {
    if constexpr (requires { user->on_planning_problem(p); }) user->on_planning_problem(p);
  }
};

[[nodiscard]] inline fleet::fleet_task<2, saturating_duration> planned_task(const scenario& s, const task& t,
                                                                            std::size_t unknown_estimate) {
  fleet::fleet_task<2, saturating_duration> out;
  const task_spec<2> spec = make_task_spec(s, t);
  out.name = spec.name;
  out.area = spec.area;
  out.kind = spec.kind;
  out.eta = eta(s);
  if (t.kind != task_kind::static_unknown) {
    out.subtasks = spec.subtasks;
  } else {
    const action_id a = spec.subtasks.empty() ? action_id{0u} : spec.subtasks.front().action;
    for (std::size_t k = 0; k < unknown_estimate; ++k) out.subtasks.push_back({1, a, spec.area.center});
    out.estimated_subtasks = unknown_estimate;  // nothing detected yet
  }
  return out;
}

}  // namespace detail

/// HULK's planner with the scenario's method parameters (horizon, redundancy) and the run's
/// budgets: the planner `run` uses.
[[nodiscard]] inline fleet::hulk_planner hulk_planner_for(const scenario& s, const run_options& opt = {}) {
  fleet::hulk_planner_options po;
  po.plan.search.horizon = s.method.horizon;
  po.plan.formation.redundancy = s.method.redundancy;
  po.node_budget = opt.node_budget;
  po.time_limit = opt.plan_time_limit;
  return fleet::hulk_planner(po);
}

/// Runs `s` with `planner` as the coordinator's fleet planner (HULK's, or a baseline of
/// hulk::baseline: every method runs the same world, coordinator and local strategies).
/// The observer may declare `on_trace(const fleet::trace_record&)` (every record of the
/// coordinator's trace), `on_planning_problem(const fleet::planning_problem<>&)` (before
/// every planning call), `on_release(const run_view<...>&, const fleet::release_result&)`
/// (after each release), and `on_progress(const run_view<...>&)` (every `progress_every`
/// simulated seconds, and at the end). Throws `hulk::invalid_argument` when a mission of `s`
/// cannot be decomposed (a validated scenario never does).
template <class Planner, class Observer = null_observer>
  requires fleet::FleetPlanner<Planner, fleet::planning_problem<>>
[[nodiscard]] run_metrics run_with(const scenario& s, const run_options& opt, Planner planner,
                                   Observer&& observer = {}) {
  using world_type = sim::world<saturating_duration, 2>;
  using observer_type = std::remove_reference_t<Observer>;
  using coordinator_type = fleet::coordinator<2, saturating_duration, straight_line_navigation, void, Planner,
                                              fleet::default_strategies<2>, detail::forward<observer_type>>;
  stopwatch wall;
  const std::uint64_t seed = opt.seed.value_or(s.seed);
  const double limit = opt.time_limit.value_or(s.world.time_limit);
  sim::world_options wo;
  wo.dt = s.world.dt;
  wo.sensing_radius = s.world.sensing_radius;
  wo.capture_radius = s.world.capture_radius;
  wo.capture_dwell = s.world.capture_dwell;
  wo.target_speed = s.world.target_speed;
  wo.target_heading_noise = s.world.target_heading_noise;
  wo.seed = seed;
  world_type w(wo);
  std::vector<agent_id> ids;
  for (const basic_agent<2>& a : initial_fleet(s)) {
    const agent_id id = w.add_agent(a);
    if (id != a.id) throw internal_error("scenario::run: the world numbered agents differently");
    ids.push_back(id);
  }
  const double alpha = opt.alpha.value_or(s.method.alpha);
  if (alpha > 0.0) w.schedule_random_failures(alpha, s.method.failure_window, seed + 7919);
  fleet::coordinator_options co;
  co.num_actions = s.actions.size();
  co.half_done_fraction = s.method.replan_fraction;
  std::size_t limit_calls = 0;
  coordinator_type coordinator(ids, co, std::move(planner), {},
                               {}, detail::forward<observer_type>{&observer, &limit_calls});
  // Missions in release order (ties by their order in the scenario).
  const std::vector<double> at = release_times(s);
  std::vector<std::size_t> order(s.missions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });
  run_metrics m;
  m.agents = ids.size();
  m.missions = s.missions.size();
  const saturating_duration d = eta(s);
  std::size_t released = 0;
  double next_progress = 0.0;
  const double tol = 1e-9;
  auto view = [&] { return run_view<world_type, coordinator_type>{s, w, coordinator, released}; };
  static_assert(std::is_same_v<std::remove_cvref_t<Observer>, null_observer> ||
                    requires(const fleet::trace_record& r, const fleet::release_result& rr,
                             const fleet::planning_problem<>& pp) {
                      requires requires { observer.on_trace(r); } || requires { observer.on_release(view(), rr); } ||
                                   requires { observer.on_progress(view()); } ||
                                   requires { observer.on_planning_problem(pp); };
                    },
                "scenario::run: the observer declares none of on_trace, on_release, on_progress, "
                "on_planning_problem (a misspelt hook would never be called)");
  while (true) {
    while (released < order.size() && at[order[released]] <= w.now() + tol) {
      const mission& ms = s.missions[order[released]];
      fleet::mission_release<2, saturating_duration> rel;
      rel.id = mission_id{order[released]};
      rel.formula = ms.formula;
      for (const task& t : ms.tasks) rel.tasks.push_back(detail::planned_task(s, t, opt.unknown_estimate));
      const fleet::release_result r = coordinator.release(rel, w.now());
      if (r.status != hulk::status::optimal)
        throw invalid_argument("scenario::run: mission '" + ms.name + "': " + r.message);
      for (const auto& entry : r.tasks) {  // not a structured binding: clang 14 cannot capture one
        const task& t =
            *std::find_if(ms.tasks.begin(), ms.tasks.end(), [&](const task& x) { return x.name == entry.first; });
        w.add_task(entry.second, make_task_spec(s, t), d);
        ++m.tasks;
        m.subtasks += t.subtasks.size();
      }
      ++released;
      if constexpr (requires { observer.on_release(view(), r); }) observer.on_release(view(), r);
    }
    const fleet::commands<2> c = coordinator.update(w);
    for (const auto& [a, t] : c.assignments) w.assign(a, t);
    for (const auto& p : c.plans) w.set_plan(p.agent, p.entries);
    if (w.now() + tol >= next_progress) {
      if constexpr (requires { observer.on_progress(view()); }) observer.on_progress(view());
      next_progress += opt.progress_every;
    }
    if (released == order.size() && coordinator.all_missions_over()) break;
    if (w.now() + tol >= limit) break;
    (void)w.step();
  }
  if constexpr (requires { observer.on_progress(view()); }) observer.on_progress(view());
  // Metrics.
  m.end_time = w.now();
  for (const auto& [id, rec] : coordinator.missions()) {
    if (rec.done < infinity) {
      ++m.missions_done;
      m.all_accepted = m.all_accepted && rec.accepted;
    }
    m.missions_failed += rec.failed;
  }
  for (std::size_t k : order) {
    const auto it = coordinator.missions().find(mission_id{k});
    if (it != coordinator.missions().end() && it->second.done < infinity)
      m.response_times.push_back(it->second.done - it->second.released);
  }
  for (double r : m.response_times) {
    m.response_time += r;
    m.response_time_max = std::max(m.response_time_max, r);
  }
  if (!m.response_times.empty()) m.response_time /= static_cast<double>(m.response_times.size());
  const auto& st = coordinator.statistics();
  m.tasks_done = st.tasks_finished;
  m.tasks_failed = st.tasks_failed;
  m.replans = st.replans;
  m.replans_by_trigger = st.replans_by_trigger;
  m.plan_calls = st.planning.calls;
  m.plan_calls_at_limit = limit_calls;
  m.plan_time_mean = st.planning.mean();
  m.plan_time_max = st.planning.max;
  m.local_plan_time_mean = st.local_planning.mean();
  m.local_plan_time_max = st.local_planning.max;
  for (agent_id a : ids) m.failures += !w.state(a).alive;
  const auto& act = w.activity_time();
  m.travelling = act.average(coordinate::agent_activity::travelling);
  m.waiting = act.average(coordinate::agent_activity::waiting);
  m.executing = act.average(coordinate::agent_activity::executing);
  for (const agent_type& t : s.fleet) {
    std::array<double, 3> v{0.0, 0.0, 0.0};
    const capability_set caps = capabilities(s, t);
    for (const auto& bt : act.by_type)
      if (bt.caps == caps && act.elapsed > 0.0) {
        v[0] = bt.seconds[coordinate::agent_activity::travelling] / act.elapsed;
        v[1] = bt.seconds[coordinate::agent_activity::waiting] / act.elapsed;
        v[2] = bt.seconds[coordinate::agent_activity::executing] / act.elapsed;
      }
    m.by_type.push_back(v);
  }
  m.success_rate = m.tasks == 0 ? 100.0 : 100.0 * static_cast<double>(m.tasks_done) / static_cast<double>(m.tasks);
  m.complete = m.tasks_done == m.tasks && released == order.size();
  m.wall_time = wall.elapsed();
  return m;
}

/// Runs `s` with HULK's method (`hulk_planner_for(s, opt)`); see `run_with`.
template <class Observer = null_observer>
[[nodiscard]] run_metrics run(const scenario& s, const run_options& opt = {}, Observer&& observer = {}) {
  return run_with(s, opt, hulk_planner_for(s, opt), std::forward<Observer>(observer));
}

}  // namespace hulk::scenario
