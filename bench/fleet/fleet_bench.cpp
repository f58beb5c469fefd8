// The online coordinator on the paper's scenarios (Sec. V). Times in ms:
//
//   BM_FleetReplan/<scenario>   one planning call (Alg. 1: assignment search + covering
//                               formation, HULK's planner) on every fleet state at which the
//                               coordinator replanned during a run, cycled; counters: the mean
//                               and max over those states of one call (ms), and their number
//   BM_FleetRun/<scenario>      a whole run, simulation included (s in the counter `run_s`)
//
// <scenario>: 0 = paper (N = 80, 4 missions, 30 tasks, 492 subtasks), 1 = scale120,
// 2 = scale150, built by the generator with the seeds of examples/scenarios/*.json.
#include <benchmark/benchmark.h>

#include <hulk/fleet.hpp>
#include <hulk/scenario.hpp>

#include <algorithm>
#include <deque>
#include <vector>

namespace {

hulk::scenario::scenario make(int which) {
  hulk::scenario::generator_options o;
  if (which == 0) {
    o.agents = 80;
    o.missions = 4;
    o.tasks = 30;
    o.seed = 793189;
    o.name = "paper";
  } else if (which == 1) {
    o.agents = 120;
    o.missions = 7;
    o.tasks = 51;
    o.seed = 194445;
    o.name = "scale120";
  } else {
    o.agents = 150;
    o.missions = 11;
    o.tasks = 81;
    o.seed = 794160;
    o.name = "scale150";
  }
  return hulk::scenario::generate(o);
}

/// A planning problem kept with everything it points into.
struct owned_problem {
  std::deque<hulk::fleet::fleet_task<2>> payloads;
  std::vector<hulk::assign::task_entry<hulk::fleet::fleet_task<2>>> tasks;
  std::vector<hulk::coordinate::agent_state<2>> agents;
  std::vector<hulk::agent_id> unavailable;
  std::vector<hulk::assign::active_subteam> subteams;
  hulk::fleet::planning_problem<> view;
};

struct capture {
  std::deque<owned_problem> problems;
  void on_planning_problem(const hulk::fleet::planning_problem<>& p) {
    owned_problem& o = problems.emplace_back();
    for (const auto& e : p.tasks) {
      auto copy = e;
      if (e.task != nullptr) {
        o.payloads.push_back(*e.task);
        copy.task = &o.payloads.back();
      }
      o.tasks.push_back(copy);
    }
    o.agents.assign(p.agents.begin(), p.agents.end());
    o.unavailable.assign(p.unavailable.begin(), p.unavailable.end());
    o.subteams.assign(p.subteams.begin(), p.subteams.end());
    o.view = p;
    o.view.tasks = o.tasks;
    o.view.agents = o.agents;
    o.view.unavailable = o.unavailable;
    o.view.subteams = o.subteams;
  }
};

void BM_FleetReplan(benchmark::State& state) {
  const auto s = make(static_cast<int>(state.range(0)));
  capture cap;
  (void)hulk::scenario::run(s, {}, cap);
  hulk::fleet::hulk_planner_options po;
  po.plan.search.horizon = s.method.horizon;
  po.plan.formation.redundancy = s.method.redundancy;
  const hulk::fleet::hulk_planner planner(po);
  std::vector<double> per(cap.problems.size(), 0.0), calls(cap.problems.size(), 0.0);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = cap.problems[k % cap.problems.size()].view;
    hulk::stopwatch watch;
    const auto plan = planner.plan(p);
    per[k % cap.problems.size()] += watch.elapsed();
    calls[k % cap.problems.size()] += 1.0;
    benchmark::DoNotOptimize(plan.teams.size());
    ++k;
  }
  double mean = 0.0, max = 0.0, n = 0.0;
  for (std::size_t i = 0; i < per.size(); ++i)
    if (calls[i] > 0) {
      const double v = per[i] / calls[i];
      mean += v;
      max = std::max(max, v);
      n += 1.0;
    }
  state.counters["states"] = static_cast<double>(cap.problems.size());
  state.counters["mean_ms"] = n > 0 ? 1e3 * mean / n : 0.0;
  state.counters["max_ms"] = 1e3 * max;
}
BENCHMARK(BM_FleetReplan)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_FleetRun(benchmark::State& state) {
  const auto s = make(static_cast<int>(state.range(0)));
  double wall = 0.0, runs = 0.0, response = 0.0;
  for (auto _ : state) {
    const auto m = hulk::scenario::run(s);
    wall += m.wall_time;
    response += m.response_time;
    runs += 1.0;
    if (!m.complete) state.SkipWithError("the run left tasks undone");
  }
  state.counters["run_s"] = wall / runs;
  state.counters["response_s"] = response / runs;
}
BENCHMARK(BM_FleetRun)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
