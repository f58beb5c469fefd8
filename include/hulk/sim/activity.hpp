#pragma once
/// @file
/// Activity accounting of the world (paper, Table I: time-averaged numbers of travelling,
/// waiting and executing agents; Fig. 4: agent modes over time): counts of agents in each
/// `coordinate::agent_activity`, their time integrals in agent-seconds, overall and per agent
/// type (an agent's type is its capability set, as the fleet's types A, B, C of Sec. V), and
/// timeline records for plots.

#include <array>
#include <cstddef>
#include <vector>

#include "hulk/coordinate/types.hpp"
#include "hulk/core/action.hpp"
#include "hulk/core/units.hpp"

namespace hulk::sim {

/// The number of `coordinate::agent_activity` values (idle, travelling, waiting, executing,
/// failed).
inline constexpr std::size_t activity_kinds = 5;

/// The position of an activity in the arrays below (its enumerator's value).
[[nodiscard]] constexpr std::size_t activity_slot(coordinate::agent_activity a) noexcept {
  return static_cast<std::size_t>(a);
}

/// How many agents are in each activity.
struct activity_counts {
  std::array<std::size_t, activity_kinds> agents{};  ///< By `activity_slot`

  [[nodiscard]] constexpr std::size_t operator[](coordinate::agent_activity a) const noexcept {
    return agents[activity_slot(a)];
  }
  [[nodiscard]] constexpr std::size_t total() const noexcept {
    std::size_t n = 0;
    for (std::size_t c : agents) n += c;
    return n;
  }
  friend constexpr bool operator==(const activity_counts&, const activity_counts&) = default;
};

/// Agent-seconds spent in each activity (the integral over time of `activity_counts`).
struct activity_seconds {
  std::array<double, activity_kinds> agent_seconds{};  ///< By `activity_slot`

  [[nodiscard]] constexpr double operator[](coordinate::agent_activity a) const noexcept {
    return agent_seconds[activity_slot(a)];
  }
  friend constexpr bool operator==(const activity_seconds&, const activity_seconds&) = default;
};

/// The counts of one agent type.
struct type_activity_counts {
  capability_set caps{};  ///< The type: agents with exactly these capabilities
  activity_counts counts{};
  friend bool operator==(const type_activity_counts&, const type_activity_counts&) = default;
};

/// The agent-seconds of one agent type.
struct type_activity_seconds {
  capability_set caps{};
  activity_seconds seconds{};
  friend bool operator==(const type_activity_seconds&, const type_activity_seconds&) = default;
};

/// The counts at one time, overall and per type (types in the order their first agent was
/// added).
struct activity_snapshot {
  time_point time = 0.0;
  activity_counts overall{};
  std::vector<type_activity_counts> by_type{};
};

/// What the world accumulated over its steps: each step adds dt times the counts it ends with.
/// `average(a)` is the time-averaged number of agents in `a` (Table I's T/W/X agents).
struct activity_totals {
  duration elapsed = 0.0;  ///< Simulated seconds accounted (steps x dt)
  activity_seconds overall{};
  std::vector<type_activity_seconds> by_type{};  ///< Same order as `activity_snapshot`

  [[nodiscard]] double average(coordinate::agent_activity a) const noexcept {
    return elapsed > 0.0 ? overall[a] / elapsed : 0.0;
  }
};

/// One point of the timeline (`world_options::record_every`).
struct activity_record {
  time_point time = 0.0;
  activity_counts counts{};
  friend bool operator==(const activity_record&, const activity_record&) = default;
};

}  // namespace hulk::sim
