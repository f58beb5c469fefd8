#pragma once
/// @file
/// Covering formation (paper, Sec. III-A.3 with eq. 7 read per action; see team/types.hpp):
/// the lexicographic optimum in three exact steps.
///  1. T*: the least latest start. A threshold T is feasible iff the pool (agents not pinned)
///     restricted to the pairs t_ik <= T covers every subteam's deficit d_k^a = l_k^a minus
///     what its pinned members cover; decided exactly on groups of agents with the same
///     capabilities and the same set of reachable subteams (groups.hpp). T* is the least
///     feasible threshold among the t_ik, found by binary search from the order-statistic
///     bound (the d-th earliest capable agent of each (k, a)), or the pinned members'
///     latest start if that is later.
///  2. The least total start of the members meeting the deficits, among t_ik <= T*. Only a
///     few agents can matter: a minimal cover holds at most c_k,tau = max_{a in tau} d_k^a
///     agents of capability set tau in subteam k, so at most U_tau = sum_k c_k,tau of type
///     tau overall; an agent of type tau in k that is not among the U_tau earliest of its
///     type for k can be swapped for an unused earlier one. The candidates are grouped by
///     (capabilities, start times) and solved exactly (groups.hpp).
///  3. Redundancy: from the agents left, arriving by T*, the most members such that every
///     needed action's count stays within max(u_k^a, what steps 1-2 already have), each
///     new member capable of a needed action; then their least total start. Same reduction
///     and solver.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "hulk/core/capacity.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/team/detail/groups.hpp"
#include "hulk/team/types.hpp"

namespace hulk::team::detail {

/// Per-request bounds derived once.
struct request_bounds {
  std::vector<capacity_vector> lower, upper, pinned_count, deficit;
  std::vector<std::uint64_t> needed, short_of;  // actions with l > 0, actions with d > 0
};

[[nodiscard]] inline std::uint64_t mask_of(const capacity_vector& v, std::size_t num_actions) {
  std::uint64_t m = 0;
  for (std::size_t a = 0; a < num_actions; ++a)
    if (v[a] > 0) m |= std::uint64_t{1} << a;
  return m;
}

[[nodiscard]] inline request_bounds derive_bounds(const formation_input& in,
                                                  const formation_options& opt) {
  request_bounds b;
  const std::size_t nk = in.requests.size();
  b.lower.resize(nk);
  b.upper.resize(nk);
  b.pinned_count.resize(nk);
  b.deficit.resize(nk);
  b.needed.resize(nk);
  b.short_of.resize(nk);
  for (std::size_t k = 0; k < nk; ++k) {
    const subteam_request& r = in.requests[k];
    b.lower[k] = r.lower;
    const bool derive = r.upper == capacity_vector{};
    for (std::size_t a = 0; a < in.num_actions; ++a) {
      const auto l = r.lower[a];
      const auto u = derive ? static_cast<capacity_vector::value_type>(
                                  std::floor((1.0 + opt.redundancy) * l + 0.5))
                            : r.upper[a];
      b.upper[k][a] = std::max(u, l);
    }
    for (std::size_t i : r.pinned)
      for (std::size_t a = 0; a < in.num_actions; ++a)
        if (in.caps[i].contains_index(a)) ++b.pinned_count[k][a];
    for (std::size_t a = 0; a < in.num_actions; ++a)
      b.deficit[k][a] =
          r.lower[a] > b.pinned_count[k][a]
              ? static_cast<capacity_vector::value_type>(r.lower[a] - b.pinned_count[k][a])
              : 0;
    b.needed[k] = mask_of(r.lower, in.num_actions);
    b.short_of[k] = mask_of(b.deficit[k], in.num_actions);
  }
  return b;
}

/// Groups the agents of `rows` by (capabilities, cost per subteam); `cost(i, k)` is
/// infinity where agent i may not join k.
template <class Cost>
[[nodiscard]] std::vector<agent_group> group_agents(const formation_input& in,
                                                    const std::vector<std::size_t>& rows,
                                                    std::size_t nk, Cost&& cost) {
  std::map<std::pair<std::uint64_t, std::vector<double>>, std::size_t> index;
  std::vector<agent_group> groups;
  std::vector<double> c(nk);
  for (std::size_t i : rows) {
    bool any = false;
    for (std::size_t k = 0; k < nk; ++k) {
      c[k] = cost(i, k);
      any = any || c[k] < infinity;
    }
    if (!any) continue;
    auto key = std::make_pair(in.caps[i].mask(), c);
    auto [it, fresh] = index.emplace(std::move(key), groups.size());
    if (fresh) groups.push_back({in.caps[i].mask(), {}, c});
    groups[it->second].agents.push_back(i);
  }
  return groups;
}

/// The candidates of steps 2 and 3: for each (k, type tau), the `budget[tau]` earliest
/// agents of `rows` of that type allowed at k (ties by row), where `per_k(k, caps)` > 0.
template <class Allowed, class PerK>
[[nodiscard]] std::vector<std::vector<char>> earliest_candidates(
    const formation_input& in, const std::vector<std::size_t>& rows, std::size_t nk,
    Allowed&& allowed, PerK&& per_k) {
  std::map<std::uint64_t, std::vector<std::size_t>> by_type;
  for (std::size_t i : rows) by_type[in.caps[i].mask()].push_back(i);
  std::vector<std::vector<char>> keep(in.caps.size(), std::vector<char>(nk, 0));
  std::vector<std::pair<double, std::size_t>> order;
  for (auto& [caps, agents] : by_type) {
    std::size_t budget = 0;
    for (std::size_t k = 0; k < nk; ++k) budget += per_k(k, caps);
    if (budget == 0) continue;
    for (std::size_t k = 0; k < nk; ++k) {
      if (per_k(k, caps) == 0) continue;
      order.clear();
      for (std::size_t i : agents)
        if (allowed(i, k))
          order.emplace_back(in.start(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)),
                             i);
      const std::size_t take = std::min(budget, order.size());
      std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(take),
                        order.end());
      for (std::size_t q = 0; q < take; ++q) keep[order[q].second][k] = 1;
    }
  }
  return keep;
}

