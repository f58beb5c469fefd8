#pragma once
/// @file
/// Concepts of the coordinate module: what a local coordination strategy (paper,
/// Sec. III-B) must offer so that the executor (hulk::sim, or a real fleet) can drive it, and
/// which navigation models it can plan with.

#include <Eigen/Core>

#include <concepts>
#include <span>
#include <type_traits>

#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"

namespace hulk::coordinate {

/// A navigation model that local coordination can ask about the agents of
/// `agent_state<Dim, Data>`.
///
/// *Syntactic*: `Data` is void or an `Agent`; the agent the model sees
/// (`navigation_agent_t<Dim, Data>`: `Data`, or the state itself) has the position type the
/// strategies and the world call the model with, `Eigen::Matrix<double, Dim, 1>`; and the
/// model is a `NavigationModel` for that agent type.
/// *Semantic*: those of `NavigationModel` (>= 0, infinity for "cannot get there", zero from a
/// place to itself, the triangle inequality that the routing bounds rely on, pure).
/// *Models*: `straight_line_navigation` and `archetypes::navigation` for any `Data`; an
/// agent-aware model for its own agent type, as the roadmap of tests/unit/coordinate.
template <class Nav, int Dim, class Data = void>
concept LocalNavigationModel = (std::is_void_v<Data> || Agent<Data>)&&std::same_as<
    position_of<navigation_agent_t<Dim, Data>>,
    Eigen::Matrix<double, Dim, 1>>&& NavigationModel<Nav, navigation_agent_t<Dim, Data>>;

/// A local coordination strategy for one subteam on one task.
///
/// *Syntactic*: for a mutable `s`, a const `cs`, a `const Problem& p` (a
/// `local_problem<F, Dim, Nav, Data>` whose navigation model is a
/// `LocalNavigationModel<Nav, Dim, Data>`) and a `std::span<const event> ev`: `s.plan(p)` and
/// `s.update(p, ev)` return `coordination_result<Problem::dimension>`; `cs.stats()` converts
/// to `const planning_stats&`; `cs.last_planning_time()` converts to `hulk::duration`.
///
/// *Semantic*:
///  - `plan(p)` starts (or restarts) the coordination and returns `replanned == true` with a
///    plan for every live agent that is not executing a started subtask; `update(p, ev)` is
///    called after every executor step with the events of that step (possibly none) and
///    returns new plans only when `replanned`.
///  - Plans never use failed agents, hidden subtasks, or agents for actions they lack or
///    places their navigation model cannot reach; the entries of a static subtask share one
///    start time per team.
///  - Every travel time comes from the problem's navigation model, asked with the user's agent
///    object (`travel_time_of`), so the executor, which moves agents by the same model, can
///    keep the planned times.
///  - No entry is timed before `p.earliest_start()` (max of `now` and `not_before`), so
///    subteams given one `not_before` start together; predicted makespans and bounds count
///    the wait.
///  - `status == infeasible` exactly when some known unfinished subtask has fewer than n_j
///    capable live agents in the subteam that can reach it (replanning trigger (III) of
///    Sec. III-C), with `unservable` naming those subtasks.
///  - `task_complete` is true once the strategy knows the task is finished.
///  - Deterministic: the same calls give the same results (randomness only through a seed
///    option); `planning_time` and `stats()` measure the wall-clock time of the calls that
///    planned.
///
/// *Models*: `collaborative_routing<Dim>` (case 1), `sec_exploration` (case 2),
/// `dynamic_coalition_formation<Dim>` (case 3), each for every duration function, navigation
/// model and user agent type; test archetypes in tests/static/coordinate_concepts.cpp.
template <class S, class Problem = local_problem<saturating_duration, 2>>
concept CoordinationStrategy = DurationFunction<typename Problem::duration_function> &&
    LocalNavigationModel<typename Problem::navigation_model, Problem::dimension,
                         typename Problem::agent_data> &&
    requires(S& s, const S& cs, const Problem& p, std::span<const event> ev) {
  { s.plan(p) } -> std::same_as<coordination_result<Problem::dimension>>;
  { s.update(p, ev) } -> std::same_as<coordination_result<Problem::dimension>>;
  { cs.stats() } -> std::convertible_to<const planning_stats&>;
  { cs.last_planning_time() } -> std::convertible_to<duration>;
};

}  // namespace hulk::coordinate
