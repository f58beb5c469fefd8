#pragma once
/// @file
/// Umbrella header of the baseline module: the paper's baselines (Sec. V-C) as fleet
/// planners for the same coordinator: C-MILP-1 / C-MILP-2 (`c_milp_planner`, over any
/// `milp::MilpSolver`) and SAMP-1 / SAMP-2 (`sampling_planner`). Inf-H and Greedy are options
/// of HULK's own planner (`fleet::hulk_planner`). The CBC backend is not included here (it
/// needs cbc: `hulk/milp/cbc.hpp` with the `hulk::cbc` target).

#include "hulk/baseline/c_milp.hpp"
#include "hulk/baseline/sampling.hpp"
