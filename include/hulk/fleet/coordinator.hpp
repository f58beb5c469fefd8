#pragma once
/// @file
/// The online HULK coordinator (paper, Sec. III-C, Alg. 1, Sec. III-B): an event-driven
/// loop that knows no simulator. It is told missions (`release`) and, at every step of the
/// fleet, what the executor observed (`update`: the clock, subtask detections, starts and
/// completions, agent failures); it answers with commands (local plans, and the task each
/// agent works for).
///
/// Rules, in the order `update` applies them:
///  1. Failures reported by the executor mark agents unavailable for good (replan trigger).
///  2. Every subteam executing a task passes the step's events of its task and members to
///     its local strategy (`Strategies`: routing, exploration or coalitions by the task's
///     kind) and forwards new local plans. A subtask done is recorded in the task graph (it
///     stays done if the task is reopened). When the strategy reports the task complete,
///     the task is finished, its mission advances, and the subteam goes on with its next
///     task or dissolves, its agents returning to the pool. When it reports infeasible, the
///     task is reopened (progress kept) and the subteam dissolves (trigger III).
///  3. Replanning (Alg. 1 through `Planner`) when triggered: (I) more than half of the tasks
///     of the last plan are done, (II) a mission was released, (III) a local strategy was
///     infeasible, an agent failed, or (ours) tasks wait while no subteam holds any and
///     the fleet changed since the last plan. Executing tasks are never preempted: their
///     subteams are given to the planner as existing subteams it may extend; the others
///     dissolve when their task ends. Subteams still forming (not started) are replaced by
///     the new plan. Tasks the planner reports beyond the usable fleet are failed (agents
///     never recover), with their dependents; so are the ready tasks when nothing executes
///     and the planner forms no subteam at all (no later plan could).
///  4. A forming subteam begins its next task when every member has joined (an agent
///     planned from a subteam still executing joins when that task ends), every
///     predecessor of the task is finished, and every subteam holding a task that must
///     start together with it is ready too; then all of them begin at once with one common
///     not-before start (the latest arrival of their members at their regions), which their
///     strategies respect. Members waiting for the start travel to the task's region.
///  5. A mission is done when all its tasks are finished; its executed start order (each
///     task at its first start: a together member reopened later is redone alone) is then
///     checked against its automaton (missions.hpp).
///
/// Missions are released between updates. `release` called while an update runs (from the
/// planner, a local strategy or an observer hook, which would change the task graph under the
/// planning problem being solved) is rejected with `invalid_input`, and `update` called from
/// inside an update throws `hulk::invalid_argument`; a mission that arrives during a replan
/// is released after `update` returns and planned at the next one (trigger II).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "hulk/assign/estimate.hpp"
#include "hulk/assign/graph_entries.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/fleet/concepts.hpp"
#include "hulk/fleet/hulk_planner.hpp"
#include "hulk/fleet/missions.hpp"
#include "hulk/fleet/problem.hpp"
#include "hulk/fleet/strategies.hpp"
#include "hulk/fleet/types.hpp"
#include "hulk/task/task_graph.hpp"

