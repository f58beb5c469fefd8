#pragma once
/// @file
/// Case 2 of Sec. III-B (static and unknown subtasks, e.g. search and rescue): simultaneous
/// exploration and coordination (SEC). The number and locations of the subtasks are hidden
/// until an agent comes within the sensing radius, so the subteam explores its region with
/// a collaborative frontier strategy (Holz et al., 2010) on a grid, while the exploration
/// points J^e_t and the detected subtasks J^c_t, together J_t, are assigned in small rolling
/// batches by the case-1 planner (Sec. III-B, "a rolling assignment ... in small batches").
///
/// Rules (ours; the paper leaves them open):
///  - Grid: square cells of `cell_size` over the region's bounding box; a cell belongs to
///    the region when it meets the disc, and is explored once it lies entirely within the
///    sensing radius of a live agent (so a fully explored grid covers the whole disc).
///  - Frontier: unexplored region cells next (4-neighbourhood) to an explored cell, to a cell
///    outside the region or to the grid's edge (the subteam arrives from outside).
///  - Exploration points: farthest-point sampling over the frontier, at least
///    `point_spacing` apart and away from the goals explorers are already heading to, one per
///    available agent at most.
///  - An agent is available when it is alive, has no collaborative work left, and has no
///    exploration goal (idle, goal reached, or goal explored meanwhile). When a detected
///    subtask waits for a team, every live agent without collaborative work is available.
///  - Replanning (a batch) happens when a subtask is detected, done or interrupted, an agent
///    fails, reaches its goal or runs out of entries, or an explorer's goal gets explored.
///    A batch holds up to `batch_size` waiting detected subtasks (in detection order) and,
///    for the first batch of a replan, the exploration points; the case-1 heuristic plans
///    it for the available agents. Each agent commits to at most one collaborative subtask
///    per replan (the first of the plan's subtasks that its whole team can take, by planned
///    start, with the exploration points on the way) or else to its first exploration
///    point; the agents left without a job take the next batch, and so on. The others wait
///    for a later replan (when agents free up), which makes the batches roll. An available
///    agent left without any job heads to the frontier cell it reaches first, so no agent
///    idles while frontiers remain.
///  - Travel: every travel time (the batches, the first exploration point, the nearest
///    frontier) comes from the problem's navigation model; a point or subtask that the model
///    says an agent cannot reach is never its job. Point spacing stays in metres (it is about
///    what sensing covers).
///  - Not-before: no entry is timed before the problem's `not_before` (agents travel, and
///    sense, on the way, and wait at their first goal).
///  - Done when no unexplored region cell remains and every detected subtask is done.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/detail/routing_core.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/routing.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::coordinate {

/// The exploration grid of a disc region (2-D).
class exploration_grid {
 public:
  using vector = Eigen::Vector2d;

