// An invariant checker over whole coordinator runs, written from the paper's rules and the
// trace alone (it never reads the coordinator's own bookkeeping):
//  - capacity: the crew that starts a task covers its requirement (eq. 7 per action, a
//    member counting for every action it can perform);
//  - ordering: a task starts only after every finish-before-start predecessor of its
//    mission's poset finished; the tasks of a start-together group start at one time;
//  - non-preemption: an agent is in at most one crew at a time, and a task is not started
//    again until it was reopened (never after it finished);
//  - no failed agent is planned: after its failure an agent is in no crew, no new team and
//    no local plan;
//  - acceptance: each finished mission's start order (one letter per unit, a task or a group
//    started together) is accepted by an automaton built here from its formula;
//  - completeness of the record: a mission reported done has every task finished.
// Violations are returned as sentences (empty: the run is valid).
#pragma once

#include <hulk/fleet/types.hpp>
#include <hulk/ltl/mission.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fleet_harness {

struct task_facts {
  std::string proposition;
  hulk::capacity_vector requirement;
};

struct run_facts {
  std::map<hulk::agent_id, hulk::capability_set> agents;
  std::map<hulk::task_id, task_facts> tasks;  ///< Every task released
  std::size_t num_actions = 3;
};

inline std::string id(hulk::task_id t) { return std::to_string(t.value()); }
inline std::string id(hulk::agent_id a) { return std::to_string(a.value()); }

