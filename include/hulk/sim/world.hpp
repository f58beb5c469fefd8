#pragma once
/// @file
/// A small headless world: agents with first-order dynamics following their local plans
/// tau_i (paper, Sec. II-A), tasks (eq. 1) whose subtasks may be hidden (case 2) or move
/// (case 3), sensing, subtask execution with the task's duration function, agent failures
/// and a clock with a fixed step. It holds any number of agents and tasks so that the full
/// simulator can build on it; `run_local` (runner.hpp) drives one subteam on one task.
///
/// Rules of one step (`step()`, from t to t + dt, in this order):
///  1. Failures due by t + dt happen: the agent stops for good. A started static subtask
///     that keeps fewer than n_j live participants is interrupted (pending again).
///  2. Moving targets take a random-walk step at `target_speed`: the heading turns by
///     Gaussian noise (`target_heading_noise` rad per sqrt(s)); a step that would leave the
///     region's disc is reflected off its boundary, so targets stay inside.
///  3. Live agents that are not executing move toward the goal of their current entry as the
///     navigation model says (`Nav`: the model the strategies plan with, asked with the user's
///     agent object). When the goal changes (a new entry or plan, or a moving target that
///     moved) a leg starts from the current position x0 at the current time t0, with
///     T = T_nav(x0, goal); the agent then moves along the straight segment at the effective
///     speed |goal - x0| / T, so it is on the goal from the first step at or after t0 + T,
///     never earlier (straight lines: at its maximum speed, stopping on the goal; the world
///     keeps the model's times, not its paths, and trusts them whatever the max speed says).
///     When T is infinite the agent cannot get there: it stays where it is (counted as
///     waiting) and a `goal_unreachable` event reports it once. The goal of a subtask entry is
///     the subtask's location, the target's current position for a moving one.
///  4. The clock advances. Hidden subtasks within `sensing_radius` of a live agent are
///     detected.
///  5. Started static subtasks whose duration has elapsed are done; their participants go on
///     with their next entries. Agents on a visit entry that are on its goal, with the entry's
///     time reached, go on.
///  6. A pending static subtask starts when every live agent whose current entry serves it
///     is at its location with the entry's start time reached, and at least n_j of them are
///     capable; it takes eta(n_j, a_j, k) for those k capable agents.
///  7. A moving target is captured once at least n_j capable live agents whose current entry
///     serves it, with the entry's time reached, stay within `capture_radius` for
///     `capture_dwell` seconds (SCENARIO.md: 1 m, 1 s); while they do it is in progress, and it
///     is interrupted when they no longer do.
/// Entry times are not-before times: agents travel ahead and wait, but no subtask starts, no
/// capture counts and no visit completes before its entry's time (so subteams whose plans
/// share a not-before start, Alg. 1's together groups, start at one step). Entries for
/// subtasks that are done, or started without the agent, are skipped. An agent executing a
/// started subtask finishes it before it follows a new plan.
///
/// `Data` is the user's agent type (void: none): the world keeps the object `add_agent` was
/// given, and the local problems it hands out point at it (`agent_state::data`), so
/// strategies and the navigation model see the user's own fields.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
#include "hulk/sim/random.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::sim {

/// Knobs of the world (SCENARIO.md defaults).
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
};

/// A world event: a coordination event and the task it concerns (invalid for agent events).
struct world_event {
  coordinate::event event{};
  task_id task{};
};

template <int Dim = 2>
struct world_agent {
  using vector = Eigen::Matrix<double, Dim, 1>;
  agent_id id{};
  vector pos = basic_agent<Dim>::zero();
  double speed = 1.5;
  capability_set caps{};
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

/// The world, for duration functions `F`, positions of dimension `Dim`, the navigation model
/// `Nav` that moves the agents (rule 3) and that the local problems carry, and the user's agent
/// type `Data` (void: the world keeps no user objects).
template <DurationFunction F = saturating_duration, int Dim = 2,
          class Nav = straight_line_navigation, class Data = void>
requires coordinate::LocalNavigationModel<Nav, Dim, Data>
class world {
 public:
  using vector = Eigen::Matrix<double, Dim, 1>;
  using navigation_model = Nav;
  using agent_data = Data;
  using problem_type = coordinate::local_problem<F, Dim, Nav, Data>;
  using buffers_type = problem_buffers<Dim, Data>;

