#pragma once
/// @file
/// Task-level estimates for the assignment search (paper, Sec. III-A.2): what a task needs
/// (its capacity requirement, the input of eq. 6), how much agent-time it holds (the work
/// behind the progress term of eq. 8), and how long a subteam of a given capacity needs
/// for it (the task's duration in t_e, eq. 8).
///
/// The duration model. One agent serves one subtask at a time. A subteam with m_a members
/// capable of action a serves the subtasks of action a in parallel groups of n_j, so the
/// time for action a is at least the work sum_j n_j (eta(n_j, a, n_j) + tau) divided by
/// m_a, and at least the longest subtask with every capable member on it,
/// eta(n_j, a, m_a) + tau; tau is the mean travel between two points of the region
/// (0.905 R for a disc, over the speed). How the actions share members depends on how the
/// capacity is read (team/types.hpp):
///  - covering: a member capable of several actions counts in several m_a, so the subteam
///    may have as few as max_a m_a members, who then also share the whole task's work:
///    the task takes max(max_a(action a's time), sum of all work / max_a m_a);
///  - roles: each member serves its own action, the actions run side by side on
///    sum_a m_a members: the task takes the longest action's time.
/// An unknown task adds the time to sweep its area with a sensing swath of 2 r_s per
/// member. Every term is non-increasing in the capacity, which the search's lower bounds
/// rely on.
///
/// Each task may carry its own duration function (paper eq. 1: eta_m belongs to the task;
/// `task_traits::duration_function`); the profile tabulates it once, so the search itself
/// never calls a duration function.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "hulk/core/capacity.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/task_spec.hpp"
#include "hulk/team/types.hpp"

namespace hulk::assign {

/// Knobs of the duration estimate (defaults from docs/scenario.md).
struct estimate_options {
  double nominal_speed = 1.5;   ///< m/s, for travel inside a region
  double sensing_radius = 2.0;  ///< m, for the sweep of unknown tasks
};

/// What the search needs to know about one task, computed once.
struct task_profile {
  capacity_vector requirement{};                    ///< max n_j per action
  std::array<double, max_capacity_actions> work{};  ///< agent-seconds per action
  double total_work = 0.0;  ///< agent-seconds over all actions, the sweep included
  double travel = 0.0;      ///< tau
  double sweep = 0.0;       ///< agent-seconds to sweep the region (unknown tasks), else 0
  std::size_t num_actions = 0;
  /// longest[a][m - requirement[a]]: the longest subtask of action a served by m capable
  /// members, max_j eta(n_j, a, m), for m from the requirement up to the largest capacity
  /// a subteam can have (larger m read the last entry).
  std::array<std::vector<double>, max_capacity_actions> longest{};
  team::formation_semantics semantics = team::formation_semantics::covering;
};

/// The profile of `task`, with `eta` its duration function. `largest` bounds the capacity
/// per action a subteam can have (tables stop there); all zero means the requirement.
template <Task T, DurationFunction F>
[[nodiscard]] task_profile make_profile(
    const T& task, const F& eta, std::size_t num_actions, const estimate_options& opt = {},
    const capacity_vector& largest = {},
    team::formation_semantics semantics = team::formation_semantics::covering) {
  task_profile p;
  p.num_actions = num_actions;
  p.semantics = semantics;
  const double radius = task_traits<T>::radius(task);
  p.travel = 0.905 * radius / opt.nominal_speed;
  struct item {
    std::size_t required, action;
  };
  std::vector<item> items;
  task_traits<T>::for_each_subtask(task, [&](std::size_t n, std::size_t a, const auto&) {
    capacity_vector::check_action(a);
    if (a >= p.num_actions) p.num_actions = a + 1;
    p.requirement[a] = std::max<capacity_vector::value_type>(
        p.requirement[a], static_cast<capacity_vector::value_type>(n));
    const double w = static_cast<double>(n) * (static_cast<double>(eta(n, a, n)) + p.travel);
    p.work[a] += w;
    p.total_work += w;
    items.push_back({n, a});
  });
  for (std::size_t a = 0; a < p.num_actions; ++a) {
    if (p.requirement[a] == 0) continue;
    const std::size_t lo = p.requirement[a], hi = std::max<std::size_t>(lo, largest[a]);
    p.longest[a].assign(hi - lo + 1, 0.0);
    for (const item& it : items) {
      if (it.action != a) continue;
      for (std::size_t m = lo; m <= hi; ++m)
        p.longest[a][m - lo] =
            std::max(p.longest[a][m - lo], static_cast<double>(eta(it.required, a, m)));
    }
  }
  if (task_traits<T>::kind(task) == task_kind::static_unknown) {
    const double area = std::numbers::pi * radius * radius;
    p.sweep = area / (2.0 * opt.sensing_radius * opt.nominal_speed);
    p.total_work += p.sweep;
  }
  return p;
}

/// Estimated duration of a task served by a subteam of capacity `m` (see the file comment).
/// Infinite when m lacks an action the task needs.
[[nodiscard]] inline duration estimate_duration(const task_profile& p, const capacity_vector& m) {
  double longest = 0.0;
  std::size_t widest = 0, members = 0;
  for (std::size_t a = 0; a < max_capacity_actions; ++a) {
    widest = std::max<std::size_t>(widest, m[a]);
    members += m[a];
  }
  double action_work = 0.0;
  for (std::size_t a = 0; a < p.num_actions; ++a) {
    if (p.requirement[a] == 0) continue;
    if (m[a] < p.requirement[a]) return infinity;
    const auto& table = p.longest[a];
    const double single = table[std::min<std::size_t>(m[a] - p.requirement[a], table.size() - 1)];
    const double by_work = p.work[a] / static_cast<double>(m[a]);
    longest = std::max(longest, std::max(by_work, single + p.travel));
    action_work += p.work[a];
  }
  const std::size_t size = p.semantics == team::formation_semantics::covering ? widest : members;
  const double team = static_cast<double>(std::max<std::size_t>(1, size));
  if (p.semantics == team::formation_semantics::covering)
    longest = std::max(longest, action_work / team);
  return longest + p.sweep / team;
}

}  // namespace hulk::assign
