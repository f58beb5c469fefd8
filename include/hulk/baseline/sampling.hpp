#pragma once
/// @file
/// The paper's baselines SAMP-1 and SAMP-2 (paper, Sec. V-C: "a sampling-based planner from
/// [Kantaros and Zavlanos, STyLuS*, IJRR 2020] adopted for all agents and tasks", and the
/// same "applied directly to subtasks") as fleet planners.
///
/// What STyLuS* does: it grows a tree in the product of the agents' joint state and the
/// mission's automaton, without building the product; each iteration picks a tree node,
/// with probability 0.9 among the nodes closest to an accepting automaton state (distance
/// d_B) and otherwise uniformly, samples a new joint state that moves the agents a
/// progressing transition needs toward their regions, and adds it to the tree; the plan is
/// the cheapest branch that reaches acceptance within the iteration budget.
///
/// The adaptation to our task-level problem (what is ours, not theirs):
///  - The automaton's progress is the poset's: a task may be placed once its pending
///    predecessors are placed earlier on the branch (it then starts after their estimated
///    ends); tasks of a together group are placed by one extension with a common start.
///    A node's distance to acceptance is the number of pending tasks not yet placed on its
///    branch, so the nodes closest to acceptance are those with the most tasks placed.
///  - A node is (every usable agent's free time and position, the tasks placed on the
///    branch with their estimated starts and ends). The root holds the usable agents (not
///    `unavailable`, finite availability) that are not members of an existing subteam:
///    existing subteams are never extended.
///  - One extension (one sample): pick a live node (biased as above; a node found with
///    nothing ready is retired), pick one of its ready units (a task, or a together group)
///    uniformly, and sample the agents: SAMP-1 (`sampling_level::tasks`) per action the
///    task needs, as many capable agents as its requirement (max n_j over its subtasks of
///    that action, a `capacity_vector` maximum) minus those already drawn, without
///    replacement, each with weight exp(-(arrival - earliest arrival) / arrival_scale), the
///    biased step toward the region; SAMP-2 (`sampling_level::subtasks`) per detected
///    subtask n_j capable agents the same way, the group being the union. A subtask-level
///    planner sees only detected subtasks: the trailing `fleet_task::estimated_subtasks`
///    are invisible to SAMP-2, and a task with no detected subtask is never planned by it.
///    The start is the latest member arrival (and after the predecessors' ends); the end
///    adds the in-task schedule below; the members are then free at the end, at the region.
///  - In-task schedule (our estimate, the same for both levels): the members start at the
///    region's centre; subtasks are served in their order, each by n_j members (SAMP-2:
///    the ones drawn for it; SAMP-1: the n_j capable members that can reach it first),
///    starting when all of them are there, lasting eta(n_j, a_j, n_j) of the task's
///    duration function.
///  - Answer: among the nodes reached, the one with most tasks placed, then most of them
///    kept (below), then the lowest makespan (latest estimated end), then the earliest
///    drawn. STyLuS* returns the whole branch as per-robot paths; our coordinator executes
///    subteams, and agents on one branch move between groups from task to task, so the plan
///    keeps only the tasks of the branch whose members are used by no earlier task on it,
///    and whose pending predecessors are kept too (a together group is kept whole or not
///    at all). Each kept task becomes one new subteam (ids `first_new_team`, +1, ...) with
///    its estimated start and end; the coordinator replans when they are done. The "most
///    kept" tie-break is ours: among complete branches it prefers the one whose first
///    layer starts the most tasks.
///  - Not taken from STyLuS*: rewiring (commented out in their code too), the suffix
///    (sc-LTL needs none), per-step motion on a transition system (we use the navigation
///    model's travel times between regions).
///
/// Tasks whose requirement (SAMP-2: over detected subtasks) exceeds what the usable fleet
/// (existing subteams' members included) can cover are reported `unassignable`. Teams are
/// checked (distinct usable members, capacity covered, predecessors and together groups)
/// before they are returned.
///
/// Cost: one sample is O(A + T P + g J) for A usable agents, T pending tasks with P
/// predecessors each, a group of g agents and J subtasks, plus a copy of the parent's
/// state, O(A + T) memory per node; travel times between regions are tabulated once,
/// O(A T^2). Budgets are counted in samples so that a replay does not depend on the load.
/// The default budget (`sampling_options::samples`, 50000) was measured on the project's
/// 2-core machine (g++ Release) on a random problem of 80 agents and 28 pending tasks of
/// about 16 subtasks each: 0.34-0.48 s per call for SAMP-1, 0.9-1.2 s for SAMP-2 (its draws
/// are per subtask; the spread is the shared machine's load), about 27000 nodes, some 40 MB (each node holds its agents' row); the test
/// PaperSizedProblemWithTheDefaultBudget in tests/unit/baseline/sampling_test.cpp prints
/// it. Deterministic for the same problem, options and seed.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/baseline/detail/sampling_tree.hpp"
#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/core/units.hpp"
#include "hulk/fleet/concepts.hpp"
#include "hulk/fleet/problem.hpp"
#include "hulk/fleet/types.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/mission_poset.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::baseline {

