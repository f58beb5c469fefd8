// Poset extraction on missions with known posets: the paper's template, Dwyer-style
// co-safe patterns, the 8-task mission shaped like the paper's first mission, and the
// anytime controls. Relations are compared by task names.
#include <hulk/core/stop.hpp>
#include <hulk/ltl/automaton.hpp>
#include <hulk/ltl/mission.hpp>
#include <hulk/ltl/parser.hpp>
#include <hulk/ltl/poset.hpp>
#include <hulk/ltl/poset_extraction.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

using hulk::ltl::liu_relation;
using hulk::ltl::parse;
using hulk::ltl::poset;
using name_pairs = std::set<std::pair<std::string, std::string>>;

std::multiset<std::string> tasks(const poset& p) {
  std::multiset<std::string> out;
  for (std::size_t t = 0; t < p.task_count(); ++t) out.insert(p.task_name(t));
  return out;
}
name_pairs before(const poset& p) {
  name_pairs out;
  for (const auto& [a, b] : p.before_pairs()) out.emplace(p.task_name(a), p.task_name(b));
  return out;
}
std::set<std::set<std::string>> together(const poset& p) {
  std::set<std::set<std::string>> out;
  for (const auto& g : p.together_groups()) {
    std::set<std::string> names;
    for (std::size_t t : g) names.insert(p.task_name(t));
    out.insert(names);
  }
  return out;
}
std::size_t task_index(const poset& p, const std::string& name) {
  for (std::size_t t = 0; t < p.task_count(); ++t)
    if (p.task_name(t) == name) return t;
  ADD_FAILURE() << "no task " << name;
  return 0;
}
liu_relation relation(const poset& p, const std::string& a, const std::string& b) {
  return p.relation(p.subtask_of(task_index(p, a)), p.subtask_of(task_index(p, b)));
}

hulk::ltl::poset_result extract(const char* formula, hulk::ltl::poset_options options = {}) {
  return hulk::ltl::extract_posets(parse(formula), options);
}

TEST(Poset, PaperTemplateAsPrinted) {
  // F(del & F surv) & (!cap U surv) never requires cap: the tasks are del and surv.
  const auto r = extract("F(del & F surv) & (!cap U surv)");
  ASSERT_TRUE(hulk::has_solution(r.status)) << r.message;
  const poset& p = r.best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"del", "surv"}));
  EXPECT_EQ(before(p), (name_pairs{{"del", "surv"}}));
  EXPECT_TRUE(p.together_groups().empty());
  // Liu: swapping fails, merging is accepted (F includes now): less-equal only, which
  // HULK promotes to before.
  EXPECT_EQ(relation(p, "del", "surv"), liu_relation::less_equal);
  // cap must stay false while waiting for both (related work 1.10).
  for (const auto& s : p.subtasks()) {
    ASSERT_TRUE(s.self_loop_forbidden.has_value());
    EXPECT_NE(std::find(s.self_loop_forbidden->begin(), s.self_loop_forbidden->end(), "cap"),
              s.self_loop_forbidden->end());
  }
}

TEST(Poset, PaperTemplateWithCapture) {
  const auto r = extract("F(del & F surv) & (!cap U surv) & F cap");
  const poset& p = r.best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"del", "surv", "cap"}));
  EXPECT_EQ(before(p), (name_pairs{{"del", "surv"}, {"surv", "cap"}}));
  EXPECT_TRUE(p.before(task_index(p, "del"), task_index(p, "cap"))) << "transitive";
  EXPECT_EQ(relation(p, "surv", "cap"), liu_relation::less_equal);
  EXPECT_EQ(p.width(), 1u);
  EXPECT_EQ(p.constraint_count(), 2u);
  EXPECT_EQ(r.status, hulk::status::optimal);
}

TEST(Poset, DwyerExistence) {
  const poset p = extract("F a").best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"a"}));
  EXPECT_TRUE(before(p).empty());
}

TEST(Poset, IndependentExistencesRunInParallel) {
  const poset p = extract("F a & F b & F c").best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(before(p).empty());
  EXPECT_EQ(p.width(), 3u);
  // Same answer from the monolithic automaton, where Liu's relations are computed.
  const auto mono = hulk::ltl::extract_posets(hulk::ltl::make_automaton("F a & F b & F c"));
  const poset& q = mono.best();
  EXPECT_TRUE(before(q).empty());
  EXPECT_EQ(relation(q, "a", "b"), liu_relation::none);
}

TEST(Poset, DwyerOrderedVisits) {
  const poset p = extract("F(a & F(b & F c))").best();
  EXPECT_EQ(before(p), (name_pairs{{"a", "b"}, {"b", "c"}}));
}

TEST(Poset, DwyerPrecedence) {
  // a precedes b: b may not happen before a.
  const poset p = extract("(!b U a) & F b").best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"a", "b"}));
  EXPECT_EQ(before(p), (name_pairs{{"a", "b"}}));
  EXPECT_EQ(relation(p, "a", "b"), liu_relation::less_equal);
}

