// The world moves agents by the navigation model (rule 3 of world.hpp), keeps the user's
// agent objects for the strategies, reports unreachable goals, and treats entry times as
// not-before times (no visit completes and no capture counts before them).
#include <gtest/gtest.h>

#include <hulk/sim.hpp>

#include <cmath>
#include <vector>

#include "../coordinate/navigation_fixtures.hpp"

namespace sim_navigation_test {
namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using nav_fixture::kind;
using nav_fixture::roadmap;
using nav_fixture::robot;
using nav_fixture::truth;
using nav_fixture::vec;
using robot_world = sim::world<hulk::saturating_duration, 2, roadmap, robot>;
using visit = co::plan_entry<2>;

std::size_t events_of(std::span<const sim::world_event> evs, co::event_kind k) {
  std::size_t n = 0;
  for (const auto& e : evs) n += e.event.kind == k ? 1 : 0;
  return n;
}

// First step (count) at which the agent reports its visit goal reached.
template <class World>
int steps_to_reach(World& w, hulk::agent_id a, int max_steps) {
  for (int k = 1; k <= max_steps; ++k)
    if (events_of(w.step(), co::event_kind::goal_reached) > 0) return k;
  (void)a;
  return -1;
}

// A ground robot drives 7 m of streets for a 5 m straight segment: it arrives after
// 7 / 1.5 s, at the first step at or after that, and on the way it stays on the segment,
// its progress proportional to time; an aerial robot flies the 5 m at 1.5 m/s.
TEST(WorldNavigation, MovesEachRobotAtItsModelsPace) {
  robot_world w;
  const robot ground{.type = kind::ground, .at = vec(0, 0), .caps = {hulk::action_id{1u}}};
  const robot aerial{.type = kind::aerial, .at = vec(0, 0), .caps = {hulk::action_id{1u}}};
  const hulk::agent_id g = w.add_agent(ground), f = w.add_agent(aerial);
  const double tg = truth(ground, vec(0, 0), vec(3, 4)), tf = truth(aerial, vec(0, 0), vec(3, 4));
  ASSERT_NEAR(tg, 7.0 / 1.5, 1e-12);
  w.set_plan(g, {visit{.time = 0.0, .goal = vec(3, 4)}});
  w.set_plan(f, {visit{.time = 0.0, .goal = vec(3, 4)}});
  int reached_g = -1, reached_f = -1;
  for (int k = 1; k <= 60; ++k) {
    const auto evs = w.step();
    for (const auto& e : evs)
      if (e.event.kind == co::event_kind::goal_reached)
        (e.event.agent == g ? reached_g : reached_f) = k;
    const double t = 0.1 * k;
    const vec pg = w.agent(g).pos;
    EXPECT_NEAR(pg.norm(), 5.0 * std::min(1.0, t / tg), 1e-9) << "step " << k;
    EXPECT_NEAR(pg.x() * 4.0 - pg.y() * 3.0, 0.0, 1e-9) << "on the segment";
    EXPECT_NEAR(w.agent(f).pos.norm(), 5.0 * std::min(1.0, t / tf), 1e-9) << "step " << k;
  }
  EXPECT_EQ(reached_g, static_cast<int>(std::ceil(tg / 0.1 - 1e-9)));  // 47
  EXPECT_EQ(reached_f, static_cast<int>(std::ceil(tf / 0.1 - 1e-9)));  // 34
}

// A speed-only model that is not straight-line (a detour factor), with no user agent type.
struct detour {
  double factor = 1.5;
  template <class A, class B>
  hulk::duration travel_time(const Eigen::MatrixBase<A>& from, const Eigen::MatrixBase<B>& to,
                             double speed) const {
    return factor * (to - from).norm() / speed;
  }
};

TEST(WorldNavigation, ASpeedOnlyModelSetsThePaceToo) {
  sim::world<hulk::saturating_duration, 2, detour> w({}, detour{2.0});
  const hulk::agent_id a = w.add_agent(vec(0, 0), 1.0, {hulk::action_id{1u}});
  w.set_plan(a, {visit{.time = 0.0, .goal = vec(0, 3)}});
  EXPECT_EQ(steps_to_reach(w, a, 100), 60) << "2 * 3 m / 1 m/s = 6 s";
}

// A goal keeps moving (a target): each step starts a new leg toward where it is now.
TEST(WorldNavigation, FollowsAMovingTargetAtTheModelsPace) {
  robot_world w({.target_speed = 0.2, .seed = 3});
  hulk::task_spec<2> t;
  t.kind = hulk::task_kind::dynamic_known;
  t.area.center = vec(10, 10);
  t.subtasks = {{.required = 1, .action = hulk::action_id{1u}, .location = vec(10, 10)}};
  (void)w.add_task(t, hulk::saturating_duration({1.0, 1.0}));
  const robot r{.type = kind::ground, .at = vec(4, 6), .caps = {hulk::action_id{1u}}};
  const hulk::agent_id a = w.add_agent(r);
  w.set_plan(a, {visit{.time = 0.0,
                       .goal = vec(10, 10),
                       .action = hulk::action_id{1u},
                       .subtask = hulk::subtask_id{0u}}});
  for (int k = 0; k < 20; ++k) {
    const vec before = w.agent(a).pos;
    const vec target = w.subtask(hulk::subtask_id{0u}).location;
    (void)w.step();
    const vec moved_to = w.subtask(hulk::subtask_id{0u}).location;
    if (w.subtask(hulk::subtask_id{0u}).phase != co::subtask_phase::pending) break;
    // Along the segment to the target's new place, covering dt / T_nav of it.
    const double T = truth(r, before, moved_to);
    const vec expected = before + std::min(1.0, 0.1 / T) * (moved_to - before);
    EXPECT_NEAR((w.agent(a).pos - expected).norm(), 0.0, 1e-9) << "step " << k;
    (void)target;
  }
}

TEST(WorldNavigation, AnUnreachableGoalLeavesTheRobotWhereItIsAndIsReportedOnce) {
  robot_world w({}, roadmap{.river_x = 5.0});
  const robot r{.type = kind::ground, .at = vec(2, 2), .caps = {hulk::action_id{1u}}};
  const hulk::agent_id a = w.add_agent(r);
  w.set_plan(a, {visit{.time = 0.0, .goal = vec(8, 2)}});  // across the river
  std::size_t reported = 0;
  for (int k = 0; k < 50; ++k) {
    const auto evs = w.step();
    reported += events_of(evs, co::event_kind::goal_unreachable);
    for (const auto& e : evs)
      if (e.event.kind == co::event_kind::goal_unreachable) {
        EXPECT_EQ(e.event.agent, a);
      }
  }
  EXPECT_EQ(reported, 1u);
  EXPECT_EQ(w.agent(a).pos, vec(2, 2));
  EXPECT_EQ(w.agent(a).activity, co::agent_activity::waiting);
  w.set_plan(a, {visit{.time = 0.0, .goal = vec(2, 3.5)}});  // this side: 1 s away
  EXPECT_EQ(steps_to_reach(w, a, 20), 10);
}

TEST(WorldNavigation, ViewsCarryTheRobotsTheModelAndTheNotBeforeStart) {
  robot_world w({}, roadmap{.river_x = 7.0});
  hulk::task_spec<2> t;
  t.area.center = vec(10, 10);
  const auto task = w.add_task(t, hulk::saturating_duration({1.0, 1.0}));
  std::vector<hulk::agent_id> team;
  for (int i = 0; i < 3; ++i) team.push_back(w.add_agent(robot{.at = vec(i, 0), .serial = 40 + i}));
  EXPECT_EQ(w.user_agent(team[1]).serial, 41);
  sim::problem_buffers<2, robot> buf;
  const auto p = w.view(task, team, buf, 12.5);
  EXPECT_EQ(p.not_before, 12.5);
  EXPECT_EQ(p.nav, &w.navigation());
  EXPECT_EQ(p.nav->river_x, 7.0);
  ASSERT_EQ(p.agents.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(p.agents[i].data, &w.user_agent(team[i]));
    EXPECT_EQ(p.agents[i].data->serial, 40 + static_cast<int>(i));
  }
  EXPECT_EQ(w.view(task, team, buf).not_before, -hulk::infinity) << "no constraint by default";
}

// Entry times are not-before times: a robot on its visit goal waits for the entry's time.
TEST(WorldNavigation, AVisitDoesNotCompleteBeforeItsEntryTime) {
  sim::world<> w;
  const hulk::agent_id a = w.add_agent(vec(0, 0), 1.5, {hulk::action_id{1u}});
  w.set_plan(a, {visit{.time = 5.0, .goal = vec(1.5, 0)}});  // there after 1 s
  int reached = -1;
  for (int k = 1; k <= 60; ++k) {
    if (events_of(w.step(), co::event_kind::goal_reached) > 0) reached = k;
    if (k == 20) {
      EXPECT_EQ(w.agent(a).pos, vec(1.5, 0));
      EXPECT_EQ(w.agent(a).activity, co::agent_activity::waiting);
    }
  }
  EXPECT_EQ(reached, 50);
}

TEST(WorldNavigation, ACaptureDoesNotCountBeforeTheEntryTime) {
  sim::world<> w({.target_speed = 0.0});
  hulk::task_spec<2> t;
  t.kind = hulk::task_kind::dynamic_known;
  t.area.center = vec(10, 10);
  t.subtasks = {{.required = 2, .action = hulk::action_id{2u}, .location = vec(10, 10)}};
  (void)w.add_task(t, hulk::saturating_duration({1.0, 1.0, 1.0}));
  const hulk::subtask_id s{0u};
  for (int i = 0; i < 2; ++i) {
    const hulk::agent_id a = w.add_agent(vec(10, 9.6 + 0.8 * i), 1.5, {hulk::action_id{2u}});
    w.set_plan(
        a, {visit{.time = 2.0, .goal = vec(10, 10), .action = hulk::action_id{2u}, .subtask = s}});
  }
  int started = -1, done = -1;
  for (int k = 1; k <= 40; ++k) {
    const auto evs = w.step();
    if (events_of(evs, co::event_kind::subtask_started)) started = k;
    if (events_of(evs, co::event_kind::subtask_done)) done = k;
  }
  EXPECT_EQ(started, 20) << "within the radius from the start, but not before t = 2";
  EXPECT_EQ(done, 30);
}

}  // namespace
}  // namespace sim_navigation_test
