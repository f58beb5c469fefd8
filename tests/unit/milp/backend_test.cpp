// Tests of hulk/milp/backend.hpp and hulk/milp/cbc.hpp: every `MilpSolver` gives the same
// status and objective on the same model (the shared instances in tests/data/milp_instances
// that solve in seconds, and seeded knapsacks, set covers, assignments, LPs, an infeasible
// model, an unbounded LP, a maximization with an offset), returns points that are feasible
// for the model (checked here, not trusted), honours node and time limits, and rejects a
// malformed model with invalid_input. The cbc half needs HULK_HAVE_CBC (the hulk::cbc
// target); with HULK_EXPECT_CBC (HULK_WITH_CBC=ON) a build without it fails a test.

#include "hulk/milp/backend.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/milp/builder.hpp"
#include "hulk/milp/concepts.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/mps.hpp"
#include "hulk/milp/result.hpp"

#if HULK_HAVE_CBC
#include "hulk/milp/cbc.hpp"
#endif

// Named, so that the unity build of test_unit_milp keeps these helpers apart from the
// other files' (mps_test.cpp also has a `shared_instances`).
namespace backend_test {
namespace {

using hulk::infinity;
using hulk::status;
using hulk::milp::dense_solver;
using hulk::milp::model;
using hulk::milp::model_builder;
using hulk::milp::objective_sense;
using hulk::milp::solve_result;
using hulk::milp::solver_limits;
using hulk::milp::term;

// ---- static: who models the concept ----------------------------------------------------

struct no_name_solver {
  solve_result solve(const model&, const solver_limits&) { return {}; }
};
struct wrong_result_solver {
  int solve(const model&, const solver_limits&) { return 0; }
  std::string_view name() const { return "x"; }
};

static_assert(hulk::milp::MilpSolver<dense_solver>);
static_assert(!hulk::milp::MilpSolver<no_name_solver>);
static_assert(!hulk::milp::MilpSolver<wrong_result_solver>);
static_assert(!hulk::milp::MilpSolver<int>);
#if HULK_HAVE_CBC
static_assert(hulk::milp::MilpSolver<hulk::milp::cbc_solver>);
#endif

TEST(MilpBackend, CbcIsBuiltWhenTheBuildSaysItMustBe) {
#if defined(HULK_EXPECT_CBC) && !HULK_HAVE_CBC
  FAIL() << "HULK_WITH_CBC=ON but this binary was built without HULK_HAVE_CBC: the cbc "
            "backend tests would silently not run";
#elif HULK_HAVE_CBC
  EXPECT_EQ(hulk::milp::cbc_solver::name(), "cbc");
#else
  GTEST_SKIP() << "built without cbc (HULK_WITH_CBC=AUTO found none, or OFF)";
#endif
}

TEST(MilpBackend, DenseSolverIsNamedHulk) { EXPECT_EQ(dense_solver::name(), "hulk"); }

// ---- checks done here, not trusted from the solver -------------------------------------

/// Tolerances of the feasibility check: absolute plus relative to the bound's magnitude.
constexpr double feasibility_tolerance = 1e-6;
constexpr double integrality_tolerance = 1e-6;
constexpr double objective_tolerance = 1e-6;  // relative to max(1, |objective|)

[[maybe_unused]] double slack(double bound) { return feasibility_tolerance * std::max(1.0, std::abs(bound)); }

[[maybe_unused]] ::testing::AssertionResult feasible(const model& m, const Eigen::VectorXd& x) {
  if (static_cast<std::size_t>(x.size()) != m.num_cols())
    return ::testing::AssertionFailure() << "x has " << x.size() << " entries for "
                                         << m.num_cols() << " columns";
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    if (!std::isfinite(x[j])) return ::testing::AssertionFailure() << "x[" << j << "] not finite";
    if (x[j] < m.col_lower[j] - slack(m.col_lower[j]) ||
        x[j] > m.col_upper[j] + slack(m.col_upper[j]))
      return ::testing::AssertionFailure() << "x[" << j << "] = " << x[j] << " outside ["
                                           << m.col_lower[j] << ", " << m.col_upper[j] << "]";
    if (m.is_integer(static_cast<std::size_t>(j)) &&
        std::abs(x[j] - std::round(x[j])) > integrality_tolerance)
      return ::testing::AssertionFailure() << "x[" << j << "] = " << x[j] << " not integral";
  }
  const Eigen::VectorXd activity = m.matrix * x;
  for (Eigen::Index i = 0; i < activity.size(); ++i) {
    const double row_scale = std::max(1.0, m.matrix.row(i).cwiseAbs().maxCoeff());
    if (activity[i] < m.row_lower[i] - row_scale * slack(m.row_lower[i]) ||
        activity[i] > m.row_upper[i] + row_scale * slack(m.row_upper[i]))
      return ::testing::AssertionFailure() << "row " << i << " activity " << activity[i]
                                           << " outside [" << m.row_lower[i] << ", "
                                           << m.row_upper[i] << "]";
  }
  return ::testing::AssertionSuccess();
}

/// What every backend's result must satisfy on its own.
template <class Solver>
solve_result checked_solve(const Solver& solver, const model& m, const solver_limits& limits = {}) {
  solve_result r = solver.solve(m, limits);
  SCOPED_TRACE(std::string(solver.name()));
  if (r.status == status::optimal || (hulk::is_limit(r.status) && r.has_incumbent)) {
    EXPECT_TRUE(r.has_incumbent);
    EXPECT_TRUE(feasible(m, r.x));
    EXPECT_NEAR(r.objective, m.evaluate(r.x),
                objective_tolerance * std::max(1.0, std::abs(r.objective)));
    EXPECT_EQ(static_cast<std::size_t>(r.row_activity.size()), m.num_rows());
  }
  if (r.status == status::optimal && m.has_integers()) {
    // The bound is on the right side of the optimum (up to the gap tolerances).
    const double tol = 1e-6 * std::max(1.0, std::abs(r.objective));
    if (m.sense == objective_sense::minimize) {
      EXPECT_LE(r.bound, r.objective + tol);
    } else {
      EXPECT_GE(r.bound, r.objective - tol);
    }
  }
  EXPECT_GE(r.time_s, 0.0);
  return r;
}

#if HULK_HAVE_CBC
/// Both backends on `m`: same status and, when optimal, the same objective.
void expect_backends_agree(const model& m, const std::string& what) {
  SCOPED_TRACE(what);
  const solve_result hulk_r = checked_solve(dense_solver{}, m);
  const solve_result cbc_r = checked_solve(hulk::milp::cbc_solver{}, m);
  ASSERT_EQ(hulk_r.status, cbc_r.status) << "hulk: " << hulk_r.message << " cbc: " << cbc_r.message;
  if (hulk_r.status == status::optimal) {
    EXPECT_NEAR(hulk_r.objective, cbc_r.objective,
                objective_tolerance * std::max(1.0, std::abs(cbc_r.objective)));
  }
}
#endif

// ---- seeded instances (portable random numbers: mt19937_64 plus our own conversions) ---
// Without cbc only the malformed-model case runs, hence the [[maybe_unused]].

class random_source {
 public:
  explicit random_source(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }
  long integer(long lo, long hi) {
    return lo + static_cast<long>(engine_() % (static_cast<std::uint64_t>(hi - lo) + 1));
  }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 engine_;
};

model knapsack(std::size_t items, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("knapsack", objective_sense::maximize);
  std::vector<term> weight;
  double total = 0;
  for (std::size_t j = 0; j < items; ++j) {
    const double w = static_cast<double>(rnd.integer(10, 100));
    const double v = std::max(1.0, w + static_cast<double>(rnd.integer(-10, 10)));
    weight.push_back({b.add_variable({.lower = 0, .upper = 1, .cost = v, .integer = true}), w});
    total += w;
  }
  b.add_row(-infinity, weight, std::floor(total / 2));
  return b.build();
}

[[maybe_unused]] model set_cover(std::size_t elements, std::size_t sets, double density, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("set_cover");
  for (std::size_t j = 0; j < sets; ++j)
    b.add_variable({.lower = 0,
                    .upper = 1,
                    .cost = static_cast<double>(rnd.integer(1, 100)),
                    .integer = true});
  for (std::size_t i = 0; i < elements; ++i) {
    std::vector<term> covering;
    std::vector<bool> in(sets, false);
    for (std::size_t j = 0; j < sets; ++j)
      if (rnd.chance(density)) covering.push_back({j, 1.0}), in[j] = true;
    while (covering.size() < 2) {
      const auto j = static_cast<std::size_t>(rnd.integer(0, static_cast<long>(sets) - 1));
      if (!in[j]) covering.push_back({j, 1.0}), in[j] = true;
    }
    b.add_row(1, covering, infinity);
  }
  return b.build();
}

/// n x n assignment with n^2 binaries and 2n equality rows.
[[maybe_unused]] model assignment(std::size_t n, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("assignment");
  std::vector<std::size_t> x;
  for (std::size_t k = 0; k < n * n; ++k)
    x.push_back(b.add_variable({.lower = 0,
                                .upper = 1,
                                .cost = static_cast<double>(rnd.integer(1, 100)),
                                .integer = true}));
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<term> row, col;
    for (std::size_t j = 0; j < n; ++j) {
      row.push_back({x[i * n + j], 1});
      col.push_back({x[j * n + i], 1});
    }
    b.add_row(1, row, 1);
    b.add_row(1, col, 1);
  }
  return b.build();
}

