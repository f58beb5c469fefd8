#pragma once
/// @file
/// Can subteams be formed at all? (paper, Sec. III-A.3: formation's feasibility with no
/// deadline.) The assignment search asks it for every node (an assignment no formation can
/// serve is useless) and per task (a task no subteam can serve is unassignable).
///
/// The fleet is given as classes of interchangeable agents (same capabilities, same subteams
/// they may join). Exact under both readings of the bounds (team/types.hpp): the role
/// question (can distinct agents take every (subteam, action) slot?) decides `roles` and is
/// sufficient for `covering` (every role formation covers); when it fails under covering,
/// the group MILP of detail/groups.hpp decides. The role question is a max flow (Boost.Graph:
/// source -> class -> (subteam, action) -> sink), or, when every class may join every
/// subteam, Hall's condition over the needed actions.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hulk/core/capacity.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/team/detail/covering.hpp"
#include "hulk/team/detail/flow.hpp"
#include "hulk/team/detail/groups.hpp"
#include "hulk/team/types.hpp"

namespace hulk::team {

/// Up to this many needed actions, `can_cover` decides the role question by Hall's condition
/// (2^m subsets) when every class may join every subteam, instead of building a flow.
inline constexpr int hall_actions_limit = 10;

/// Interchangeable agents for a feasibility question.
struct agent_class {
  capability_set caps{};
  std::size_t count = 0;
  std::vector<char> may_join{};  ///< Per subteam: 1 when these agents may join it
};

/// True when disjoint members can be found from `classes` so that every subteam k has
/// need[k] covered (each agent in at most one subteam): under `covering` a member counts
/// for every action of need[k] it can perform, under `roles` for the one it takes.
template <class = void>  // solves MILPs: compiled only where called
[[nodiscard]] bool can_cover(std::span<const agent_class> classes,
                                    std::span<const capacity_vector> need, std::size_t num_actions,
                                    formation_semantics semantics) {
  const std::size_t nk = need.size(), na = num_actions;
  std::vector<std::uint64_t> short_of(nk);
  long total = 0;
  for (std::size_t k = 0; k < nk; ++k) {
    short_of[k] = detail::mask_of(need[k], na);
    for (std::size_t a = 0; a < na; ++a) total += need[k][a];
  }
  if (total == 0) return true;
  // When every class may join every subteam, a slot (k, a) is only its action, and Hall's
  // condition decides the role flow: for every set B of needed actions, the demand on B is
  // at most the agents capable of some action of B.
  const bool everywhere = std::all_of(classes.begin(), classes.end(), [&](const agent_class& c) {
    return c.count == 0 ||
           (c.may_join.size() >= nk &&
            std::all_of(c.may_join.begin(), c.may_join.begin() + static_cast<std::ptrdiff_t>(nk),
                        [](char x) { return x != 0; }));
  });
  std::uint64_t needed = 0;
  for (std::uint64_t m : short_of) needed |= m;
  if (everywhere && std::popcount(needed) <= hall_actions_limit) {
    std::vector<std::size_t> acts;
    std::vector<long> demand;
    for (std::size_t a = 0; a < na; ++a)
      if (((needed >> a) & 1u) != 0) {
        acts.push_back(a);
        long d = 0;
        for (std::size_t k = 0; k < nk; ++k) d += need[k][a];
        demand.push_back(d);
      }
    bool hall = true;
    for (std::uint64_t set = 1; set < (std::uint64_t{1} << acts.size()) && hall; ++set) {
      std::uint64_t actions = 0;
      long want = 0;
      for (std::size_t q = 0; q < acts.size(); ++q)
        if (((set >> q) & 1u) != 0) {
          actions |= std::uint64_t{1} << acts[q];
          want += demand[q];
        }
      long have = 0;
      for (const agent_class& c : classes)
        if ((c.caps.mask() & actions) != 0) have += static_cast<long>(c.count);
      hall = want <= have;
    }
    if (hall) return true;
    if (semantics == formation_semantics::roles) return false;
  } else {
    // Role flow.
    const std::size_t source = 0, sink = 1, c0 = 2, s0 = 2 + classes.size();
    detail::network net(s0 + nk * na);
    for (std::size_t c = 0; c < classes.size(); ++c) {
      const agent_class& cl = classes[c];
      if (cl.count == 0) continue;
      net.add(source, c0 + c, static_cast<long>(cl.count), 0.0);
      for (std::size_t k = 0; k < nk; ++k) {
        if (k >= cl.may_join.size() || !cl.may_join[k]) continue;
        const std::uint64_t m = cl.caps.mask() & short_of[k];
        for (std::size_t a = 0; a < na; ++a)
          if (((m >> a) & 1u) != 0)
            net.add(c0 + c, s0 + k * na + a, static_cast<long>(cl.count), 0.0);
      }
    }
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t a = 0; a < na; ++a)
        if (need[k][a] > 0) net.add(s0 + k * na + a, sink, need[k][a], 0.0);
    if (net.max_flow(source, sink) == total) return true;
    if (semantics == formation_semantics::roles) return false;
  }
  // Covering: the exact group problem.
  detail::group_problem gp = detail::covering_problem(na, {need.begin(), need.end()}, short_of);
  for (const agent_class& cl : classes) {
    if (cl.count == 0) continue;
    detail::agent_group g;
    g.caps = cl.caps.mask();
    g.agents.assign(cl.count, 0);  // only the count matters here
    g.cost.assign(nk, infinity);
    bool any = false;
    for (std::size_t k = 0; k < nk; ++k)
      if (k < cl.may_join.size() && cl.may_join[k] && (g.caps & short_of[k]) != 0) {
        g.cost[k] = 0.0;
        any = true;
      }
    if (any) gp.groups.push_back(std::move(g));
  }
  return detail::solve_groups(gp, detail::group_objective::feasibility).status ==
         hulk::status::optimal;
}

}  // namespace hulk::team
