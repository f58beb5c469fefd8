#pragma once
/// @file
/// The exact MILP of case 1 (paper, Sec. III-B: "variants of the multi-vehicle routing
/// problem formulated as a MILP by enforcing the collaborative actions at each location";
/// the paper omits the formulation, this is ours). For agents i, jobs j, team sizes k:
///
///   y_ij in {0,1}       agent i serves job j (only for capable i)
///   x_i0j, x_ijl in {0,1}  agent i goes from its start to j, from j to l (its route)
///   z_jk in {0,1}       job j is served by exactly k agents, k in [n_j, K_j]
///   T_j >= t_nb         start of job j (t_nb: the not-before time);  C  makespan
///
///   min C
///   sum_i y_ij = sum_k k z_jk,  sum_k z_jk = 1                   (team size, n_j <= k)
///   x_i0j + sum_l x_ilj = y_ij,  sum_l x_ijl <= y_ij,  sum_j x_i0j <= 1   (one route each)
///   T_j >= a_ij y_ij                  (a_ij: ready + T_nav of agent i from its start to s_j)
///   T_l >= T_j + sum_k eta_jk z_jk + tau_ijl - M (1 - x_ijl)   (tau_ijl: T_nav of i, s_j to s_l)
///   C >= T_j + sum_k eta_jk z_jk,  C <= UB
///
/// All team members are present at T_j (synchronous start) because each member's arrival
/// is bounded by the route constraints. Durations are > 0, so the time constraints also
/// rule out sub-tours (Miller-Tucker-Zemlin style). With E_l the earliest possible start of
/// job l (max of its n_l-th capable arrival and t_nb), E_l <= T_l <= UB - min_k eta_lk and
/// the leg's M = UB - E_l + tau_ijl, valid because every T_j + eta_j <= C <= UB. There are
/// up to |N| J^2 route variables (none for a leg the navigation model cannot travel), as the
/// paper's complexity analysis (Sec. III-D) counts.

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "hulk/coordinate/detail/routing_core.hpp"
#include "hulk/milp/builder.hpp"
#include "hulk/milp/model.hpp"