TEST(Poset, StrictOrderIsLessEqualAndOpposed) {
  const poset p = extract("F(a & X F b)").best();
  EXPECT_EQ(before(p), (name_pairs{{"a", "b"}}));
  EXPECT_EQ(relation(p, "a", "b"), liu_relation::less_equal_and_opposed);
}

TEST(Poset, DwyerResponseChain) {
  const poset p = extract("F(a & F b) & F(b & F c)").best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"a", "b", "c"}));
  EXPECT_EQ(before(p), (name_pairs{{"a", "b"}, {"b", "c"}}));
}

TEST(Poset, DwyerAvoidUntil) {
  const poset p = extract("(!a U b) & F a & F c").best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"a", "b", "c"}));
  EXPECT_EQ(before(p), (name_pairs{{"b", "a"}}));
}

TEST(Poset, DisjunctionGivesAlternatives) {
  const auto r = extract("F(a & F b) | F c");
  ASSERT_GE(r.posets.size(), 2u);
  EXPECT_EQ(tasks(r.best()), (std::multiset<std::string>{"c"})) << "fewest tasks first";
  EXPECT_EQ(tasks(r.posets[1]), (std::multiset<std::string>{"a", "b"}));
}

TEST(Poset, ConjunctiveLabelStartsTogether) {
  const poset p = extract("F(a & b)").best();
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"a", "b"}));
  EXPECT_EQ(together(p), (std::set<std::set<std::string>>{{"a", "b"}}));
  EXPECT_TRUE(p.together(0, 1));
  EXPECT_EQ(p.subtask_count(), 1u);
  EXPECT_EQ(p.constraint_count(), 1u);
}

// The paper's first mission has 8 tasks, 8 finish-before-start pairs and 1 start-together
// pair. Built as docs/scenario.md prescribes: two full template instances, the template as
// printed for a third region, and the start-together pair F(del_3 & surv_1).
constexpr const char* first_mission =
    "F(del_1 & F surv_1) & (!cap_1 U surv_1) & F cap_1 & "
    "F(del_2 & F surv_2) & (!cap_2 U surv_2) & F cap_2 & "
    "F(del_3 & F surv_3) & (!cap_3 U surv_3) & F(del_3 & surv_1)";

void expect_first_mission(const poset& p) {
  EXPECT_EQ(tasks(p), (std::multiset<std::string>{"del_1", "surv_1", "cap_1", "del_2", "surv_2",
                                                  "cap_2", "del_3", "surv_3"}));
  EXPECT_EQ(before(p), (name_pairs{{"del_1", "surv_1"},
                                   {"del_1", "del_3"},
                                   {"surv_1", "cap_1"},
                                   {"del_3", "cap_1"},
                                   {"surv_1", "surv_3"},
                                   {"del_3", "surv_3"},
                                   {"del_2", "surv_2"},
                                   {"surv_2", "cap_2"}}));
  EXPECT_EQ(together(p), (std::set<std::set<std::string>>{{"del_3", "surv_1"}}));
}

TEST(Poset, FirstMissionOfThePaper) {
  const auto r = hulk::ltl::extract_posets(parse(first_mission));
  ASSERT_TRUE(hulk::has_solution(r.status)) << r.message;
  const poset& p = r.best();
  EXPECT_EQ(p.task_count(), 8u);
  EXPECT_EQ(p.before_pairs().size(), 8u);
  EXPECT_EQ(p.together_groups().size(), 1u);
  expect_first_mission(p);
  const auto m = hulk::ltl::make_mission_automaton(first_mission);
  EXPECT_EQ(m.part_count(), 2u) << "instance 2 is independent of instances 1 and 3";
}

TEST(Poset, FirstMissionFromTheMonolithicAutomaton) {
  const auto r = hulk::ltl::extract_posets(hulk::ltl::make_automaton(first_mission));
  ASSERT_TRUE(hulk::has_solution(r.status));
  expect_first_mission(r.best());
}

TEST(Poset, NextNeedsStepsWithoutIdling) {
  // With idle steps (tasks take time) X cannot be honoured by any poset.
  const auto idle = extract("a & X b");
  EXPECT_EQ(idle.status, hulk::status::infeasible);
  EXPECT_TRUE(idle.posets.empty());
  EXPECT_THROW((void)idle.best(), hulk::invalid_argument);
  hulk::ltl::poset_options strict;
  strict.idle_steps = false;
  const auto r = extract("a & X b", strict);
  ASSERT_TRUE(hulk::has_solution(r.status));
  EXPECT_EQ(before(r.best()), (name_pairs{{"a", "b"}}));
}

TEST(Poset, ExactCheckRepairsWhatPairwiseTestsMiss) {
  // Every pair of a, b, c may happen together, but not all three first: Liu's swap and
  // pairwise merge tests find no ordering, the exact schedule check adds one.
  const auto r = hulk::ltl::extract_posets(hulk::ltl::make_automaton(
      "F a & F b & F c & ((!a & !b & !c) U ((a | b | c) & !(a & b & c)))"));
  ASSERT_TRUE(hulk::has_solution(r.status));
  EXPECT_GE(r.statistics.orderings_added, 1u);
  EXPECT_EQ(r.best().task_count(), 3u);
  EXPECT_GE(r.best().before_pairs().size(), 1u);
}

