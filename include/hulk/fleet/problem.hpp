#pragma once
/// @file
/// The fleet planning problem: what a fleet planner (HULK's Alg. 1, or a baseline) is given
/// at a replan. It is the assignment level's plain-data problem (assign/types.hpp) over the
/// coordinator's tasks (`fleet_task`) and the executor's view of every agent
/// (`coordinate::agent_state`), with the user's navigation model wrapped so that it is
/// asked with the user's own agent object, as the local strategies and the world ask it.

#include <Eigen/Core>

#include "hulk/assign/types.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/types.hpp"
#include "hulk/core/units.hpp"
#include "hulk/fleet/types.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"

namespace hulk::fleet {

/// `Nav` asked with the user's agent behind an `agent_state` (`coordinate::travel_time_of`),
/// so that the assignment level sees the same travel times as local coordination.
template <class Nav, int Dim, class Data>
class state_navigation {
 public:
  using vector = Eigen::Matrix<double, Dim, 1>;
  state_navigation() = default;
  explicit state_navigation(const Nav* nav) : nav_(nav) {}
  [[nodiscard]] duration travel_time(const coordinate::agent_state<Dim, Data>& a, const vector& from,
                                     const vector& to) const {
    return coordinate::travel_time_of(nav_ == nullptr ? fallback_ : *nav_, a, from, to);
  }

 private:
  const Nav* nav_ = nullptr;
  Nav fallback_{};
};

/// The problem a fleet planner solves at a replan (see the file comment).
template <int Dim = 2, DurationFunction F = saturating_duration, class Nav = straight_line_navigation,
          class Data = void>
using planning_problem = assign::assignment_problem<fleet_task<Dim, F>, coordinate::agent_state<Dim, Data>, F,
                                                    state_navigation<Nav, Dim, Data>>;

}  // namespace hulk::fleet
