#pragma once
/// @file
/// The problem builder of Alg. 1: validates an `assignment_problem` once, where the data
/// enters, and turns it into the search's own indices: the usable fleet (assign/types.hpp),
/// the existing subteams, the assignable pending tasks with their profiles (estimate.hpp),
/// predecessors and together groups, and eq. (9) evaluated once for every (agent, task):
/// the arrival matrix that both the search's gathering estimate and subteam formation read.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <numeric>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/assign/estimate.hpp"
#include "hulk/assign/types.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/error.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_spec.hpp"
#include "hulk/team/feasibility.hpp"

namespace hulk::assign::detail {

/// The problem in the search's own indices. `P` is the agents' position type.
template <class P>
struct search_problem {
  struct task {
    task_id id;
    task_profile profile;
    P center;
    std::vector<int> preds;        ///< pending predecessors (search indices)
    time_point ready_after = 0.0;  ///< executing predecessors' expected ends and `now`
    int macro = -1;
    /// gather[a][q]: the (q+1)-th earliest finite arrival (eq. 9) of a usable agent capable
    /// of a, for q below the largest capacity of a.
    std::vector<std::vector<time_point>> gather;
    double static_lb_end = 0.0;
    double min_duration = 0.0;  ///< duration at the largest capacity any subteam can have
    int depth = 0;              ///< longest chain of pending predecessors
  };
  /// A usable agent.
  struct agent {
    std::size_t source = 0;  ///< Index into the problem's agents
    agent_id id{};
    capability_set caps{};
    time_point free_at = 0.0;  ///< t_hat_i, never before an executing task it is on ends
    P free_pos{};              ///< x_hat_i
    int existing = -1;         ///< Existing subteam it belongs to, or -1
  };
  /// An existing subteam with usable members.
  struct existing {
    team_id id{};
    task_id executing{};
    std::vector<std::size_t> members;  ///< Rows of `agents`
    capacity_vector members_cap{};     ///< Members capable of each action
    time_point prefix_end = 0.0;       ///< max(now, expected end of its task)
    P prefix_center{};
  };

  std::vector<task> tasks;
  std::vector<std::vector<int>> macros;  ///< singletons and together groups
  std::vector<int> macro_rank;           ///< position in a fixed topological order
  std::vector<agent> agents;
  std::vector<existing> subteams;
  Eigen::MatrixXd arrival;      ///< (agent row, task): eq. (9) at the task's centre
  Eigen::MatrixXd travel;       ///< (task, task): T_nav of a subteam between regions
  Eigen::MatrixXd from_prefix;  ///< (existing subteam, task): T_nav from its task's region
  capacity_vector fleet{};      ///< usable agents capable of each action (eq. 7)
  capacity_vector max_requirement{};
  capacity_vector largest{};  ///< the largest capacity any subteam can have, per action
  std::size_t num_actions = 0;
  double fleet_size = 1.0;    ///< N of the progress term: usable agents
  double pending_work = 0.0;  ///< all pending tasks, assignable or not
  time_point now = 0.0;
  team::formation_semantics semantics = team::formation_semantics::covering;
  std::vector<task_id> unassignable;
};

/// Throws `graph_error` when the before-relation among pending tasks, with together groups
/// contracted, has a cycle, or a group's members are ordered.
template <class T>
void check_relations(std::span<const task_entry<T>> entries,
                     const std::function<int(task_id)>& find) {
  std::vector<int> node_of(entries.size(), -1);
  int nodes = 0;
  std::map<int, int> group_node;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (task_id q : entries[i].before)
      if (find(q) == static_cast<int>(i))
        throw graph_error("assignment search: task " + std::to_string(entries[i].id.value()) +
                          " must finish before it starts");
    if (entries[i].state != task_state::pending) continue;
    const int g = entries[i].together_group;
    if (g >= 0) {
      auto [it, fresh] = group_node.emplace(g, nodes);
      if (fresh) ++nodes;
      node_of[i] = it->second;
    } else {
      node_of[i] = nodes++;
    }
  }
  std::vector<std::vector<int>> out(static_cast<std::size_t>(nodes));
  std::vector<int> indeg(static_cast<std::size_t>(nodes), 0);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (node_of[i] < 0) continue;
    for (task_id q : entries[i].before) {
      const int j = find(q);
      if (node_of[static_cast<std::size_t>(j)] < 0) continue;
      const int a = node_of[static_cast<std::size_t>(j)], b = node_of[i];
      if (a == b)
        throw graph_error("assignment search: task " + std::to_string(entries[i].id.value()) +
                          " must start together with task " + std::to_string(q.value()) +
                          " but also after it");
      out[static_cast<std::size_t>(a)].push_back(b);
      ++indeg[static_cast<std::size_t>(b)];
    }
  }
  std::vector<int> stack;
  for (int v = 0; v < nodes; ++v)
    if (indeg[static_cast<std::size_t>(v)] == 0) stack.push_back(v);
  int seen = 0;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    ++seen;
    for (int w : out[static_cast<std::size_t>(v)])
      if (--indeg[static_cast<std::size_t>(w)] == 0) stack.push_back(w);
  }
  if (seen != nodes) {
    std::string names;
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (node_of[i] >= 0 && indeg[static_cast<std::size_t>(node_of[i])] > 0)
        names += (names.empty() ? "" : ", ") + std::to_string(entries[i].id.value());
    throw graph_error(
        "assignment search: the before-relations of pending tasks form a cycle (through tasks " +
        names + "), possibly through tasks that must start together");
  }
}

