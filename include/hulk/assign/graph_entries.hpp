#pragma once
/// @file
/// From the task graph G_t (hulk::task::task_graph, paper Sec. III-A.1) to the entries the
/// assignment search reads: every unfinished task with its state, `before` predecessors and
/// together group; executing tasks carry the expected end that the caller supplies.

#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "hulk/assign/types.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/task_graph.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::assign {

/// Entries for the unfinished tasks of `graph`, whose payloads are the tasks (`Task`).
/// `expected_end(t)` is asked for each executing task and must be a real, finite estimate
/// (the successors of an executing task cannot start before it): there is no default, and
/// `hulk::invalid_argument` is thrown for a non-finite answer. Finished predecessors are
/// dropped (they constrain nothing any more; the task graph fails the dependents of a failed
/// task, so no pending task follows a failed or cancelled one). Only the pending members of a
/// together group still have to start together. The entries point into the graph's payloads, so the
/// graph must outlive them and must not change while they are used.
template <Task T, class ExpectedEnd>
requires std::is_invocable_r_v<time_point, const ExpectedEnd&, task_id>
[[nodiscard]] std::vector<task_entry<T>> entries_from_graph(const hulk::task::task_graph<T>& graph,
                                                            const ExpectedEnd& expected_end) {
  std::vector<task_entry<T>> out;
  std::map<task_id, int> group_of;
  int groups = 0;
  for (task_id t : graph.unfinished()) {
    task_entry<T> e;
    e.id = t;
    e.task = &graph.payload(t);
    e.state = graph.state(t);
    if (e.state == task_state::executing) {
      e.expected_end = expected_end(t);
      if (!std::isfinite(e.expected_end))
        throw invalid_argument("entries_from_graph: executing task " + std::to_string(t.value()) +
                               " has no finite expected end");
    }
    for (task_id p : graph.predecessors(t))
      if (graph.state(p) == task_state::pending || graph.state(p) == task_state::executing)
        e.before.push_back(p);
    if (e.state == task_state::pending) {
      std::size_t pending = 0;
      for (task_id m : graph.together_group(t)) pending += graph.state(m) == task_state::pending;
      if (pending > 1) {
        const auto it = group_of.find(t);
        if (it == group_of.end()) {
          for (task_id m : graph.together_group(t)) group_of[m] = groups;
          e.together_group = groups++;
        } else {
          e.together_group = it->second;
        }
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace hulk::assign
