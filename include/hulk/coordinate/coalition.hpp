#pragma once
/// @file
/// Case 3 of Sec. III-B (dynamic and known subtasks, e.g. capture of moving targets):
/// dynamic coalition formation (DCF), after the K-serial stable coalition algorithm KS-COAL
/// of Chen, Tang, Guo (RA-L 9(1), 2024). The paper omits the algorithm; the exact utility and
/// rules below are ours (see related-work.md, sec. 3).
///
/// A scheme assigns each agent to at most one target (its coalition; "void" otherwise), so
/// coalitions are disjoint and each agent only decides its next target. Only agents capable
/// of a_j may join coalition j, which holds at most n_j + `max_extra_agents` members.
///
/// Utility. With m = |C_j|, n = n_j, travel time tau_ij = T_nav(x_i, s_j(t)) of agent i under
/// the problem's navigation model (|x_i - s_j(t)| / v_i for straight lines):
///
///     v_j(m) = w (m / n)^p                          for m <= n   (p > 1: completing pays)
///     v_j(m) = w (1 + g (1 - r^(m - n)))            for m > n    (saturating surplus)
///     u_j(C) = v_j(|C|) - lambda sum_{i in C} tau_ij,      U = sum_j u_j(C_j),  u_void = 0
///
/// (w = `reward`, p = `completion_exponent`, g = `surplus_gain`, r = `surplus_decay`,
/// lambda = `travel_cost`). The value saturates with size (Remark 2) and the utility falls
/// with the distance to the moving target.
///
/// Moves. A switch (i -> c) moves agent i from its coalition to coalition c (or void). A
/// serial chain of length L is a sequence of switches (i_1 -> c_1) ... (i_L -> c_L) of
/// distinct agents in which each i_l (l >= 2) is a member of c_{l-1}, the coalition i_{l-1}
/// just joined (so K = 2 covers "replace": i_1 joins C_b and displaces i_2 to C_c, and
/// swaps). A chain is admissible when its final scheme respects capabilities and sizes
/// (intermediate schemes may overfill), and improving when it raises U by more than
/// `tolerance`. A scheme is K-serial stable when no admissible chain of length <= K improves
/// it.
///
/// Algorithm. Passes over the agents in index order; for each agent, a depth-first search of
/// all chains of length <= K rooted at it, with incremental utility changes; the best
/// improving chain is applied. The search ends after a pass that applies nothing, which is
/// K-serial stability by definition; it terminates because U strictly increases over a
/// finite set of schemes. The search is centralised here; KS-COAL distributes the same
/// moves over local communication.
///
/// An agent is capable of a target when it can perform a_j and its navigation model can bring
/// it there (tau_ij < infinity). Every entry is timed max(now, not_before): the executor
/// starts no capture before it (agents may follow their target meanwhile).
///
/// Agents in a started capture and its target are frozen (no one leaves or joins: subtasks
/// being executed are not preempted). The scheme is recomputed when a subtask completes, an
/// agent fails, or a started capture is interrupted (Sec. III-B), warm-started from the
/// previous scheme, and optionally every `reform_interval` seconds as targets move.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/task/duration.hpp"

namespace hulk::coordinate {

/// Knobs of case 3 (defaults documented with the utility above).
struct coalition_options {
  std::size_t chain_length = 2;      ///< K
  double reward = 10.0;              ///< w
  double completion_exponent = 2.0;  ///< p
  double surplus_gain = 0.1;         ///< g
  double surplus_decay = 0.5;        ///< r
  double travel_cost = 0.1;          ///< lambda, per second of travel
  std::size_t max_extra_agents = 1;  ///< N_omega - n_j
  double tolerance = 1e-9;           ///< Utility gains at or below this do not count
  std::size_t max_passes = 10000;    ///< Safety cap on passes (status iteration_limit)
  duration reform_interval = 0.0;    ///< Also recompute this often (s); 0: only on events
  double time_tolerance = 1e-9;      ///< s: times this close count as equal
};

/// The coalition-formation problem as plain data (agents and targets by index).
struct coalition_instance {
  std::size_t num_agents = 0;
  std::size_t num_targets = 0;
  std::vector<std::size_t> required{};  ///< n_j per target
  std::vector<std::size_t> capacity{};  ///< Most members per target
  /// agent x target travel time; infinity where the agent is not capable.
  std::vector<double> travel{};
  std::vector<char> frozen_target{};  ///< Started captures: membership fixed
  std::vector<char> frozen_agent{};   ///< Agents that may not move (failed, or busy)