/// Hands out the agents of each group to subteams by the solved counts.
inline void distribute(const std::vector<agent_group>& groups, const group_solution& s,
                       std::vector<std::vector<std::size_t>>& out) {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::size_t next = 0;
    for (std::size_t k = 0; k < s.count[g].size(); ++k)
      for (std::size_t c = 0; c < s.count[g][k]; ++c) out[k].push_back(groups[g].agents[next++]);
  }
}

[[nodiscard]] inline double start_of(const formation_input& in, std::size_t i, std::size_t k) {
  return in.start(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
}

/// Step 1 (see the file comment). Returns T* of the pool, or infinity when even every
/// finite pair cannot cover the deficits.
template <class = void>  // solves MILPs: compiled only where called
[[nodiscard]] time_point least_latest_start(const formation_input& in,
                                                   const request_bounds& b,
                                                   const std::vector<std::size_t>& pool,
                                                   time_point floor, formation_result& out) {
  const std::size_t nk = in.requests.size(), na = in.num_actions;
  auto relevant = [&](std::size_t i, std::size_t k) {
    return (in.caps[i].mask() & b.short_of[k]) != 0 && start_of(in, i, k) < infinity;
  };
  // Order-statistic bound and the candidate thresholds.
  time_point bound = -infinity;
  std::vector<double> times, capable;
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t a = 0; a < na; ++a) {
      const std::size_t d = b.deficit[k][a];
      if (d == 0) continue;
      capable.clear();
      for (std::size_t i : pool)
        if (in.caps[i].contains_index(a) && start_of(in, i, k) < infinity)
          capable.push_back(start_of(in, i, k));
      if (capable.size() < d) return infinity;
      std::nth_element(capable.begin(), capable.begin() + static_cast<std::ptrdiff_t>(d - 1),
                       capable.end());
      bound = std::max(bound, capable[d - 1]);
    }
  if (bound == -infinity) return floor;  // nothing to cover
  for (std::size_t i : pool)
    for (std::size_t k = 0; k < nk; ++k)
      if (relevant(i, k) && start_of(in, i, k) >= bound) times.push_back(start_of(in, i, k));
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  auto feasible = [&](double limit) {
    group_problem gp = covering_problem(na, b.deficit, b.short_of);
    gp.groups = group_agents(in, pool, nk, [&](std::size_t i, std::size_t k) {
      return relevant(i, k) && start_of(in, i, k) <= limit ? 0.0 : infinity;
    });
    const group_solution s = solve_groups(gp, group_objective::feasibility);
    out.milp_solves += s.milp_solves;
    return s.status == hulk::status::optimal;
  };
  // The pinned members' latest start is a floor on T*: if the pool covers by then, done.
  std::size_t lo = 0, hi = times.size();
  if (floor >= bound) {
    if (feasible(floor)) return floor;
    lo = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), floor) -
                                  times.begin());
  }
  if (lo >= times.size() || !feasible(times.back())) return infinity;
  hi = times.size() - 1;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (feasible(times[mid]))
      hi = mid;
    else
      lo = mid + 1;
  }
  return std::max(floor, times[hi]);
}