namespace hulk::coordinate::detail {

struct routing_milp {
  milp::model model{};
  std::vector<std::size_t> y_col{};  ///< agent x job, no_index when not capable
  std::vector<std::size_t> t_col{};  ///< per job
  std::size_t c_col = 0;
};

/// Builds the model above; `upper_bound` is a known makespan (from the heuristic).
/// `tolerance` widens that bound so that the heuristic's own schedule stays feasible.
[[nodiscard]] inline routing_milp build_routing_milp(const routing_instance& in, double upper_bound,
                                                     double tolerance) {
  const std::size_t N = in.num_agents, J = in.num_jobs;
  routing_milp out;
  milp::model_builder b("collaborative_routing");
  auto capable = [&](std::size_t i, std::size_t j) {
    const auto& c = in.jobs[j].capable;
    return std::binary_search(c.begin(), c.end(), i);
  };
  const double ub = upper_bound * (1.0 + tolerance) + tolerance;
  // Earliest possible start of each job (its n_j-th capable arrival) and shortest duration:
  // they bound T_j and give each leg its own, smaller big-M.
  std::vector<double> earliest(J, 0.0), shortest(J, 0.0);
  for (std::size_t j = 0; j < J; ++j) {
    std::vector<double> arr;
    for (std::size_t i : in.jobs[j].capable) arr.push_back(in.arrival0(i, j));
    std::sort(arr.begin(), arr.end());
    if (arr.size() >= in.jobs[j].required) earliest[j] = arr[in.jobs[j].required - 1];
    earliest[j] = std::max(earliest[j], in.not_before);
    shortest[j] = *std::min_element(in.jobs[j].eta.begin(), in.jobs[j].eta.end());
  }

  out.y_col.assign(N * J, no_index);
  std::vector<std::size_t> x0(N * J, no_index), x(N * J * J, no_index);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < J; ++j) {
      if (!capable(i, j)) continue;
      out.y_col[i * J + j] =
          b.add_variable({.upper = 1,
                          .integer = true,
                          .name = "y_" + std::to_string(i) + "_" + std::to_string(j)});
      x0[i * J + j] = b.add_variable({.upper = 1,
                                      .integer = true,
                                      .name = "s_" + std::to_string(i) + "_" + std::to_string(j)});
    }
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t a = 0; a < J; ++a)
      for (std::size_t l = 0; l < J; ++l)
        if (a != l && capable(i, a) && capable(i, l) && in.leg(i, a, l) < infinity)
          x[(i * J + a) * J + l] =
              b.add_variable({.upper = 1,
                              .integer = true,
                              .name = "x_" + std::to_string(i) + "_" + std::to_string(a) + "_" +
                                      std::to_string(l)});
  std::vector<std::size_t> z_first(J);
  for (std::size_t j = 0; j < J; ++j) {
    z_first[j] = b.num_cols();
    for (std::size_t m = 0; m < in.jobs[j].eta.size(); ++m)
      (void)b.add_variable(
          {.upper = 1,
           .integer = true,
           .name = "z_" + std::to_string(j) + "_" + std::to_string(in.jobs[j].required + m)});
  }
  out.t_col.resize(J);
  for (std::size_t j = 0; j < J; ++j)
    out.t_col[j] = b.add_variable({.lower = std::min(earliest[j], ub),
                                   .upper = std::max(earliest[j], ub - shortest[j]),
                                   .name = "T_" + std::to_string(j)});
  out.c_col = b.add_variable({.upper = ub, .cost = 1.0, .name = "C"});

  std::vector<milp::term> row;
  auto duration_terms = [&](std::size_t j, double sign) {
    for (std::size_t m = 0; m < in.jobs[j].eta.size(); ++m)
      row.push_back({z_first[j] + m, sign * in.jobs[j].eta[m]});
  };
  for (std::size_t j = 0; j < J; ++j) {
    row.clear();
    for (std::size_t i = 0; i < N; ++i)
      if (out.y_col[i * J + j] != no_index) row.push_back({out.y_col[i * J + j], 1.0});
    for (std::size_t m = 0; m < in.jobs[j].eta.size(); ++m)
      row.push_back({z_first[j] + m, -static_cast<double>(in.jobs[j].required + m)});
    (void)b.add_row(0.0, row, 0.0, "team_" + std::to_string(j));
    row.clear();
    for (std::size_t m = 0; m < in.jobs[j].eta.size(); ++m) row.push_back({z_first[j] + m, 1.0});
    (void)b.add_row(1.0, row, 1.0, "size_" + std::to_string(j));
    row.clear();
    row.push_back({out.c_col, 1.0});
    row.push_back({out.t_col[j], -1.0});
    duration_terms(j, -1.0);
    (void)b.add_row(0.0, row, infinity, "makespan_" + std::to_string(j));
  }
  for (std::size_t i = 0; i < N; ++i) {
    row.clear();
    for (std::size_t j = 0; j < J; ++j)
      if (x0[i * J + j] != no_index) row.push_back({x0[i * J + j], 1.0});
    if (!row.empty()) (void)b.add_row(-infinity, row, 1.0, "leave_" + std::to_string(i));
    for (std::size_t j = 0; j < J; ++j) {
      const std::size_t y = out.y_col[i * J + j];
      if (y == no_index) continue;
      row.clear();
      row.push_back({x0[i * J + j], 1.0});
      for (std::size_t a = 0; a < J; ++a)
        if (x[(i * J + a) * J + j] != no_index) row.push_back({x[(i * J + a) * J + j], 1.0});
      row.push_back({y, -1.0});
      (void)b.add_row(0.0, row, 0.0, "in_" + std::to_string(i) + "_" + std::to_string(j));
      row.clear();
      for (std::size_t l = 0; l < J; ++l)
        if (x[(i * J + j) * J + l] != no_index) row.push_back({x[(i * J + j) * J + l], 1.0});
      row.push_back({y, -1.0});
      (void)b.add_row(-infinity, row, 0.0, "out_" + std::to_string(i) + "_" + std::to_string(j));
      (void)b.add_row(0.0, {{out.t_col[j], 1.0}, {y, -in.arrival0(i, j)}}, infinity,
                      "arrive_" + std::to_string(i) + "_" + std::to_string(j));
      for (std::size_t l = 0; l < J; ++l) {
        const std::size_t arc = x[(i * J + j) * J + l];
        if (arc == no_index) continue;
        row.clear();
        row.push_back({out.t_col[l], 1.0});
        row.push_back({out.t_col[j], -1.0});
        duration_terms(j, -1.0);
        // With the arc off, T_l - T_j - eta_j >= earliest_l - UB always holds.
        const double leg = in.leg(i, j, l);
        const double big_m = std::max(0.0, ub - earliest[l] + leg);
        row.push_back({arc, -big_m});
        (void)b.add_row(
            leg - big_m, row, infinity,
            "leg_" + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(l));
      }
    }
  }
  out.model = b.build();
  return out;
}

/// Earliest schedule for fixed teams, with jobs taken in `order` (which must be consistent
/// with every agent's sequence, e.g. sorted by start times). Fills starts and teams.
inline void schedule_fixed_teams(const routing_instance& in, std::span<const std::size_t> order,
                                 const std::vector<std::vector<std::size_t>>& teams,
                                 routing_schedule& out) {
  const std::size_t N = in.num_agents, J = in.num_jobs;
  std::vector<double> avail(in.ready);
  std::vector<std::size_t> at(N, no_index);
  out.order.assign(order.begin(), order.end());
  out.extra.assign(J, 0);
  out.start.assign(J, infinity);
  out.team_size.assign(J, 0);
  out.team_offset.resize(J + 1);
  out.team_offset[0] = 0;
  for (std::size_t j = 0; j < J; ++j) out.team_offset[j + 1] = out.team_offset[j] + in.max_team(j);
  out.team.assign(out.team_offset[J], no_index);
  out.makespan = 0.0;
  out.total = 0.0;
  for (std::size_t j : order) {
    const std::size_t k = teams[j].size();
    double start = in.not_before;
    for (std::size_t i : teams[j])
      start =
          std::max(start, at[i] == no_index ? in.arrival0(i, j) : avail[i] + in.leg(i, at[i], j));
    const double end = start + in.jobs[j].eta[k - in.jobs[j].required];
    for (std::size_t i : teams[j]) {
      avail[i] = end;
      at[i] = j;
    }
    out.start[j] = start;
    out.team_size[j] = k;
    out.extra[j] = k - in.jobs[j].required;
    std::copy(teams[j].begin(), teams[j].end(),
              out.team.begin() + static_cast<std::ptrdiff_t>(out.team_offset[j]));
    out.makespan = std::max(out.makespan, end);
    out.total += end;
  }
}

}  // namespace hulk::coordinate::detail
