// The task life cycle against a reference model. Seeded random missions (posets with
// together groups) and random runs of every operation (add a mission, start a task, start a
// group, finish, reopen, fail, cancel a mission under either policy, record a subtask) are
// applied to task_graph and to a model written here with plain vectors and a naive
// transitive closure of `before` (together members sharing predecessors). After every
// operation the states, can_start, is_ready, ready(), unfinished(), pending_together_group,
// done subtasks, failure reasons and mission states agree, and the invariants of
// task_graph.hpp hold; an operation the model rejects throws hulk::invalid_argument from the
// graph and changes nothing, and one it accepts does not throw.
#include <hulk/task/task_graph.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

// A named namespace: the files of this folder are compiled as one unity translation unit.
namespace life_cycle_property {

using hulk::mission_id;
using hulk::subtask_id;
using hulk::task_id;
using hulk::task::executing_policy;
using hulk::task::mission_poset;
using hulk::task::mission_status;
using hulk::task::task_graph;
using hulk::task::task_state;

// rng() % n rather than a std distribution: the same trace with every standard library.
std::size_t pick(std::mt19937& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }
bool chance(std::mt19937& rng, unsigned percent) { return rng() % 100 < percent; }

// A random DAG over n tasks (edges from lower to higher index) and a few together groups
// of two or three tasks, kept only if the relation stays acyclic with groups contracted.
mission_poset random_mission(std::mt19937& rng, std::size_t n, std::size_t number) {
  mission_poset p;
  for (std::size_t i = 0; i < n; ++i)
    p.names.push_back("m" + std::to_string(number) + "." + std::to_string(i));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (chance(rng, 25)) p.before.emplace_back(a, b);
  std::vector<char> grouped(n, 0);
  for (int tries = 0; tries < 4 && n >= 2; ++tries) {
    std::vector<std::size_t> group;
    const std::size_t size = chance(rng, 30) ? 3 : 2;
    for (std::size_t k = 0; k < size; ++k) {
      const std::size_t i = pick(rng, n);
      if (grouped[i] || std::find(group.begin(), group.end(), i) != group.end()) break;
      group.push_back(i);
    }
    if (group.size() < 2) continue;
    // acyclic once contracted?
    std::vector<std::size_t> rep(n);
    for (std::size_t i = 0; i < n; ++i) rep[i] = i;
    for (const auto& g : p.together)
      for (std::size_t i : g) rep[i] = g.front();
    for (std::size_t i : group) rep[i] = group.front();
    std::vector<std::vector<char>> r(n, std::vector<char>(n, 0));
    for (const auto& [a, b] : p.before) r[rep[a]][rep[b]] = 1;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          if (r[i][k] && r[k][j]) r[i][j] = 1;
    bool acyclic = true;
    for (std::size_t i = 0; i < n; ++i) acyclic = acyclic && !r[i][i];
    if (!acyclic) continue;
    for (std::size_t i : group) grouped[i] = 1;
    p.together.push_back(group);
  }
  return p;
}

// The reference: every rule of the life cycle written out naively over global indices.
struct reference {
  struct task {
    std::string name;
    std::size_t mission = 0;  // index into `missions`
    std::size_t group = 0;    // global index of the group's first member
    task_state state = task_state::pending;
    std::set<std::uint32_t> done;
    std::string reason;
    bool started = false;  // has been executing at some point
  };
  std::vector<task> tasks;
  std::vector<std::vector<char>> after;  // after[a][b]: b starts only once a finished
  std::vector<mission_id> mission_ids;
  std::vector<std::vector<std::size_t>> missions;

  std::string describe(std::size_t i) const {
    return "'" + tasks[i].name + "' (id " + std::to_string(i) + ")";
  }

