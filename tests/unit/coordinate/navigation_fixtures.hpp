// Shared by the navigation and not-before tests of coordinate and sim: a user's own agent
// type (not coordinate's struct) with a ground/aerial kind, an agent-aware navigation model
// that switches on it, the same times written out again as the tests' independent truth, and
// a strategy wrapper that records what a strategy was given and answered.
#pragma once

#include <hulk/coordinate.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "fixtures.hpp"

namespace nav_fixture {

using vec = Eigen::Vector2d;

enum class kind { ground, aerial };

/// A user's robot: read by hulk through `agent_traits` (its member functions).
struct robot {
  kind type = kind::ground;
  vec at = vec::Zero();
  double speed = 1.5;
  hulk::capability_set caps{};
  int serial = 0;  ///< Data hulk knows nothing about

  [[nodiscard]] const vec& position() const noexcept { return at; }
  [[nodiscard]] double max_speed() const noexcept { return speed; }
  [[nodiscard]] hulk::capability_set capabilities() const noexcept { return caps; }
  [[nodiscard]] hulk::time_point available_time() const noexcept { return 0.0; }
  [[nodiscard]] const vec& available_position() const noexcept { return at; }
};

/// An agent-aware model: aerial robots fly straight, ground robots drive on an axis-aligned
/// street grid (Manhattan distance) and cannot cross the river x = `river_x`.
struct roadmap {
  double river_x = hulk::infinity;
  [[nodiscard]] hulk::duration travel_time(const robot& r, const vec& from, const vec& to) const {
    if (r.type == kind::aerial) return (to - from).norm() / r.speed;
    if ((from.x() > river_x) != (to.x() > river_x)) return hulk::infinity;
    return ((to - from).cwiseAbs().sum()) / r.speed;
  }
};

/// The tests' truth: the same rule, written out again from the coordinates.
inline double truth(const robot& r, const vec& a, const vec& b, double river_x = hulk::infinity) {
  const double dx = std::abs(b.x() - a.x()), dy = std::abs(b.y() - a.y());
  if (r.type == kind::aerial) return std::sqrt(dx * dx + dy * dy) / r.speed;
  if ((a.x() > river_x) != (b.x() > river_x)) return hulk::infinity;
  return (dx + dy) / r.speed;
}

/// `truth` for an agent state that carries a robot.
struct truth_travel {
  double river_x = hulk::infinity;
  template <class State>
  double operator()(const State& s, const vec& a, const vec& b) const {
    return truth(*s.data, a, b, river_x);
  }
};

using robot_problem = hulk::coordinate::local_problem<hulk::saturating_duration, 2, roadmap, robot>;

// Owns what a robot problem views: the robots, their states (which point at the robots: the
// instance moves but does not copy) and the subtasks.
struct robot_instance {
  robot_instance() = default;
  robot_instance(robot_instance&&) = default;
  robot_instance& operator=(robot_instance&&) = default;
  robot_instance(const robot_instance&) = delete;
  robot_instance& operator=(const robot_instance&) = delete;

  std::vector<robot> robots;
  std::vector<hulk::coordinate::agent_state<2, robot>> agents;
  std::vector<hulk::coordinate::subtask_state<2>> subtasks;
  hulk::saturating_duration eta{{2.0, 3.0, 4.0}};
  roadmap nav{};
  double now = 0.0;
  double not_before = -hulk::infinity;

  void finish() {
    agents.clear();
    for (std::size_t i = 0; i < robots.size(); ++i)
      agents.push_back(hulk::coordinate::agent_state_of(robots[i], i));
  }
  [[nodiscard]] robot_problem view() const {
    robot_problem p;
    p.now = now;
    p.not_before = not_before;
    p.agents = agents;
    p.subtasks = subtasks;
    p.eta = &eta;
    p.nav = &nav;
    return p;
  }
};

inline robot_instance random_robots(std::mt19937& rng, int n, int m, int max_required) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  robot_instance in;
  const vec center(12.0, 9.0);
  for (int i = 0; i < n; ++i) {
    robot r;
    r.type = i % 3 == 0 ? kind::aerial : kind::ground;
    const double ang = 6.283185307179586 * unit(rng), rad = 3.0 + 5.0 * unit(rng);
    r.at = center + rad * vec(std::cos(ang), std::sin(ang));
    r.speed = unit(rng) < 0.3 ? 1.0 : 1.5;
    r.caps = coord_fixture::type_caps(i % 3 == 2 ? 2 : static_cast<int>(unit(rng) * 3.0));
    r.caps.insert(coord_fixture::delivery);
    r.serial = 100 + i;
    in.robots.push_back(r);
  }
  for (int j = 0; j < m; ++j) {
    hulk::coordinate::subtask_state<2> s;
    s.id = hulk::subtask_id{j};
    s.action = unit(rng) < 0.5 ? coord_fixture::delivery : coord_fixture::grasping;
    s.required = 1 + static_cast<std::size_t>(unit(rng) * max_required);
    const double ang = 6.283185307179586 * unit(rng), rad = 3.0 * std::sqrt(unit(rng));
    s.location = center + rad * vec(std::cos(ang), std::sin(ang));
    in.subtasks.push_back(s);
  }
  in.finish();
  return in;
}

/// What a strategy was given at one call (copied) and what it answered.
template <class AgentState>
struct recorded_call {
  double now = 0.0;
  double not_before = -hulk::infinity;
  std::vector<AgentState> agents{};
  std::vector<hulk::coordinate::subtask_state<2>> subtasks{};
  hulk::coordinate::coordination_result<2> answer{};
  bool data_is_the_worlds = true;  ///< Every agent's `data` pointed where the caller said
};

/// Wraps a strategy and records its calls that replanned; models `CoordinationStrategy` for
/// problems whose agents are `AgentState`s. `expected_data` (optional) lists, per agent of the
/// problem, the user object the caller keeps for it.
template <class S, class AgentState = hulk::coordinate::agent_state<2, robot>>
struct recording {
  S inner{};
  std::vector<recorded_call<AgentState>> calls{};
  std::vector<const void*> expected_data{};

  template <class Problem>
  hulk::coordinate::coordination_result<2> plan(const Problem& p) {
    return keep(p, inner.plan(p));
  }
  template <class Problem>
  hulk::coordinate::coordination_result<2> update(const Problem& p,
                                                  std::span<const hulk::coordinate::event> ev) {
    return keep(p, inner.update(p, ev));
  }
  [[nodiscard]] const hulk::coordinate::planning_stats& stats() const { return inner.stats(); }
  [[nodiscard]] hulk::duration last_planning_time() const { return inner.last_planning_time(); }

 private:
  template <class Problem>
  hulk::coordinate::coordination_result<2> keep(const Problem& p,
                                                hulk::coordinate::coordination_result<2> r) {
    if (r.replanned) {
      recorded_call<AgentState> c;
      c.now = p.now;
      c.not_before = p.not_before;
      c.agents.assign(p.agents.begin(), p.agents.end());
      c.subtasks.assign(p.subtasks.begin(), p.subtasks.end());
      c.answer = r;
      for (std::size_t i = 0; i < p.agents.size() && i < expected_data.size(); ++i)
        c.data_is_the_worlds = c.data_is_the_worlds && p.agents[i].data == expected_data[i];
      calls.push_back(std::move(c));
    }
    return r;
  }
};

}  // namespace nav_fixture
