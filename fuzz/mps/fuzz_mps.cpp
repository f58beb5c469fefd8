// libFuzzer target: hulk's MPS reader (hulk::milp::read_mps, automatic format) on arbitrary
// bytes; then, for a model of at most 30 rows and 30 columns, the dense solver
// (hulk::milp::solve) under a small budget, checking what it reports.
//
// The reader's documented failures are hulk::parse_error (a malformed file) and
// hulk::invalid_argument (a model too large for the dense matrix); any other exception
// escapes and aborts. The checks (abort on violation):
//  - the model that was read passes check_model, except for the one problem the reader
//    leaves to it (a column's lower bound above its upper bound);
//  - the solver returns invalid_input only for a model that check_model rejects;
//  - a solution reported optimal, or an incumbent at a limit, lies within its bounds and
//    rows and is integral where it must be, up to `tolerance`, and its objective is c'x + c0.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/mps.hpp"
#include "hulk/milp/result.hpp"
#include "hulk/milp/solve.hpp"

namespace {

constexpr std::size_t max_size = 30;          // rows and columns of a model worth solving
constexpr std::size_t max_nodes = 200;        // branch-and-bound nodes
constexpr std::size_t max_iterations = 2000;  // simplex pivots
constexpr double max_seconds = 1.0;
// Relative to the magnitudes involved: the solver's own tolerances are 1e-7 on a scaled
// model; 1e-5 leaves room for scaling back.
constexpr double tolerance = 1e-5;

[[noreturn]] void violated(const char* what, double by) {
  std::fprintf(stderr, "fuzz_mps: %s (by %g)\n", what, by);
  std::abort();
}

/// Fails when `value` lies outside [lower, upper] by more than the tolerance scaled by
/// `scale` (the size of the terms that make up `value`).
void within(const char* what, double value, double lower, double upper, double scale) {
  const double slack = tolerance * (1.0 + scale);
  if (std::isfinite(lower) && value < lower - slack) violated(what, lower - value);
  if (std::isfinite(upper) && value > upper + slack) violated(what, value - upper);
}

void check_solution(const hulk::milp::model& m, const hulk::milp::solve_result& r) {
  const auto n = static_cast<Eigen::Index>(m.num_cols());
  if (r.x.size() != n) violated("the solution has the wrong number of columns", 0.0);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double x = r.x[j];
    if (!std::isfinite(x)) violated("a column value is not finite", 0.0);
    within("a column value leaves its bounds", x, m.col_lower[j], m.col_upper[j], std::fabs(x));
    if (m.is_integer(static_cast<std::size_t>(j)) &&
        std::fabs(x - std::round(x)) > tolerance * (1.0 + std::fabs(x)))
      violated("an integer column has a fractional value", std::fabs(x - std::round(x)));
  }
  // Element by element: Eigen's row() of a matrix without columns offsets a null pointer
  // (UBSan), and a model may have rows but no columns.
  for (Eigen::Index i = 0; i < m.matrix.rows(); ++i) {
    double activity = 0.0, scale = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      activity += m.matrix(i, j) * r.x[j];
      scale += std::fabs(m.matrix(i, j) * r.x[j]);
    }
    within("a row leaves its bounds", activity, m.row_lower[i], m.row_upper[i], scale);
  }
  const double objective = m.evaluate(r.x);
  const double scale = m.objective.cwiseAbs().dot(r.x.cwiseAbs()) + std::fabs(m.objective_offset);
  if (std::fabs(objective - r.objective) > tolerance * (1.0 + scale))
    violated("the reported objective is not c'x + offset", std::fabs(objective - r.objective));
}

[[nodiscard]] bool is_bound_problem(const std::string& message) {
  return message.find("lower bound") != std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  hulk::milp::model m;
  try {
    m = hulk::milp::read_mps(in);
  } catch (const hulk::parse_error&) {
    return 0;
  } catch (const hulk::invalid_argument&) {
    return 0;
  }
  const auto problem = hulk::milp::check_model(m);
  if (problem && !is_bound_problem(*problem)) {
    std::fprintf(stderr, "fuzz_mps: the reader returned a model check_model rejects: %s\n",
                 problem->c_str());
    std::abort();
  }
  if (m.num_rows() > max_size || m.num_cols() > max_size) return 0;

  const hulk::any_of stop(hulk::node_limit{max_nodes}, hulk::iteration_limit{max_iterations},
                          hulk::time_limit(max_seconds));
  const hulk::milp::solve_result r = hulk::milp::solve(m, {}, stop);
  if ((r.status == hulk::status::invalid_input) != problem.has_value()) {
    std::fprintf(stderr, "fuzz_mps: status %s, check_model says '%s'; solve says '%s'\n",
                 std::string(hulk::to_string(r.status)).c_str(), problem ? problem->c_str() : "",
                 r.message.c_str());
    std::abort();
  }
  if (r.status == hulk::status::optimal || r.has_incumbent) check_solution(m, r);
  return 0;
}