namespace hulk::fleet {

struct coordinator_options {
  std::size_t num_actions = 3;          ///< Size of the action table
  ltl::poset_options posets{};          ///< Work budgets of the poset extraction
  ltl::automaton_options automata{};    ///< State limit of the mission automata
  double half_done_fraction = 0.5;      ///< Trigger (I): more than this share of the last plan done
  bool replan_on_failure = true;        ///< Replan when an agent fails
  bool preposition = true;              ///< Members waiting for a start travel to the region
};

/// Statistics of a run (paper, Table I).
struct coordinator_statistics {
  timing planning{};        ///< Planner calls (assignment + formation), wall clock
  timing local_planning{};  ///< Local strategy calls that planned, wall clock
  std::size_t replans = 0;
  std::map<trigger, std::size_t> replans_by_trigger{};
  std::size_t tasks_finished = 0;
  std::size_t tasks_failed = 0;
  std::size_t reopened = 0;
};

/// A mission as the coordinator tracks it.
struct mission_record {
  mission_id id{};
  std::string formula{};
  time_point released = 0.0;
  time_point done = infinity;  ///< When its last task finished
  bool failed = false;
  std::string failure_reason{};  ///< Why it failed: the reason of its first failed task
  bool accepted = false;       ///< The executed start order was accepted (set when done)
  std::vector<task_id> tasks{};
};

/// A subteam as the coordinator tracks it.
struct team_record {
  team_id id{};
  std::vector<agent_id> members{};  ///< Planned members (from the last plan), joined or not
  std::vector<agent_id> crew{};     ///< Who executes `current` (fixed for the task)
  std::vector<task_id> queue{};     ///< Tasks still to begin, in order
  task_id current{};                ///< The task it executes (invalid while forming)
  time_point started = 0.0;
  time_point expected_end = infinity;
  time_point not_before = -infinity;
};

template <int Dim = 2, DurationFunction F = saturating_duration, class Nav = straight_line_navigation,
          class Data = void, class Planner = hulk_planner, class Strategies = default_strategies<Dim>,
          class Observer = null_observer>
requires FleetPlanner<Planner, planning_problem<Dim, F, Nav, Data>> &&
    StrategySet<Strategies, coordinate::local_problem<F, Dim, Nav, Data>> && CoordinatorObserver<Observer>
class coordinator {
 public:
  using task_type = fleet_task<Dim, F>;
  using graph_type = task::task_graph<task_type>;
  using local_problem_type = coordinate::local_problem<F, Dim, Nav, Data>;
  using planning_problem_type = planning_problem<Dim, F, Nav, Data>;
  using vector = Eigen::Matrix<double, Dim, 1>;

  /// The fleet is given by its agent ids (the executor knows the rest); `nav` is the model
  /// the planner's estimates use (the executor moves agents by its own).
  explicit coordinator(std::vector<agent_id> fleet, coordinator_options options = {}, Planner planner = {},
                       Strategies strategies = {}, Nav nav = {}, Observer observer = {})
      : opt_(std::move(options)),
        planner_(std::move(planner)),
        strategies_(std::move(strategies)),
        nav_(std::move(nav)),
        obs_(std::move(observer)),
        fleet_(std::move(fleet)) {
    std::vector<agent_id> sorted = fleet_;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      if (!sorted[i].valid()) throw invalid_argument("coordinator: an agent has no valid id");
      if (i > 0 && sorted[i] == sorted[i - 1])
        throw invalid_argument("coordinator: agent id " + std::to_string(sorted[i].value()) + " appears twice");
    }
    for (agent_id a : fleet_) agents_[a] = agent_record{};
  }

  /// Mission released at `now` (paper, Sec. II-B): decomposed into the chosen poset's tasks,
  /// added to the task graph, replanning at the next update (trigger II). Invalid input
  /// (an unparsable or non-co-safe formula, a proposition without a task, a repeated
  /// mission id, a call from inside `update`) is answered with `invalid_input` and changes
  /// nothing.
  release_result release(const mission_release<Dim, F>& m, time_point now) {
    release_result out;
    if (updating_) {
      out.message = "mission " + std::to_string(m.id.value()) +
                    " was released during an update (from the planner, a strategy or an observer); "
                    "release it between updates";
      return out;
    }
    if (missions_.count(m.id) != 0) {
      out.message = "mission " + std::to_string(m.id.value()) + " was already released";
      return out;
    }
    std::map<std::string, const task_type*> by_name;
    for (const task_type& t : m.tasks)
      if (!by_name.emplace(t.name, &t).second) {
        out.message = "two tasks are named '" + t.name + "'";
        return out;
      }
    decomposition d = decompose(m.formula, opt_.posets, opt_.automata);
    out.time_s = d.time_s;
    out.posets_found = d.alternatives;
    if (d.status != hulk::status::optimal) {
      out.message = d.message;
      return out;
    }
    const ltl::poset& p = d.poset;
    for (std::size_t i = 0; i < p.task_count(); ++i)
      if (by_name.count(p.task_name(i)) == 0) {
        out.message = "proposition '" + p.task_name(i) + "' names no task of the mission";
        return out;
      }
    const std::vector<task_id> ids =
        graph_.add_mission(m.id, p, [&](std::size_t i) { return *by_name.at(p.task_name(i)); });
    for (task_id t : ids)
      if (graph_.payload(t).kind == task_kind::static_unknown) estimate_size_[t] = graph_.payload(t).subtasks.size();
    mission_record rec;
    rec.id = m.id;
    rec.formula = m.formula;
    rec.released = now;
    rec.tasks = ids;
    missions_.emplace(m.id, std::move(rec));
    automata_.emplace(m.id, std::move(*d.automaton));
    trace_record tr;
    tr.what = trace_record::kind::mission_released;
    tr.time = now;
    tr.mission = m.id;
    tr.text = m.formula;
    tr.tasks = ids;
    for (const auto& [a, b] : p.before_pairs()) tr.before.emplace_back(ids[a], ids[b]);
    for (const auto& g : p.together_groups()) {
      std::vector<task_id> group;
      for (std::size_t i : g) group.push_back(ids[i]);
      tr.together.push_back(std::move(group));
    }
    for (std::size_t i = 0; i < ids.size(); ++i) {
      out.tasks.emplace_back(p.task_name(i), ids[i]);
      tr.names.push_back(p.task_name(i));
    }
    out.before_pairs = p.before_pairs().size();
    out.together_groups = p.together_groups().size();
    emit(std::move(tr));
    request(trigger::new_mission);
    out.status = hulk::status::optimal;
    return out;
  }