  void add(mission_id id, const mission_poset& p) {
    const std::size_t n = p.task_count();
    const std::size_t base = tasks.size();
    std::vector<std::size_t> group(n);
    for (std::size_t i = 0; i < n; ++i) group[i] = i;
    for (const auto& g : p.together)
      for (std::size_t i : g) group[i] = *std::min_element(g.begin(), g.end());
    std::vector<std::vector<char>> r(n, std::vector<char>(n, 0));
    for (const auto& [a, b] : p.before) r[a][b] = 1;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
          if (!r[a][b]) continue;
          for (std::size_t c = 0; c < n; ++c) {
            if (r[b][c] && !r[a][c]) r[a][c] = changed = true;               // transitive
            if (group[c] == group[b] && !r[a][c]) r[a][c] = changed = true;  // shared preds
          }
        }
    }
    for (auto& row : after) row.resize(base + n, 0);
    std::vector<std::size_t> ids;
    for (std::size_t i = 0; i < n; ++i) {
      after.emplace_back(base + n, 0);
      for (std::size_t j = 0; j < n; ++j) after[base + i][base + j] = r[i][j];
      tasks.push_back({p.names[i], missions.size(), base + group[i], task_state::pending, {}, {}});
      ids.push_back(base + i);
    }
    mission_ids.push_back(id);
    missions.push_back(ids);
  }

  bool startable(std::size_t b) const {
    if (tasks[b].state != task_state::pending) return false;
    for (std::size_t a = 0; a < tasks.size(); ++a)
      if (after[a][b] && tasks[a].state != task_state::finished) return false;
    return true;
  }
  bool ready(std::size_t b) const {
    if (tasks[b].state != task_state::pending) return false;
    for (std::size_t a = 0; a < tasks.size(); ++a)
      if (after[a][b] && tasks[a].state != task_state::finished &&
          tasks[a].state != task_state::executing)
        return false;
    return true;
  }
  std::vector<std::size_t> pending_group(std::size_t b) const {
    std::vector<std::size_t> out;
    for (std::size_t c = 0; c < tasks.size(); ++c)
      if (tasks[c].group == tasks[b].group && tasks[c].state == task_state::pending)
        out.push_back(c);
    return out;
  }
  mission_status status(std::size_t m) const {
    bool failed = false, cancelled = false, finished = true;
    for (std::size_t i : missions[m]) {
      failed = failed || tasks[i].state == task_state::failed;
      cancelled = cancelled || tasks[i].state == task_state::cancelled;
      finished = finished && tasks[i].state == task_state::finished;
    }
    if (failed) return mission_status::failed;
    if (cancelled) return mission_status::cancelled;
    return finished ? mission_status::finished : mission_status::active;
  }

  // Each operation returns whether it is legal, and changes the model only if it is.
  bool start(std::size_t b) {
    if (!startable(b)) return false;
    tasks[b].state = task_state::executing;
    tasks[b].started = true;
    return true;
  }
  bool start_group(std::size_t b) {
    if (tasks[b].state != task_state::pending) return false;
    const auto members = pending_group(b);
    for (std::size_t c : members)
      if (!startable(c)) return false;
    for (std::size_t c : members) {
      tasks[c].state = task_state::executing;
      tasks[c].started = true;
    }
    return true;
  }
  bool move(std::size_t b, task_state from, task_state to) {
    if (tasks[b].state != from) return false;
    tasks[b].state = to;
    return true;
  }
  // The tasks that fail with b: the least set holding b and closed under "pending and after
  // a failed task" and "pending and in the group of a failed task". b first, then by id.
  std::optional<std::vector<std::size_t>> fail(std::size_t b, const std::string& reason) {
    if (tasks[b].state != task_state::pending && tasks[b].state != task_state::executing)
      return std::nullopt;
    std::vector<char> in(tasks.size(), 0);
    in[b] = 1;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t u = 0; u < tasks.size(); ++u) {
        if (in[u] || tasks[u].state != task_state::pending) continue;
        for (std::size_t f = 0; f < tasks.size() && !in[u]; ++f)
          if (in[f] && (after[f][u] || tasks[f].group == tasks[u].group)) in[u] = changed = true;
      }
    }
    std::vector<std::size_t> out{b};
    for (std::size_t u = 0; u < tasks.size(); ++u)
      if (in[u] && u != b) out.push_back(u);
    for (std::size_t u : out) tasks[u].state = task_state::failed;
    tasks[b].reason = reason;
    return out;
  }
  std::vector<std::size_t> cancel(std::size_t m, executing_policy policy) {
    std::vector<std::size_t> changed;
    for (std::size_t i : missions[m]) {
      task_state& s = tasks[i].state;
      if (s == task_state::pending) {
        s = task_state::cancelled;
      } else if (s == task_state::executing) {
        s = policy == executing_policy::finish ? task_state::finished : task_state::cancelled;
      } else {
        continue;
      }
      changed.push_back(i);
    }
    return changed;
  }
  bool progress(std::size_t b, subtask_id s) {
    if (tasks[b].state != task_state::executing || !s.valid()) return false;
    tasks[b].done.insert(s.value());
    return true;
  }
};

