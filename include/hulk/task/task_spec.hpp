#pragma once
/// @file
/// Collaborative tasks (paper, eq. 1): omega_m = (S_m, eta_m, {(n_j, a_j, s_j)}): a region,
/// a duration function, and subtasks that each need at least n_j agents performing a_j at
/// s_j. The local case (Sec. III-B) says how a subteam will coordinate inside the region.
/// Algorithms read tasks through `task_traits`, so a user's own task type adapts by
/// providing the members below or by specialising the traits.

#include <Eigen/Core>

#include <concepts>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"

namespace hulk {

/// The three local cases of Sec. III-B.
enum class task_kind {
  static_known,    ///< e.g. delivery: collaborative routing
  static_unknown,  ///< e.g. search and rescue: exploration and coordination (SEC)
  dynamic_known,   ///< e.g. capture of moving targets: dynamic coalition formation (DCF)
};

/// A disc (ball) region S_m.
template <int Dim = 2>
struct region {
  using vector = Eigen::Matrix<double, Dim, 1>;
  vector center = basic_agent<Dim>::zero();
  double radius = 3.0;  ///< docs/scenario.md: task regions are discs of radius 3 m
  [[nodiscard]] bool contains(const vector& p) const { return (p - center).norm() <= radius; }
};

/// One subtask (n_j, a_j, s_j). For uncertain tasks (unknown number or location) the list
/// holds the planner's estimate until detection.
template <int Dim = 2>
struct subtask_spec {
  using vector = Eigen::Matrix<double, Dim, 1>;
  std::size_t required = 1;                    ///< n_j: at least this many capable agents, together
  action_id action{};                          ///< a_j
  vector location = basic_agent<Dim>::zero();  ///< s_j
};

/// A collaborative task as plain data.
template <int Dim = 2>
struct task_spec {
  std::string name{};
  region<Dim> area{};
  task_kind kind = task_kind::static_known;
  std::vector<subtask_spec<Dim>> subtasks{};

  [[nodiscard]] const Eigen::Matrix<double, Dim, 1>& center() const noexcept { return area.center; }
  [[nodiscard]] double radius() const noexcept { return area.radius; }
};

/// How hulk reads a task. The primary template serves types with `center()`, `radius()`,
/// `kind` and `subtasks` (each with `required`, `action`, `location`), such as `task_spec`.
template <class T>
struct task_traits {
  static decltype(auto) center(const T& t)
    requires requires { t.center(); }
  {
    return t.center();
  }
  static double radius(const T& t)
    requires requires { t.radius(); }
  {
    return t.radius();
  }
  static task_kind kind(const T& t)
    requires requires { t.kind; }
  {
    return t.kind;
  }
  /// Optional (paper eq. 1: eta_m belongs to the task): the task's own duration function,
  /// from a member function `duration_function()` or a data member `eta`. Tasks without
  /// one use the caller's global duration function (`duration_function_of`).
  static decltype(auto) duration_function(const T& t)
    requires requires { t.duration_function(); } || requires { t.eta; }
  {
    if constexpr (requires { t.duration_function(); })
      return t.duration_function();
    else
      return (t.eta);
  }
  /// Calls f(required, action_index, location) for each (known or estimated) subtask.
  template <class F>
  static void for_each_subtask(const T& t, F&& f)
    requires requires { t.subtasks.begin(); }
  {
    for (const auto& s : t.subtasks) f(s.required, action_index(s.action), s.location);
  }
};

/// A collaborative task.
///
/// *Syntactic*: through `task_traits<T>`: `center(t)` is a `Position`, `radius(t)` a double,
/// `kind(t)` a `task_kind`, `for_each_subtask(t, f)` calls `f(std::size_t required,
/// std::size_t action_index, const Position& location)`.
/// *Semantic*: radius >= 0; every subtask lies in the region; `required >= 1`.
/// *Models*: `hulk::task_spec<Dim>`.
template <class T>
concept Task = requires(const T& t) {
  requires Position<std::remove_cvref_t<decltype(task_traits<T>::center(t))>>;
  { task_traits<T>::radius(t) } -> std::convertible_to<double>;
  { task_traits<T>::kind(t) } -> std::convertible_to<task_kind>;
  task_traits<T>::for_each_subtask(t, [](std::size_t, std::size_t, const auto&) {});
};

/// The duration function of `task`: its own (`task_traits<T>::duration_function`) when it
/// has one, otherwise `fallback`.
template <class T, class F>
[[nodiscard]] decltype(auto) duration_function_of(const T& task, const F& fallback) {
  if constexpr (requires { task_traits<T>::duration_function(task); })
    return task_traits<T>::duration_function(task);
  else
    return (fallback);
}

}  // namespace hulk
