#pragma once
/// @file
/// Events that branch and bound reports to its observer (see hulk/core/observer.hpp): an
/// observer declares `on_node(const node_event&)`, `on_incumbent(const incumbent_event&)`
/// and/or `on_cut(const cut_event&)` to receive them.

#include <cstddef>
#include <span>

namespace hulk::milp {

/// After each node's LP is solved.
struct node_event {
  std::size_t nodes;       ///< Nodes solved so far.
  int depth;               ///< Depth of this node (root = 0).
  double bound;            ///< This node's LP bound (model sense, with offset).
  double incumbent;        ///< Best known objective, NaN if none.
  std::size_t open_nodes;  ///< Nodes waiting in the queue.
};

/// When a better feasible solution is accepted.
struct incumbent_event {
  double objective;    ///< Model sense, with offset.
  std::size_t nodes;   ///< Nodes solved when it was found.
  const char* source;  ///< "root", "node", "rounding", "diving", "strong branching", ...
};

/// When a cutting plane `coefficients' x >= lower` is added to the root LP (before the
/// loop's final clean-up removes the ones that are not binding). In the model's own units
/// over all columns; valid for every integer-feasible point of the model (the rows and
/// bounds that the search started from). The span lives for the call only.
struct cut_event {
  std::span<const double> coefficients;  ///< One entry per column.
  double lower;                          ///< Right-hand side of `coefficients' x >= lower`.
  /// "gomory", "cover", "mir", "aggregated_mir" or "implied_bound".
  const char* separator;
  std::size_t round;                     ///< Root cut round, from 0.
};

}  // namespace hulk::milp
