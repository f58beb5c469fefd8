#pragma once
/// @file
/// The task graph G_t over all known tasks of all released missions (paper, Sec. III-A.1:
/// the union of the missions' posets, with edges for precedence and concurrence), backed
/// by a `boost::adjacency_list`. Missions are added online as they are released; tasks of
/// different missions are independent (paper). Each task gets a dense `hulk::task_id` that
/// never changes, remembers its `hulk::mission_id`, and carries a user payload (region,
/// subtasks, kind, ...).
///
/// Relations: a `before` edge a -> b means a finishes before b starts; a together group
/// starts at the same time. Members of a group share their predecessors (b cannot start
/// before a's predecessors finish if it starts with a), so the graph adds those edges and
/// keeps the transitive reduction per mission. Successors are not shared: a member may
/// finish later than its partner.
///
/// Life cycle. Alg. 1 moves a task pending -> executing -> finished; online execution
/// (Sec. III-C.1) needs the ways back and out as well:
///
///   transition                 from                 to         when
///   mark_executing(t)          pending              executing  every predecessor finished
///   mark_group_executing(t)    pending              executing  t and its pending partners
///   mark_finished(t)           executing            finished
///   reopen(t)                  executing            pending    local strategy infeasible,
///                                                              or the subteam lost agents
///   fail(t, reason)            pending, executing   failed     no capable agents left;
///                                                              cascades (below)
///   cancel_mission(m, policy)  pending              cancelled
///                              executing            finished (policy finish) or cancelled
///                                                   (policy abort)
///
/// finished, failed and cancelled are terminal. Any other transition throws
/// `hulk::invalid_argument` with a sentence naming the operation, the task (name and id),
/// its state and what the operation needs; nothing changes when a call throws.
///
/// Invariants kept by every transition (and relied on by `ready()`, `is_ready`, `can_start`,
/// whose meaning is that of Alg. 1):
/// - a pending task has no failed or cancelled predecessor (`fail` fails the tasks after a
///   failed one; `cancel_mission` ends every unfinished task of the mission, and relations
///   never cross missions);
/// - a pending task that never started has no failed together partner. A reopened one may
///   have one (the partner failed while both executed): its group did start together, so
///   it restarts on its own like any reopened task;
/// - an executing task's predecessors are all finished;
/// - `unfinished()` holds exactly the pending and executing tasks.
///
/// Subtask progress: `mark_subtask_done(t, s)` records that subtask `s` of the executing
/// task `t` is done; `reopen` keeps the record, so the next subteam does only the rest.
///
/// Together groups after a `reopen`: the start-together relation was honoured when the group
/// started; a reopened task restarts on its own, while its partners keep their states.
/// `together_group(t)` still lists every member; what must still start at the same time is
/// `pending_together_group(t)`, which `mark_group_executing` starts.

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <ostream>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/task/concepts.hpp"
#include "hulk/task/detail/life_cycle.hpp"
#include "hulk/task/mission_poset.hpp"

namespace hulk::task {

template <class Payload = no_payload>
class task_graph {
 public:
  using payload_type = Payload;

  /// Bundled vertex property of the Boost graph.
  struct vertex_data {
    task_id id;
    hulk::mission_id mission;
    task_state state = task_state::pending;
    std::string name;       ///< From the poset's `task_name`, if it has one.
    std::size_t local = 0;  ///< Index of the task in its mission's poset.
    Payload payload{};
  };
  /// Vertices are task ids; edges are `before` relations (finish before start).
  using graph_type =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, vertex_data>;

  task_graph() = default;

