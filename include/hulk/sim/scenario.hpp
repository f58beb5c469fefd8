#pragma once
/// @file
/// Seeded local scenarios after docs/scenario.md: one task of the paper's three kinds and a
/// subteam arriving at its region, for tests, benchmarks and examples of local coordination.
///
///  - Actions: 0 perception, 1 delivery, 2 grasping; base durations 2, 3, 4 s with
///    eta(k) = d_a (0.5 + 0.5 n_j / k).
///  - Fleet types (paper, Sec. V): A {perception, delivery}, B {perception, grasping},
///    C {delivery, grasping}, in the ratio 20 : 30 : 30, all at 1.5 m/s.
///  - Regions: discs of radius 3 m inside the 30 m x 25 m map, at least 1 m from its border.
///  - Delivery: n_j in 1..3, delivery or grasping, known and static. Surveillance: n_j in
///    1..2, perception, hidden until sensed (static, unknown). Capture: n_j in 2..3, delivery
///    or grasping, moving targets (dynamic, known).
///  - The subteam starts spread around the region, 3 to 5 m from its centre (it has just
///    arrived, as at the start of a local coordination).

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/sim/random.hpp"
#include "hulk/sim/world.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::sim {

inline constexpr action_id perception_action{0u};
inline constexpr action_id delivery_action{1u};
inline constexpr action_id grasping_action{2u};

/// The capabilities of fleet type 0 (A), 1 (B) or 2 (C).
[[nodiscard]] inline capability_set fleet_type_capabilities(int type) {
  switch (type) {
    case 0:
      return capability_set{perception_action, delivery_action};
    case 1:
      return capability_set{perception_action, grasping_action};
    default:
      return capability_set{delivery_action, grasping_action};
  }
}

/// eta of docs/scenario.md.
[[nodiscard]] inline saturating_duration scenario_duration() {
  return saturating_duration({2.0, 3.0, 4.0}, 0.5);
}

/// The paper's three task kinds.
enum class scenario_task { delivery, surveillance, capture };

struct local_scenario_options {
  scenario_task kind = scenario_task::delivery;
  std::size_t agents = 20;
  std::size_t subtasks = 13;
  std::uint64_t seed = 1;
  double map_width = 30.0;     ///< m
  double map_height = 25.0;    ///< m
  double region_radius = 3.0;  ///< m
  double margin = 1.0;         ///< m between a region and the map border
  double speed = 1.5;          ///< m/s
};

struct local_scenario {
  task_spec<2> task{};
  std::vector<basic_agent<2>> agents{};
  saturating_duration eta = scenario_duration();
};

/// A seeded scenario (see the file comment).
[[nodiscard]] inline local_scenario make_local_scenario(const local_scenario_options& opt) {
  random_engine rng(opt.seed);
  local_scenario sc;
  const double lo = opt.margin + opt.region_radius;
  sc.task.area.radius = opt.region_radius;
  // Drawn one at a time: the order in which function arguments are evaluated is unspecified
  // (g++ and clang++ differ), and a seed must give one scenario everywhere. y comes first, as
  // g++ drew it when both were arguments, so that its scenarios stay what they were.
  const double cy = uniform(rng, lo, opt.map_height - lo);
  const double cx = uniform(rng, lo, opt.map_width - lo);
  sc.task.area.center = Eigen::Vector2d(cx, cy);
  const double two_pi = 6.283185307179586;
  auto in_disc = [&] {
    const double ang = two_pi * uniform01(rng), r = opt.region_radius * std::sqrt(uniform01(rng));
    return Eigen::Vector2d(sc.task.area.center + r * Eigen::Vector2d(std::cos(ang), std::sin(ang)));
  };
  auto pick = [&](std::size_t lo_n, std::size_t hi_n) {
    return lo_n + static_cast<std::size_t>(uniform01(rng) * static_cast<double>(hi_n - lo_n + 1));
  };
  switch (opt.kind) {
    case scenario_task::delivery:
      sc.task.name = "delivery";
      sc.task.kind = task_kind::static_known;
      break;
    case scenario_task::surveillance:
      sc.task.name = "surveillance";
      sc.task.kind = task_kind::static_unknown;
      break;
    case scenario_task::capture:
      sc.task.name = "capture";
      sc.task.kind = task_kind::dynamic_known;
      break;
  }
  for (std::size_t j = 0; j < opt.subtasks; ++j) {
    subtask_spec<2> s;
    s.location = in_disc();
    switch (opt.kind) {
      case scenario_task::delivery:
        s.required = pick(1, 3);
        s.action = uniform01(rng) < 0.5 ? delivery_action : grasping_action;
        break;
      case scenario_task::surveillance:
        s.required = pick(1, 2);
        s.action = perception_action;
        break;
      case scenario_task::capture:
        s.required = pick(2, 3);
        s.action = uniform01(rng) < 0.5 ? delivery_action : grasping_action;
        break;
    }
    sc.task.subtasks.push_back(s);
  }
  static constexpr int pattern[8] = {0, 1, 2, 1, 2, 0, 1, 2};  // A : B : C = 2 : 3 : 3
  for (std::size_t i = 0; i < opt.agents; ++i) {
    basic_agent<2> a;
    a.id = agent_id{i};
    const double ang = two_pi * uniform01(rng), r = uniform(rng, 3.0, 5.0);
    a.pos = sc.task.area.center + r * Eigen::Vector2d(std::cos(ang), std::sin(ang));
    a.free_pos = a.pos;
    a.speed = opt.speed;
    a.caps = fleet_type_capabilities(pattern[i % 8]);
    sc.agents.push_back(a);
  }
  return sc;
}

/// The scenario's task and agents added to `w`.
struct placed_scenario {
  task_id task{};
  std::vector<agent_id> subteam{};
};

/// Any world of the scenario's duration function: its navigation model moves the agents, and
/// a world with a user agent type keeps each agent as one made from the scenario's
/// `basic_agent<2>`.
template <class Nav, class Data>
[[nodiscard]] placed_scenario place(world<saturating_duration, 2, Nav, Data>& w,
                                    const local_scenario& sc) {
  placed_scenario out;
  out.task = w.add_task(sc.task, sc.eta);
  for (const auto& a : sc.agents) out.subteam.push_back(w.add_agent(a));
  return out;
}

}  // namespace hulk::sim