  /// One step of the fleet (see the file comment): reads the executor's clock, events and
  /// local problems, and answers with commands.
  template <FleetExecutor E>
  requires std::same_as<typename E::problem_type, local_problem_type>
  [[nodiscard]] commands<Dim> update(const E& e) {
    if (updating_) throw invalid_argument("coordinator::update: called from inside an update");
    const scoped_flag busy(updating_);
    commands<Dim> out;
    now_ = e.now();
    typename E::buffers_type buf;
    // 1. Failures.
    for (const auto& r : e.events()) {
      const coordinate::event& ev = r.event;
      if (ev.kind != coordinate::event_kind::agent_failed || !ev.agent.valid()) continue;
      auto it = agents_.find(ev.agent);
      if (it == agents_.end() || it->second.failed) continue;
      it->second.failed = true;
      trace_record tr;
      tr.what = trace_record::kind::agent_failed;
      tr.time = now_;
      tr.agents = {ev.agent};
      emit(std::move(tr));
      if (opt_.replan_on_failure) request(trigger::agent_failed);
    }
    // 2. Executing subteams.
    std::vector<team_id> ids;
    for (const auto& [id, t] : teams_)
      if (t.current.valid()) ids.push_back(id);
    for (team_id id : ids) step_team(e, buf, id, out);
    // 3. Replanning.
    if (pending_) {
      replan(e, *pending_, out);
      pending_.reset();
    } else if (idle_check_ && waiting_without_team()) {
      replan(e, trigger::idle_fleet, out);
    }
    idle_check_ = false;
    // 4. Starts.
    begin_ready(e, buf, out);
    return out;
  }

  // --- what the coordinator knows ------------------------------------------------------
  [[nodiscard]] const graph_type& graph() const noexcept { return graph_; }
  [[nodiscard]] const std::map<mission_id, mission_record>& missions() const noexcept { return missions_; }
  [[nodiscard]] const std::map<team_id, team_record>& teams() const noexcept { return teams_; }
  [[nodiscard]] const coordinator_statistics& statistics() const noexcept { return stats_; }
  [[nodiscard]] const Observer& observer() const noexcept { return obs_; }
  [[nodiscard]] Observer& observer() noexcept { return obs_; }
  [[nodiscard]] bool all_missions_over() const {
    for (const auto& [id, m] : missions_)
      if (!(m.done < infinity) && !m.failed) return false;
    return true;
  }
  [[nodiscard]] bool agent_failed(agent_id a) const {
    const auto it = agents_.find(a);
    return it != agents_.end() && it->second.failed;
  }
  /// The subteam whose task an agent executes now (invalid: none).
  [[nodiscard]] team_id working_team_of(agent_id a) const {
    const auto it = agents_.find(a);
    return it == agents_.end() ? team_id{} : it->second.working;
  }
  /// The subteam the last plan put an agent in (invalid: the pool).
  [[nodiscard]] team_id planned_team_of(agent_id a) const {
    const auto it = agents_.find(a);
    return it == agents_.end() ? team_id{} : it->second.planned;
  }

