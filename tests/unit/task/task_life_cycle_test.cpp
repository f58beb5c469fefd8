// The task life cycle of task_graph (paper, Sec. III-C.1, online execution and adaptation):
// reopen with the done subtasks kept, fail with a reason and its cascade (chains, diamonds,
// together groups), cancel_mission under both executing policies, mission_state, the pending
// part of a together group, the colours of the new states in DOT, and every illegal
// transition: a message naming the operation, the task and its state, and no change.
#include <hulk/task/task_graph.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <span>
#include <string>
#include <vector>

// A named namespace: the files of this folder are compiled as one unity translation unit.
namespace life_cycle_test {

using hulk::mission_id;
using hulk::subtask_id;
using hulk::task_id;
using hulk::task::executing_policy;
using hulk::task::mission_poset;
using hulk::task::mission_status;
using hulk::task::task_graph;
using hulk::task::task_state;

std::vector<task_id> ids(std::span<const task_id> s) { return {s.begin(), s.end()}; }
std::vector<subtask_id> subs(std::span<const subtask_id> s) { return {s.begin(), s.end()}; }
task_id t(unsigned v) { return task_id{v}; }
subtask_id s(unsigned v) { return subtask_id{v}; }
std::vector<task_id> tasks(std::initializer_list<unsigned> v) {
  std::vector<task_id> out;
  for (unsigned x : v) out.push_back(t(x));
  return out;
}

// del -> surv -> cap, plus x ~ y starting together after del (ids 0..4).
mission_poset sample() {
  mission_poset p;
  p.names = {"del", "surv", "cap", "x", "y"};
  p.before = {{0, 1}, {1, 2}, {0, 3}};
  p.together = {{3, 4}};
  return p;
}

mission_poset chain(std::vector<std::string> names) {
  mission_poset p;
  for (std::size_t i = 0; i + 1 < names.size(); ++i) p.before.emplace_back(i, i + 1);
  p.names = std::move(names);
  return p;
}

void start_and_finish(task_graph<>& g, task_id x) {
  g.mark_executing(x);
  g.mark_finished(x);
}

// Everything a transition may change.
struct snapshot {
  std::vector<task_state> states;
  std::vector<task_id> unfinished;
  std::vector<std::string> reasons;
  std::vector<std::vector<subtask_id>> done;
  bool operator==(const snapshot&) const = default;
};
snapshot take(const task_graph<>& g) {
  snapshot out;
  for (std::size_t i = 0; i < g.task_count(); ++i) {
    out.states.push_back(g.state(task_id{i}));
    out.reasons.push_back(g.failure_reason(task_id{i}));
    out.done.push_back(subs(g.done_subtasks(task_id{i})));
  }
  out.unfinished = ids(g.unfinished());
  return out;
}

// `op` must throw hulk::invalid_argument whose message holds every fragment, and leave the
// graph as it was.
void expect_rejected(task_graph<>& g, const std::function<void()>& op,
                     const std::vector<std::string>& fragments) {
  const snapshot before = take(g);
  try {
    op();
    ADD_FAILURE() << "no error";
  } catch (const hulk::invalid_argument& e) {
    for (const auto& f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
          << "message '" << e.what() << "' lacks '" << f << "'";
  }
  EXPECT_TRUE(take(g) == before) << "a rejected transition changed the graph";
}

TEST(TaskLifeCycle, StatesHaveNames) {
  using hulk::task::to_string;
  EXPECT_EQ(to_string(task_state::failed), "failed");
  EXPECT_EQ(to_string(task_state::cancelled), "cancelled");
  EXPECT_FALSE(hulk::task::is_terminal(task_state::pending));
  EXPECT_FALSE(hulk::task::is_terminal(task_state::executing));
  EXPECT_TRUE(hulk::task::is_terminal(task_state::finished));
  EXPECT_TRUE(hulk::task::is_terminal(task_state::failed));
  EXPECT_TRUE(hulk::task::is_terminal(task_state::cancelled));
  EXPECT_EQ(to_string(mission_status::active), "active");
  EXPECT_EQ(to_string(mission_status::finished), "finished");
  EXPECT_EQ(to_string(mission_status::failed), "failed");
  EXPECT_EQ(to_string(mission_status::cancelled), "cancelled");
}

TEST(TaskLifeCycle, ReopenGoesBackToPendingAndKeepsTheDoneSubtasks) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());
  g.mark_executing(t(0));
  g.mark_subtask_done(t(0), s(2));
  g.mark_subtask_done(t(0), s(0));
  g.mark_subtask_done(t(0), s(2));  // idempotent
  EXPECT_EQ(subs(g.done_subtasks(t(0))), (std::vector<subtask_id>{s(0), s(2)}));
  EXPECT_EQ(g.ready(), tasks({1, 3, 4})) << "successors of an executing task may be planned";