/// Covering formation, all three steps. `in` has been validated; pinned members are
/// disjoint and can reach their subteams.
template <class = void>  // solves MILPs: compiled only where called
[[nodiscard]] formation_result form_covering(const formation_input& in,
                                                    const formation_options& opt) {
  formation_result out;
  const std::size_t n = in.caps.size(), nk = in.requests.size(), na = in.num_actions;
  out.subteams.assign(nk, {});
  out.subteam_of.assign(n, -1);
  const request_bounds b = derive_bounds(in, opt);
  std::vector<char> taken(n, 0);
  time_point floor = 0.0;
  double pinned_total = 0.0;
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t i : in.requests[k].pinned) {
      taken[i] = 1;
      floor = std::max(floor, start_of(in, i, k));
      pinned_total += start_of(in, i, k);
    }
  std::vector<std::size_t> pool;
  for (std::size_t i = 0; i < n; ++i)
    if (!taken[i]) pool.push_back(i);
  // Step 1.
  const time_point t_star = least_latest_start(in, b, pool, floor, out);
  if (!(t_star < infinity)) {
    out.status = hulk::status::infeasible;
    out.message =
        "the fleet cannot cover every subteam's lower bounds (agents that can get there, each in "
        "one subteam)";
    return out;
  }
  // Step 2.
  std::vector<std::vector<std::size_t>> core(nk);
  {
    auto allowed = [&](std::size_t i, std::size_t k) {
      return (in.caps[i].mask() & b.short_of[k]) != 0 && start_of(in, i, k) <= t_star;
    };
    auto per_k = [&](std::size_t k, std::uint64_t caps) {
      std::size_t c = 0;
      for (std::size_t a = 0; a < na; ++a)
        if (((caps >> a) & 1u) != 0) c = std::max<std::size_t>(c, b.deficit[k][a]);
      return c;
    };
    const auto keep = earliest_candidates(in, pool, nk, allowed, per_k);
    group_problem gp = covering_problem(na, b.deficit, b.short_of);
    gp.groups = group_agents(in, pool, nk, [&](std::size_t i, std::size_t k) {
      return keep[i][k] ? start_of(in, i, k) : infinity;
    });
    const group_solution s = solve_groups(gp, group_objective::min_cost);
    out.milp_solves += s.milp_solves;
    if (s.status != hulk::status::optimal) {
      out.status = hulk::status::numerical_error;
      out.message = "the exact least-total-start step failed numerically";
      return out;
    }
    distribute(gp.groups, s, core);
  }
  out.latest_start = t_star;
  out.total_start = pinned_total;
  std::vector<capacity_vector> have = b.pinned_count;
  for (std::size_t k = 0; k < nk; ++k) {
    for (std::size_t i : in.requests[k].pinned)
      out.subteams[k].push_back({in.ids[i], i, start_of(in, i, k), false, true, 0});
    for (std::size_t i : core[k]) {
      taken[i] = 1;
      out.subteams[k].push_back({in.ids[i], i, start_of(in, i, k), false, false, 0});
      out.total_start += start_of(in, i, k);
      for (std::size_t a = 0; a < na; ++a)
        if (in.caps[i].contains_index(a)) ++have[k][a];
    }
  }
  // Step 3.
  if (opt.fill_redundancy) {
    std::vector<capacity_vector> room(nk);
    bool any = false;
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t a = 0; a < na; ++a)
        if (((b.needed[k] >> a) & 1u) != 0) {
          room[k][a] = static_cast<capacity_vector::value_type>(
              std::max(b.upper[k][a], have[k][a]) - have[k][a]);
          any = any || room[k][a] > 0;
        }
    if (any) {
      std::vector<std::size_t> rest;
      for (std::size_t i : pool)
        if (!taken[i]) rest.push_back(i);
      auto per_k = [&](std::size_t k, std::uint64_t caps) {
        std::size_t r = 0;
        bool first = true;
        for (std::size_t a = 0; a < na; ++a)
          if (((caps & b.needed[k]) >> a & 1u) != 0) {
            r = first ? room[k][a] : std::min<std::size_t>(r, room[k][a]);
            first = false;
          }
        return first ? std::size_t{0} : r;
      };
      auto allowed = [&](std::size_t i, std::size_t k) {
        return per_k(k, in.caps[i].mask()) > 0 && start_of(in, i, k) <= t_star;
      };
      const auto keep = earliest_candidates(in, rest, nk, allowed, per_k);
      group_problem gp;
      gp.num_actions = na;
      gp.num_subteams = nk;
      gp.at_least.assign(nk, {});
      gp.at_most = room;
      gp.limited = b.needed;
      gp.useful = b.needed;
      gp.groups = group_agents(in, rest, nk, [&](std::size_t i, std::size_t k) {
        return keep[i][k] ? start_of(in, i, k) : infinity;
      });
      const group_solution s = solve_groups(gp, group_objective::max_members);
      out.milp_solves += s.milp_solves;
      if (s.status == hulk::status::optimal) {
        std::vector<std::vector<std::size_t>> extra(nk);
        distribute(gp.groups, s, extra);
        for (std::size_t k = 0; k < nk; ++k)
          for (std::size_t i : extra[k]) {
            out.subteams[k].push_back({in.ids[i], i, start_of(in, i, k), true, false, 0});
            ++out.redundant;
          }
      }
    }
  }
  for (std::size_t k = 0; k < nk; ++k) {
    for (member& m : out.subteams[k]) {
      out.subteam_of[m.index] = static_cast<int>(k);
      m.role = 0;
      for (std::size_t a = 0; a < na; ++a)
        if (((b.needed[k] >> a) & 1u) != 0 && in.caps[m.index].contains_index(a)) {
          m.role = a;
          break;
        }
    }
    std::sort(out.subteams[k].begin(), out.subteams[k].end(),
              [](const member& x, const member& y) { return x.index < y.index; });
  }
  out.status = hulk::status::optimal;
  return out;
}

}  // namespace hulk::team::detail