/// What the sampler places: whole tasks (SAMP-1) or detected subtasks (SAMP-2).
enum class sampling_level : std::uint8_t { tasks, subtasks };

struct sampling_options {
  sampling_level level = sampling_level::tasks;
  /// Tree extensions per call (the work budget; deterministic).
  std::size_t samples = 50000;
  /// Optional wall-clock limit per call (off by default: it makes runs depend on load).
  std::optional<duration> time_limit{};
  /// Probability of extending a node closest to acceptance (STyLuS*: 0.9).
  double goal_bias = 0.9;
  /// s; an agent arriving this much later than the earliest capable one is drawn e times
  /// less often.
  double arrival_scale = 10.0;
  std::uint64_t seed = 1;
};

namespace detail {

template <class Problem>
class sampling_run {
 public:
  using task_type = typename Problem::task_type;
  using agent_type = typename Problem::agent_type;
  using vec = std::remove_cvref_t<decltype(task_traits<task_type>::center(std::declval<const task_type&>()))>;

  sampling_run(const Problem& problem, const sampling_options& options) : p_(problem), opt_(options) {
    if (!(opt_.goal_bias >= 0.0 && opt_.goal_bias <= 1.0))
      throw invalid_argument("sampling_planner: goal_bias must lie in [0, 1]");
    if (!(opt_.arrival_scale > 0.0)) throw invalid_argument("sampling_planner: arrival_scale must be > 0");
    if (p_.num_actions > max_capacity_actions)
      throw invalid_argument("sampling_planner: num_actions " + std::to_string(p_.num_actions) +
                             " exceeds the limit of " + std::to_string(max_capacity_actions));
    read_agents();
    read_tasks();
    tabulate_travel();
  }

  [[nodiscard]] fleet::fleet_plan run() {
    fleet::fleet_plan out;
    out.unassignable = unassignable_;
    if (tasks_.empty()) {
      out.status = status::optimal;
      out.message = "nothing pending";
      return out;
    }
    sampling_tree tree(agents_.size(), tasks_.size());
    tree.reserve(std::min<std::size_t>(opt_.samples, std::size_t{1} << 16) + 1);  // grows past it on demand
    tree.add_root(start_free_);
    sampling_engine rng(opt_.seed);
    stopwatch watch;
    bool timed_out = false;
    std::size_t drawn = 0;
    while (drawn < opt_.samples && !tree.exhausted()) {
      if (opt_.time_limit && drawn % 64 == 0 && watch.elapsed() >= *opt_.time_limit) {
        timed_out = true;
        break;
      }
      ++drawn;
      extend(tree, rng);
    }
    out.work = drawn;
    answer(tree, out);
    if (!out.teams.empty()) {
      out.status = timed_out ? status::time_limit : status::feasible;
      const std::size_t best = tree.best();
      out.message = "best branch: " + std::to_string(tree.depth(best)) + " of " + std::to_string(tasks_.size()) +
                    " pending tasks placed, " + std::to_string(tree.layer(best)) + " start with fresh agents; " +
                    std::to_string(tree.size()) + " nodes";
    } else if (root_has_ready_) {
      out.status = timed_out ? status::time_limit : status::node_limit;
      out.message = "no task placed within the budget";
    } else {
      out.status = status::infeasible;
      out.message = "no pending task can be placed now";
    }
    return out;
  }