  /// Adds mission `m` with the tasks and relations of `p`; `make_payload(i)` gives the
  /// payload of local task i. Returns the new tasks' ids, by local index. Throws
  /// `hulk::invalid_argument` for a repeated mission or an index out of range, and
  /// `hulk::graph_error`, naming the tasks, for a cycle or a together group whose members
  /// are ordered. Nothing changes when it throws.
  template <MissionPoset P, class MakePayload>
  requires std::invocable<MakePayload&, std::size_t> &&
      std::convertible_to<std::invoke_result_t<MakePayload&, std::size_t>, Payload>
          std::vector<task_id> add_mission(hulk::mission_id m, const P& p,
                                           MakePayload&& make_payload) {
    if (tasks_of_.count(m) != 0) {
      throw invalid_argument("task_graph::add_mission: mission " + std::to_string(m.value()) +
                             " was already added");
    }
    const std::size_t n = static_cast<std::size_t>(p.task_count());
    std::vector<std::string> names(n);
    if constexpr (requires { std::string(p.task_name(std::size_t{0})); }) {
      for (std::size_t i = 0; i < n; ++i) names[i] = std::string(p.task_name(i));
    }
    const auto describe = [&](std::size_t i) {
      return names[i].empty() ? "task " + std::to_string(i)
                              : "'" + names[i] + "' (task " + std::to_string(i) + ")";
    };
    const auto in_range = [&](std::size_t i, const char* where) {
      if (i >= n) {
        throw invalid_argument("task_graph::add_mission: mission " + std::to_string(m.value()) +
                               ": " + where + " refers to task " + std::to_string(i) +
                               " but the mission has " + std::to_string(n) + " tasks");
      }
    };
    std::vector<std::pair<std::size_t, std::size_t>> before;
    for (const auto& e : p.before_pairs()) {
      const auto a = static_cast<std::size_t>(e.first);
      const auto b = static_cast<std::size_t>(e.second);
      in_range(a, "a before pair");
      in_range(b, "a before pair");
      before.emplace_back(a, b);
    }
    std::vector<std::size_t> root(n);
    std::iota(root.begin(), root.end(), std::size_t{0});
    const auto find = [&](std::size_t x) {
      while (root[x] != x) x = root[x] = root[root[x]];
      return x;
    };
    for (const auto& group : p.together_groups()) {
      std::size_t first = n;
      for (const auto member : group) {
        const auto i = static_cast<std::size_t>(member);
        in_range(i, "a together group");
        if (first == n) first = i;
        root[find(i)] = find(first);
      }
    }
    const std::string mission_text =
        "task_graph::add_mission: mission " + std::to_string(m.value());
    // Contradictions and cycles, on the graph with together groups contracted.
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> out(n);  // by group root
    for (const auto& [a, b] : before) {
      if (a == b)
        throw graph_error(mission_text + ": " + describe(a) + " must finish before it starts");
      if (find(a) == find(b)) {
        throw graph_error(mission_text + ": " + describe(a) + " and " + describe(b) +
                          " must start together, but " + describe(a) + " must finish before " +
                          describe(b) + " starts");
      }
      out[find(a)].emplace_back(a, b);
    }
    {
      std::vector<char> color(n, 0);                         // 0 new, 1 on stack, 2 done
      std::vector<std::pair<std::size_t, std::size_t>> via;  // edges on the DFS stack
      const std::function<void(std::size_t)> visit = [&](std::size_t g) {
        color[g] = 1;
        for (const auto& [a, b] : out[g]) {
          const std::size_t h = find(b);
          if (color[h] == 1) {
            std::size_t start = 0;
            while (start < via.size() && find(via[start].first) != h) ++start;
            std::string cycle;
            for (std::size_t k = start; k < via.size(); ++k) {
              cycle += describe(via[k].first) + " before " + describe(via[k].second) + ", ";
              const std::size_t next = k + 1 < via.size() ? via[k + 1].first : a;
              if (next != via[k].second)
                cycle += describe(via[k].second) + " together with " + describe(next) + ", ";
            }
            cycle += describe(a) + " before " + describe(b);
            if (b != (start < via.size() ? via[start].first : a)) {
              cycle += ", " + describe(b) + " together with " +
                       describe(start < via.size() ? via[start].first : a);
            }
            throw graph_error(mission_text + ": the before relation has a cycle: " + cycle);
          }
          if (color[h] == 0) {
            via.emplace_back(a, b);
            visit(h);
            via.pop_back();
          }
        }
        color[g] = 2;
      };
      for (std::size_t g = 0; g < n; ++g)
        if (find(g) == g && color[g] == 0) visit(g);
    }
    // Members of a group share predecessors; then keep the transitive reduction.
    std::vector<std::vector<std::size_t>> members(n);
    for (std::size_t i = 0; i < n; ++i) members[find(i)].push_back(i);
    std::vector<std::vector<std::size_t>> direct(n);  // predecessors by task
    for (const auto& [a, b] : before) direct[b].push_back(a);
    std::vector<std::vector<std::size_t>> preds(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j : members[find(i)])
        preds[i].insert(preds[i].end(), direct[j].begin(), direct[j].end());
      std::sort(preds[i].begin(), preds[i].end());
      preds[i].erase(std::unique(preds[i].begin(), preds[i].end()), preds[i].end());
    }
    const std::vector<std::vector<char>> ancestor = ancestors(preds);
    std::vector<std::vector<std::size_t>> reduced(n);
    for (std::size_t b = 0; b < n; ++b) {
      for (std::size_t a : preds[b]) {
        bool implied = false;
        for (std::size_t c : preds[b]) implied = implied || (c != a && ancestor[c][a]);
        if (!implied) reduced[b].push_back(a);
      }
    }
    std::vector<Payload> payloads;
    payloads.reserve(n);
    for (std::size_t i = 0; i < n; ++i) payloads.push_back(static_cast<Payload>(make_payload(i)));
    // Commit: nothing below throws except allocation.
    const std::size_t base = states_.size();
    std::vector<task_id> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = task_id{base + i};
    for (std::size_t i = 0; i < n; ++i) {
      vertex_data d;
      d.id = ids[i];
      d.mission = m;
      d.name = std::move(names[i]);
      d.local = i;
      d.payload = std::move(payloads[i]);
      boost::add_vertex(std::move(d), graph_);
      states_.push_back(task_state::pending);
      missions_.push_back(m);
      preds_.emplace_back();
      succs_.emplace_back();
      std::vector<task_id> group;
      for (std::size_t j : members[find(i)]) group.push_back(ids[j]);
      groups_.push_back(std::move(group));
      reasons_.emplace_back();
      done_.emplace_back();
      unfinished_.push_back(ids[i]);
    }
    for (std::size_t b = 0; b < n; ++b) {
      for (std::size_t a : reduced[b]) {
        boost::add_edge(base + a, base + b, graph_);
        preds_[base + b].push_back(ids[a]);
        succs_[base + a].push_back(ids[b]);
      }
    }
    for (std::size_t i = 0; i < n; ++i) std::sort(succs_[base + i].begin(), succs_[base + i].end());
    tasks_of_[m] = ids;
    return ids;
  }

