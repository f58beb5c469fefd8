// expect: (constraints not satisfied|FleetPlanner|template constraint failure)
// The coordinator's planner must model FleetPlanner (plan(problem) -> fleet_plan).
#include <hulk/fleet/coordinator.hpp>

struct no_plan {};

int misuse() {
  hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void, no_plan> c({});
  return static_cast<int>(c.graph().task_count());
}
