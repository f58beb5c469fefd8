#pragma once
/// @file
/// Role formation (`formation_semantics::roles`, see team/types.hpp): each member is
/// recruited for one action it can perform and counts for that one only. With roles the
/// paper's 0-1 MILP over (agent, subteam, role) is a flow problem, solved exactly by
/// Boost.Graph:
///  1. T* by binary search over the sorted t_ik: with the pairs t_ik <= T (pinned members
///     always allowed at their subteam), the lower bounds can be met iff the max flow of
///     source -> agent (1) -> (k, a) for a in A_i (1) -> sink (l_k^a) saturates them;
///  2. the least total start: a min-cost flow of value sum l over the pairs with t_ik <= T*;
///  3. redundancy: the agents left that can be there by T* join up to u_k^a - l_k^a per
///     (k, a), again by a min-cost max flow, so extra members never delay a subteam.
/// Pinned members that no role needs stay as members of their subteam all the same.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "hulk/core/capacity.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/team/detail/covering.hpp"
#include "hulk/team/detail/flow.hpp"
#include "hulk/team/types.hpp"

namespace hulk::team::detail {

[[nodiscard]] inline formation_result form_roles(const formation_input& in,
                                                 const formation_options& opt) {
  formation_result out;
  const std::size_t n = in.caps.size(), nk = in.requests.size(), na = in.num_actions;
  out.subteams.assign(nk, {});
  out.subteam_of.assign(n, -1);
  const request_bounds b = derive_bounds(in, opt);
  std::vector<int> pinned_to(n, -1);
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t i : in.requests[k].pinned) pinned_to[i] = static_cast<int>(k);
  struct arc {
    std::size_t agent, subteam, action;
    double t;
  };
  std::vector<arc> arcs;
  long required = 0;
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t a = 0; a < na; ++a) required += b.lower[k][a];
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nk; ++k) {
      if (pinned_to[i] >= 0 && pinned_to[i] != static_cast<int>(k)) continue;
      const double t = start_of(in, i, k);
      if (!(t < infinity)) continue;
      for (std::size_t a = 0; a < na; ++a)
        if (in.caps[i].contains_index(a) && b.upper[k][a] > 0) arcs.push_back({i, k, a, t});
    }
  time_point floor = 0.0;
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t i : in.requests[k].pinned) floor = std::max(floor, start_of(in, i, k));
  const std::size_t source = 0, sink = 1, agent0 = 2, slot0 = agent0 + n;
  auto slot = [&](std::size_t k, std::size_t a) { return slot0 + k * na + a; };
  const std::size_t vertices = slot0 + nk * na;
  auto usable = [&](const arc& a, double limit) {
    return b.lower[a.subteam][a.action] > 0 && (a.t <= limit || pinned_to[a.agent] >= 0);
  };
  auto lower_network = [&](network& net) {
    for (std::size_t i = 0; i < n; ++i) net.add(source, agent0 + i, 1, 0);
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t a = 0; a < na; ++a)
        if (b.lower[k][a] > 0) net.add(slot(k, a), sink, b.lower[k][a], 0);
  };
  std::vector<double> times;
  for (const auto& a : arcs)
    if (b.lower[a.subteam][a.action] > 0 && pinned_to[a.agent] < 0) times.push_back(a.t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  auto feasible = [&](double limit) {
    network net(vertices);
    lower_network(net);
    for (const auto& a : arcs)
      if (usable(a, limit)) net.add(agent0 + a.agent, slot(a.subteam, a.action), 1, 0);
    return net.max_flow(source, sink) == required;
  };
  time_point t_star = floor;
  if (required > 0 && !feasible(floor)) {
    if (times.empty() || !feasible(times.back())) {
      out.status = hulk::status::infeasible;
      out.message =
          "the fleet cannot cover every subteam's lower bounds with distinct agents, one role each";
      return out;
    }
    std::size_t lo = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), floor) -
                                              times.begin());
    std::size_t hi = times.size() - 1;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (feasible(times[mid]))
        hi = mid;
      else
        lo = mid + 1;
    }
    t_star = std::max(floor, times[hi]);
  }
  std::vector<char> used(n, 0);
  {
    network net(vertices);
    lower_network(net);
    std::vector<std::pair<flow_edge, std::size_t>> e_of;
    for (std::size_t q = 0; q < arcs.size(); ++q)
      if (usable(arcs[q], t_star))
        e_of.emplace_back(net.add(agent0 + arcs[q].agent, slot(arcs[q].subteam, arcs[q].action), 1,
                                  pinned_to[arcs[q].agent] >= 0 ? 0.0 : micros(arcs[q].t)),
                          q);
    net.min_cost_max_flow(source, sink);
    for (const auto& [e, q] : e_of) {
      if (net.flow(e) <= 0) continue;
      const arc& a = arcs[q];
      used[a.agent] = 1;
      out.subteams[a.subteam].push_back(
          {in.ids[a.agent], a.agent, a.t, false, pinned_to[a.agent] >= 0, a.action});
    }
  }
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t i : in.requests[k].pinned)
      if (!used[i]) {
        used[i] = 1;
        std::size_t role = 0;
        for (std::size_t a = 0; a < na; ++a)
          if (in.caps[i].contains_index(a) && b.lower[k][a] > 0) {
            role = a;
            break;
          }
        out.subteams[k].push_back({in.ids[i], i, start_of(in, i, k), false, true, role});
      }
  for (const auto& s : out.subteams)
    for (const member& m : s) out.total_start += m.start;
  out.latest_start = t_star;
  if (opt.fill_redundancy) {
    network net(vertices);
    bool any = false;
    std::vector<std::pair<flow_edge, std::size_t>> e_of;
    for (std::size_t i = 0; i < n; ++i)
      if (!used[i] && pinned_to[i] < 0) net.add(source, agent0 + i, 1, 0);
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t a = 0; a < na; ++a)
        if (b.upper[k][a] > b.lower[k][a]) {
          net.add(slot(k, a), sink, b.upper[k][a] - b.lower[k][a], 0);
          any = true;
        }
    if (any) {
      for (std::size_t q = 0; q < arcs.size(); ++q) {
        const arc& a = arcs[q];
        if (a.t <= t_star && !used[a.agent] && pinned_to[a.agent] < 0 &&
            b.upper[a.subteam][a.action] > b.lower[a.subteam][a.action])
          e_of.emplace_back(net.add(agent0 + a.agent, slot(a.subteam, a.action), 1, micros(a.t)),
                            q);
      }
      net.min_cost_max_flow(source, sink);
      for (const auto& [e, q] : e_of) {
        if (net.flow(e) <= 0) continue;
        const arc& a = arcs[q];
        out.subteams[a.subteam].push_back({in.ids[a.agent], a.agent, a.t, true, false, a.action});
        ++out.redundant;
      }
    }
  }
  for (std::size_t k = 0; k < nk; ++k) {
    for (const member& m : out.subteams[k]) out.subteam_of[m.index] = static_cast<int>(k);
    std::sort(out.subteams[k].begin(), out.subteams[k].end(),
              [](const member& x, const member& y) { return x.index < y.index; });
  }
  out.status = hulk::status::optimal;
  return out;
}

}  // namespace hulk::team::detail
