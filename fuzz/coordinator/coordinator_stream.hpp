// The online coordinator driven by an arbitrary event stream (fuzz_coordinator.cpp, and the
// replay of its regressions in tests/unit/fleet/fuzz_regression_test.cpp).
//
// The coordinator is generic over its executor and its local strategies, so the stream drives
// both directly instead of a simulated world: a scripted executor (it models FleetExecutor)
// whose clock, agent failures and events come from the bytes, and scripted strategies whose
// answers (nothing new, task complete, infeasible, new plans) come from the bytes too. Each
// opcode byte is followed by its arguments:
//   release(template, mission id)   valid missions, a together pair, an unsatisfiable one
//                                   (more perception agents than the fleet has), an
//                                   unparsable formula, a proposition without a task, and
//                                   repeated mission ids
//   update(dt)                      the clock advances, the coordinator sees the pending
//                                   events and its commands are applied
//   fail(agent)                     agent_failed (ids beyond the fleet included), once or
//                                   repeated for an agent already failed
//   subtask_done(task, subtask)     for any task id, executing or not, released or not
//   detect(task)                    a hidden subtask appears (subtask_detected)
//   verdict(v)                      the next strategy answer: feasible, complete,
//                                   infeasible, or new plans for its agents
//   noise(kind, agent, task)        any other event, with or without an agent or a task
// Events that are invalid at that moment must be ignored as the coordinator documents, never
// throw. When the bytes run out the stream drains: strategies report their tasks complete, no
// more faults come, and every mission must end (done, or failed with a reason) within a
// bounded number of updates.
//
// Invariants checked after every update and at the end (independently of the coordinator's
// counters): every executing task is held by exactly one subteam executing it and nothing
// else holds a non-pending task; an agent working for a subteam is in its crew; a mission
// done has every task finished, a failed one a failed task and a reason, a running one an
// unfinished task; no task finishes twice, starts after it finished, or fails after it
// finished; no mission is done twice; no failed agent is given a task, a plan or a place in a
// new team after the coordinator was told of its failure.
#pragma once

#include <hulk/fleet.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <exception>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace coordinator_stream {

using problem_type = hulk::coordinate::local_problem<hulk::saturating_duration, 2, hulk::straight_line_navigation, void>;
using result_type = hulk::coordinate::coordination_result<2>;

/// The bytes, read one at a time (0 once they run out).
struct byte_reader {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
  [[nodiscard]] bool done() const { return at >= bytes.size(); }
  std::uint8_t next() { return done() ? 0 : bytes[at++]; }
};

/// What the scripted strategies answer next; shared by every strategy instance.
struct oracle {
  std::vector<std::uint8_t> verdicts;  ///< Next answers (front first)
  bool draining = false;               ///< The stream ended: report complete
  std::uint8_t take() {
    if (verdicts.empty()) return draining ? 1 : 0;
    const std::uint8_t v = verdicts.front();
    verdicts.erase(verdicts.begin());
    return v;
  }
};

/// A local strategy whose answers come from the oracle. `Tag` makes the three alternatives
/// distinct types.
template <int Tag>
class scripted_strategy {
 public:
  scripted_strategy() = default;
  explicit scripted_strategy(std::shared_ptr<oracle> o) : oracle_(std::move(o)) {}
  [[nodiscard]] result_type plan(const problem_type& p) { return answer(p); }
  [[nodiscard]] result_type update(const problem_type& p, std::span<const hulk::coordinate::event>) {
    return answer(p);
  }
  [[nodiscard]] const hulk::coordinate::planning_stats& stats() const { return stats_; }
  [[nodiscard]] hulk::duration last_planning_time() const { return 0.0; }