 private:
  struct subtask {
    std::size_t required = 1;
    std::size_t action = 0;
    vec location{};
    duration length = 0.0;
  };
  struct task_row {
    std::size_t entry = 0;  ///< Index in problem.tasks
    task_id id{};
    vec center{};
    std::vector<subtask> subtasks{};  ///< The visible ones
    capacity_vector need{};
    bool plannable = false;           ///< Visible and coverable by the root's agents
    time_point not_before = 0.0;      ///< now, and the expected ends of executing predecessors
    std::vector<std::size_t> preds{};  ///< Pending predecessors (rows)
  };

  // ---- reading the problem (validated once, here) ----

  void read_agents() {
    std::set<agent_id> unavailable(p_.unavailable.begin(), p_.unavailable.end());
    std::map<agent_id, std::size_t> row_of;
    for (std::size_t i = 0; i < p_.agents.size(); ++i) {
      const agent_id id = agent_id_of(p_.agents[i], i);
      if (!row_of.emplace(id, i).second)
        throw invalid_argument("sampling_planner: agent id " + std::to_string(id.value()) + " appears twice");
    }
    std::set<agent_id> in_subteam;
    for (const auto& s : p_.subteams) {
      if (!(s.id < p_.first_new_team))
        throw invalid_argument("sampling_planner: existing subteam " + std::to_string(s.id.value()) +
                               " is not below first_new_team");
      for (agent_id m : s.members) {
        if (row_of.count(m) == 0)
          throw invalid_argument("sampling_planner: subteam " + std::to_string(s.id.value()) +
                                 " names agent " + std::to_string(m.value()) + ", not in the fleet");
        in_subteam.insert(m);
      }
    }
    for (std::size_t i = 0; i < p_.agents.size(); ++i) {
      const agent_type& a = p_.agents[i];
      const agent_id id = agent_id_of(a, i);
      const time_point free = agent_traits<agent_type>::available_time(a);
      if (unavailable.count(id) != 0 || !std::isfinite(free)) continue;
      const capability_set caps = agent_traits<agent_type>::capabilities(a);
      for (std::size_t k = 0; k < max_capacity_actions; ++k)
        if (caps.contains_index(k)) ++fleet_cap_[k];
      if (in_subteam.count(id) != 0) continue;
      for (std::size_t k = 0; k < max_capacity_actions; ++k)
        if (caps.contains_index(k)) ++root_cap_[k];
      agents_.push_back(i);
      ids_.push_back(id);
      caps_.push_back(caps);
      start_free_.push_back(std::max(p_.now, free));
      root_row_.emplace(id, agents_.size() - 1);
    }
  }

