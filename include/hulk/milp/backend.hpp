#pragma once
/// @file
/// hulk's own solver as a `MilpSolver` backend (the default of every model that takes one).

#include <string_view>

#include "hulk/core/stop.hpp"
#include "hulk/milp/concepts.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/result.hpp"
#include "hulk/milp/solve.hpp"

namespace hulk::milp {

/// hulk's dense LP/MILP solver (`solve`) behind the `MilpSolver` contract.
class dense_solver {
 public:
  dense_solver() = default;
  explicit dense_solver(milp_options options) : options_(options) {}

  // A template only so that including this header does not compile the solver.
  template <class = void>
  [[nodiscard]] solve_result solve(const model& m, const solver_limits& limits) const {
    const std::size_t nodes = limits.node_limit.value_or(static_cast<std::size_t>(-1));
    if (limits.time_limit) return milp::solve(m, options_, any_of(node_limit{nodes}, time_limit(*limits.time_limit)));
    return milp::solve(m, options_, node_limit{nodes});
  }
  [[nodiscard]] static constexpr std::string_view name() noexcept { return "hulk"; }
  [[nodiscard]] const milp_options& options() const noexcept { return options_; }

 private:
  milp_options options_{};
};

static_assert(MilpSolver<dense_solver>);

}  // namespace hulk::milp