  g.reopen(t(0));
  EXPECT_EQ(g.state(t(0)), task_state::pending);
  EXPECT_EQ(subs(g.done_subtasks(t(0))), (std::vector<subtask_id>{s(0), s(2)}));
  EXPECT_EQ(g.ready(), tasks({0})) << "its successors wait again";
  EXPECT_TRUE(g.can_start(t(0)));
  EXPECT_EQ(ids(g.unfinished()), tasks({0, 1, 2, 3, 4}));
  EXPECT_EQ(g.failure_reason(t(0)), "");
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::active);

  // Another subteam takes over and does the rest.
  g.mark_executing(t(0));
  g.mark_subtask_done(t(0), s(1));
  EXPECT_EQ(subs(g.done_subtasks(t(0))), (std::vector<subtask_id>{s(0), s(1), s(2)}));
  g.mark_finished(t(0));
  EXPECT_EQ(subs(g.done_subtasks(t(0))), (std::vector<subtask_id>{s(0), s(1), s(2)}))
      << "the record outlives the task";
  EXPECT_TRUE(g.done_subtasks(t(1)).empty());
}

TEST(TaskLifeCycle, AReopenedGroupMemberRestartsOnItsOwn) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());
  start_and_finish(g, t(0));
  EXPECT_EQ(g.pending_together_group(t(3)), tasks({3, 4}));
  g.mark_group_executing(t(3));
  EXPECT_TRUE(g.pending_together_group(t(3)).empty());
  g.reopen(t(3));
  EXPECT_EQ(g.state(t(3)), task_state::pending);
  EXPECT_EQ(g.state(t(4)), task_state::executing) << "the partner keeps running";
  EXPECT_EQ(ids(g.together_group(t(3))), tasks({3, 4})) << "the relation is still listed";
  EXPECT_EQ(g.pending_together_group(t(3)), tasks({3}));
  EXPECT_EQ(g.pending_together_group(t(4)), tasks({3}));
  EXPECT_EQ(g.ready(), tasks({1, 3}));
  // Starting the group now starts only its pending part.
  g.mark_group_executing(t(3));
  EXPECT_EQ(g.state(t(3)), task_state::executing);
  EXPECT_EQ(g.state(t(4)), task_state::executing);
}

TEST(TaskLifeCycle, AGroupStillStartsAllOrNone) {
  task_graph<> g;
  mission_poset p;
  p.names = {"a", "b", "c"};
  p.before = {{0, 1}};
  p.together = {{1, 2}};  // c shares b's predecessor a
  (void)g.add_mission(mission_id{0u}, p);
  g.mark_executing(t(0));
  expect_rejected(g, [&] { g.mark_group_executing(t(2)); },
                  {"task_graph::mark_group_executing", "'c' (id 2) is pending",
                   "predecessor 'a' (id 0)", "which is executing"});
  g.mark_finished(t(0));
  g.mark_group_executing(t(2));
  EXPECT_EQ(g.state(t(1)), task_state::executing);
  expect_rejected(g, [&] { g.mark_group_executing(t(1)); },
                  {"task_graph::mark_group_executing", "'b' (id 1) is executing", "pending"});
}