/// A dense LP, feasible (an interior point satisfies every row) and bounded (boxed columns).
[[maybe_unused]] model dense_lp(std::size_t rows, std::size_t cols, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("dense_lp");
  std::vector<double> x0(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    const bool signed_col = rnd.chance(0.2);
    x0[j] = rnd.uniform(signed_col ? -10.0 : 0.5, 10.0);
    b.add_variable({.lower = signed_col ? -20.0 : 0.0, .upper = 20.0, .cost = rnd.uniform(-10, 10)});
  }
  std::vector<term> terms(cols);
  for (std::size_t i = 0; i < rows; ++i) {
    double activity = 0;
    for (std::size_t j = 0; j < cols; ++j) {
      terms[j] = {j, rnd.uniform(-10, 10)};
      activity += terms[j].coefficient * x0[j];
    }
    const double kind = rnd.uniform(0, 1);
    if (kind < 0.4)
      b.add_row(-infinity, terms, activity + rnd.uniform(0.5, 20));
    else if (kind < 0.8)
      b.add_row(activity - rnd.uniform(0.5, 20), terms, infinity);
    else
      b.add_row(activity - rnd.uniform(0.5, 20), terms, activity + rnd.uniform(0.5, 20));
  }
  return b.build();
}

/// x + y >= 3 with binaries x, y: infeasible, though its LP relaxation bounds are fine.
[[maybe_unused]] model infeasible_milp() {
  model_builder b("infeasible");
  const auto x = b.add_variable({.lower = 0, .upper = 1, .cost = 1, .integer = true});
  const auto y = b.add_variable({.lower = 0, .upper = 1, .cost = 1, .integer = true});
  b.add_row(3, {{x, 1}, {y, 1}}, infinity);
  return b.build();
}

