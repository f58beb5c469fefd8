// The headless world: motion, sensing, execution, capture, failures, determinism.
#include <gtest/gtest.h>

#include <hulk/sim.hpp>

#include <cmath>
#include <vector>

namespace {
using hulk::action_id;
using hulk::agent_id;
using hulk::subtask_id;
using hulk::task_id;
using vec = Eigen::Vector2d;
namespace co = hulk::coordinate;
using world = hulk::sim::world<hulk::saturating_duration, 2>;
using entry = co::plan_entry<2>;

const action_id perception{0u}, delivery{1u}, grasping{2u};
const hulk::saturating_duration eta{{2.0, 3.0, 4.0}};

hulk::task_spec<2> disc_task(hulk::task_kind kind, std::vector<hulk::subtask_spec<2>> subs) {
  // Constructed, not assigned: g++ 12 warns falsely (-Wrestrict) on assigning the literal.
  hulk::task_spec<2> t{.name = "t"};
  t.area.center = vec(10, 10);
  t.area.radius = 3.0;
  t.kind = kind;
  t.subtasks = std::move(subs);
  return t;
}

std::size_t count(std::span<const hulk::sim::world_event> evs, co::event_kind k) {
  std::size_t n = 0;
  for (const auto& e : evs) n += e.event.kind == k ? 1 : 0;
  return n;
}

TEST(World, AgentMovesAtMaxSpeedAndStopsOnItsGoal) {
  world w;
  const agent_id a = w.add_agent(vec(0, 0), 1.5, {delivery});
  w.set_plan(a, {entry{.time = 0.0, .goal = vec(3, 4)}});  // 5 m: 34 steps of 0.15 m
  int reached_at = -1;
  for (int k = 1; k <= 40; ++k) {
    const auto evs = w.step();
    const double expected = std::min(5.0, 0.15 * k);
    EXPECT_NEAR(w.agent(a).pos.norm(), expected, 1e-9) << "step " << k;
    if (count(evs, co::event_kind::goal_reached) > 0) {
      EXPECT_EQ(reached_at, -1);
      reached_at = k;
      EXPECT_EQ(count(evs, co::event_kind::agent_idle), 1u);
    }
  }
  EXPECT_EQ(reached_at, 34);
  EXPECT_EQ(w.agent(a).activity, co::agent_activity::idle);
  EXPECT_NEAR(w.now(), 4.0, 1e-9);
}

TEST(World, StaticSubtaskStartsWhenTheWholeTeamIsThereAndTakesEta) {
  world w;
  const task_id t =
      w.add_task(disc_task(hulk::task_kind::static_known,
                           {{.required = 2, .action = delivery, .location = vec(10, 10)}}),
                 eta);
  const agent_id a = w.add_agent(vec(10, 10), 1.5, {delivery});
  const agent_id b = w.add_agent(vec(10, 11.5), 1.5, {delivery});  // 10 steps away
  const agent_id c = w.add_agent(vec(10, 7.0), 1.5, {delivery});   // 20 steps away
  const subtask_id s{0u};
  for (agent_id x : {a, b, c})
    w.set_plan(x, {entry{.time = 0.0, .goal = vec(10, 10), .action = delivery, .subtask = s}});
  int started = -1, done = -1;
  for (int k = 1; k <= 80; ++k) {
    const auto evs = w.step();
    if (count(evs, co::event_kind::subtask_started)) started = k;
    if (count(evs, co::event_kind::subtask_done)) done = k;
    if (k == 15) {  // a and b wait for c, which is still on its way
      EXPECT_EQ(w.agent(a).activity, co::agent_activity::waiting);
      EXPECT_EQ(w.agent(c).activity, co::agent_activity::travelling);
    }
  }
  EXPECT_EQ(started, 20);
  // eta(k = 3) = 3 * (0.5 + 0.5 * 2 / 3) = 2.5 s = 25 steps
  EXPECT_EQ(done, 45);
  EXPECT_EQ(w.subtask(s).phase, co::subtask_phase::done);
  EXPECT_TRUE(w.task_done(t));
  EXPECT_EQ(w.agent(c).activity, co::agent_activity::idle);
}

TEST(World, WaitsForThePlannedStartTimeAndIgnoresIncapableAgents) {
  world w;
  (void)w.add_task(disc_task(hulk::task_kind::static_known,
                             {{.required = 2, .action = grasping, .location = vec(10, 10)}}),
                   eta);
  const agent_id a = w.add_agent(vec(10, 10), 1.5, {grasping});
  const agent_id b = w.add_agent(vec(10, 10), 1.5, {delivery});  // cannot grasp
  const subtask_id s{0u};
  for (agent_id x : {a, b})
    w.set_plan(x, {entry{.time = 1.0, .goal = vec(10, 10), .action = grasping, .subtask = s}});
  for (int k = 0; k < 30; ++k) (void)w.step();
  EXPECT_EQ(w.subtask(s).phase, co::subtask_phase::pending) << "only one capable agent";
  const agent_id c = w.add_agent(vec(10, 10), 1.5, {grasping});
  w.set_plan(c, {entry{.time = 5.0, .goal = vec(10, 10), .action = grasping, .subtask = s}});
  int started = -1;
  for (int k = 0; k < 30; ++k)
    if (count(w.step(), co::event_kind::subtask_started)) started = static_cast<int>(w.steps());
  EXPECT_EQ(started, 50) << "waits for c's planned start at t = 5";
  EXPECT_EQ(w.subtask(s).participants.size(), 2u);
}

TEST(World, HiddenSubtasksAreDetectedWithinTheSensingRadius) {
  world w;
  const task_id t =
      w.add_task(disc_task(hulk::task_kind::static_unknown,
                           {{.required = 1, .action = perception, .location = vec(12, 10)}}),
                 eta);
  hulk::sim::problem_buffers<2> buf;
  const agent_id a = w.add_agent(vec(6, 10), 1.5, {perception});
  w.assign(a, t);  // only the task's own agents sense for it
  const std::vector<agent_id> team{a};
  EXPECT_TRUE(w.view(t, team, buf).subtasks.empty());
  w.set_plan(a, {entry{.time = 0.0, .goal = vec(14, 10)}});
  int detected = -1;
  for (int k = 1; k <= 40; ++k)
    if (count(w.step(), co::event_kind::subtask_detected)) detected = k;
  // distance 2 m is reached after (12 - 2 - 6) / 0.15 = 26.67 -> step 27
  EXPECT_EQ(detected, 27);
  const auto p = w.view(t, team, buf);
  ASSERT_EQ(p.subtasks.size(), 1u);
  EXPECT_EQ(p.subtasks[0].id, subtask_id{0u});
  EXPECT_FALSE(w.task_done(t));
}

TEST(World, TargetsRandomWalkInsideTheirDiscAtTheirSpeed) {
  std::vector<hulk::subtask_spec<2>> subs;
  for (int j = 0; j < 6; ++j)
    subs.push_back({.required = 2, .action = grasping, .location = vec(10 + 0.4 * j, 10)});
  auto run = [&](std::uint64_t seed) {
    world w({.seed = seed});
    (void)w.add_task(disc_task(hulk::task_kind::dynamic_known, subs), eta);
    std::vector<vec> trace;
    for (int k = 0; k < 2000; ++k) {
      std::vector<vec> before;
      for (const auto& s : w.subtasks()) before.push_back(s.location);
      (void)w.step();
      for (std::size_t j = 0; j < before.size(); ++j) {
        const auto& s = w.subtasks()[j];
        EXPECT_LE((s.location - vec(10, 10)).norm(), 3.0 + 1e-12);
        const double moved = (s.location - before[j]).norm();
        EXPECT_TRUE(std::abs(moved - 0.05) < 1e-9 || moved == 0.0) << moved;
      }
    }
    for (const auto& s : w.subtasks()) trace.push_back(s.location);
    return trace;
  };
  const auto a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(World, CaptureNeedsEnoughCapableAgentsForTheDwellTime) {
  world w({.target_speed = 0.0});
  const task_id t =
      w.add_task(disc_task(hulk::task_kind::dynamic_known,
                           {{.required = 2, .action = grasping, .location = vec(10, 10)}}),
                 eta);
  const subtask_id s{0u};
  const agent_id a = w.add_agent(vec(10, 9.5), 1.5, {grasping});
  const agent_id b = w.add_agent(vec(10, 5), 1.5, {delivery});  // not capable
  for (agent_id x : {a, b})
    w.set_plan(x, {entry{.time = 0.0, .goal = vec(10, 10), .action = grasping, .subtask = s}});
  for (int k = 0; k < 50; ++k) (void)w.step();
  EXPECT_EQ(w.subtask(s).phase, co::subtask_phase::pending);
  const agent_id c = w.add_agent(vec(10, 8.5), 1.5, {grasping});  // 0.5 m out of range
  w.set_plan(c, {entry{.time = 0.0, .goal = vec(10, 10), .action = grasping, .subtask = s}});
  int started = -1, done = -1;
  for (int k = 1; k <= 30; ++k) {
    const auto evs = w.step();
    if (count(evs, co::event_kind::subtask_started)) started = k;
    if (count(evs, co::event_kind::subtask_done)) done = k;
  }
  EXPECT_EQ(started, 4);  // within 1 m after 0.5 / 0.15 -> 4 steps
  EXPECT_EQ(done, 14);    // held for 1 s
  EXPECT_TRUE(w.task_done(t));
}

TEST(World, FailureStopsTheAgentAndInterruptsAStartedSubtask) {
  world w;
  (void)w.add_task(disc_task(hulk::task_kind::static_known,
                             {{.required = 2, .action = delivery, .location = vec(10, 10)}}),
                   eta);
  const subtask_id s{0u};
  const agent_id a = w.add_agent(vec(10, 10), 1.5, {delivery});
  const agent_id b = w.add_agent(vec(10, 10), 1.5, {delivery});
  for (agent_id x : {a, b})
    w.set_plan(x, {entry{.time = 0.0, .goal = vec(10, 10), .action = delivery, .subtask = s}});
  (void)w.step();
  ASSERT_EQ(w.subtask(s).phase, co::subtask_phase::in_progress);
  w.schedule_failure(b, 1.0);
  std::size_t failed = 0, interrupted = 0;
  for (int k = 0; k < 12; ++k) {
    const auto evs = w.step();
    failed += count(evs, co::event_kind::agent_failed);
    interrupted += count(evs, co::event_kind::subtask_interrupted);
  }
  EXPECT_EQ(failed, 1u);
  EXPECT_EQ(interrupted, 1u);
  EXPECT_FALSE(w.agent(b).alive);
  EXPECT_EQ(w.agent(b).activity, co::agent_activity::failed);
  EXPECT_EQ(w.subtask(s).phase, co::subtask_phase::pending);
  EXPECT_EQ(w.agent(a).activity, co::agent_activity::waiting);
}

TEST(World, EntriesOfDoneSubtasksAreSkipped) {
  world w;
  (void)w.add_task(disc_task(hulk::task_kind::static_known,
                             {{.required = 1, .action = delivery, .location = vec(10, 10)},
                              {.required = 1, .action = delivery, .location = vec(11, 10)}}),
                   eta);
  const agent_id a = w.add_agent(vec(10, 10), 1.5, {delivery});
  w.set_plan(
      a, {entry{.time = 0.0, .goal = vec(10, 10), .action = delivery, .subtask = subtask_id{0u}}});
  for (int k = 0; k < 40; ++k) (void)w.step();
  ASSERT_EQ(w.subtask(subtask_id{0u}).phase, co::subtask_phase::done);
  w.set_plan(
      a, {entry{.time = 0.0, .goal = vec(10, 10), .action = delivery, .subtask = subtask_id{0u}},
          entry{.time = 0.0, .goal = vec(11, 10), .action = delivery, .subtask = subtask_id{1u}}});
  EXPECT_EQ(w.agent(a).cursor, 1u);
  EXPECT_EQ(w.agent(a).activity, co::agent_activity::travelling);
}

TEST(World, RejectsMalformedInput) {
  world w;
  EXPECT_THROW(
      (void)w.add_task(disc_task(hulk::task_kind::static_known,
                                 {{.required = 1, .action = delivery, .location = vec(20, 10)}}),
                       eta),
      hulk::invalid_argument);
  EXPECT_THROW((void)w.add_agent(vec(0, 0), 0.0, {delivery}), hulk::invalid_argument);
  const agent_id a = w.add_agent(vec(0, 0), 1.5, {delivery});
  EXPECT_THROW(w.set_plan(a, {entry{.subtask = subtask_id{7u}}}), hulk::invalid_argument);
  EXPECT_THROW(w.set_plan(agent_id{9u}, {}), hulk::invalid_argument);
  EXPECT_THROW((world({.dt = 0.0})), hulk::invalid_argument);
}

TEST(World, DrawFailuresIsSeededAndRespectsTheHorizon) {
  const auto a = hulk::sim::draw_failures(1000, 0.1, 300.0, 5);
  const auto b = hulk::sim::draw_failures(1000, 0.1, 300.0, 5);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].agent, b[k].agent);
    EXPECT_EQ(a[k].time, b[k].time);
    EXPECT_GE(a[k].time, 0.0);
    EXPECT_LT(a[k].time, 300.0);
  }
  EXPECT_GT(a.size(), 60u);  // about 100 expected
  EXPECT_LT(a.size(), 140u);
  EXPECT_TRUE(hulk::sim::draw_failures(100, 0.0, 300.0, 5).empty());
}