  [[nodiscard]] double tau(std::size_t i, std::size_t j) const noexcept {
    return travel[i * num_targets + j];
  }
  [[nodiscard]] bool capable(std::size_t i, std::size_t j) const noexcept {
    return tau(i, j) < infinity;
  }
};

/// Marks "no coalition" in an assignment.
inline constexpr std::size_t void_coalition = std::numeric_limits<std::size_t>::max();

/// v_j(m) of the file comment.
[[nodiscard]] inline double coalition_value(const coalition_options& opt, std::size_t required,
                                            std::size_t members) {
  if (members == 0) return 0.0;
  const double n = static_cast<double>(required), m = static_cast<double>(members);
  if (members <= required) return opt.reward * std::pow(m / n, opt.completion_exponent);
  return opt.reward * (1.0 + opt.surplus_gain * (1.0 - std::pow(opt.surplus_decay, m - n)));
}

/// U of an assignment (target per agent or `void_coalition`).
[[nodiscard]] inline double coalition_utility(const coalition_instance& in,
                                              std::span<const std::size_t> assignment,
                                              const coalition_options& opt) {
  std::vector<std::size_t> count(in.num_targets, 0);
  double u = 0.0;
  for (std::size_t i = 0; i < in.num_agents; ++i)
    if (assignment[i] != void_coalition) {
      ++count[assignment[i]];
      u -= opt.travel_cost * in.tau(i, assignment[i]);
    }
  for (std::size_t j = 0; j < in.num_targets; ++j)
    u += coalition_value(opt, in.required[j], count[j]);
  return u;
}

struct [[nodiscard]] coalition_outcome {
  hulk::status status = hulk::status::feasible;  ///< feasible, or iteration_limit
  std::vector<std::size_t> assignment{};         ///< Target per agent, or void_coalition
  double utility = 0.0;
  std::size_t passes = 0;
  std::size_t chains_applied = 0;
  std::size_t chains_evaluated = 0;
};

namespace detail {

class chain_search {
 public:
  chain_search(const coalition_instance& in, const coalition_options& opt,
               std::vector<std::size_t> assignment)
      : in_(in), opt_(opt), assign_(std::move(assignment)) {
    const std::size_t T = in.num_targets;
    count_.assign(T, 0);
    for (std::size_t i = 0; i < in.num_agents; ++i)
      if (assign_[i] != void_coalition) ++count_[assign_[i]];
    // Frozen targets never change, so only the others can make a scheme inadmissible.
    for (std::size_t j = 0; j < T; ++j)
      over_ += (!in.frozen_target[j] && count_[j] > in.capacity[j]) ? 1 : 0;
    stride_ = in.num_agents + 2;
    table_.resize(T * stride_);
    for (std::size_t j = 0; j < T; ++j)
      for (std::size_t m = 0; m < stride_; ++m)
        table_[j * stride_ + m] = coalition_value(opt, in.required[j], m);
    moved_.assign(in.num_agents, 0);
    members_.resize(T + 1);
    rebuild_members();
  }

  /// Best improving chain rooted at `root`; applies it and returns true if there is one.
  bool improve_from(std::size_t root) {
    if (in_.frozen_agent[root] || frozen(assign_[root])) return false;
    best_gain_ = opt_.tolerance;
    best_chain_.clear();
    chain_.clear();
    visit(root, 0, 0.0);
    if (best_chain_.empty()) return false;
    for (const auto& [i, c] : best_chain_) set(i, c);
    rebuild_members();
    return true;
  }

  [[nodiscard]] const std::vector<std::size_t>& assignment() const noexcept { return assign_; }
  [[nodiscard]] std::size_t evaluated() const noexcept { return evaluated_; }

