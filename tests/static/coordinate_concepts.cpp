// Concept checks for the coordinate module: CoordinationStrategy and LocalNavigationModel,
// positive and negative.
#include <hulk/coordinate.hpp>
#include <hulk/task/archetypes.hpp>

#include <Eigen/Core>

#include <span>
#include <type_traits>
#include <utility>

namespace {
namespace co = hulk::coordinate;
using problem2 = co::local_problem<hulk::saturating_duration, 2>;
using problem3 = co::local_problem<hulk::saturating_duration, 3>;

// The smallest strategy: never plans anything.
struct archetype {
  co::coordination_result<2> plan(const problem2&) { return {}; }
  co::coordination_result<2> update(const problem2&, std::span<const co::event>) { return {}; }
  const co::planning_stats& stats() const { return stats_; }
  hulk::duration last_planning_time() const { return 0.0; }
  co::planning_stats stats_{};
};
struct no_update {
  co::coordination_result<2> plan(const problem2&) { return {}; }
  const co::planning_stats& stats() const { return stats_; }
  hulk::duration last_planning_time() const { return 0.0; }
  co::planning_stats stats_{};
};
struct plans_return_bool {
  bool plan(const problem2&) { return true; }
  co::coordination_result<2> update(const problem2&, std::span<const co::event>) { return {}; }
  const co::planning_stats& stats() const { return stats_; }
  hulk::duration last_planning_time() const { return 0.0; }
  co::planning_stats stats_{};
};
struct no_planning_time {
  co::coordination_result<2> plan(const problem2&) { return {}; }
  co::coordination_result<2> update(const problem2&, std::span<const co::event>) { return {}; }
};
struct custom_eta {
  double operator()(std::size_t, std::size_t, std::size_t) const { return 1.0; }
};
using custom_problem = co::local_problem<custom_eta, 2>;
}  // namespace

static_assert(co::CoordinationStrategy<co::collaborative_routing<2>>);
static_assert(co::CoordinationStrategy<co::sec_exploration>);
static_assert(co::CoordinationStrategy<co::dynamic_coalition_formation<2>>);
static_assert(co::CoordinationStrategy<co::collaborative_routing<3>, problem3>);
static_assert(co::CoordinationStrategy<co::dynamic_coalition_formation<3>, problem3>);
static_assert(co::CoordinationStrategy<co::collaborative_routing<2>, custom_problem>,
              "any duration function");
static_assert(co::CoordinationStrategy<archetype>);

static_assert(!co::CoordinationStrategy<int>);
static_assert(!co::CoordinationStrategy<no_update>);
static_assert(!co::CoordinationStrategy<plans_return_bool>);
static_assert(!co::CoordinationStrategy<no_planning_time>);
static_assert(!co::CoordinationStrategy<co::collaborative_routing<3>, problem2>,
              "dimensions must match");
static_assert(!co::CoordinationStrategy<co::sec_exploration, problem3>, "SEC is 2-D");
static_assert(!co::CoordinationStrategy<archetype, custom_problem>);

static_assert(hulk::Agent<co::agent_state<2>>);
static_assert(hulk::Agent<co::agent_state<3>>);

// The user's agents and navigation model (issue 8, point 8): a robot type of the user's own
// and a model that takes only robots.
namespace coordinate_concepts_test {
struct robot {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  bool aerial = false;
  const Eigen::Vector2d& position() const { return at; }
  double max_speed() const { return 1.5; }
  hulk::capability_set capabilities() const { return {}; }
  hulk::time_point available_time() const { return 0.0; }
  const Eigen::Vector2d& available_position() const { return at; }
};
struct robot3 {
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& position() const { return at; }
  double max_speed() const { return 1.5; }
  hulk::capability_set capabilities() const { return {}; }
  hulk::time_point available_time() const { return 0.0; }
  const Eigen::Vector3d& available_position() const { return at; }
};
struct robot_nav {
  hulk::duration travel_time(const robot& r, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) const {
    return (r.aerial ? (b - a).norm() : (b - a).cwiseAbs().sum()) / r.max_speed();
  }
};
namespace co = hulk::coordinate;
using robot_problem = co::local_problem<hulk::saturating_duration, 2, robot_nav, robot>;
using robotless_problem = co::local_problem<hulk::saturating_duration, 2, robot_nav>;
using archetype_problem =
    co::local_problem<hulk::saturating_duration, 2, hulk::archetypes::navigation>;

static_assert(co::LocalNavigationModel<hulk::straight_line_navigation, 2>);
static_assert(co::LocalNavigationModel<hulk::straight_line_navigation, 3>);
static_assert(co::LocalNavigationModel<hulk::straight_line_navigation, 2, robot>);
static_assert(co::LocalNavigationModel<hulk::archetypes::navigation, 2, robot>);
static_assert(co::LocalNavigationModel<robot_nav, 2, robot>);
static_assert(co::LocalNavigationModel<hulk::straight_line_navigation, 3, robot3>);
static_assert(!co::LocalNavigationModel<robot_nav, 2>, "agent states without robots");
static_assert(!co::LocalNavigationModel<robot_nav, 2, robot3>, "a model for another agent type");
static_assert(!co::LocalNavigationModel<hulk::straight_line_navigation, 3, robot>,
              "the robots' positions are 2-D");
static_assert(!co::LocalNavigationModel<hulk::straight_line_navigation, 2, int>, "not an Agent");
static_assert(!co::LocalNavigationModel<int, 2>);

static_assert(co::CoordinationStrategy<co::collaborative_routing<2>, robot_problem>);
static_assert(co::CoordinationStrategy<co::sec_exploration, robot_problem>);
static_assert(co::CoordinationStrategy<co::dynamic_coalition_formation<2>, robot_problem>);
static_assert(co::CoordinationStrategy<co::collaborative_routing<2>, archetype_problem>);
static_assert(!co::CoordinationStrategy<co::collaborative_routing<2>, robotless_problem>,
              "the problem's model cannot be asked about its agents");
static_assert(!co::CoordinationStrategy<co::sec_exploration, robotless_problem>);
static_assert(!co::CoordinationStrategy<co::dynamic_coalition_formation<2>, robotless_problem>);
static_assert(!co::CoordinationStrategy<archetype, robot_problem>, "plans robotless problems only");

static_assert(hulk::Agent<co::agent_state<2, robot>>);
static_assert(std::is_same_v<robot_problem::agent_type, co::agent_state<2, robot>>);
static_assert(std::is_same_v<co::navigation_agent_t<2, robot>, robot>);
static_assert(std::is_same_v<co::navigation_agent_t<2, void>, co::agent_state<2>>);
static_assert(std::is_same_v<decltype(co::agent_state_of(std::declval<const robot&>(), 0)),
                             co::agent_state<2, robot>>);
static_assert(std::is_same_v<co::local_problem<hulk::saturating_duration, 2>,
                             co::local_problem<hulk::saturating_duration, 2,
                                               hulk::straight_line_navigation, void>>,
              "straight lines and no user agents by default");
static_assert(std::is_aggregate_v<robot_problem>);
static_assert(std::is_aggregate_v<co::agent_state<2, robot>>);
}  // namespace coordinate_concepts_test

namespace coordinate_concepts_test {
template <class A>
concept state_of_temporary = requires {
  co::agent_state_of(std::declval<A&&>(), 0);
};
static_assert(!state_of_temporary<robot>, "a state must not point at a temporary");
static_assert(state_of_temporary<robot&>);
}  // namespace coordinate_concepts_test
