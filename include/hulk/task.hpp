#pragma once
/// @file
/// Umbrella header of the task module: task and mission states, mission posets as plain
/// data, the online task graph (paper, Sec. III-A.1) with the task life cycle of online
/// execution (Sec. III-C.1: reopen, fail, cancel a mission) and their concepts.

#include "hulk/task/archetypes.hpp"
#include "hulk/task/concepts.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/mission_poset.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_graph.hpp"
#include "hulk/task/task_spec.hpp"
