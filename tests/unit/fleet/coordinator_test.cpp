// The online coordinator end to end on seeded small scenarios (the coordinator drives the
// headless world), checked by the independent run checker (tests/harness): every mission
// completes without failures, same seed gives the same trace, failures keep every invariant,
// and malformed releases change nothing.
#include <gtest/gtest.h>

#include "fixtures.hpp"

namespace fleet_coordinator_test {

using namespace fleet_fixture;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

TEST(Coordinator, CompletesEveryMissionAndKeepsEveryInvariant) {
  int together_runs = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    scenario_options o;
    o.seed = seed;
    o.agents = 18 + static_cast<int>(seed % 3) * 6;
    o.missions = 2 + static_cast<int>(seed % 2);
    o.instances = 1 + static_cast<int>(seed % 2);
    o.together = o.instances == 2;
    together_runs += o.together;
    const run r = run_scenario(o);
    EXPECT_EQ(r.missions_done, r.missions_total) << "seed " << seed << " ended at " << r.end_time;
    EXPECT_EQ(r.tasks_done, r.tasks_total) << "seed " << seed;
    const auto bad = fleet_harness::check_run(r.trace.records, r.facts);
    EXPECT_TRUE(bad.empty()) << "seed " << seed << ":\n" << join(bad);
    EXPECT_GE(r.stats.replans, r.missions_total) << "one replan per release at least";
  }
  EXPECT_GT(together_runs, 0);
}

TEST(Coordinator, SameSeedSameTrace) {
  scenario_options o;
  o.seed = 11;
  o.missions = 3;
  o.instances = 2;
  o.together = true;
  o.alpha = 0.1;
  const run a = run_scenario(o), b = run_scenario(o);
  ASSERT_EQ(a.trace.records.size(), b.trace.records.size());
  for (std::size_t i = 0; i < a.trace.records.size(); ++i) {
    const auto& x = a.trace.records[i];
    const auto& y = b.trace.records[i];
    EXPECT_EQ(x.what, y.what) << i;
    EXPECT_EQ(x.time, y.time) << i;
    EXPECT_EQ(x.task, y.task) << i;
    EXPECT_EQ(x.team, y.team) << i;
    EXPECT_EQ(x.agents, y.agents) << i;
    EXPECT_EQ(x.tasks, y.tasks) << i;
    EXPECT_EQ(x.value, y.value) << i;
    EXPECT_EQ(x.work, y.work) << i;
  }
  ASSERT_EQ(a.world_events.size(), b.world_events.size());
  for (std::size_t i = 0; i < a.world_events.size(); ++i) {
    EXPECT_EQ(a.world_events[i].event, b.world_events[i].event) << i;
    EXPECT_EQ(a.world_event_times[i], b.world_event_times[i]) << i;
  }
}

TEST(Coordinator, FailuresKeepEveryInvariant) {
  int failures = 0, reopened = 0;
  for (unsigned seed = 20; seed < 26; ++seed) {
    scenario_options o;
    o.seed = seed;
    o.agents = 24;
    o.missions = 3;
    o.instances = 1 + static_cast<int>(seed % 2);
    o.together = o.instances == 2;
    o.alpha = 0.25;
    const run r = run_scenario(o);
    for (const auto& t : r.trace.records) failures += t.what == hulk::fleet::trace_record::kind::agent_failed;
    reopened += static_cast<int>(r.stats.reopened);
    const auto bad = fleet_harness::check_run(r.trace.records, r.facts);
    EXPECT_TRUE(bad.empty()) << "seed " << seed << ":\n" << join(bad);
  }
  EXPECT_GT(failures, 5);
  // The seeds must also exercise trigger III: a subteam left short by a failure reopens its task.
  EXPECT_GT(reopened, 0);
}

TEST(Coordinator, MalformedReleasesChangeNothing) {
  coordinator_t co({hulk::agent_id{0u}, hulk::agent_id{1u}});
  hulk::fleet::mission_release<> m;
  m.id = hulk::mission_id{3u};
  m.formula = "F(a & ";  // does not parse
  EXPECT_EQ(co.release(m, 0.0).status, hulk::status::invalid_input);
  m.formula = "G a";  // not co-safe
  EXPECT_EQ(co.release(m, 0.0).status, hulk::status::invalid_input);
  m.formula = "F a & F b";  // b names no task
  hulk::fleet::fleet_task<> a;
  a.name = "a";
  a.subtasks.push_back({1, hulk::action_id{0u}, a.area.center});
  m.tasks = {a};
  const auto r = co.release(m, 0.0);
  EXPECT_EQ(r.status, hulk::status::invalid_input);
  EXPECT_NE(r.message.find("'b'"), std::string::npos) << r.message;
  EXPECT_EQ(co.graph().task_count(), 0u);
  m.formula = "F a";
  ASSERT_EQ(co.release(m, 0.0).status, hulk::status::optimal);
  EXPECT_EQ(co.graph().task_count(), 1u);
  EXPECT_EQ(co.release(m, 0.0).status, hulk::status::invalid_input);  // same mission id
  EXPECT_EQ(co.graph().task_count(), 1u);
  EXPECT_THROW((coordinator_t({hulk::agent_id{0u}, hulk::agent_id{0u}})), hulk::invalid_argument);
}

}  // namespace fleet_coordinator_test