// A duration function without a default constructor, and a user task type read through
// task_traits.
struct fixed_duration {
  explicit fixed_duration(double seconds) : d(seconds) {}
  double operator()(std::size_t n, std::size_t, std::size_t k) const {
    return k < n ? hulk::infinity : d;
  }
  double d;
};
struct my_task {
  Eigen::Vector2d c{10, 10};
  Eigen::Vector2d center() const { return c; }
  double radius() const { return 2.0; }
  hulk::task_kind kind = hulk::task_kind::static_known;
  std::vector<hulk::subtask_spec<2>> subtasks{
      {.required = 1, .action = delivery, .location = vec(10, 11)}};
};
static_assert(hulk::Task<my_task>);

TEST(World, TakesAnyTaskAndDurationFunction) {
  hulk::sim::world<fixed_duration, 2> w;
  const task_id t = w.add_task(my_task{}, fixed_duration(0.5));
  EXPECT_EQ(w.task(t).area.radius, 2.0);
  ASSERT_EQ(w.subtasks().size(), 1u);
  const agent_id a = w.add_agent(vec(10, 11), 1.5, {delivery});
  w.set_plan(
      a, {entry{.time = 0.0, .goal = vec(10, 11), .action = delivery, .subtask = subtask_id{0u}}});
  for (int k = 0; k < 6; ++k) (void)w.step();
  EXPECT_EQ(w.subtask(subtask_id{0u}).phase, co::subtask_phase::done);
  EXPECT_NEAR(w.subtask(subtask_id{0u}).done_at, 0.6, 1e-9);  // started at 0.1, 0.5 s
}

}  // namespace
