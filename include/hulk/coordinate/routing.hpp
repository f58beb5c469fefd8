#pragma once
/// @file
/// Case 1 of Sec. III-B (static and known subtasks, e.g. delivery): collaborative routing.
/// Every subtask j needs at least n_j agents capable of a_j at s_j at the same time for
/// eta(k) seconds (k the team size); the plans minimize the task's makespan T_k.
///
/// Two planners share one model (detail/routing_core.hpp):
///  - a heuristic for the experiment sizes (25 agents, 20 subtasks): serial schedule
///    generation (teams of the earliest capable arrivals, sized n_j plus a chosen number of
///    extra agents), greedy earliest-completion construction, first-improvement local search
///    over job order and team sizes, and iterated seeded perturbations;
///  - the exact MILP of detail/routing_milp.hpp, solved by hulk::milp for small instances,
///    with the heuristic's makespan as its upper bound.
/// The gap is reported against the MILP bound when the MILP ran and otherwise against a
/// combinatorial lower bound (arrival of the n_j-th capable agent; workload per action set).
/// Both take their travel times from the problem's navigation model ("the constraints are
/// formulated according to the navigation model of each agent"), and both start no subtask
/// before the problem's `not_before`, so the makespan and bound include that wait.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/detail/routing_core.hpp"
#include "hulk/coordinate/detail/routing_milp.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/milp/result.hpp"
#include "hulk/milp/solve.hpp"
#include "hulk/task/duration.hpp"