 private:
  struct agent_record {
    team_id working{};  ///< The subteam whose current task it executes (invalid: none)
    team_id planned{};  ///< The subteam the last plan put it in (invalid: the pool)
    team_id sent_to{};  ///< The forming subteam whose region it was sent to
    bool failed = false;
  };
  struct running {
    typename Strategies::instance strategy;
    time_point last_call = 0.0;
  };
  /// Set for the lifetime of the guard (an update), cleared on every exit.
  class scoped_flag {
   public:
    explicit scoped_flag(bool& flag) : flag_(flag) { flag_ = true; }
    scoped_flag(const scoped_flag&) = delete;
    scoped_flag& operator=(const scoped_flag&) = delete;
    ~scoped_flag() { flag_ = false; }

   private:
    bool& flag_;
  };

  void emit(trace_record r) {
    if constexpr (requires { obs_.on_trace(r); }) obs_.on_trace(r);
  }
  void request(trigger t) {
    if (!pending_) pending_ = t;
  }

  [[nodiscard]] std::vector<agent_id> alive_members(const team_record& t) const {
    std::vector<agent_id> out;
    for (agent_id a : t.members)
      if (!agents_.at(a).failed) out.push_back(a);
    return out;
  }

  /// Local problem of a team's task, over its crew.
  template <class E>
  [[nodiscard]] local_problem_type view_of(const E& e, typename E::buffers_type& buf, const team_record& t) const {
    return e.view(t.current, t.crew, buf, t.not_before);
  }

  template <class E>
  void step_team(const E& e, typename E::buffers_type& buf, team_id id, commands<Dim>& out) {
    team_record& t = teams_.at(id);
    std::vector<coordinate::event> local;
    std::set<agent_id> mine(t.crew.begin(), t.crew.end());
    bool detected = false;
    for (const auto& r : e.events()) {
      const coordinate::event& ev = r.event;
      const bool relevant = r.task.valid() ? r.task == t.current : (ev.agent.valid() && mine.count(ev.agent) != 0);
      if (!relevant) continue;
      local.push_back(ev);
      if (ev.kind == coordinate::event_kind::subtask_done && ev.subtask.valid() && r.task == t.current)
        graph_.mark_subtask_done(t.current, ev.subtask);
      detected = detected || (ev.kind == coordinate::event_kind::subtask_detected && r.task == t.current);
    }
    running& run = running_.at(id);
    const local_problem_type p = view_of(e, buf, t);
    if (detected) refresh_estimate(t.current, p);
    const coordinate::coordination_result<Dim> res =
        std::visit([&](auto& s) { return s.update(p, std::span<const coordinate::event>(local)); }, run.strategy);
    absorb(t, res, out);
    if (res.task_complete) {
      finish_task(id, out);
    } else if (res.status == hulk::status::infeasible) {
      reopen_task(id, out);
    }
  }

  /// A task with hidden subtasks: the planner's picture becomes the subtasks detected so
  /// far plus what is left of the release-time estimate (so that a reopened task is planned
  /// with the requirements met so far).
  void refresh_estimate(task_id task, const local_problem_type& p) {
    task_type& payload = graph_.payload(task);
    const std::size_t estimated = estimate_size_.count(task) != 0 ? estimate_size_.at(task) : payload.subtasks.size();
    const auto guess = payload.subtasks.empty() ? subtask_spec<Dim>{} : payload.subtasks.back();
    std::vector<subtask_spec<Dim>> known;
    for (const auto& s : p.subtasks) known.push_back({s.required, s.action, s.location});
    const std::size_t detected = known.size();
    while (known.size() < estimated) known.push_back(guess);
    payload.estimated_subtasks = known.size() - detected;
    payload.subtasks = std::move(known);
  }