  /// `add_mission` with default-constructed payloads.
  template <MissionPoset P>
  requires std::default_initializable<Payload> std::vector<task_id> add_mission(hulk::mission_id m,
                                                                                const P& p) {
    return add_mission(m, p, [](std::size_t) { return Payload{}; });
  }

  /// Every task ever added, finished ones included (ids are 0..task_count()-1).
  [[nodiscard]] std::size_t task_count() const noexcept { return states_.size(); }
  [[nodiscard]] bool contains(task_id t) const noexcept {
    return t.valid() && t.index() < states_.size();
  }
  [[nodiscard]] task_state state(task_id t) const { return states_[checked(t)]; }
  [[nodiscard]] hulk::mission_id mission(task_id t) const { return missions_[checked(t)]; }
  [[nodiscard]] const std::string& name(task_id t) const { return graph_[checked(t)].name; }
  /// Index of the task in its mission's poset.
  [[nodiscard]] std::size_t local_index(task_id t) const { return graph_[checked(t)].local; }
  [[nodiscard]] const Payload& payload(task_id t) const { return graph_[checked(t)].payload; }
  [[nodiscard]] Payload& payload(task_id t) { return graph_[checked(t)].payload; }

  /// Tasks that must finish before `t` starts (direct ones; the relation is their closure).
  [[nodiscard]] std::span<const task_id> predecessors(task_id t) const {
    return preds_[checked(t)];
  }
  /// Tasks that start only after `t` finished (direct ones).
  [[nodiscard]] std::span<const task_id> successors(task_id t) const { return succs_[checked(t)]; }
  /// The tasks that start together with `t`, `t` included, by increasing id, whatever their
  /// states (see `pending_together_group` for the members that still have to start).
  [[nodiscard]] std::span<const task_id> together_group(task_id t) const {
    return groups_[checked(t)];
  }
  /// The members of `t`'s together group that are pending (`t` included if pending), by
  /// increasing id: the tasks that still have to start at the same time. Equal to
  /// `together_group(t)` until a member is reopened, fails or starts alone.
  [[nodiscard]] std::vector<task_id> pending_together_group(task_id t) const {
    std::vector<task_id> out;
    for (task_id u : groups_[checked(t)])
      if (states_[u.index()] == task_state::pending) out.push_back(u);
    return out;
  }
  /// Pending and executing tasks (not finished, failed or cancelled), by increasing id:
  /// what an assignment search iterates.
  [[nodiscard]] std::span<const task_id> unfinished() const noexcept { return unfinished_; }
  /// The tasks of mission `m`, by local index; empty for an unknown mission.
  [[nodiscard]] std::span<const task_id> tasks_of(hulk::mission_id m) const {
    const auto it = tasks_of_.find(m);
    if (it == tasks_of_.end()) return {};
    return it->second;
  }
  [[nodiscard]] std::vector<hulk::mission_id> missions() const {
    std::vector<hulk::mission_id> out;
    for (const auto& [m, ids] : tasks_of_) out.push_back(m);
    return out;
  }
  [[nodiscard]] bool has_mission(hulk::mission_id m) const { return tasks_of_.count(m) != 0; }
  /// True when every task of `m` is finished (and `m` is known).
  [[nodiscard]] bool mission_finished(hulk::mission_id m) const {
    const auto it = tasks_of_.find(m);
    if (it == tasks_of_.end()) return false;
    return std::all_of(it->second.begin(), it->second.end(),
                       [&](task_id t) { return states_[t.index()] == task_state::finished; });
  }
  /// Where mission `m` stands (see `mission_status`): failed as soon as one task failed,
  /// else cancelled if a task was cancelled, else finished if every task finished, else
  /// active. A coordinator's success rate is the share of missions that end `finished`;
  /// `failed` never turns into anything else, so it can be counted when it happens. A
  /// mission cancelled with `executing_policy::finish` when nothing was pending any more
  /// ends `finished`: no task was dropped. Throws `hulk::invalid_argument` for an unknown
  /// mission.
  [[nodiscard]] mission_status mission_state(hulk::mission_id m) const {
    const auto& ids = checked_mission(m, "mission_state");
    bool any_cancelled = false;
    bool all_finished = true;
    for (task_id t : ids) {
      const task_state s = states_[t.index()];
      if (s == task_state::failed) return mission_status::failed;
      any_cancelled = any_cancelled || s == task_state::cancelled;
      all_finished = all_finished && s == task_state::finished;
    }
    if (any_cancelled) return mission_status::cancelled;
    return all_finished ? mission_status::finished : mission_status::active;
  }

