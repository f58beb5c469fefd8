#pragma once
/// @file
/// Umbrella header of the core module: ids, units, status, errors, stop conditions,
/// observers.

#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/archetypes.hpp"
#include "hulk/core/assert.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/concepts.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/escape.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/core/units.hpp"
