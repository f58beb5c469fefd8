#pragma once
// Seeded whole-fleet scripts for the world's tests: agents of the three fleet types, tasks of
// the three kinds under sparse ids given in a shuffled order (some released later), hidden
// subtasks, moving targets, assignments that change, plans that send teammates through the
// same subtasks (so subtasks start and targets are captured), replans of busy agents, random
// and scheduled failures. A script is a list of calls fixed by its seed, independent of the
// world's state, so any world-like type (hulk::sim::world, the naive reference) receives the
// same calls.
#include <hulk/sim.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace fleet_fixture {

namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using vec = Eigen::Vector2d;
using entry = co::plan_entry<2>;

struct release {
  std::size_t step = 0;  // added before this step (0: before the first)
  hulk::task_id id{};
  hulk::task_spec<2> spec{};
  std::size_t first_subtask = 0;  // the world's id of its first subtask
};
struct assignment {
  std::size_t step = 0;
  hulk::agent_id agent{};
  hulk::task_id task{};
};
struct plan {
  std::size_t step = 0;
  hulk::agent_id agent{};
  std::vector<entry> entries{};
};

struct script_options {
  std::size_t agents = 30;
  std::size_t tasks = 8;
  std::size_t steps = 1200;
  std::size_t round = 40;  // steps between replanning rounds
  double alpha = 0.15;     // failure probability within `window`
  double window = 60.0;
  sim::world_options world{};
};

struct script {
  script_options opt{};
  std::vector<std::pair<vec, hulk::capability_set>> agents{};
  std::vector<release> releases{};        // by step
  std::vector<assignment> assignments{};  // by step
  std::vector<plan> plans{};              // by step
  std::vector<std::pair<hulk::agent_id, double>> failures{};
  std::uint64_t failure_seed = 0;
};

inline script make_script(std::uint64_t seed, script_options opt = {}) {
  script s;
  s.opt = opt;
  s.opt.world.seed = seed;
  s.failure_seed = seed * 7919 + 3;
  sim::random_engine rng(seed);
  const double two_pi = 6.283185307179586;
  // Draws go into named values before they build a vector: the order in which function
  // arguments are evaluated differs between compilers.
  auto point = [&](double x0, double x1, double y0, double y1) {
    const double x = sim::uniform(rng, x0, x1);
    const double y = sim::uniform(rng, y0, y1);
    return vec(x, y);
  };
  auto pick = [&](std::size_t lo, std::size_t hi) {
    return lo + static_cast<std::size_t>(sim::uniform01(rng) * static_cast<double>(hi - lo + 1));
  };
  static constexpr int pattern[8] = {0, 1, 2, 1, 2, 0, 1, 2};
  for (std::size_t i = 0; i < opt.agents; ++i) {
    const vec p = i % 2 == 0 ? point(0.0, 30.0, 0.0, 25.0) : (i % 4 == 1 ? vec(3, 3) : vec(27, 22));
    s.agents.push_back({p, sim::fleet_type_capabilities(pattern[i % 8])});
  }

  // Distinct sparse ids in a shuffled order.
  std::vector<std::uint32_t> ids;
  while (ids.size() < opt.tasks) {
    const auto id = static_cast<std::uint32_t>(pick(0, 4999));
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  for (std::size_t k = 0; k < opt.tasks; ++k) {
    release r;
    r.step = k < (opt.tasks * 3) / 5 ? 0 : pick(50, 400);
    r.id = hulk::task_id{ids[k]};
    auto& t = r.spec;
    t.area.radius = 3.0;
    t.area.center = point(4.0, 26.0, 4.0, 21.0);
    std::size_t count = 0, lo_n = 1, hi_n = 3;
    switch (k % 3) {
      case 0:
        t.kind = hulk::task_kind::static_known;
        count = pick(6, 10);
        break;
      case 1:
        t.kind = sim::uniform01(rng) < 0.7 ? hulk::task_kind::static_unknown
                                           : hulk::task_kind::static_known;
        count = pick(6, 10);
        hi_n = 2;
        break;
      default:
        t.kind = hulk::task_kind::dynamic_known;
        count = pick(5, 8);
        lo_n = 2;
        break;
    }
    for (std::size_t j = 0; j < count; ++j) {
      const double ang = two_pi * sim::uniform01(rng), rad = 3.0 * std::sqrt(sim::uniform01(rng));
      hulk::subtask_spec<2> sub;
      sub.location = t.area.center + rad * vec(std::cos(ang), std::sin(ang));
      sub.required = pick(lo_n, hi_n);
      sub.action = k % 3 == 1
                       ? sim::perception_action
                       : (sim::uniform01(rng) < 0.5 ? sim::delivery_action : sim::grasping_action);
      t.subtasks.push_back(sub);
    }
    s.releases.push_back(std::move(r));
  }
  std::stable_sort(s.releases.begin(), s.releases.end(),
                   [](const release& a, const release& b) { return a.step < b.step; });
  std::size_t next_subtask = 0;
  for (auto& r : s.releases) {
    r.first_subtask = next_subtask;
    next_subtask += r.spec.subtasks.size();
  }

  // Assignments and plans, round by round, over the tasks released by then.
  std::vector<std::size_t> works_for(opt.agents, opt.tasks);  // release index; tasks: none
  for (std::size_t step = 0; step < opt.steps; step += opt.round) {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < s.releases.size(); ++k)
      if (s.releases[k].step <= step) out.push_back(k);
    for (std::size_t i = 0; i < opt.agents; ++i) {
      if (step > 0 && sim::uniform01(rng) >= 0.1) continue;
      const std::size_t k = sim::uniform01(rng) < 0.8 ? out[pick(0, out.size() - 1)] : opt.tasks;
      works_for[i] = k;
      s.assignments.push_back(
          {step, hulk::agent_id{i}, k < opt.tasks ? s.releases[k].id : hulk::task_id{}});
    }
    // One order of the subtasks per task and round, so teammates meet at the same subtasks.
    std::vector<std::vector<std::size_t>> orders;
    for (const auto& r : s.releases) {
      std::vector<std::size_t> o(r.spec.subtasks.size());
      for (std::size_t j = 0; j < o.size(); ++j) o[j] = r.first_subtask + j;
      for (std::size_t j = o.size(); j > 1; --j) std::swap(o[j - 1], o[pick(0, j - 1)]);
      orders.push_back(std::move(o));
    }
    const double t0 = static_cast<double>(step) * opt.world.dt;
    for (std::size_t i = 0; i < opt.agents; ++i) {
      if (step > 0 && sim::uniform01(rng) >= 0.5) continue;
      // Unassigned agents cross the map (they must sense nothing); the others serve their
      // task, or now and then another one.
      std::size_t k = works_for[i];
      if (k < opt.tasks && sim::uniform01(rng) < 0.1) k = out[pick(0, out.size() - 1)];
      plan p{.step = step, .agent = hulk::agent_id{i}, .entries = {}};
      if (k == opt.tasks) {
        for (int v = 0; v < 3; ++v)
          p.entries.push_back({.time = 0.0, .goal = point(0.0, 30.0, 0.0, 25.0)});
      } else {
        const auto& r = s.releases[k];
        const auto& o = orders[k];
        const std::size_t first = pick(0, 1), length = pick(2, 5);
        for (std::size_t j = 0; j < length && first + j < o.size(); ++j) {
          if (sim::uniform01(rng) < 0.25) {
            const double ang = two_pi * sim::uniform01(rng);
            p.entries.push_back(
                {.time = 0.0,
                 .goal = r.spec.area.center + 2.0 * vec(std::cos(ang), std::sin(ang))});
          }
          const std::size_t sub = o[first + j];
          const auto& spec = r.spec.subtasks[sub - r.first_subtask];
          const double when = sim::uniform01(rng) < 0.5 ? 0.0 : t0 + sim::uniform(rng, 0.0, 4.0);
          p.entries.push_back({.time = when,
                               .goal = spec.location,
                               .action = spec.action,
                               .subtask = hulk::subtask_id{sub}});
        }
      }
      s.plans.push_back(std::move(p));
    }
  }
  for (int f = 0; f < 2; ++f)
    s.failures.push_back({hulk::agent_id{pick(0, opt.agents - 1)}, sim::uniform(rng, 0.0, 90.0)});
  return s;
}

