#pragma once
/// @file
/// Agents (paper, Sec. II-A): position x_i, maximum speed, the actions A_i it can perform,
/// and where and when it becomes available after its current task (t_hat_i, x_hat_i of
/// eq. 9). Algorithms read agents only through `agent_traits`, so any user type adapts by
/// providing the members below or by specialising the traits (Boost.Graph style).

#include <Eigen/Core>

#include <concepts>
#include <cstddef>
#include <type_traits>

#include "hulk/core/action.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"

namespace hulk {

/// A position: an Eigen column vector of doubles (any dimension).
template <class V>
concept Position = std::is_base_of_v<Eigen::MatrixBase<V>, V> && V::ColsAtCompileTime == 1 &&
                   std::is_same_v<typename V::Scalar, double>;

/// How hulk reads an agent. The primary template forwards to members `position()`,
/// `max_speed()`, `capabilities()`, `available_time()`, `available_position()`; specialise
/// it to adapt a type without those members.
template <class T>
struct agent_traits {
  // Each forwarder exists only when the member does, so that `Agent` rejects types that
  // lack one (instead of failing inside the body later).
  static decltype(auto) position(const T& a)
    requires requires { a.position(); }
  {
    return a.position();
  }
  static double max_speed(const T& a)
    requires requires { a.max_speed(); }
  {
    return a.max_speed();
  }
  static capability_set capabilities(const T& a)
    requires requires { a.capabilities(); }
  {
    return a.capabilities();
  }
  static time_point available_time(const T& a)
    requires requires { a.available_time(); }
  {
    return a.available_time();
  }
  static decltype(auto) available_position(const T& a)
    requires requires { a.available_position(); }
  {
    return a.available_position();
  }
  /// Optional: the agent's id, from a data member `id` or a member function `id()`.
  static agent_id id(const T& a)
    requires requires { { a.id } -> std::convertible_to<agent_id>; } ||
             requires { { a.id() } -> std::convertible_to<agent_id>; }
  {
    if constexpr (requires { { a.id } -> std::convertible_to<agent_id>; }) return a.id;
    else return a.id();
  }
};

/// True when hulk can read an id from agents of type T (`agent_traits<T>::id`).
template <class T>
concept AgentWithId = requires(const T& a) {
  { agent_traits<T>::id(a) } -> std::convertible_to<agent_id>;
};

/// An agent of the fleet.
///
/// *Syntactic*: through `agent_traits<T>`: `position(a)` and `available_position(a)` give a
/// `Position` of one dimension, `max_speed(a)` a double, `capabilities(a)` a
/// `capability_set`, `available_time(a)` a `time_point`.
/// *Semantic*: `max_speed(a) > 0`; `available_time(a)` is the time at which the agent is free
/// of its current task (the present time if it is idle), `available_position(a)` where it
/// will be then (its position if idle).
/// *Models*: `hulk::basic_agent<Dim>`, `hulk::archetypes::agent` in tests.
template <class T>
concept Agent = requires(const T& a) {
  requires Position<std::remove_cvref_t<decltype(agent_traits<T>::position(a))>>;
  requires Position<std::remove_cvref_t<decltype(agent_traits<T>::available_position(a))>>;
  { agent_traits<T>::max_speed(a) } -> std::convertible_to<double>;
  { agent_traits<T>::capabilities(a) } -> std::convertible_to<capability_set>;
  { agent_traits<T>::available_time(a) } -> std::convertible_to<time_point>;
};

/// The id of `a`: its own (`agent_traits<T>::id`) when it has one, otherwise `agent_id{index}`,
/// its position in the caller's sequence of agents.
template <class T>
[[nodiscard]] agent_id agent_id_of(const T& a, std::size_t index) {
  if constexpr (AgentWithId<T>) return agent_traits<T>::id(a);
  else return agent_id{index};
}

/// The position type of an agent type.
template <Agent T>
using position_of = std::remove_cvref_t<decltype(agent_traits<T>::position(std::declval<const T&>()))>;

/// A plain agent in `Dim` dimensions (2 in the paper's experiments; Eigen::Dynamic allowed,
/// then positions start empty and must be set).
template <int Dim = 2>
struct basic_agent {
  using vector = Eigen::Matrix<double, Dim, 1>;
  agent_id id{};
  vector pos = zero();
  double speed = 1.5;  ///< m/s (docs/scenario.md: 1.5 for every type)
  capability_set caps{};
  time_point free_at = 0.0;      ///< t_hat_i
  vector free_pos = zero();      ///< x_hat_i

  static vector zero() {
    if constexpr (Dim == Eigen::Dynamic) return vector();
    else return vector::Zero();
  }

  [[nodiscard]] const vector& position() const noexcept { return pos; }
  [[nodiscard]] double max_speed() const noexcept { return speed; }
  [[nodiscard]] capability_set capabilities() const noexcept { return caps; }
  [[nodiscard]] time_point available_time() const noexcept { return free_at; }
  [[nodiscard]] const vector& available_position() const noexcept { return free_pos; }
};

}  // namespace hulk