TEST(TaskLifeCycle, FailKeepsTheReasonAndCascadesAlongAChain) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, chain({"a", "b", "c", "d"}));
  (void)g.add_mission(mission_id{1u}, chain({"e", "f"}));
  g.mark_executing(t(0));
  g.mark_subtask_done(t(0), s(0));
  const auto failed = g.fail(t(0), "no capable agents left");
  EXPECT_EQ(failed, tasks({0, 1, 2, 3}));
  for (unsigned k = 0; k < 4; ++k) EXPECT_EQ(g.state(t(k)), task_state::failed);
  EXPECT_EQ(g.failure_reason(t(0)), "no capable agents left");
  EXPECT_EQ(g.failure_reason(t(1)), "depends on failed task 'a' (id 0)");
  EXPECT_EQ(g.failure_reason(t(3)), "depends on failed task 'a' (id 0)")
      << "transitive successors name the task that failed";
  EXPECT_EQ(g.failure_reason(t(4)), "");
  EXPECT_EQ(subs(g.done_subtasks(t(0))), (std::vector<subtask_id>{s(0)}));
  EXPECT_EQ(ids(g.unfinished()), tasks({4, 5})) << "failed tasks are not unfinished";
  EXPECT_EQ(g.ready(), tasks({4}));
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::failed);
  EXPECT_EQ(g.mission_state(mission_id{1u}), mission_status::active) << "missions independent";
  EXPECT_FALSE(g.mission_finished(mission_id{0u}));
}

TEST(TaskLifeCycle, FailInTheMiddleOfAChainSparesWhatCameBefore) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, chain({"a", "b", "c"}));
  g.mark_executing(t(0));
  EXPECT_EQ(g.fail(t(1), "no capable agents left"), tasks({1, 2}));
  EXPECT_EQ(g.state(t(0)), task_state::executing) << "a predecessor is untouched";
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::failed)
      << "failed as soon as one task failed, with a task still executing";
  g.mark_finished(t(0));
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::failed);
  EXPECT_TRUE(g.unfinished().empty());
}

TEST(TaskLifeCycle, FailCascadesThroughADiamondOnce) {
  // a -> b -> d, a -> c -> d
  task_graph<> g;
  mission_poset p;
  p.names = {"a", "b", "c", "d"};
  p.before = {{0, 1}, {0, 2}, {1, 3}, {2, 3}};
  (void)g.add_mission(mission_id{0u}, p);
  start_and_finish(g, t(0));
  g.mark_executing(t(2));
  EXPECT_EQ(g.fail(t(1), "subteam lost its only camera"), tasks({1, 3}));
  EXPECT_EQ(g.state(t(2)), task_state::executing) << "the other branch keeps running";
  EXPECT_EQ(g.failure_reason(t(3)), "depends on failed task 'b' (id 1)");
  // Failing the other branch later fails only it: d already failed.
  EXPECT_EQ(g.fail(t(2), "battery"), tasks({2}));
  EXPECT_EQ(g.failure_reason(t(3)), "depends on failed task 'b' (id 1)") << "first reason kept";
}

TEST(TaskLifeCycle, FailCascadesThroughTogetherGroupsAcrossChains) {
  // Two chains a1 -> b1 -> c1 and a2 -> b2 -> c2 whose heads start together, and a third
  // chain joined in the middle: a3 -> b3, b3 ~ b1.
  task_graph<> g;
  mission_poset p;
  p.names = {"a1", "b1", "c1", "a2", "b2", "c2", "a3", "b3"};
  p.before = {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {6, 7}};
  p.together = {{0, 3}, {1, 7}};
  (void)g.add_mission(mission_id{0u}, p);
  const auto failed = g.fail(t(0), "no capable agents left");
  EXPECT_EQ(failed, tasks({0, 1, 2, 3, 4, 5, 7}));
  EXPECT_EQ(g.failure_reason(t(3)), "starts together with failed task 'a1' (id 0)");
  EXPECT_EQ(g.failure_reason(t(4)), "depends on failed task 'a2' (id 3)");
  EXPECT_EQ(g.failure_reason(t(5)), "depends on failed task 'a2' (id 3)");
  EXPECT_EQ(g.failure_reason(t(7)), "depends on failed task 'a1' (id 0)")
      << "b3 shares b1's predecessors, so it waits for a1";
  EXPECT_EQ(g.state(t(6)), task_state::pending) << "a3 is not after a failed task";
  EXPECT_EQ(g.ready(), tasks({6}));
}

