// The indexed world (sensing bucketed per task, starts and captures driven from the agents'
// current entries) against the brute-force reference of naive_world.hpp, on seeded
// whole-fleet scripts: the same events and the same states, bit for bit, step by step. And
// determinism: a script gives the same trace every time.
#include <gtest/gtest.h>

#include <hulk/sim.hpp>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "fleet_fixtures.hpp"
#include "naive_world.hpp"

namespace world_reference_test {
namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using fleet_fixture::count;
using fleet_fixture::driver;
using fleet_fixture::make_script;

constexpr int case_divisor = HULK_TEST_CASE_DIVISOR;

std::string describe(const sim::world_event& e) {
  std::ostringstream os;
  os << co::to_string(e.event.kind) << " t=" << e.event.time << " agent=" << e.event.agent
     << " subtask=" << e.event.subtask << " task=" << e.task;
  return os.str();
}

// The first difference between the two worlds after a step, or "".
std::string difference(const sim::world<>& w, const naive_world::world& ref,
                       std::span<const sim::world_event> evs) {
  std::ostringstream os;
  if (w.now() != ref.now) return "clock";
  for (std::size_t k = 0; k < std::max(evs.size(), ref.events.size()); ++k) {
    if (k < evs.size() && k < ref.events.size() && evs[k] == ref.events[k]) continue;
    os << "event " << k << ": world " << (k < evs.size() ? describe(evs[k]) : "none")
       << ", reference " << (k < ref.events.size() ? describe(ref.events[k]) : "none");
    return os.str();
  }
  for (std::size_t i = 0; i < ref.agents.size(); ++i) {
    const auto &a = w.agents()[i], &b = ref.agents[i];
    if (a.pos != b.pos || a.alive != b.alive || a.activity != b.activity || a.cursor != b.cursor ||
        a.engaged != b.engaged || a.task != b.task) {
      os << "agent " << i;
      return os.str();
    }
  }
  for (std::size_t j = 0; j < ref.subtasks.size(); ++j) {
    const auto &a = w.subtasks()[j], &b = ref.subtasks[j];
    if (a.phase != b.phase || a.hidden != b.hidden || a.location != b.location ||
        a.participants != b.participants || a.expected_end != b.expected_end) {
      os << "subtask " << j;
      return os.str();
    }
  }
  return "";
}

// Live agents within sensing range of a hidden subtask of a task they do not work for: the
// situations in which sensing by every agent (the world before issue 9) would differ.
std::size_t foreign_sightings(const naive_world::world& ref) {
  std::size_t n = 0;
  for (const auto& s : ref.subtasks) {
    if (!s.hidden) continue;
    for (const auto& a : ref.agents)
      n += a.alive && a.task != s.task && (a.pos - s.location).norm() <= ref.opt.sensing_radius ? 1
                                                                                                : 0;
  }
  return n;
}

TEST(WorldReference, IndexedRulesEqualTheBruteForceReferenceOnSeededFleets) {
  const int seeds = 24 / case_divisor;
  std::size_t detected = 0, started = 0, done = 0, interrupted = 0, failed = 0, idle = 0,
              captured = 0, foreign = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto script = make_script(static_cast<std::uint64_t>(seed));
    sim::world<> w(script.opt.world);
    naive_world::world ref(script.opt.world);
    driver<sim::world<>> dw(w, script);
    driver<naive_world::world> dr(ref, script);
    dw.begin();
    dr.begin();
    for (std::size_t k = 0; k < script.opt.steps; ++k) {
      dw.before_step(k);
      dr.before_step(k);
      foreign += foreign_sightings(ref);
      const auto evs = w.step();
      (void)ref.step();
      const std::string diff = difference(w, ref, evs);
      ASSERT_EQ(diff, "") << "seed " << seed << ", step " << k + 1;
      detected += count(evs, co::event_kind::subtask_detected);
      started += count(evs, co::event_kind::subtask_started);
      done += count(evs, co::event_kind::subtask_done);
      interrupted += count(evs, co::event_kind::subtask_interrupted);
      failed += count(evs, co::event_kind::agent_failed);
      idle += count(evs, co::event_kind::agent_idle);
      for (const auto& e : evs)
        captured +=
            e.event.kind == co::event_kind::subtask_done && w.subtask(e.event.subtask).moving ? 1
                                                                                              : 0;
    }
  }
  // The scripts exercise every rule, and foreign agents came within range of hidden subtasks.
  EXPECT_GT(detected, 20u);
  EXPECT_GT(started, 40u);
  EXPECT_GT(done, 30u);
  EXPECT_GT(captured, 5u);
  EXPECT_GT(interrupted, 0u);
  EXPECT_GT(failed, 10u);
  EXPECT_GT(idle, 20u);
  EXPECT_GT(foreign, 0u);
}

TEST(WorldReference, SameScriptSameTraceBitForBit) {
  const auto a = fleet_fixture::trace_of(make_script(6));
  const auto b = fleet_fixture::trace_of(make_script(6));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k], b[k]) << k;
    // Bit for bit: equal doubles could still differ in sign of zero.
    ASSERT_EQ(std::memcmp(&a[k].event.time, &b[k].event.time, sizeof(double)), 0) << k;
  }
  // The trace holds every kind of whole-fleet event.
  for (auto kind : {co::event_kind::subtask_detected, co::event_kind::subtask_started,
                    co::event_kind::subtask_done, co::event_kind::agent_failed,
                    co::event_kind::targets_moved, co::event_kind::goal_reached})
    EXPECT_GT(count(a, kind), 0u) << co::to_string(kind);
  // Another seed is another run.
  EXPECT_NE(a, fleet_fixture::trace_of(make_script(7)));
}

}  // namespace
}  // namespace world_reference_test