/// `P` from a task centre or agent position (same dimension, checked).
template <class P, class V>
[[nodiscard]] P to_position(const V& v, Eigen::Index dim, const char* what) {
  if (v.size() != dim)
    throw invalid_argument(std::string("assignment problem: ") + what + " has dimension " +
                           std::to_string(v.size()) + ", the agents " + std::to_string(dim));
  P p = v;
  return p;
}

/// The second half of `make_search_problem`: assignable tasks, eq. (9) arrivals, gathering
/// tables, travel, and the static bounds.
template <Task T, Agent A, DurationFunction F, class Nav, class P>
[[nodiscard]] search_problem<P> finish_search_problem(
    const assignment_problem<T, A, F, Nav>& in, const search_options& opt, search_problem<P> p,
    std::span<const task_entry<T>> entries, const std::function<int(task_id)>& find,
    const std::vector<capacity_vector>& req, std::vector<char> dead, std::vector<int> search_of,
    Eigen::Index dim, const A* slowest) {
  const std::size_t na = in.num_actions, n_agents = p.agents.size();
  auto agent_of_row = [&](std::size_t r) -> const A& { return in.agents[p.agents[r].source]; };
  // eq. (9) once for every usable agent and pending task.
  std::vector<P> center(entries.size());
  std::vector<std::vector<time_point>> arrive(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].state != task_state::pending) continue;
    center[i] = to_position<P>(task_traits<T>::center(*entries[i].task), dim, "a task region");
    arrive[i].resize(n_agents);
    for (std::size_t r = 0; r < n_agents; ++r)
      arrive[i][r] = arrival_time(in.nav, agent_of_row(r), p.agents[r].free_at,
                                  p.agents[r].free_pos, center[i], in.now);
    // A task no single subteam of usable agents that can get there can serve is dead.
    capacity_vector reach;
    std::vector<capability_set> reachers;
    for (std::size_t r = 0; r < n_agents; ++r)
      if (arrive[i][r] < infinity) {
        reachers.push_back(p.agents[r].caps);
        for (std::size_t a = 0; a < na; ++a)
          if (p.agents[r].caps.contains_index(a)) ++reach[a];
      }
    if (!req[i].fits_in(reach)) {
      dead[i] = 1;
    } else if (opt.semantics == team::formation_semantics::roles) {
      std::vector<team::agent_class> one;
      for (capability_set c : reachers) one.push_back({c, 1, {1}});
      const capacity_vector need[] = {req[i]};
      dead[i] = !team::can_cover(one, need, na, opt.semantics);
    }
  }
  // A task after a dead one cannot start, and a together group starts whole or not at all.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].state != task_state::pending || dead[i]) continue;
      for (task_id q : entries[i].before) {
        const auto j = static_cast<std::size_t>(find(q));
        if (entries[j].state == task_state::pending && dead[j]) {
          dead[i] = 1;
          changed = true;
        }
      }
      if (dead[i] || entries[i].together_group < 0) continue;
      for (std::size_t j = 0; j < entries.size(); ++j)
        if (entries[j].state == task_state::pending && dead[j] &&
            entries[j].together_group == entries[i].together_group) {
          dead[i] = 1;
          changed = true;
          break;
        }
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].state == task_state::pending && !dead[i])
      p.max_requirement = p.max_requirement.max_with(req[i]);
  p.largest = p.max_requirement;
  for (const auto& s : p.subteams) p.largest = p.largest.max_with(s.members_cap);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].state != task_state::pending) continue;
    const T& tk = *entries[i].task;
    const auto& eta = duration_function_of(tk, in.eta);
    static_assert(DurationFunction<std::remove_cvref_t<decltype(eta)>>,
                  "a task's own duration function must model hulk::DurationFunction");
    task_profile prof = make_profile(tk, eta, na, opt.estimate, p.largest, opt.semantics);
    p.pending_work += prof.total_work;
    if (dead[i]) {
      p.unassignable.push_back(entries[i].id);
      continue;
    }
    search_of[i] = static_cast<int>(p.tasks.size());
    typename search_problem<P>::task t;
    t.id = entries[i].id;
    t.profile = std::move(prof);
    t.center = center[i];
    t.ready_after = in.now;
    p.tasks.push_back(std::move(t));
  }
  std::sort(p.unassignable.begin(), p.unassignable.end());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int s = search_of[i];
    if (s < 0) continue;
    auto& t = p.tasks[static_cast<std::size_t>(s)];
    for (task_id q : entries[i].before) {
      const auto& e = entries[static_cast<std::size_t>(find(q))];
      if (e.state == task_state::executing)
        t.ready_after = std::max(t.ready_after, e.expected_end);
      else if (e.state == task_state::pending)
        t.preds.push_back(search_of[static_cast<std::size_t>(find(q))]);
    }
  }
  // Macros: together groups and singletons, in a fixed topological order (Kahn, ties by
  // index) for the canonical generation.
  {
    std::map<int, int> group_macro;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const int s = search_of[i];
      if (s < 0) continue;
      const int g = entries[i].together_group;
      int m;
      if (g < 0) {
        m = static_cast<int>(p.macros.size());
        p.macros.emplace_back();
      } else {
        auto [it, fresh] = group_macro.emplace(g, static_cast<int>(p.macros.size()));
        if (fresh) p.macros.emplace_back();
        m = it->second;
      }
      p.tasks[static_cast<std::size_t>(s)].macro = m;
      p.macros[static_cast<std::size_t>(m)].push_back(s);
    }
  }
  const std::size_t nm = p.macros.size();
  std::vector<std::vector<int>> succ(nm);
  std::vector<int> indeg(nm, 0);
  for (std::size_t m = 0; m < nm; ++m)
    for (int t : p.macros[m])
      for (int q : p.tasks[static_cast<std::size_t>(t)].preds) {
        succ[static_cast<std::size_t>(p.tasks[static_cast<std::size_t>(q)].macro)].push_back(
            static_cast<int>(m));
        ++indeg[m];
      }
  p.macro_rank.assign(nm, -1);
  std::vector<int> by_rank;
  {
    std::vector<int> ready;
    for (std::size_t m = 0; m < nm; ++m)
      if (indeg[m] == 0) ready.push_back(static_cast<int>(m));
    while (!ready.empty()) {
      std::sort(ready.begin(), ready.end(), std::greater<>());
      const int m = ready.back();
      ready.pop_back();
      p.macro_rank[static_cast<std::size_t>(m)] = static_cast<int>(by_rank.size());
      by_rank.push_back(m);
      for (int s : succ[static_cast<std::size_t>(m)])
        if (--indeg[static_cast<std::size_t>(s)] == 0) ready.push_back(s);
    }
  }
  for (int m : by_rank)
    for (int t : p.macros[static_cast<std::size_t>(m)]) {
      auto& task = p.tasks[static_cast<std::size_t>(t)];
      for (int q : task.preds)
        task.depth = std::max(task.depth, p.tasks[static_cast<std::size_t>(q)].depth + 1);
    }
  // Arrivals and gathering tables of the search tasks.
  const std::size_t nt = p.tasks.size();
  p.arrival.resize(static_cast<Eigen::Index>(n_agents), static_cast<Eigen::Index>(nt));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int s = search_of[i];
    if (s < 0) continue;
    for (std::size_t r = 0; r < n_agents; ++r)
      p.arrival(static_cast<Eigen::Index>(r), s) = arrive[i][r];
  }
  std::vector<double> times;
  for (std::size_t t = 0; t < nt; ++t) {
    auto& task = p.tasks[t];
    task.gather.assign(na, {});
    for (std::size_t a = 0; a < na; ++a) {
      if (p.largest[a] == 0) continue;
      times.clear();
      for (std::size_t r = 0; r < n_agents; ++r) {
        const double x = p.arrival(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t));
        if (p.agents[r].caps.contains_index(a) && x < infinity) times.push_back(x);
      }
      const std::size_t keep = std::min<std::size_t>(p.largest[a], times.size());
      std::partial_sort(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(keep),
                        times.end());
      task.gather[a].assign(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(keep));
    }
  }
  // A subteam moves between regions as its slowest member: with a speed-only model at the
  // lower of the nominal speed and the slowest usable agent's, otherwise as that agent.
  [[maybe_unused]] const double speed =
      slowest == nullptr
          ? opt.nominal_speed
          : std::min(opt.nominal_speed, static_cast<double>(agent_traits<A>::max_speed(*slowest)));
  auto move = [&](const P& from, const P& to) -> double {
    if constexpr (hulk::detail::agent_aware_navigation<Nav, A, P>) {
      if (slowest != nullptr) return hulk::travel_time(in.nav, *slowest, from, to);
      return infinity;
    } else {
      return static_cast<double>(in.nav.travel_time(from, to, speed));
    }
  };
  p.travel.resize(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(nt));
  for (std::size_t a = 0; a < nt; ++a)
    for (std::size_t b = 0; b < nt; ++b)
      p.travel(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
          a == b ? 0.0 : move(p.tasks[a].center, p.tasks[b].center);
  p.from_prefix.resize(static_cast<Eigen::Index>(p.subteams.size()), static_cast<Eigen::Index>(nt));
  for (std::size_t k = 0; k < p.subteams.size(); ++k)
    for (std::size_t b = 0; b < nt; ++b)
      p.from_prefix(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(b)) =
          move(p.subteams[k].prefix_center, p.tasks[b].center);
  // Standalone lower bounds on each task's end (for the remaining-task bound): whatever
  // subteam takes it starts once enough capable agents for its requirement can be there
  // (an existing subteam too: its start includes that gathering), and never before the
  // predecessors' bounds.
  for (int m : by_rank) {
    double common = 0.0;
    for (int t : p.macros[static_cast<std::size_t>(m)]) {
      auto& task = p.tasks[static_cast<std::size_t>(t)];
      double s = task.ready_after;
      for (int q : task.preds) s = std::max(s, p.tasks[static_cast<std::size_t>(q)].static_lb_end);
      double g = 0.0;
      for (std::size_t a = 0; a < na; ++a) {
        const auto r = task.profile.requirement[a];
        if (r == 0) continue;
        g = std::max(g, task.gather[a].size() >= r ? task.gather[a][r - 1] : infinity);
      }
      common = std::max(common, std::max(s, g));
    }
    for (int t : p.macros[static_cast<std::size_t>(m)]) {
      auto& task = p.tasks[static_cast<std::size_t>(t)];
      task.min_duration = estimate_duration(task.profile, p.largest);
      task.static_lb_end = common + task.min_duration;
    }
  }
  return p;
}

