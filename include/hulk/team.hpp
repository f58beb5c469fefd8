#pragma once
/// @file
/// Umbrella header of the team module: redundancy-aware subteam formation (paper,
/// Sec. III-A.3) and its feasibility test.

#include "hulk/team/feasibility.hpp"
#include "hulk/team/formation.hpp"
#include "hulk/team/types.hpp"