  /// Forwards a strategy's answer: plans, timing, the expected end. Plans for an agent the
  /// coordinator knows failed, or outside the crew, are dropped: a failed agent is never
  /// commanded, whatever the strategy's view of it said (the failure may be reported in the
  /// same step), and a strategy commands only its own crew.
  void absorb(team_record& t, const coordinate::coordination_result<Dim>& res, commands<Dim>& out) {
    if (!res.replanned) return;
    stats_.local_planning.record(res.planning_time);
    std::vector<agent_id> planned;
    for (const auto& pl : res.plans) {
      const auto it = agents_.find(pl.agent);
      if (it == agents_.end() || it->second.failed ||
          std::find(t.crew.begin(), t.crew.end(), pl.agent) == t.crew.end())
        continue;
      out.plans.push_back(pl);
      planned.push_back(pl.agent);
    }
    if (std::isfinite(res.makespan)) t.expected_end = std::max(now_, now_ + res.makespan);
    trace_record tr;
    tr.what = trace_record::kind::local_plan;
    tr.time = now_;
    tr.task = t.current;
    tr.team = t.id;
    tr.agents = std::move(planned);
    tr.elapsed = res.planning_time;
    emit(std::move(tr));
  }

  void finish_task(team_id id, commands<Dim>& out) {
    team_record& t = teams_.at(id);
    const task_id done = t.current;
    graph_.mark_finished(done);
    ++stats_.tasks_finished;
    ++done_since_plan_;
    trace_record tr;
    tr.what = trace_record::kind::task_finished;
    tr.time = now_;
    tr.task = done;
    tr.team = id;
    emit(std::move(tr));
    running_.erase(id);
    t.current = task_id{};
    t.expected_end = infinity;
    t.not_before = -infinity;
    check_mission(graph_.mission(done));
    release_members(id, out);
    if (done_since_plan_ > 0 && static_cast<double>(done_since_plan_) > opt_.half_done_fraction * static_cast<double>(planned_tasks_))
      request(trigger::half_done);
    idle_check_ = true;
  }

  void reopen_task(team_id id, commands<Dim>& out) {
    team_record& t = teams_.at(id);
    const task_id task = t.current;
    graph_.reopen(task);
    ++stats_.reopened;
    trace_record tr;
    tr.what = trace_record::kind::task_reopened;
    tr.time = now_;
    tr.task = task;
    tr.team = id;
    emit(std::move(tr));
    running_.erase(id);
    t.current = task_id{};
    t.queue.clear();
    release_members(id, out);
    request(trigger::infeasible);
  }

  /// After a team's task ended: its crew is free; those the plan put elsewhere (or nowhere)
  /// stop; the team dissolves when nothing is left for it (its agents return to the pool).
  void release_members(team_id id, commands<Dim>& out) {
    team_record& t = teams_.at(id);
    for (agent_id a : t.crew) {
      agent_record& r = agents_.at(a);
      r.working = team_id{};
      if (r.planned != id || t.queue.empty()) {
        out.assignments.emplace_back(a, task_id{});
        out.plans.push_back({a, {}});
        r.sent_to = team_id{};
      }
    }
    t.crew.clear();
    if (!t.queue.empty()) return;
    for (agent_id a : t.members) {
      agent_record& r = agents_.at(a);
      if (r.planned == id) r.planned = team_id{};
    }
    teams_.erase(id);
  }

  void check_mission(mission_id m) {
    mission_record& rec = missions_.at(m);
    const auto state = graph_.mission_state(m);
    if (state == task::mission_status::failed) {
      rec.failed = true;
      for (task_id t : rec.tasks)
        if (rec.failure_reason.empty() && graph_.state(t) == task::task_state::failed)
          rec.failure_reason = "task '" + graph_.payload(t).name + "': " + graph_.failure_reason(t);
      return;
    }
    if (state != task::mission_status::finished || rec.done < infinity) return;
    rec.done = now_;
    // The executed start order, one letter per unit (a task, or a group started together).
    std::vector<std::pair<std::pair<time_point, task_id>, std::vector<std::string>>> units;
    std::set<task_id> seen;
    for (task_id t : rec.tasks) {
      if (seen.count(t) != 0) continue;
      std::vector<std::string> props;
      task_id first = t;
      for (task_id u : graph_.together_group(t)) {
        seen.insert(u);
        props.push_back(graph_.payload(u).name);
        first = std::min(first, u);
      }
      units.push_back({{started_.at(t), first}, std::move(props)});
    }
    std::sort(units.begin(), units.end());
    std::vector<started_unit> word;
    for (auto& [key, props] : units) word.push_back({key.first, std::move(props)});
    rec.accepted = accepts_starts(automata_.at(m), word);
    trace_record tr;
    tr.what = trace_record::kind::mission_done;
    tr.time = now_;
    tr.mission = m;
    tr.value = rec.done - rec.released;
    tr.flag = rec.accepted;
    emit(std::move(tr));
  }

