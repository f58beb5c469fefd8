// Alg. 1 (task assignment search + covering subteam formation) on random instances shaped
// like docs/scenario.md. Time per planning call (ms), with counters: nodes expanded per call,
// time per expanded node (us), the search's and the formation's milliseconds per call and
// the formation's share of the call (`form_share`).
//
//   BM_AssignAndForm/<N agents>/<known tasks>/<H>   a plan from scratch
//   BM_Replan/<N agents>/<known tasks>/<H>          the next plan, existing subteams extended
//
// Fleet: types A {perception, delivery}, B {perception, grasping}, C {delivery, grasping}
// in the ratio 1 : 1.5 : 1.5, split over the bases (3, 3) and (27, 22). Tasks come in
// missions of chains delivery -> surveillance -> capture (the template
// F(del & F surv) & (!cap U surv) & F cap), 2 or 3 chains per mission and one together
// pair in every other mission; regions are discs of radius 3 m in the 30 m x 25 m map.
// A quarter of the missions have their first chain executing already (agents busy).
#include <benchmark/benchmark.h>

#include <hulk/assign.hpp>

#include <random>
#include <vector>

namespace {

using hulk::action_id;
using hulk::capability_set;
using agent = hulk::basic_agent<2>;
using task = hulk::task_spec<2>;
using entry = hulk::assign::task_entry<task>;

constexpr unsigned perception = 0, delivery = 1, grasping = 2;

struct instance {
  std::vector<agent> agents;
  std::vector<task> tasks;
  std::vector<entry> entries;
};

instance make_instance(int n_agents, int n_tasks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(4.0, 26.0), uy(4.0, 21.0), unit(0.0, 1.0);
  instance in;
  const int type_a = n_agents / 4;
  const int type_b = (n_agents - type_a) / 2;
  for (int i = 0; i < n_agents; ++i) {
    agent a;
    a.id = hulk::agent_id{i};
    a.pos = i % 2 == 0 ? Eigen::Vector2d(3, 3) : Eigen::Vector2d(27, 22);
    a.free_pos = a.pos;
    if (i < type_a)
      a.caps = capability_set{action_id{perception}, action_id{delivery}};
    else if (i < type_a + type_b)
      a.caps = capability_set{action_id{perception}, action_id{grasping}};
    else
      a.caps = capability_set{action_id{delivery}, action_id{grasping}};
    in.agents.push_back(a);
  }
  in.tasks.reserve(static_cast<std::size_t>(n_tasks));
  auto add_task = [&](int kind) {
    task t;
    t.area.center = Eigen::Vector2d(ux(rng), uy(rng));
    t.area.radius = 3.0;
    std::uniform_int_distribution<int> count(kind == 0   ? 10
                                             : kind == 1 ? 12
                                                         : 14,
                                             kind == 0   ? 16
                                             : kind == 1 ? 18
                                                         : 20);
    const int subtasks = count(rng);
    t.kind = kind == 2                      ? hulk::task_kind::dynamic_known
             : kind == 1 && unit(rng) < 0.5 ? hulk::task_kind::static_unknown
                                            : hulk::task_kind::static_known;
    for (int j = 0; j < subtasks; ++j) {
      hulk::subtask_spec<2> s;
      if (kind == 1) {
        s.required = 1 + static_cast<std::size_t>(unit(rng) < 0.5);
        s.action = action_id{perception};
      } else {
        s.required = kind == 0 ? 1 + static_cast<std::size_t>(3 * unit(rng) * 0.999)
                               : 2 + static_cast<std::size_t>(unit(rng) < 0.5);
        s.action = action_id{unit(rng) < 0.5 ? delivery : grasping};
      }
      s.location = t.area.center;
      t.subtasks.push_back(s);
    }
    in.tasks.push_back(t);
    return static_cast<int>(in.tasks.size()) - 1;
  };
  int mission = 0;
  while (static_cast<int>(in.tasks.size()) + 3 <= n_tasks) {
    const int chains = std::min((n_tasks - static_cast<int>(in.tasks.size())) / 3,
                                2 + static_cast<int>(unit(rng) < 0.5));
    std::vector<int> dels;
    for (int c = 0; c < chains; ++c) {
      const int d = add_task(0), s = add_task(1), k = add_task(2);
      dels.push_back(d);
      entry ed, es, ek;
      ed.id = hulk::task_id{d};
      es.id = hulk::task_id{s};
      ek.id = hulk::task_id{k};
      es.before = {ed.id};
      ek.before = {es.id};
      if (mission % 4 == 3 && c == 0) {
        ed.state = hulk::assign::task_state::executing;
        ed.expected_end = 10.0 + 20.0 * unit(rng);
      }
      in.entries.push_back(ed);
      in.entries.push_back(es);
      in.entries.push_back(ek);
    }
    if (mission % 2 == 1 && dels.size() >= 2) {
      // One together pair: the last two chains' deliveries start together.
      for (auto& e : in.entries)
        if (e.id.index() == static_cast<std::size_t>(dels[dels.size() - 1]) ||
            e.id.index() == static_cast<std::size_t>(dels[dels.size() - 2]))
          if (e.state == hulk::assign::task_state::pending) e.together_group = mission;
    }
    ++mission;
  }
  // Executing tasks keep their agents busy until their expected end.
  std::size_t busy = 0;
  for (const auto& e : in.entries)
    if (e.state == hulk::assign::task_state::executing) {
      for (int q = 0; q < 4 && busy < in.agents.size(); ++q, ++busy) {
        in.agents[busy * 7 % in.agents.size()].free_at = e.expected_end;
        in.agents[busy * 7 % in.agents.size()].free_pos = in.tasks[e.id.index()].area.center;
      }
    }
  for (auto& e : in.entries) e.task = &in.tasks[e.id.index()];
  return in;
}

hulk::assign::assignment_problem<task, agent> problem_of(
    const instance& in, const std::vector<hulk::assign::active_subteam>& subteams = {}) {
  hulk::assign::assignment_problem<task, agent> p;
  p.num_actions = 3;
  p.tasks = in.entries;
  p.agents = in.agents;
  p.subteams = subteams;
  p.first_new_team = hulk::team_id{1000u};
  p.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
  return p;
}

template <class Result>
void record(benchmark::State& state, const Result& r, double& nodes, double& search_s,
            double& form_s, double& optimal, double& calls) {
  if (r.status == hulk::status::infeasible) state.SkipWithError("no feasible assignment");
  nodes += static_cast<double>(r.stats.search.nodes_expanded);
  search_s += r.stats.search_time_s;
  form_s += r.stats.formation_time_s;
  optimal += r.status == hulk::status::optimal;
  ++calls;
}

void counters(benchmark::State& state, double nodes, double search_s, double form_s, double optimal,
              double calls) {
  state.counters["nodes"] = nodes / calls;
  state.counters["us/node"] = nodes > 0 ? 1e6 * search_s / nodes : 0.0;
  state.counters["search_ms"] = 1e3 * search_s / calls;
  state.counters["form_ms"] = 1e3 * form_s / calls;
  state.counters["form_share"] = search_s + form_s > 0 ? form_s / (search_s + form_s) : 0.0;
  state.counters["optimal"] = optimal / calls;
}

// One planning call of Alg. 1 (search + covering formation) from scratch.
void BM_AssignAndForm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int tasks = static_cast<int>(state.range(1));
  const std::size_t horizon = static_cast<std::size_t>(state.range(2));
  const instance in = make_instance(n, tasks, 7);
  const auto problem = problem_of(in);
  double nodes = 0, search_s = 0, form_s = 0, calls = 0, optimal = 0;
  for (auto _ : state) {
    const auto r = hulk::assign::plan(problem, {.search = {.horizon = horizon}});
    record(state, r, nodes, search_s, form_s, optimal, calls);
    benchmark::DoNotOptimize(r.chosen.xi);
  }
  counters(state, nodes, search_s, form_s, optimal, calls);
}

