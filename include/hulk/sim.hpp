#pragma once
/// @file
/// Umbrella header of the sim module: the headless world of the whole fleet (agents moved by
/// the fleet's navigation model, the user's agent objects, tasks under the caller's ids,
/// assignments and sensing by the subteam's own agents, moving targets, random failures,
/// activity accounting, fixed-step clock; it models the executor contract a coordinator
/// drives) and the runner of one subteam on one task.

#include "hulk/sim/activity.hpp"
#include "hulk/sim/random.hpp"
#include "hulk/sim/runner.hpp"
#include "hulk/sim/scenario.hpp"
#include "hulk/sim/world.hpp"
#include "hulk/sim/world_types.hpp"
