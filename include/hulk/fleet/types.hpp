#pragma once
/// @file
/// The fleet level's vocabulary as plain data (paper, Sec. III-C: online execution and
/// adaptation): what the coordinator is told (missions released, and through the
/// executor's observations time, subtask and task progress, agent failures), what it
/// answers (commands: local plans per agent and which task each agent works for), what a
/// fleet planner returns (subteams with ids, members and task sequences), and the trace of
/// a run (one record per release, plan, start, completion, failure and replan).
///
/// One id authority per kind of thing: task ids come from the coordinator's task graph (the
/// executor registers tasks under the ids `release` returns), agent ids from the fleet the
/// coordinator is built with, subteam ids from the coordinator's counter, subtask ids from
/// the executor (it detects hidden subtasks).

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hulk/coordinate/types.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::fleet {

/// A collaborative task as the coordinator keeps it (paper eq. 1): its name (the
/// proposition that names it), region, local case, known (or estimated) subtasks, and its
/// own duration function eta_m. Models `hulk::Task`.
template <int Dim = 2, DurationFunction F = saturating_duration>
struct fleet_task {
  std::string name{};
  region<Dim> area{};
  task_kind kind = task_kind::static_known;
  /// Known subtasks; for a task with hidden subtasks (static_unknown) the planner's estimate
  /// (the executor detects the real ones).
  std::vector<subtask_spec<Dim>> subtasks{};
  /// The last `estimated_subtasks` entries of `subtasks` are the planner's estimate of hidden
  /// ones, not detected subtasks (0 for known tasks). A subtask-level planner that sees only
  /// what was detected (the C-MILP-2 and SAMP-2 baselines) skips them.
  std::size_t estimated_subtasks = 0;
  F eta{};

  [[nodiscard]] const Eigen::Matrix<double, Dim, 1>& center() const noexcept { return area.center; }
  [[nodiscard]] double radius() const noexcept { return area.radius; }
};

/// A mission released to the fleet (paper, Sec. II-B): an sc-LTL formula over propositions,
/// each naming one task.
template <int Dim = 2, DurationFunction F = saturating_duration>
struct mission_release {
  mission_id id{};
  std::string formula{};
  std::vector<fleet_task<Dim, F>> tasks{};  ///< One per proposition, `name` = the proposition
};

/// What `coordinator::release` answers. `status`: optimal (decomposed), or invalid_input
/// (with `message`) for a formula that does not parse, is not sc-LTL, names a proposition
/// without a task, or has no sound poset; nothing is added then.
struct [[nodiscard]] release_result {
  hulk::status status = hulk::status::invalid_input;
  std::string message{};
  /// The tasks of the chosen poset with the ids the task graph gave them (the executor must
  /// register each under this id); propositions the poset does not need get none.
  std::vector<std::pair<std::string, task_id>> tasks{};
  std::size_t before_pairs = 0;     ///< Covering finish-before-start pairs of the poset
  std::size_t together_groups = 0;  ///< Groups that start together
  std::size_t posets_found = 0;     ///< Alternatives the extraction returned
  duration time_s = 0.0;            ///< Automaton + posets, wall clock
};

/// One subteam of a fleet plan.
struct planned_team {
  team_id id{};
  bool existing = false;              ///< An existing subteam (executing a task) extended
  std::vector<task_id> tasks{};       ///< New tasks, in order (the executing one excluded)
  std::vector<agent_id> members{};    ///< Every member, pinned ones included
  std::vector<time_point> start{};    ///< Estimated start of each task (may be empty)
  std::vector<time_point> end{};      ///< Estimated end of each task (may be empty)
};

/// What a fleet planner returns (paper Alg. 1's output: subteams, members, task sequences).
/// `status`: optimal / a limit status with a usable plan / infeasible (nothing can be
/// assigned now) / numerical_error.
struct [[nodiscard]] fleet_plan {
  hulk::status status = hulk::status::infeasible;
  std::vector<planned_team> teams{};
  std::vector<task_id> unassignable{};  ///< Pending tasks beyond the usable fleet
  double predicted_makespan = infinity;
  std::size_t work = 0;  ///< Work units spent (search nodes, pivots...), for the trace
  std::string message{};
};

/// What the coordinator asks the executor to do after an update.
template <int Dim = 2>
struct commands {
  /// New local plans tau_i; an agent listed with no entries stops (idle).
  std::vector<coordinate::agent_plan<Dim>> plans{};
  /// The task each listed agent works for now (invalid: none); the executor lets an
  /// agent sense only its own task's hidden subtasks.
  std::vector<std::pair<agent_id, task_id>> assignments{};
  [[nodiscard]] bool empty() const noexcept { return plans.empty() && assignments.empty(); }
};

/// Why a replan happened (paper, Sec. III-C: conditions I-III, plus two of ours).
enum class trigger : std::uint8_t {
  initial,          ///< The first plan
  half_done,        ///< (I) more than half of the tasks of the last plan are done
  new_mission,      ///< (II) a mission was released
  infeasible,       ///< (III) a local strategy reported infeasible (its task reopened)
  agent_failed,     ///< An agent failed
  idle_fleet,       ///< Ours: tasks wait, no subteam holds any, and the fleet changed
};

[[nodiscard]] constexpr std::string_view to_string(trigger t) noexcept {
  switch (t) {
    case trigger::initial:
      return "initial";
    case trigger::half_done:
      return "half_done";
    case trigger::new_mission:
      return "new_mission";
    case trigger::infeasible:
      return "infeasible";
    case trigger::agent_failed:
      return "agent_failed";
    case trigger::idle_fleet:
      return "idle_fleet";
  }
  return "unknown";
}

/// One record of a run's trace (what a trace file holds as one JSON line).
struct trace_record {
  enum class kind : std::uint8_t {
    mission_released,  ///< mission, text (formula), tasks (the poset's) and names, pairs, groups
    replan,            ///< trigger, status, duration, work
    team_formed,       ///< team, agents (members), tasks (sequence), existing
    task_started,      ///< task, team, agents (members at start), time = common start
    task_finished,     ///< task, team
    task_reopened,     ///< task, team (its local strategy reported infeasible)
    task_failed,       ///< task, text (reason)
    agent_failed,      ///< agents = {the agent}
    mission_done,      ///< mission, value = response time, flag = accepted by its automaton
    local_plan,        ///< task, team, agents (those given plans), duration (planning time)
  };
  kind what = kind::replan;
  time_point time = 0.0;
  mission_id mission{};
  task_id task{};
  team_id team{};
  std::vector<agent_id> agents{};
  std::vector<task_id> tasks{};
  std::vector<std::string> names{};                      ///< mission_released: the tasks' propositions
  std::vector<std::pair<task_id, task_id>> before{};    ///< mission_released: finish-before-start
  std::vector<std::vector<task_id>> together{};          ///< mission_released: start together
  std::string text{};
  trigger why = trigger::initial;
  hulk::status status = hulk::status::optimal;
  duration elapsed = 0.0;  ///< Wall clock of a planning call (not part of the replayable trace)
  double value = 0.0;
  std::size_t work = 0;
  bool flag = false;
};

[[nodiscard]] constexpr std::string_view to_string(trace_record::kind k) noexcept {
  switch (k) {
    case trace_record::kind::mission_released:
      return "mission_released";
    case trace_record::kind::replan:
      return "replan";
    case trace_record::kind::team_formed:
      return "team_formed";
    case trace_record::kind::task_started:
      return "task_started";
    case trace_record::kind::task_finished:
      return "task_finished";
    case trace_record::kind::task_reopened:
      return "task_reopened";
    case trace_record::kind::task_failed:
      return "task_failed";
    case trace_record::kind::agent_failed:
      return "agent_failed";
    case trace_record::kind::mission_done:
      return "mission_done";
    case trace_record::kind::local_plan:
      return "local_plan";
  }
  return "unknown";
}

/// Planning-time statistics (paper, Table I: mean and max plan time), wall clock.
struct timing {
  std::size_t calls = 0;
  duration total = 0.0;
  duration max = 0.0;
  void record(duration s) noexcept {
    ++calls;
    total += s;
    if (s > max) max = s;
  }
  [[nodiscard]] duration mean() const noexcept { return calls == 0 ? 0.0 : total / static_cast<double>(calls); }
};

}  // namespace hulk::fleet
