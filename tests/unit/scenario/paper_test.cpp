// The generator of the paper's experiments (scenario/paper.hpp): fleet split, subtask and
// n_j ranges, regions inside the map, the unknown share, determinism and pinned counts, and
// the missions' formulas: sc-LTL, and posets over exactly the mission's tasks with the
// before/together counts of 2- and 3-instance missions with and without a together pair.
#include <hulk/ltl/nnf.hpp>
#include <hulk/ltl/parser.hpp>
#include <hulk/ltl/poset_extraction.hpp>
#include <hulk/scenario.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace paper_test {

using hulk::task_kind;
using hulk::scenario::generate;
using hulk::scenario::generator_options;
using hulk::scenario::scenario;

/// Many tasks at once: 200 missions of 2 or 3 instances.
scenario many_tasks(std::uint64_t seed) {
  generator_options o;
  o.missions = 200;
  o.seed = seed;
  return generate(o);
}

struct template_stats {
  std::size_t tasks = 0;
  std::size_t unknown = 0;
  std::set<std::size_t> subtask_counts;
  std::set<std::size_t> required;
  std::map<std::string, std::size_t> actions;
};

std::map<std::string, template_stats> stats_by_label(const scenario& s) {
  std::map<std::string, template_stats> out;
  for (const auto& m : s.missions)
    for (const auto& t : m.tasks) {
      template_stats& st = out[t.label];
      ++st.tasks;
      if (t.kind == task_kind::static_unknown) ++st.unknown;
      st.subtask_counts.insert(t.subtasks.size());
      for (const auto& j : t.subtasks) {
        st.required.insert(j.required);
        ++st.actions[j.action];
      }
    }
  return out;
}

std::set<std::size_t> range(std::size_t lo, std::size_t hi) {
  std::set<std::size_t> out;
  for (std::size_t k = lo; k <= hi; ++k) out.insert(k);
  return out;
}

std::set<std::string> task_names(const hulk::ltl::poset& p) {
  std::set<std::string> out;
  for (std::size_t t = 0; t < p.task_count(); ++t) out.insert(p.task_name(t));
  return out;
}

std::set<std::string> task_names(const hulk::scenario::mission& m) {
  std::set<std::string> out;
  for (const auto& t : m.tasks) out.insert(t.name);
  return out;
}

/// The one mission of a one-mission scenario with `instances` instances.
hulk::scenario::mission one_mission(std::size_t instances, double together, std::uint64_t seed) {
  generator_options o;
  o.missions = 1;
  o.min_instances = o.max_instances = instances;
  o.together_probability = together;
  o.seed = seed;
  return generate(o).missions.front();
}

}  // namespace paper_test

using namespace paper_test;

TEST(ScenarioGenerator, FleetKeepsTheTypeRatio) {
  using hulk::scenario::split_fleet;
  const std::vector<double> w = {1.0, 1.5, 1.5};
  EXPECT_EQ(split_fleet(80, w), (std::vector<std::size_t>{20, 30, 30}));
  EXPECT_EQ(split_fleet(120, w), (std::vector<std::size_t>{30, 45, 45}));
  EXPECT_EQ(split_fleet(150, w), (std::vector<std::size_t>{38, 56, 56}));
  EXPECT_EQ(split_fleet(12, w), (std::vector<std::size_t>{3, 5, 4})) << "ties to the earlier type";
  EXPECT_THROW((void)split_fleet(10, {1.0, 0.0}), hulk::invalid_argument);

  const scenario s = generate({});
  ASSERT_EQ(s.fleet.size(), 3u);
  EXPECT_EQ(s.fleet[0].name, "A");
  EXPECT_EQ(s.fleet[0].actions, (std::vector<std::string>{"perception", "delivery"}));
  EXPECT_EQ(s.fleet[1].actions, (std::vector<std::string>{"perception", "grasping"}));
  EXPECT_EQ(s.fleet[2].actions, (std::vector<std::string>{"delivery", "grasping"}));
  for (const auto& t : s.fleet) EXPECT_EQ(t.speed, 1.5);
  EXPECT_EQ(hulk::scenario::counts(s).agents, 80u);
}