namespace hulk::coordinate {

enum class routing_method {
  automatic,  ///< The MILP when the instance is within the `exact_max_*` limits, else the heuristic
  heuristic,  ///< The heuristic only
  exact,      ///< The MILP whatever the size (after the heuristic, which gives its bound)
};

/// Knobs of case 1. Defaults are sized for the experiments (docs/scenario.md: ~13 delivery
/// subtasks, subteams of up to 25 agents) and the < 20 ms per call target.
struct routing_options {
  routing_method method = routing_method::automatic;
  /// Agents beyond n_j a team may get (the duration saturates, Remark 2).
  std::size_t max_extra_agents = 2;
  std::size_t max_evaluations = 8000;    ///< Heuristic budget: schedule decodings per call
  std::size_t perturbation_moves = 3;    ///< Random relocations per restart of the local search
  std::uint64_t seed = 1;                ///< Of the perturbations (the result is deterministic)
  double tolerance = 1e-9;               ///< Makespan differences below this are ties (s)
  std::size_t exact_max_agents = 4;      ///< `automatic` uses the MILP up to this many agents
  std::size_t exact_max_subtasks = 4;    ///< ... and this many pending subtasks
  std::size_t exact_max_columns = 400;   ///< ... and this many MILP columns
  std::size_t exact_node_limit = 20000;  ///< Branch-and-bound nodes per MILP solve
  milp::milp_options milp{};
};

/// One planned subtask: its team and synchronous start.
struct routing_assignment {
  subtask_id subtask{};
  time_point start = 0.0;  ///< Absolute
  duration length = 0.0;   ///< eta(n_j, a_j, |team|)
  std::vector<agent_id> team{};
};

template <int Dim = 2>
struct [[nodiscard]] routing_result {
  /// optimal (MILP proved it), feasible (heuristic), infeasible (some pending subtask has
  /// fewer than n_j capable live agents: see `unservable`; the others are still planned).
  hulk::status status = hulk::status::feasible;
  std::vector<agent_plan<Dim>> plans{};        ///< One per live agent, in problem order
  std::vector<routing_assignment> schedule{};  ///< Planned subtasks by start time
  duration makespan = 0.0;  ///< From the call to the end of the last subtask (incl. started ones)
  duration bound = 0.0;     ///< Lower bound on the optimal makespan
  double gap = 0.0;         ///< (makespan - bound) / makespan
  std::vector<subtask_id> unservable{};
  bool exact = false;                                      ///< The MILP was solved
  hulk::status milp_status = hulk::status::invalid_input;  ///< Its outcome, if it ran
  std::size_t evaluations = 0;                             ///< Heuristic decodings
  std::size_t milp_nodes = 0;
  std::size_t milp_rows = 0;
  std::size_t milp_cols = 0;
};

namespace detail {

/// The routing arrays of some agents of a problem (`members`, problem indices): where and
/// when each is free, relative to the call, and its travel class (agents of one class share
/// leg tables: under a speed-only model, those of one maximum speed).
template <int Dim>
struct routing_crew {
  using vector = Eigen::Matrix<double, Dim, 1>;
  std::vector<std::size_t> members{};
  std::vector<vector> start{};
  std::vector<double> ready{};
  std::vector<std::size_t> travel_class{};
};

template <class Problem>
[[nodiscard]] auto make_crew(const Problem& p, std::vector<std::size_t> members) {
  constexpr int Dim = Problem::dimension;
  using agent = typename Problem::agent_type;
  using nav_agent = navigation_agent_t<Dim, typename Problem::agent_data>;
  routing_crew<Dim> c;
  c.members = std::move(members);
  std::vector<double> speeds;
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    const agent& a = p.agents[c.members[i]];
    c.start.push_back(a.free_pos);
    c.ready.push_back(std::max(0.0, a.free_at - p.now));
    if constexpr (speed_only_navigation<typename Problem::navigation_model, nav_agent,
                                        typename agent::vector>) {
      const double v = agent_traits<nav_agent>::max_speed(navigation_agent(a));
      const auto it = std::find(speeds.begin(), speeds.end(), v);
      c.travel_class.push_back(static_cast<std::size_t>(it - speeds.begin()));
      if (it == speeds.end()) speeds.push_back(v);
    } else {
      c.travel_class.push_back(i);
    }
  }
  return c;
}

/// The routing instance of `jobs` at `location` for `crew`, with the problem's navigation
/// model and not-before time.
template <class Problem, class Nav>
[[nodiscard]] routing_instance make_instance(
    const Problem& p, const Nav& nav, const routing_crew<Problem::dimension>& crew,
    std::span<const Eigen::Matrix<double, Problem::dimension, 1>> location,
    std::vector<routing_job> jobs) {
  using vector = Eigen::Matrix<double, Problem::dimension, 1>;
  auto travel = [&](std::size_t i, const vector& from, const vector& to) {
    return travel_time_of(nav, p.agents[crew.members[i]], from, to);
  };
  return make_routing_instance<vector>(crew.start, crew.ready, location, std::move(jobs),
                                       crew.travel_class, travel,
                                       std::max(0.0, p.not_before - p.now));
}

/// The routing job of subtask `s` for `crew`: its capable agents are the members that can
/// perform a_j and reach s_j; durations for k = n_j .. n_j + max_extra (capped by the capable
/// agents). When fewer than n_j are capable, the job has no durations. Throws
/// `hulk::invalid_argument` for a duration that is not positive and finite.
template <class Problem, class Nav>
[[nodiscard]] routing_job make_job(const Problem& p, const Nav& nav,
                                   const routing_crew<Problem::dimension>& crew,
                                   const subtask_state<Problem::dimension>& s,
                                   std::size_t max_extra, const char* who) {
  routing_job job;
  job.required = std::max<std::size_t>(1, s.required);
  job.group = action_index(s.action);
  for (std::size_t i = 0; i < crew.members.size(); ++i) {
    const auto& a = p.agents[crew.members[i]];
    if (a.caps.contains(s.action) && travel_time_of(nav, a, crew.start[i], s.location) < infinity)
      job.capable.push_back(i);
  }
  if (job.capable.size() < job.required) return job;
  const std::size_t kmax = std::min(job.capable.size(), job.required + max_extra);
  for (std::size_t k = job.required; k <= kmax; ++k) {
    const duration d = (*p.eta)(job.required, action_index(s.action), k);
    if (!(d > 0.0) || d == infinity)
      throw invalid_argument(std::string(who) + ": the duration of subtask " +
                             std::to_string(s.id.value()) + " with " + std::to_string(k) +
                             " agents is not a positive finite number");
    job.eta.push_back(d);
  }
  return job;
}

template <int Dim>
struct routing_setup {
  std::vector<std::size_t> agent_of{};  ///< instance agent -> problem index
  std::vector<std::size_t> job_of{};    ///< instance job -> problem subtask index
  std::vector<subtask_id> unservable{};
  routing_instance instance{};
};

/// The pending subtasks of `p` and its live agents as a routing instance.
template <class Problem, class Nav>
[[nodiscard]] routing_setup<Problem::dimension> make_setup(const Problem& p, const Nav& nav,
                                                           std::size_t max_extra) {
  constexpr int Dim = Problem::dimension;
  const char* who = "collaborative routing";
  check_problem(p, who);
  routing_setup<Dim> s;
  for (std::size_t a = 0; a < p.agents.size(); ++a) {
    const auto& ag = p.agents[a];
    if (!ag.alive) continue;
    if (!(ag.speed > 0.0))
      throw invalid_argument("collaborative routing: agent " + std::to_string(ag.id.value()) +
                             " has a non-positive speed");
    s.agent_of.push_back(a);
  }
  const routing_crew<Dim> crew = make_crew(p, s.agent_of);
  std::vector<Eigen::Matrix<double, Dim, 1>> loc;
  std::vector<routing_job> jobs;
  for (std::size_t q = 0; q < p.subtasks.size(); ++q) {
    const subtask_state<Dim>& st = p.subtasks[q];
    if (st.phase != subtask_phase::pending) continue;
    routing_job job = make_job(p, nav, crew, st, max_extra, who);
    if (job.eta.empty()) {
      s.unservable.push_back(st.id);
      continue;
    }
    s.job_of.push_back(q);
    loc.push_back(st.location);
    jobs.push_back(std::move(job));
  }
  s.instance = make_instance(p, nav, crew, std::span<const Eigen::Matrix<double, Dim, 1>>(loc),
                             std::move(jobs));
  return s;
}

/// Per-agent plans and the schedule from a decoded schedule.
template <class Problem, int Dim = Problem::dimension>
void emit_plans(const Problem& p, const routing_setup<Dim>& s, const routing_schedule& sch,
                routing_result<Dim>& out) {
  const routing_instance& in = s.instance;
  std::vector<std::size_t> by_start(in.num_jobs);
  std::iota(by_start.begin(), by_start.end(), std::size_t{0});
  std::stable_sort(by_start.begin(), by_start.end(),
                   [&](std::size_t a, std::size_t b) { return sch.start[a] < sch.start[b]; });
  out.plans.clear();
  out.plans.resize(s.agent_of.size());
  for (std::size_t i = 0; i < s.agent_of.size(); ++i)
    out.plans[i].agent = p.agents[s.agent_of[i]].id;
  out.schedule.clear();
  for (std::size_t j : by_start) {
    const subtask_state<Dim>& st = p.subtasks[s.job_of[j]];
    routing_assignment as;
    as.subtask = st.id;
    as.start = p.now + sch.start[j];
    as.length = in.jobs[j].eta[sch.team_size[j] - in.jobs[j].required];
    for (std::size_t m = 0; m < sch.team_size[j]; ++m) {
      const std::size_t i = sch.team[sch.team_offset[j] + m];
      as.team.push_back(p.agents[s.agent_of[i]].id);
      out.plans[i].entries.push_back(
          {.time = as.start, .goal = st.location, .action = st.action, .subtask = st.id});
    }
    out.schedule.push_back(std::move(as));
  }
}

}  // namespace detail

