// Concept checks for the baselines: each is a FleetPlanner on the coordinator's problem.
#include <hulk/baseline/c_milp.hpp>
#include <hulk/baseline/sampling.hpp>
#include <hulk/fleet/concepts.hpp>
#include <hulk/fleet/problem.hpp>

namespace baseline_static {
using problem = hulk::fleet::planning_problem<>;
}  // namespace baseline_static

// C-MILP-1 and C-MILP-2 are one class (the level is an option), on hulk's own solver and on
// any other MilpSolver.
static_assert(hulk::fleet::FleetPlanner<hulk::baseline::c_milp_planner<>, baseline_static::problem>);
static_assert(hulk::fleet::FleetPlanner<hulk::baseline::c_milp_planner<hulk::milp::dense_solver>, baseline_static::problem>);
static_assert(hulk::milp::MilpSolver<hulk::milp::dense_solver>);

// SAMP-1 and SAMP-2 are one class (the level is an option).
static_assert(hulk::fleet::FleetPlanner<hulk::baseline::sampling_planner, baseline_static::problem>);
static_assert(!hulk::fleet::FleetPlanner<hulk::baseline::sampling_options, baseline_static::problem>);