TEST(ScenarioGenerator, DefaultsAreThePapersWorld) {
  const scenario s = generate({});
  EXPECT_NO_THROW(hulk::scenario::validate(s));
  EXPECT_EQ(s.missions.size(), 4u);
  EXPECT_EQ(s.world.width, 30.0);
  EXPECT_EQ(s.world.height, 25.0);
  EXPECT_EQ(s.bases.size(), 2u);
  EXPECT_EQ(s.actions, (std::vector<std::string>{"perception", "delivery", "grasping"}));
  EXPECT_EQ(s.base_durations, (std::vector<double>{2.0, 3.0, 4.0}));
  EXPECT_EQ(s.method.horizon, 6u);
  for (const auto& m : s.missions) {
    EXPECT_TRUE(m.tasks.size() == 6 || m.tasks.size() == 9) << m.name;
    EXPECT_TRUE(m.release.has_value()) << "recorded by default";
  }
}

TEST(ScenarioGenerator, SubtaskCountsRequirementsAndActionsFollowTheTaskTable) {
  const auto stats = stats_by_label(many_tasks(7));
  ASSERT_EQ(stats.size(), 3u);
  const template_stats& del = stats.at("delivery");
  const template_stats& surv = stats.at("surveillance");
  const template_stats& cap = stats.at("capture");
  EXPECT_EQ(del.tasks, surv.tasks);
  EXPECT_EQ(del.tasks, cap.tasks);
  EXPECT_GT(del.tasks, 400u);
  // Every value of each range occurs, and none outside it.
  EXPECT_EQ(del.subtask_counts, range(10, 16));
  EXPECT_EQ(surv.subtask_counts, range(12, 18));
  EXPECT_EQ(cap.subtask_counts, range(14, 20));
  EXPECT_EQ(del.required, range(1, 3));
  EXPECT_EQ(surv.required, range(1, 2));
  EXPECT_EQ(cap.required, range(2, 3));
  // Actions: delivery or grasping about half each; perception only for surveillance.
  ASSERT_EQ(del.actions.size(), 2u);
  const double del_share =
      static_cast<double>(del.actions.at("delivery")) /
      static_cast<double>(del.actions.at("delivery") + del.actions.at("grasping"));
  EXPECT_NEAR(del_share, 0.5, 0.03);
  EXPECT_EQ(cap.actions.size(), 2u);
  EXPECT_EQ(surv.actions.size(), 1u);
  EXPECT_EQ(surv.actions.count("perception"), 1u);
  // Unknown with probability 0.5, surveillance only (sd of the share ~0.02).
  EXPECT_EQ(del.unknown, 0u);
  EXPECT_EQ(cap.unknown, 0u);
  const double unknown_share = static_cast<double>(surv.unknown) / static_cast<double>(surv.tasks);
  EXPECT_NEAR(unknown_share, 0.5, 0.07);
}

TEST(ScenarioGenerator, KindsFollowTheLabels) {
  for (const auto& m : many_tasks(3).missions)
    for (const auto& t : m.tasks) {
      const task_kind expected = t.label == "delivery"                 ? task_kind::static_known
                                 : t.label == "capture"                ? task_kind::dynamic_known
                                 : t.kind == task_kind::static_unknown ? task_kind::static_unknown
                                                                       : task_kind::static_known;
      EXPECT_EQ(t.kind, expected) << t.label;
    }
}

TEST(ScenarioGenerator, RegionsLieInsideTheMapWithTheMarginAndSubtasksInsideTheirRegion) {
  const scenario s = many_tasks(11);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const auto& m : s.missions)
    for (const auto& t : m.tasks) {
      EXPECT_EQ(t.radius, 3.0);
      EXPECT_GE(t.center.x(), 4.0);
      EXPECT_LE(t.center.x(), 26.0);
      EXPECT_GE(t.center.y(), 4.0);
      EXPECT_LE(t.center.y(), 21.0);
      min_x = std::min(min_x, t.center.x());
      max_x = std::max(max_x, t.center.x());
      min_y = std::min(min_y, t.center.y());
      max_y = std::max(max_y, t.center.y());
      for (const auto& j : t.subtasks) {
        EXPECT_LE((j.location - t.center).norm(), t.radius);
        // Positions on the 1 cm grid.
        EXPECT_NEAR(j.location.x() * 100.0, std::round(j.location.x() * 100.0), 1e-6);
      }
    }
  // Uniform over the allowed box: its corners are approached.
  EXPECT_LT(min_x, 4.5);
  EXPECT_GT(max_x, 25.5);
  EXPECT_LT(min_y, 4.5);
  EXPECT_GT(max_y, 20.5);
  EXPECT_NO_THROW(hulk::scenario::validate(s));
}

