#pragma once
/// @file
/// Task and mission states, and the plain-data form of a mission's poset (paper, eq. 3):
/// task names, the `before` pairs (finish before start) and the `together` groups (start at
/// the same time), by local task index. `hulk::ltl::poset` offers the same accessors, so
/// either can be added to a task graph.

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hulk::task {

/// Where a task is in its life (paper, Alg. 1: executing tasks keep their assignment;
/// Sec. III-C.1: a subteam whose local coordination returns infeasible hands its task back).
/// `failed` and `cancelled` are terminal, like `finished`; the transitions between the states
/// are those of `task_graph` (see task_graph.hpp).
enum class task_state : std::uint8_t {
  pending,    ///< Known, not started (or started and reopened).
  executing,  ///< Started, not finished.
  finished,   ///< Done.
  failed,     ///< Can never be done (no capable agents left, or it depends on a failed task).
  cancelled,  ///< Dropped with its mission.
};

[[nodiscard]] constexpr std::string_view to_string(task_state s) noexcept {
  switch (s) {
    case task_state::pending:
      return "pending";
    case task_state::executing:
      return "executing";
    case task_state::finished:
      return "finished";
    case task_state::failed:
      return "failed";
    case task_state::cancelled:
      return "cancelled";
  }
  return "?";
}

/// True for the states a task never leaves: finished, failed, cancelled.
[[nodiscard]] constexpr bool is_terminal(task_state s) noexcept {
  return s == task_state::finished || s == task_state::failed || s == task_state::cancelled;
}

inline std::ostream& operator<<(std::ostream& os, task_state s) { return os << to_string(s); }

/// Where a mission stands, from the states of its tasks (`task_graph::mission_state`).
/// The first terminal outcome wins: a mission fails as soon as one of its tasks fails (the
/// mission can then never be satisfied, whatever its other tasks do), is cancelled when
/// tasks were cancelled and none failed, and is finished when every task finished.
enum class mission_status : std::uint8_t {
  active,     ///< Some task pending or executing, none failed or cancelled.
  finished,   ///< Every task finished.
  failed,     ///< Some task failed (tasks may still be executing or pending).
  cancelled,  ///< Some task cancelled, none failed.
};

[[nodiscard]] constexpr std::string_view to_string(mission_status s) noexcept {
  switch (s) {
    case mission_status::active:
      return "active";
    case mission_status::finished:
      return "finished";
    case mission_status::failed:
      return "failed";
    case mission_status::cancelled:
      return "cancelled";
  }
  return "?";
}

inline std::ostream& operator<<(std::ostream& os, mission_status s) { return os << to_string(s); }

/// What `task_graph::cancel_mission` does with the mission's executing tasks.
enum class executing_policy : std::uint8_t {
  finish,  ///< They count as finished (the subteams completed them, or are let finish).
  abort,   ///< They are cancelled (the subteams were called back).
};

/// The default task payload: nothing.
struct no_payload {
  friend constexpr bool operator==(const no_payload&, const no_payload&) noexcept = default;
};

/// A mission's tasks and their relations as plain data; a model of `MissionPoset`.
struct mission_poset {
  std::vector<std::string> names;                           ///< One per task; may be empty strings.
  std::vector<std::pair<std::size_t, std::size_t>> before;  ///< (a, b): a finishes before b starts.
  std::vector<std::vector<std::size_t>> together;           ///< Groups that start together.

  [[nodiscard]] std::size_t task_count() const noexcept { return names.size(); }
  [[nodiscard]] const std::string& task_name(std::size_t i) const { return names.at(i); }
  [[nodiscard]] const std::vector<std::pair<std::size_t, std::size_t>>& before_pairs()
      const noexcept {
    return before;
  }
  [[nodiscard]] const std::vector<std::vector<std::size_t>>& together_groups() const noexcept {
    return together;
  }
};

}  // namespace hulk::task
