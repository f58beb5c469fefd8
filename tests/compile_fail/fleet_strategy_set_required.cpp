// expect: (constraints not satisfied|StrategySet|template constraint failure)
// Every strategy of the kind -> strategy map must model CoordinationStrategy.
#include <hulk/fleet/coordinator.hpp>

struct not_a_strategy {};

int misuse() {
  hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void,
                           hulk::fleet::hulk_planner, hulk::fleet::strategy_set<2, not_a_strategy>>
      c({});
  return static_cast<int>(c.graph().task_count());
}