 private:
  [[nodiscard]] bool frozen(std::size_t c) const noexcept {
    return c != void_coalition && in_.frozen_target[c];
  }
  [[nodiscard]] double value(std::size_t c, std::size_t m) const noexcept {
    return c == void_coalition ? 0.0 : table_[c * stride_ + m];
  }
  [[nodiscard]] double cost(std::size_t i, std::size_t c) const noexcept {
    return c == void_coalition ? 0.0 : opt_.travel_cost * in_.tau(i, c);
  }
  [[nodiscard]] double gain(std::size_t i, std::size_t to) const {
    const std::size_t from = assign_[i];
    double d = cost(i, from) - cost(i, to);
    if (from != void_coalition) d += value(from, count_[from] - 1) - value(from, count_[from]);
    if (to != void_coalition) d += value(to, count_[to] + 1) - value(to, count_[to]);
    return d;
  }
  void set(std::size_t i, std::size_t to) {
    const std::size_t from = assign_[i];
    if (from != void_coalition) {
      if (count_[from] > in_.capacity[from] && count_[from] - 1 <= in_.capacity[from]) --over_;
      --count_[from];
    }
    if (to != void_coalition) {
      if (count_[to] <= in_.capacity[to] && count_[to] + 1 > in_.capacity[to]) ++over_;
      ++count_[to];
    }
    assign_[i] = to;
  }
  void rebuild_members() {
    for (auto& m : members_) m.clear();
    const std::size_t T = in_.num_targets;
    for (std::size_t i = 0; i < in_.num_agents; ++i)
      members_[assign_[i] == void_coalition ? T : assign_[i]].push_back(i);
  }
  // Tries every switch of agent `a` at depth `depth`, then continues from its new coalition.
  void visit(std::size_t a, std::size_t depth, double sofar) {
    const std::size_t from = assign_[a];
    const std::size_t T = in_.num_targets;
    for (std::size_t c = 0; c <= T; ++c) {
      const std::size_t to = c == T ? void_coalition : c;
      if (to == from) continue;
      if (to != void_coalition && (!in_.capable(a, to) || in_.frozen_target[to])) continue;
      const double g = sofar + gain(a, to);
      set(a, to);
      moved_[a] = 1;
      chain_.emplace_back(a, to);
      ++evaluated_;
      if (over_ == 0 && g > best_gain_) {
        best_gain_ = g;
        best_chain_ = chain_;
      }
      if (depth + 1 < opt_.chain_length) {
        const std::size_t slot = to == void_coalition ? T : to;
        for (std::size_t b : members_[slot])
          if (!moved_[b] && !in_.frozen_agent[b]) visit(b, depth + 1, g);
      }
      chain_.pop_back();
      moved_[a] = 0;
      set(a, from);
    }
  }

  const coalition_instance& in_;
  const coalition_options& opt_;
  std::vector<std::size_t> assign_;
  std::vector<std::size_t> count_;
  std::size_t over_ = 0;
  std::size_t stride_ = 0;
  std::vector<double> table_;  // v_j(m), m = 0 .. N + 1
  std::vector<char> moved_;
  std::vector<std::vector<std::size_t>> members_;
  std::vector<std::pair<std::size_t, std::size_t>> chain_, best_chain_;
  double best_gain_ = 0.0;
  std::size_t evaluated_ = 0;
};

}  // namespace detail

/// Runs the K-serial stable formation from `initial` (empty: everyone void). Members of
/// `initial` that are not admissible (incapable, or beyond a coalition's capacity, by agent
/// index) start void; frozen agents and frozen targets keep their members. Throws
/// `hulk::invalid_argument` when the instance's arrays do not match its sizes.
[[nodiscard]] inline coalition_outcome form_coalitions(const coalition_instance& in,
                                                       std::span<const std::size_t> initial,
                                                       const coalition_options& opt = {}) {
  const std::size_t N = in.num_agents, T = in.num_targets;
  if (in.required.size() != T || in.capacity.size() != T || in.travel.size() != N * T ||
      in.frozen_target.size() != T || in.frozen_agent.size() != N)
    throw invalid_argument("form_coalitions: the instance's arrays do not match its " +
                           std::to_string(N) + " agents and " + std::to_string(T) + " targets");
  if (!initial.empty() && initial.size() != N)
    throw invalid_argument("form_coalitions: the initial assignment has " +
                           std::to_string(initial.size()) + " entries for " + std::to_string(N) +
                           " agents");
  std::vector<std::size_t> start(N, void_coalition);
  std::vector<std::size_t> count(T, 0);
  for (std::size_t i = 0; i < N && !initial.empty(); ++i) {
    const std::size_t c = initial[i];
    if (c == void_coalition || c >= T || !in.capable(i, c)) continue;
    if (!in.frozen_target[c] && !in.frozen_agent[i] && count[c] >= in.capacity[c]) continue;
    start[i] = c;
    ++count[c];
  }
  coalition_outcome out;
  detail::chain_search search(in, opt, std::move(start));
  bool changed = true;
  while (changed) {
    if (out.passes >= opt.max_passes) {
      out.status = hulk::status::iteration_limit;
      break;
    }
    ++out.passes;
    changed = false;
    for (std::size_t i = 0; i < N; ++i)
      if (search.improve_from(i)) {
        changed = true;
        ++out.chains_applied;
      }
  }
  out.assignment = search.assignment();
  out.chains_evaluated = search.evaluated();
  out.utility = coalition_utility(in, out.assignment, opt);
  return out;
}

/// The case-3 strategy (DCF): each live agent gets one entry, the target of its coalition
/// (the executor follows the moving target); void agents get none. Models
/// `CoordinationStrategy` for every navigation model and user agent type of the problem.
template <int Dim = 2>
class dynamic_coalition_formation {
 public:
  using options_type = coalition_options;
  dynamic_coalition_formation() = default;
  explicit dynamic_coalition_formation(coalition_options options) : opt_(std::move(options)) {}

