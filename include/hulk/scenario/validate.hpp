#pragma once
/// @file
/// The checks a scenario passes where it enters (a file, a generator, a hand-built struct),
/// so that later layers can trust it. `validate` throws `hulk::invalid_argument` for the
/// first problem, with a message `<field path>: <what is wrong>` whose path is the JSON path
/// of the field (e.g. `missions[2].tasks[0].subtasks[3].required: must be >= 1`), on one
/// line (control characters of quoted names are written as \xNN).
///
/// Checked, in this order:
///  1. `name` is not empty; `actions` are non-empty, distinct and at most `max_actions`;
///     one positive `base_durations` entry per action; `duration_floor` in [0, 1].
///  2. `world`: width, height, dt, time limit, sensing and capture radii positive; dwell,
///     target speed and heading noise non-negative; `time_limit / dt` at most `max_steps`.
///  3. `fleet`: at least one type; names non-empty and distinct; actions known, distinct,
///     at least one; speed and count positive; at most `max_agents` agents in all. `bases`:
///     at least one, inside the map.
///  4. `releases` (mean, sd, min_gap, resolution) and `method` (horizon >= 1,
///     replan_fraction and alpha in [0, 1], redundancy >= 0, failure_window > 0).
///  5. Missions, at least one: names non-empty and distinct; a given release finite and
///     >= 0; the formula parses and is syntactically co-safe (hulk::ltl); at least one task;
///     per task: name a proposition (`[a-z_][a-z0-9_]*`), unique in the scenario and used
///     in the mission's formula; label non-empty; radius positive; the region inside the
///     map; at least one subtask, each with n_j >= 1, a known action, at most as many
///     agents as the fleet has that can perform the action, and its location inside the
///     region. Every proposition of the formula names a task of the mission.
/// Every number must be finite. Containment allows `tolerance`.

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>

#include "hulk/core/action.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/escape.hpp"
#include "hulk/ltl/formula.hpp"
#include "hulk/ltl/nnf.hpp"
#include "hulk/ltl/parser.hpp"
#include "hulk/scenario/scenario.hpp"

