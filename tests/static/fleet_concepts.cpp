// Concept checks for the fleet level: FleetPlanner, StrategySet, FleetExecutor, positive and
// negative, with archetypes.
#include <hulk/fleet.hpp>
#include <hulk/sim.hpp>

#include <span>
#include <vector>

namespace fleet_static {

using problem = hulk::fleet::planning_problem<>;
using local = hulk::coordinate::local_problem<>;

// A planner archetype: the least a planner must offer.
struct planner_archetype {
  hulk::fleet::fleet_plan plan(const problem&) { return {}; }
};
struct plans_nothing {};
struct returns_the_wrong_type {
  int plan(const problem&) { return 0; }
};

// A strategy archetype.
struct strategy_archetype {
  hulk::coordinate::coordination_result<2> plan(const local&) { return {}; }
  hulk::coordinate::coordination_result<2> update(const local&, std::span<const hulk::coordinate::event>) { return {}; }
  const hulk::coordinate::planning_stats& stats() const { return s; }
  hulk::duration last_planning_time() const { return 0.0; }
  hulk::coordinate::planning_stats s;
};
struct not_a_strategy {};

// An executor archetype: a real fleet's adapter needs these members.
struct executor_archetype {
  using problem_type = local;
  using buffers_type = hulk::sim::problem_buffers<2, void>;
  struct record {
    hulk::coordinate::event event;
    hulk::task_id task;
  };
  hulk::time_point now() const { return 0.0; }
  problem_type view(hulk::task_id, std::span<const hulk::agent_id>, buffers_type&, hulk::time_point) const { return {}; }
  hulk::coordinate::agent_state<2> state(hulk::agent_id) const { return {}; }
  std::vector<record> events() const { return {}; }
};
struct executor_without_events {
  using problem_type = local;
  using buffers_type = hulk::sim::problem_buffers<2, void>;
  hulk::time_point now() const { return 0.0; }
  problem_type view(hulk::task_id, std::span<const hulk::agent_id>, buffers_type&, hulk::time_point) const { return {}; }
  hulk::coordinate::agent_state<2> state(hulk::agent_id) const { return {}; }
};

}  // namespace fleet_static

static_assert(hulk::fleet::FleetPlanner<hulk::fleet::hulk_planner, fleet_static::problem>);
static_assert(hulk::fleet::FleetPlanner<fleet_static::planner_archetype, fleet_static::problem>);
static_assert(!hulk::fleet::FleetPlanner<fleet_static::plans_nothing, fleet_static::problem>);
static_assert(!hulk::fleet::FleetPlanner<fleet_static::returns_the_wrong_type, fleet_static::problem>);

static_assert(hulk::fleet::StrategySet<hulk::fleet::default_strategies<2>, fleet_static::local>);
static_assert(hulk::fleet::StrategySet<hulk::fleet::strategy_set<2, fleet_static::strategy_archetype>, fleet_static::local>);
static_assert(hulk::fleet::StrategySet<
              hulk::fleet::strategy_set<2, fleet_static::strategy_archetype, fleet_static::strategy_archetype,
                                        fleet_static::strategy_archetype>,
              fleet_static::local>);
static_assert(!hulk::fleet::StrategySet<hulk::fleet::strategy_set<2, fleet_static::not_a_strategy>, fleet_static::local>);
static_assert(!hulk::fleet::StrategySet<int, fleet_static::local>);

static_assert(hulk::fleet::FleetExecutor<fleet_static::executor_archetype>);
static_assert(!hulk::fleet::FleetExecutor<fleet_static::executor_without_events>);

static_assert(hulk::Task<hulk::fleet::fleet_task<2>>);

namespace fleet_static {
struct records {
  void on_trace(const hulk::fleet::trace_record&) {}
};
struct misspelt {
  void on_tarce(const hulk::fleet::trace_record&) {}
};
struct wrong_parameter {
  void on_trace(int) {}
};
}  // namespace fleet_static
static_assert(hulk::fleet::CoordinatorObserver<hulk::null_observer>);
static_assert(hulk::fleet::CoordinatorObserver<fleet_static::records>);
static_assert(!hulk::fleet::CoordinatorObserver<fleet_static::misspelt>);
static_assert(!hulk::fleet::CoordinatorObserver<fleet_static::wrong_parameter>);

// The coordinator instantiates with the archetypes (a user swaps planner and strategies
// without touching the loop).
template class hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void,
                                        fleet_static::planner_archetype,
                                        hulk::fleet::strategy_set<2, fleet_static::strategy_archetype>>;
