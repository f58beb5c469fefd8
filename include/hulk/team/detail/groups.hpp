#pragma once
/// @file
/// The exact core of covering formation: agents grouped into classes of interchangeable
/// agents, and a small MILP over how many agents of each class join each subteam.
///
/// A group holds agents with the same capabilities and the same cost at every subteam
/// (infinity: may not join it). Within a group, agents are interchangeable, so the problem
/// over individual agents reduces exactly to counts z_gk. With tau(g) the capability set of
/// group g and y_k,tau = sum_{g: tau(g) = tau} z_gk the members of type tau in subteam k:
///   at_least_k^a <= sum_{tau contains a} y_k,tau <= at_most_k^a   (covering, eq. 7 per action)
///   sum_k z_gk <= |g|,  z >= 0,  y integer.
/// Only y is declared integer: for fixed integer y the z of each type form a transportation
/// problem (totally unimodular), so an optimal integral z exists, and it is recovered by a
/// min-cost flow per type once the MILP (hulk::milp) has fixed y. Types with a single group
/// need no z at all (z = y).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "hulk/core/capacity.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/milp/builder.hpp"
#include "hulk/milp/solve.hpp"
#include "hulk/team/detail/flow.hpp"

namespace hulk::team::detail {

/// Interchangeable agents: same capabilities, same cost at every subteam.
struct agent_group {
  std::uint64_t caps = 0;
  std::vector<std::size_t> agents{};  ///< Rows of the formation input, increasing.
  std::vector<double> cost{};         ///< Per subteam; infinity: may not join.
};

struct group_problem {
  std::size_t num_actions = 0;
  std::size_t num_subteams = 0;
  std::vector<agent_group> groups{};
  std::vector<capacity_vector> at_least{};  ///< Per subteam.
  std::vector<capacity_vector> at_most{};   ///< Per subteam, for the actions in `limited`.
  std::vector<std::uint64_t> limited{};     ///< Per subteam: actions bounded by `at_most`.
  /// Per subteam: a member must be capable of one of these actions (0: any agent).
  std::vector<std::uint64_t> useful{};
};

/// A covering problem: `at_least` per subteam, no upper bounds, members capable of one of
/// `useful[k]`; the groups are added by the caller.
[[nodiscard]] inline group_problem covering_problem(std::size_t num_actions,
                                                    std::vector<capacity_vector> at_least,
                                                    std::vector<std::uint64_t> useful) {
  group_problem gp;
  gp.num_actions = num_actions;
  gp.num_subteams = at_least.size();
  gp.at_most.assign(at_least.size(), {});
  gp.limited.assign(at_least.size(), 0);
  gp.at_least = std::move(at_least);
  gp.useful = std::move(useful);
  return gp;
}

enum class group_objective {
  feasibility,  ///< Any solution.
  min_cost,     ///< Least total cost.
  max_members,  ///< Most members, then least total cost among those.
};

struct group_solution {
  hulk::status status = hulk::status::infeasible;  ///< optimal, infeasible, or numerical
  std::vector<std::vector<std::size_t>> count{};   ///< [group][subteam]
  double cost = 0.0;
  std::size_t members = 0;
  std::size_t milp_solves = 0;
};

/// Solves a group problem exactly (see the file comment).
template <class = void>  // solves MILPs: compiled only where called
[[nodiscard]] group_solution solve_groups(const group_problem& p,
                                                 group_objective objective) {
  group_solution out;
  const std::size_t ng = p.groups.size(), nk = p.num_subteams;
  out.count.assign(ng, std::vector<std::size_t>(nk, 0));
  // Types and their groups.
  std::map<std::uint64_t, std::vector<std::size_t>> type_groups;
  for (std::size_t g = 0; g < ng; ++g) type_groups[p.groups[g].caps].push_back(g);
  std::vector<std::uint64_t> types;
  std::vector<std::vector<std::size_t>> members_of;
  for (auto& [caps, gs] : type_groups) {
    types.push_back(caps);
    members_of.push_back(gs);
  }
  const std::size_t nt = types.size();
  auto allowed = [&](std::size_t g, std::size_t k) {
    const agent_group& gr = p.groups[g];
    if (!(gr.cost[k] < infinity) || gr.agents.empty()) return false;
    return p.useful[k] == 0 || (gr.caps & p.useful[k]) != 0;
  };
  milp::model_builder b("formation groups");
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::vector<std::size_t>> y(nk, std::vector<std::size_t>(nt, none));
  std::vector<std::vector<std::size_t>> z(ng, std::vector<std::size_t>(nk, none));
  std::vector<milp::term> terms;
  const bool costed = objective != group_objective::feasibility;
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t t = 0; t < nt; ++t) {
      const auto& gs = members_of[t];
      std::size_t supply = 0, usable = 0;
      for (std::size_t g : gs)
        if (allowed(g, k)) {
          supply += p.groups[g].agents.size();
          ++usable;
        }
      if (usable == 0) continue;
      const bool single = gs.size() == 1;
      const double cost = single && costed ? p.groups[gs.front()].cost[k] : 0.0;
      y[k][t] = b.add_variable(
          {.lower = 0, .upper = static_cast<double>(supply), .cost = cost, .integer = true});
      if (single) {
        z[gs.front()][k] = y[k][t];
        continue;
      }
      terms.clear();
      terms.push_back({y[k][t], -1.0});
      for (std::size_t g : gs) {
        if (!allowed(g, k)) continue;
        z[g][k] = b.add_variable({.lower = 0,
                                  .upper = static_cast<double>(p.groups[g].agents.size()),
                                  .cost = costed ? p.groups[g].cost[k] : 0.0});
        terms.push_back({z[g][k], 1.0});
      }
      b.add_row(0.0, terms, 0.0);
    }
  for (std::size_t g = 0; g < ng; ++g) {
    terms.clear();
    for (std::size_t k = 0; k < nk; ++k)
      if (z[g][k] != none) terms.push_back({z[g][k], 1.0});
    if (terms.size() > 1)
      b.add_row(-infinity, terms, static_cast<double>(p.groups[g].agents.size()));
  }
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t a = 0; a < p.num_actions; ++a) {
      const double lo = p.at_least[k][a];
      const bool lim = ((p.limited[k] >> a) & 1u) != 0;
      if (lo == 0 && !lim) continue;
      terms.clear();
      for (std::size_t t = 0; t < nt; ++t)
        if (y[k][t] != none && ((types[t] >> a) & 1u) != 0) terms.push_back({y[k][t], 1.0});
      if (terms.empty()) {
        if (lo > 0) return out;  // nobody who may join k can perform a
        continue;
      }
      b.add_row(lo, terms, lim ? static_cast<double>(p.at_most[k][a]) : infinity);
    }
  if (b.num_cols() == 0) {
    out.status = hulk::status::optimal;
    return out;
  }
  milp::model m = b.build();
  milp::milp_options mo;
  mo.cuts = false;  // tiny models: cuts cost more than the nodes they save
  if (objective == group_objective::max_members) {
    // First the most members: maximise the sum of y.
    Eigen::VectorXd cost = m.objective;
    m.objective.setZero();
    std::vector<milp::term> all;
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t t = 0; t < nt; ++t)
        if (y[k][t] != none) {
          m.objective[static_cast<Eigen::Index>(y[k][t])] = -1.0;
          all.push_back({y[k][t], 1.0});
        }
    const auto r = milp::solve(m, mo);
    ++out.milp_solves;
    if (r.status != hulk::status::optimal) {
      out.status = r.status == hulk::status::infeasible ? r.status : hulk::status::numerical_error;
      return out;
    }
    const double most = std::round(-r.objective);
    // Then the least cost among formations with that many members.
    milp::model_builder extra = b;
    extra.add_row(most, all, most);
    m = extra.build();
    m.objective = cost;
  }
  const auto r = milp::solve(m, mo);
  ++out.milp_solves;
  if (r.status != hulk::status::optimal) {
    out.status = r.status == hulk::status::infeasible ? r.status : hulk::status::numerical_error;
    return out;
  }
  // y fixed: recover integral counts per type by a min-cost transportation.
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& gs = members_of[t];
    if (gs.size() == 1) {
      for (std::size_t k = 0; k < nk; ++k)
        if (y[k][t] != none)
          out.count[gs.front()][k] =
              static_cast<std::size_t>(std::llround(r.x[static_cast<Eigen::Index>(y[k][t])]));
      continue;
    }
    std::vector<long> demand(nk, 0);
    long total = 0;
    for (std::size_t k = 0; k < nk; ++k)
      if (y[k][t] != none) {
        demand[k] = std::lround(r.x[static_cast<Eigen::Index>(y[k][t])]);
        total += demand[k];
      }
    if (total == 0) continue;
    const std::size_t source = 0, sink = 1, g0 = 2, k0 = 2 + gs.size();
    network net(k0 + nk);
    std::vector<std::pair<flow_edge, std::pair<std::size_t, std::size_t>>> arcs;
    for (std::size_t q = 0; q < gs.size(); ++q) {
      const std::size_t g = gs[q];
      net.add(source, g0 + q, static_cast<long>(p.groups[g].agents.size()), 0.0);
      for (std::size_t k = 0; k < nk; ++k)
        if (z[g][k] != none && demand[k] > 0)
          arcs.push_back(
              {net.add(g0 + q, k0 + k, demand[k], costed ? micros(p.groups[g].cost[k]) : 0.0),
               {g, k}});
    }
    for (std::size_t k = 0; k < nk; ++k)
      if (demand[k] > 0) net.add(k0 + k, sink, demand[k], 0.0);
    net.min_cost_max_flow(source, sink);
    long sent = 0;
    for (const auto& [e, gk] : arcs) {
      const long f = net.flow(e);
      out.count[gk.first][gk.second] += static_cast<std::size_t>(f);
      sent += f;
    }
    if (sent != total) {  // the MILP's y had no integral transport: a numerical failure
      out.status = hulk::status::numerical_error;
      return out;
    }
  }
  for (std::size_t g = 0; g < ng; ++g)
    for (std::size_t k = 0; k < nk; ++k) {
      out.members += out.count[g][k];
      if (out.count[g][k] > 0)
        out.cost += static_cast<double>(out.count[g][k]) * p.groups[g].cost[k];
    }
  out.status = hulk::status::optimal;
  return out;
}

}  // namespace hulk::team::detail