TEST(TaskLifeCycle, FailSparesExecutingPartnersButNotPendingOnes) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());
  start_and_finish(g, t(0));
  g.mark_group_executing(t(3));
  g.reopen(t(3));
  // The executing partner y fails: the pending x can no longer start with it.
  EXPECT_EQ(g.fail(t(4), "no capable agents left"), tasks({4, 3}));
  EXPECT_EQ(g.failure_reason(t(3)), "starts together with failed task 'y' (id 4)");

  task_graph<> h;
  (void)h.add_mission(mission_id{0u}, sample());
  start_and_finish(h, t(0));
  h.mark_group_executing(t(3));
  h.reopen(t(3));
  // The pending x fails: the executing y keeps running.
  EXPECT_EQ(h.fail(t(3), "no capable agents left"), tasks({3}));
  EXPECT_EQ(h.state(t(4)), task_state::executing);
  h.mark_finished(t(4));
  EXPECT_EQ(h.mission_state(mission_id{0u}), mission_status::failed);
}

TEST(TaskLifeCycle, CancelMissionFinishingTheExecutingTasks) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());
  (void)g.add_mission(mission_id{1u}, sample());
  start_and_finish(g, t(0));
  g.mark_executing(t(1));
  g.mark_group_executing(t(3));
  const auto changed = g.cancel_mission(mission_id{0u}, executing_policy::finish);
  EXPECT_EQ(changed, tasks({1, 2, 3, 4}));
  EXPECT_EQ(g.state(t(0)), task_state::finished);
  EXPECT_EQ(g.state(t(1)), task_state::finished);
  EXPECT_EQ(g.state(t(2)), task_state::cancelled);
  EXPECT_EQ(g.state(t(3)), task_state::finished);
  EXPECT_EQ(g.state(t(4)), task_state::finished);
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::cancelled);
  EXPECT_EQ(ids(g.unfinished()), tasks({5, 6, 7, 8, 9})) << "the other mission is untouched";
  EXPECT_EQ(g.ready(), tasks({5}));
  EXPECT_TRUE(g.cancel_mission(mission_id{0u}, executing_policy::abort).empty())
      << "a second cancel changes nothing";
  EXPECT_EQ(g.state(t(1)), task_state::finished);
}

TEST(TaskLifeCycle, CancelMissionAbortingTheExecutingTasks) {
  task_graph<> g;
  (void)g.add_mission(mission_id{4u}, sample());
  start_and_finish(g, t(0));
  g.mark_executing(t(1));
  g.mark_subtask_done(t(1), s(3));
  EXPECT_EQ(g.fail(t(3), "no capable agents left"), tasks({3, 4}));
  const auto changed = g.cancel_mission(mission_id{4u}, executing_policy::abort);
  EXPECT_EQ(changed, tasks({1, 2}));
  EXPECT_EQ(g.state(t(0)), task_state::finished);
  EXPECT_EQ(g.state(t(1)), task_state::cancelled);
  EXPECT_EQ(g.state(t(2)), task_state::cancelled);
  EXPECT_EQ(g.state(t(3)), task_state::failed) << "failed tasks stay failed";
  EXPECT_EQ(subs(g.done_subtasks(t(1))), (std::vector<subtask_id>{s(3)}));
  EXPECT_EQ(g.mission_state(mission_id{4u}), mission_status::failed)
      << "it had failed before it was cancelled";
  EXPECT_TRUE(g.unfinished().empty());
  EXPECT_TRUE(g.ready().empty());
}

TEST(TaskLifeCycle, MissionState) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, chain({"a", "b"}));
  (void)g.add_mission(mission_id{1u}, chain({"c"}));
  (void)g.add_mission(mission_id{2u}, mission_poset{});
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::active);
  EXPECT_EQ(g.mission_state(mission_id{2u}), mission_status::finished) << "nothing to do";
  start_and_finish(g, t(0));
  g.mark_executing(t(1));
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::active);
  g.mark_finished(t(1));
  EXPECT_EQ(g.mission_state(mission_id{0u}), mission_status::finished);
  EXPECT_TRUE(g.mission_finished(mission_id{0u}));
  // Cancelled with `finish` when only executing tasks were left: nothing was dropped.
  g.mark_executing(t(2));
  EXPECT_EQ(g.cancel_mission(mission_id{1u}, executing_policy::finish), tasks({2}));
  EXPECT_EQ(g.mission_state(mission_id{1u}), mission_status::finished);
  EXPECT_TRUE(g.mission_finished(mission_id{1u}));
  expect_rejected(g, [&] { (void)g.mission_state(mission_id{9u}); },
                  {"task_graph::mission_state", "unknown mission 9"});
}