  void read_tasks() {
    std::map<task_id, std::size_t> entry_of;
    for (std::size_t e = 0; e < p_.tasks.size(); ++e) {
      const auto& t = p_.tasks[e];
      if (!entry_of.emplace(t.id, e).second)
        throw invalid_argument("sampling_planner: task id " + std::to_string(t.id.value()) + " appears twice");
      const bool open = t.state == hulk::task::task_state::pending || t.state == hulk::task::task_state::executing;
      if (open && t.task == nullptr)
        throw invalid_argument("sampling_planner: task " + std::to_string(t.id.value()) + " has no task data");
      if (t.state == hulk::task::task_state::executing && !std::isfinite(t.expected_end))
        throw invalid_argument("sampling_planner: executing task " + std::to_string(t.id.value()) +
                               " has no finite expected end");
    }
    std::map<task_id, std::size_t> row_of;
    for (std::size_t e = 0; e < p_.tasks.size(); ++e) {
      if (p_.tasks[e].state != hulk::task::task_state::pending) continue;
      row_of.emplace(p_.tasks[e].id, tasks_.size());
      tasks_.push_back(read_task(e));
    }
    for (task_row& row : tasks_) {
      for (task_id b : p_.tasks[row.entry].before) {
        if (b == row.id)
          throw invalid_argument("sampling_planner: task " + std::to_string(b.value()) + " must finish before itself");
        const auto e = entry_of.find(b);
        if (e == entry_of.end()) continue;  // not listed: done, constrains nothing
        const auto& pred = p_.tasks[e->second];
        if (pred.state == hulk::task::task_state::pending) row.preds.push_back(row_of.at(b));
        else if (pred.state == hulk::task::task_state::executing)
          row.not_before = std::max(row.not_before, std::max(p_.now, pred.expected_end));
      }
    }
    // Units: a task alone, or the pending members of a together group (placed at once).
    std::map<int, std::size_t> unit_of_group;
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      const int g = p_.tasks[tasks_[k].entry].together_group;
      if (g < 0) {
        units_.push_back({k});
        continue;
      }
      const auto [it, added] = unit_of_group.emplace(g, units_.size());
      if (added) units_.emplace_back();
      units_[it->second].push_back(k);
    }
    for (const auto& u : units_) {
      bool all = true;
      for (std::size_t k : u) all = all && tasks_[k].plannable;
      if (all) plannable_units_.push_back(&u - units_.data());
    }
    for (std::size_t u : plannable_units_) {
      bool ready = true;
      for (std::size_t k : units_[u]) ready = ready && tasks_[k].preds.empty();
      root_has_ready_ = root_has_ready_ || ready;
    }
  }

  task_row read_task(std::size_t e) {
    const auto& entry = p_.tasks[e];
    const task_type& t = *entry.task;
    task_row row;
    row.entry = e;
    row.id = entry.id;
    row.center = task_traits<task_type>::center(t);
    row.not_before = p_.now;
    std::size_t total = 0;
    task_traits<task_type>::for_each_subtask(t, [&](std::size_t, std::size_t, const auto&) { ++total; });
    std::size_t hidden = 0;
    if constexpr (requires { t.estimated_subtasks; })
      if (opt_.level == sampling_level::subtasks) hidden = std::min<std::size_t>(t.estimated_subtasks, total);
    const auto& eta = duration_function_of(t, p_.eta);
    std::size_t j = 0;
    task_traits<task_type>::for_each_subtask(t, [&](std::size_t n, std::size_t a, const auto& location) {
      const std::size_t index = j++;
      if (index >= total - hidden) return;
      capacity_vector::check_action(a);
      if (n == 0)
        throw invalid_argument("sampling_planner: subtask " + std::to_string(index) + " of task " +
                               std::to_string(entry.id.value()) + " requires no agent");
      const duration length = static_cast<duration>(eta(n, a, n));
      if (!(length >= 0.0) || !std::isfinite(length))
        throw invalid_argument("sampling_planner: the duration function gives no finite duration for subtask " +
                               std::to_string(index) + " of task " + std::to_string(entry.id.value()));
      capacity_vector one;
      one[a] = static_cast<capacity_vector::value_type>(n);
      row.need = row.need.max_with(one);
      row.subtasks.push_back({n, a, vec(location), length});
    });
    if (!row.subtasks.empty() && !row.need.fits_in(fleet_cap_)) unassignable_.push_back(row.id);
    row.plannable = !row.subtasks.empty() && row.need.fits_in(root_cap_);
    return row;
  }

  void tabulate_travel() {
    const std::size_t a_n = agents_.size(), t_n = tasks_.size();
    from_start_.assign(a_n * t_n, infinity);
    between_.assign(a_n * t_n * t_n, infinity);
    for (std::size_t i = 0; i < a_n; ++i) {
      const agent_type& a = p_.agents[agents_[i]];
      const vec start = agent_traits<agent_type>::available_position(a);
      for (std::size_t k = 0; k < t_n; ++k) {
        if (!tasks_[k].plannable || !useful(i, k)) continue;
        from_start_[i * t_n + k] = p_.nav.travel_time(a, start, tasks_[k].center);
        for (std::size_t f = 0; f < t_n; ++f)
          if (tasks_[f].plannable && useful(i, f))
            between_[(i * t_n + f) * t_n + k] = p_.nav.travel_time(a, tasks_[f].center, tasks_[k].center);
      }
    }
  }