std::vector<task_id> as_ids(const std::vector<std::size_t>& v) {
  std::vector<task_id> out;
  for (std::size_t i : v) out.push_back(task_id{i});
  return out;
}
std::vector<task_id> as_ids(std::span<const task_id> s) { return {s.begin(), s.end()}; }

::testing::AssertionResult agree(const task_graph<>& g, const reference& m) {
  const std::size_t n = m.tasks.size();
  if (g.task_count() != n) return ::testing::AssertionFailure() << "task count";
  std::vector<std::size_t> ready, unfinished;
  for (std::size_t b = 0; b < n; ++b) {
    const task_id t{b};
    const auto& x = m.tasks[b];
    if (g.state(t) != x.state)
      return ::testing::AssertionFailure() << m.describe(b) << " is " << g.state(t)
                                           << " in the graph, " << x.state << " in the model";
    if (g.can_start(t) != m.startable(b))
      return ::testing::AssertionFailure() << "can_start of " << m.describe(b);
    if (g.is_ready(t) != m.ready(b))
      return ::testing::AssertionFailure() << "is_ready of " << m.describe(b);
    const auto done = g.done_subtasks(t);
    std::vector<std::uint32_t> got;
    for (subtask_id s : done) got.push_back(s.value());
    if (got != std::vector<std::uint32_t>(x.done.begin(), x.done.end()))
      return ::testing::AssertionFailure() << "done subtasks of " << m.describe(b);
    if (g.failure_reason(t) != x.reason)
      return ::testing::AssertionFailure() << "reason of " << m.describe(b) << ": '"
                                           << g.failure_reason(t) << "' vs '" << x.reason << "'";
    if (g.pending_together_group(t) != as_ids(m.pending_group(b)))
      return ::testing::AssertionFailure() << "pending group of " << m.describe(b);
    if (m.ready(b)) ready.push_back(b);
    if (x.state == task_state::pending || x.state == task_state::executing) unfinished.push_back(b);
    // Invariants of task_graph.hpp, on the model's closure.
    for (std::size_t a = 0; a < n; ++a) {
      const task_state sa = m.tasks[a].state;
      if (x.state == task_state::pending && m.after[a][b] &&
          (sa == task_state::failed || sa == task_state::cancelled))
        return ::testing::AssertionFailure()
               << "pending " << m.describe(b) << " after " << sa << " " << m.describe(a);
      // A reopened task may keep a partner that failed while both executed.
      if (x.state == task_state::pending && !x.started && m.tasks[a].group == x.group &&
          sa == task_state::failed)
        return ::testing::AssertionFailure()
               << "pending " << m.describe(b) << " with failed partner " << m.describe(a);
      if (x.state == task_state::executing && m.after[a][b] && sa != task_state::finished)
        return ::testing::AssertionFailure()
               << "executing " << m.describe(b) << " after " << sa << " " << m.describe(a);
    }
  }
  if (g.ready() != as_ids(ready)) return ::testing::AssertionFailure() << "ready()";
  if (as_ids(g.unfinished()) != as_ids(unfinished))
    return ::testing::AssertionFailure() << "unfinished()";
  for (std::size_t k = 0; k < m.missions.size(); ++k) {
    if (g.mission_state(m.mission_ids[k]) != m.status(k))
      return ::testing::AssertionFailure()
             << "mission " << m.mission_ids[k] << " is " << g.mission_state(m.mission_ids[k])
             << " in the graph, " << m.status(k) << " in the model";
    const bool all_finished =
        std::all_of(m.missions[k].begin(), m.missions[k].end(),
                    [&](std::size_t i) { return m.tasks[i].state == task_state::finished; });
    if (g.mission_finished(m.mission_ids[k]) != all_finished)
      return ::testing::AssertionFailure() << "mission_finished " << m.mission_ids[k];
  }
  return ::testing::AssertionSuccess();
}

