// Concept checks for agents, tasks, duration functions and navigation models (the types the
// assignment search and subteam formation are parametrised by).
#include <hulk/assign.hpp>
#include <hulk/core/archetypes.hpp>
#include <hulk/task/archetypes.hpp>
#include <hulk/team.hpp>

namespace {
struct no_speed {
  Eigen::Vector2d position() const { return {}; }
  hulk::capability_set capabilities() const { return {}; }
  hulk::time_point available_time() const { return 0; }
  Eigen::Vector2d available_position() const { return {}; }
};
struct int_position {
  int position() const { return 0; }
  double max_speed() const { return 1; }
  hulk::capability_set capabilities() const { return {}; }
  hulk::time_point available_time() const { return 0; }
  int available_position() const { return 0; }
};
struct no_subtasks {
  Eigen::Vector2d center() const { return {}; }
  double radius() const { return 1; }
  hulk::task_kind kind = hulk::task_kind::static_known;
};
struct wrong_arity {
  double operator()(std::size_t, std::size_t) const { return 1; }
};
struct no_travel_time {
  double time(const Eigen::Vector2d&, const Eigen::Vector2d&, double) const { return 0; }
};
// Agent-aware: reads the user's agent (ground and aerial robots can differ).
struct by_agent {
  double travel_time(const hulk::basic_agent<2>& a, const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
    return (q - p).lpNorm<1>() / a.speed;
  }
};
// Checked with the agent's own position type, the one the algorithms call it with. (Eigen's
// fixed-size vectors convert implicitly, so a 2-D model taking Vector2d still satisfies the
// concept for 3-D agents; the mismatch fails to compile where the model is called.)
struct planar_only {
  double travel_time(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double v) const { return (q - p).norm() / v; }
};
struct counts_incumbents {
  void on_incumbent(const hulk::assign::incumbent_event&) {}
};
struct misspelt_hook {
  void on_incumbnet(const hulk::assign::incumbent_event&) {}
};
struct wrong_event {
  void on_incumbent(int) {}
};
struct one_right_one_wrong {
  void on_node_expanded(const hulk::assign::node_expanded_event&) {}
  void on_incumbent(const hulk::assign::node_expanded_event&) {}
};
}  // namespace

static_assert(hulk::Agent<hulk::basic_agent<2>>);
static_assert(hulk::Agent<hulk::basic_agent<3>>);
static_assert(hulk::Agent<hulk::basic_agent<Eigen::Dynamic>>);
static_assert(hulk::Agent<hulk::archetypes::agent>);
static_assert(!hulk::Agent<no_speed>);
static_assert(!hulk::Agent<int_position>);

static_assert(hulk::Task<hulk::task_spec<2>>);
static_assert(hulk::Task<hulk::task_spec<3>>);
static_assert(hulk::Task<hulk::archetypes::task>);
static_assert(!hulk::Task<no_subtasks>);

static_assert(hulk::DurationFunction<hulk::saturating_duration>);
static_assert(hulk::DurationFunction<hulk::archetypes::duration_function>);
static_assert(hulk::DurationFunction<decltype([](std::size_t, std::size_t, std::size_t) { return 1.0; })>);
static_assert(!hulk::DurationFunction<wrong_arity>);

static_assert(hulk::NavigationModel<hulk::straight_line_navigation>);
static_assert(hulk::NavigationModel<hulk::archetypes::navigation>);
static_assert(!hulk::NavigationModel<no_travel_time>);
static_assert(hulk::NavigationModel<by_agent, hulk::basic_agent<2>>);
static_assert(!hulk::NavigationModel<by_agent, hulk::basic_agent<3>>);
static_assert(hulk::NavigationModel<planar_only, hulk::basic_agent<2>>);
static_assert(hulk::NavigationModel<hulk::straight_line_navigation, hulk::basic_agent<3>>);
static_assert(hulk::NavigationModel<hulk::archetypes::navigation, hulk::archetypes::agent>);

static_assert(hulk::AgentWithId<hulk::basic_agent<2>>);
static_assert(!hulk::AgentWithId<hulk::archetypes::agent>);

static_assert(hulk::assign::SearchObserver<hulk::null_observer>);
static_assert(hulk::assign::SearchObserver<counts_incumbents>);
static_assert(!hulk::assign::SearchObserver<misspelt_hook>);
static_assert(!hulk::assign::SearchObserver<wrong_event>);
static_assert(!hulk::assign::SearchObserver<one_right_one_wrong>);

static_assert(hulk::task::TaskGraph<hulk::task::task_graph<hulk::task_spec<2>>>);