/// maximize x + y with x - y <= 1, x, y >= 0: unbounded.
[[maybe_unused]] model unbounded_lp() {
  model_builder b("unbounded", objective_sense::maximize);
  const auto x = b.add_variable({.lower = 0, .upper = infinity, .cost = 1});
  const auto y = b.add_variable({.lower = 0, .upper = infinity, .cost = 1});
  b.add_row(-infinity, {{x, 1}, {y, -1}}, 1);
  return b.build();
}

/// maximize 5x + 4y + 3z + 100 with 2x + 3y + z <= 5.5, 4x + y + 2z <= 11.2, integer
/// x, y in [0, 10], z in [-1, 3], continuous or not as asked.
[[maybe_unused]] model maximize_with_offset(bool integers) {
  model_builder b("offset", objective_sense::maximize);
  const auto x = b.add_variable({.lower = 0, .upper = 10, .cost = 5, .integer = integers});
  const auto y = b.add_variable({.lower = 0, .upper = 10, .cost = 4, .integer = integers});
  const auto z = b.add_variable({.lower = -1, .upper = 3, .cost = 3, .integer = integers});
  b.add_row(-infinity, {{x, 2}, {y, 3}, {z, 1}}, 5.5);
  b.add_row(-infinity, {{x, 4}, {y, 1}, {z, 2}}, 11.2);
  model m = b.build();
  m.objective_offset = 100.0;
  return m;
}

