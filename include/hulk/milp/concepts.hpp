#pragma once
/// @file
/// Concepts of the milp module.

#include <concepts>
#include <cstddef>
#include <optional>
#include <string_view>

#include "hulk/core/units.hpp"
#include "hulk/milp/events.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/result.hpp"

namespace hulk::milp {

/// An observer of branch and bound. Every event is optional.
///
/// *Syntactic*: any object type; `solve` calls `on_node(const node_event&)` and
/// `on_incumbent(const incumbent_event&)` only when they are declared.
/// *Semantic*: observers must not throw; they see the search, they do not steer it.
/// *Models*: `hulk::null_observer`, any struct with either member.
template <class O>
concept BranchObserver = std::is_object_v<O>;

/// An observer that wants node events.
template <class O>
concept NodeObserver = BranchObserver<O> && requires(O& o, const node_event& e) { o.on_node(e); };

/// An observer that wants incumbent events.
template <class O>
concept IncumbentObserver =
    BranchObserver<O> && requires(O& o, const incumbent_event& e) { o.on_incumbent(e); };

/// The work a backend may spend on one solve; every limit is optional and a backend honours
/// each it is given (then it returns the matching limit status with its incumbent, if any).
/// `node_limit` counts branch-and-bound nodes; `time_limit` is wall-clock seconds from the
/// start of the call, setup included (`dense_solver`: checking, scaling and building the
/// engine, then during pivots and refactorizations; see `solve_lp`). Memory is bounded by
/// the backend's own options (`dense_solver`: `lp_options::memory_budget`, 1 GiB).
struct solver_limits {
  std::optional<duration> time_limit{};
  std::optional<std::size_t> node_limit{};
};

/// A MILP backend: a model in, a `solve_result` out.
///
/// *Syntactic*: for a mutable `s`, `s.solve(model, limits)` returns `solve_result`;
/// `s.name()` names the backend (for tables and traces).
/// *Semantic*: `status` is one of `solve`'s statuses (invalid_input for a model that fails
/// `check_model`, optimal, infeasible, unbounded, a limit status with the incumbent if any,
/// numerical_error); `objective` and `x` are in the model's own sense and space; `bound` is a
/// proven bound; the limits are honoured. Same model, same answer status and objective as
/// any other model of the concept (up to tolerances and ties between optimal points).
/// *Models*: `dense_solver` (hulk's own, backend.hpp); `cbc_solver` (cbc.hpp, optional).
template <class S>
concept MilpSolver = requires(S& s, const model& m, const solver_limits& l) {
  { s.solve(m, l) } -> std::same_as<solve_result>;
  { s.name() } -> std::convertible_to<std::string_view>;
};

}  // namespace hulk::milp