TEST(TaskLifeCycle, IllegalTransitionsNameTheTaskAndItsState) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());                    // ids 0..4
  (void)g.add_mission(mission_id{1u}, chain({"q"}));                // id 5
  (void)g.add_mission(mission_id{2u}, chain({""}));                 // id 6, unnamed
  start_and_finish(g, t(0));                                        // del finished
  g.mark_executing(t(1));                                           // surv executing
  (void)g.fail(t(3), "no capable agents left");                     // x, y failed
  (void)g.cancel_mission(mission_id{1u}, executing_policy::abort);  // q cancelled

  expect_rejected(
      g, [&] { g.reopen(t(2)); },
      {"task_graph::reopen: 'cap' (id 2) is pending", "executing task back to pending"});
  expect_rejected(g, [&] { g.reopen(t(0)); }, {"reopen", "'del' (id 0) is finished"});
  expect_rejected(g, [&] { g.reopen(t(3)); }, {"reopen", "'x' (id 3) is failed"});
  expect_rejected(
      g, [&] { (void)g.fail(t(0), "why"); },
      {"task_graph::fail: 'del' (id 0) is finished", "pending or executing task to failed"});
  expect_rejected(g, [&] { (void)g.fail(t(4), "why"); }, {"fail", "'y' (id 4) is failed"});
  expect_rejected(g, [&] { (void)g.fail(t(5), "why"); }, {"fail", "'q' (id 5) is cancelled"});
  expect_rejected(g, [&] { (void)g.fail(t(2), ""); },
                  {"task_graph::fail", "'cap' (id 2)", "reason"});
  expect_rejected(
      g, [&] { g.mark_finished(t(2)); },
      {"task_graph::mark_finished: 'cap' (id 2) is pending", "executing task to finished"});
  expect_rejected(g, [&] { g.mark_finished(t(3)); }, {"mark_finished", "'x' (id 3) is failed"});
  expect_rejected(
      g, [&] { g.mark_executing(t(4)); },
      {"task_graph::mark_executing: 'y' (id 4) is failed", "pending task to executing"});
  expect_rejected(g, [&] { g.mark_executing(t(5)); },
                  {"mark_executing", "'q' (id 5) is cancelled"});
  expect_rejected(g, [&] { g.mark_executing(t(0)); },
                  {"mark_executing", "'del' (id 0) is finished"});
  expect_rejected(
      g, [&] { g.mark_executing(t(2)); },
      {"mark_executing: 'cap' (id 2) is pending", "predecessor 'surv' (id 1)", "is executing"});
  expect_rejected(g, [&] { g.mark_group_executing(t(3)); },
                  {"mark_group_executing", "'x' (id 3) is failed"});
  expect_rejected(g, [&] { g.mark_subtask_done(t(2), s(0)); },
                  {"task_graph::mark_subtask_done: 'cap' (id 2) is pending", "executing"});
  expect_rejected(g, [&] { g.mark_subtask_done(t(0), s(0)); }, {"'del' (id 0) is finished"});
  expect_rejected(g, [&] { g.mark_subtask_done(t(3), s(0)); }, {"'x' (id 3) is failed"});
  expect_rejected(g, [&] { g.mark_subtask_done(t(1), subtask_id::invalid()); },
                  {"mark_subtask_done", "invalid subtask id", "'surv' (id 1)"});
  expect_rejected(g, [&] { g.reopen(t(6)); }, {"reopen: task (id 6) is pending"});
  // Unknown ids, for every operation.
  const std::vector<std::pair<std::string, std::function<void()>>> unknown = {
      {"reopen", [&] { g.reopen(t(99)); }},
      {"fail", [&] { (void)g.fail(t(99), "why"); }},
      {"mark_executing", [&] { g.mark_executing(t(99)); }},
      {"mark_group_executing", [&] { g.mark_group_executing(t(99)); }},
      {"mark_finished", [&] { g.mark_finished(t(99)); }},
      {"mark_subtask_done", [&] { g.mark_subtask_done(t(99), s(0)); }},
  };
  for (const auto& [op, call] : unknown)
    expect_rejected(g, call, {"task_graph::" + op + ": unknown task id 99 (the graph has 7"});
  expect_rejected(g, [&] { g.reopen(task_id::invalid()); }, {"reopen: unknown task id (invalid)"});
  expect_rejected(g, [&] { (void)g.failure_reason(t(99)); }, {"unknown task id 99"});
  expect_rejected(g, [&] { (void)g.done_subtasks(t(99)); }, {"unknown task id 99"});
  expect_rejected(g, [&] { (void)g.pending_together_group(t(99)); }, {"unknown task id 99"});
  expect_rejected(g, [&] { (void)g.cancel_mission(mission_id{7u}, executing_policy::finish); },
                  {"task_graph::cancel_mission: unknown mission 7"});
}

