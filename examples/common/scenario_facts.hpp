#pragma once
// What the whole-run checker (fleet_run_checker.hpp) must know of a scenario's run: the
// fleet's capabilities and, for every task a trace's releases name, its requirements.
// Shared by hulk_sim, compare and scalability.
#include <hulk/scenario.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "fleet_run_checker.hpp"

namespace fleet_harness {

inline run_facts facts_of(const hulk::scenario::scenario& spec, const std::vector<hulk::fleet::trace_record>& records) {
  run_facts facts;
  facts.num_actions = spec.actions.size();
  for (const auto& a : hulk::scenario::initial_fleet(spec)) facts.agents[a.id] = a.caps;
  for (const auto& r : records) {
    if (r.what != hulk::fleet::trace_record::kind::mission_released) continue;
    if (r.mission.index() >= spec.missions.size() || r.names.size() != r.tasks.size())
      throw std::runtime_error("the trace does not belong to this scenario");
    const auto& ms = spec.missions[r.mission.index()];
    for (std::size_t i = 0; i < r.tasks.size(); ++i) {
      const auto it = std::find_if(ms.tasks.begin(), ms.tasks.end(), [&](const auto& x) { return x.name == r.names[i]; });
      if (it == ms.tasks.end()) throw std::runtime_error("the trace names a task '" + r.names[i] + "' the scenario lacks");
      const auto ts = hulk::scenario::make_task_spec(spec, *it);
      hulk::capacity_vector req;
      // A task with hidden subtasks is started on its estimate (one agent of its action).
      for (const auto& sub : ts.subtasks) {
        const auto n = static_cast<std::uint16_t>(it->kind == hulk::task_kind::static_unknown ? 1 : sub.required);
        req[sub.action.index()] = std::max(req[sub.action.index()], n);
      }
      facts.tasks[r.tasks[i]] = {r.names[i], req};
    }
  }
  return facts;
}

}  // namespace fleet_harness