  explicit world(world_options options = {}, Nav nav = Nav{})
      : opt_(options), nav_(std::move(nav)), rng_(options.seed) {
    if (!(opt_.dt > 0.0)) throw invalid_argument("world: the time step dt must be > 0");
  }

  /// Adds an agent at `pos`; ids are dense in the order of addition. Only for a world that
  /// keeps no user agents.
  agent_id add_agent(const vector& pos, double speed,
                     capability_set caps) requires std::is_void_v<Data> {
    return add(pos, speed, caps, stored_data{});
  }
  /// Adds any `Agent` at its current position (read through `agent_traits`). A world with a
  /// user agent type keeps the object, as a `Data` made from `a`.
  template <Agent A>
  requires(std::is_void_v<Data> || std::constructible_from<Data, const A&>) agent_id
      add_agent(const A& a) {
    if constexpr (std::is_void_v<Data>) {
      return add(vector(agent_traits<A>::position(a)), agent_traits<A>::max_speed(a),
                 agent_traits<A>::capabilities(a), stored_data{});
    } else {
      Data d(a);
      const vector pos(agent_traits<Data>::position(d));
      const double speed = agent_traits<Data>::max_speed(d);
      const capability_set caps = agent_traits<Data>::capabilities(d);
      return add(pos, speed, caps, std::move(d));
    }
  }

  /// Adds a task. Its kind decides how its subtasks behave: `static_unknown` subtasks are
  /// hidden until detected, `dynamic_known` ones are moving targets (starting at their
  /// locations), `static_known` ones are known and fixed. Throws `hulk::invalid_argument`
  /// for a subtask outside the region or with n_j = 0.
  task_id add_task(const task_spec<Dim>& spec, F eta) {
    // Designated initialisation: F need not be default-constructible.
    world_task<F, Dim> t{.id = task_id{tasks_.size()},
                         .name = spec.name,
                         .area = spec.area,
                         .kind = spec.kind,
                         .eta = std::move(eta)};
    for (std::size_t j = 0; j < spec.subtasks.size(); ++j) {
      const auto& s = spec.subtasks[j];
      if (s.required == 0)
        throw invalid_argument("world::add_task: subtask " + std::to_string(j) + " of task '" +
                               spec.name + "' requires no agent");
      if ((s.location - spec.area.center).norm() > spec.area.radius + opt_.arrival_tolerance)
        throw invalid_argument("world::add_task: subtask " + std::to_string(j) + " of task '" +
                               spec.name + "' lies outside the task's region");
      world_subtask<Dim> w;
      w.id = subtask_id{subtasks_.size()};
      w.task = t.id;
      w.required = s.required;
      w.action = s.action;
      w.location = s.location;
      w.moving = spec.kind == task_kind::dynamic_known;
      w.hidden = spec.kind == task_kind::static_unknown;
      if (w.moving) w.heading = random_unit(s.location.size());
      if (!w.hidden) {
        w.detected_at = now_;
        t.known.push_back(subtasks_.size());
      }
      t.subtasks.push_back(subtasks_.size());
      subtasks_.push_back(std::move(w));
    }
    tasks_.push_back(std::move(t));
    return tasks_.back().id;
  }

  /// Adds any `Task` (read through `task_traits`), with the same rules.
  template <Task T>
  requires(!std::is_same_v<T, task_spec<Dim>>) task_id add_task(const T& task, F eta) {
    task_spec<Dim> spec;
    spec.area.center = vector(task_traits<T>::center(task));
    spec.area.radius = task_traits<T>::radius(task);
    spec.kind = task_traits<T>::kind(task);
    task_traits<T>::for_each_subtask(
        task, [&](std::size_t required, std::size_t action, const auto& location) {
          spec.subtasks.push_back(
              {.required = required, .action = action_id{action}, .location = vector(location)});
        });
    return add_task(spec, std::move(eta));
  }