/// Builds the search problem (see the file comment). Throws `hulk::invalid_argument` for a
/// malformed problem (unknown or repeated ids, missing tasks or estimates, bad speeds,
/// mismatched dimensions, subteams that overlap) and `hulk::graph_error` for cyclic
/// relations among pending tasks.
template <Task T, Agent A, DurationFunction F, class Nav>
[[nodiscard]] search_problem<position_of<A>> make_search_problem(
    const assignment_problem<T, A, F, Nav>& in, const search_options& opt) {
  using P = position_of<A>;
  search_problem<P> p;
  p.now = in.now;
  p.num_actions = in.num_actions;
  p.semantics = opt.semantics;
  const auto entries = in.tasks;
  if (in.num_actions > max_capacity_actions)
    throw invalid_argument("assignment problem: " + std::to_string(in.num_actions) +
                           " actions exceed the limit of " + std::to_string(max_capacity_actions));
  if (!std::isfinite(in.now)) throw invalid_argument("assignment problem: `now` must be finite");
  if (!(opt.nominal_speed > 0.0))
    throw invalid_argument("assignment search: nominal_speed must be > 0");
  // Tasks by id.
  std::map<task_id, int> entry_of;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    if (!e.id.valid()) throw invalid_argument("assignment problem: a task entry has no id");
    if (!entry_of.emplace(e.id, static_cast<int>(i)).second)
      throw invalid_argument("assignment problem: task id " + std::to_string(e.id.value()) +
                             " appears twice");
    const bool live = e.state == task_state::pending || e.state == task_state::executing;
    if (live && e.task == nullptr)
      throw invalid_argument("assignment problem: " + std::string(to_string(e.state)) + " task " +
                             std::to_string(e.id.value()) + " has no task data");
    if (e.state == task_state::executing && !std::isfinite(e.expected_end))
      throw invalid_argument("assignment problem: executing task " + std::to_string(e.id.value()) +
                             " has no finite expected end (its successors' earliest start)");
  }
  const std::function<int(task_id)> find = [&](task_id id) -> int {
    const auto it = entry_of.find(id);
    if (it == entry_of.end())
      throw invalid_argument("assignment problem: unknown task id " +
                             (id.valid() ? std::to_string(id.value()) : std::string("(invalid)")));
    return it->second;
  };
  check_relations(entries, find);
  // Agents: ids, usability, speeds, dimension.
  Eigen::Index dim = -1;
  std::map<agent_id, std::size_t> agent_of;
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const A& a = in.agents[i];
    const agent_id id = agent_id_of(a, i);
    if (!agent_of.emplace(id, i).second)
      throw invalid_argument("assignment problem: agent id " + std::to_string(id.value()) +
                             " appears twice");
    if (!(agent_traits<A>::max_speed(a) > 0.0))
      throw invalid_argument("assignment problem: agent " + std::to_string(id.value()) +
                             " has a non-positive speed");
    const auto& x = agent_traits<A>::position(a);
    if (dim < 0) dim = x.size();
    if (x.size() != dim || agent_traits<A>::available_position(a).size() != dim)
      throw invalid_argument("assignment problem: agent " + std::to_string(id.value()) +
                             " has dimension " + std::to_string(x.size()) + ", the first agent " +
                             std::to_string(dim));
  }
  std::vector<char> out(in.agents.size(), 0);
  for (agent_id id : in.unavailable) {
    const auto it = agent_of.find(id);
    if (it == agent_of.end())
      throw invalid_argument("assignment problem: unavailable agent " + std::to_string(id.value()) +
                             " is not in the fleet");
    out[it->second] = 1;
  }
  // Existing subteams.
  std::vector<int> team_of(in.agents.size(), -1);
  std::vector<time_point> release(in.agents.size(), -infinity);
  std::vector<int> release_task(in.agents.size(), -1);
  {
    std::map<team_id, int> ids;
    std::map<task_id, int> on_task;
    for (std::size_t k = 0; k < in.subteams.size(); ++k) {
      const active_subteam& s = in.subteams[k];
      const std::string name =
          "assignment problem: subteam " +
          (s.id.valid() ? std::to_string(s.id.value()) : std::string("(invalid)"));
      if (!s.id.valid() || !(s.id < in.first_new_team))
        throw invalid_argument(name +
                               ": existing subteam ids must be valid and below first_new_team (" +
                               std::to_string(in.first_new_team.value()) + ")");
      if (!ids.emplace(s.id, static_cast<int>(k)).second)
        throw invalid_argument(name + " appears twice");
      const int e = find(s.executing);
      if (entries[static_cast<std::size_t>(e)].state != task_state::executing)
        throw invalid_argument(
            name + " works on task " + std::to_string(s.executing.value()) + ", which is " +
            std::string(to_string(entries[static_cast<std::size_t>(e)].state)) + ", not executing");
      if (!on_task.emplace(s.executing, static_cast<int>(k)).second)
        throw invalid_argument(name + " and another subteam both execute task " +
                               std::to_string(s.executing.value()));
      for (agent_id m : s.members) {
        const auto it = agent_of.find(m);
        if (it == agent_of.end())
          throw invalid_argument(name + ": member " + std::to_string(m.value()) +
                                 " is not in the fleet");
        if (team_of[it->second] >= 0)
          throw invalid_argument(
              name + ": member " + std::to_string(m.value()) + " is also in subteam " +
              std::to_string(
                  in.subteams[static_cast<std::size_t>(team_of[it->second])].id.value()));
        team_of[it->second] = static_cast<int>(k);
        release[it->second] = std::max(in.now, entries[static_cast<std::size_t>(e)].expected_end);
        release_task[it->second] = e;
      }
    }
  }
  // The usable fleet.
  const A* slowest = nullptr;
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const A& a = in.agents[i];
    const time_point own = agent_traits<A>::available_time(a);
    if (out[i] || !(own < infinity)) continue;
    typename search_problem<P>::agent ag;
    ag.source = i;
    ag.id = agent_id_of(a, i);
    ag.caps = agent_traits<A>::capabilities(a);
    ag.free_at = own;
    ag.free_pos = P(agent_traits<A>::available_position(a));
    if (release_task[i] >= 0 && own < release[i]) {
      // On an executing task: free when it ends, in its region (never taken off it).
      ag.free_at = release[i];
      ag.free_pos = to_position<P>(
          task_traits<T>::center(*entries[static_cast<std::size_t>(release_task[i])].task), dim,
          "a task region");
    }
    for (std::size_t k = 0; k < in.num_actions; ++k)
      if (ag.caps.contains_index(k)) ++p.fleet[k];
    if (slowest == nullptr || agent_traits<A>::max_speed(a) < agent_traits<A>::max_speed(*slowest))
      slowest = &a;
    p.agents.push_back(std::move(ag));
  }
  p.fleet_size = std::max<double>(1.0, static_cast<double>(p.agents.size()));
  for (std::size_t k = 0; k < in.subteams.size(); ++k) {
    typename search_problem<P>::existing s;
    s.id = in.subteams[k].id;
    s.executing = in.subteams[k].executing;
    const auto& e = entries[static_cast<std::size_t>(find(s.executing))];
    s.prefix_end = std::max(in.now, e.expected_end);
    s.prefix_center = to_position<P>(task_traits<T>::center(*e.task), dim, "a task region");
    for (std::size_t r = 0; r < p.agents.size(); ++r)
      if (team_of[p.agents[r].source] == static_cast<int>(k)) {
        s.members.push_back(r);
        for (std::size_t a = 0; a < in.num_actions; ++a)
          if (p.agents[r].caps.contains_index(a)) ++s.members_cap[a];
      }
    if (s.members.empty()) continue;  // every member failed: nothing to extend
    for (std::size_t r : s.members) p.agents[r].existing = static_cast<int>(p.subteams.size());
    p.subteams.push_back(std::move(s));
  }
  // Requirements first (they size the duration tables), then the assignable tasks.
  std::vector<int> search_of(entries.size(), -1);
  std::vector<capacity_vector> req(entries.size());
  std::vector<char> dead(entries.size(), 0);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].state != task_state::pending) continue;
    task_traits<T>::for_each_subtask(*entries[i].task, [&](std::size_t n, std::size_t a,
                                                           const auto&) {
      capacity_vector::check_action(a);
      if (a >= in.num_actions)
        throw invalid_argument("assignment problem: task " + std::to_string(entries[i].id.value()) +
                               " needs action " + std::to_string(a) + ", beyond the " +
                               std::to_string(in.num_actions) + " actions");
      if (n == 0)
        throw invalid_argument("assignment problem: task " + std::to_string(entries[i].id.value()) +
                               " has a subtask needing 0 agents");
      req[i][a] = std::max<capacity_vector::value_type>(
          req[i][a], static_cast<capacity_vector::value_type>(n));
    });
  }
  return finish_search_problem(in, opt, std::move(p), entries, find, req, dead, search_of, dim,
                               slowest);
}

}  // namespace hulk::assign::detail