  /// Pending, and every predecessor finished or executing (paper, Alg. 1).
  [[nodiscard]] bool is_ready(task_id t) const {
    if (states_[checked(t)] != task_state::pending) return false;
    for (task_id p : preds_[t.index()])
      if (states_[p.index()] == task_state::pending) return false;
    return true;
  }
  /// The ready tasks, by increasing id.
  [[nodiscard]] std::vector<task_id> ready() const {
    std::vector<task_id> out;
    for (task_id t : unfinished_)
      if (is_ready(t)) out.push_back(t);
    return out;
  }
  /// True when `t` may start now: pending and every predecessor finished.
  [[nodiscard]] bool can_start(task_id t) const {
    if (states_[checked(t)] != task_state::pending) return false;
    for (task_id p : preds_[t.index()])
      if (states_[p.index()] != task_state::finished) return false;
    return true;
  }

  /// Why `t` failed: the caller's reason, or for a task failed by the cascade "depends on
  /// failed task 'name' (id N)" / "starts together with failed task 'name' (id N)". Empty
  /// for a task that did not fail.
  [[nodiscard]] const std::string& failure_reason(task_id t) const { return reasons_[checked(t)]; }
  /// The subtasks recorded done for `t`, by increasing id, without repeats. Kept through
  /// `reopen` and after the task ends.
  [[nodiscard]] std::span<const hulk::subtask_id> done_subtasks(task_id t) const {
    return done_[checked(t)];
  }

