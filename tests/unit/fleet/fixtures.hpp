// Small seeded fleet scenarios shaped like docs/scenario.md (types A/B/C, two bases, missions of
// the paper's template), run end to end: the coordinator drives the headless world.
#pragma once

#include <hulk/fleet.hpp>
#include <hulk/sim.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "../../../examples/common/fleet_run_checker.hpp"

namespace fleet_fixture {

using world_t = hulk::sim::world<>;

static_assert(hulk::fleet::FleetExecutor<world_t>);

struct recorder {
  std::vector<hulk::fleet::trace_record> records;
  void on_trace(const hulk::fleet::trace_record& r) { records.push_back(r); }
};

using coordinator_t = hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void,
                                               hulk::fleet::hulk_planner, hulk::fleet::default_strategies<2>, recorder>;

struct scenario_options {
  unsigned seed = 1;
  int agents = 24;
  int missions = 2;
  int instances = 1;          ///< Template instances per mission
  bool together = false;      ///< One start-together pair per mission (needs 2 instances)
  double release_gap = 25.0;  ///< s between releases
  double alpha = 0.0;         ///< Failure probability per agent (within the first 120 s)
  double time_limit = 400.0;
  /// Every k-th mission (k > 0: missions k-1, 2k-1, ...) is F(del_i & F cap_i): it needs no
  /// perception, so it stays satisfiable when every perception-capable agent fails.
  int without_perception_every = 0;
};

/// What a fault pattern sees after each world step (and may act on): it schedules failures
/// in the world and may release the next mission now.
struct step_context {
  world_t& world;
  const std::vector<hulk::fleet::trace_record>& trace;  ///< The coordinator's trace so far
  std::size_t first_new = 0;                             ///< First record since the last step
  std::span<const hulk::sim::world_event> events;        ///< The world's last step
  bool release_next_now = false;                         ///< Set: release the next mission now
  /// Fails `a` within the next step (it stops for good at its start).
  void fail(hulk::agent_id a) const { world.schedule_failure(a, world.now()); }
};
using step_hook = std::function<void(step_context&)>;

struct run {
  std::vector<hulk::fleet::mission_release<>> missions;
  std::vector<double> release_at;
  fleet_harness::run_facts facts;
  recorder trace;
  std::vector<hulk::sim::world_event> world_events;
  std::vector<double> world_event_times;
  std::size_t missions_done = 0, missions_total = 0, tasks_done = 0, tasks_total = 0;
  double end_time = 0.0;
  hulk::fleet::coordinator_statistics stats;
  std::map<hulk::mission_id, bool> needs_perception;  ///< Per mission
  std::map<hulk::mission_id, hulk::fleet::mission_record> records;  ///< The coordinator's, at the end
  bool all_over = false;          ///< The coordinator said every mission is over
  std::size_t released = 0;       ///< Missions released
  /// Commands the coordinator gave an agent after it was told of the agent's failure.
  std::vector<std::string> commands_to_failed;
};

inline hulk::capability_set type_caps(int type) {
  switch (type) {
    case 0: return hulk::capability_set{hulk::action_id{0u}, hulk::action_id{1u}};
    case 1: return hulk::capability_set{hulk::action_id{0u}, hulk::action_id{2u}};
    default: return hulk::capability_set{hulk::action_id{1u}, hulk::action_id{2u}};
  }
}

/// Runs a seeded scenario to its end (every mission over, or the time limit).
inline run run_scenario(const scenario_options& o, const step_hook& hook = {}) {
  std::mt19937 rng(o.seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng() % 1000000) / 1e6); };
  auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  world_t w({.seed = o.seed});
  run out;
  std::vector<hulk::agent_id> ids;
  const int a_count = o.agents / 4, b_count = (o.agents - a_count) / 2;
  for (int i = 0; i < o.agents; ++i) {
    const int type = i < a_count ? 0 : i < a_count + b_count ? 1 : 2;
    const auto caps = type_caps(type);
    const auto id = w.add_agent(i % 2 == 0 ? Eigen::Vector2d(3, 3) : Eigen::Vector2d(27, 22), 1.5, caps);
    ids.push_back(id);
    out.facts.agents[id] = caps;
    if (o.alpha > 0 && uniform(0, 1) < o.alpha) w.schedule_failure(id, uniform(5, 120));
  }
  const hulk::saturating_duration eta({2.0, 3.0, 4.0});
  int next = 0;
  auto make_task = [&](const std::string& name, int kind) {
    hulk::fleet::fleet_task<> t;
    t.name = name;
    t.eta = eta;
    t.area.center = Eigen::Vector2d(uniform(4, 26), uniform(4, 21));
    t.kind = kind == 0 ? hulk::task_kind::static_known
             : kind == 1 ? (uniform(0, 1) < 0.5 ? hulk::task_kind::static_unknown : hulk::task_kind::static_known)
                         : hulk::task_kind::dynamic_known;
    const int n = kind == 0 ? pick(3, 6) : kind == 1 ? pick(3, 6) : pick(2, 4);
    for (int j = 0; j < n; ++j) {
      const double r = uniform(0, 2.5), ang = uniform(0, 6.28);
      hulk::subtask_spec<2> s;
      s.location = t.area.center + Eigen::Vector2d(r * std::cos(ang), r * std::sin(ang));
      if (kind == 1) {
        s.required = static_cast<std::size_t>(pick(1, 2));
        s.action = hulk::action_id{0u};
      } else {
        s.required = static_cast<std::size_t>(kind == 0 ? pick(1, 3) : pick(2, 3));
        s.action = hulk::action_id{static_cast<unsigned>(pick(1, 2))};
      }
      t.subtasks.push_back(s);
    }
    return t;
  };
  for (int m = 0; m < o.missions; ++m) {
    hulk::fleet::mission_release<> rel;
    rel.id = hulk::mission_id{static_cast<unsigned>(m)};
    std::vector<int> inst;
    if (o.without_perception_every > 0 && (m + 1) % o.without_perception_every == 0) {
      const int i = next++;
      const std::string d = "del_" + std::to_string(i), c = "cap_" + std::to_string(i);
      rel.formula = "F(" + d + " & F " + c + ")";
      rel.tasks.push_back(make_task(d, 0));
      rel.tasks.push_back(make_task(c, 2));
      out.needs_perception[rel.id] = false;
      out.missions.push_back(rel);
      out.release_at.push_back(m * o.release_gap);
      continue;
    }
    out.needs_perception[rel.id] = true;
    for (int k = 0; k < o.instances; ++k) {
      const int i = next++;
      const std::string d = "del_" + std::to_string(i), s = "surv_" + std::to_string(i), c = "cap_" + std::to_string(i);
      rel.formula += (rel.formula.empty() ? "" : " & ") + ("F(" + d + " & F " + s + ") & (!" + c + " U " + s + ") & F " + c);
      rel.tasks.push_back(make_task(d, 0));
      rel.tasks.push_back(make_task(s, 1));
      rel.tasks.push_back(make_task(c, 2));
      inst.push_back(i);
    }
    if (o.together && inst.size() >= 2)
      rel.formula += " & F(del_" + std::to_string(inst[0]) + " & surv_" + std::to_string(inst[1]) + ")";
    out.missions.push_back(rel);
    out.release_at.push_back(m * o.release_gap);
  }
  coordinator_t co(ids);
  std::size_t released = 0;
  bool release_now = false;
  std::set<hulk::agent_id> reported_failed;  // failures the coordinator was told of
  std::span<const hulk::sim::world_event> last;
  std::size_t seen = 0;  // trace records the hook has seen
  while (w.now() < o.time_limit) {
    while (released < out.missions.size() && (release_now || out.release_at[released] <= w.now() + 1e-9)) {
      release_now = false;
      const auto& m = out.missions[released];
      const auto r = co.release(m, w.now());
      if (r.status != hulk::status::optimal) throw std::runtime_error("release failed: " + r.message);
      for (const auto& entry : r.tasks) {
        const auto& name = entry.first;
        const auto tid = entry.second;
        const auto& t = *std::find_if(m.tasks.begin(), m.tasks.end(), [&](const auto& x) { return x.name == name; });
        hulk::task_spec<2> spec;
        spec.name = t.name;
        spec.area = t.area;
        spec.kind = t.kind;
        spec.subtasks = t.subtasks;
        w.add_task(tid, spec, t.eta);
        hulk::capacity_vector req;
        for (const auto& s : t.subtasks) req[s.action.index()] = std::max<std::uint16_t>(req[s.action.index()], static_cast<std::uint16_t>(s.required));
        out.facts.tasks[tid] = {t.name, req};
        ++out.tasks_total;
      }
      ++released;
    }
    for (const auto& e : last)
      if (e.event.kind == hulk::coordinate::event_kind::agent_failed) reported_failed.insert(e.event.agent);
    const auto cmd = co.update(w);
    for (const auto& [agent, task] : cmd.assignments) {
      if (reported_failed.count(agent) != 0 && task.valid())
        out.commands_to_failed.push_back("failed agent " + std::to_string(agent.value()) + " assigned to task " +
                                         std::to_string(task.value()) + " at t=" + std::to_string(w.now()));
      w.assign(agent, task);
    }
    for (const auto& p : cmd.plans) {
      if (reported_failed.count(p.agent) != 0 && !p.entries.empty())
        out.commands_to_failed.push_back("failed agent " + std::to_string(p.agent.value()) + " given a plan at t=" +
                                         std::to_string(w.now()));
      w.set_plan(p.agent, p.entries);
    }
    if (released == out.missions.size() && co.all_missions_over()) break;
    last = w.step();
    for (const auto& e : last) {
      out.world_events.push_back(e);
      out.world_event_times.push_back(w.now());
    }
    if (hook) {
      step_context ctx{w, co.observer().records, seen, last};
      hook(ctx);
      release_now = ctx.release_next_now;
      seen = co.observer().records.size();
    }
  }
  out.all_over = released == out.missions.size() && co.all_missions_over();
  out.released = released;
  out.records = co.missions();
  out.end_time = w.now();
  out.missions_total = out.missions.size();
  for (const auto& [id, m] : co.missions()) out.missions_done += m.done < hulk::infinity;
  out.tasks_done = co.statistics().tasks_finished;
  out.stats = co.statistics();
  out.trace = co.observer();
  return out;
}

}  // namespace fleet_fixture