// The cascade's reasons, checked against the relation rather than a replay of its order:
// a task after `t` names `t`; any other names a task failed in the same call that it
// depends on or starts together with.
::testing::AssertionResult reasons_explained(const task_graph<>& g, const reference& m,
                                             const std::vector<std::size_t>& failed,
                                             std::size_t& together_reasons) {
  const std::size_t t = failed.front();
  const std::string depends = "depends on failed task ";
  const std::string together = "starts together with failed task ";
  for (std::size_t k = 1; k < failed.size(); ++k) {
    const std::size_t u = failed[k];
    const std::string& r = g.failure_reason(task_id{u});
    if (m.after[t][u]) {
      if (r != depends + m.describe(t))
        return ::testing::AssertionFailure() << m.describe(u) << " after t: '" << r << "'";
      continue;
    }
    bool explained = false;
    for (std::size_t f : failed) {
      if (r == depends + m.describe(f) && m.after[f][u]) explained = true;
      if (r == together + m.describe(f) && m.tasks[f].group == m.tasks[u].group && f != u) {
        explained = true;
        ++together_reasons;
      }
    }
    if (!explained) return ::testing::AssertionFailure() << m.describe(u) << ": '" << r << "'";
  }
  return ::testing::AssertionSuccess();
}

enum op_kind : std::size_t { add, start, start_group, finish, reopen, fail, cancel, progress };
constexpr std::size_t op_kinds = 8;