  exploration_grid() = default;
  /// Throws `hulk::invalid_argument` for a non-positive cell size or a negative radius.
  exploration_grid(const region<2>& area, double cell_size) : area_(area), cell_(cell_size) {
    if (!(cell_size > 0.0)) throw invalid_argument("exploration_grid: the cell size must be > 0");
    if (!(area.radius >= 0.0))
      throw invalid_argument("exploration_grid: the region radius must be >= 0");
    side_ =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(2.0 * area.radius / cell_)));
    origin_ = area.center - vector::Constant(0.5 * cell_ * static_cast<double>(side_));
    state_.assign(side_ * side_, outside_cell);
    for (std::size_t r = 0; r < side_; ++r)
      for (std::size_t c = 0; c < side_; ++c) {
        // Distance from the disc centre to the cell (a box): clamp the centre into it.
        const vector lo = corner(r, c), hi = lo + vector::Constant(cell_);
        const vector q = area.center.cwiseMax(lo).cwiseMin(hi);
        if ((q - area.center).norm() <= area.radius) {
          state_[r * side_ + c] = open_cell;
          ++remaining_;
        }
      }
  }

  [[nodiscard]] std::size_t side() const noexcept { return side_; }
  [[nodiscard]] std::size_t cells() const noexcept { return state_.size(); }
  [[nodiscard]] double cell_size() const noexcept { return cell_; }
  [[nodiscard]] bool in_region(std::size_t cell) const noexcept {
    return state_[cell] != outside_cell;
  }
  [[nodiscard]] bool explored(std::size_t cell) const noexcept { return state_[cell] == seen_cell; }
  [[nodiscard]] std::size_t unexplored_cells() const noexcept { return remaining_; }
  [[nodiscard]] bool complete() const noexcept { return remaining_ == 0; }
  [[nodiscard]] vector center(std::size_t cell) const {
    return corner(cell / side_, cell % side_) + vector::Constant(0.5 * cell_);
  }

  /// Marks the cells that lie entirely within `radius` of `pos`.
  void sense(const vector& pos, double radius) {
    if (side_ == 0) return;
    auto index = [&](double v, double o) {
      const double k = std::floor((v - o) / cell_);
      return static_cast<long long>(std::clamp(k, 0.0, static_cast<double>(side_ - 1)));
    };
    const long long c0 = index(pos.x() - radius, origin_.x()),
                    c1 = index(pos.x() + radius, origin_.x());
    const long long r0 = index(pos.y() - radius, origin_.y()),
                    r1 = index(pos.y() + radius, origin_.y());
    for (long long r = r0; r <= r1; ++r)
      for (long long c = c0; c <= c1; ++c) {
        const std::size_t k = static_cast<std::size_t>(r) * side_ + static_cast<std::size_t>(c);
        if (state_[k] != open_cell) continue;
        const vector lo = corner(static_cast<std::size_t>(r), static_cast<std::size_t>(c));
        // The farthest point of a box from `pos` is the corner away from it on each axis.
        const vector far(std::max(std::abs(lo.x() - pos.x()), std::abs(lo.x() + cell_ - pos.x())),
                         std::max(std::abs(lo.y() - pos.y()), std::abs(lo.y() + cell_ - pos.y())));
        if (far.norm() <= radius) {
          state_[k] = seen_cell;
          --remaining_;
        }
      }
  }

  [[nodiscard]] bool frontier(std::size_t cell) const noexcept {
    if (state_[cell] != open_cell) return false;
    const std::size_t r = cell / side_, c = cell % side_;
    if (r == 0 || c == 0 || r + 1 == side_ || c + 1 == side_) return true;
    for (std::size_t n : {cell - 1, cell + 1, cell - side_, cell + side_})
      if (state_[n] != open_cell) return true;
    return false;
  }
  [[nodiscard]] std::vector<std::size_t> frontier_cells() const {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < state_.size(); ++k)
      if (frontier(k)) out.push_back(k);
    return out;
  }

 private:
  enum cell_state : unsigned char { outside_cell, open_cell, seen_cell };
  [[nodiscard]] vector corner(std::size_t r, std::size_t c) const {
    return origin_ + cell_ * vector(static_cast<double>(c), static_cast<double>(r));
  }

  region<2> area_{};
  double cell_ = 1.0;
  std::size_t side_ = 0;
  vector origin_ = vector::Zero();
  std::vector<unsigned char> state_{};
  std::size_t remaining_ = 0;
};

/// Knobs of case 2.
struct exploration_options {
  double cell_size = 0.5;         ///< m
  double sensing_radius = 2.0;    ///< m (docs/scenario.md); must match the executor's
  double point_spacing = 1.0;     ///< m between exploration points of one batch
  std::size_t batch_size = 4;     ///< Detected subtasks per rolling batch
  duration visit_duration = 0.0;  ///< Time spent at an exploration point
  /// The case-1 heuristic that plans each batch (a small budget: batches are small and
  /// frequent).
  routing_options routing{.max_evaluations = 600};
};

/// The case-2 strategy (SEC, 2-D regions). Models `CoordinationStrategy` for every navigation
/// model and user agent type of the problem.
class sec_exploration {
 public:
  using options_type = exploration_options;
  sec_exploration() = default;
  explicit sec_exploration(exploration_options options) : opt_(std::move(options)) {}

  template <DurationFunction F, class Nav, class Data>
  requires LocalNavigationModel<Nav, 2, Data>
  [[nodiscard]] coordination_result<2> plan(const local_problem<F, 2, Nav, Data>& p) {
    grid_ = exploration_grid(p.area, opt_.cell_size);
    goal_.assign(p.agents.size(), detail::no_index);
    committed_.assign(p.agents.size(), 0);
    assigned_.assign(p.subtasks.size(), 0);
    teams_.clear();
    sense(p);
    return replan(p, true);
  }