 private:
  result_type answer(const problem_type& p) {
    result_type r;
    switch (oracle_ ? oracle_->take() % 4 : 1) {
      case 1:
        r.task_complete = true;
        break;
      case 2:
        r.status = hulk::status::infeasible;
        break;
      case 3:
        r.replanned = true;
        r.makespan = 2.0;
        for (const auto& a : p.agents) {
          hulk::coordinate::agent_plan<2> pl;
          pl.agent = a.id;
          hulk::coordinate::plan_entry<2> e;
          e.time = p.earliest_start();
          e.goal = p.area.center;
          pl.entries.push_back(e);
          r.plans.push_back(std::move(pl));
        }
        break;
      default:
        break;
    }
    return r;
  }
  std::shared_ptr<oracle> oracle_{};
  hulk::coordinate::planning_stats stats_{};
};

struct scripted_strategies {
  using instance = std::variant<scripted_strategy<0>, scripted_strategy<1>, scripted_strategy<2>>;
  std::shared_ptr<oracle> o{};
  [[nodiscard]] instance make(hulk::task_kind k) const {
    switch (k) {
      case hulk::task_kind::static_known:
        return instance(std::in_place_index<0>, o);
      case hulk::task_kind::static_unknown:
        return instance(std::in_place_index<1>, o);
      case hulk::task_kind::dynamic_known:
        return instance(std::in_place_index<2>, o);
    }
    return instance(std::in_place_index<0>, o);
  }
};

struct event_record {
  hulk::coordinate::event event{};
  hulk::task_id task{};
};

/// The scripted executor (models `hulk::fleet::FleetExecutor`).
class scripted_executor {
 public:
  using problem_type = coordinator_stream::problem_type;
  struct buffers_type {
    std::vector<hulk::coordinate::agent_state<2, void>> agents;
    std::vector<hulk::coordinate::subtask_state<2>> subtasks;
  };
  struct task_data {
    hulk::task_kind kind = hulk::task_kind::static_known;
    hulk::region<2> area{};
    std::vector<hulk::coordinate::subtask_state<2>> subtasks{};
  };

  std::vector<std::string>* bad = nullptr;
  double time = 0.0;
  std::map<hulk::agent_id, hulk::coordinate::agent_state<2, void>> agents{};
  std::map<hulk::task_id, task_data> tasks{};
  std::vector<event_record> pending{};  ///< Events of the next update
  std::vector<event_record> last{};     ///< Events of this update
  hulk::saturating_duration eta{{2.0, 3.0, 4.0}};
  hulk::straight_line_navigation nav{};

  [[nodiscard]] double now() const { return time; }
  [[nodiscard]] const std::vector<event_record>& events() const { return last; }
  [[nodiscard]] hulk::coordinate::agent_state<2, void> state(hulk::agent_id a) const {
    const auto it = agents.find(a);
    if (it == agents.end()) {
      bad->push_back("the coordinator asked for the state of agent " + std::to_string(a.value()) +
                     ", not in its fleet");
      return {};
    }
    return it->second;
  }
  [[nodiscard]] problem_type view(hulk::task_id t, std::span<const hulk::agent_id> members, buffers_type& buf,
                                  hulk::time_point not_before) const {
    problem_type p;
    p.now = time;
    p.not_before = not_before;
    p.eta = &eta;
    p.nav = &nav;
    buf.agents.clear();
    for (hulk::agent_id a : members) buf.agents.push_back(state(a));
    buf.subtasks.clear();
    const auto it = tasks.find(t);
    if (it == tasks.end()) {
      bad->push_back("the coordinator asked for a view of task " + std::to_string(t.value()) +
                     ", which was never registered");
    } else {
      p.kind = it->second.kind;
      p.area = it->second.area;
      buf.subtasks = it->second.subtasks;
    }
    p.agents = buf.agents;
    p.subtasks = buf.subtasks;
    return p;
  }
};

static_assert(hulk::fleet::FleetExecutor<scripted_executor>);

struct recorder {
  std::vector<hulk::fleet::trace_record> records;
  void on_trace(const hulk::fleet::trace_record& r) { records.push_back(r); }
};

using coordinator_type =
    hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void,
                             hulk::fleet::hulk_planner, scripted_strategies, recorder>;