  [[nodiscard]] bool waiting_without_team() const {
    bool any_pending = false;
    for (task_id t : graph_.unfinished())
      if (graph_.state(t) == task::task_state::pending) any_pending = true;
    if (!any_pending) return false;
    for (const auto& [id, t] : teams_)
      if (!t.queue.empty()) return false;
    return true;
  }

  /// Expected end of an executing task: its subteam's latest prediction, or the
  /// assignment-level estimate for its live members.
  [[nodiscard]] time_point expected_end_of(task_id task) const {
    for (const auto& [id, t] : teams_)
      if (t.current == task && t.expected_end < infinity) return std::max(now_, t.expected_end);
    return now_ + 1.0;
  }

  template <class E>
  void replan(const E& e, trigger why, commands<Dim>& out) {
    // The planning problem: the graph, every agent as the executor sees it, executing
    // subteams as existing subteams.
    const auto entries = assign::entries_from_graph(graph_, [&](task_id t) { return expected_end_of(t); });
    std::vector<coordinate::agent_state<Dim, Data>> states;
    std::vector<agent_id> out_of_service;
    std::vector<assign::active_subteam> existing;
    for (agent_id a : fleet_) {
      coordinate::agent_state<Dim, Data> s = e.state(a);
      const agent_record& r = agents_.at(a);
      if (r.failed || !s.alive) {
        out_of_service.push_back(a);
      } else if (r.working.valid()) {
        const team_record& t = teams_.at(r.working);
        s.free_at = std::max(now_, t.expected_end < infinity ? t.expected_end : now_);
        s.free_pos = graph_.payload(t.current).area.center;
      } else {
        s.free_at = std::max(now_, s.free_at);
        if (!s.engaged.valid()) s.free_pos = s.pos;
      }
      states.push_back(s);
    }
    for (const auto& [id, t] : teams_) {
      if (!t.current.valid()) continue;
      assign::active_subteam x;
      x.id = id;
      x.executing = t.current;
      for (agent_id a : t.crew)
        if (!agents_.at(a).failed) x.members.push_back(a);
      existing.push_back(std::move(x));
    }
    planning_problem_type problem;
    problem.now = now_;
    problem.num_actions = opt_.num_actions;
    problem.tasks = entries;
    problem.agents = states;
    problem.unavailable = out_of_service;
    problem.subteams = existing;
    problem.first_new_team = next_team_;
    problem.nav = state_navigation<Nav, Dim, Data>(&nav_);
    if (stats_.replans == 0) why = trigger::initial;
    if constexpr (requires { obs_.on_planning_problem(problem); }) obs_.on_planning_problem(problem);
    stopwatch watch;
    fleet_plan plan = planner_.plan(problem);
    const duration elapsed = watch.elapsed();
    stats_.planning.record(elapsed);
    ++stats_.replans;
    ++stats_.replans_by_trigger[why];
    trace_record tr;
    tr.what = trace_record::kind::replan;
    tr.time = now_;
    tr.why = why;
    tr.status = plan.status;
    tr.elapsed = elapsed;
    tr.work = plan.work;
    tr.text = plan.message;
    emit(std::move(tr));
    // Tasks beyond the usable fleet can never be done: agents do not recover.
    for (task_id t : plan.unassignable)
      if (graph_.state(t) == task::task_state::pending) fail_task(t, "needs more capable agents than the fleet has left");
    // Nothing executes, so every usable agent was free, and the planner found no subteams for
    // any pending task: agents never recover, so no later plan will either (e.g. a together
    // pair whose members need the same last capable agent at once). Fail the ready tasks
    // (their dependents follow) rather than wait for ever.
    if (plan.status == hulk::status::infeasible && plan.teams.empty() && !any_executing()) {
      const std::vector<task_id> open(graph_.unfinished().begin(), graph_.unfinished().end());
      for (task_id t : open)
        if (graph_.is_ready(t)) fail_task(t, "no subteams can be formed for it from the agents left, with every one free");
    }
    apply_plan(plan, out);
  }

  [[nodiscard]] bool any_executing() const {
    for (const auto& [id, t] : teams_)
      if (t.current.valid()) return true;
    return false;
  }