TEST(ScenarioGenerator, TaskTotalsAreExactWhenGiven) {
  generator_options o;
  o.tasks = 30;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    o.seed = seed;
    const scenario s = generate(o);
    EXPECT_EQ(hulk::scenario::counts(s).tasks, 30u);
    std::size_t three = 0;
    for (const auto& m : s.missions) three += m.tasks.size() == 9;
    EXPECT_EQ(three, 2u) << "10 instances over 4 missions of 2 or 3";
  }
  o.tasks = 50;
  EXPECT_THROW((void)generate(o), hulk::invalid_argument) << "not a multiple of 3";
  o.tasks = 21;
  EXPECT_THROW((void)generate(o), hulk::invalid_argument) << "4 missions hold at least 24";
  o.tasks = 39;
  EXPECT_THROW((void)generate(o), hulk::invalid_argument) << "4 missions hold at most 36";
}

TEST(ScenarioGenerator, SameSeedSameScenario) {
  generator_options o;
  o.seed = 42;
  EXPECT_EQ(generate(o), generate(o));
  generator_options other = o;
  other.seed = 43;
  EXPECT_FALSE(generate(o) == generate(other));
}

TEST(ScenarioGenerator, PinnedCounts) {
  // Any change to the order of draws changes these (and the shipped files).
  const auto c = hulk::scenario::counts(generate({}));
  EXPECT_EQ(c.tasks, 24u);
  EXPECT_EQ(c.subtasks, 363u);
  // The seed of examples/scenarios/paper.json.
  generator_options o;
  o.tasks = 30;
  o.seed = 793189;
  const scenario s = generate(o);
  EXPECT_EQ(hulk::scenario::counts(s).tasks, 30u);
  EXPECT_EQ(hulk::scenario::counts(s).subtasks, 492u);
  // Coordinates too: x is drawn before y whatever the compiler's argument order.
  const auto& first = s.missions[0].tasks[0];
  EXPECT_EQ(first.center, Eigen::Vector2d(7.16, 15.23));
  EXPECT_EQ(first.subtasks[0].location, Eigen::Vector2d(6.51, 14.84));
  EXPECT_EQ(first.subtasks[1].location, Eigen::Vector2d(8.21, 12.52));
  EXPECT_EQ(*s.missions[3].release, 96.9);
}

TEST(ScenarioGenerator, NamesAreNumberedInstancesUniqueOverTheScenario) {
  const scenario s = generate({});
  std::set<std::string> names;
  std::size_t instance = 0;
  for (const auto& m : s.missions)
    for (std::size_t k = 0; k < m.tasks.size(); ++k) {
      if (k % 3 == 0) ++instance;
      const std::string i = std::to_string(instance);
      const char* prefix[] = {"del_", "surv_", "cap_"};
      EXPECT_EQ(m.tasks[k].name, prefix[k % 3] + i);
      EXPECT_TRUE(names.insert(m.tasks[k].name).second);
    }
}

TEST(ScenarioGenerator, EveryFormulaIsScLtlOverExactlyItsTasks) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    generator_options o;
    o.seed = seed;
    for (const auto& m : generate(o).missions) {
      const auto f = hulk::ltl::parse(m.formula);
      EXPECT_NO_THROW((void)hulk::ltl::to_sc_ltl(f)) << m.formula;
      const std::set<std::string> props(f.propositions().begin(), f.propositions().end());
      EXPECT_EQ(props, task_names(m)) << m.formula;
    }
  }
}