  template <DurationFunction F, class Nav, class Data>
  requires LocalNavigationModel<Nav, 2, Data>
  [[nodiscard]] coordination_result<2> update(const local_problem<F, 2, Nav, Data>& p,
                                              std::span<const event> events) {
    if (goal_.size() != p.agents.size()) return plan(p);
    assigned_.resize(p.subtasks.size(), 0);
    sense(p);
    bool again = false;
    for (const event& e : events) {
      const std::size_t a = agent_index(p, e.agent);
      switch (e.kind) {
        case event_kind::subtask_detected:
          again = true;
          break;
        case event_kind::subtask_done:
          again = true;
          break;
        case event_kind::subtask_interrupted:
          release(p, e.subtask);
          again = true;
          break;
        case event_kind::agent_failed:
        case event_kind::goal_unreachable:  // free it, and plan again from where it is
          if (a != detail::no_index) {
            goal_[a] = detail::no_index;
            committed_[a] = 0;
            for (std::size_t q = 0; q < p.subtasks.size(); ++q)
              if (team_has(q, a) && p.subtasks[q].phase == subtask_phase::pending)
                release(p, p.subtasks[q].id);
          }
          again = true;
          break;
        case event_kind::goal_reached:
        case event_kind::agent_idle:
          if (a != detail::no_index) {
            goal_[a] = detail::no_index;
            if (e.kind == event_kind::agent_idle) committed_[a] = 0;
          }
          again = true;
          break;
        default:
          break;
      }
    }
    for (std::size_t a = 0; a < goal_.size(); ++a)
      if (goal_[a] != detail::no_index && grid_.explored(goal_[a])) {
        goal_[a] = detail::no_index;
        again = true;
      }
    if (again) return replan(p, false);
    coordination_result<2> out;
    out.status = last_status_;
    out.task_complete = complete(p);
    return out;
  }

  [[nodiscard]] const planning_stats& stats() const noexcept { return stats_; }
  [[nodiscard]] duration last_planning_time() const noexcept { return stats_.last; }
  [[nodiscard]] const exploration_options& options() const noexcept { return opt_; }
  [[nodiscard]] const exploration_grid& grid() const noexcept { return grid_; }

 private:
  using vector = Eigen::Vector2d;
  static constexpr const char* who = "sec_exploration";

  template <class Problem>
  static std::size_t agent_index(const Problem& p, agent_id id) {
    for (std::size_t a = 0; a < p.agents.size(); ++a)
      if (p.agents[a].id == id) return a;
    return detail::no_index;
  }
  [[nodiscard]] bool team_has(std::size_t q, std::size_t a) const {
    for (const auto& [sub, agent] : teams_)
      if (sub == q && agent == a) return true;
    return false;
  }
  template <class Problem>
  void release(const Problem& p, subtask_id id) {
    for (std::size_t q = 0; q < p.subtasks.size(); ++q) {
      if (p.subtasks[q].id != id) continue;
      assigned_[q] = 0;
      for (const auto& [sub, agent] : teams_)
        if (sub == q) {
          committed_[agent] = 0;
          goal_[agent] = detail::no_index;
        }
      std::erase_if(teams_, [q](const auto& t) { return t.first == q; });
    }
  }
  template <class Problem>
  void sense(const Problem& p) {
    for (const auto& a : p.agents)
      if (a.alive) grid_.sense(a.pos, opt_.sensing_radius);
  }
  template <class Problem>
  bool complete(const Problem& p) const {
    return grid_.complete() &&
           std::all_of(p.subtasks.begin(), p.subtasks.end(),
                       [](const subtask_state<2>& s) { return s.phase == subtask_phase::done; });
  }

  template <class Problem>
  coordination_result<2> replan(const Problem& p, bool everyone) {
    stopwatch watch;
    coordination_result<2> out;
    out.status = hulk::status::feasible;
    out.replanned = true;
    detail::check_problem(p, who);
    const detail::navigation_ref<typename Problem::navigation_model> nav(p.nav, who);
    const std::vector<std::size_t> waiting = waiting_subtasks(p, nav.get(), out);
    std::vector<std::size_t> avail;
    for (std::size_t a = 0; a < p.agents.size(); ++a) {
      if (!p.agents[a].alive || committed_[a]) continue;
      if (everyone || !waiting.empty() || goal_[a] == detail::no_index) avail.push_back(a);
    }
    const std::vector<std::size_t> frontier = grid_.frontier_cells();
    const std::vector<std::size_t> points = sample_points(p, nav.get(), avail, frontier);
    const std::vector<char> planned = plan_batches(p, nav.get(), avail, points, waiting, out);
    for (std::size_t i = 0; i < avail.size(); ++i)
      if (!planned[i]) out.plans.push_back(head_to_frontier(p, nav.get(), avail[i], frontier));
    std::erase_if(teams_,
                  [&](const auto& t) { return p.subtasks[t.first].phase == subtask_phase::done; });
    last_status_ = out.status;
    out.task_complete = complete(p);
    out.planning_time = watch.elapsed();
    stats_.record(out.planning_time);
    return out;
  }

