// The sim module's world accepts every hulk Agent and drives every CoordinationStrategy, with
// any navigation model that can be asked about its agents.
#include <hulk/coordinate.hpp>
#include <hulk/sim.hpp>

#include <Eigen/Core>

#include <concepts>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

namespace {
namespace co = hulk::coordinate;
using world2 = hulk::sim::world<hulk::saturating_duration, 2>;
template <class S>
concept runnable = requires(world2& w, S& s, std::span<const hulk::agent_id> team) {
  hulk::sim::run_local(w, hulk::task_id{0u}, team, s);
};
}  // namespace

static_assert(
    std::is_same_v<world2::problem_type, co::local_problem<hulk::saturating_duration, 2>>);
static_assert(runnable<co::collaborative_routing<2>>);
static_assert(runnable<co::sec_exploration>);
static_assert(runnable<co::dynamic_coalition_formation<2>>);
static_assert(!runnable<co::collaborative_routing<3>>);
static_assert(!runnable<int>);
static_assert(std::is_aggregate_v<hulk::sim::world_options>);
static_assert(std::is_aggregate_v<hulk::sim::run_options>);

// A world of user robots moved by an agent-aware model (issue 8, point 8).
namespace sim_concepts_test {
struct robot {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  bool aerial = false;
  const Eigen::Vector2d& position() const { return at; }
  double max_speed() const { return 1.5; }
  hulk::capability_set capabilities() const { return {}; }
  hulk::time_point available_time() const { return 0.0; }
  const Eigen::Vector2d& available_position() const { return at; }
};
struct robot_nav {
  hulk::duration travel_time(const robot& r, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) const {
    return (r.aerial ? (b - a).norm() : (b - a).cwiseAbs().sum()) / r.max_speed();
  }
};
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using robot_world = sim::world<hulk::saturating_duration, 2, robot_nav, robot>;
using world2 = sim::world<hulk::saturating_duration, 2>;

template <class W, class S>
concept runnable_in = requires(W& w, S& s, std::span<const hulk::agent_id> team) {
  sim::run_local(w, hulk::task_id{0u}, team, s);
};
template <class Nav, class Data>
concept world_for = requires {
  typename sim::world<hulk::saturating_duration, 2, Nav, Data>;
};
template <class W>
concept adds_bare_agents = requires(W& w) {
  w.add_agent(Eigen::Vector2d::Zero(), 1.5, hulk::capability_set{});
};
template <class W, class A>
concept adds = requires(W& w, const A& a) {
  w.add_agent(a);
};

static_assert(std::is_same_v<robot_world::problem_type,
                             co::local_problem<hulk::saturating_duration, 2, robot_nav, robot>>);
static_assert(
    std::is_same_v<world2,
                   sim::world<hulk::saturating_duration, 2, hulk::straight_line_navigation, void>>);
static_assert(runnable_in<robot_world, co::collaborative_routing<2>>);
static_assert(runnable_in<robot_world, co::sec_exploration>);
static_assert(runnable_in<robot_world, co::dynamic_coalition_formation<2>>);
static_assert(!runnable_in<robot_world, co::collaborative_routing<3>>);
static_assert(world_for<robot_nav, robot>);
static_assert(world_for<hulk::straight_line_navigation, robot>);
static_assert(!world_for<robot_nav, void>, "the model must take the world's agents");
static_assert(!world_for<int, void>);
static_assert(adds_bare_agents<world2>);
static_assert(!adds_bare_agents<robot_world>, "a robot world keeps robots");
static_assert(adds<robot_world, robot>);
static_assert(adds<world2, robot>);
static_assert(!adds<robot_world, hulk::basic_agent<2>>, "no robot can be made from it");
static_assert(std::is_same_v<robot_world::buffers_type, sim::problem_buffers<2, robot>>);
}  // namespace sim_concepts_test

// The executor contract of sim/world.hpp, as a coordinator uses it (issue 9): what it writes
// (tasks under its own ids, assignments, plans, steps) and what it reads (time, the last
// step's events, agent states, local problems, activity accounting). Structural: the world
// includes no fleet header.
namespace sim_executor_test {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using world2 = sim::world<hulk::saturating_duration, 2>;

template <class W>
concept coordinated_world = requires(W& w, const W& cw, hulk::task_id t, hulk::agent_id a,
                                     const hulk::task_spec<2>& spec, hulk::saturating_duration eta,
                                     std::vector<co::plan_entry<2>> plan,
                                     const co::coordination_result<2>& r,
                                     std::span<const hulk::agent_id> team,
                                     typename W::buffers_type& buf) {
  { w.add_task(t, spec, eta) } -> std::same_as<hulk::task_id>;
  { w.add_task(spec, eta) } -> std::same_as<hulk::task_id>;
  w.assign(a, t);
  { cw.assignment(a) } -> std::same_as<hulk::task_id>;
  w.set_plan(a, plan);
  w.apply(r);
  w.schedule_random_failures(0.1, 300.0, std::uint64_t{1});
  { w.step() } -> std::same_as<std::span<const sim::world_event>>;
  { cw.events() } -> std::same_as<std::span<const sim::world_event>>;
  { cw.now() } -> std::convertible_to<hulk::time_point>;
  { cw.state(a) } -> std::same_as<typename W::problem_type::agent_type>;
  { cw.view(t, team, buf, 0.0) } -> std::same_as<typename W::problem_type>;
  { cw.task_done(t) } -> std::same_as<bool>;
  { cw.activity_time() } -> std::same_as<const sim::activity_totals&>;
  { cw.activity_sample() } -> std::same_as<sim::activity_snapshot>;
  { cw.timeline() } -> std::same_as<std::span<const sim::activity_record>>;
};

static_assert(coordinated_world<world2>);
static_assert(coordinated_world<sim_concepts_test::robot_world>);
static_assert(!coordinated_world<int>);
static_assert(std::is_aggregate_v<sim::activity_counts>);
static_assert(std::is_aggregate_v<sim::activity_totals>);
static_assert(sim::activity_kinds == 5 && sim::activity_slot(co::agent_activity::failed) == 4);
}  // namespace sim_executor_test
