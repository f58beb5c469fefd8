#pragma once
/// @file
/// Navigation-time models T_nav (paper, eqs. 8 and 9) and the one definition of eq. (9):
/// when an agent can be at a place.
///
/// A model answers in one of two forms, and every algorithm of hulk asks through
/// `hulk::travel_time(nav, agent, from, to)`, which picks the form the model offers:
///  - agent-aware: `nav.travel_time(agent, from, to)`: the model sees the user's agent (its
///    type, kind or size), so ground and aerial agents, or a roadmap per robot class, differ;
///  - speed-only: `nav.travel_time(from, to, speed)`: the agent enters through its maximum
///    speed (`agent_traits<A>::max_speed`), as for straight-line motion.
/// When a model offers both, the agent-aware form wins.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <string>
#include <type_traits>

#include "hulk/core/agent.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/units.hpp"

namespace hulk {

/// Straight-line motion at the given speed (an open workspace, as in the paper's Sec. V).
/// A team moves at its slowest member's speed.
struct straight_line_navigation {
  template <class A, class B>
  [[nodiscard]] duration travel_time(const Eigen::MatrixBase<A>& from,
                                     const Eigen::MatrixBase<B>& to, double speed) const {
    return (to - from).norm() / speed;
  }
};

namespace detail {
template <class N, class A, class P>
concept agent_aware_navigation = requires(const N& nav, const A& a, const P& p) {
  { nav.travel_time(a, p, p) } -> std::convertible_to<duration>;
};
template <class N, class P>
concept speed_navigation = requires(const N& nav, const P& p, double speed) {
  { nav.travel_time(p, p, speed) } -> std::convertible_to<duration>;
};
}  // namespace detail

/// T_nav(from, to) for `agent` under `nav` (see the file comment for the two forms).
template <class Nav, Agent A, class P>
requires detail::agent_aware_navigation<Nav, A, P> || detail::speed_navigation<Nav, P>
[[nodiscard]] duration travel_time(const Nav& nav, const A& agent, const P& from, const P& to) {
  if constexpr (detail::agent_aware_navigation<Nav, A, P>)
    return static_cast<duration>(nav.travel_time(agent, from, to));
  else
    return static_cast<duration>(nav.travel_time(from, to, agent_traits<A>::max_speed(agent)));
}

/// A navigation-time model for agents of type `A`.
///
/// *Syntactic*: `hulk::travel_time(nav, a, p, q)` is well formed for a `const A& a` and two
/// positions of `A`'s own position type (`position_of<A>`: the type, and so the dimension,
/// the algorithms call it with), that is `nav.travel_time(a, p, q)` or
/// `nav.travel_time(p, q, speed)` returns something convertible to `hulk::duration`.
/// *Semantic*: >= 0 and never NaN; infinity means "cannot get there" (such an agent is never
/// counted for that place); zero when from == to; satisfies the triangle inequality (the
/// search's bounds rely on it); the speed-only form is non-increasing in speed; pure.
/// *Models*: `straight_line_navigation`, `hulk::archetypes::navigation`, and agent-aware
/// models such as the roadmap of tests/unit/coordinate.
template <class N, class A = basic_agent<2>>
concept NavigationModel = Agent<A> && requires(const N& nav, const A& a, const position_of<A>& p) {
  { hulk::travel_time(nav, a, p, p) } -> std::convertible_to<duration>;
};

/// Eq. (9): the earliest time `agent` can be at `target`, when it becomes available at
/// `free_at` at `free_pos` (t_hat_i, x_hat_i) and the clock reads `now`:
///   t = max(now, t_hat_i) + T_nav(x_hat_i, target).
/// Infinite when the agent never becomes available or cannot reach the target. Throws
/// `hulk::invalid_argument` when the model answers NaN or a negative time.
template <class Nav, Agent A, class P>
[[nodiscard]] time_point arrival_time(const Nav& nav, const A& agent, time_point free_at,
                                      const P& free_pos, const P& target, time_point now) {
  if (!(free_at < infinity)) return infinity;
  const duration d = travel_time(nav, agent, free_pos, target);
  if (!(d >= 0.0))
    throw invalid_argument("navigation model: travel time " + std::to_string(d) +
                           " (must be >= 0, or infinity for unreachable)");
  return std::max(now, free_at) + d;
}

/// Eq. (9) with t_hat_i and x_hat_i read from the agent (`available_time`,
/// `available_position`).
template <class Nav, Agent A>
[[nodiscard]] time_point arrival_time(const Nav& nav, const A& agent, const position_of<A>& target,
                                      time_point now) {
  return arrival_time(nav, agent, static_cast<time_point>(agent_traits<A>::available_time(agent)),
                      position_of<A>(agent_traits<A>::available_position(agent)), target, now);
}

}  // namespace hulk