TEST(TaskLifeCycle, ThePendingTasksNeverWaitForAFailedOne) {
  // The invariant behind ready(): after any cascade, no pending task has a failed or
  // cancelled predecessor, nor a failed together partner.
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());
  (void)g.add_mission(mission_id{1u}, sample());
  start_and_finish(g, t(0));
  (void)g.fail(t(1), "no capable agents left");
  (void)g.fail(t(9), "no capable agents left");
  (void)g.cancel_mission(mission_id{1u}, executing_policy::abort);
  for (std::size_t b = 0; b < g.task_count(); ++b) {
    if (g.state(task_id{b}) != task_state::pending) continue;
    for (task_id a : g.predecessors(task_id{b})) {
      EXPECT_NE(g.state(a), task_state::failed);
      EXPECT_NE(g.state(a), task_state::cancelled);
    }
    for (task_id a : g.together_group(task_id{b})) EXPECT_NE(g.state(a), task_state::failed);
  }
  EXPECT_EQ(g.ready(), tasks({3, 4}));
}

TEST(TaskLifeCycle, WorksWithAPayload) {
  struct payload {
    int value = 0;
  };
  task_graph<payload> g;
  (void)g.add_mission(mission_id{0u}, chain({"a", "b"}),
                      [](std::size_t i) { return payload{static_cast<int>(i) + 10}; });
  g.mark_executing(t(0));
  g.reopen(t(0));
  EXPECT_EQ(g.fail(t(0), "no capable agents left"), tasks({0, 1}));
  EXPECT_EQ(g.payload(t(1)).value, 11);
  EXPECT_EQ(g.graph()[1].state, task_state::failed) << "the Boost bundle follows";
}

TEST(TaskLifeCycle, DotColoursEveryState) {
  task_graph<> g;
  (void)g.add_mission(mission_id{0u}, sample());
  (void)g.add_mission(mission_id{1u}, chain({"q"}));
  start_and_finish(g, t(0));
  g.mark_executing(t(1));
  (void)g.fail(t(3), "no \"capable\" agents left");
  (void)g.cancel_mission(mission_id{1u}, executing_policy::abort);
  const std::string dot = g.to_dot();
  EXPECT_NE(dot.find("t0 [label=\"del\\n#0\", fillcolor=palegreen]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("t1 [label=\"surv\\n#1\", fillcolor=gold]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("t2 [label=\"cap\\n#2\", fillcolor=white]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("t3 [label=\"x\\n#3\", fillcolor=salmon, "
                     "tooltip=\"no \\\"capable\\\" agents left\"]"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("t4 [label=\"y\\n#4\", fillcolor=salmon, "
                     "tooltip=\"starts together with failed task 'x' (id 3)\"]"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("t5 [label=\"q\\n#5\", fillcolor=grey]"), std::string::npos) << dot;
}

}  // namespace life_cycle_test
