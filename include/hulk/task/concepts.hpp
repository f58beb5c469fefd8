#pragma once
/// @file
/// Concepts of the task module: what a mission's poset must offer to enter a task graph,
/// and what the assignment search (paper, Alg. 1) may ask of a task graph.

#include <concepts>
#include <cstddef>
#include <ranges>
#include <string>
#include <utility>

#include "hulk/core/ids.hpp"
#include "hulk/task/mission_poset.hpp"

namespace hulk::task {

namespace detail {
template <class R>
using range_of = std::ranges::range_value_t<R>;
}  // namespace detail

/// The tasks of one mission and their relations, by local index 0..task_count()-1.
///
/// *Syntactic*: on a const `p`: `p.task_count()` converts to `std::size_t`;
/// `p.before_pairs()` is an input range of pair-likes whose `first` and `second` convert to
/// `std::size_t`; `p.together_groups()` is an input range of input ranges of indices.
/// Optionally `p.task_name(i)` converts to `std::string` (used for names and messages).
/// *Semantic*: every index is below `task_count()`; `(a, b)` in `before_pairs()` means a
/// finishes before b starts; members of a group start at the same time. Consistency
/// (no cycle, no ordered pair inside a group) is checked by `task_graph::add_mission`.
/// *Models*: `hulk::task::mission_poset`, `hulk::ltl::poset`.
template <class P>
concept MissionPoset = requires(const P& p) {
  { p.task_count() } -> std::convertible_to<std::size_t>;
  { p.before_pairs() } -> std::ranges::input_range;
  { p.together_groups() } -> std::ranges::input_range;
}
&&requires(const detail::range_of<decltype(std::declval<const P&>().before_pairs())>& e) {
  { e.first } -> std::convertible_to<std::size_t>;
  { e.second } -> std::convertible_to<std::size_t>;
}
&&std::ranges::input_range<detail::range_of<decltype(std::declval<const P&>().together_groups())>>&&
    std::convertible_to<
        detail::range_of<detail::range_of<decltype(std::declval<const P&>().together_groups())>>,
        std::size_t>;

/// What the receding-horizon assignment reads from the task graph (paper, Alg. 1 and
/// eq. 6: ready tasks, their predecessors `Pre`, groups that start together).
///
/// *Syntactic*: on a const `g` and a `task_id t`: `g.task_count()`, `g.state(t)` (a
/// `task_state`), `g.mission(t)` (a `mission_id`), and forward ranges of `task_id` from
/// `g.predecessors(t)`, `g.successors(t)`, `g.together_group(t)`,
/// `g.pending_together_group(t)`, `g.unfinished()` and `g.ready()`; `g.is_ready(t)`
/// converts to `bool`.
/// *Semantic*: ids are dense and stable; the before relation is acyclic; `state(t)` is any
/// of the five `task_state`s, `finished`, `failed` and `cancelled` being terminal;
/// `unfinished()` are the pending and executing tasks; `ready()` are the pending tasks whose
/// predecessors are all finished or executing; no pending task has a failed or cancelled
/// predecessor, nor, unless it was reopened, a failed together partner (a failure has
/// cascaded to them); an executing task's predecessors are finished. `together_group(t)` contains
/// `t` and every task that must start with it, whatever its state; `pending_together_group(t)` is
/// its pending members, the ones a consumer must still start at the same time (after a task is
/// reopened, its group may mix executing and pending members).
/// *Models*: `hulk::task::task_graph<P>` for any payload `P`.
template <class G>
concept TaskGraph = requires(const G& g, task_id t) {
  { g.task_count() } -> std::convertible_to<std::size_t>;
  { g.state(t) } -> std::same_as<task_state>;
  { g.mission(t) } -> std::convertible_to<mission_id>;
  { g.is_ready(t) } -> std::convertible_to<bool>;
  { g.predecessors(t) } -> std::ranges::forward_range;
  { g.successors(t) } -> std::ranges::forward_range;
  { g.together_group(t) } -> std::ranges::forward_range;
  { g.pending_together_group(t) } -> std::ranges::forward_range;
  { g.unfinished() } -> std::ranges::forward_range;
  { g.ready() } -> std::ranges::forward_range;
  requires std::same_as<
      std::remove_cvref_t<std::ranges::range_reference_t<decltype(g.predecessors(t))>>, task_id>;
  requires std::same_as<
      std::remove_cvref_t<std::ranges::range_reference_t<decltype(g.pending_together_group(t))>>,
      task_id>;
  requires std::same_as<
      std::remove_cvref_t<std::ranges::range_reference_t<decltype(g.unfinished())>>, task_id>;
  requires std::same_as<std::remove_cvref_t<std::ranges::range_reference_t<decltype(g.ready())>>,
                        task_id>;
};

}  // namespace hulk::task