constexpr unsigned fleet_size = 5;
constexpr std::size_t max_updates = 200;  ///< Stream and drain together, at most
constexpr std::size_t drain_updates = 40;

inline hulk::capability_set caps_of(unsigned i) {
  using hulk::action_id;
  switch (i % 3) {
    case 0: return hulk::capability_set{action_id{0u}, action_id{1u}};
    case 1: return hulk::capability_set{action_id{0u}, action_id{2u}};
    default: return hulk::capability_set{action_id{1u}, action_id{2u}};
  }
}

inline hulk::fleet::fleet_task<> make_task(const std::string& name, hulk::task_kind kind, unsigned action,
                                           std::size_t required, std::size_t count, double x) {
  hulk::fleet::fleet_task<> t;
  t.name = name;
  t.kind = kind;
  t.area.center = Eigen::Vector2d(x, 2.0);
  t.area.radius = 1.0;
  t.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
  for (std::size_t k = 0; k < count; ++k)
    t.subtasks.push_back({required, hulk::action_id{action}, t.area.center + Eigen::Vector2d(0.2 * static_cast<double>(k), 0.0)});
  if (kind == hulk::task_kind::static_unknown) t.estimated_subtasks = count;
  return t;
}

/// The mission templates a release picks from.
inline hulk::fleet::mission_release<> make_mission(unsigned which, hulk::mission_id id) {
  using hulk::task_kind;
  hulk::fleet::mission_release<> m;
  m.id = id;
  switch (which % 7) {
    case 0:
      m.formula = "F a";
      m.tasks = {make_task("a", task_kind::static_known, 0, 1, 1, 1.0)};
      break;
    case 1:
      m.formula = "F(a & F b)";
      m.tasks = {make_task("a", task_kind::static_known, 1, 1, 2, 2.0),
                 make_task("b", task_kind::static_unknown, 0, 1, 2, 4.0)};
      break;
    case 2:  // a start-together pair
      m.formula = "F(a & b)";
      m.tasks = {make_task("a", task_kind::static_known, 1, 2, 1, 3.0),
                 make_task("b", task_kind::dynamic_known, 2, 1, 1, 5.0)};
      break;
    case 3:  // needs 4 perception agents: the fleet has at most 4, so it fails once one is lost
      m.formula = "F a & F b";
      m.tasks = {make_task("a", task_kind::static_known, 0, 4, 1, 1.0),
                 make_task("b", task_kind::static_known, 2, 1, 1, 2.0)};
      break;
    case 4:
      m.formula = "F(a & ";
      m.tasks = {make_task("a", task_kind::static_known, 0, 1, 1, 1.0)};
      break;
    case 5:
      m.formula = "F a & F b";
      m.tasks = {make_task("a", task_kind::static_known, 0, 1, 1, 1.0)};
      break;
    default:
      m.formula = "F(a & F b) & (!c U b) & F c";
      m.tasks = {make_task("a", task_kind::static_known, 1, 1, 1, 1.0),
                 make_task("b", task_kind::static_known, 0, 2, 1, 2.0),
                 make_task("c", task_kind::dynamic_known, 2, 1, 2, 3.0)};
      break;
  }
  return m;
}

