#pragma once
/// @file
/// Umbrella header of the sim module: the headless world (agents moved by the fleet's
/// navigation model, the user's agent objects, tasks, sensing, moving targets, failures,
/// fixed-step clock) and the runner of one subteam on one task.

#include "hulk/sim/random.hpp"
#include "hulk/sim/runner.hpp"
#include "hulk/sim/scenario.hpp"
#include "hulk/sim/world.hpp"
