#pragma once
/// @file
/// Umbrella header of the assign module: receding-horizon task assignment and subteam
/// formation (Alg. 1): the problem vocabulary, the estimate, the search, the plan, and the
/// task-graph adapter.

#include "hulk/assign/estimate.hpp"
#include "hulk/assign/graph_entries.hpp"
#include "hulk/assign/plan.hpp"
#include "hulk/assign/search.hpp"
#include "hulk/assign/types.hpp"