TEST(MilpBackend, BothRejectAMalformedModel) {
  model m = knapsack(5, 1);
  m.col_upper.resize(3);
  const auto hulk_r = dense_solver{}.solve(m, {});
  EXPECT_EQ(hulk_r.status, status::invalid_input);
  EXPECT_FALSE(hulk_r.message.empty());
#if HULK_HAVE_CBC
  const auto cbc_r = hulk::milp::cbc_solver{}.solve(m, {});
  EXPECT_EQ(cbc_r.status, status::invalid_input);
  EXPECT_EQ(cbc_r.message, hulk_r.message);
  model nan_model = knapsack(5, 2);
  nan_model.matrix(0, 1) = std::nan("");
  EXPECT_EQ(hulk::milp::cbc_solver{}.solve(nan_model, {}).status, status::invalid_input);
#endif
}

#if HULK_HAVE_CBC

using hulk::milp::cbc_solver;

TEST(MilpBackend, SeededKnapsacksSetCoversAndAssignmentsAgree) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    expect_backends_agree(knapsack(10 + 5 * seed, seed), "knapsack seed " + std::to_string(seed));
    expect_backends_agree(set_cover(20 + 3 * seed, 40, 0.1, seed),
                          "set cover seed " + std::to_string(seed));
    expect_backends_agree(assignment(3 + seed % 4, seed), "assignment seed " + std::to_string(seed));
  }
}

TEST(MilpBackend, SeededLpsAgreeWithDualsInTheModelsSense) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const model m = dense_lp(10 + 2 * seed, 12 + 2 * seed, seed);
    expect_backends_agree(m, "lp seed " + std::to_string(seed));
    const auto r = cbc_solver{}.solve(m, {});
    ASSERT_EQ(r.status, status::optimal);
    // c = A'y + d.
    const Eigen::VectorXd residual = m.objective - m.matrix.transpose() * r.row_duals - r.reduced_costs;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-6) << "seed " << seed;
  }
}

TEST(MilpBackend, InfeasibleAndUnboundedAgree) {
  const model inf = infeasible_milp();
  EXPECT_EQ(checked_solve(cbc_solver{}, inf).status, status::infeasible);
  expect_backends_agree(inf, "infeasible milp");
  model inf_lp = inf;
  inf_lp.integer.assign(inf_lp.num_cols(), false);
  EXPECT_EQ(checked_solve(cbc_solver{}, inf_lp).status, status::infeasible);
  expect_backends_agree(inf_lp, "infeasible lp");
  const model unb = unbounded_lp();
  EXPECT_EQ(checked_solve(cbc_solver{}, unb).status, status::unbounded);
  expect_backends_agree(unb, "unbounded lp");
}

TEST(MilpBackend, MaximizationWithOffsetAgrees) {
  for (bool integers : {true, false}) {
    const model m = maximize_with_offset(integers);
    expect_backends_agree(m, integers ? "milp" : "lp");
    const auto r = cbc_solver{}.solve(m, {});
    ASSERT_EQ(r.status, status::optimal);
    EXPECT_GT(r.objective, 100.0);  // the offset is in, and the sense was kept.
    EXPECT_NEAR(r.objective, m.evaluate(r.x), 1e-9);
    if (integers) {
      EXPECT_GE(r.bound, r.objective - 1e-6);
      EXPECT_NEAR(r.gap, 0.0, 1e-6);
    }
  }
}