// A replan (Sec. III-C, trigger I): a first plan ran, the first task of every subteam it
// formed is executing (its members busy until its estimated end), and the next plan may
// extend those subteams. Times the second call only; `extended` counts the existing
// subteams it gives more tasks.
void BM_Replan(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int tasks = static_cast<int>(state.range(1));
  const std::size_t horizon = static_cast<std::size_t>(state.range(2));
  instance in = make_instance(n, tasks, 7);
  const auto first = hulk::assign::plan(problem_of(in), {.search = {.horizon = horizon}});
  if (first.subteams.empty()) {
    state.SkipWithError("the first plan formed nothing");
    return;
  }
  std::vector<hulk::assign::active_subteam> subteams;
  for (const auto& s : first.subteams) {
    const hulk::task_id t = s.schedule.tasks.front();
    auto& e = in.entries[t.index()];
    e.state = hulk::assign::task_state::executing;
    e.expected_end = s.schedule.end.front();
    hulk::assign::active_subteam a;
    a.id = s.schedule.id;
    a.executing = t;
    for (const auto& m : s.members) {
      a.members.push_back(m.agent);
      auto& ag = in.agents[m.agent.index()];
      ag.free_at = e.expected_end;
      ag.free_pos = s.regions.front();
    }
    subteams.push_back(std::move(a));
  }
  // Tasks that had to start together with a task now executing have started too.
  for (auto& e : in.entries)
    if (e.state == hulk::assign::task_state::pending && e.together_group >= 0)
      for (const auto& f : in.entries)
        if (f.state == hulk::assign::task_state::executing &&
            f.together_group == e.together_group) {
          e.together_group = -1;
          break;
        }
  for (auto& e : in.entries)
    if (e.state == hulk::assign::task_state::executing) e.together_group = -1;
  auto problem = problem_of(in, subteams);
  problem.now = 1.0;
  problem.first_new_team = hulk::team_id{2000u};
  double nodes = 0, search_s = 0, form_s = 0, calls = 0, optimal = 0, extended = 0;
  for (auto _ : state) {
    const auto r = hulk::assign::plan(problem, {.search = {.horizon = horizon}});
    record(state, r, nodes, search_s, form_s, optimal, calls);
    for (const auto& s : r.subteams) extended += s.schedule.existing;
    benchmark::DoNotOptimize(r.chosen.xi);
  }
  counters(state, nodes, search_s, form_s, optimal, calls);
  state.counters["extended"] = extended / calls;
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int n : {80, 150, 500, 1000})
    for (int t : {30, 80, 300})
      for (int h : {4, 6, 8}) b->Args({n, t, h});
}
BENCHMARK(BM_AssignAndForm)->Apply(arguments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Replan)
    ->Args({80, 30, 6})
    ->Args({150, 80, 6})
    ->Args({1000, 300, 6})
    ->Unit(benchmark::kMillisecond);

}  // namespace
