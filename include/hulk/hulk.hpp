#pragma once
/// @file
/// Umbrella header: every hulk module.

#include "hulk/assign.hpp"
#include "hulk/baseline.hpp"
#include "hulk/coordinate.hpp"
#include "hulk/core.hpp"
#include "hulk/fleet.hpp"
#include "hulk/ltl.hpp"
#include "hulk/milp.hpp"
#include "hulk/scenario.hpp"
#include "hulk/sim.hpp"
#include "hulk/task.hpp"
#include "hulk/team.hpp"
#include "hulk/version.hpp"