/// The invariants of the file comment at one moment.
inline void check_state(const coordinator_type& co, std::vector<std::string>& bad) {
  using hulk::task::task_state;
  const auto& g = co.graph();
  std::map<hulk::task_id, int> holders;
  for (const auto& [id, t] : co.teams()) {
    if (t.current.valid()) {
      ++holders[t.current];
      if (g.state(t.current) != task_state::executing)
        bad.push_back("team " + std::to_string(id.value()) + " executes task " + std::to_string(t.current.value()) +
                      ", which is not executing");
    }
    for (hulk::task_id q : t.queue)
      if (g.state(q) != task_state::pending)
        bad.push_back("team " + std::to_string(id.value()) + " queues task " + std::to_string(q.value()) +
                      ", which is not pending");
    for (hulk::agent_id a : t.crew)
      if (co.working_team_of(a) != id && !co.agent_failed(a))
        bad.push_back("agent " + std::to_string(a.value()) + " is in the crew of team " + std::to_string(id.value()) +
                      " but works for another");
  }
  for (std::size_t i = 0; i < g.task_count(); ++i) {
    const hulk::task_id t{static_cast<unsigned>(i)};
    const bool executing = g.state(t) == task_state::executing;
    if (executing && holders[t] != 1)
      bad.push_back("executing task " + std::to_string(i) + " is held by " + std::to_string(holders[t]) + " teams");
  }
  for (unsigned i = 0; i < fleet_size; ++i) {
    const hulk::agent_id a{i};
    const hulk::team_id w = co.working_team_of(a);
    if (!w.valid()) continue;
    const auto it = co.teams().find(w);
    if (it == co.teams().end() || !it->second.current.valid())
      bad.push_back("agent " + std::to_string(i) + " works for team " + std::to_string(w.value()) +
                    ", which executes nothing");
  }
  for (const auto& [id, m] : co.missions()) {
    bool any_failed = false, all_finished = true, any_open = false;
    for (hulk::task_id t : m.tasks) {
      any_failed = any_failed || g.state(t) == task_state::failed;
      all_finished = all_finished && g.state(t) == task_state::finished;
      any_open = any_open || g.state(t) == task_state::pending || g.state(t) == task_state::executing;
    }
    const std::string name = "mission " + std::to_string(id.value());
    if (m.done < hulk::infinity && !all_finished) bad.push_back(name + " is done with a task unfinished");
    if (m.failed != any_failed) bad.push_back(name + ": failed is " + (m.failed ? "set" : "unset") + " wrongly");
    if (m.failed && m.failure_reason.empty()) bad.push_back(name + " failed without a reason");
    if (!(m.done < hulk::infinity) && !m.failed && !any_open) bad.push_back(name + " is neither done, failed nor running");
  }
}

/// The trace's rules of the file comment.
inline void check_trace(const std::vector<hulk::fleet::trace_record>& trace, std::vector<std::string>& bad) {
  using kind = hulk::fleet::trace_record::kind;
  std::set<hulk::task_id> finished, failed;
  std::set<hulk::mission_id> done;
  std::set<hulk::agent_id> dead;
  for (const auto& r : trace) {
    const std::string task = "task " + std::to_string(r.task.value());
    switch (r.what) {
      case kind::agent_failed:
        dead.insert(r.agents.begin(), r.agents.end());
        break;
      case kind::team_formed:
      case kind::task_started:
      case kind::local_plan:
        for (hulk::agent_id a : r.agents)
          if (dead.count(a) != 0)
            bad.push_back("failed agent " + std::to_string(a.value()) + " appears in a " +
                          std::string(hulk::fleet::to_string(r.what)) + " record");
        if (r.what == kind::task_started && finished.count(r.task) != 0) bad.push_back(task + " started after it finished");
        break;
      case kind::task_finished:
        if (!finished.insert(r.task).second) bad.push_back(task + " finished twice");
        if (failed.count(r.task) != 0) bad.push_back(task + " finished after it failed");
        break;
      case kind::task_failed:
        if (finished.count(r.task) != 0) bad.push_back(task + " failed after it finished");
        if (!failed.insert(r.task).second) bad.push_back(task + " failed twice");
        if (r.text.empty()) bad.push_back(task + " failed without a reason");
        break;
      case kind::mission_done:
        if (!done.insert(r.mission).second) bad.push_back("mission " + std::to_string(r.mission.value()) + " done twice");
        break;
      default:
        break;
    }
  }
}

/// What a stream did: its violations (empty: none) and how its missions ended.
struct outcome {
  std::vector<std::string> bad{};
  std::size_t released = 0, done = 0, failed = 0;
};