  /// Fails a pending task and what depends on it, with the reason, in the trace.
  void fail_task(task_id t, const std::string& reason) {
    for (task_id f : graph_.fail(t, reason)) {
      ++stats_.tasks_failed;
      trace_record ft;
      ft.what = trace_record::kind::task_failed;
      ft.time = now_;
      ft.task = f;
      ft.text = graph_.failure_reason(f);
      emit(std::move(ft));
      check_mission(graph_.mission(f));
    }
  }

  void apply_plan(const fleet_plan& plan, commands<Dim>& out) {
    // Forming subteams are replaced; executing ones keep their task and crew, and lose their
    // queue unless the plan extends them.
    std::vector<team_id> gone;
    for (auto& [id, t] : teams_) {
      t.queue.clear();
      t.members.clear();
      if (!t.current.valid()) gone.push_back(id);
    }
    for (team_id id : gone) teams_.erase(id);
    std::map<agent_id, team_id> before;
    for (auto& [a, r] : agents_) {
      before[a] = r.planned;
      r.planned = team_id{};
    }
    planned_tasks_ = 0;
    done_since_plan_ = 0;
    for (const planned_team& p : plan.teams) {
      planned_tasks_ += p.tasks.size();
      team_record* t = nullptr;
      if (p.existing) {
        const auto it = teams_.find(p.id);
        if (it == teams_.end() || !it->second.current.valid())
          throw internal_error("coordinator: the planner extended subteam " + std::to_string(p.id.value()) +
                               ", which is not executing");
        t = &it->second;
      } else {
        if (teams_.count(p.id) != 0 || !(p.id >= next_team_))
          throw internal_error("coordinator: the planner reused subteam id " + std::to_string(p.id.value()));
        team_record rec;
        rec.id = p.id;
        t = &teams_.emplace(p.id, std::move(rec)).first->second;
        next_team_ = team_id{p.id.value() + 1};
      }
      t->queue = p.tasks;
      t->members = p.members;
      for (agent_id a : p.members) agents_.at(a).planned = p.id;
      trace_record tr;
      tr.what = trace_record::kind::team_formed;
      tr.time = now_;
      tr.team = p.id;
      tr.agents = p.members;
      tr.tasks = p.tasks;
      tr.flag = p.existing;
      emit(std::move(tr));
    }
    // Executing subteams the plan does not extend dissolve when their task ends. Free agents
    // that were travelling to a region the plan no longer needs stop.
    for (auto& [a, r] : agents_) {
      if (r.failed || r.working.valid()) continue;
      if (before[a] != r.planned && r.sent_to.valid() && r.sent_to != r.planned) {
        out.plans.push_back({a, {}});
        r.sent_to = team_id{};
      }
    }
  }

  /// True when team `t` could begin the head of its queue now.
  [[nodiscard]] bool ready(const team_record& t) const {
    if (t.current.valid() || t.queue.empty()) return false;
    const task_id head = t.queue.front();
    if (!graph_.can_start(head)) return false;
    for (agent_id a : t.members) {
      const agent_record& r = agents_.at(a);
      if (!r.failed && r.working.valid()) return false;  // still executing (here or elsewhere)
    }
    return !alive_members(t).empty();
  }

