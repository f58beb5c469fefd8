#pragma once
/// @file
/// COIN-OR cbc (with Clp for LPs) as a `MilpSolver` backend. Optional: this header needs
/// cbc's headers and libraries, so it is not part of `hulk/milp.hpp`; link `hulk::cbc`
/// (defined by hulk's CMake when pkg-config finds `cbc` and `osi-clp`, which also defines
/// `HULK_HAVE_CBC=1`) to use it. Written against cbc 2.10 / Clp 1.17 (Debian 12's
/// `coinor-libcbc-dev`).
///
/// How a solve runs, and why:
/// 1. `check_model` first; a model that fails it returns `invalid_input` with its sentence
///    and cbc is never called.
/// 2. The dense `model` becomes a column-ordered `CoinPackedMatrix` holding the nonzeros
///    only, loaded into an `OsiClpSolverInterface` with `loadProblem` (row bounds in boxed
///    form, as hulk keeps them). `±hulk::infinity` becomes `∓/±getInfinity()` (COIN's
///    infinity is `COIN_DBL_MAX`, not IEEE infinity).
/// 3. cbc is always handed a *minimization without offset*: for a maximization the costs are
///    negated, and the offset is never passed to cbc. `objective` is then recomputed from the
///    returned `x` with `model::evaluate` (model sense, offset included), and the bound is
///    cbc's best possible value, negated back for a maximization, plus the offset. This way
///    no sense or offset convention inside cbc's presolve is relied upon.
/// 4. A pure LP (no integer column) goes straight to Clp's `initialSolve`. The mapping uses
///    Osi's `isProvenOptimal` / `isProvenPrimalInfeasible` / `isProvenDualInfeasible`
///    (dual infeasible = unbounded primal for a primal-feasible LP; Clp reports it when
///    the ray is found) / `isIterationLimitReached` (Clp's status 3, "stopped on iterations
///    or time", so with a time limit it maps to `time_limit`, else `iteration_limit`).
///    Row duals and reduced costs come from `getRowPrice` / `getReducedCost` (c = A'y + d
///    for the minimization cbc saw), negated back for a maximization.
/// 5. A MILP runs through `CbcMain0` + `CbcMain1` (the code path of the `cbc` program, so
///    its default preprocessing, cut generators and heuristics are on: cbc's "standard
///    strength") with the arguments `-log 0 -slog 0 -timeMode elapsed [-sec S] [-maxNodes N]
///    -solve -quit`. Facts from cbc 2.10.8's own help text: `sec` is "maximum seconds ...
///    cbc will act as if maximum nodes had been reached", `timeMode elapsed` makes it
///    wall-clock (hulk's limits are wall-clock; cbc's default is CPU time), `maxNodes` is
///    "Maximum number of nodes to do", `log 0` / `slog 0` give "no output in normal
///    circumstances" for cbc and for the LP solver inside it. `CbcSolverUsefulData` is
///    passed explicitly (the overloads without it use a static parameter block) with
///    `noPrinting_ = true` and `useSignalHandler_ = false` (a header installs no handlers).
///    Every message handler is also set to log level 0 (`setLogLevel(0)` on the CbcModel
///    and on the solver).
/// 6. Statuses of a MILP, from `CbcModel::status()` / `secondaryStatus()` (CbcModel.hpp:
///    status 0 "finished", 1 "stopped - on maxnodes, maxsols, maxtime", 2 "difficulties so
///    run was abandoned"; secondary 1 "linear relaxation not feasible", 3 "stopped on
///    nodes", 4 "stopped on time", 7 "linear relaxation unbounded"), checked in this order:
///    `isProvenInfeasible()` or secondary 1 -> infeasible (no cutoff is ever set, so "worse
///    than cutoff" cannot occur); `isContinuousUnbounded()` or secondary 7 -> unbounded;
///    `isProvenOptimal()` -> optimal; secondary 4 or `isSecondsLimitReached()` -> time_limit;
///    secondary 3 or `isNodeLimitReached()` -> node_limit (with the incumbent when
///    `bestSolution()` is non-null); anything else (status 2, a missing solution at
///    "optimal") -> numerical_error with a message.
/// 7. `x` is `bestSolution()` (in the original column space: CbcMain1 undoes its
///    preprocessing before returning), `row_activity` is `A x` computed here, `nodes` is
///    `getNodeCount()`, `iterations` is `getIterationCount()`, `time_s` is wall-clock time
///    of the whole call, `gap` follows `solve_result`: |objective - bound| / max(1,
///    |objective|).
/// cbc runs single-threaded (its default); the solver object holds no state between calls.