  /// The agent stops for good at `time` (SCENARIO.md: failures).
  void schedule_failure(agent_id agent, time_point time) { at(agent).fails_at = time; }

  /// Replaces the agent's plan (an executing agent finishes its subtask first).
  void set_plan(agent_id agent, std::vector<coordinate::plan_entry<Dim>> entries) {
    world_agent<Dim>& a = at(agent);
    for (const auto& e : entries)
      if (!e.is_visit() && e.subtask.index() >= subtasks_.size())
        throw invalid_argument("world::set_plan: the plan of agent " +
                               std::to_string(agent.value()) + " names subtask " +
                               std::to_string(e.subtask.value()) + ", which does not exist");
    if (!a.alive) return;
    a.plan = std::move(entries);
    a.cursor = 0;
    a.leg_open = false;
    skip_stale(agent.index());
    a.idle_reported = a.current() == nullptr;
    a.activity = activity_of(agent.index());
  }
  /// Applies the plans of a strategy's answer when it replanned.
  void apply(const coordinate::coordination_result<Dim>& r) {
    if (!r.replanned) return;
    for (const auto& pl : r.plans) set_plan(pl.agent, pl.entries);
  }

  /// Advances the world by one step (see the file comment) and returns its events.
  std::span<const world_event> step() {
    events_.clear();
    // The clock counts steps, so that times do not drift by accumulated rounding.
    const time_point t1 = static_cast<double>(steps_ + 1) * opt_.dt;
    fail_agents(t1);
    move_targets();
    move_agents(t1);
    ++steps_;
    now_ = t1;
    detect();
    finish_static();
    reach_visits();
    start_static();
    capture_targets();
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      agents_[i].activity = activity_of(i);
      if (agents_[i].alive && agents_[i].current() == nullptr && !agents_[i].idle_reported &&
          !agents_[i].engaged.valid()) {
        agents_[i].idle_reported = true;
        emit(coordinate::event_kind::agent_idle, agents_[i].id, subtask_id{}, task_id{});
      }
    }
    for (const auto& t : tasks_)
      for (std::size_t s : t.subtasks)
        if (subtasks_[s].moving && subtasks_[s].phase != coordinate::subtask_phase::done) {
          emit(coordinate::event_kind::targets_moved, agent_id{}, subtask_id{}, t.id);
          break;
        }
    return events_;
  }

  /// The local problem of `subteam` on `task` at the current time, stored in `buf`, with the
  /// world's navigation model and the given not-before start (the runner passes
  /// `run_options::not_before`). It stays valid until the world changes.
  [[nodiscard]] problem_type view(task_id task, std::span<const agent_id> subteam,
                                  buffers_type& buf, time_point not_before = -infinity) const {
    const world_task<F, Dim>& t = task_at(task);
    buf.agents.clear();
    for (agent_id id : subteam) {
      if (id.index() >= agents_.size())
        throw invalid_argument("world::view: agent " + std::to_string(id.value()) +
                               " does not exist (" + std::to_string(agents_.size()) + " agents)");
      buf.agents.push_back(state_of(id.index()));
    }
    buf.subtasks.clear();
    for (std::size_t k : t.known) {
      const world_subtask<Dim>& w = subtasks_[k];
      coordinate::subtask_state<Dim> s;
      s.id = w.id;
      s.required = w.required;
      s.action = w.action;
      s.location = w.location;
      s.moving = w.moving;
      s.phase = w.phase;
      s.started_at = w.started_at;
      s.expected_end = w.expected_end;
      s.participants = w.participants.size();
      buf.subtasks.push_back(s);
    }
    problem_type p;
    p.now = now_;
    p.not_before = not_before;
    p.kind = t.kind;
    p.area = t.area;
    p.agents = buf.agents;
    p.subtasks = buf.subtasks;
    p.eta = &t.eta;
    p.nav = &nav_;
    return p;
  }

