#pragma once
/// @file
/// The C-MILP baselines of the paper (Sec. V-C, baselines I and II) as fleet planners: at
/// every replan one complete MILP over every usable agent and the ready tasks, without HULK's
/// receding-horizon search and subteam formation (C-MILP-1: agents x tasks, "similar to
/// Torreno 2017 and Luo 2021"), or directly over agents x known subtasks, without the
/// hierarchy (C-MILP-2). Only hulk's MILP layer is used; nothing of assign/'s search or of
/// team/ (the task requirement and the duration estimate are the library's own functions of
/// assign/estimate.hpp, which fleet/problem.hpp brings).
///
/// Input (both levels). Ready tasks: pending entries whose every predecessor is not pending;
/// an executing predecessor delays the start to its expected end. Plannable agents: not
/// `unavailable`, finite availability, not a member of an existing subteam (those keep their
/// task; existing subteams are never extended). A together group is modelled only when every
/// pending member is ready and coverable now; its members then start together or not at all.
/// Times are relative to `now`; arrival_im = max(now, available_i) + T_nav(i, x_hat_i, centre
/// of m) - now.
///
/// C-MILP-1 (level `tasks`). Binaries x_im (candidate i serves task m), y_m (m starts now),
/// continuous S_m in [ready_m, S_max], z in [0, S_max + max_m D_m]. Rows:
///   coverage      sum_i cap_ia x_im >= q_ma y_m     for every needed action a
///   member        sum_i x_im <= |C_m| y_m            (x_im <= y_m, aggregated: one row)
///   arrival       S_m >= arrival_im x_im + ready_m (1 - x_im)   (big M = arrival - ready)
///   makespan      z >= S_m + D_m - (S_max + D_m)(1 - y_m)
///   one task      sum_m x_im <= 1                    for agents that are candidates twice
///   together      y_m = y_m', S_m = S_m'             within a together group
/// minimise W sum_m (1 - y_m) + z with W = S_max + max D + 1 > any makespan, so one more
/// started task always wins. q_ma = max n_j of action a (`assign::make_profile`); D_m =
/// `assign::estimate_duration` at exactly that capacity (the work of each action shared by
/// its q_ma members, at least the longest subtask, plus the travel inside the region and, for
/// a task with hidden subtasks, the sweep of its area): the team's real size is a decision,
/// the estimate takes the smallest team that covers.
///
/// C-MILP-2 (level `subtasks`). Only detected subtasks (the trailing `estimated_subtasks` of a
/// `fleet_task` are skipped); a task without a detected subtask is invisible and never planned,
/// which is where this baseline loses success on tasks with hidden subtasks (the paper's
/// point). Binaries x_ij (candidate i serves subtask j, capable of a_j), w_im (i works in m),
/// y_m; S_m and z as above. Rows: coverage sum_i x_ij >= n_j y_m; x_ij <= w_im(j) (aggregated
/// per agent and task: sum_j x_ij <= J_i w_im); w_im <= y_m (aggregated as above); arrival as
/// above with w; one task sum_m w_im <= 1; load z >= S_m + sum_j d_j x_ij -
/// S_max (1 - w_im) with d_j = eta(n_j, a_j, n_j) (an agent serves its subtasks one after the
/// other; S_max is a valid big M because x_ij = 0 when w_im = 0); together as above.
///
/// Reading the solution. One new team per started task, ids first_new_team, +1, ... in
/// task-id order; members: the x_im = 1 (C-MILP-1) or the w_im = 1 that serve a subtask
/// (C-MILP-2); start = the latest of the ready time and the members' arrivals (the same for
/// a together group), end = start + D_m (C-MILP-1) or + the largest member load (C-MILP-2).
/// Coverage is checked again after rounding; a team that fails it is dropped with its
/// together partners (`message` says so). `unassignable`: pending tasks whose requirement at
/// the level exceeds what the usable fleet (existing subteams included) can perform.
///
/// Simplifications relative to a complete MILP with full sequencing. The model plans the
/// next task of every agent only (each agent in at most one task) and relies on the
/// coordinator's replanning (a half of the plan done, a new mission, a failure) for the
/// sequence; the poset enters as ready times and together groups, not as sequencing rows.
/// Candidates: for each (task, needed action) only the `candidates_per_need * q_ma` capable
/// agents that arrive earliest (per subtask, `candidates_per_need * n_j`, for C-MILP-2), which
/// keeps the dense model small; a task that its candidates cannot cover is not started.
/// C-MILP-2 ignores the synchronisation of the n_j agents of one subtask (each member's load
/// is summed on its own).
///
/// Complexity: C-MILP-1 has 2M + 1 + sum_m |C_m| columns and at most M (A + 2) + sum_m |C_m|
/// + N rows (|C_m| <= candidates_per_need * sum_a q_ma); C-MILP-2 adds one column per
/// (subtask, candidate), one coverage row per subtask and one row per (task, candidate). The
/// aggregated rows trade LP strength for size: hulk's solver is dense, and its time per pivot
/// grows with rows x columns. The solver is the `MilpSolver` S (hulk's dense branch and
/// bound by default) under `limits`: by default 2000 nodes and 2 s per call, the incumbent
/// returned with the limit's status; `work` counts branch-and-bound nodes.

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hulk/baseline/detail/c_milp_model.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/fleet/concepts.hpp"
#include "hulk/fleet/problem.hpp"
#include "hulk/fleet/types.hpp"
#include "hulk/milp/backend.hpp"
#include "hulk/milp/concepts.hpp"
#include "hulk/milp/result.hpp"

