#pragma once
/// @file
/// Umbrella header of the coordinate module: local coordination inside a subteam (paper,
/// Sec. III-B): collaborative routing (case 1), simultaneous exploration and coordination
/// (case 2), K-serial stable dynamic coalition formation (case 3), their concepts, and the
/// travel times every strategy takes from the problem's navigation model.

#include "hulk/coordinate/coalition.hpp"
#include "hulk/coordinate/concepts.hpp"
#include "hulk/coordinate/exploration.hpp"
#include "hulk/coordinate/navigation.hpp"
#include "hulk/coordinate/routing.hpp"
#include "hulk/coordinate/types.hpp"
