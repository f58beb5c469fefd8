// Cost of one step of the whole-fleet headless world (sim/world.hpp), in microseconds of
// wall-clock time per step (counter `us_per_step`; the benchmark's own time is per step too):
//   BM_WorldStep/<agents>/<subtasks>   a seeded world shaped like docs/scenario.md: the fleet at the
//                                      two bases, every task of the run already released (a
//                                      third each of delivery, surveillance (half of them
//                                      hidden) and capture), subteams of 8 assigned to the
//                                      first tasks and sent along plans that serve their
//                                      subtasks, failures with alpha = 0.05.
// Sizes: 80/500, 150/1319 (docs/scenario.md, N = 80 and N = 150) and 600/5000 (growth). Each run
// takes 1200 steps: a world runs 60 s of simulated time (600 steps of 0.1 s), then a fresh
// one (same seed) is built outside the timing, so the measured steps mix travel, waiting,
// execution and capture.
// Target (issue 9): a step of the 150-agent world well under 1 ms. Before the world's indexes
// (every agent against every subtask in sensing, starts and captures) a step took about 60,
// 280 and 5000 us at the three sizes; with them about 15, 40 and 160 us, most of it the
// targets' random walk (2-core 2.1 GHz machine, g++ 12 -O3).
#include <benchmark/benchmark.h>

#include <hulk/sim.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using world = sim::world<hulk::saturating_duration, 2>;
using entry = co::plan_entry<2>;

constexpr std::size_t subteam_size = 8;
constexpr std::size_t steps_per_world = 600;

// The world of the file comment, seeded.
std::unique_ptr<world> make_world(std::size_t n_agents, std::size_t n_subtasks,
                                  std::uint64_t seed) {
  auto w = std::make_unique<world>(sim::world_options{.seed = seed});
  sim::random_engine rng(seed);
  const double two_pi = 6.283185307179586;
  auto pick = [&](std::size_t lo, std::size_t hi) {
    return lo + static_cast<std::size_t>(sim::uniform01(rng) * static_cast<double>(hi - lo + 1));
  };

  // Tasks, with sparse ids as a coordinator's task graph would give them.
  std::vector<hulk::task_id> tasks;
  std::size_t placed = 0;
  for (std::size_t k = 0; placed < n_subtasks; ++k) {
    hulk::task_spec<2> t;
    t.area.radius = 3.0;
    const double x = sim::uniform(rng, 4.0, 26.0);  // one at a time: argument order varies
    const double y = sim::uniform(rng, 4.0, 21.0);
    t.area.center = Eigen::Vector2d(x, y);
    std::size_t count = 0, lo_n = 1, hi_n = 1;
    switch (k % 3) {
      case 0:
        t.kind = hulk::task_kind::static_known;
        count = pick(10, 16);
        hi_n = 3;
        break;
      case 1:
        t.kind = sim::uniform01(rng) < 0.5 ? hulk::task_kind::static_unknown
                                           : hulk::task_kind::static_known;
        count = pick(12, 18);
        hi_n = 2;
        break;
      default:
        t.kind = hulk::task_kind::dynamic_known;
        count = pick(14, 20);
        lo_n = 2;
        hi_n = 3;
        break;
    }
    count = std::min(count, n_subtasks - placed);
    for (std::size_t j = 0; j < count; ++j) {
      const double ang = two_pi * sim::uniform01(rng), r = 3.0 * std::sqrt(sim::uniform01(rng));
      hulk::subtask_spec<2> s;
      s.location = t.area.center + r * Eigen::Vector2d(std::cos(ang), std::sin(ang));
      s.required = pick(lo_n, hi_n);
      s.action = k % 3 == 1
                     ? sim::perception_action
                     : (sim::uniform01(rng) < 0.5 ? sim::delivery_action : sim::grasping_action);
      t.subtasks.push_back(s);
    }
    placed += count;
    tasks.push_back(w->add_task(hulk::task_id{3 * k + 1}, t, sim::scenario_duration()));
  }

  // The fleet, spread over the two bases, types A : B : C = 2 : 3 : 3.
  static constexpr int pattern[8] = {0, 1, 2, 1, 2, 0, 1, 2};
  const Eigen::Vector2d bases[2] = {{3.0, 3.0}, {27.0, 22.0}};
  std::vector<hulk::agent_id> agents;
  for (std::size_t i = 0; i < n_agents; ++i) {
    const double ang = two_pi * sim::uniform01(rng), r = sim::uniform(rng, 0.0, 1.5);
    agents.push_back(w->add_agent(bases[i % 2] + r * Eigen::Vector2d(std::cos(ang), std::sin(ang)),
                                  1.5, sim::fleet_type_capabilities(pattern[i % 8])));
  }

  // Subteams of 8 on the first tasks; plans give each known subtask n_j capable members
  // (round robin), and send a subteam on a hidden task through four points of its region.
  for (std::size_t g = 0; g * subteam_size < n_agents && g < tasks.size(); ++g) {
    const hulk::task_id t = tasks[g];
    std::vector<std::size_t> team;
    for (std::size_t i = g * subteam_size; i < std::min(n_agents, (g + 1) * subteam_size); ++i)
      team.push_back(i);
    for (std::size_t i : team) w->assign(agents[i], t);
    std::vector<std::vector<entry>> plans(team.size());
    const auto& task = w->task(t);
    if (task.kind == hulk::task_kind::static_unknown) {
      for (std::size_t m = 0; m < team.size(); ++m)
        for (int p = 0; p < 4; ++p) {
          const double ang = two_pi * (static_cast<double>(m) + 0.25 * p) / 8.0;
          plans[m].push_back(
              {.time = 0.0,
               .goal = task.area.center + 2.0 * Eigen::Vector2d(std::cos(ang), std::sin(ang))});
        }
    }
    std::size_t next = 0;
    for (std::size_t s : task.known) {
      const auto& sub = w->subtask(hulk::subtask_id{s});
      std::size_t given = 0;
      for (std::size_t tries = 0; tries < team.size() && given < sub.required; ++tries) {
        const std::size_t m = next++ % team.size();
        if (!w->agent(agents[team[m]]).caps.contains(sub.action)) continue;
        plans[m].push_back(
            {.time = 0.0, .goal = sub.location, .action = sub.action, .subtask = sub.id});
        ++given;
      }
    }
    for (std::size_t m = 0; m < team.size(); ++m) w->set_plan(agents[team[m]], std::move(plans[m]));
  }
  w->schedule_random_failures(0.05, 300.0, seed + 7);
  return w;
}

void BM_WorldStep(benchmark::State& state) {
  const auto n_agents = static_cast<std::size_t>(state.range(0));
  const auto n_subtasks = static_cast<std::size_t>(state.range(1));
  std::unique_ptr<world> w = make_world(n_agents, n_subtasks, 42);
  double seconds = 0.0;
  std::size_t steps = 0, events = 0;
  for (auto _ : state) {
    if (w->steps() == steps_per_world) {
      state.PauseTiming();
      w = make_world(n_agents, n_subtasks, 42);
      state.ResumeTiming();
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto evs = w->step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    events += evs.size();
    ++steps;
  }
  state.counters["us_per_step"] = 1e6 * seconds / static_cast<double>(steps);
  state.counters["events_per_step"] = static_cast<double>(events) / static_cast<double>(steps);
}
BENCHMARK(BM_WorldStep)
    ->Args({80, 500})
    ->Args({150, 1319})
    ->Args({600, 5000})
    ->Iterations(2 * steps_per_world)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