  // Detected subtasks waiting for a team; those that too few live agents can perform and
  // reach make the answer infeasible.
  template <class Problem, class Nav>
  std::vector<std::size_t> waiting_subtasks(const Problem& p, const Nav& nav,
                                            coordination_result<2>& out) const {
    std::vector<std::size_t> waiting;
    for (std::size_t q = 0; q < p.subtasks.size(); ++q) {
      const subtask_state<2>& s = p.subtasks[q];
      if (s.phase != subtask_phase::pending) continue;
      std::size_t capable = 0;
      for (const auto& a : p.agents)
        capable += a.alive && a.caps.contains(s.action) &&
                   travel_time_of(nav, a, a.free_pos, s.location) < infinity;
      if (capable < s.required) {
        out.unservable.push_back(s.id);
        continue;
      }
      if (!assigned_[q]) waiting.push_back(q);
    }
    if (!out.unservable.empty()) out.status = hulk::status::infeasible;
    return waiting;
  }

  // Exploration points: farthest-point sampling over the frontier (a spacing in metres, as
  // sensing covers), seeded by the goals already taken, or else by the frontier cell that an
  // available agent reaches first.
  template <class Problem, class Nav>
  std::vector<std::size_t> sample_points(const Problem& p, const Nav& nav,
                                         const std::vector<std::size_t>& avail,
                                         const std::vector<std::size_t>& frontier) const {
    std::vector<std::size_t> points;
    if (avail.empty() || frontier.empty()) return points;
    std::vector<double> gap(frontier.size(), infinity);
    bool seeded = false;
    for (std::size_t a = 0; a < p.agents.size(); ++a) {
      if (goal_[a] == detail::no_index || std::find(avail.begin(), avail.end(), a) != avail.end())
        continue;
      seeded = true;
      for (std::size_t f = 0; f < frontier.size(); ++f)
        gap[f] = std::min(gap[f], (grid_.center(frontier[f]) - grid_.center(goal_[a])).norm());
    }
    if (!seeded) {
      std::size_t first = 0;
      double best = infinity;
      for (std::size_t f = 0; f < frontier.size(); ++f)
        for (std::size_t a : avail) {
          const duration t =
              travel_time_of(nav, p.agents[a], p.agents[a].pos, grid_.center(frontier[f]));
          if (t < best) {
            best = t;
            first = f;
          }
        }
      if (best == infinity) return points;
      points.push_back(frontier[first]);
      for (std::size_t f = 0; f < frontier.size(); ++f)
        gap[f] = (grid_.center(frontier[f]) - grid_.center(frontier[first])).norm();
    }
    while (points.size() < avail.size()) {
      std::size_t pick = 0;
      for (std::size_t f = 1; f < frontier.size(); ++f)
        if (gap[f] > gap[pick]) pick = f;
      if (gap[pick] < opt_.point_spacing) break;
      points.push_back(frontier[pick]);
      for (std::size_t f = 0; f < frontier.size(); ++f)
        gap[f] =
            std::min(gap[f], (grid_.center(frontier[f]) - grid_.center(frontier[pick])).norm());
    }
    return points;
  }