/// Runs the stream `bytes` (see the file comment).
inline outcome run(std::span<const std::uint8_t> bytes) {
  std::vector<std::string> bad;
  byte_reader in{bytes};
  auto o = std::make_shared<oracle>();
  scripted_executor e;
  e.bad = &bad;
  std::vector<hulk::agent_id> fleet;
  for (unsigned i = 0; i < fleet_size; ++i) {
    hulk::coordinate::agent_state<2, void> s;
    s.id = hulk::agent_id{i};
    s.pos = Eigen::Vector2d(static_cast<double>(i), 0.0);
    s.free_pos = s.pos;
    s.caps = caps_of(i);
    e.agents[s.id] = s;
    fleet.push_back(s.id);
  }
  hulk::fleet::coordinator_options opt;
  hulk::fleet::hulk_planner_options po;
  po.node_budget = 60;
  po.plan.search.horizon = 3;
  coordinator_type co(fleet, opt, hulk::fleet::hulk_planner(po), scripted_strategies{o});
  std::set<hulk::agent_id> told_failed;  // failures the coordinator was told of
  std::size_t updates = 0;
  auto update = [&](double dt) {
    e.time += dt;
    e.last.swap(e.pending);
    e.pending.clear();
    for (const auto& r : e.last)
      if (r.event.kind == hulk::coordinate::event_kind::agent_failed && e.agents.count(r.event.agent) != 0)
        told_failed.insert(r.event.agent);
    const hulk::fleet::commands<2> c = co.update(e);
    ++updates;
    for (const auto& [a, t] : c.assignments)
      if (told_failed.count(a) != 0 && t.valid())
        bad.push_back("failed agent " + std::to_string(a.value()) + " was assigned task " + std::to_string(t.value()));
    for (const auto& p : c.plans)
      if (told_failed.count(p.agent) != 0 && !p.entries.empty())
        bad.push_back("failed agent " + std::to_string(p.agent.value()) + " was given a plan");
    check_state(co, bad);
  };
  auto emit = [&](hulk::coordinate::event_kind k, hulk::agent_id a, hulk::subtask_id s, hulk::task_id t) {
    event_record r;
    r.event.kind = k;
    r.event.time = e.time;
    r.event.agent = a;
    r.event.subtask = s;
    r.task = t;
    e.pending.push_back(r);
  };
  try {
    while (!in.done() && updates < max_updates && bad.empty()) {
      const std::uint8_t op = in.next();
      switch (op % 8) {
        case 0: {  // release
          const unsigned which = in.next();
          const hulk::mission_id id{static_cast<unsigned>(in.next() % 8)};
          const auto m = make_mission(which, id);
          const bool known = co.missions().count(id) != 0;
          const std::size_t before = co.graph().task_count();
          const hulk::fleet::release_result r = co.release(m, e.time);
          if (r.status == hulk::status::optimal) {
            if (known) bad.push_back("mission " + std::to_string(id.value()) + " was released twice");
            for (const auto& entry : r.tasks) {
              const auto& t = *std::find_if(m.tasks.begin(), m.tasks.end(),
                                            [&](const auto& x) { return x.name == entry.first; });
              scripted_executor::task_data d;
              d.kind = t.kind;
              d.area = t.area;
              if (t.kind != hulk::task_kind::static_unknown)
                for (std::size_t k = 0; k < t.subtasks.size(); ++k) {
                  hulk::coordinate::subtask_state<2> s;
                  s.id = hulk::subtask_id{static_cast<unsigned>(entry.second.value() * 16 + k)};
                  s.required = t.subtasks[k].required;
                  s.action = t.subtasks[k].action;
                  s.location = t.subtasks[k].location;
                  s.moving = t.kind == hulk::task_kind::dynamic_known;
                  d.subtasks.push_back(s);
                }
              e.tasks[entry.second] = std::move(d);
            }
          } else {
            if (r.message.empty()) bad.push_back("a rejected release has no message");
            if (co.graph().task_count() != before) bad.push_back("a rejected release changed the task graph");
          }
          break;
        }
        case 1:
          update(0.5 * static_cast<double>(in.next() % 5));
          break;
        case 2: {  // an agent fails (possibly one beyond the fleet)
          const hulk::agent_id a{static_cast<unsigned>(in.next() % (fleet_size + 2))};
          const auto it = e.agents.find(a);
          if (it != e.agents.end() && !it->second.alive) break;  // the executor reports a failure once
          if (it != e.agents.end()) {
            it->second.alive = false;
            it->second.activity = hulk::coordinate::agent_activity::failed;
          }
          emit(hulk::coordinate::event_kind::agent_failed, a, hulk::subtask_id{}, hulk::task_id{});
          break;
        }
        case 3:  // a failure reported again (outside the contract: must be ignored)
          emit(hulk::coordinate::event_kind::agent_failed, hulk::agent_id{static_cast<unsigned>(in.next() % fleet_size)},
               hulk::subtask_id{}, hulk::task_id{});
          break;
        case 4: {  // a subtask done, of any task
          const hulk::task_id t{static_cast<unsigned>(in.next() % 10)};
          const unsigned k = in.next() % 5;
          const auto it = e.tasks.find(t);
          hulk::subtask_id s = k == 4 ? hulk::subtask_id{} : hulk::subtask_id{t.value() * 16 + k};
          if (it != e.tasks.end())
            for (auto& st : it->second.subtasks)
              if (st.id == s) st.phase = hulk::coordinate::subtask_phase::done;
          emit(hulk::coordinate::event_kind::subtask_done, hulk::agent_id{}, s, t);
          break;
        }
        case 5: {  // a hidden subtask detected
          const hulk::task_id t{static_cast<unsigned>(in.next() % 10)};
          const auto it = e.tasks.find(t);
          hulk::subtask_id s{t.value() * 16 + 8};
          if (it != e.tasks.end() && it->second.subtasks.size() < 6) {
            hulk::coordinate::subtask_state<2> st;
            s = hulk::subtask_id{static_cast<unsigned>(t.value() * 16 + 8 + it->second.subtasks.size())};
            st.id = s;
            st.required = 1;
            st.action = hulk::action_id{0u};
            st.location = it->second.area.center;
            it->second.subtasks.push_back(st);
          }
          emit(hulk::coordinate::event_kind::subtask_detected, hulk::agent_id{}, s, t);
          break;
        }
        case 6:
          o->verdicts.push_back(in.next());
          break;
        default: {  // any other event, possibly malformed
          const unsigned k = in.next() % 9;
          const std::uint8_t who = in.next();
          const hulk::agent_id a = who % 2 == 0 ? hulk::agent_id{} : hulk::agent_id{static_cast<unsigned>((who / 2) % (fleet_size + 1))};
          const hulk::task_id t = who % 3 == 0 ? hulk::task_id{} : hulk::task_id{static_cast<unsigned>((who / 3) % 10)};
          const auto kind = static_cast<hulk::coordinate::event_kind>(k);
          if (kind == hulk::coordinate::event_kind::agent_failed) break;  // the executor's failures are case 2
          emit(kind, a, hulk::subtask_id{who % 5 == 0 ? 0u : static_cast<unsigned>(who)}, t);
          break;
        }
      }
    }
    // Drain: no more faults; strategies report complete. Every mission must end.
    o->draining = true;
    o->verdicts.clear();
    for (std::size_t k = 0; k < drain_updates && bad.empty() && !co.all_missions_over(); ++k) update(1.0);
    if (bad.empty() && !co.all_missions_over()) {
      std::string open;
      for (const auto& [id, m] : co.missions())
        if (!(m.done < hulk::infinity) && !m.failed) open += " " + std::to_string(id.value());
      bad.push_back("missions still running after the drain:" + open);
    }
  } catch (const std::exception& x) {
    bad.push_back(std::string("the coordinator threw: ") + x.what());
  }
  check_trace(co.observer().records, bad);
  outcome out;
  out.bad = std::move(bad);
  for (const auto& [id, m] : co.missions()) {
    ++out.released;
    out.done += m.done < hulk::infinity;
    out.failed += m.failed;
  }
  return out;
}

}  // namespace coordinator_stream