namespace hulk::baseline {

struct c_milp_options {
  c_milp_level level = c_milp_level::tasks;  ///< tasks: C-MILP-1; subtasks: C-MILP-2
  /// Per solve: 2000 branch-and-bound nodes and 2 s wall clock by default.
  milp::solver_limits limits{.time_limit = 2.0, .node_limit = 2000};
  /// Candidates per (task, action) need: this times q_ma (per subtask: times n_j).
  std::size_t candidates_per_need = 3;
  /// A binary counts as 1 above this value when the solution is read back.
  double rounding_threshold = 0.5;
};

/// hulk's dense solver as the baselines run it by default: most-fractional branching, no
/// root cuts, the diving heuristic every 5 nodes. Measured on 80-agent / 10-task replans
/// (C-MILP-2, about 450 columns), the solver's defaults (reliability branching with strong
/// branching, Gomory cuts) spent the 2 s on the root and returned no incumbent; these
/// settings return one within the budget. Pass a configured `dense_solver` to override.
[[nodiscard]] inline milp::milp_options c_milp_dense_options() {
  milp::milp_options o;
  o.branching = milp::branching_rule::most_fractional;
  o.cuts = false;
  o.heuristic_frequency = 5;
  return o;
}

namespace detail {
template <class S>
[[nodiscard]] S default_backend() {
  if constexpr (std::same_as<S, milp::dense_solver>)
    return milp::dense_solver(c_milp_dense_options());
  else
    return S{};
}
}  // namespace detail

/// The C-MILP-1 / C-MILP-2 planner (see the file comment). Models `fleet::FleetPlanner`.
template <milp::MilpSolver S = milp::dense_solver>
class c_milp_planner {
 public:
  c_milp_planner() : solver_(detail::default_backend<S>()) {}
  explicit c_milp_planner(c_milp_options options, S solver = detail::default_backend<S>())
      : opt_(std::move(options)), solver_(std::move(solver)) {}

  template <class T, class A, class F, class Nav>
  [[nodiscard]] fleet::fleet_plan plan(const assign::assignment_problem<T, A, F, Nav>& problem) {
    if (opt_.candidates_per_need == 0) throw invalid_argument("c_milp planner: candidates_per_need must be >= 1");
    const detail::cm_instance in = detail::make_instance(problem, opt_.level, opt_.candidates_per_need);
    fleet::fleet_plan out;
    out.unassignable = in.unassignable;
    if (in.tasks.empty()) {
      out.status = in.pending == 0 ? status::optimal : status::infeasible;
      out.message = in.pending == 0 ? "nothing pending" : "no ready task can start now";
      return out;
    }
    const detail::cm_model cm = detail::build_model(in);
    const milp::solve_result r = solver_.solve(cm.model, opt_.limits);
    out.work = r.nodes;
    if (!r.has_incumbent || r.status == status::invalid_input) {
      out.status = r.status == status::invalid_input ? status::numerical_error : r.status;
      if (out.status == status::optimal) out.status = status::numerical_error;
      out.message = "c_milp: no incumbent (" + std::string(to_string(r.status)) + ")" +
                    (r.message.empty() ? "" : ": " + r.message);
      return out;
    }
    read_solution(problem, in, cm, r, out);
    return out;
  }