  /// The agent as a strategy sees it now (as in `view`).
  [[nodiscard]] coordinate::agent_state<Dim, Data> state(agent_id id) const {
    if (id.index() >= agents_.size())
      throw invalid_argument("world::state: agent " + std::to_string(id.value()) +
                             " does not exist (" + std::to_string(agents_.size()) + " agents)");
    return state_of(id.index());
  }
  /// The user's agent object kept for `id`.
  template <class D = Data>
  requires(!std::is_void_v<D>) [[nodiscard]] const D& user_agent(agent_id id) const {
    return data_.at(id.index());
  }
  [[nodiscard]] const Nav& navigation() const noexcept { return nav_; }

  [[nodiscard]] time_point now() const noexcept { return now_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  [[nodiscard]] const world_options& options() const noexcept { return opt_; }
  [[nodiscard]] std::span<const world_agent<Dim>> agents() const noexcept { return agents_; }
  [[nodiscard]] std::span<const world_subtask<Dim>> subtasks() const noexcept { return subtasks_; }
  [[nodiscard]] std::span<const world_task<F, Dim>> tasks() const noexcept { return tasks_; }
  [[nodiscard]] const world_agent<Dim>& agent(agent_id id) const { return agents_.at(id.index()); }
  [[nodiscard]] const world_subtask<Dim>& subtask(subtask_id id) const {
    return subtasks_.at(id.index());
  }
  [[nodiscard]] const world_task<F, Dim>& task(task_id id) const { return task_at(id); }
  /// Ground truth: every subtask of the task (hidden ones included) is done.
  [[nodiscard]] bool task_done(task_id id) const {
    const auto& t = task_at(id);
    return std::all_of(t.subtasks.begin(), t.subtasks.end(), [&](std::size_t s) {
      return subtasks_[s].phase == coordinate::subtask_phase::done;
    });
  }
  /// Every known subtask of the task is done.
  [[nodiscard]] bool known_done(task_id id) const {
    const auto& t = task_at(id);
    return std::all_of(t.known.begin(), t.known.end(), [&](std::size_t s) {
      return subtasks_[s].phase == coordinate::subtask_phase::done;
    });
  }

 private:
  using phase = coordinate::subtask_phase;
  struct no_data {};
  using stored_data = std::conditional_t<std::is_void_v<Data>, no_data, Data>;

  agent_id add(const vector& pos, double speed, capability_set caps, stored_data data) {
    if (!(speed > 0.0))
      throw invalid_argument("world::add_agent: agent " + std::to_string(agents_.size()) +
                             " has a non-positive speed");
    world_agent<Dim> a;
    a.id = agent_id{agents_.size()};
    a.pos = pos;
    a.speed = speed;
    a.caps = caps;
    agents_.push_back(std::move(a));
    data_.push_back(std::move(data));
    return agents_.back().id;
  }
  [[nodiscard]] coordinate::agent_state<Dim, Data> state_of(std::size_t i) const {
    const world_agent<Dim>& a = agents_[i];
    coordinate::agent_state<Dim, Data> s;
    s.id = a.id;
    s.pos = a.pos;
    s.speed = a.speed;
    s.caps = a.caps;
    s.alive = a.alive;
    s.activity = a.activity;
    s.free_at = now_;
    s.free_pos = a.pos;
    if (a.engaged.valid()) {
      const world_subtask<Dim>& e = subtasks_[a.engaged.index()];
      s.engaged = a.engaged;
      s.free_at = std::max(now_, e.expected_end);
      s.free_pos = e.location;
    }
    if constexpr (!std::is_void_v<Data>) s.data = &data_[i];
    return s;
  }

  world_agent<Dim>& at(agent_id id) {
    if (id.index() >= agents_.size())
      throw invalid_argument("world: agent " + std::to_string(id.value()) + " does not exist (" +
                             std::to_string(agents_.size()) + " agents)");
    return agents_[id.index()];
  }
  const world_task<F, Dim>& task_at(task_id id) const {
    if (id.index() >= tasks_.size())
      throw invalid_argument("world: task " + std::to_string(id.value()) + " does not exist (" +
                             std::to_string(tasks_.size()) + " tasks)");
    return tasks_[id.index()];
  }
  void emit(coordinate::event_kind k, agent_id a, subtask_id s, task_id t) {
    events_.push_back({{.kind = k, .time = now_, .agent = a, .subtask = s}, t});
  }
  vector random_unit(Eigen::Index size) {
    vector v = vector::Zero(size);
    for (Eigen::Index d = 0; d < size; ++d) v[d] = standard_normal(rng_);
    const double n = v.norm();
    if (n > 0.0)
      v /= n;
    else if (size > 0)
      v[0] = 1.0;
    return v;
  }
  [[nodiscard]] bool is_participant(const world_subtask<Dim>& s, std::size_t i) const {
    return std::find(s.participants.begin(), s.participants.end(), i) != s.participants.end();
  }
  // Moves the cursor past entries that can no longer be served by agent i.
  void skip_stale(std::size_t i) {
    world_agent<Dim>& a = agents_[i];
    while (a.cursor < a.plan.size()) {
      const auto& e = a.plan[a.cursor];
      if (e.is_visit()) break;
      const world_subtask<Dim>& s = subtasks_[e.subtask.index()];
      const bool stale = s.phase == phase::done ||
                         (s.phase == phase::in_progress && !s.moving && !is_participant(s, i));
      if (!stale) break;
      ++a.cursor;
      a.leg_open = false;
    }
  }
  void advance(std::size_t i) {
    ++agents_[i].cursor;
    agents_[i].leg_open = false;
    skip_stale(i);
  }
  [[nodiscard]] bool time_reached(const coordinate::plan_entry<Dim>& e) const noexcept {
    return e.time <= now_ + opt_.time_tolerance;
  }
  [[nodiscard]] vector goal_of(const coordinate::plan_entry<Dim>& e) const {
    if (e.is_visit()) return e.goal;
    return subtasks_[e.subtask.index()].location;
  }

  void fail_agents(time_point t1) {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      world_agent<Dim>& a = agents_[i];
      if (!a.alive || a.fails_at > t1 + opt_.time_tolerance) continue;
      a.alive = false;
      a.activity = coordinate::agent_activity::failed;
      emit(coordinate::event_kind::agent_failed, a.id, subtask_id{}, task_id{});
      if (a.engaged.valid()) {
        world_subtask<Dim>& s = subtasks_[a.engaged.index()];
        std::erase(s.participants, i);
        a.engaged = subtask_id{};
        if (s.phase == phase::in_progress && !s.moving && s.participants.size() < s.required)
          interrupt(s);
      }
    }
  }
  void interrupt(world_subtask<Dim>& s) {
    for (std::size_t p : s.participants) agents_[p].engaged = subtask_id{};
    s.participants.clear();
    s.phase = phase::pending;
    s.started_at = infinity;
    s.expected_end = infinity;
    emit(coordinate::event_kind::subtask_interrupted, agent_id{}, s.id, s.task);
  }
  void move_targets() {
    const double step = opt_.target_speed * opt_.dt;
    const double noise = opt_.target_heading_noise * std::sqrt(opt_.dt);
    for (world_subtask<Dim>& s : subtasks_) {
      if (!s.moving || s.phase == phase::done) continue;
      const region<Dim>& area = tasks_[s.task.index()].area;
      vector h = s.heading;
      for (Eigen::Index d = 0; d < h.size(); ++d) h[d] += noise * standard_normal(rng_);
      const double n = h.norm();
      h = n > 0.0 ? vector(h / n) : s.heading;
      vector next = s.location + step * h;
      if ((next - area.center).norm() > area.radius) {
        const vector out = s.location - area.center;
        const double r = out.norm();
        if (r > 0.0) {
          const vector normal = out / r;
          h = h - 2.0 * h.dot(normal) * normal;
        } else {
          h = -h;
        }
        next = s.location + step * h;
        if ((next - area.center).norm() > area.radius) {
          next = s.location;
          if (r > 0.0) h = -(out / r);
        }
      }
      s.location = next;
      s.heading = h;
    }
  }
  void move_agents(time_point t1) {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      world_agent<Dim>& a = agents_[i];
      if (!a.alive || a.engaged.valid()) continue;
      const auto* e = a.current();
      if (e == nullptr) continue;
      const vector goal = goal_of(*e);
      if (!a.leg_open || (goal - a.leg_to).norm() > opt_.arrival_tolerance) start_leg(i, goal);
      if (!(a.leg_time < infinity)) continue;  // it cannot get there: it stays
      if (t1 >= a.leg_start + a.leg_time - opt_.time_tolerance)
        a.pos = a.leg_to;
      else
        a.pos = a.leg_from + ((t1 - a.leg_start) / a.leg_time) * (a.leg_to - a.leg_from);
    }
  }
  // A new leg of rule 3 from where agent i is now; reports a goal it cannot reach, once.
  void start_leg(std::size_t i, const vector& goal) {
    world_agent<Dim>& a = agents_[i];
    const bool was_stuck = a.leg_open && !(a.leg_time < infinity);
    a.leg_open = true;
    a.leg_from = a.pos;
    a.leg_to = goal;
    a.leg_start = now_;
    if ((goal - a.pos).norm() <= opt_.arrival_tolerance) {
      a.leg_time = 0.0;
      return;
    }
    a.leg_time = coordinate::travel_time_of(nav_, state_of(i), a.pos, goal);
    if (!(a.leg_time < infinity) && !was_stuck)
      emit(coordinate::event_kind::goal_unreachable, a.id, a.current()->subtask, task_id{});
  }
  void detect() {
    for (world_subtask<Dim>& s : subtasks_) {
      if (!s.hidden) continue;
      for (const world_agent<Dim>& a : agents_)
        if (a.alive && (a.pos - s.location).norm() <= opt_.sensing_radius) {
          s.hidden = false;
          s.detected_at = now_;
          tasks_[s.task.index()].known.push_back(s.id.index());
          emit(coordinate::event_kind::subtask_detected, a.id, s.id, s.task);
          break;
        }
    }
  }
  void finish_static() {
    for (world_subtask<Dim>& s : subtasks_) {
      if (s.moving || s.phase != phase::in_progress) continue;
      if (s.expected_end > now_ + opt_.time_tolerance) continue;
      s.phase = phase::done;
      s.done_at = now_;
      emit(coordinate::event_kind::subtask_done, agent_id{}, s.id, s.task);
      const std::vector<std::size_t> team = std::move(s.participants);
      s.participants.clear();
      for (std::size_t i : team) {
        world_agent<Dim>& a = agents_[i];
        a.engaged = subtask_id{};
        const auto* e = a.current();
        if (e != nullptr && e->subtask == s.id)
          advance(i);
        else
          skip_stale(i);
      }
    }
  }
  void reach_visits() {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      world_agent<Dim>& a = agents_[i];
      if (!a.alive || a.engaged.valid()) continue;
      const auto* e = a.current();
      if (e == nullptr || !e->is_visit() || !time_reached(*e)) continue;
      if ((a.pos - e->goal).norm() > opt_.arrival_tolerance) continue;
      emit(coordinate::event_kind::goal_reached, a.id, subtask_id{}, task_id{});
      advance(i);
    }
  }
  void start_static() {
    for (world_subtask<Dim>& s : subtasks_) {
      if (s.moving || s.hidden || s.phase != phase::pending) continue;
      std::vector<std::size_t> ready;
      bool all_there = true, any = false;
      for (std::size_t i = 0; i < agents_.size(); ++i) {
        const world_agent<Dim>& a = agents_[i];
        if (!a.alive || a.engaged.valid()) continue;
        const auto* e = a.current();
        if (e == nullptr || e->subtask != s.id) continue;
        any = true;
        const bool there =
            (a.pos - s.location).norm() <= opt_.arrival_tolerance && time_reached(*e);
        if (!there)
          all_there = false;
        else if (a.caps.contains(s.action))
          ready.push_back(i);
      }
      if (!any || !all_there || ready.size() < s.required) continue;
      const auto& t = tasks_[s.task.index()];
      const duration length = t.eta(s.required, action_index(s.action), ready.size());
      s.phase = phase::in_progress;
      s.started_at = now_;
      s.expected_end = now_ + length;
      s.participants = ready;
      for (std::size_t i : ready) agents_[i].engaged = s.id;
      emit(coordinate::event_kind::subtask_started, agent_id{}, s.id, s.task);
    }
  }
  void capture_targets() {
    for (world_subtask<Dim>& s : subtasks_) {
      if (!s.moving || s.phase == phase::done) continue;
      std::vector<std::size_t> near;
      for (std::size_t i = 0; i < agents_.size(); ++i) {
        const world_agent<Dim>& a = agents_[i];
        if (!a.alive || !a.caps.contains(s.action)) continue;
        const auto* e = a.current();
        if (e == nullptr || e->subtask != s.id || !time_reached(*e)) continue;
        if ((a.pos - s.location).norm() <= opt_.capture_radius) near.push_back(i);
      }
      if (near.size() >= s.required) {
        if (s.phase == phase::pending) {
          s.phase = phase::in_progress;
          s.started_at = now_;
          s.expected_end = now_ + opt_.capture_dwell;
          emit(coordinate::event_kind::subtask_started, agent_id{}, s.id, s.task);
        }
        s.participants = near;
        if (now_ + opt_.time_tolerance >= s.started_at + opt_.capture_dwell) {
          s.phase = phase::done;
          s.done_at = now_;
          s.participants.clear();
          emit(coordinate::event_kind::subtask_done, agent_id{}, s.id, s.task);
          for (std::size_t i = 0; i < agents_.size(); ++i) {
            const auto* e = agents_[i].current();
            if (agents_[i].alive && e != nullptr && e->subtask == s.id) advance(i);
          }
        }
      } else if (s.phase == phase::in_progress) {
        s.participants.clear();
        s.phase = phase::pending;
        s.started_at = infinity;
        s.expected_end = infinity;
        emit(coordinate::event_kind::subtask_interrupted, agent_id{}, s.id, s.task);
      }
    }
  }
  [[nodiscard]] coordinate::agent_activity activity_of(std::size_t i) const {
    using act = coordinate::agent_activity;
    const world_agent<Dim>& a = agents_[i];
    if (!a.alive) return act::failed;
    if (a.engaged.valid()) return act::executing;
    const auto* e = a.current();
    if (e == nullptr) return act::idle;
    if (a.leg_open && !(a.leg_time < infinity)) return act::waiting;  // cannot get there
    if (e->is_visit())
      return (a.pos - e->goal).norm() <= opt_.arrival_tolerance ? act::waiting : act::travelling;
    const world_subtask<Dim>& s = subtasks_[e->subtask.index()];
    if (s.moving) {
      if ((a.pos - s.location).norm() > opt_.capture_radius) return act::travelling;
      return s.phase == phase::in_progress && is_participant(s, i) ? act::executing : act::waiting;
    }
    return (a.pos - s.location).norm() <= opt_.arrival_tolerance ? act::waiting : act::travelling;
  }

  world_options opt_;
  Nav nav_;
  random_engine rng_;
  time_point now_ = 0.0;
  std::size_t steps_ = 0;
  std::vector<world_agent<Dim>> agents_{};
  std::vector<stored_data> data_{};  ///< The user's agent objects, by agent index
  std::vector<world_subtask<Dim>> subtasks_{};
  std::vector<world_task<F, Dim>> tasks_{};
  std::vector<world_event> events_{};
};

}  // namespace hulk::sim
