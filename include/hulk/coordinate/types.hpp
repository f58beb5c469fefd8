#pragma once
/// @file
/// The vocabulary of local coordination (paper, Sec. III-B): what a strategy is given (a
/// `local_problem`: the subteam N_k, the task omega_k with its region, known subtasks and
/// duration function, the time), what it is told while the task runs (`event`s), and what
/// it returns (`coordination_result`: local action plans tau_i, eq. of Sec. II-A).
///
/// These types are plain data and views so that the simulator (hulk::sim) and a real fleet
/// can both drive a strategy; the strategies never see hidden subtasks or the world itself.
/// A problem carries the fleet's navigation model T_nav (eq. 8) and, optionally, the user's own
/// agent objects, so that the strategies plan with the travel times the executor will follow
/// (coordinate/navigation.hpp).

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::coordinate {

/// What an agent is doing (the T/W/X modes of the paper's Table I, plus idle and failed).
enum class agent_activity {
  idle,        ///< No plan entry left.
  travelling,  ///< Moving toward the goal of its current plan entry.
  waiting,     ///< At its subtask, waiting for collaborators or for the planned start time.
  executing,   ///< Performing a subtask that has started (or holding a target in capture).
  failed,      ///< Stopped for good.
};

[[nodiscard]] constexpr std::string_view to_string(agent_activity a) noexcept {
  switch (a) {
    case agent_activity::idle:
      return "idle";
    case agent_activity::travelling:
      return "travelling";
    case agent_activity::waiting:
      return "waiting";
    case agent_activity::executing:
      return "executing";
    case agent_activity::failed:
      return "failed";
  }
  return "unknown";
}

/// One element (t, g, a) of a local plan tau_i (paper, Sec. II-A): navigate to `goal` and
/// perform `action` from time `time` on (the executor neither starts the action nor completes a
/// visit before `time`; strategies never plan it before the problem's `not_before`).
/// `subtask` names the subtask the entry serves; an entry without a subtask (invalid id, and
/// an invalid action) is a pure visit, used for exploration points (Sec. III-B, case 2). For a
/// subtask entry the goal is the subtask's location at planning time (for a moving target the
/// executor follows the target).
template <int Dim = 2>
struct plan_entry {
  using vector = Eigen::Matrix<double, Dim, 1>;
  time_point time = 0.0;                   ///< t: planned start of the action (absolute)
  vector goal = basic_agent<Dim>::zero();  ///< g
  action_id action{};                      ///< a (invalid for a visit)
  subtask_id subtask{};                    ///< The subtask served (invalid for a visit)

  [[nodiscard]] bool is_visit() const noexcept { return !subtask.valid(); }
};

/// tau_i of one agent: its remaining entries, in order.
template <int Dim = 2>
struct agent_plan {
  agent_id agent{};
  std::vector<plan_entry<Dim>> entries{};
};

/// One member of the subteam as the strategy sees it: what the executor knows of its state,
/// and the user's own agent object. Models the `Agent` concept.
///
/// `Data` is the user's agent type (any `Agent`, e.g. a robot struct with a ground/aerial
/// kind), or `void` when there is none. Navigation models see `*data` when `Data` is not void,
/// and the state itself otherwise (`navigation_agent`, coordinate/navigation.hpp), so an
/// agent-aware model reads the user's own fields; nothing of the user's type is copied.
template <int Dim = 2, class Data = void>
struct agent_state {
  using vector = Eigen::Matrix<double, Dim, 1>;
  using data_type = Data;
  agent_id id{};
  vector pos = basic_agent<Dim>::zero();
  double speed = 1.5;  ///< m/s (docs/scenario.md); equals the user agent's max speed when it has one
  capability_set caps{};
  bool alive = true;
  agent_activity activity = agent_activity::idle;
  subtask_id engaged{};      ///< The started subtask it is executing, if any
  time_point free_at = 0.0;  ///< When it can start something new (end of `engaged`)
  vector free_pos = basic_agent<Dim>::zero();  ///< Where it will be then
  /// The user's agent this state describes: never null when passed to a strategy, unless
  /// `Data` is void (then unused). It must outlive the call, like the problem's spans.
  const Data* data = nullptr;

  [[nodiscard]] const vector& position() const noexcept { return pos; }
  [[nodiscard]] double max_speed() const noexcept { return speed; }
  [[nodiscard]] capability_set capabilities() const noexcept { return caps; }
  [[nodiscard]] time_point available_time() const noexcept { return free_at; }
  [[nodiscard]] const vector& available_position() const noexcept { return free_pos; }
};

/// The state of a user's agent `a` before anything happened to it: its position, speed,
/// capabilities and availability read through `agent_traits`, `data` pointing at `a` (which
/// must outlive the state), id `agent_id_of(a, index)`.
template <Agent A>
[[nodiscard]] agent_state<position_of<A>::RowsAtCompileTime, A> agent_state_of(const A& a,
                                                                               std::size_t index) {
  agent_state<position_of<A>::RowsAtCompileTime, A> s;
  s.id = agent_id_of(a, index);
  s.pos = agent_traits<A>::position(a);
  s.speed = agent_traits<A>::max_speed(a);
  s.caps = agent_traits<A>::capabilities(a);
  s.free_at = agent_traits<A>::available_time(a);
  s.free_pos = agent_traits<A>::available_position(a);
  s.data = &a;
  return s;
}
/// A state must not point at a temporary.
template <Agent A>
void agent_state_of(const A&&, std::size_t) = delete;

/// Life cycle of a known subtask.
enum class subtask_phase {
  pending,      ///< Not started (or interrupted and back to waiting).
  in_progress,  ///< Started by enough agents (a capture: enough agents within the radius).
  done,
};

/// A known subtask (n_j, a_j, s_j) with its current state. Hidden subtasks of an uncertain
/// task are not listed until detected.
template <int Dim = 2>
struct subtask_state {
  using vector = Eigen::Matrix<double, Dim, 1>;
  subtask_id id{};
  std::size_t required = 1;                    ///< n_j
  action_id action{};                          ///< a_j
  vector location = basic_agent<Dim>::zero();  ///< s_j (now, for a moving target)
  bool moving = false;                         ///< A dynamic subtask (case 3)
  subtask_phase phase = subtask_phase::pending;
  time_point started_at = infinity;    ///< When it started (in progress or done)
  time_point expected_end = infinity;  ///< When it will be done, if in progress
  std::size_t participants = 0;        ///< Agents executing it, if in progress
};

/// Everything a strategy is given at one call: a non-owning view. The spans, the duration
/// function, the navigation model and the agents' `data` must outlive the call; strategies
/// copy what they keep.
///
/// `agents` is the whole subteam in a fixed order for the strategy's lifetime (failed agents
/// stay, with `alive == false`); `subtasks` lists the known subtasks, appended in detection
/// order and never reordered. `Nav` is the navigation model every travel time of the
/// strategies comes from (it must model `LocalNavigationModel<Nav, Dim, Data>`, see
/// coordinate/concepts.hpp); `Data` the user's agent type carried by `agents` (void: none).
template <DurationFunction F = saturating_duration, int Dim = 2,
          class Nav = straight_line_navigation, class Data = void>
struct local_problem {
  using duration_function = F;
  using navigation_model = Nav;
  using agent_data = Data;
  using agent_type = agent_state<Dim, Data>;
  static constexpr int dimension = Dim;

  time_point now = 0.0;
  /// No subtask starts before this time (absolute; -infinity: no constraint). Alg. 1 sets it
  /// when the task belongs to a group that must start together but is split over several
  /// subteams: each subteam gets the group's common start. Agents may travel, and wait, before.
  time_point not_before = -infinity;
  task_kind kind = task_kind::static_known;
  region<Dim> area{};
  std::span<const agent_state<Dim, Data>> agents{};
  std::span<const subtask_state<Dim>> subtasks{};
  const F* eta = nullptr;    ///< eta_k of the task; never null when passed to a strategy
  const Nav* nav = nullptr;  ///< T_nav; null: a default-constructed `Nav` (straight lines)

  /// The earliest time a subtask may start: max(now, not_before).
  [[nodiscard]] time_point earliest_start() const noexcept { return std::max(now, not_before); }
};

/// What happened since the previous call (the events of Sec. III-B and III-C).
enum class event_kind {
  subtask_detected,     ///< A hidden subtask came within sensing range (case 2).
  subtask_started,      ///< Enough agents began it (or a capture dwell began).
  subtask_done,         ///< Completed (or captured).
  subtask_interrupted,  ///< A started subtask lost participants below n_j: pending again.
  targets_moved,        ///< The moving subtasks of the task moved during the step.
  agent_failed,         ///< An agent stopped for good.
  goal_reached,         ///< An agent reached the goal of a visit entry.
  agent_idle,           ///< An agent ran out of plan entries.
  goal_unreachable,     ///< The navigation model says an agent cannot reach its entry's goal.
};

[[nodiscard]] constexpr std::string_view to_string(event_kind k) noexcept {
  switch (k) {
    case event_kind::subtask_detected:
      return "subtask_detected";
    case event_kind::subtask_started:
      return "subtask_started";
    case event_kind::subtask_done:
      return "subtask_done";
    case event_kind::subtask_interrupted:
      return "subtask_interrupted";
    case event_kind::targets_moved:
      return "targets_moved";
    case event_kind::agent_failed:
      return "agent_failed";
    case event_kind::goal_reached:
      return "goal_reached";
    case event_kind::agent_idle:
      return "agent_idle";
    case event_kind::goal_unreachable:
      return "goal_unreachable";
  }
  return "unknown";
}

struct event {
  event_kind kind = event_kind::agent_idle;
  time_point time = 0.0;
  agent_id agent{};      ///< For agent events
  subtask_id subtask{};  ///< For subtask events
  friend bool operator==(const event&, const event&) = default;
};

/// Planning time of a strategy, over the calls that planned (paper, Table I "plan time").
struct planning_stats {
  std::size_t calls = 0;  ///< Calls that computed plans
  duration total = 0.0;   ///< Wall-clock seconds over those calls
  duration max = 0.0;
  duration last = 0.0;
  [[nodiscard]] duration mean() const noexcept {
    return calls == 0 ? 0.0 : total / static_cast<double>(calls);
  }
  void record(duration seconds) noexcept {
    ++calls;
    total += seconds;
    last = seconds;
    if (seconds > max) max = seconds;
  }
};

/// The answer of a strategy to one call.
///
/// `status`: `optimal` (case 1 solved exactly), `feasible` (valid plans, no proof),
/// `infeasible` (the remaining agents cannot finish the task: `unservable` lists the
/// subtasks that lack capable agents; replanning trigger (III) of Sec. III-C; plans for the
/// rest are still given), or a limit status from an exact solve that stopped early.
template <int Dim = 2>
struct [[nodiscard]] coordination_result {
  hulk::status status = hulk::status::feasible;
  /// True when `plans` carries new plans; agents not listed keep theirs. A listed agent with
  /// no entries stops (idle). An agent executing a started subtask finishes it first.
  bool replanned = false;
  /// The strategy believes the task is finished: every known subtask done and, for an
  /// uncertain task, the region fully explored.
  bool task_complete = false;
  std::vector<agent_plan<Dim>> plans{};
  /// Predicted time from the call to the end of the planned work (case 1: the makespan
  /// T_k); infinity when the strategy makes no prediction.
  duration makespan = infinity;
  duration bound = 0.0;  ///< Lower bound on that makespan (0 when unknown)
  double gap = 0.0;      ///< (makespan - bound) / makespan, 0 for an empty plan
  std::vector<subtask_id> unservable{};
  duration planning_time = 0.0;  ///< Wall-clock seconds of this call
};

}  // namespace hulk::coordinate