  /// pending -> executing. Finish-before-start: throws `hulk::invalid_argument` when `t` is
  /// not pending or a predecessor has not finished. Starts `t` alone, even when it has
  /// pending together partners (use `mark_group_executing` to start them with it).
  void mark_executing(task_id t) {
    require_startable(t, "mark_executing");
    set_state(t.index(), task_state::executing);
  }
  /// Starts `t` and the pending members of its together group at once (all or none):
  /// `pending_together_group(t)`. Members already executing or finished (the partners of a
  /// reopened task) are left as they are. Throws when `t` is not pending or a member
  /// cannot start.
  void mark_group_executing(task_id t) {
    const std::size_t i = checked(t, "mark_group_executing");
    if (states_[i] != task_state::pending) {
      throw detail::transition_error(
          "mark_group_executing", describe(t), states_[i],
          "mark_group_executing takes a pending task and its pending together partners to "
          "executing");
    }
    require_startable(t, "mark_group_executing");  // so that the message names t first
    const std::vector<task_id> members = pending_together_group(t);
    for (task_id u : members) require_startable(u, "mark_group_executing");
    for (task_id u : members) set_state(u.index(), task_state::executing);
  }
  /// executing -> finished. Throws `hulk::invalid_argument` when `t` is not executing.
  void mark_finished(task_id t) {
    const std::size_t i = checked(t, "mark_finished");
    if (states_[i] != task_state::executing) {
      throw detail::transition_error("mark_finished", describe(t), states_[i],
                                     "mark_finished takes an executing task to finished");
    }
    set_state(i, task_state::finished);
    unfinished_.erase(std::lower_bound(unfinished_.begin(), unfinished_.end(), t));
  }
  /// executing -> pending: the task goes back to the assignment (paper, Sec. III-C.1,
  /// replanning condition III: the local coordination of its subteam returned infeasible, or
  /// the subteam lost agents the task needs). Executing tasks are otherwise not preempted.
  /// The subtasks done so far stay done. Only `t` changes: its together partners keep their
  /// states (the group started together; `t` restarts on its own, see
  /// `pending_together_group`), and its successors, pending since `t` never finished, stay
  /// pending and are no longer ready. Throws `hulk::invalid_argument` when `t` is not
  /// executing.
  void reopen(task_id t) {
    const std::size_t i = checked(t, "reopen");
    if (states_[i] != task_state::executing) {
      throw detail::transition_error("reopen", describe(t), states_[i],
                                     "reopen takes an executing task back to pending");
    }
    set_state(i, task_state::pending);
  }
  /// pending or executing -> failed, with `reason` (e.g. "no capable agents left"), kept in
  /// `failure_reason(t)`. A failed task never finishes, so the failure cascades to a
  /// fixpoint: every pending task that must (transitively) start after a failed one fails
  /// ("depends on failed task 'name' (id N)", naming `t` for the tasks after `t`), and so
  /// does every pending member of the together group of a failed task ("starts together
  /// with failed task ..."). Executing tasks other than `t` are untouched: an executing
  /// partner keeps running. Returns the ids of the tasks it failed: `t` first, then by
  /// increasing id. Throws `hulk::invalid_argument` when `t` is finished, failed or
  /// cancelled, or `reason` is empty.
  std::vector<task_id> fail(task_id t, std::string reason) {
    const std::size_t i = checked(t, "fail");
    if (states_[i] != task_state::pending && states_[i] != task_state::executing) {
      throw detail::transition_error("fail", describe(t), states_[i],
                                     "fail takes a pending or executing task to failed");
    }
    if (reason.empty()) {
      throw invalid_argument("task_graph::fail: failing " + describe(t) +
                             " needs a reason, but the reason is empty");
    }
    const std::vector<detail::cascade_entry> cascade =
        detail::failure_cascade(t, states_, succs_, groups_);
    std::vector<std::string> reasons;
    reasons.reserve(cascade.size());
    reasons.push_back(std::move(reason));
    for (std::size_t k = 1; k < cascade.size(); ++k) {
      reasons.push_back((cascade[k].cause == detail::failure_cause::depends_on
                             ? "depends on failed task "
                             : "starts together with failed task ") +
                        describe(cascade[k].because));
    }
    std::vector<task_id> failed;
    failed.reserve(cascade.size());
    for (const auto& e : cascade) failed.push_back(e.task);
    std::sort(failed.begin() + 1, failed.end());
    std::vector<task_id> by_id = failed;
    std::sort(by_id.begin(), by_id.end());
    std::vector<task_id> rest = unfinished_without(by_id);
    // Commit: nothing below throws.
    for (std::size_t k = 0; k < cascade.size(); ++k) {
      set_state(cascade[k].task.index(), task_state::failed);
      reasons_[cascade[k].task.index()] = std::move(reasons[k]);
    }
    unfinished_.swap(rest);
    return failed;
  }
  /// Cancels mission `m`: its pending tasks become cancelled; its executing ones finished
  /// (`executing_policy::finish`) or cancelled (`executing_policy::abort`); finished,
  /// failed and cancelled ones stay. Returns the ids whose state changed, by increasing id;
  /// cancelling a mission with nothing pending or executing changes nothing and returns
  /// none. Throws `hulk::invalid_argument` for an unknown mission.
  std::vector<task_id> cancel_mission(hulk::mission_id m, executing_policy policy) {
    const auto& ids = checked_mission(m, "cancel_mission");
    std::vector<task_id> changed;
    for (task_id u : ids) {
      const task_state s = states_[u.index()];
      if (s == task_state::pending || s == task_state::executing) changed.push_back(u);
    }
    std::sort(changed.begin(), changed.end());
    std::vector<task_id> rest = unfinished_without(changed);
    // Commit: nothing below throws.
    for (task_id u : changed) {
      const bool finish =
          states_[u.index()] == task_state::executing && policy == executing_policy::finish;
      set_state(u.index(), finish ? task_state::finished : task_state::cancelled);
    }
    unfinished_.swap(rest);
    return changed;
  }
  /// Records that subtask `s` of the executing task `t` is done (idempotent). Subtask ids
  /// are the caller's (e.g. indices into `task_spec::subtasks`); the graph does not check
  /// them against the payload, whose subtask list may be an estimate that grows on
  /// detection (Sec. III-B, static unknown tasks). Throws `hulk::invalid_argument` when `t`
  /// is not executing or `s` is invalid.
  void mark_subtask_done(task_id t, hulk::subtask_id s) {
    const std::size_t i = checked(t, "mark_subtask_done");
    if (states_[i] != task_state::executing) {
      throw detail::transition_error("mark_subtask_done", describe(t), states_[i],
                                     "subtask progress is recorded only on an executing task");
    }
    if (!s.valid()) {
      throw invalid_argument("task_graph::mark_subtask_done: invalid subtask id for " +
                             describe(t));
    }
    std::vector<hulk::subtask_id>& done = done_[i];
    const auto at = std::lower_bound(done.begin(), done.end(), s);
    if (at == done.end() || *at != s) done.insert(at, s);
  }