  // Rolling batches: the first holds up to `batch_size` waiting subtasks and the exploration
  // points; agents it leaves without a job take the next waiting subtasks, and so on until no
  // agent or no servable subtask is left. Returns, per available agent, whether it got a job.
  template <class Problem, class Nav>
  std::vector<char> plan_batches(const Problem& p, const Nav& nav,
                                 const std::vector<std::size_t>& avail,
                                 const std::vector<std::size_t>& points,
                                 std::vector<std::size_t> queue, coordination_result<2>& out) {
    std::vector<char> planned(avail.size(), 0);
    bool first = true;
    while (true) {
      std::vector<std::size_t> members, slot;  // problem indices, indices into avail
      for (std::size_t i = 0; i < avail.size(); ++i)
        if (!planned[i]) {
          members.push_back(avail[i]);
          slot.push_back(i);
        }
      if (members.empty()) break;
      const std::vector<std::size_t> none;
      const std::vector<char> got =
          plan_batch(p, nav, detail::make_crew(p, members), first ? points : none, queue, out);
      first = false;
      bool progress = false;
      for (std::size_t c = 0; c < got.size(); ++c)
        if (got[c]) {
          planned[slot[c]] = 1;
          progress = true;
        }
      std::erase_if(queue, [&](std::size_t q) { return assigned_[q] != 0; });
      if (!progress || queue.empty()) break;
    }
    return planned;
  }

  // The jobs of one batch: the first waiting subtasks of `queue` that the crew can serve
  // (problem subtask indices in `batch`), then the visits of `cells` that one of it can
  // reach (their cells in `visit_cell`); `loc` holds every job's location.
  struct batch_jobs {
    std::vector<std::size_t> batch{}, visit_cell{};
    std::vector<detail::routing_job> jobs{};
    std::vector<vector> loc{};
  };
  template <class Problem, class Nav>
  batch_jobs make_batch(const Problem& p, const Nav& nav, const detail::routing_crew<2>& crew,
                        const std::vector<std::size_t>& cells,
                        const std::vector<std::size_t>& queue) const {
    batch_jobs b;
    for (std::size_t q : queue) {
      if (b.batch.size() >= opt_.batch_size) break;
      const subtask_state<2>& s = p.subtasks[q];
      detail::routing_job job =
          detail::make_job(p, nav, crew, s, opt_.routing.max_extra_agents, who);
      if (job.eta.empty()) continue;  // wait for busy agents
      b.batch.push_back(q);
      b.loc.push_back(s.location);
      b.jobs.push_back(std::move(job));
    }
    for (std::size_t cell : cells) {
      detail::routing_job job;
      job.group = max_actions;  // visits take no part in the workload bound
      for (std::size_t c = 0; c < crew.members.size(); ++c)
        if (travel_time_of(nav, p.agents[crew.members[c]], crew.start[c], grid_.center(cell)) <
            infinity)
          job.capable.push_back(c);
      if (job.capable.empty()) continue;
      job.eta.push_back(opt_.visit_duration);
      b.visit_cell.push_back(cell);
      b.loc.push_back(grid_.center(cell));
      b.jobs.push_back(std::move(job));
    }
    return b;
  }

  // One batch for `crew`: the case-1 heuristic plans the jobs of `make_batch`, then
  // `commit_batch` keeps what each member does now. Returns, per member, whether it got a job.
  template <class Problem, class Nav>
  std::vector<char> plan_batch(const Problem& p, const Nav& nav,
                               const detail::routing_crew<2>& crew,
                               const std::vector<std::size_t>& cells,
                               const std::vector<std::size_t>& queue, coordination_result<2>& out) {
    batch_jobs b = make_batch(p, nav, crew, cells, queue);
    if (b.jobs.empty()) return std::vector<char>(crew.members.size(), 0);
    const detail::routing_instance in =
        detail::make_instance(p, nav, crew, std::span<const vector>(b.loc), std::move(b.jobs));
    const detail::heuristic_outcome h =
        detail::solve_heuristic(in, {.max_evaluations = opt_.routing.max_evaluations,
                                     .perturbation_moves = opt_.routing.perturbation_moves,
                                     .seed = opt_.routing.seed,
                                     .tolerance = opt_.routing.tolerance});
    return commit_batch(p, crew, b, in, h.best, out);
  }