  template <class E>
  void begin_ready(const E& e, typename E::buffers_type& buf, commands<Dim>& out) {
    std::map<task_id, team_id> holder;  // head task -> team
    for (const auto& [id, t] : teams_)
      if (!t.current.valid() && !t.queue.empty()) holder[t.queue.front()] = id;
    std::set<team_id> begun;
    std::vector<team_id> order;
    for (const auto& [id, t] : teams_) order.push_back(id);
    for (team_id id : order) {
      if (begun.count(id) != 0 || teams_.count(id) == 0) continue;
      const team_record& t = teams_.at(id);
      if (!ready(t)) {
        if (opt_.preposition) preposition(e, t, out);
        continue;
      }
      // The group that must start together: every pending member's holder ready.
      std::vector<task_id> group;
      for (task_id u : graph_.pending_together_group(t.queue.front())) group.push_back(u);
      std::vector<team_id> partners;
      bool all = true;
      for (task_id u : group) {
        const auto h = holder.find(u);
        if (h == holder.end() || !ready(teams_.at(h->second))) {
          all = false;
          break;
        }
        partners.push_back(h->second);
      }
      if (!all) {
        if (opt_.preposition) preposition(e, t, out);
        continue;
      }
      // One common not-before start: the latest arrival of any member at its region.
      time_point common = now_;
      if (partners.size() > 1)
        for (team_id pid : partners) {
          const team_record& pt = teams_.at(pid);
          const vector& c = graph_.payload(pt.queue.front()).area.center;
          for (agent_id a : alive_members(pt)) {
            const auto s = e.state(a);
            common = std::max(common, now_ + coordinate::travel_time_of(nav_, s, s.pos, c));
          }
        }
      if (group.size() > 1) graph_.mark_group_executing(t.queue.front());
      else graph_.mark_executing(t.queue.front());
      for (team_id pid : partners) {
        begun.insert(pid);
        if (teams_.count(pid) != 0) begin(e, buf, pid, partners.size() > 1 ? common : -infinity, out);
      }
    }
  }

  template <class E>
  void begin(const E& e, typename E::buffers_type& buf, team_id id, time_point not_before, commands<Dim>& out) {
    team_record& t = teams_.at(id);
    t.current = t.queue.front();
    t.queue.erase(t.queue.begin());
    t.started = now_;
    t.not_before = not_before;
    t.expected_end = infinity;
    // The crew: the live members; the strategy sees them for the whole task.
    t.crew = alive_members(t);
    started_.emplace(t.current, std::max(now_, not_before));  // the first start: a reopened task is redone alone
    for (agent_id a : t.crew) {
      agents_.at(a).working = id;
      agents_.at(a).sent_to = team_id{};
      out.assignments.emplace_back(a, t.current);
    }
    running run{strategies_.make(graph_.payload(t.current).kind), now_};
    const local_problem_type p = view_of(e, buf, t);
    const coordinate::coordination_result<Dim> res = std::visit([&](auto& s) { return s.plan(p); }, run.strategy);
    running_.insert_or_assign(id, std::move(run));
    trace_record tr;
    tr.what = trace_record::kind::task_started;
    tr.time = std::max(now_, not_before);
    tr.task = t.current;
    tr.team = id;
    tr.agents = t.crew;
    emit(std::move(tr));
    absorb(t, res, out);
    if (!std::isfinite(t.expected_end)) t.expected_end = now_ + 1.0;
    if (res.status == hulk::status::infeasible) reopen_task(id, out);
  }

  /// Members of a forming team that are free travel to its first region.
  template <class E>
  void preposition(const E& e, const team_record& t, commands<Dim>& out) {
    if (t.current.valid() || t.queue.empty()) return;
    const vector& c = graph_.payload(t.queue.front()).area.center;
    for (agent_id a : t.members) {
      agent_record& r = agents_.at(a);
      if (r.failed || r.working.valid() || r.planned != t.id || r.sent_to == t.id) continue;
      const auto s = e.state(a);
      if (s.engaged.valid()) continue;
      coordinate::plan_entry<Dim> visit;
      visit.time = now_;
      visit.goal = c;
      out.plans.push_back({a, {visit}});
      r.sent_to = t.id;
    }
  }

  coordinator_options opt_;
  Planner planner_;
  Strategies strategies_;
  Nav nav_;
  Observer obs_;
  std::vector<agent_id> fleet_;
  graph_type graph_{};
  std::map<agent_id, agent_record> agents_{};
  std::map<team_id, team_record> teams_{};
  std::map<team_id, running> running_{};
  std::map<mission_id, mission_record> missions_{};
  std::map<mission_id, ltl::mission_automaton> automata_{};
  std::map<task_id, time_point> started_{};  ///< First start of each task (a together group meets there)
  std::map<task_id, std::size_t> estimate_size_{};  ///< Release-time estimate of hidden tasks
  std::optional<trigger> pending_{};
  bool idle_check_ = false;
  bool updating_ = false;  ///< An update runs (release is refused, see the file comment)
  std::size_t planned_tasks_ = 0, done_since_plan_ = 0;
  team_id next_team_{0u};
  time_point now_ = 0.0;
  coordinator_statistics stats_{};
};

}  // namespace hulk::fleet