namespace hulk::scenario {

struct validation_options {
  double tolerance = 1e-9;  ///< m: how far a point may lie outside a region or the map
  /// Agents in the whole fleet (ours): far beyond the paper's 150, small enough that a
  /// mistyped count is reported here instead of as an allocation failure in a run.
  std::size_t max_agents = 1'000'000;
  /// Steps `world.time_limit / world.dt` of a run (ours; the paper's setting takes 6000), so
  /// that a mistyped dt is reported here instead of as a run that never ends.
  double max_steps = 1e7;
};

namespace detail {

/// `base.key` (or `key` at the top).
[[nodiscard]] inline std::string field(std::string_view base, std::string_view key) {
  std::string out(base);
  if (!out.empty()) out.push_back('.');
  out.append(key);
  return out;
}

/// `base[i]`.
[[nodiscard]] inline std::string element(std::string_view base, std::size_t i) {
  std::string out(base);
  out.push_back('[');
  out.append(std::to_string(i));
  out.push_back(']');
  return out;
}

[[nodiscard]] inline std::string number_text(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

[[nodiscard]] inline std::string point_text(const Eigen::Vector2d& p) {
  std::string out = "(";
  out.append(number_text(p.x()));
  out.append(", ");
  out.append(number_text(p.y()));
  out.push_back(')');
  return out;
}

[[noreturn]] inline void fail(std::string_view path, std::string_view what) {
  std::string message(path);
  message.append(": ");
  message.append(what);
  throw invalid_argument(hulk::one_line(message));
}

[[nodiscard]] inline bool is_proposition_name(std::string_view name) {
  if (name.empty() || name == "true" || name == "false") return false;
  const auto lower = [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; };
  if (!lower(name.front())) return false;
  for (char c : name)
    if (!lower(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

class validator {
 public:
  validator(const scenario& s, const validation_options& opt) : s_(s), opt_(opt) {}

  void run() {
    check_actions();
    check_world();
    check_fleet();
    check_bases();
    check_releases_and_method();
    check_missions();
  }

 private:
  static void finite(std::string_view path, double x) {
    if (!std::isfinite(x)) fail(path, "must be a finite number");
  }
  static void positive(std::string_view path, double x) {
    finite(path, x);
    if (!(x > 0.0)) fail(path, "must be > 0, not " + number_text(x));
  }
  static void non_negative(std::string_view path, double x) {
    finite(path, x);
    if (!(x >= 0.0)) fail(path, "must be >= 0, not " + number_text(x));
  }
  static void unit_interval(std::string_view path, double x) {
    finite(path, x);
    if (!(x >= 0.0 && x <= 1.0)) fail(path, "must lie in [0, 1], not " + number_text(x));
  }
  static void not_empty(std::string_view path, const std::string& text) {
    if (text.empty()) fail(path, "must not be empty");
  }

  [[nodiscard]] bool in_map(const Eigen::Vector2d& p, double margin) const {
    const double tol = opt_.tolerance;
    return p.x() - margin >= -tol && p.y() - margin >= -tol &&
           p.x() + margin <= s_.world.width + tol && p.y() + margin <= s_.world.height + tol;
  }
  void finite_point(std::string_view path, const Eigen::Vector2d& p) const {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) fail(path, "must be a finite point");
  }
  [[nodiscard]] std::string map_text() const {
    std::string out = "the ";
    out.append(number_text(s_.world.width));
    out.append(" x ");
    out.append(number_text(s_.world.height));
    out.append(" map");
    return out;
  }
  [[nodiscard]] bool known_action(const std::string& a) const {
    return find_action(s_, a).has_value();
  }

  void check_actions() const {
    not_empty("name", s_.name);
    if (s_.actions.empty()) fail("actions", "must name at least one action");
    if (s_.actions.size() > max_actions)
      fail("actions", "holds " + std::to_string(s_.actions.size()) + " actions, more than the " +
                          std::to_string(max_actions) + " a capability set can hold");
    for (std::size_t k = 0; k < s_.actions.size(); ++k) {
      const std::string path = element("actions", k);
      not_empty(path, s_.actions[k]);
      for (std::size_t q = 0; q < k; ++q)
        if (s_.actions[q] == s_.actions[k])
          fail(path, "'" + s_.actions[k] + "' is also " + element("actions", q));
    }
    if (s_.base_durations.size() != s_.actions.size())
      fail("base_durations", "has " + std::to_string(s_.base_durations.size()) + " entries for " +
                                 std::to_string(s_.actions.size()) +
                                 " actions (one per action, in order)");
    for (std::size_t k = 0; k < s_.base_durations.size(); ++k)
      positive(element("base_durations", k), s_.base_durations[k]);
    unit_interval("duration_floor", s_.duration_floor);
  }

  void check_world() const {
    const world_parameters& w = s_.world;
    positive("world.width", w.width);
    positive("world.height", w.height);
    positive("world.dt", w.dt);
    positive("world.time_limit", w.time_limit);
    positive("world.sensing_radius", w.sensing_radius);
    positive("world.capture_radius", w.capture_radius);
    non_negative("world.capture_dwell", w.capture_dwell);
    non_negative("world.target_speed", w.target_speed);
    non_negative("world.target_heading_noise", w.target_heading_noise);
    if (!(w.time_limit / w.dt <= opt_.max_steps))
      fail("world.dt", "a step of " + number_text(w.dt) + " s gives " +
                           number_text(w.time_limit / w.dt) + " steps in world.time_limit " +
                           number_text(w.time_limit) + " s, more than the " +
                           number_text(opt_.max_steps) + " a run may take");
  }

  void check_fleet() {
    if (s_.fleet.empty()) fail("fleet", "must hold at least one agent type");
    std::size_t agents = 0;
    for (std::size_t k = 0; k < s_.fleet.size(); ++k) {
      const agent_type& t = s_.fleet[k];
      const std::string path = element("fleet", k);
      not_empty(field(path, "name"), t.name);
      for (std::size_t q = 0; q < k; ++q)
        if (s_.fleet[q].name == t.name)
          fail(field(path, "name"), "'" + t.name + "' is also " + element("fleet", q));
      const std::string actions = field(path, "actions");
      if (t.actions.empty()) fail(actions, "must name at least one action");
      for (std::size_t a = 0; a < t.actions.size(); ++a) {
        const std::string action = element(actions, a);
        if (!known_action(t.actions[a]))
          fail(action, "unknown action '" + t.actions[a] + "' (not in actions)");
        for (std::size_t q = 0; q < a; ++q)
          if (t.actions[q] == t.actions[a])
            fail(action, "'" + t.actions[a] + "' is also " + element(actions, q));
      }
      positive(field(path, "speed"), t.speed);
      if (t.count < 1) fail(field(path, "count"), "must be >= 1");
      if (t.count > opt_.max_agents - agents)
        fail(field(path, "count"), std::to_string(t.count) + " agents bring the fleet above the " +
                                       std::to_string(opt_.max_agents) + " agents hulk accepts");
      agents += t.count;
      for (const std::string& a : t.actions) capable_[a] += t.count;
    }
  }

  /// "the fleet has 6 (B 3, C 3)" or "no agent type of the fleet performs it".
  [[nodiscard]] std::string capable_text(const std::string& action) const {
    std::string out;
    for (const agent_type& t : s_.fleet) {
      bool performs = false;
      for (const std::string& a : t.actions) performs = performs || a == action;
      if (!performs) continue;
      out.append(out.empty() ? " (" : ", ");
      out.append(t.name);
      out.push_back(' ');
      out.append(std::to_string(t.count));
    }
    if (out.empty()) return "no agent type of the fleet performs it";
    const auto it = capable_.find(action);
    return "the fleet has " + std::to_string(it == capable_.end() ? 0 : it->second) + out + ")";
  }

  void check_bases() const {
    if (s_.bases.empty()) fail("bases", "must hold at least one base");
    for (std::size_t k = 0; k < s_.bases.size(); ++k) {
      const std::string path = element("bases", k);
      finite_point(path, s_.bases[k]);
      if (!in_map(s_.bases[k], 0.0))
        fail(path, point_text(s_.bases[k]) + " lies outside " + map_text());
    }
  }

  void check_releases_and_method() const {
    const release_distribution& r = s_.releases;
    non_negative("releases.mean", r.mean);
    non_negative("releases.sd", r.sd);
    non_negative("releases.min_gap", r.min_gap);
    non_negative("releases.resolution", r.resolution);
    const method_parameters& m = s_.method;
    if (m.horizon < 1) fail("method.horizon", "must be >= 1");
    unit_interval("method.replan_fraction", m.replan_fraction);
    non_negative("method.redundancy", m.redundancy);
    unit_interval("method.alpha", m.alpha);
    positive("method.failure_window", m.failure_window);
  }

  void check_missions() {
    if (s_.missions.empty()) fail("missions", "must hold at least one mission");
    for (std::size_t i = 0; i < s_.missions.size(); ++i) check_mission(i);
  }

  void check_mission(std::size_t i) {
    const mission& m = s_.missions[i];
    const std::string path = element("missions", i);
    not_empty(field(path, "name"), m.name);
    for (std::size_t q = 0; q < i; ++q)
      if (s_.missions[q].name == m.name)
        fail(field(path, "name"), "'" + m.name + "' is also " + element("missions", q));
    if (m.release) non_negative(field(path, "release"), *m.release);
    const std::string formula_path = field(path, "formula");
    ltl::formula f;
    try {
      f = ltl::parse(m.formula);
      (void)ltl::to_sc_ltl(f);
    } catch (const parse_error& e) {
      fail(formula_path, e.what());
    }
    const std::string tasks = field(path, "tasks");
    if (m.tasks.empty()) fail(tasks, "must hold at least one task");
    std::set<std::string_view> names;
    for (std::size_t j = 0; j < m.tasks.size(); ++j) {
      check_task(element(tasks, j), m.tasks[j], f);
      names.insert(m.tasks[j].name);
    }
    for (const std::string& p : f.propositions())
      if (names.count(p) == 0)
        fail(formula_path, "proposition '" + p + "' names no task of this mission");
  }

  void check_task(const std::string& path, const task& t, const ltl::formula& f) {
    const std::string name = field(path, "name");
    if (!is_proposition_name(t.name))
      fail(name, "'" + t.name + "' is not a proposition name ([a-z_][a-z0-9_]*, not true/false)");
    const auto [seen, fresh] = task_paths_.emplace(t.name, path);
    if (!fresh) fail(name, "'" + t.name + "' is also the name of " + seen->second);
    bool used = false;
    for (const std::string& p : f.propositions()) used = used || p == t.name;
    if (!used) fail(name, "'" + t.name + "' is not a proposition of the mission's formula");
    not_empty(field(path, "label"), t.label);
    const std::string center = field(path, "center");
    finite_point(center, t.center);
    positive(field(path, "radius"), t.radius);
    if (!in_map(t.center, t.radius))
      fail(center, "the region (center " + point_text(t.center) + ", radius " +
                       number_text(t.radius) + ") does not lie inside " + map_text());
    const std::string subtasks = field(path, "subtasks");
    if (t.subtasks.empty()) fail(subtasks, "must hold at least one subtask");
    for (std::size_t k = 0; k < t.subtasks.size(); ++k) {
      const subtask& j = t.subtasks[k];
      const std::string sub = element(subtasks, k);
      if (j.required < 1) fail(field(sub, "required"), "must be >= 1");
      if (!known_action(j.action))
        fail(field(sub, "action"), "unknown action '" + j.action + "' (not in actions)");
      const auto capable = capable_.find(j.action);
      if (capable == capable_.end() || j.required > capable->second)
        fail(field(sub, "required"), "needs " + std::to_string(j.required) +
                                         " agents that can perform '" + j.action + "'; " +
                                         capable_text(j.action));
      const std::string location = field(sub, "location");
      finite_point(location, j.location);
      if ((j.location - t.center).norm() > t.radius + opt_.tolerance)
        fail(location, point_text(j.location) + " lies outside its task's region (center " +
                           point_text(t.center) + ", radius " + number_text(t.radius) + ")");
    }
  }

  const scenario& s_;
  const validation_options& opt_;
  std::unordered_map<std::string, std::string> task_paths_{};  // task name -> its path
  std::unordered_map<std::string, std::size_t> capable_{};     // action -> agents performing it
};

}  // namespace detail

/// Checks `s` (see the file comment); throws `hulk::invalid_argument` naming the first bad
/// field.
inline void validate(const scenario& s, const validation_options& options = {}) {
  detail::validator(s, options).run();
}

}  // namespace hulk::scenario