// Makes the script's calls on a world: `begin` before the first step, `before_step(k)` before
// step k (0-based).
template <class World>
class driver {
 public:
  driver(World& w, const script& s) : w_(w), s_(s) {}

  void begin() {
    for (const auto& [pos, caps] : s_.agents) (void)w_.add_agent(pos, 1.5, caps);
    before_step(0);
    w_.schedule_random_failures(s_.opt.alpha, s_.opt.window, s_.failure_seed);
    for (const auto& [agent, time] : s_.failures) w_.schedule_failure(agent, time);
  }
  void before_step(std::size_t k) {
    for (; r_ < s_.releases.size() && s_.releases[r_].step <= k; ++r_)
      (void)w_.add_task(s_.releases[r_].id, s_.releases[r_].spec, sim::scenario_duration());
    for (; a_ < s_.assignments.size() && s_.assignments[a_].step <= k; ++a_)
      w_.assign(s_.assignments[a_].agent, s_.assignments[a_].task);
    for (; p_ < s_.plans.size() && s_.plans[p_].step <= k; ++p_)
      w_.set_plan(s_.plans[p_].agent, s_.plans[p_].entries);
  }

 private:
  World& w_;
  const script& s_;
  std::size_t r_ = 0, a_ = 0, p_ = 0;
};

// Runs a script on a fresh hulk world and returns every event.
inline std::vector<sim::world_event> trace_of(const script& s) {
  sim::world<> w(s.opt.world);
  driver<sim::world<>> d(w, s);
  d.begin();
  std::vector<sim::world_event> out;
  for (std::size_t k = 0; k < s.opt.steps; ++k) {
    d.before_step(k);
    const auto evs = w.step();
    out.insert(out.end(), evs.begin(), evs.end());
  }
  return out;
}

inline std::size_t count(std::span<const sim::world_event> evs, co::event_kind k) {
  return static_cast<std::size_t>(
      std::count_if(evs.begin(), evs.end(), [&](const auto& e) { return e.event.kind == k; }));
}

}  // namespace fleet_fixture