TEST(TaskLifeCycleProperty, AgreesWithTheReferenceModel) {
  std::mt19937 rng(20240807u);
  std::vector<std::size_t> legal(op_kinds, 0), illegal(op_kinds, 0);
  std::size_t cascades = 0, together_reasons = 0, aborted = 0, finished_by_cancel = 0;
  std::size_t reopened_in_group = 0;
  for (int scenario = 0; scenario < 250; ++scenario) {
    task_graph<> g;
    reference m;
    const auto add_mission = [&] {
      const mission_id id{static_cast<std::uint32_t>(3 * m.missions.size() + 1)};
      const mission_poset p = random_mission(rng, 1 + pick(rng, 8), m.missions.size());
      m.add(id, p);
      (void)g.add_mission(id, p);
    };
    add_mission();
    // A task: mostly one the operation applies to, else any, sometimes an unknown id.
    const auto choose = [&](const std::function<bool(std::size_t)>& fits) {
      if (chance(rng, 3)) return task_id{m.tasks.size() + pick(rng, 3)};
      std::vector<std::size_t> fitting;
      for (std::size_t i = 0; i < m.tasks.size(); ++i)
        if (fits(i)) fitting.push_back(i);
      if (!fitting.empty() && chance(rng, 85)) return task_id{fitting[pick(rng, fitting.size())]};
      return task_id{pick(rng, m.tasks.size())};
    };
    const auto state_is = [&](task_state s) {
      return [&m, s](std::size_t i) { return m.tasks[i].state == s; };
    };
    for (int step = 0; step < 80; ++step) {
      // Weights: mostly moves forward and back, seldom the operations that end tasks.
      constexpr unsigned weight[op_kinds] = {8, 20, 12, 20, 10, 6, 4, 20};
      std::size_t kind = 0;
      for (std::size_t roll = pick(rng, 100); roll >= weight[kind]; ++kind) roll -= weight[kind];
      bool accepted = false;
      std::function<void()> call;
      std::vector<task_id> returned, expected_return;
      std::optional<std::vector<std::size_t>> failed;
      switch (kind) {
        case add: {
          if (m.missions.size() >= 6) continue;
          add_mission();
          ++legal[add];
          ASSERT_TRUE(agree(g, m)) << "scenario " << scenario << " step " << step;
          continue;
        }
        case start: {
          const task_id t = choose([&](std::size_t i) { return m.startable(i); });
          accepted = t.index() < m.tasks.size() && m.start(t.index());
          call = [&g, t] { g.mark_executing(t); };
          break;
        }
        case start_group: {
          const task_id t = choose([&](std::size_t i) { return m.startable(i); });
          accepted = t.index() < m.tasks.size() && m.start_group(t.index());
          call = [&g, t] { g.mark_group_executing(t); };
          break;
        }
        case finish: {
          const task_id t = choose(state_is(task_state::executing));
          accepted = t.index() < m.tasks.size() &&
                     m.move(t.index(), task_state::executing, task_state::finished);
          call = [&g, t] { g.mark_finished(t); };
          break;
        }
        case reopen: {
          const task_id t = choose(state_is(task_state::executing));
          accepted = t.index() < m.tasks.size() &&
                     m.move(t.index(), task_state::executing, task_state::pending);
          if (accepted && m.pending_group(t.index()).size() < g.together_group(t).size())
            ++reopened_in_group;
          call = [&g, t] { g.reopen(t); };
          break;
        }
        case fail: {
          const task_id t = choose([&](std::size_t i) {
            return m.tasks[i].state == task_state::pending ||
                   m.tasks[i].state == task_state::executing;
          });
          const std::string reason = chance(rng, 5) ? "" : "no capable agents left";
          if (t.index() < m.tasks.size() && !reason.empty()) failed = m.fail(t.index(), reason);
          accepted = failed.has_value();
          if (failed) expected_return = as_ids(*failed);
          call = [&g, t, reason, &returned] { returned = g.fail(t, reason); };
          break;
        }
        case cancel: {
          const bool unknown = chance(rng, 5);
          const std::size_t k = pick(rng, m.missions.size());
          const mission_id id = unknown ? mission_id{1000u} : m.mission_ids[k];
          const executing_policy policy =
              chance(rng, 50) ? executing_policy::finish : executing_policy::abort;
          accepted = !unknown;
          if (accepted) {
            for (std::size_t i : m.missions[k])
              if (m.tasks[i].state == task_state::executing)
                ++(policy == executing_policy::finish ? finished_by_cancel : aborted);
            expected_return = as_ids(m.cancel(k, policy));
          }
          call = [&g, id, policy, &returned] { returned = g.cancel_mission(id, policy); };
          break;
        }
        case progress: {
          const task_id t = choose(state_is(task_state::executing));
          const subtask_id s = chance(rng, 5) ? subtask_id::invalid() : subtask_id{pick(rng, 5)};
          accepted = t.index() < m.tasks.size() && m.progress(t.index(), s);
          call = [&g, t, s] { g.mark_subtask_done(t, s); };
          break;
        }
        default:
          FAIL();
      }
      // The graph: throws exactly when the model rejects, and then changes nothing (the model
      // did not change either, so agreeing afterwards proves it).
      bool threw = false;
      try {
        call();
      } catch (const hulk::invalid_argument&) {
        threw = true;
      }
      ASSERT_EQ(threw, !accepted) << "scenario " << scenario << " step " << step << " op " << kind;
      ++(accepted ? legal : illegal)[kind];
      if (accepted && (kind == fail || kind == cancel)) {
        ASSERT_EQ(returned, expected_return) << "scenario " << scenario << " step " << step;
      }
      if (failed) {
        ASSERT_TRUE(reasons_explained(g, m, *failed, together_reasons))
            << "scenario " << scenario << " step " << step;
        for (std::size_t k = 1; k < failed->size(); ++k)
          m.tasks[(*failed)[k]].reason = g.failure_reason(task_id{(*failed)[k]});
        if (failed->size() > 1) ++cascades;
      }
      ASSERT_TRUE(agree(g, m)) << "scenario " << scenario << " step " << step << " op " << kind;
    }
  }
  const char* names[op_kinds] = {"add",    "start", "start_group", "finish",
                                 "reopen", "fail",  "cancel",      "progress"};
  for (std::size_t k = 0; k < op_kinds; ++k) {
    RecordProperty(std::string("legal_") + names[k], static_cast<int>(legal[k]));
    RecordProperty(std::string("illegal_") + names[k], static_cast<int>(illegal[k]));
  }
  RecordProperty("cascades", static_cast<int>(cascades));
  RecordProperty("together_reasons", static_cast<int>(together_reasons));
  RecordProperty("reopened_in_group", static_cast<int>(reopened_in_group));
  RecordProperty("aborted", static_cast<int>(aborted));
  RecordProperty("finished_by_cancel", static_cast<int>(finished_by_cancel));
  for (std::size_t k = 1; k < op_kinds; ++k) {
    EXPECT_GE(legal[k], 300u) << names[k];
    // Only an unknown mission makes a cancel illegal.
    EXPECT_GE(illegal[k], k == cancel ? 20u : 150u) << names[k];
  }
  EXPECT_GE(cascades, 200u);
  EXPECT_GE(together_reasons, 100u);
  EXPECT_GE(reopened_in_group, 100u);
  EXPECT_GE(aborted, 60u);
  EXPECT_GE(finished_by_cancel, 60u);
}

}  // namespace life_cycle_property