  template <DurationFunction F, class Nav, class Data>
  requires LocalNavigationModel<Nav, Dim, Data>
  [[nodiscard]] coordination_result<Dim> plan(const local_problem<F, Dim, Nav, Data>& p) {
    target_of_.assign(p.agents.size(), subtask_id{});
    return reform(p);
  }

  template <DurationFunction F, class Nav, class Data>
  requires LocalNavigationModel<Nav, Dim, Data>
  [[nodiscard]] coordination_result<Dim> update(const local_problem<F, Dim, Nav, Data>& p,
                                                std::span<const event> events) {
    if (target_of_.size() != p.agents.size()) return plan(p);
    bool again = false;
    for (const event& e : events)
      again = again || e.kind == event_kind::subtask_done || e.kind == event_kind::agent_failed ||
              e.kind == event_kind::subtask_interrupted || e.kind == event_kind::subtask_detected ||
              e.kind == event_kind::goal_unreachable;
    if (opt_.reform_interval > 0.0 &&
        p.now - last_reform_ >= opt_.reform_interval - opt_.time_tolerance)
      again = true;
    if (all_done(p))
      std::fill(target_of_.begin(), target_of_.end(), subtask_id{});
    else if (again)
      return reform(p);
    coordination_result<Dim> out;
    out.status = last_status_;
    out.task_complete = all_done(p);
    return out;
  }

  [[nodiscard]] const planning_stats& stats() const noexcept { return stats_; }
  [[nodiscard]] duration last_planning_time() const noexcept { return stats_.last; }
  [[nodiscard]] const coalition_options& options() const noexcept { return opt_; }
  /// The last formation: its instance (targets by index into `last_targets()`) and outcome.
  [[nodiscard]] const coalition_instance& last_instance() const noexcept { return inst_; }
  [[nodiscard]] const coalition_outcome& last_outcome() const noexcept { return outcome_; }
  /// Subtask of each instance target of the last formation.
  [[nodiscard]] const std::vector<subtask_id>& last_targets() const noexcept { return targets_; }
  /// Problem index of each instance agent of the last formation.
  [[nodiscard]] const std::vector<std::size_t>& last_agents() const noexcept { return agents_; }
  /// The current coalition (subtask) of each agent, by problem index.
  [[nodiscard]] const std::vector<subtask_id>& scheme() const noexcept { return target_of_; }

 private:
  template <class Problem>
  static bool all_done(const Problem& p) {
    return std::all_of(p.subtasks.begin(), p.subtasks.end(),
                       [](const subtask_state<Dim>& s) { return s.phase == subtask_phase::done; });
  }