struct shared_instance {
  const char* file;
  bool slow;  ///< Above a second per solve in Release: skipped under the sanitizers.
};

// Every instance of tests/data/milp_instances that both backends solve in about a second
// or less in Release (the others, bell5, blend2, misc03, modglob, pp08a and vpm2, take one
// of them several seconds to minutes).
const shared_instance shared_instances[] = {
    {"adlittle.mps", false}, {"agg.mps", false},      {"blend.mps", false},
    {"boeing2.mps", false},  {"bore3d.mps", false},   {"capri.mps", false},
    {"dcmulti.mps", true},   {"degen2.mps", true},    {"egout.mps", false},
    {"enigma.mps", true},    {"flugpl.mps", false},   {"gt2.mps", false},
    {"infeasible-mip0.mps", false}, {"infeasible-mip1.mps", false},
    {"israel.mps", false},   {"kb2.mps", false},      {"lotfi.mps", false},
    {"recipe.mps", false},   {"rgn.mps", true},       {"sc105.mps", false},
    {"sc50a.mps", false},    {"sc50b.mps", false},    {"scagr7.mps", false},
    {"scorpion.mps", false}, {"share1b.mps", false},  {"share2b.mps", false},
    {"stein27.mps", true},   {"stocfor1.mps", false}, {"vtp.base.mps", false},
    {"woodinfe.mps", false},
};

std::string instance_path(const char* file) {
  return std::string(HULK_TEST_DATA_DIR) + "/milp_instances/" + file;
}

TEST(MilpBackend, SharedInstancesAgree) {
  std::size_t solved = 0;
  for (const shared_instance& inst : shared_instances) {
    if (inst.slow && HULK_TEST_CASE_DIVISOR > 1) continue;
    const std::string path = instance_path(inst.file);
    ASSERT_TRUE(std::filesystem::exists(path)) << "missing test data " << path;
    expect_backends_agree(hulk::milp::read_mps_file(path), inst.file);
    ++solved;
  }
  EXPECT_GE(solved, 25u);
}

TEST(MilpBackend, NodeLimitGivesANodeLimitStatusWithAFeasibleIncumbent) {
  // bell5: a few seconds and thousands of nodes for either backend.
  const model m = hulk::milp::read_mps_file(instance_path("bell5.mps"));
  const solver_limits one_node{.node_limit = 1};
  for (const solve_result& r :
       {checked_solve(dense_solver{}, m, one_node), checked_solve(cbc_solver{}, m, one_node)}) {
    EXPECT_EQ(r.status, status::node_limit);
    if (r.has_incumbent) {
      EXPECT_TRUE(feasible(m, r.x));
      EXPECT_LE(r.bound, r.objective + 1e-6 * std::abs(r.objective));
      EXPECT_GE(r.gap, 0.0);
    }
  }
}

TEST(MilpBackend, TinyTimeLimitGivesATimeLimitStatusWithAFeasibleIncumbent) {
  // pp08a: seconds for cbc, longer for hulk; 0.05 s stops both.
  const model m = hulk::milp::read_mps_file(instance_path("pp08a.mps"));
  const solver_limits tiny{.time_limit = 0.05};
  for (const solve_result& r :
       {checked_solve(dense_solver{}, m, tiny), checked_solve(cbc_solver{}, m, tiny)}) {
    EXPECT_EQ(r.status, status::time_limit);
    if (r.has_incumbent) {
      EXPECT_TRUE(feasible(m, r.x));
    }
    EXPECT_LT(r.time_s, 5.0);
  }
}

TEST(MilpBackend, CbcIsDeterministic) {
  const model m = set_cover(40, 60, 0.08, 11);
  const auto a = cbc_solver{}.solve(m, {});
  const auto b = cbc_solver{}.solve(m, {});
  ASSERT_EQ(a.status, status::optimal);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.x, b.x);
}

#endif  // HULK_HAVE_CBC

}  // namespace
}  // namespace backend_test
