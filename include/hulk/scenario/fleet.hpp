#pragma once
/// @file
/// The fleet of a scenario at t = 0 (docs/scenario.md, "Fleet"; paper, Sec. V: the agents
/// are distributed evenly at two bases). Agents get dense ids 0..N-1 type by type, in the
/// order of `scenario::fleet`; agent i starts on base i mod B (B bases), so that every base
/// holds N/B agents (give or take one) and every type is split the same way. All agents of a
/// base start on its point, idle.

#include <cstddef>
#include <string>
#include <vector>

#include "hulk/core/agent.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/scenario/scenario.hpp"

namespace hulk::scenario {

/// The agents of `s` (see the file comment). Throws `hulk::invalid_argument` when the
/// scenario has no base or a type names an unknown action (validate() rules both out).
[[nodiscard]] inline std::vector<basic_agent<2>> initial_fleet(const scenario& s) {
  if (s.bases.empty()) throw invalid_argument("initial_fleet: the scenario has no base");
  std::vector<basic_agent<2>> out;
  for (const agent_type& t : s.fleet) {
    const capability_set caps = capabilities(s, t);
    for (std::size_t k = 0; k < t.count; ++k) {
      basic_agent<2> a;
      a.id = agent_id{out.size()};
      a.pos = s.bases[out.size() % s.bases.size()];
      a.free_pos = a.pos;
      a.free_at = 0.0;
      a.speed = t.speed;
      a.caps = caps;
      out.push_back(a);
    }
  }
  return out;
}

/// The index in `s.fleet` of the type of agent `id` (as numbered by `initial_fleet`).
/// Throws `hulk::invalid_argument` when there is no such agent.
[[nodiscard]] inline std::size_t type_of_agent(const scenario& s, agent_id id) {
  std::size_t first = 0;
  for (std::size_t k = 0; k < s.fleet.size(); ++k) {
    if (id.index() < first + s.fleet[k].count) return k;
    first += s.fleet[k].count;
  }
  throw invalid_argument("type_of_agent: no agent " + std::to_string(id.index()) +
                         " in a fleet of " + std::to_string(first));
}

}  // namespace hulk::scenario
