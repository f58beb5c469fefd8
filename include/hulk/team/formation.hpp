#pragma once
/// @file
/// Redundancy-aware subteam formation (paper, Sec. III-A.3, eqs. 9-10).
///
/// Each subteam k of the chosen assignment needs, for each action a, at least l_k^a members
/// (its capacity m_k, eq. 6) and at most u_k^a = round((1 + rho) l_k^a) (redundancy rho).
/// Agent i can start subteam k's first task at t_ik = max(now, t_hat_i) + T_nav(x_hat_i,
/// S_k^1) (eq. 9, `hulk::arrival_time`); an infinite t_ik means it cannot, and it is never
/// counted for k. The answer is the lexicographic optimum: the least latest start T*, then
/// the least total start of the members meeting the lower bounds, then as many redundant
/// members as the upper bounds allow among those that can be there by T* (redundancy never
/// delays a subteam), then their least total start.
///
/// The paper solves the min-max assignment as a 0-1 MILP over (i, k). hulk solves it exactly
/// in the same lexicographic order, under either reading of the bounds (team/types.hpp):
/// `covering` (the default) by MILPs over classes of interchangeable agents (detail/
/// covering.hpp, detail/groups.hpp), `roles` by flows (detail/roles.hpp).
/// tests/unit/team checks both against brute force, and roles against the paper's MILP.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hulk/core/agent.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/team/detail/covering.hpp"
#include "hulk/team/detail/roles.hpp"
#include "hulk/team/types.hpp"

namespace hulk::team {

/// Throws `hulk::invalid_argument`, naming the field, when `in` is malformed: sizes that
/// disagree, repeated agent ids, NaN or negative start times, too many actions, pinned
/// members out of range or in two requests.
inline void check_input(const formation_input& in) {
  const std::size_t n = in.caps.size();
  if (in.num_actions > max_capacity_actions)
    throw invalid_argument("form_subteams: " + std::to_string(in.num_actions) +
                           " actions exceed the limit of " + std::to_string(max_capacity_actions));
  if (in.ids.size() != n)
    throw invalid_argument("form_subteams: " + std::to_string(in.ids.size()) + " ids for " +
                           std::to_string(n) + " agents");
  if (static_cast<std::size_t>(in.start.rows()) != n ||
      static_cast<std::size_t>(in.start.cols()) != in.requests.size())
    throw invalid_argument("form_subteams: the start-time matrix is " +
                           std::to_string(in.start.rows()) + " x " +
                           std::to_string(in.start.cols()) + ", expected " + std::to_string(n) +
                           " agents x " + std::to_string(in.requests.size()) + " subteams");
  for (Eigen::Index i = 0; i < in.start.rows(); ++i)
    for (Eigen::Index k = 0; k < in.start.cols(); ++k)
      if (!(in.start(i, k) >= 0.0))
        throw invalid_argument("form_subteams: start time of agent " +
                               std::to_string(in.ids[static_cast<std::size_t>(i)].value()) +
                               " at subteam " + std::to_string(k) + " is " +
                               std::to_string(in.start(i, k)) + " (must be >= 0, or infinity)");
  std::vector<agent_id> sorted = in.ids;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t q = 1; q < sorted.size(); ++q)
    if (sorted[q] == sorted[q - 1])
      throw invalid_argument("form_subteams: agent id " + std::to_string(sorted[q].value()) +
                             " appears twice");
  std::vector<int> pinned(n, -1);
  for (std::size_t k = 0; k < in.requests.size(); ++k)
    for (std::size_t i : in.requests[k].pinned) {
      if (i >= n)
        throw invalid_argument("form_subteams: subteam " + std::to_string(k) + " pins agent row " +
                               std::to_string(i) + " of " + std::to_string(n));
      if (pinned[i] >= 0)
        throw invalid_argument("form_subteams: agent " + std::to_string(in.ids[i].value()) +
                               " is pinned to subteams " + std::to_string(pinned[i]) + " and " +
                               std::to_string(k));
      pinned[i] = static_cast<int>(k);
    }
}

/// Forms disjoint subteams (see the file comment). Throws `hulk::invalid_argument` for
/// malformed input (`check_input`). `infeasible` when the lower bounds cannot be met,
/// including when a pinned member cannot reach its subteam's next region.
template <class = void>  // solves MILPs: compiled only where called
[[nodiscard]] formation_result form_subteams(const formation_input& in,
                                                    const formation_options& opt = {}) {
  check_input(in);
  if (!(opt.redundancy >= 0.0)) throw invalid_argument("form_subteams: redundancy must be >= 0");
  for (std::size_t k = 0; k < in.requests.size(); ++k)
    for (std::size_t i : in.requests[k].pinned)
      if (!(in.start(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) < infinity)) {
        formation_result out;
        out.subteams.assign(in.requests.size(), {});
        out.subteam_of.assign(in.caps.size(), -1);
        out.message = "pinned member " + std::to_string(in.ids[i].value()) + " of subteam " +
                      std::to_string(k) + " cannot reach its next region";
        return out;
      }
  return opt.semantics == formation_semantics::covering ? detail::form_covering(in, opt)
                                                        : detail::form_roles(in, opt);
}

/// The formation input of a fleet: t_ik by eq. (9) (`hulk::arrival_time`) for each agent and
/// each request's first region, at time `now`. Agents listed in `unavailable` (failed or
/// reserved) get infinite start times everywhere, so they are never counted. Agent ids come
/// from the agents (`agent_id_of`: their own, or their index). Throws
/// `hulk::invalid_argument` when `first_regions` and `requests` differ in size.
template <Agent A, class Nav = straight_line_navigation>
requires NavigationModel<Nav, A>
[[nodiscard]] formation_input make_formation_input(std::span<const A> agents,
                                                   std::vector<subteam_request> requests,
                                                   std::span<const position_of<A>> first_regions,
                                                   std::size_t num_actions, time_point now = 0.0,
                                                   const Nav& nav = {},
                                                   std::span<const agent_id> unavailable = {}) {
  if (first_regions.size() != requests.size())
    throw invalid_argument("make_formation_input: " + std::to_string(first_regions.size()) +
                           " regions for " + std::to_string(requests.size()) + " requests");
  formation_input in;
  in.num_actions = num_actions;
  in.requests = std::move(requests);
  in.start.resize(static_cast<Eigen::Index>(agents.size()),
                  static_cast<Eigen::Index>(in.requests.size()));
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const A& a = agents[i];
    in.ids.push_back(agent_id_of(a, i));
    in.caps.push_back(agent_traits<A>::capabilities(a));
    const bool out =
        std::find(unavailable.begin(), unavailable.end(), in.ids.back()) != unavailable.end();
    for (std::size_t k = 0; k < in.requests.size(); ++k)
      in.start(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          out ? infinity : arrival_time(nav, a, first_regions[k], now);
  }
  return in;
}

}  // namespace hulk::team
