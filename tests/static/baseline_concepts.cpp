// Concept checks for the baselines: each is a FleetPlanner on the coordinator's problem.
#include <hulk/baseline/sampling.hpp>
#include <hulk/fleet/concepts.hpp>
#include <hulk/fleet/problem.hpp>

namespace baseline_static {
using problem = hulk::fleet::planning_problem<>;
}  // namespace baseline_static

// SAMP-1 and SAMP-2 are one class (the level is an option).
static_assert(hulk::fleet::FleetPlanner<hulk::baseline::sampling_planner, baseline_static::problem>);
static_assert(!hulk::fleet::FleetPlanner<hulk::baseline::sampling_options, baseline_static::problem>);