TEST(Poset, CheckBudgetFallsBackToTheRunOrder) {
  hulk::ltl::poset_options tiny;
  tiny.max_check_nodes = 1;  // the exact check cannot finish: keep the run's total order
  const auto r = hulk::ltl::extract_posets(hulk::ltl::make_automaton("F a & F b & F c"), tiny);
  ASSERT_TRUE(hulk::has_solution(r.status));
  EXPECT_EQ(r.best().before_pairs().size(), 2u);
  EXPECT_EQ(r.best().width(), 1u);
}

TEST(Poset, PartsNeedIdleSteps) {
  hulk::ltl::poset_options strict;
  strict.idle_steps = false;
  EXPECT_THROW(
      (void)hulk::ltl::extract_posets(hulk::ltl::make_mission_automaton("F a & F b"), strict),
      hulk::invalid_argument);
  // The formula overload uses the monolithic automaton then.
  const auto r = hulk::ltl::extract_posets(parse("F a & F b"), strict);
  EXPECT_EQ(tasks(r.best()), (std::multiset<std::string>{"a", "b"}));
}

TEST(Poset, TrueNeedsNoTask) {
  const auto r = extract("true");
  ASSERT_EQ(r.status, hulk::status::optimal);
  EXPECT_TRUE(r.best().empty());
  EXPECT_EQ(extract("false").status, hulk::status::infeasible);
  EXPECT_EQ(extract("F(a & !a)").status, hulk::status::infeasible);
}

struct counting_observer {
  std::size_t runs = 0;
  std::size_t posets = 0;
  void on_run(const hulk::ltl::run_event&) { ++runs; }
  void on_poset(const hulk::ltl::poset_event&) { ++posets; }
};

TEST(Poset, AnytimeControlsAndObserver) {
  const auto a = hulk::ltl::make_automaton("F(a & F b) | F(c & F d) | F(e & F f)");
  counting_observer obs;
  const auto all = hulk::ltl::extract_posets(a, {}, hulk::never_stop{}, obs);
  EXPECT_EQ(all.status, hulk::status::optimal);
  EXPECT_EQ(all.posets.size(), 3u);
  EXPECT_EQ(obs.posets, 3u);
  EXPECT_EQ(obs.runs, all.statistics.runs);
  hulk::ltl::poset_options two;
  two.max_posets = 2;
  const auto capped = hulk::ltl::extract_posets(a, two);
  EXPECT_EQ(capped.status, hulk::status::feasible);
  EXPECT_EQ(capped.posets.size(), 2u);
  const auto stopped = hulk::ltl::extract_posets(a, {}, hulk::node_limit{1});
  EXPECT_EQ(stopped.status, hulk::status::node_limit);
  EXPECT_EQ(stopped.posets.size(), 1u);
  hulk::ltl::poset_options one_run;
  one_run.max_runs = 1;
  EXPECT_EQ(hulk::ltl::extract_posets(a, one_run).status, hulk::status::node_limit);
}

TEST(Poset, JsonAndDot) {
  const poset p = extract("F(a & b) & F(a & F c)").best();
  const std::string json = hulk::ltl::to_json(p);
  EXPECT_EQ(json.rfind("{\"tasks\":[", 0), 0u);
  EXPECT_NE(json.find("\"before\":"), std::string::npos);
  EXPECT_NE(json.find("\"together\":[["), std::string::npos);
  EXPECT_NE(json.find("\"self_loop_forbidden\":"), std::string::npos);
  EXPECT_NE(json.find("\"less_equal\":"), std::string::npos);
  EXPECT_NE(json.find("\"opposed\":"), std::string::npos);
  EXPECT_EQ(json.back(), '}');
  const std::string dot = hulk::ltl::to_dot(p);
  EXPECT_EQ(dot.rfind("digraph poset {", 0), 0u);
  EXPECT_NE(dot.find("style=dashed"), std::string::npos);
  EXPECT_NE(dot.find("rank=same"), std::string::npos);
}

TEST(Poset, DisjointUnionKeepsPartsApart) {
  const poset a = extract("F(a & F b)").best();
  const poset b = extract("F(c & d)").best();
  const poset u = poset::disjoint_union(a, b);
  EXPECT_EQ(u.task_count(), 4u);
  EXPECT_EQ(before(u), (name_pairs{{"a", "b"}}));
  EXPECT_EQ(together(u), (std::set<std::set<std::string>>{{"c", "d"}}));
  EXPECT_EQ(u.width(), 3u);
}

TEST(Poset, ConstructorRejectsCyclesAndBadSizes) {
  std::vector<hulk::ltl::subtask> units(2);
  units[0].label = {"a"};
  units[1].label = {"b"};
  EXPECT_THROW(poset(units, {0, 1, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}), hulk::graph_error);
  EXPECT_THROW(poset(units, {0, 1}, {0, 0, 0, 0}, {0, 0, 0, 0}), hulk::invalid_argument);
}

}  // namespace
