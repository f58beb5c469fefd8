#pragma once
/// @file
/// Umbrella header of the fleet module: the online HULK coordinator (paper, Sec. III-C), its
/// vocabulary and contracts, HULK's fleet planner and the kind -> strategy map.

#include "hulk/fleet/concepts.hpp"
#include "hulk/fleet/coordinator.hpp"
#include "hulk/fleet/hulk_planner.hpp"
#include "hulk/fleet/missions.hpp"
#include "hulk/fleet/problem.hpp"
#include "hulk/fleet/strategies.hpp"
#include "hulk/fleet/types.hpp"
