#pragma once
/// @file
/// The map from a task's local case to its local coordination strategy (paper, Sec. III-B:
/// collaborative routing for static known subtasks, simultaneous exploration and
/// coordination for static unknown ones, dynamic coalition formation for moving targets),
/// chosen at compile time. A user swaps one strategy by naming its type:
/// `strategy_set<2, my_routing>`; the set holds one configured prototype per kind, copied
/// for every task a subteam takes on.

#include <cstddef>
#include <utility>
#include <variant>

#include "hulk/coordinate/coalition.hpp"
#include "hulk/coordinate/exploration.hpp"
#include "hulk/coordinate/routing.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::fleet {

template <int Dim = 2, class StaticKnown = coordinate::collaborative_routing<Dim>,
          class StaticUnknown = coordinate::sec_exploration,
          class DynamicKnown = coordinate::dynamic_coalition_formation<Dim>>
struct strategy_set {
  static constexpr int dimension = Dim;
  using static_known_strategy = StaticKnown;
  using static_unknown_strategy = StaticUnknown;
  using dynamic_known_strategy = DynamicKnown;
  /// One running strategy: the alternative of index 0, 1, 2 serves static_known,
  /// static_unknown, dynamic_known.
  using instance = std::variant<StaticKnown, StaticUnknown, DynamicKnown>;

  StaticKnown static_known{};      ///< Prototype, with its options
  StaticUnknown static_unknown{};  ///< Prototype, with its options
  DynamicKnown dynamic_known{};    ///< Prototype, with its options

  /// A fresh strategy for a task of kind `k`.
  [[nodiscard]] instance make(task_kind k) const {
    switch (k) {
      case task_kind::static_known:
        return instance(std::in_place_index<0>, static_known);
      case task_kind::static_unknown:
        return instance(std::in_place_index<1>, static_unknown);
      case task_kind::dynamic_known:
        return instance(std::in_place_index<2>, dynamic_known);
    }
    return instance(std::in_place_index<0>, static_known);
  }
};

/// The default map: the three built-in strategies.
template <int Dim = 2>
using default_strategies = strategy_set<Dim>;

}  // namespace hulk::fleet