  /// Agent row i can serve some action task row k needs.
  [[nodiscard]] bool useful(std::size_t i, std::size_t k) const {
    for (std::size_t a = 0; a < max_capacity_actions; ++a)
      if (tasks_[k].need[a] > 0 && caps_[i].contains_index(a)) return true;
    return false;
  }

  // ---- one extension ----

  [[nodiscard]] time_point arrival(const sampling_tree& tree, std::size_t node, std::size_t i, std::size_t k) const {
    const std::size_t t_n = tasks_.size();
    const std::int32_t at = tree.at(node)[i];
    const duration travel =
        at < 0 ? from_start_[i * t_n + k] : between_[(i * t_n + static_cast<std::size_t>(at)) * t_n + k];
    return tree.free(node)[i] + travel;
  }

  void extend(sampling_tree& tree, sampling_engine& rng) {
    const std::size_t node = tree.pick(rng, opt_.goal_bias);
    const auto end = tree.end(node);
    ready_.clear();
    for (std::size_t u : plannable_units_) {
      bool ready = true;
      for (std::size_t k : units_[u]) {
        if (end[k] < infinity) {
          ready = false;
          break;
        }
        for (std::size_t pr : tasks_[k].preds) ready = ready && end[pr] < infinity;
        if (!ready) break;
      }
      if (ready) ready_.push_back(u);
    }
    if (ready_.empty()) {
      tree.retire(node);
      return;
    }
    const auto& unit = units_[ready_[draw_index(rng, ready_.size())]];
    taken_.assign(agents_.size(), 0);
    std::vector<placed_task> placed;
    std::vector<duration> length;
    time_point common = -infinity;
    for (std::size_t k : unit) {
      placed_task p;
      p.task = k;
      std::vector<std::vector<std::size_t>> servers;
      if (!draw_group(tree, node, k, rng, p.members, servers)) return;  // not enough free agents
      for (std::size_t m : p.members) taken_[m] = 1;
      time_point start = tasks_[k].not_before;
      for (std::size_t pr : tasks_[k].preds) start = std::max(start, end[pr]);
      for (std::size_t m : p.members) start = std::max(start, arrival(tree, node, m, k));
      common = std::max(common, start);
      length.push_back(in_task_schedule(k, p.members, servers));
      placed.push_back(std::move(p));
    }
    bool kept = true;
    const auto at = tree.at(node);
    const auto kept_before = tree.kept(node);
    for (std::size_t q = 0; q < placed.size(); ++q) {
      placed[q].start = common;
      placed[q].end = common + length[q];
      for (std::size_t m : placed[q].members) kept = kept && at[m] < 0;
      for (std::size_t pr : tasks_[placed[q].task].preds) kept = kept && kept_before[pr] != 0;
    }
    tree.add_child(node, std::move(placed), kept);
  }