#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <CoinMessageHandler.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/milp/concepts.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/result.hpp"

namespace hulk::milp {

namespace detail {

/// cbc's callback hook of CbcMain1; hulk steers nothing from inside the search.
inline int cbc_no_callback(CbcModel* /*model*/, int /*where_from*/) { return 0; }

/// `v` with IEEE infinities replaced by COIN's infinity.
inline std::vector<double> to_coin_bounds(const Eigen::VectorXd& v, double coin_infinity) {
  std::vector<double> out(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    out[static_cast<std::size_t>(i)] = std::clamp(v[i], -coin_infinity, coin_infinity);
  return out;
}

/// Loads `m` into `solver` as a minimization without offset (see the file comment, 2-3).
inline void load_into_clp(const model& m, OsiClpSolverInterface& solver) {
  const double inf = solver.getInfinity();
  const auto rows = static_cast<int>(m.num_rows());
  const auto cols = static_cast<int>(m.num_cols());
  std::vector<CoinBigIndex> starts(static_cast<std::size_t>(cols) + 1, 0);
  std::vector<int> indices;
  std::vector<double> values;
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) {
      const double a = m.matrix(i, j);
      if (a == 0.0) continue;
      indices.push_back(i);
      values.push_back(a);
    }
    starts[static_cast<std::size_t>(j) + 1] = static_cast<CoinBigIndex>(indices.size());
  }
  std::vector<int> lengths(static_cast<std::size_t>(cols));
  for (std::size_t j = 0; j < lengths.size(); ++j)
    lengths[j] = static_cast<int>(starts[j + 1] - starts[j]);
  const CoinPackedMatrix matrix(true, rows, cols, static_cast<CoinBigIndex>(values.size()),
                                values.data(), indices.data(), starts.data(), lengths.data());
  const double sign = m.sense == objective_sense::maximize ? -1.0 : 1.0;
  std::vector<double> cost(static_cast<std::size_t>(cols));
  for (int j = 0; j < cols; ++j) cost[static_cast<std::size_t>(j)] = sign * m.objective[j];
  const auto col_lower = to_coin_bounds(m.col_lower, inf);
  const auto col_upper = to_coin_bounds(m.col_upper, inf);
  const auto row_lower = to_coin_bounds(m.row_lower, inf);
  const auto row_upper = to_coin_bounds(m.row_upper, inf);
  solver.loadProblem(matrix, col_lower.data(), col_upper.data(), cost.data(), row_lower.data(),
                     row_upper.data());
  solver.setObjSense(1.0);
  for (int j = 0; j < cols; ++j)
    if (m.is_integer(static_cast<std::size_t>(j))) solver.setInteger(j);
}

inline void silence(OsiClpSolverInterface& solver) {
  solver.messageHandler()->setLogLevel(0);
  solver.getModelPtr()->messageHandler()->setLogLevel(0);
  solver.setHintParam(OsiDoReducePrint, true, OsiHintTry);
}

inline Eigen::VectorXd copy_vector(const double* values, std::size_t n, double scale = 1.0) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) out[static_cast<Eigen::Index>(i)] = scale * values[i];
  return out;
}

inline double relative_gap(double objective, double bound) {
  return std::abs(objective - bound) / std::max(1.0, std::abs(objective));
}

}  // namespace detail