  /// The Boost.Graph view (vertex descriptor == task id index), for Boost algorithms.
  [[nodiscard]] const graph_type& graph() const noexcept { return graph_; }

  /// Graphviz: one cluster per mission, boxes coloured by state (pending white, executing
  /// gold, finished palegreen, failed salmon with the reason as tooltip, cancelled grey),
  /// solid `before` edges, dashed undirected `together` edges.
  void write_dot(std::ostream& os) const {
    os << "digraph task_graph {\n  rankdir=LR;\n  node [shape=box, style=filled];\n";
    for (const auto& [m, ids] : tasks_of_) {
      os << "  subgraph cluster_mission_" << m.value() << " {\n    label=\"mission " << m.value()
         << "\";\n";
      for (task_id t : ids) {
        const task_state s = states_[t.index()];
        os << "    t" << t.value() << " [label=\"" << escaped(name(t).empty() ? "task" : name(t))
           << "\\n#" << t.value() << "\", fillcolor=" << dot_colour(s);
        if (s == task_state::failed) os << ", tooltip=\"" << escaped(reasons_[t.index()]) << '"';
        os << "];\n";
      }
      os << "  }\n";
    }
    for (std::size_t b = 0; b < preds_.size(); ++b)
      for (task_id a : preds_[b]) os << "  t" << a.value() << " -> t" << b << ";\n";
    for (std::size_t t = 0; t < groups_.size(); ++t) {
      const auto& g = groups_[t];
      if (g.size() < 2 || g.front().index() != t) continue;
      for (std::size_t k = 1; k < g.size(); ++k) {
        os << "  t" << g[k - 1].value() << " -> t" << g[k].value()
           << " [style=dashed, dir=none, constraint=false, label=\"together\"];\n";
      }
    }
    os << "}\n";
  }
  [[nodiscard]] std::string to_dot() const {
    std::ostringstream os;
    write_dot(os);
    return os.str();
  }

