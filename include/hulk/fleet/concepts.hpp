#pragma once
/// @file
/// The contracts of the fleet level (paper, Sec. III-C): the fleet planner the coordinator
/// calls at every replan (HULK's Alg. 1 is one model, the baselines others), the set of
/// local strategies it runs inside subteams, the executor it observes (the headless world,
/// or a real fleet's adapter), and its observer.

#include <concepts>
#include <cstddef>
#include <ranges>
#include <span>
#include <type_traits>
#include <utility>
#include <variant>

#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
#include "hulk/fleet/problem.hpp"
#include "hulk/fleet/types.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::fleet {

/// A fleet planner: from the state of the fleet and the task graph to subteams.
///
/// *Syntactic*: for a mutable `p` and a `const Problem& q` (a `planning_problem`),
/// `p.plan(q)` returns `fleet_plan`.
/// *Semantic*: the plan's teams have distinct ids: an existing subteam's own id (it is then
/// `existing`, keeps every usable member and still executes its task first), or new ids from
/// `q.first_new_team` on; members are usable agents (never an `unavailable` one), each in at
/// most one team; tasks are pending tasks of `q`, each in at most one team, every pending
/// predecessor of a task in the plan is in the plan before it, and together groups are in
/// different teams; the capacities cover each team's tasks. `infeasible` with no teams when
/// nothing can be assigned. Deterministic for the same problem and state.
/// *Models*: `hulk_planner` (Inf-H and Greedy as its options); the baselines of baseline/.
template <class P, class Problem = planning_problem<>>
concept FleetPlanner = requires(P& planner, const Problem& problem) {
  { planner.plan(problem) } -> std::same_as<fleet_plan>;
};

namespace detail {
template <class V, class Problem>
struct all_strategies : std::false_type {};
template <class... S, class Problem>
struct all_strategies<std::variant<S...>, Problem>
    : std::bool_constant<(coordinate::CoordinationStrategy<S, Problem> && ...) && sizeof...(S) == 3> {};
}  // namespace detail

/// The kind -> strategy map.
///
/// *Syntactic*: `S::instance` is a `std::variant` of three `CoordinationStrategy` types for
/// `Problem` (alternatives 0, 1, 2 serve static_known, static_unknown, dynamic_known tasks);
/// for a const `s`, `s.make(kind)` returns an `S::instance` holding the alternative of
/// that kind.
/// *Semantic*: `make` returns a fresh, configured strategy each time.
/// *Models*: `strategy_set<Dim, ...>`, `default_strategies<Dim>`.
template <class S, class Problem = coordinate::local_problem<>>
concept StrategySet = requires(const S& s, task_kind k) {
  typename S::instance;
  { s.make(k) } -> std::same_as<typename S::instance>;
} && detail::all_strategies<typename S::instance, Problem>::value;

/// What the coordinator reads from the fleet at every update (the executor contract). The
/// world of hulk::sim models it structurally (it includes no fleet header); a real fleet
/// provides an adapter with the same members.
///
/// *Syntactic*: `E::problem_type` is a `coordinate::local_problem<F, Dim, Nav, Data>` and
/// `E::buffers_type` the storage its views live in; for a const `e`: `e.now()` converts to
/// `time_point`; `e.view(task, members, buf, not_before)` returns an `E::problem_type` (the
/// local problem of those members on that task: their states, the task's known subtasks,
/// its duration function and the navigation model); `e.state(agent)` returns the agent's
/// `coordinate::agent_state`; `e.events()` is a range of records with members `event` (a
/// `coordinate::event`) and `task` (a `task_id`, invalid for agent events): what happened
/// in the last step.
/// *Semantic*: times never decrease between updates; `events()` reports every subtask
/// detection, start, completion and interruption and every agent failure once; a task's
/// known subtasks are appended in detection order and never reordered.
/// *Models*: `hulk::sim::world<F, Dim, Nav, Data>`; the archetype in tests/static.
template <class E>
concept FleetExecutor = requires(const E& e, task_id t, std::span<const agent_id> m,
                                 typename E::buffers_type& buf, agent_id a, time_point nb) {
  typename E::problem_type;
  { e.now() } -> std::convertible_to<time_point>;
  { e.view(t, m, buf, nb) } -> std::same_as<typename E::problem_type>;
  { e.state(a) } -> std::same_as<typename E::problem_type::agent_type>;
  { e.events() } -> std::ranges::input_range;
  requires requires(std::ranges::range_reference_t<decltype(e.events())> r) {
    { r.event } -> std::convertible_to<coordinate::event>;
    { r.task } -> std::convertible_to<task_id>;
  };
};

/// An observer of the coordinator.
///
/// *Syntactic*: `hulk::null_observer`, or a type with `on_trace(const trace_record&)` (every
/// record of the run's trace) and optionally `on_planning_problem(const Problem&)` (a
/// template, or taking the coordinator's `planning_problem`: the problem of every planning
/// call). A type without an `on_trace` that takes a record (none, misspelt, or the wrong
/// parameter) is rejected, so a misspelt hook is a compile error instead of a silent observer.
/// *Semantic*: hooks record; they do not throw and do not change the coordinator.
/// *Models*: `null_observer`; the recorders of tests/unit/fleet and examples/hulk_sim.
template <class O>
concept CoordinatorObserver =
    std::same_as<std::remove_cvref_t<O>, null_observer> || requires(O& o, const trace_record& r) { o.on_trace(r); };

}  // namespace hulk::fleet
