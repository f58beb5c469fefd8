#pragma once
/// @file
/// Internals of the task life cycle of `task_graph` (task_graph.hpp): the message of an
/// illegal transition, and which tasks a failure takes with it (the cascade of
/// `task_graph::fail`). Plain functions over the graph's vectors, so that the class keeps
/// only the checks and the commit.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/task/mission_poset.hpp"

namespace hulk::task::detail {

/// "task_graph::<op>: <who> is <state>; <rule>": one shape for every illegal transition, so
/// that a log line names the operation, the task, where it is and what the operation needs.
[[nodiscard]] inline invalid_argument transition_error(std::string_view op, const std::string& who,
                                                       task_state state, std::string_view rule) {
  return invalid_argument("task_graph::" + std::string(op) + ": " + who + " is " +
                          std::string(to_string(state)) + "; " + std::string(rule));
}

/// Why a task fails in the cascade of `task_graph::fail`.
enum class failure_cause : std::uint8_t {
  requested,    ///< The task `fail` was called on.
  depends_on,   ///< It must start after `because` (transitively) finished.
  starts_with,  ///< It must start together with `because`.
};

struct cascade_entry {
  task_id task;
  failure_cause cause = failure_cause::requested;
  task_id because = task_id::invalid();  ///< The failed task the reason names.
};

/// The tasks that fail with `t`, `t` first. A failed task never finishes, so the pending
/// tasks that must start after it cannot start, and a pending task that must start together
/// with a failed one cannot start either: the closure of both rules. The queue is processed
/// in order; each failed task `s` fails first its pending transitive successors (reason:
/// depends on `s`), by increasing id, then its pending together partners (reason: starts
/// together with `s`), which join the queue. So every task after `t` names `t`, and a task
/// names the first failed task, in that order, that it depends on or starts with.
/// Executing and terminal tasks are never added (an executing partner keeps running).
[[nodiscard]] inline std::vector<cascade_entry> failure_cascade(
    task_id t, std::span<const task_state> states,
    const std::vector<std::vector<task_id>>& successors,
    const std::vector<std::vector<task_id>>& groups) {
  const std::size_t n = states.size();
  std::vector<char> failing(n, 0);
  std::vector<cascade_entry> out{{t, failure_cause::requested, task_id::invalid()}};
  failing[t.index()] = 1;
  std::vector<char> seen(n, 0);
  std::vector<task_id> stack;
  std::vector<task_id> after;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const task_id s = out[k].task;
    // Transitive successors of s, whatever their state (the relation, not the states,
    // says who must wait for s).
    std::fill(seen.begin(), seen.end(), 0);
    after.clear();
    stack.assign(successors[s.index()].begin(), successors[s.index()].end());
    while (!stack.empty()) {
      const task_id u = stack.back();
      stack.pop_back();
      if (seen[u.index()]) continue;
      seen[u.index()] = 1;
      after.push_back(u);
      stack.insert(stack.end(), successors[u.index()].begin(), successors[u.index()].end());
    }
    std::sort(after.begin(), after.end());
    for (task_id u : after) {
      if (states[u.index()] != task_state::pending || failing[u.index()]) continue;
      failing[u.index()] = 1;
      out.push_back({u, failure_cause::depends_on, s});
    }
    for (task_id u : groups[s.index()]) {
      if (states[u.index()] != task_state::pending || failing[u.index()]) continue;
      failing[u.index()] = 1;
      out.push_back({u, failure_cause::starts_with, s});
    }
  }
  return out;
}

}  // namespace hulk::task::detail
