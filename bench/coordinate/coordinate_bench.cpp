// Planning time per call of the three local coordination strategies (paper, Sec. III-B), in
// wall-clock time per call (the benchmark's time unit), on seeded docs/scenario.md instances:
//   BM_Routing/<agents>/<subtasks>      case 1: a full collaborative-routing plan
//   BM_RoutingAgentAware/<agents>/<subtasks>  the same under an agent-aware navigation model
//                                       (one leg table per agent instead of one per speed)
//   BM_Exploration/<agents>/<subtasks>  case 2: mean time of the rolling-batch replans of a
//                                       whole episode (manual time), worst call as a counter
//   BM_Coalition/<agents>/<targets>     case 3: a coalition update after a capture
//                                       (warm start); BM_CoalitionFromScratch: first scheme
// Targets (issue 5): under 20 ms per routing call and under 5 ms per coalition update.
#include <benchmark/benchmark.h>

#include <hulk/coordinate.hpp>
#include <hulk/sim.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using world = sim::world<hulk::saturating_duration, 2>;

// An agent-aware model: odd agents drive on a street grid, even ones go straight.
struct street_grid {
  hulk::duration travel_time(const co::agent_state<2>& a, const Eigen::Vector2d& p,
                             const Eigen::Vector2d& q) const {
    const double d = a.id.value() % 2 == 1 ? (q - p).cwiseAbs().sum() : (q - p).norm();
    return d / a.speed;
  }
};

template <class World = world>
struct setup {
  World w{};
  sim::placed_scenario placed{};
  typename World::buffers_type buf{};
  [[nodiscard]] typename World::problem_type view() {
    return w.view(placed.task, placed.subteam, buf);
  }
};

template <class World>
void place(setup<World>& s, sim::scenario_task kind, std::size_t agents, std::size_t subtasks,
           std::uint64_t seed) {
  const auto sc = sim::make_local_scenario(
      {.kind = kind, .agents = agents, .subtasks = subtasks, .seed = seed});
  s.placed = sim::place(s.w, sc);
}

template <class World>
void routing_bench(benchmark::State& state) {
  setup<World> s;
  place(s, sim::scenario_task::delivery, static_cast<std::size_t>(state.range(0)),
        static_cast<std::size_t>(state.range(1)), 11);
  const auto p = s.view();
  co::collaborative_routing<2> strategy;
  co::coordination_result<2> r;
  for (auto _ : state) {
    r = strategy.plan(p);
    benchmark::DoNotOptimize(r);
  }
  state.counters["makespan_s"] = r.makespan;
  state.counters["bound_s"] = r.bound;
  state.counters["gap"] = r.gap;
  state.counters["evaluations"] = static_cast<double>(strategy.last_solution().evaluations);
}
void BM_Routing(benchmark::State& state) { routing_bench<world>(state); }
void BM_RoutingAgentAware(benchmark::State& state) {
  routing_bench<sim::world<hulk::saturating_duration, 2, street_grid>>(state);
}
BENCHMARK(BM_Routing)
    ->Args({25, 13})
    ->Args({25, 20})
    ->Args({50, 30})
    ->Args({100, 60})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RoutingAgentAware)->Args({25, 13})->Args({100, 60})->Unit(benchmark::kMillisecond);

// Each iteration runs a whole seeded episode and reports, as its time, the mean planning
// time per planning call of that episode (manual time); the counters add the worst call.
void BM_Exploration(benchmark::State& state) {
  const auto agents = static_cast<std::size_t>(state.range(0));
  const auto subtasks = static_cast<std::size_t>(state.range(1));
  double calls = 0.0, worst = 0.0, makespan = 0.0, complete = 0.0;
  std::uint64_t seed = 12;
  for (auto _ : state) {
    setup<> e;
    place(e, sim::scenario_task::surveillance, agents, subtasks, seed++);
    co::sec_exploration strategy;
    const auto run = sim::run_local(e.w, e.placed.task, e.placed.subteam, strategy);
    state.SetIterationTime(run.planning.mean());
    calls = static_cast<double>(run.planning.calls);
    worst = std::max(worst, run.planning.max);
    makespan = run.makespan;
    complete = run.outcome == sim::run_outcome::complete ? 1.0 : 0.0;
  }
  state.counters["calls_per_episode"] = calls;
  state.counters["worst_call_ms"] = 1e3 * worst;
  state.counters["episode_makespan_s"] = makespan;
  state.counters["complete"] = complete;
}
BENCHMARK(BM_Exploration)
    ->Args({20, 15})
    ->Args({40, 30})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

void BM_Coalition(benchmark::State& state) {
  setup<> s;
  place(s, sim::scenario_task::capture, static_cast<std::size_t>(state.range(0)),
        static_cast<std::size_t>(state.range(1)), 13);
  co::dynamic_coalition_formation<2> strategy;
  s.w.apply(strategy.plan(s.view()));
  // Move on until the first capture, then time the update it triggers.
  std::vector<co::event> evs;
  bool captured = false;
  for (int k = 0; k < 3000 && !captured; ++k) {
    evs.clear();
    for (const auto& e : s.w.step()) evs.push_back(e.event);
    for (const auto& e : evs) captured = captured || e.kind == co::event_kind::subtask_done;
    if (!captured) s.w.apply(strategy.update(s.view(), evs));
  }
  const auto p = s.view();
  co::coordination_result<2> r;
  std::size_t passes = 0;
  for (auto _ : state) {
    co::dynamic_coalition_formation<2> copy = strategy;
    r = copy.update(p, evs);
    passes = copy.last_outcome().passes;
    benchmark::DoNotOptimize(r);
  }
  state.counters["captured_first"] = captured ? 1.0 : 0.0;
  state.counters["passes"] = static_cast<double>(passes);
}
BENCHMARK(BM_Coalition)
    ->Args({30, 17})
    ->Args({60, 34})
    ->Args({120, 68})
    ->Unit(benchmark::kMillisecond);

void BM_CoalitionFromScratch(benchmark::State& state) {
  setup<> s;
  place(s, sim::scenario_task::capture, static_cast<std::size_t>(state.range(0)),
        static_cast<std::size_t>(state.range(1)), 13);
  const auto p = s.view();
  co::dynamic_coalition_formation<2> strategy;
  std::size_t passes = 0, chains = 0;
  for (auto _ : state) {
    auto r = strategy.plan(p);
    passes = strategy.last_outcome().passes;
    chains = strategy.last_outcome().chains_evaluated;
    benchmark::DoNotOptimize(r);
  }
  state.counters["passes"] = static_cast<double>(passes);
  state.counters["chains_evaluated"] = static_cast<double>(chains);
}
BENCHMARK(BM_CoalitionFromScratch)
    ->Args({30, 17})
    ->Args({60, 34})
    ->Args({120, 68})
    ->Unit(benchmark::kMillisecond);

}  // namespace