  template <class Problem>
  coordination_result<Dim> reform(const Problem& p) {
    stopwatch watch;
    coordination_result<Dim> out;
    out.status = hulk::status::feasible;
    const char* who = "dynamic coalition formation";
    detail::check_problem(p, who);
    const detail::navigation_ref<typename Problem::navigation_model> nav(p.nav, who);
    agents_.clear();
    targets_.clear();
    std::vector<std::size_t> target_index;  // problem subtask index per instance target
    for (std::size_t a = 0; a < p.agents.size(); ++a)
      if (p.agents[a].alive) agents_.push_back(a);
    const std::size_t N = agents_.size();
    std::vector<double> travel;  // target x agent while the targets are collected
    std::vector<double> row(N);
    for (std::size_t q = 0; q < p.subtasks.size(); ++q) {
      const subtask_state<Dim>& s = p.subtasks[q];
      if (s.phase == subtask_phase::done) continue;
      std::size_t capable = 0;
      for (std::size_t i = 0; i < N; ++i) {
        const auto& ag = p.agents[agents_[i]];
        row[i] = ag.caps.contains(s.action) ? travel_time_of(nav.get(), ag, ag.pos, s.location)
                                            : infinity;
        capable += row[i] < infinity ? 1 : 0;
      }
      if (capable < s.required) {
        out.unservable.push_back(s.id);
        continue;
      }
      targets_.push_back(s.id);
      target_index.push_back(q);
      travel.insert(travel.end(), row.begin(), row.end());
    }
    if (!out.unservable.empty()) out.status = hulk::status::infeasible;
    const std::size_t T = targets_.size();
    inst_ = coalition_instance{};
    inst_.num_agents = N;
    inst_.num_targets = T;
    inst_.travel.assign(N * T, infinity);
    inst_.frozen_agent.assign(N, 0);
    inst_.frozen_target.assign(T, 0);
    for (std::size_t j = 0; j < T; ++j) {
      const subtask_state<Dim>& s = p.subtasks[target_index[j]];
      inst_.required.push_back(std::max<std::size_t>(1, s.required));
      inst_.capacity.push_back(inst_.required.back() + opt_.max_extra_agents);
      inst_.frozen_target[j] = s.phase == subtask_phase::in_progress ? 1 : 0;
      for (std::size_t i = 0; i < N; ++i) inst_.travel[i * T + j] = travel[j * N + i];
    }
    std::vector<std::size_t> initial(N, void_coalition);
    for (std::size_t i = 0; i < N; ++i) {
      const subtask_id was = target_of_[agents_[i]];
      for (std::size_t j = 0; j < T && was.valid(); ++j)
        if (targets_[j] == was) initial[i] = j;
    }
    // A frozen target keeps exactly its members; agents it does not list stay out of it.
    outcome_ = form_coalitions(inst_, initial, opt_);
    if (outcome_.status != hulk::status::feasible && out.status == hulk::status::feasible)
      out.status = outcome_.status;
    std::vector<subtask_id> next(p.agents.size(), subtask_id{});
    for (std::size_t i = 0; i < N; ++i)
      if (outcome_.assignment[i] != void_coalition)
        next[agents_[i]] = targets_[outcome_.assignment[i]];
    for (std::size_t i = 0; i < N; ++i) {
      const std::size_t a = agents_[i];
      const std::size_t c = outcome_.assignment[i];
      if (c != void_coalition && inst_.frozen_target[c]) continue;  // keeps executing
      agent_plan<Dim> pl;
      pl.agent = p.agents[a].id;
      if (c != void_coalition) {
        const subtask_state<Dim>& s = p.subtasks[target_index[c]];
        pl.entries.push_back(
            {.time = p.earliest_start(), .goal = s.location, .action = s.action, .subtask = s.id});
      }
      out.plans.push_back(std::move(pl));
    }
    target_of_ = std::move(next);
    last_reform_ = p.now;
    last_status_ = out.status;
    out.replanned = true;
    out.task_complete = all_done(p);
    out.planning_time = watch.elapsed();
    stats_.record(out.planning_time);
    return out;
  }

  coalition_options opt_{};
  std::vector<subtask_id> target_of_{};
  std::vector<std::size_t> agents_{};
  std::vector<subtask_id> targets_{};
  coalition_instance inst_{};
  coalition_outcome outcome_{};
  time_point last_reform_ = 0.0;
  hulk::status last_status_ = hulk::status::feasible;
  planning_stats stats_{};
};

}  // namespace hulk::coordinate