  // Each member commits to at most one collaborative subtask (by planned start; later ones
  // wait for a later batch, which keeps every kept start time feasible, as dropping jobs only
  // lets agents arrive earlier) with the visits on the way, or else to its first visit.
  template <class Problem>
  std::vector<char> commit_batch(const Problem& p, const detail::routing_crew<2>& crew,
                                 const batch_jobs& b, const detail::routing_instance& in,
                                 const detail::routing_schedule& sch, coordination_result<2>& out) {
    const std::size_t C = crew.members.size(), B = b.batch.size();
    std::vector<char> got(C, 0);
    std::vector<std::size_t> by_start(in.num_jobs);
    for (std::size_t j = 0; j < in.num_jobs; ++j) by_start[j] = j;
    std::stable_sort(by_start.begin(), by_start.end(),
                     [&](std::size_t x, std::size_t y) { return sch.start[x] < sch.start[y]; });
    std::vector<std::size_t> collab(C, detail::no_index);
    for (std::size_t j : by_start) {
      if (j >= B) continue;
      const std::size_t* team = sch.team.data() + sch.team_offset[j];
      bool free = true;
      for (std::size_t m = 0; m < sch.team_size[j]; ++m)
        free = free && collab[team[m]] == detail::no_index;
      if (!free) continue;
      for (std::size_t m = 0; m < sch.team_size[j]; ++m) collab[team[m]] = j;
    }
    std::vector<std::vector<std::size_t>> route(C);
    for (std::size_t j : by_start)
      for (std::size_t m = 0; m < sch.team_size[j]; ++m)
        route[sch.team[sch.team_offset[j] + m]].push_back(j);
    for (std::size_t c = 0; c < C; ++c) {
      const std::size_t a = crew.members[c];
      agent_plan<2> pl;
      pl.agent = p.agents[a].id;
      // A kept visit is timed at the agent's arrival along the entries it keeps (dropped jobs
      // only make it earlier than in the schedule), or at the not-before time.
      std::size_t prev = detail::no_index;
      double free = 0.0;
      auto visit_time = [&](std::size_t v) {
        const double arrive =
            prev == detail::no_index ? in.arrival0(c, v) : free + in.leg(c, prev, v);
        const double start = std::max(arrive, in.not_before);
        prev = v;
        free = start + opt_.visit_duration;
        return p.now + start;
      };
      if (collab[c] != detail::no_index) {
        const std::size_t j = collab[c];
        for (std::size_t v : route[c])  // the visits on the way
          if (v >= B && sch.start[v] < sch.start[j])
            pl.entries.push_back({.time = visit_time(v), .goal = b.loc[v]});
        const subtask_state<2>& s = p.subtasks[b.batch[j]];
        assigned_[b.batch[j]] = 1;
        teams_.emplace_back(b.batch[j], a);
        committed_[a] = 1;
        goal_[a] = detail::no_index;
        pl.entries.push_back({.time = p.now + sch.start[j],
                              .goal = s.location,
                              .action = s.action,
                              .subtask = s.id});
      } else {
        const auto v = std::find_if(route[c].begin(), route[c].end(),
                                    [&](std::size_t job) { return job >= B; });
        if (v == route[c].end()) continue;  // left for the next batch
        goal_[a] = b.visit_cell[*v - B];
        pl.entries.push_back({.time = visit_time(*v), .goal = b.loc[*v]});
      }
      got[c] = 1;
      out.plans.push_back(std::move(pl));
    }
    return got;
  }

  // An available agent left without a job heads to the frontier cell it reaches first (no
  // entry when it reaches none), arriving no earlier than the not-before time.
  template <class Problem, class Nav>
  agent_plan<2> head_to_frontier(const Problem& p, const Nav& nav, std::size_t a,
                                 const std::vector<std::size_t>& frontier) {
    const auto& ag = p.agents[a];
    agent_plan<2> pl;
    pl.agent = ag.id;
    goal_[a] = detail::no_index;
    duration best = infinity;
    for (std::size_t f : frontier) {
      const duration t = travel_time_of(nav, ag, ag.pos, grid_.center(f));
      if (t < best) {
        best = t;
        goal_[a] = f;
      }
    }
    if (goal_[a] != detail::no_index)
      pl.entries.push_back(
          {.time = std::max(p.now + best, p.not_before), .goal = grid_.center(goal_[a])});
    return pl;
  }

  exploration_options opt_{};
  exploration_grid grid_{};
  std::vector<std::size_t> goal_{};  ///< Exploration goal cell per agent, or no_index
  std::vector<char> committed_{};    ///< Has collaborative work in its plan
  std::vector<char> assigned_{};     ///< Per known subtask: a team is on it
  std::vector<std::pair<std::size_t, std::size_t>> teams_{};  ///< (subtask index, agent)
  hulk::status last_status_ = hulk::status::feasible;
  planning_stats stats_{};
};

}  // namespace hulk::coordinate