TEST(ScenarioGenerator, PosetsOfTwoAndThreeInstanceMissions) {
  struct expectation {
    std::size_t instances;
    double together;
    std::size_t before;
    std::size_t groups;
  };
  // Per instance del < surv < cap; a together pair F(del_a & surv_b) (a != b) joins two
  // instances: del_b < {del_a, surv_b} < surv_a, cap_b, i.e. 7 covering pairs for the two.
  const expectation cases[] = {{2, 0.0, 4, 0}, {2, 1.0, 7, 1}, {3, 0.0, 6, 0}, {3, 1.0, 9, 1}};
  for (const expectation& e : cases) {
    const auto m = one_mission(e.instances, e.together, 5);
    EXPECT_EQ(hulk::scenario::has_together_pair(m), e.groups == 1) << m.formula;
    const auto r = hulk::ltl::extract_posets(hulk::ltl::parse(m.formula));
    ASSERT_TRUE(hulk::has_solution(r.status)) << m.formula << ": " << r.message;
    const hulk::ltl::poset& p = r.best();
    EXPECT_EQ(task_names(p), task_names(m)) << m.formula;
    EXPECT_EQ(p.task_count(), 3 * e.instances) << m.formula;
    EXPECT_EQ(p.before_pairs().size(), e.before) << m.formula;
    EXPECT_EQ(p.together_groups().size(), e.groups) << m.formula;
    if (e.groups == 1) {
      const auto& g = p.together_groups().front();
      ASSERT_EQ(g.size(), 2u);
      const std::string a = p.task_name(g[0]), b = p.task_name(g[1]);
      EXPECT_TRUE((a.rfind("del_", 0) == 0 && b.rfind("surv_", 0) == 0) ||
                  (b.rfind("del_", 0) == 0 && a.rfind("surv_", 0) == 0))
          << a << ", " << b;
      EXPECT_NE(a.substr(a.find('_')), b.substr(b.find('_'))) << "two distinct instances";
    }
  }
}

TEST(ScenarioGenerator, TogetherPairsAppearInAboutHalfTheMissions) {
  const scenario s = many_tasks(5);
  std::size_t pairs = 0;
  for (const auto& m : s.missions) pairs += hulk::scenario::has_together_pair(m);
  EXPECT_NEAR(static_cast<double>(pairs) / static_cast<double>(s.missions.size()), 0.5, 0.12);
}

TEST(ScenarioGenerator, RecordedReleasesAreTheDrawnOnes) {
  generator_options o;
  o.seed = 9;
  const scenario recorded = generate(o);
  o.record_releases = false;
  const scenario free = generate(o);
  for (const auto& m : free.missions) EXPECT_FALSE(m.release.has_value());
  const auto times = hulk::scenario::release_times(free);
  ASSERT_EQ(times.size(), recorded.missions.size());
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_EQ(*recorded.missions[k].release, times[k]);
  EXPECT_EQ(times.front(), 0.0);
}

TEST(ScenarioGenerator, BadOptionsThrow) {
  const auto bad = [](auto change) {
    generator_options o;
    change(o);
    return o;
  };
  EXPECT_THROW((void)generate(bad([](generator_options& o) { o.agents = 0; })),
               hulk::invalid_argument);
  EXPECT_THROW((void)generate(bad([](generator_options& o) { o.missions = 0; })),
               hulk::invalid_argument);
  EXPECT_THROW((void)generate(bad([](generator_options& o) { o.min_instances = 4; })),
               hulk::invalid_argument);
  EXPECT_THROW((void)generate(bad([](generator_options& o) { o.type_weights.pop_back(); })),
               hulk::invalid_argument);
  EXPECT_THROW((void)generate(bad([](generator_options& o) { o.delivery.max_subtasks = 5; })),
               hulk::invalid_argument);
  EXPECT_THROW(
      (void)generate(bad([](generator_options& o) { o.capture.unknown_probability = 0.5; })),
      hulk::invalid_argument);
  EXPECT_THROW((void)generate(bad([](generator_options& o) { o.world.width = 7.0; })),
               hulk::invalid_argument);
}