inline std::vector<std::string> check_run(const std::vector<hulk::fleet::trace_record>& trace, const run_facts& facts) {
  using kind = hulk::fleet::trace_record::kind;
  std::vector<std::string> bad;
  auto complain = [&](const std::string& s) {
    if (bad.size() < 50) bad.push_back(s);
  };
  struct mission_info {
    std::string formula;
    std::vector<hulk::task_id> tasks;
    std::vector<std::pair<hulk::task_id, hulk::task_id>> before;
    std::vector<std::vector<hulk::task_id>> together;
  };
  std::map<hulk::mission_id, mission_info> missions;
  std::map<hulk::task_id, hulk::mission_id> mission_of;
  std::map<hulk::task_id, double> started, finished;
  // A together group meets at its members' first start: a member reopened later (its
  // strategy reported infeasible) is redone alone, as the coordinator documents.
  std::map<hulk::task_id, double> first_started;
  std::map<hulk::task_id, std::vector<hulk::agent_id>> crew_of;  // executing tasks
  std::map<hulk::agent_id, hulk::task_id> busy;                    // agent -> task it executes
  std::map<hulk::agent_id, double> failed_at;
  double last = -1e300;
  for (const auto& r : trace) {
    if (r.time + 1e-9 < last && r.what != kind::task_started)
      complain("trace time goes back at a " + std::string(hulk::fleet::to_string(r.what)) + " record");
    if (r.what != kind::task_started) last = std::max(last, r.time);
    switch (r.what) {
      case kind::mission_released: {
        mission_info m{r.text, r.tasks, r.before, r.together};
        for (auto t : r.tasks) mission_of[t] = r.mission;
        missions[r.mission] = std::move(m);
        break;
      }
      case kind::agent_failed:
        for (auto a : r.agents) failed_at.emplace(a, r.time);
        break;
      case kind::team_formed:
        for (auto a : r.agents)
          if (failed_at.count(a) != 0) complain("failed agent " + id(a) + " is a member of a new team");
        break;
      case kind::local_plan:
        for (auto a : r.agents) {
          if (failed_at.count(a) != 0 && failed_at[a] < r.time - 1e-9)
            complain("failed agent " + id(a) + " got a local plan at t=" + std::to_string(r.time));
          const auto b = busy.find(a);
          if (b != busy.end() && b->second != r.task)
            complain("agent " + id(a) + " got a plan for task " + id(r.task) + " while executing task " + id(b->second));
        }
        break;
      case kind::task_started: {
        if (crew_of.count(r.task) != 0) complain("task " + id(r.task) + " started twice without ending");
        if (finished.count(r.task) != 0) complain("task " + id(r.task) + " started again after it finished");
        // Capacity: the crew covers the requirement.
        const auto f = facts.tasks.find(r.task);
        if (f == facts.tasks.end()) {
          complain("task " + id(r.task) + " started but was never released");
          break;
        }
        hulk::capacity_vector have;
        for (auto a : r.agents) {
          if (failed_at.count(a) != 0) complain("failed agent " + id(a) + " is in the crew of task " + id(r.task));
          const auto b = busy.find(a);
          if (b != busy.end()) complain("agent " + id(a) + " starts task " + id(r.task) + " while executing task " + id(b->second));
          busy[a] = r.task;
          const auto caps = facts.agents.at(a);
          for (std::size_t q = 0; q < facts.num_actions; ++q) have[q] += caps.contains_index(q);
        }
        if (!f->second.requirement.fits_in(have)) complain("the crew of task " + id(r.task) + " does not cover its requirement");
        // Ordering: every predecessor finished.
        const auto m = missions.find(mission_of[r.task]);
        if (m != missions.end())
          for (const auto& [a, b] : m->second.before)
            if (b == r.task && !(finished.count(a) != 0 && finished[a] <= r.time + 1e-9))
              complain("task " + id(r.task) + " started at " + std::to_string(r.time) + " before its predecessor " + id(a) +
                       " finished");
        crew_of[r.task] = r.agents;
        started[r.task] = r.time;
        first_started.emplace(r.task, r.time);
        break;
      }
      case kind::task_finished:
      case kind::task_reopened: {
        const auto c = crew_of.find(r.task);
        if (c == crew_of.end()) {
          complain("task " + id(r.task) + " ended without having started");
          break;
        }
        for (auto a : c->second) busy.erase(a);
        crew_of.erase(c);
        if (r.what == kind::task_finished) finished[r.task] = r.time;
        else started.erase(r.task);
        break;
      }
      case kind::mission_done: {
        const auto m = missions.find(r.mission);
        if (m == missions.end()) {
          complain("mission " + std::to_string(r.mission.value()) + " done but never released");
          break;
        }
        for (auto t : m->second.tasks)
          if (finished.count(t) == 0) complain("mission " + std::to_string(r.mission.value()) + " done with task " + id(t) + " unfinished");
        // Together groups started at one time.
        for (const auto& g : m->second.together)
          for (auto t : g)
            if (first_started.count(t) && first_started.count(g.front()) &&
                std::abs(first_started[t] - first_started[g.front()]) > 1e-9)
              complain("tasks " + id(t) + " and " + id(g.front()) + " must start together but started at " +
                       std::to_string(first_started[t]) + " and " + std::to_string(first_started[g.front()]));
        // Acceptance of the start order by an automaton built here.
        const auto dfa = hulk::ltl::make_mission_automaton(m->second.formula);
        std::set<hulk::task_id> grouped;
        std::vector<std::pair<std::pair<double, hulk::task_id>, std::vector<std::string>>> units;
        for (const auto& g : m->second.together) {
          std::vector<std::string> props;
          for (auto t : g) {
            grouped.insert(t);
            props.push_back(facts.tasks.at(t).proposition);
          }
          units.push_back({{first_started[g.front()], *std::min_element(g.begin(), g.end())}, props});
        }
        for (auto t : m->second.tasks)
          if (grouped.count(t) == 0) units.push_back({{first_started[t], t}, {facts.tasks.at(t).proposition}});
        std::sort(units.begin(), units.end());
        std::vector<hulk::ltl::letter> word;
        for (const auto& [key, props] : units) {
          hulk::ltl::letter l;
          for (const auto& p : props) {
            const auto& names = dfa.propositions();
            l.insert(static_cast<std::size_t>(std::find(names.begin(), names.end(), p) - names.begin()));
          }
          word.push_back(l);
        }
        if (!dfa.accepts(word)) complain("mission " + std::to_string(r.mission.value()) + ": its start order is not accepted");
        if (!r.flag) complain("mission " + std::to_string(r.mission.value()) + ": the coordinator says its order was not accepted");
        break;
      }
      default:
        break;
    }
  }
  return bad;
}

}  // namespace fleet_harness
