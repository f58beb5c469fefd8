#pragma once
/// @file
/// The plain data of the headless world (world.hpp): its options, its events, and the agents,
/// subtasks and tasks it exposes read-only (`world::agents()`, `subtasks()`, `tasks()`), and
/// the storage of the local problems it hands out.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hulk/coordinate/types.hpp"
#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::sim {

/// Knobs of the world (docs/scenario.md defaults).
struct world_options {
  duration dt = 0.1;                  ///< s, fixed step
  double sensing_radius = 2.0;        ///< m: hidden subtasks are detected within it
  double capture_radius = 1.0;        ///< m
  duration capture_dwell = 1.0;       ///< s a capture must be held
  double target_speed = 0.5;          ///< m/s of moving targets
  double target_heading_noise = 1.0;  ///< rad / sqrt(s) of the targets' random walk
  double arrival_tolerance = 1e-6;    ///< m: an agent this close to its goal is on it
  double time_tolerance = 1e-9;       ///< s: times this close are equal
  std::uint64_t seed = 1;             ///< Of the targets' random walk
  duration record_every = 1.0;        ///< s between records of `timeline()`; 0: no timeline
};

/// A world event: a coordination event and the task it concerns (invalid for agent events).
struct world_event {
  coordinate::event event{};
  task_id task{};
  friend bool operator==(const world_event&, const world_event&) = default;
};

template <int Dim = 2>
struct world_agent {
  using vector = Eigen::Matrix<double, Dim, 1>;
  agent_id id{};
  vector pos = basic_agent<Dim>::zero();
  double speed = 1.5;
  capability_set caps{};
  task_id task{};  ///< The task it works for (`world::assign`); invalid: none
  bool alive = true;
  time_point fails_at = infinity;
  std::vector<coordinate::plan_entry<Dim>> plan{};
  std::size_t cursor = 0;  ///< Current entry
  subtask_id engaged{};    ///< Started static subtask it executes
  coordinate::agent_activity activity = coordinate::agent_activity::idle;
  bool idle_reported = true;  ///< An agent_idle event was sent since the plan ran out
  // The current leg of rule 3: from where, to where, since when, and for how long.
  bool leg_open = false;
  vector leg_from = basic_agent<Dim>::zero();
  vector leg_to = basic_agent<Dim>::zero();
  time_point leg_start = 0.0;
  duration leg_time = infinity;  ///< T_nav of the leg; infinity: it cannot get there

  [[nodiscard]] const coordinate::plan_entry<Dim>* current() const noexcept {
    return cursor < plan.size() ? &plan[cursor] : nullptr;
  }
};

template <int Dim = 2>
struct world_subtask {
  using vector = Eigen::Matrix<double, Dim, 1>;
  subtask_id id{};
  task_id task{};
  std::size_t required = 1;
  action_id action{};
  vector location = basic_agent<Dim>::zero();
  vector heading = basic_agent<Dim>::zero();  ///< Unit heading of a moving target
  bool moving = false;
  bool hidden = false;
  coordinate::subtask_phase phase = coordinate::subtask_phase::pending;
  time_point detected_at = infinity;
  time_point started_at = infinity;
  time_point expected_end = infinity;
  time_point done_at = infinity;
  std::vector<std::size_t> participants{};  ///< Agent indices
};

template <DurationFunction F, int Dim = 2>
struct world_task {
  task_id id{};
  std::string name{};
  region<Dim> area{};
  task_kind kind = task_kind::static_known;
  F eta{};
  std::vector<std::size_t> subtasks{};  ///< All, by world index
  std::vector<std::size_t> known{};     ///< Known ones, in detection order
};

/// Storage for the views `world::view` returns.
template <int Dim = 2, class Data = void>
struct problem_buffers {
  std::vector<coordinate::agent_state<Dim, Data>> agents{};
  std::vector<coordinate::subtask_state<Dim>> subtasks{};
};

}  // namespace hulk::sim