/// Plans the pending subtasks of `p` for its live agents (see the file comment), with the
/// travel times of the problem's navigation model and no start before `p.not_before`.
/// Agents busy with a started subtask are planned from its end (`free_at`, `free_pos`); an
/// agent the model cannot bring to a subtask is not capable of it. Throws
/// `hulk::invalid_argument` for a missing duration function or user agent, a non-positive
/// speed, a duration that is not positive and finite for k >= n_j, or a travel time that is
/// negative or NaN.
template <DurationFunction F, int Dim, class Nav, class Data>
requires LocalNavigationModel<Nav, Dim, Data>
[[nodiscard]] routing_result<Dim> solve_routing(const local_problem<F, Dim, Nav, Data>& p,
                                                const routing_options& opt = {}) {
  routing_result<Dim> out;
  const detail::navigation_ref<Nav> nav(p.nav, "collaborative routing");
  detail::routing_setup<Dim> s = detail::make_setup(p, nav.get(), opt.max_extra_agents);
  const detail::routing_instance& in = s.instance;
  out.unservable = s.unservable;

  const detail::heuristic_outcome h =
      detail::solve_heuristic(in, {.max_evaluations = opt.max_evaluations,
                                   .perturbation_moves = opt.perturbation_moves,
                                   .seed = opt.seed,
                                   .tolerance = opt.tolerance});
  out.evaluations = h.evaluations;
  detail::routing_schedule best = h.best;
  double bound = detail::routing_lower_bound(in);
  hulk::status st = hulk::status::feasible;

  const bool small = in.num_agents <= opt.exact_max_agents && in.num_jobs <= opt.exact_max_subtasks;
  const bool try_exact = in.num_jobs > 0 && (opt.method == routing_method::exact ||
                                             (opt.method == routing_method::automatic && small));
  if (try_exact) {
    detail::routing_milp m = detail::build_routing_milp(in, best.makespan, opt.tolerance);
    out.milp_rows = m.model.num_rows();
    out.milp_cols = m.model.num_cols();
    if (opt.method == routing_method::exact || out.milp_cols <= opt.exact_max_columns) {
      const milp::solve_result r = milp::solve(m.model, opt.milp, node_limit{opt.exact_node_limit});
      out.exact = true;
      out.milp_status = r.status;
      out.milp_nodes = r.nodes;
      if (r.has_incumbent && (r.status == hulk::status::optimal || is_limit(r.status))) {
        std::vector<std::vector<std::size_t>> teams(in.num_jobs);
        for (std::size_t i = 0; i < in.num_agents; ++i)
          for (std::size_t j = 0; j < in.num_jobs; ++j) {
            const std::size_t c = m.y_col[i * in.num_jobs + j];
            if (c != detail::no_index && r.x[static_cast<Eigen::Index>(c)] > 0.5)
              teams[j].push_back(i);
          }
        std::vector<std::size_t> order(in.num_jobs);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
          return r.x[static_cast<Eigen::Index>(m.t_col[a])] <
                 r.x[static_cast<Eigen::Index>(m.t_col[b])];
        });
        detail::routing_schedule exact_sch;
        detail::schedule_fixed_teams(in, order, teams, exact_sch);
        if (exact_sch.makespan < best.makespan - opt.tolerance) best = std::move(exact_sch);
      }
      if (r.status == hulk::status::optimal) {
        bound = std::max(bound, std::min(best.makespan, r.objective));
        st = hulk::status::optimal;
      } else if (is_limit(r.status)) {
        bound = std::max(bound, r.bound);
      }
    }
  }
  if (!s.unservable.empty()) st = hulk::status::infeasible;
  detail::emit_plans(p, s, best, out);

  double started = 0.0;  // started subtasks end within the task's makespan too
  for (const auto& sub : p.subtasks)
    if (sub.phase == subtask_phase::in_progress && sub.expected_end < infinity)
      started = std::max(started, sub.expected_end - p.now);
  out.makespan = std::max(in.num_jobs == 0 ? 0.0 : best.makespan, started);
  out.bound = std::min(out.makespan, std::max(bound, started));
  out.gap = out.makespan > 0.0 ? (out.makespan - out.bound) / out.makespan : 0.0;
  out.status = st;
  return out;
}