  /// Weights of the candidates for action `a` at task row k (0 for non-candidates).
  void weigh(const sampling_tree& tree, std::size_t node, std::size_t k, std::size_t a) {
    weight_.assign(agents_.size(), 0.0);
    arrive_.assign(agents_.size(), infinity);
    time_point earliest = infinity;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      if (taken_[i] != 0 || !caps_[i].contains_index(a)) continue;
      arrive_[i] = arrival(tree, node, i, k);
      earliest = std::min(earliest, arrive_[i]);
    }
    for (std::size_t i = 0; i < agents_.size(); ++i)
      if (std::isfinite(arrive_[i])) weight_[i] = std::exp(-(arrive_[i] - earliest) / opt_.arrival_scale);
  }

  /// Draws `count` agents of the current weights (taken out as drawn); false if too few.
  bool draw(sampling_engine& rng, std::size_t count, std::vector<std::size_t>& into) {
    for (std::size_t c = 0; c < count; ++c) {
      const std::size_t i = draw_weighted(rng, weight_);
      if (i == weight_.size()) return false;
      weight_[i] = 0.0;
      into.push_back(i);
    }
    return true;
  }

  bool draw_group(const sampling_tree& tree, std::size_t node, std::size_t k, sampling_engine& rng,
                  std::vector<std::size_t>& group, std::vector<std::vector<std::size_t>>& servers) {
    const task_row& row = tasks_[k];
    if (opt_.level == sampling_level::tasks) {
      for (std::size_t a = 0; a < max_capacity_actions; ++a) {
        if (row.need[a] == 0) continue;
        std::size_t have = 0;
        for (std::size_t m : group) have += caps_[m].contains_index(a) ? 1 : 0;
        if (have >= row.need[a]) continue;
        weigh(tree, node, k, a);
        for (std::size_t m : group) weight_[m] = 0.0;
        if (!draw(rng, row.need[a] - have, group)) return false;
      }
    } else {
      for (const subtask& s : row.subtasks) {
        weigh(tree, node, k, s.action);
        servers.emplace_back();
        if (!draw(rng, s.required, servers.back())) return false;
        group.insert(group.end(), servers.back().begin(), servers.back().end());
      }
    }
    std::sort(group.begin(), group.end());
    group.erase(std::unique(group.begin(), group.end()), group.end());
    return true;
  }

  /// The task's duration once its members are at its centre (see the file comment).
  /// `servers` empty: SAMP-1, each subtask served by the n_j capable members that reach it first.
  duration in_task_schedule(std::size_t k, const std::vector<std::size_t>& members,
                            const std::vector<std::vector<std::size_t>>& servers) {
    const task_row& row = tasks_[k];
    local_free_.assign(members.size(), 0.0);
    local_at_.assign(members.size(), &row.center);
    duration done = 0.0;
    std::vector<std::pair<duration, std::size_t>> ready;
    for (std::size_t j = 0; j < row.subtasks.size(); ++j) {
      const subtask& s = row.subtasks[j];
      ready.clear();
      for (std::size_t q = 0; q < members.size(); ++q) {
        const std::size_t i = members[q];
        const bool serves = servers.empty()
                                ? caps_[i].contains_index(s.action)
                                : std::find(servers[j].begin(), servers[j].end(), i) != servers[j].end();
        if (!serves) continue;
        const agent_type& a = p_.agents[agents_[i]];
        ready.emplace_back(local_free_[q] + p_.nav.travel_time(a, *local_at_[q], s.location), q);
      }
      std::sort(ready.begin(), ready.end());
      const std::size_t n = std::min(s.required, ready.size());
      duration begin = 0.0;
      for (std::size_t r = 0; r < n; ++r) begin = std::max(begin, ready[r].first);
      const duration finish = begin + s.length;
      for (std::size_t r = 0; r < n; ++r) {
        local_free_[ready[r].second] = finish;
        local_at_[ready[r].second] = &s.location;
      }
      done = std::max(done, finish);
    }
    return done;
  }

  // ---- the answer ----

  void answer(const sampling_tree& tree, fleet::fleet_plan& out) const {
    std::vector<std::size_t> path;
    for (std::size_t n = tree.best(); n != 0; n = tree.parent(n)) path.push_back(n);
    std::reverse(path.begin(), path.end());
    double makespan = -infinity;
    for (std::size_t n : path) {
      for (const placed_task& p : tree.placed(n)) {
        if (tree.kept(n)[p.task] == 0) continue;
        fleet::planned_team team;
        team.id = team_id{p_.first_new_team.value() + static_cast<team_id::rep_type>(out.teams.size())};
        team.tasks.push_back(tasks_[p.task].id);
        for (std::size_t m : p.members) team.members.push_back(ids_[m]);
        std::sort(team.members.begin(), team.members.end());
        team.start.push_back(p.start);
        team.end.push_back(p.end);
        makespan = std::max(makespan, p.end);
        out.teams.push_back(std::move(team));
      }
    }
    out.predicted_makespan = out.teams.empty() ? infinity : makespan;
    if (const std::string why = check(out); !why.empty()) {
      out.teams.clear();
      out.predicted_makespan = infinity;
      out.status = status::numerical_error;
      out.message = "sampling_planner: internal check failed: " + why;
    }
  }

  /// The plan's teams against the FleetPlanner semantics; empty when they hold.
  [[nodiscard]] std::string check(const fleet::fleet_plan& plan) const {
    std::map<task_id, std::size_t> row_of, team_of;
    for (std::size_t k = 0; k < tasks_.size(); ++k) row_of.emplace(tasks_[k].id, k);
    std::set<agent_id> used;
    for (std::size_t q = 0; q < plan.teams.size(); ++q) {
      const auto& team = plan.teams[q];
      const task_row& row = tasks_[row_of.at(team.tasks.front())];
      capacity_vector have;
      for (agent_id m : team.members) {
        const auto r = root_row_.find(m);
        if (r == root_row_.end()) return "agent " + std::to_string(m.value()) + " is not a free usable agent";
        if (!used.insert(m).second) return "agent " + std::to_string(m.value()) + " is in two teams";
        const capability_set caps = agent_traits<agent_type>::capabilities(p_.agents[agents_[r->second]]);
        for (std::size_t a = 0; a < max_capacity_actions; ++a)
          if (caps.contains_index(a)) ++have[a];
      }
      if (!row.need.fits_in(have)) return "task " + std::to_string(row.id.value()) + " is not covered";
      for (std::size_t pr : row.preds)
        if (team_of.count(tasks_[pr].id) == 0)
          return "a predecessor of task " + std::to_string(row.id.value()) + " is not planned before it";
      team_of.emplace(row.id, q);
    }
    for (const auto& unit : units_) {
      std::size_t planned = 0;
      for (std::size_t k : unit) planned += team_of.count(tasks_[k].id);
      if (planned != 0 && planned != unit.size()) return "a together group is planned in part";
    }
    return {};
  }

  const Problem& p_;
  const sampling_options& opt_;
  std::vector<std::size_t> agents_{};  ///< Problem rows of the root's agents
  std::vector<agent_id> ids_{};
  std::vector<capability_set> caps_{};
  std::vector<time_point> start_free_{};
  std::map<agent_id, std::size_t> root_row_{};  ///< Root agents: id -> row
  capacity_vector fleet_cap_{}, root_cap_{};
  std::vector<task_row> tasks_{};  ///< The pending tasks
  std::vector<std::vector<std::size_t>> units_{};
  std::vector<std::size_t> plannable_units_{};
  bool root_has_ready_ = false;
  std::vector<task_id> unassignable_{};
  std::vector<duration> from_start_{}, between_{};
  // Scratch of one extension.
  std::vector<std::size_t> ready_{};
  std::vector<std::uint8_t> taken_{};
  std::vector<double> weight_{};
  std::vector<time_point> arrive_{};
  std::vector<time_point> local_free_{};
  std::vector<const vec*> local_at_{};
};

}  // namespace detail

/// SAMP-1 / SAMP-2 as a fleet planner (see the file comment). Models `FleetPlanner`.
class sampling_planner {
 public:
  sampling_planner() = default;
  explicit sampling_planner(sampling_options options) : opt_(std::move(options)) {}

  /// Throws `hulk::invalid_argument` on a malformed problem (duplicate ids, a pending task
  /// without data, a subtask needing no agent or an action beyond the capacity table...).
  template <class Problem>
  [[nodiscard]] fleet::fleet_plan plan(const Problem& problem) const {
    detail::sampling_run<Problem> run(problem, opt_);
    return run.run();
  }

  [[nodiscard]] const sampling_options& options() const noexcept { return opt_; }

 private:
  sampling_options opt_{};
};

static_assert(fleet::FleetPlanner<sampling_planner, fleet::planning_problem<>>);

}  // namespace hulk::baseline