/// cbc (MILP) and Clp (LP) behind the `MilpSolver` contract; every mapping choice is in the
/// file comment.
class cbc_solver {
 public:
  [[nodiscard]] solve_result solve(const model& m, const solver_limits& limits) const {
    const auto start = std::chrono::steady_clock::now();
    solve_result r;
    if (auto problem = check_model(m)) {
      r.status = hulk::status::invalid_input;
      r.message = *problem;
      return r;
    }
    OsiClpSolverInterface solver;
    detail::silence(solver);
    detail::load_into_clp(m, solver);
    if (m.has_integers())
      solve_milp(m, limits, solver, r);
    else
      solve_lp(m, limits, solver, r);
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

  [[nodiscard]] static constexpr std::string_view name() noexcept { return "cbc"; }

 private:
  static void fill_point(const model& m, const double* x, solve_result& r) {
    r.x = detail::copy_vector(x, m.num_cols());
    r.row_activity = m.matrix * r.x;
    r.objective = m.evaluate(r.x);
    r.has_incumbent = true;
  }

  static void solve_lp(const model& m, const solver_limits& limits, OsiClpSolverInterface& solver,
                       solve_result& r) {
    if (limits.time_limit) solver.getModelPtr()->setMaximumSeconds(*limits.time_limit);
    solver.initialSolve();
    r.iterations = static_cast<std::size_t>(std::max(0, solver.getIterationCount()));
    if (solver.isProvenOptimal()) {
      r.status = hulk::status::optimal;
      fill_point(m, solver.getColSolution(), r);
      const double sign = m.sense == objective_sense::maximize ? -1.0 : 1.0;
      r.row_duals = detail::copy_vector(solver.getRowPrice(), m.num_rows(), sign);
      r.reduced_costs = detail::copy_vector(solver.getReducedCost(), m.num_cols(), sign);
      r.bound = r.objective;
      r.gap = 0.0;
    } else if (solver.isProvenPrimalInfeasible()) {
      r.status = hulk::status::infeasible;
    } else if (solver.isProvenDualInfeasible()) {
      r.status = hulk::status::unbounded;
    } else if (solver.isIterationLimitReached()) {
      r.status = limits.time_limit ? hulk::status::time_limit : hulk::status::iteration_limit;
    } else {
      r.status = hulk::status::numerical_error;
      r.message = "clp ended without a proven status (status " +
                  std::to_string(solver.getModelPtr()->status()) + ")";
    }
  }

  static void solve_milp(const model& m, const solver_limits& limits,
                         OsiClpSolverInterface& solver, solve_result& r) {
    CbcModel cbc(solver);
    cbc.setLogLevel(0);
    cbc.messageHandler()->setLogLevel(0);
    cbc.solver()->messageHandler()->setLogLevel(0);
    CbcSolverUsefulData data;
    data.noPrinting_ = true;
    data.useSignalHandler_ = false;
    CbcMain0(cbc, data);
    cbc.setLogLevel(0);
    cbc.solver()->messageHandler()->setLogLevel(0);

    std::vector<std::string> args = {"hulk", "-log", "0", "-slog", "0", "-timeMode", "elapsed"};
    if (limits.time_limit) {
      args.insert(args.end(), {"-sec", std::to_string(std::max(0.0, *limits.time_limit))});
    }
    if (limits.node_limit) {
      // cbc counts nodes in an int.
      const std::size_t cap = 2147483647;
      args.insert(args.end(), {"-maxNodes", std::to_string(std::min(*limits.node_limit, cap))});
    }
    args.insert(args.end(), {"-solve", "-quit"});
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    CbcMain1(static_cast<int>(argv.size()), argv.data(), cbc, detail::cbc_no_callback, data);

    r.nodes = static_cast<std::size_t>(std::max(0, cbc.getNodeCount()));
    r.iterations = static_cast<std::size_t>(std::max(0, cbc.getIterationCount()));
    const int secondary = cbc.secondaryStatus();
    const double* best = cbc.bestSolution();
    const double sign = m.sense == objective_sense::maximize ? -1.0 : 1.0;
    auto fill_bound = [&] {
      r.bound = sign * cbc.getBestPossibleObjValue() + m.objective_offset;
      if (r.has_incumbent) r.gap = detail::relative_gap(r.objective, r.bound);
    };
    if (cbc.isProvenInfeasible() || secondary == 1) {
      r.status = hulk::status::infeasible;
    } else if (cbc.isContinuousUnbounded() || secondary == 7) {
      r.status = hulk::status::unbounded;
    } else if (cbc.isProvenOptimal() && best != nullptr) {
      r.status = hulk::status::optimal;
      fill_point(m, best, r);
      fill_bound();
    } else if (secondary == 4 || cbc.isSecondsLimitReached() || secondary == 3 ||
               cbc.isNodeLimitReached()) {
      // cbc's help: after `sec` seconds it "will act as if maximum nodes had been reached",
      // so a time limit that was given and reached wins over the node flag.
      const bool on_time = secondary == 4 || cbc.isSecondsLimitReached() ||
                           (limits.time_limit && !limits.node_limit);
      r.status = on_time ? hulk::status::time_limit : hulk::status::node_limit;
      if (best != nullptr) fill_point(m, best, r);
      fill_bound();
    } else {
      r.status = hulk::status::numerical_error;
      r.message = "cbc ended with status " + std::to_string(cbc.status()) +
                  " and secondary status " + std::to_string(secondary);
    }
  }
};

static_assert(MilpSolver<cbc_solver>);

}  // namespace hulk::milp