 private:
  std::size_t checked(task_id t, std::string_view op = {}) const {
    if (!contains(t)) {
      throw invalid_argument(
          (op.empty() ? std::string("task_graph") : "task_graph::" + std::string(op)) +
          ": unknown task id " +
          (t.valid() ? std::to_string(t.value()) : std::string("(invalid)")) + " (the graph has " +
          std::to_string(states_.size()) + " tasks)");
    }
    return t.index();
  }
  const std::vector<task_id>& checked_mission(hulk::mission_id m, std::string_view op) const {
    const auto it = tasks_of_.find(m);
    if (it == tasks_of_.end()) {
      throw invalid_argument("task_graph::" + std::string(op) + ": unknown mission " +
                             (m.valid() ? std::to_string(m.value()) : std::string("(invalid)")));
    }
    return it->second;
  }
  std::string describe(task_id t) const {
    const std::string& n = graph_[t.index()].name;
    return (n.empty() ? std::string("task") : "'" + n + "'") + " (id " + std::to_string(t.value()) +
           ")";
  }
  static std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out;
  }
  static constexpr std::string_view dot_colour(task_state s) noexcept {
    switch (s) {
      case task_state::pending:
        return "white";
      case task_state::executing:
        return "gold";
      case task_state::finished:
        return "palegreen";
      case task_state::failed:
        return "salmon";
      case task_state::cancelled:
        return "grey";
    }
    return "white";
  }
  void set_state(std::size_t i, task_state s) noexcept {
    states_[i] = s;
    graph_[i].state = s;
  }
  // unfinished_ minus `removed` (sorted): built before a commit, swapped in by it.
  std::vector<task_id> unfinished_without(const std::vector<task_id>& removed) const {
    std::vector<task_id> out;
    out.reserve(unfinished_.size());
    std::set_difference(unfinished_.begin(), unfinished_.end(), removed.begin(), removed.end(),
                        std::back_inserter(out));
    return out;
  }
  void require_startable(task_id t, std::string_view op) const {
    const std::size_t i = checked(t, op);
    if (states_[i] != task_state::pending) {
      throw detail::transition_error(op, describe(t), states_[i],
                                     std::string(op) + " takes a pending task to executing");
    }
    for (task_id p : preds_[i]) {
      if (states_[p.index()] != task_state::finished) {
        throw invalid_argument("task_graph::" + std::string(op) + ": " + describe(t) +
                               " is pending but cannot start before its predecessor " +
                               describe(p) + ", which is " +
                               std::string(to_string(states_[p.index()])) + ", finishes");
      }
    }
  }
  // ancestor[x][y]: y must finish before x starts (transitively). Acyclic input.
  static std::vector<std::vector<char>> ancestors(
      const std::vector<std::vector<std::size_t>>& preds) {
    const std::size_t n = preds.size();
    std::vector<std::vector<char>> anc(n, std::vector<char>(n, 0));
    std::vector<char> done(n, 0);
    const std::function<void(std::size_t)> visit = [&](std::size_t x) {
      if (done[x]) return;
      done[x] = 1;
      for (std::size_t p : preds[x]) {
        visit(p);
        anc[x][p] = 1;
        for (std::size_t y = 0; y < n; ++y)
          if (anc[p][y]) anc[x][y] = 1;
      }
    };
    for (std::size_t x = 0; x < n; ++x) visit(x);
    return anc;
  }

  graph_type graph_;
  std::vector<task_state> states_;
  std::vector<hulk::mission_id> missions_;
  std::vector<std::vector<task_id>> preds_;
  std::vector<std::vector<task_id>> succs_;
  std::vector<std::vector<task_id>> groups_;
  std::vector<std::string> reasons_;                 // failure reasons, empty unless failed
  std::vector<std::vector<hulk::subtask_id>> done_;  // done subtasks, sorted
  std::vector<task_id> unfinished_;
  std::map<hulk::mission_id, std::vector<task_id>> tasks_of_;
};

static_assert(TaskGraph<task_graph<>>);

}  // namespace hulk::task