  [[nodiscard]] const c_milp_options& options() const noexcept { return opt_; }
  [[nodiscard]] const S& solver() const noexcept { return solver_; }

 private:
  struct started {
    std::size_t task;
    std::vector<std::size_t> members;  ///< Agent rows
    double ready = 0.0;                ///< Latest of the ready time and the arrivals
    double length = 0.0;
    bool covered = true;
  };

  template <class Problem>
  void read_solution(const Problem& problem, const detail::cm_instance& in, const detail::cm_model& cm,
                     const milp::solve_result& r, fleet::fleet_plan& out) const {
    const auto on = [&](std::size_t col) { return r.x[static_cast<Eigen::Index>(col)] > opt_.rounding_threshold; };
    std::vector<started> teams;
    std::vector<char> used(in.agents.size(), 0);
    for (std::size_t t = 0; t < in.tasks.size(); ++t) {
      if (!on(cm.y[t])) continue;
      const detail::cm_task& task = in.tasks[t];
      started s{t, {}, task.ready, 0.0, true};
      capacity_vector have;
      std::vector<std::size_t> served(task.subtasks.size(), 0);
      for (std::size_t c = 0; c < task.candidates.size(); ++c) {
        double load = 0.0;
        bool member = false;
        if (in.level == c_milp_level::tasks) {
          member = on(cm.x[t][c]);
        } else if (on(cm.w[t][c])) {
          for (std::size_t j = 0; j < task.subtasks.size(); ++j) {
            const std::size_t col = cm.xs[t][j][c];
            if (col == detail::no_column || !on(col)) continue;
            member = true;
            ++served[j];
            load += task.subtasks[j].duration;
          }
        }
        if (!member) continue;
        const std::size_t row = task.candidates[c];
        if (used[row] != 0) s.covered = false;  // in two tasks: the rounding broke a row
        used[row] = 1;
        s.members.push_back(row);
        s.ready = std::max(s.ready, task.arrival[c]);
        s.length = std::max(s.length, load);
        for (std::size_t q = 0; q < in.num_actions; ++q) have[q] += in.agents[row].caps.contains_index(q);
      }
      if (in.level == c_milp_level::tasks) {
        s.length = task.duration;
        s.covered = s.covered && task.requirement.fits_in(have);
      } else {
        for (std::size_t j = 0; j < task.subtasks.size(); ++j)
          s.covered = s.covered && served[j] >= task.subtasks[j].required;
      }
      teams.push_back(std::move(s));
    }
    // Together groups: one common start; a group with an uncovered member is dropped whole.
    std::map<int, double> group_start;
    std::map<int, bool> group_covered;
    for (const started& s : teams) {
      const int g = in.tasks[s.task].group;
      if (g < 0) continue;
      group_start[g] = std::max(group_start[g], s.ready);
      const auto it = group_covered.emplace(g, true).first;
      it->second = it->second && s.covered;
    }
    std::size_t dropped = 0;
    double makespan = 0.0;
    team_id next = problem.first_new_team;
    for (const started& s : teams) {
      const detail::cm_task& task = in.tasks[s.task];
      const bool ok = s.covered && (task.group < 0 || group_covered.at(task.group));
      if (!ok) {
        ++dropped;
        continue;
      }
      const double begin = task.group < 0 ? s.ready : group_start.at(task.group);
      fleet::planned_team pt;
      pt.id = next;
      next = team_id{next.value() + 1};
      pt.tasks = {task.id};
      for (std::size_t row : s.members) pt.members.push_back(in.agents[row].id);
      pt.start = {in.now + begin};
      pt.end = {in.now + begin + s.length};
      makespan = std::max(makespan, pt.end.front());
      out.teams.push_back(std::move(pt));
    }
    out.predicted_makespan = out.teams.empty() ? infinity : makespan;
    if (out.teams.empty()) {
      out.status = dropped > 0 ? status::numerical_error : status::infeasible;
      out.message = dropped > 0 ? "c_milp: every team failed the coverage check after rounding"
                                : "c_milp: no ready task can start now";
      return;
    }
    out.status = r.status;
    if (dropped > 0)
      out.message = "c_milp: " + std::to_string(dropped) + " team(s) failed the coverage check after rounding";
  }

  c_milp_options opt_{};
  S solver_{};
};

static_assert(fleet::FleetPlanner<c_milp_planner<>>);

}  // namespace hulk::baseline