/// The case-1 strategy: plans once, and again when an agent fails, a started subtask is
/// interrupted or the executor finds a goal unreachable (the remaining pending subtasks, from
/// the agents' current states). Models `CoordinationStrategy` for every navigation model and
/// user agent type of the problem.
template <int Dim = 2>
class collaborative_routing {
 public:
  using options_type = routing_options;
  collaborative_routing() = default;
  explicit collaborative_routing(routing_options options) : opt_(std::move(options)) {}

  template <DurationFunction F, class Nav, class Data>
  requires LocalNavigationModel<Nav, Dim, Data>
  [[nodiscard]] coordination_result<Dim> plan(const local_problem<F, Dim, Nav, Data>& p) {
    stopwatch watch;
    last_ = solve_routing(p, opt_);
    coordination_result<Dim> out;
    out.status = last_.status;
    out.replanned = true;
    out.plans = last_.plans;
    out.makespan = last_.makespan;
    out.bound = last_.bound;
    out.gap = last_.gap;
    out.unservable = last_.unservable;
    out.task_complete = all_done(p);
    out.planning_time = watch.elapsed();
    stats_.record(out.planning_time);
    return out;
  }

  template <DurationFunction F, class Nav, class Data>
  requires LocalNavigationModel<Nav, Dim, Data>
  [[nodiscard]] coordination_result<Dim> update(const local_problem<F, Dim, Nav, Data>& p,
                                                std::span<const event> events) {
    const bool replan = std::any_of(events.begin(), events.end(), [](const event& e) {
      return e.kind == event_kind::agent_failed || e.kind == event_kind::subtask_interrupted ||
             e.kind == event_kind::goal_unreachable;
    });
    if (replan && !all_done(p)) return plan(p);
    coordination_result<Dim> out;
    out.status = last_.status;
    out.task_complete = all_done(p);
    return out;
  }

  [[nodiscard]] const planning_stats& stats() const noexcept { return stats_; }
  [[nodiscard]] duration last_planning_time() const noexcept { return stats_.last; }
  [[nodiscard]] const routing_result<Dim>& last_solution() const noexcept { return last_; }
  [[nodiscard]] const routing_options& options() const noexcept { return opt_; }

 private:
  template <class Problem>
  static bool all_done(const Problem& p) {
    return std::all_of(p.subtasks.begin(), p.subtasks.end(),
                       [](const subtask_state<Dim>& s) { return s.phase == subtask_phase::done; });
  }

  routing_options opt_{};
  routing_result<Dim> last_{};
  planning_stats stats_{};
};

}  // namespace hulk::coordinate
