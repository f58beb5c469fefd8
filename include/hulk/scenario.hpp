#pragma once
/// @file
/// Umbrella header of the scenario module: fleet-level scenarios as plain data (world,
/// fleet, bases, missions with their tasks and release times, method parameters, seed),
/// their validation, release times, initial fleet, and the generator of the paper's
/// experiments (paper, Sec. V; the numbers in docs/scenario.md). No file format: examples
/// read and write scenarios as JSON with examples/common/scenario_json.hpp.

#include "hulk/scenario/fleet.hpp"
#include "hulk/scenario/paper.hpp"
#include "hulk/scenario/random.hpp"
#include "hulk/scenario/run.hpp"
#include "hulk/scenario/releases.hpp"
#include "hulk/scenario/scenario.hpp"
#include "hulk/scenario/validate.hpp"
