#pragma once
/// @file
/// The headless world of the whole fleet: agents with first-order dynamics following their
/// local plans tau_i (paper, Sec. II-A), each working for one task; tasks (eq. 1) whose
/// subtasks may be hidden (case 2) or move (case 3); sensing by the subteam's own agents;
/// subtask execution with the task's duration function; agent failures (scheduled, or drawn
/// with probability alpha, Sec. V); activity accounting (Table I, Fig. 4); and a clock with a
/// fixed step. `run_local` (runner.hpp) drives one subteam on one task; an online coordinator
/// drives the whole fleet through the executor contract below.
///
/// Executor contract (structural: the world includes no coordinator header). A coordinator
///  - writes: `add_task(id, spec, eta)` when a mission releases a task (the id is the
///    coordinator's: ids may be sparse and come in any order), `assign(agent, task)` when
///    subteams form, `set_plan` / `apply` with the local plans, and calls `step()`;
///  - reads: `now()`, `events()` (the last step's events, also returned by `step()`),
///    `state(agent)` (position, alive, activity, engaged subtask, and `free_at` / `free_pos`:
///    when and where an executing agent will be free), `view(task, subteam, buf, not_before)`
///    (the local problem of a subteam), `assignment(agent)`, `task_done(task)` and
///    `known_done(task)`.
/// Mission releases and failures are the caller's: it adds a mission's tasks when the mission
/// is released, and schedules failures (`schedule_random_failures`). Metrics come from
/// `activity_time()` (Table I's T/W/X agents) and `timeline()` (agent modes over time).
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
///  4. The clock advances. A hidden subtask is detected when a live agent assigned to its
///     task (`assign`: the subteam's own agents sense for it, Sec. III-B case 2) is within
///     `sensing_radius` of it; the event names the first such agent by id. Agents working
///     for another task, or for none, detect nothing.
///  5. Started static subtasks whose duration has elapsed are done; their participants go on
///     with their next entries. Agents on a visit entry that are on its goal, with the entry's
///     time reached, go on.
///  6. A pending static subtask starts when every live agent whose current entry serves it
///     is at its location with the entry's start time reached, and at least n_j of them are
///     capable; it takes eta(n_j, a_j, k) for those k capable agents.
///  7. A moving target is captured once at least n_j capable live agents whose current entry
///     serves it, with the entry's time reached, stay within `capture_radius` for
///     `capture_dwell` seconds (docs/scenario.md: 1 m, 1 s); while they do it is in progress, and it
///     is interrupted when they no longer do. Targets are taken in id order, so agents that
///     go on from a captured target may already count for a later one in the same step.
///  8. Every agent's activity is updated (an agent_idle event when a plan has run out), and
///     dt times the number of agents in each activity is added to `activity_time()`, overall
///     and per agent type (its capability set); every `record_every` seconds the counts are
///     appended to `timeline()` (and once, at the start of the first step). Each task with
///     targets left reports a `targets_moved` event.
/// Entry times are not-before times: agents travel ahead and wait, but no subtask starts, no
/// capture counts and no visit completes before its entry's time (so subteams whose plans
/// share a not-before start, Alg. 1's together groups, start at one step). Entries for
/// subtasks that are done, or started without the agent, are skipped. An agent executing a
/// started subtask finishes it before it follows a new plan. Events of one step come in rule
/// order, and within a rule in agent or subtask id order; those of rules 1 to 3 carry the
/// step's start time t, the others t + dt.
///
/// Cost: a step is linear in agents and subtasks, never in their product (bench/sim). Sensing
/// looks at the hidden subtasks of the task each agent works for (bucketed per task: a region
/// holds tens of subtasks, too few for a spatial tree to pay); starts and captures are driven
/// from the agents' current entries (each subtask knows the live agents whose current entry
/// serves it); running static subtasks are listed apart.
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
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/assert.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
#include "hulk/sim/activity.hpp"
#include "hulk/sim/random.hpp"
#include "hulk/sim/world_types.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::sim {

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
    if (!(opt_.record_every >= 0.0))
      throw invalid_argument("world: record_every must be >= 0 (0: no timeline)");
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

  /// Adds a task under the caller's id (the coordinator's task graph is the one authority on
  /// task ids: they may be sparse and come in any order). Its kind decides how its subtasks
  /// behave: `static_unknown` subtasks are hidden until detected, `dynamic_known` ones are
  /// moving targets (starting at their locations), `static_known` ones are known and fixed.
  /// Subtask ids are the world's, dense in the order of addition. Throws
  /// `hulk::invalid_argument` for an invalid or repeated id, a subtask outside the region or
  /// with n_j = 0 (and then adds nothing).
  task_id add_task(task_id id, const task_spec<Dim>& spec, F eta) {
    if (!id.valid())
      throw invalid_argument("world::add_task: task '" + spec.name + "' has an invalid id");
    if (slot_.contains(id))
      throw invalid_argument("world::add_task: task " + std::to_string(id.value()) + " ('" +
                             spec.name + "') exists already");
    for (std::size_t j = 0; j < spec.subtasks.size(); ++j) {
      const auto& s = spec.subtasks[j];
      if (s.required == 0)
        throw invalid_argument("world::add_task: subtask " + std::to_string(j) + " of task '" +
                               spec.name + "' requires no agent");
      if ((s.location - spec.area.center).norm() > spec.area.radius + opt_.arrival_tolerance)
        throw invalid_argument("world::add_task: subtask " + std::to_string(j) + " of task '" +
                               spec.name + "' lies outside the task's region");
    }
    const std::size_t slot = tasks_.size();
    // Designated initialisation: F need not be default-constructible.
    world_task<F, Dim> t{
        .id = id, .name = spec.name, .area = spec.area, .kind = spec.kind, .eta = std::move(eta)};
    task_index x;
    for (const auto& s : spec.subtasks) {
      const std::size_t k = subtasks_.size();
      world_subtask<Dim> w;
      w.id = subtask_id{k};
      w.task = id;
      w.required = s.required;
      w.action = s.action;
      w.location = s.location;
      w.moving = spec.kind == task_kind::dynamic_known;
      w.hidden = spec.kind == task_kind::static_unknown;
      if (w.moving) {
        w.heading = random_unit(s.location.size());
        moving_.push_back(k);
        ++x.moving_left;
      }
      if (w.hidden) {
        x.hidden.push_back(k);
      } else {
        w.detected_at = now_;
        t.known.push_back(k);
      }
      t.subtasks.push_back(k);
      subtasks_.push_back(std::move(w));
      task_slot_of_.push_back(slot);
      servers_.emplace_back();
    }
    tasks_.push_back(std::move(t));
    index_.push_back(std::move(x));
    slot_.emplace(id, slot);
    next_task_id_ = std::max(next_task_id_, std::uint64_t{id.value()} + 1);
    return id;
  }
  /// Adds a task under the next unused id (one past the largest id so far; 0 first).
  task_id add_task(const task_spec<Dim>& spec, F eta) {
    return add_task(allocate_task_id(), spec, std::move(eta));
  }

  /// Adds any `Task` (read through `task_traits`) under the caller's id, with the same rules.
  template <Task T>
  requires(!std::is_same_v<T, task_spec<Dim>>) task_id add_task(task_id id, const T& task, F eta) {
    return add_task(id, spec_of(task), std::move(eta));
  }
  /// Adds any `Task` under the next unused id.
  template <Task T>
  requires(!std::is_same_v<T, task_spec<Dim>>) task_id add_task(const T& task, F eta) {
    return add_task(allocate_task_id(), spec_of(task), std::move(eta));
  }

  /// The agent works for `task` from now on (an invalid id: for none): it senses for that
  /// task's hidden subtasks (rule 4). Throws `hulk::invalid_argument` for an unknown agent or
  /// task.
  void assign(agent_id agent, task_id task) {
    world_agent<Dim>& a = at(agent);
    const std::size_t to = task.valid() ? slot_of(task, "world::assign") : no_slot;
    if (a.task.valid())
      erase_sorted(index_[slot_of(a.task, "world::assign")].members, agent.index());
    a.task = task.valid() ? task : task_id{};
    if (to != no_slot) insert_sorted(index_[to].members, agent.index());
  }
  /// The task the agent works for (invalid: none).
  [[nodiscard]] task_id assignment(agent_id agent) const { return agent_at(agent).task; }

  /// The agent stops for good at `time` (docs/scenario.md: failures).
  void schedule_failure(agent_id agent, time_point time) { at(agent).fails_at = time; }
  /// docs/scenario.md's failures: each agent added so far fails with probability `alpha`, at a time
  /// uniform in [0, window) (absolute), drawn in agent-id order with `draw_failures`
  /// (random.hpp), so a seed gives the same failures on every platform. An agent drawn to
  /// fail gets that time as by `schedule_failure`; the others keep theirs. Throws
  /// `hulk::invalid_argument` for alpha outside [0, 1] or a window that is not positive and
  /// finite.
  void schedule_random_failures(double alpha, duration window, std::uint64_t seed) {
    if (!(alpha >= 0.0 && alpha <= 1.0))
      throw invalid_argument("world::schedule_random_failures: alpha = " + std::to_string(alpha) +
                             " is not a probability");
    if (!(window > 0.0 && window < infinity))
      throw invalid_argument("world::schedule_random_failures: the window " +
                             std::to_string(window) + " s must be positive and finite");
    for (const failure& f : draw_failures(agents_.size(), alpha, window, seed))
      agents_[f.agent].fails_at = f.time;
  }

  /// Replaces the agent's plan (an executing agent finishes its subtask first).
  void set_plan(agent_id agent, std::vector<coordinate::plan_entry<Dim>> entries) {
    world_agent<Dim>& a = at(agent);
    for (const auto& e : entries)
      if (!e.is_visit() && e.subtask.index() >= subtasks_.size())
        throw invalid_argument("world::set_plan: the plan of agent " +
                               std::to_string(agent.value()) + " names subtask " +
                               std::to_string(e.subtask.value()) + ", which does not exist");
    if (!a.alive) return;
    const std::size_t i = agent.index();
    unserve(i);
    a.plan = std::move(entries);
    a.cursor = 0;
    a.leg_open = false;
    skip_stale_entries(i);
    serve(i);
    a.idle_reported = a.current() == nullptr;
    a.activity = activity_of(i);
  }
  /// Applies the plans of a strategy's answer when it replanned.
  void apply(const coordinate::coordination_result<Dim>& r) {
    if (!r.replanned) return;
    for (const auto& pl : r.plans) set_plan(pl.agent, pl.entries);
  }

  /// Advances the world by one step (see the file comment) and returns its events (the span
  /// `events()` returns until the next step).
  std::span<const world_event> step() {
    events_.clear();
    if (opt_.record_every > 0.0 && steps_ == 0) record();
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
    update_activities();
    for (std::size_t slot = 0; slot < tasks_.size(); ++slot)
      if (index_[slot].moving_left > 0)
        emit(coordinate::event_kind::targets_moved, agent_id{}, subtask_id{}, tasks_[slot].id);
    return events_;
  }
  /// The events of the last step (empty before the first).
  [[nodiscard]] std::span<const world_event> events() const noexcept { return events_; }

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

  /// The agent as a strategy sees it now (as in `view`): position, speed, capabilities, alive,
  /// activity, the static subtask it executes (`engaged`) and when and where it will be free
  /// of it (`free_at`, `free_pos`: now and here when it executes nothing).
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

  /// Agent-seconds in each activity accumulated over the steps so far (rule 8), overall and
  /// per agent type; `average(a)` gives Table I's time-averaged counts.
  [[nodiscard]] const activity_totals& activity_time() const noexcept { return totals_; }
  /// The number of agents in each activity now, overall and per agent type.
  [[nodiscard]] activity_snapshot activity_sample() const {
    activity_snapshot s;
    s.time = now_;
    for (capability_set caps : types_) s.by_type.push_back({.caps = caps, .counts = {}});
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      const std::size_t k = activity_slot(agents_[i].activity);
      ++s.overall.agents[k];
      ++s.by_type[type_of_[i]].counts.agents[k];
    }
    return s;
  }
  /// The counts recorded every `record_every` seconds (rule 8), in time order.
  [[nodiscard]] std::span<const activity_record> timeline() const noexcept { return timeline_; }

  [[nodiscard]] time_point now() const noexcept { return now_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  [[nodiscard]] const world_options& options() const noexcept { return opt_; }
  [[nodiscard]] std::span<const world_agent<Dim>> agents() const noexcept { return agents_; }
  [[nodiscard]] std::span<const world_subtask<Dim>> subtasks() const noexcept { return subtasks_; }
  /// Every task, in the order they were added.
  [[nodiscard]] std::span<const world_task<F, Dim>> tasks() const noexcept { return tasks_; }
  [[nodiscard]] const world_agent<Dim>& agent(agent_id id) const { return agent_at(id); }
  [[nodiscard]] const world_subtask<Dim>& subtask(subtask_id id) const {
    return subtasks_.at(id.index());
  }
  [[nodiscard]] const world_task<F, Dim>& task(task_id id) const { return task_at(id); }
  /// True when a task with this id was added.
  [[nodiscard]] bool has_task(task_id id) const { return slot_.contains(id); }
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
  static constexpr std::size_t no_slot = std::numeric_limits<std::size_t>::max();
  // What the world keeps per task, beside `world_task`, to stay off agents x subtasks loops.
  struct task_index {
    std::vector<std::size_t> members{};  ///< Agents assigned to it, by index, ascending
    std::vector<std::size_t> hidden{};   ///< Its undetected subtasks, by index, ascending
    std::size_t moving_left = 0;         ///< Its moving targets not yet captured
  };

  static void insert_sorted(std::vector<std::size_t>& v, std::size_t x) {
    const auto it = std::lower_bound(v.begin(), v.end(), x);
    HULK_ASSERT(it == v.end() || *it != x, "an index is listed once");
    v.insert(it, x);
  }
  static void erase_sorted(std::vector<std::size_t>& v, std::size_t x) {
    const auto it = std::lower_bound(v.begin(), v.end(), x);
    HULK_ASSERT(it != v.end() && *it == x, "the index is listed");
    v.erase(it);
  }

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
    const auto type = std::find(types_.begin(), types_.end(), caps);
    type_of_.push_back(static_cast<std::size_t>(type - types_.begin()));
    if (type == types_.end()) {
      types_.push_back(caps);
      totals_.by_type.push_back({.caps = caps, .seconds = {}});
      type_counts_.emplace_back();
    }
    return agents_.back().id;
  }
  task_id allocate_task_id() const {
    if (next_task_id_ >= task_id::invalid().value())
      throw invalid_argument("world::add_task: no task id is left after " +
                             std::to_string(next_task_id_ - 1));
    return task_id{next_task_id_};
  }
  template <Task T>
  [[nodiscard]] task_spec<Dim> spec_of(const T& task) const {
    task_spec<Dim> spec;
    spec.area.center = vector(task_traits<T>::center(task));
    spec.area.radius = task_traits<T>::radius(task);
    spec.kind = task_traits<T>::kind(task);
    task_traits<T>::for_each_subtask(
        task, [&](std::size_t required, std::size_t action, const auto& location) {
          spec.subtasks.push_back(
              {.required = required, .action = action_id{action}, .location = vector(location)});
        });
    return spec;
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
    return const_cast<world_agent<Dim>&>(std::as_const(*this).agent_at(id));
  }
  const world_agent<Dim>& agent_at(agent_id id) const {
    if (id.index() >= agents_.size())
      throw invalid_argument("world: agent " + std::to_string(id.value()) + " does not exist (" +
                             std::to_string(agents_.size()) + " agents)");
    return agents_[id.index()];
  }
  std::size_t slot_of(task_id id, const char* who) const {
    const auto it = slot_.find(id);
    if (it == slot_.end())
      throw invalid_argument(std::string(who) + ": task " +
                             (id.valid() ? std::to_string(id.value()) : std::string("(invalid)")) +
                             " does not exist (" + std::to_string(tasks_.size()) + " tasks)");
    return it->second;
  }
  const world_task<F, Dim>& task_at(task_id id) const { return tasks_[slot_of(id, "world")]; }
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

  // servers_[k] lists the live agents whose current entry serves subtask k. Every change of
  // an agent's current entry goes through unserve (before) and serve (after).
  void unserve(std::size_t i) {
    const auto* e = agents_[i].current();
    if (agents_[i].alive && e != nullptr && !e->is_visit())
      erase_sorted(servers_[e->subtask.index()], i);
  }
  void serve(std::size_t i) {
    const auto* e = agents_[i].current();
    if (agents_[i].alive && e != nullptr && !e->is_visit())
      insert_sorted(servers_[e->subtask.index()], i);
  }
  // Moves the cursor past entries that can no longer be served by agent i (the caller keeps
  // servers_).
  void skip_stale_entries(std::size_t i) {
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
  void skip_stale(std::size_t i) {
    unserve(i);
    skip_stale_entries(i);
    serve(i);
  }
  void advance(std::size_t i) {
    unserve(i);
    ++agents_[i].cursor;
    agents_[i].leg_open = false;
    skip_stale_entries(i);
    serve(i);
  }
  [[nodiscard]] bool time_reached(const coordinate::plan_entry<Dim>& e) const noexcept {
    return e.time <= now_ + opt_.time_tolerance;
  }
  [[nodiscard]] vector goal_of(const coordinate::plan_entry<Dim>& e) const {
    if (e.is_visit()) return e.goal;
    return subtasks_[e.subtask.index()].location;
  }

  // Rule 1.
  void fail_agents(time_point t1) {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      world_agent<Dim>& a = agents_[i];
      if (!a.alive || a.fails_at > t1 + opt_.time_tolerance) continue;
      unserve(i);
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
    erase_sorted(running_, s.id.index());
    emit(coordinate::event_kind::subtask_interrupted, agent_id{}, s.id, s.task);
  }
  // Rule 2.
  void move_targets() {
    const double step = opt_.target_speed * opt_.dt;
    const double noise = opt_.target_heading_noise * std::sqrt(opt_.dt);
    for (std::size_t k : moving_) {
      world_subtask<Dim>& s = subtasks_[k];
      const region<Dim>& area = tasks_[task_slot_of_[k]].area;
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
  // Rule 3.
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
  // Rule 4: per task, its undetected subtasks against its own live agents. Tasks are kept in
  // the order they were added and their subtasks are consecutive, so detections come in
  // subtask id order.
  void detect() {
    for (std::size_t slot = 0; slot < tasks_.size(); ++slot) {
      task_index& x = index_[slot];
      if (x.hidden.empty() || x.members.empty()) continue;
      bool any = false;
      for (std::size_t k : x.hidden) {
        world_subtask<Dim>& s = subtasks_[k];
        for (std::size_t i : x.members) {
          const world_agent<Dim>& a = agents_[i];
          if (!a.alive || (a.pos - s.location).norm() > opt_.sensing_radius) continue;
          s.hidden = false;
          s.detected_at = now_;
          tasks_[slot].known.push_back(k);
          emit(coordinate::event_kind::subtask_detected, a.id, s.id, s.task);
          any = true;
          break;
        }
      }
      if (any) std::erase_if(x.hidden, [&](std::size_t k) { return !subtasks_[k].hidden; });
    }
  }
  // Rule 5, static subtasks.
  void finish_static() {
    due_.clear();
    for (std::size_t k : running_)
      if (subtasks_[k].expected_end <= now_ + opt_.time_tolerance) due_.push_back(k);
    for (std::size_t k : due_) {
      world_subtask<Dim>& s = subtasks_[k];
      erase_sorted(running_, k);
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
  // Rule 5, visits.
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
  // Rule 6: the candidates are the subtasks named by free live agents' current entries.
  void start_static() {
    candidates_.clear();
    for (const world_agent<Dim>& a : agents_) {
      if (!a.alive || a.engaged.valid()) continue;
      const auto* e = a.current();
      if (e == nullptr || e->is_visit()) continue;
      const world_subtask<Dim>& s = subtasks_[e->subtask.index()];
      if (!s.moving && !s.hidden && s.phase == phase::pending)
        candidates_.push_back(e->subtask.index());
    }
    std::sort(candidates_.begin(), candidates_.end());
    candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
    for (std::size_t k : candidates_) {
      world_subtask<Dim>& s = subtasks_[k];
      ready_.clear();
      bool all_there = true;
      for (std::size_t i : servers_[k]) {
        const world_agent<Dim>& a = agents_[i];
        if (a.engaged.valid()) continue;
        const bool there =
            (a.pos - s.location).norm() <= opt_.arrival_tolerance && time_reached(*a.current());
        if (!there)
          all_there = false;
        else if (a.caps.contains(s.action))
          ready_.push_back(i);
      }
      if (!all_there || ready_.size() < s.required) continue;
      const auto& t = tasks_[task_slot_of_[k]];
      const duration length = t.eta(s.required, action_index(s.action), ready_.size());
      s.phase = phase::in_progress;
      s.started_at = now_;
      s.expected_end = now_ + length;
      s.participants = ready_;
      insert_sorted(running_, k);
      for (std::size_t i : ready_) agents_[i].engaged = s.id;
      emit(coordinate::event_kind::subtask_started, agent_id{}, s.id, s.task);
    }
  }
  // Rule 7: every target not yet captured, in id order, with the agents serving it.
  void capture_targets() {
    bool any_done = false;
    for (std::size_t k : moving_) {
      world_subtask<Dim>& s = subtasks_[k];
      if (servers_[k].empty() && s.phase != phase::in_progress) continue;
      ready_.clear();
      for (std::size_t i : servers_[k]) {
        const world_agent<Dim>& a = agents_[i];
        if (!a.caps.contains(s.action) || !time_reached(*a.current())) continue;
        if ((a.pos - s.location).norm() <= opt_.capture_radius) ready_.push_back(i);
      }
      if (ready_.size() >= s.required) {
        if (s.phase == phase::pending) {
          s.phase = phase::in_progress;
          s.started_at = now_;
          s.expected_end = now_ + opt_.capture_dwell;
          emit(coordinate::event_kind::subtask_started, agent_id{}, s.id, s.task);
        }
        s.participants = ready_;
        if (now_ + opt_.time_tolerance >= s.started_at + opt_.capture_dwell) {
          s.phase = phase::done;
          s.done_at = now_;
          s.participants.clear();
          --index_[task_slot_of_[k]].moving_left;
          any_done = true;
          emit(coordinate::event_kind::subtask_done, agent_id{}, s.id, s.task);
          const std::vector<std::size_t> team = servers_[k];
          for (std::size_t i : team) advance(i);
        }
      } else if (s.phase == phase::in_progress) {
        s.participants.clear();
        s.phase = phase::pending;
        s.started_at = infinity;
        s.expected_end = infinity;
        emit(coordinate::event_kind::subtask_interrupted, agent_id{}, s.id, s.task);
      }
    }
    if (any_done)
      std::erase_if(moving_, [&](std::size_t k) { return subtasks_[k].phase == phase::done; });
  }
  // Rule 8.
  void update_activities() {
    activity_counts overall{};
    for (activity_counts& c : type_counts_) c = {};
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      world_agent<Dim>& a = agents_[i];
      a.activity = activity_of(i);
      if (a.alive && a.current() == nullptr && !a.idle_reported && !a.engaged.valid()) {
        a.idle_reported = true;
        emit(coordinate::event_kind::agent_idle, a.id, subtask_id{}, task_id{});
      }
      const std::size_t k = activity_slot(a.activity);
      ++overall.agents[k];
      ++type_counts_[type_of_[i]].agents[k];
    }
    totals_.elapsed = now_;
    for (std::size_t k = 0; k < activity_kinds; ++k) {
      totals_.overall.agent_seconds[k] += opt_.dt * static_cast<double>(overall.agents[k]);
      for (std::size_t t = 0; t < types_.size(); ++t)
        totals_.by_type[t].seconds.agent_seconds[k] +=
            opt_.dt * static_cast<double>(type_counts_[t].agents[k]);
    }
    if (opt_.record_every > 0.0 &&
        now_ + opt_.time_tolerance >=
            static_cast<double>(records_passed_ + 1) * opt_.record_every) {
      timeline_.push_back({.time = now_, .counts = overall});
      while (now_ + opt_.time_tolerance >=
             static_cast<double>(records_passed_ + 1) * opt_.record_every)
        ++records_passed_;
    }
  }
  // The record taken before the first step.
  void record() {
    activity_record r{.time = now_, .counts = {}};
    for (const world_agent<Dim>& a : agents_) ++r.counts.agents[activity_slot(a.activity)];
    timeline_.push_back(r);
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
  std::vector<world_task<F, Dim>> tasks_{};  ///< In the order they were added (their slots)
  std::vector<world_event> events_{};
  // Indexes (see the file comment: cost).
  std::unordered_map<task_id, std::size_t> slot_{};  ///< Task id -> slot in tasks_
  std::uint64_t next_task_id_ = 0;                   ///< One past the largest task id so far
  std::vector<task_index> index_{};                  ///< By task slot
  std::vector<std::size_t> task_slot_of_{};          ///< By subtask index
  std::vector<std::vector<std::size_t>> servers_{};  ///< By subtask index
  std::vector<std::size_t> moving_{};                ///< Moving targets not yet captured, ascending
  std::vector<std::size_t> running_{};               ///< Started static subtasks, ascending
  std::vector<std::size_t> candidates_{}, ready_{}, due_{};  ///< Scratch of rules 5 to 7
  // Activity accounting (rule 8).
  std::vector<capability_set> types_{};         ///< Agent types, in order of first appearance
  std::vector<std::size_t> type_of_{};          ///< By agent index: its type
  std::vector<activity_counts> type_counts_{};  ///< Scratch of rule 8, by type
  activity_totals totals_{};
  std::vector<activity_record> timeline_{};
  std::size_t records_passed_ = 0;  ///< Multiples of record_every the timeline has passed
};

}  // namespace hulk::sim
