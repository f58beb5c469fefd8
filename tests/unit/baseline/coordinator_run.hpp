#pragma once
// A baseline planner driving the real coordinator and headless world through one mission,
// checked by the whole-run checker: shared by the C-MILP and sampling tests.
#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "../../../examples/common/fleet_run_checker.hpp"
#include "hulk/fleet/coordinator.hpp"
#include "hulk/sim/world.hpp"

namespace baseline_test {

struct recorder {
  std::vector<hulk::fleet::trace_record> records;
  void on_trace(const hulk::fleet::trace_record& r) { records.push_back(r); }
};

/// `instances` instances of the paper's mission template F(del & F surv) & (!cap U surv) & F cap,
/// each task made by `make(name)`.
template <class Make>
hulk::fleet::mission_release<> template_mission(int instances, Make make) {
  hulk::fleet::mission_release<> rel;
  rel.id = hulk::mission_id{0u};
  for (int k = 0; k < instances; ++k) {
    const std::string a = "del_" + std::to_string(k), b = "surv_" + std::to_string(k), c = "cap_" + std::to_string(k);
    rel.formula += (rel.formula.empty() ? "" : " & ") + ("F(" + a + " & F " + b + ") & (!" + c + " U " + b + ") & F " + c);
    for (const std::string& name : {a, b, c}) {
      auto t = make(name);
      t.name = name;
      rel.tasks.push_back(t);
    }
  }
  return rel;
}

/// Releases `rel` at time 0 to a coordinator planning with `planner` over the agents `ids` of
/// `w`, runs to the end (or 600 s), and returns what the run checker finds. `need(task)` is the
/// requirement the checker holds each crew to; `done` / `total` count the tasks.
template <class Planner, class Need>
std::vector<std::string> run_mission(Planner planner, hulk::sim::world<>& w, const std::vector<hulk::agent_id>& ids,
                                     fleet_harness::run_facts facts, const hulk::fleet::mission_release<>& rel,
                                     Need need, std::size_t& done, std::size_t& total) {
  using coordinator_t = hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void,
                                                 Planner, hulk::fleet::default_strategies<2>, recorder>;
  coordinator_t co(ids, {}, std::move(planner));
  const auto r = co.release(rel, w.now());
  if (r.status != hulk::status::optimal) return {"release failed: " + r.message};
  for (const auto& entry : r.tasks) {
    const auto& t = *std::find_if(rel.tasks.begin(), rel.tasks.end(),
                                  [&](const auto& x) { return x.name == entry.first; });
    hulk::task_spec<2> spec;
    spec.name = t.name;
    spec.area = t.area;
    spec.kind = t.kind;
    spec.subtasks = t.subtasks;
    w.add_task(entry.second, spec, t.eta);
    facts.tasks[entry.second] = {t.name, need(t)};
  }
  total = r.tasks.size();
  while (w.now() < 600.0 && !co.all_missions_over()) {
    const auto cmd = co.update(w);
    for (const auto& assignment : cmd.assignments) w.assign(assignment.first, assignment.second);
    for (const auto& p : cmd.plans) w.set_plan(p.agent, p.entries);
    (void)w.step();
  }
  done = co.statistics().tasks_finished;
  return fleet_harness::check_run(co.observer().records, facts);
}

}  // namespace baseline_test
