#pragma once
/// @file
/// A fleet-level scenario as plain data: the world, the fleet and its bases, the actions and
/// their base durations, the missions (an sc-LTL formula over its tasks' propositions, a
/// release time or none) with their tasks (paper, eq. 1) and subtasks, the method's
/// parameters and a seed. This is what examples read from and write to JSON
/// (examples/common/scenario_json.hpp; the library itself knows no file format), and what
/// `generate` (paper.hpp) produces for the paper's experiments (Sec. V).
///
/// Every default is a number of docs/scenario.md, marked (paper) when the paper fixes it and
/// (ours) when docs/scenario.md does. Names of fields are the keys of the JSON schema, so an
/// error about `missions[2].tasks[0].radius` points at the same place in both.
///
/// Actions, agent types and subtasks refer to actions by name; `find_action` turns a name
/// into the dense `action_id` the algorithms use (its index in `scenario::actions`).

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::scenario {

/// The paper's primitive actions (paper, Sec. V), in the order of their `action_id`s.
[[nodiscard]] inline std::vector<std::string> paper_actions() {
  return {"perception", "delivery", "grasping"};
}
/// d_a of eta, in s, per action of `paper_actions()` (ours).
[[nodiscard]] inline std::vector<double> paper_base_durations() { return {2.0, 3.0, 4.0}; }
/// The two bases (paper: two bases; their places are ours).
[[nodiscard]] inline std::vector<Eigen::Vector2d> paper_bases() {
  return {Eigen::Vector2d(3.0, 3.0), Eigen::Vector2d(27.0, 22.0)};
}

/// A kind of agent of the fleet and how many there are.
struct agent_type {
  std::string name{};                  ///< e.g. "A"
  std::vector<std::string> actions{};  ///< A_i: the actions it can perform, by name
  double speed = 1.5;                  ///< m/s, maximum speed (paper)
  std::size_t count = 0;               ///< agents of this type
  friend bool operator==(const agent_type&, const agent_type&) = default;
};

/// One subtask (n_j, a_j, s_j) of eq. 1. For a moving target, `location` is where it starts.
struct subtask {
  std::size_t required = 1;                            ///< n_j: capable agents needed at once
  std::string action{};                                ///< a_j, by name
  Eigen::Vector2d location = Eigen::Vector2d::Zero();  ///< s_j, m
  friend bool operator==(const subtask&, const subtask&) = default;
};

/// One task omega_m of eq. 1: a disc region and its subtasks.
struct task {
  /// The proposition naming the task in its mission's formula, unique in the scenario
  /// (`[a-z_][a-z0-9_]*`, e.g. "del_3").
  std::string name{};
  /// What it is, e.g. "delivery", "surveillance", "capture" (free text, for reports).
  std::string label{};
  /// The local case of Sec. III-B: static_known (routing), static_unknown (subtasks hidden
  /// until sensed: exploration), dynamic_known (moving targets: coalitions).
  task_kind kind = task_kind::static_known;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< m
  double radius = 3.0;                               ///< m (ours)
  /// The ground truth. For a static_unknown task the executor hides them until sensed; the
  /// planner must not read them before.
  std::vector<subtask> subtasks{};
  friend bool operator==(const task&, const task&) = default;
};

/// One mission: an sc-LTL formula over the propositions of its tasks (paper, Sec. II-B).
struct mission {
  std::string name{};
  std::string formula{};  ///< hulk::ltl syntax (see ltl/parser.hpp)
  std::vector<task> tasks{};
  /// s; none: drawn from `scenario::releases` by `release_times` (releases.hpp).
  std::optional<double> release{};
  friend bool operator==(const mission&, const mission&) = default;
};

/// Release times of missions without one: the first at 0, then gaps drawn from a normal
/// distribution (paper: mean 30 s, sd 10 s) clipped to at least `min_gap` (ours).
struct release_distribution {
  double mean = 30.0;       ///< s (paper)
  double sd = 10.0;         ///< s (paper)
  double min_gap = 5.0;     ///< s (ours)
  double resolution = 0.1;  ///< s: drawn times are rounded to it, the step dt (ours); 0: none
  friend bool operator==(const release_distribution&, const release_distribution&) = default;
};

/// The world the executor simulates.
struct world_parameters {
  double width = 30.0;                ///< m (paper)
  double height = 25.0;               ///< m (paper)
  double dt = 0.1;                    ///< s, fixed step (ours)
  double time_limit = 600.0;          ///< s (ours)
  double sensing_radius = 2.0;        ///< m: hidden subtasks are detected within it (ours)
  double capture_radius = 1.0;        ///< m (ours)
  double capture_dwell = 1.0;         ///< s a capture must be held (ours)
  double target_speed = 0.5;          ///< m/s of moving targets (paper)
  double target_heading_noise = 1.0;  ///< rad / sqrt(s) of the targets' random walk (ours)
  friend bool operator==(const world_parameters&, const world_parameters&) = default;
};

/// HULK's parameters for this scenario.
struct method_parameters {
  std::size_t horizon = 6;  ///< H (paper)
  /// Replan when more than this share of the H assigned tasks is done (paper: half).
  double replan_fraction = 0.5;
  double redundancy = 3.0;  ///< rho of subteam formation (ours: chosen by a sweep, docs/scenario.md)
  /// Probability that an agent fails for good during the run (paper: 0, 0.05, 0.1).
  double alpha = 0.0;
  double failure_window = 300.0;  ///< s: failure times are uniform in [0, failure_window) (ours)
  friend bool operator==(const method_parameters&, const method_parameters&) = default;
};

/// A whole scenario.
struct scenario {
  std::string name{};
  /// How the scenario was made (a command line); empty when unknown. Not interpreted.
  std::string generated_by{};
  /// Of everything drawn from the scenario: release times here, and the executor's own
  /// randomness (targets, failures) as it chooses to derive it.
  std::uint64_t seed = 1;
  std::vector<std::string> actions = paper_actions();           ///< dense action ids, in order
  std::vector<double> base_durations = paper_base_durations();  ///< d_a per action, s
  /// eta(k) = d_a (floor + (1 - floor) n_j / k) for k >= n_j capable agents (ours: 0.5).
  double duration_floor = 0.5;
  std::vector<agent_type> fleet{};
  std::vector<Eigen::Vector2d> bases = paper_bases();  ///< agents start spread evenly over them
  world_parameters world{};
  release_distribution releases{};
  method_parameters method{};
  std::vector<mission> missions{};
  friend bool operator==(const scenario&, const scenario&) = default;
};

/// The action named `name`: its index in `s.actions`; none when the scenario has no such action.
[[nodiscard]] inline std::optional<action_id> find_action(const scenario& s,
                                                          std::string_view name) {
  for (std::size_t k = 0; k < s.actions.size(); ++k)
    if (s.actions[k] == name) return action_id{k};
  return std::nullopt;
}

/// The capability set of agents of type `t`. Throws `hulk::invalid_argument` for an action
/// the scenario does not know (validate() rules that out).
[[nodiscard]] inline capability_set capabilities(const scenario& s, const agent_type& t) {
  capability_set caps;
  for (const std::string& a : t.actions) {
    const auto id = find_action(s, a);
    if (!id) throw invalid_argument("capabilities: unknown action '" + a + "'");
    caps.insert(*id);
  }
  return caps;
}

/// The scenario's duration function eta (paper, Remark 2).
[[nodiscard]] inline saturating_duration eta(const scenario& s) {
  return saturating_duration(s.base_durations, s.duration_floor);
}

/// The task as the algorithms' plain task type, with its ground-truth subtasks (for a
/// static_unknown task, only the executor should see them). Throws `hulk::invalid_argument`
/// for an action the scenario does not know.
[[nodiscard]] inline task_spec<2> make_task_spec(const scenario& s, const task& t) {
  task_spec<2> out;
  out.name = t.name;
  out.area.center = t.center;
  out.area.radius = t.radius;
  out.kind = t.kind;
  out.subtasks.reserve(t.subtasks.size());
  for (const subtask& j : t.subtasks) {
    const auto id = find_action(s, j.action);
    if (!id) throw invalid_argument("make_task_spec: unknown action '" + j.action + "'");
    out.subtasks.push_back({j.required, *id, j.location});
  }
  return out;
}

/// Sizes of a scenario.
struct scenario_counts {
  std::size_t missions = 0;
  std::size_t tasks = 0;
  std::size_t subtasks = 0;
  std::size_t agents = 0;
  std::size_t unknown_tasks = 0;  ///< static_unknown
  std::size_t dynamic_tasks = 0;  ///< dynamic_known
  friend bool operator==(const scenario_counts&, const scenario_counts&) = default;
};

[[nodiscard]] inline scenario_counts counts(const scenario& s) {
  scenario_counts c;
  c.missions = s.missions.size();
  for (const agent_type& t : s.fleet) c.agents += t.count;
  for (const mission& m : s.missions) {
    c.tasks += m.tasks.size();
    for (const task& t : m.tasks) {
      c.subtasks += t.subtasks.size();
      if (t.kind == task_kind::static_unknown) ++c.unknown_tasks;
      if (t.kind == task_kind::dynamic_known) ++c.dynamic_tasks;
    }
  }
  return c;
}

/// The spelling of a task kind in scenario files: "static_known", "static_unknown",
/// "dynamic_known".
[[nodiscard]] constexpr std::string_view to_string(task_kind k) noexcept {
  switch (k) {
    case task_kind::static_known:
      return "static_known";
    case task_kind::static_unknown:
      return "static_unknown";
    case task_kind::dynamic_known:
      return "dynamic_known";
  }
  return "?";
}

/// The task kind spelt `text` (see `to_string`); none for any other text.
[[nodiscard]] constexpr std::optional<task_kind> parse_task_kind(std::string_view text) noexcept {
  if (text == "static_known") return task_kind::static_known;
  if (text == "static_unknown") return task_kind::static_unknown;
  if (text == "dynamic_known") return task_kind::dynamic_known;
  return std::nullopt;
}

}  // namespace hulk::scenario
