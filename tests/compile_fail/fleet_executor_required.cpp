// expect: (constraints not satisfied|FleetExecutor|no matching)
// `update` reads an executor modelling FleetExecutor (clock, views, states, events).
#include <hulk/fleet/coordinator.hpp>

struct no_events {
  using problem_type = hulk::coordinate::local_problem<>;
  hulk::time_point now() const { return 0.0; }
};

int misuse() {
  hulk::fleet::coordinator<> c({});
  no_events e;
  return static_cast<int>(c.update(e).plans.size());
}
