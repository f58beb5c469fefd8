// Resource limits of the dense solver (issue 11): the memory budget refuses a model before
// allocating, a model at the budget still solves to its known optimum, the stop condition is
// asked during setup and, on large models, every iteration; the MPS reader refuses a huge
// but well-formed file with the budget's sentence instead of a fixed-format parse error.
#include <gtest/gtest.h>

#include <hulk/milp.hpp>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace limits_test {
namespace {

using hulk::infinity;
using hulk::status;
using hulk::milp::model;
using hulk::milp::model_builder;
using hulk::milp::objective_sense;
using hulk::milp::term;

constexpr double tol = 1e-6;

// Separable, with a closed-form optimum: maximize sum_j c_j x_j subject to
// a_j x_j <= b_j (one row per column, also spread over dense filler rows of zero cost) and
// x >= 0: x_j = b_j / a_j, optimum sum_j c_j b_j / a_j. `filler` adds rows
// sum_j x_j <= sum_j b_j / a_j + 1, dense and never binding.
struct separable {
  model m;
  double optimum = 0.0;
};

separable separable_lp(int n, int filler, bool integer = false) {
  model_builder b("separable", objective_sense::maximize);
  std::vector<std::size_t> x;
  separable s;
  double sum_x = 0.0;
  for (int j = 0; j < n; ++j) {
    const double c = 1.0 + (j % 7), a = 1.0 + (j % 3), bj = 2.0 * (1 + j % 5);
    x.push_back(b.add_variable({.cost = c, .integer = integer}));
    s.optimum += c * (integer ? std::floor(bj / a) : bj / a);
    sum_x += bj / a;
  }
  for (int j = 0; j < n; ++j)
    b.add_row(-infinity, {{x[static_cast<std::size_t>(j)], 1.0 + (j % 3)}}, 2.0 * (1 + j % 5));
  for (int k = 0; k < filler; ++k) {
    std::vector<term> row;
    for (int j = 0; j < n; ++j) row.push_back({x[static_cast<std::size_t>(j)], 1.0});
    b.add_row(-infinity, row, sum_x + 1.0 + k);
  }
  s.m = b.build();
  return s;
}

// A feasible, bounded dense LP that takes many pivots: maximize c'x, A x <= b, 0 <= x <= 10,
// entries from a fixed linear congruential sequence (no standard-library distribution).
model dense_lp(int n) {
  model_builder b("dense", objective_sense::maximize);
  std::vector<std::size_t> x;
  unsigned state = 12345u;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return 1.0 + static_cast<double>(state >> 8) / static_cast<double>(1u << 24) * 9.0;
  };
  for (int j = 0; j < n; ++j) x.push_back(b.add_variable({.upper = 10.0, .cost = 2.0 * next()}));
  for (int i = 0; i < n; ++i) {
    std::vector<term> row;
    for (int j = 0; j < n; ++j) row.push_back({x[static_cast<std::size_t>(j)], next()});
    b.add_row(-infinity, row, 10.0 * n);
  }
  return b.build();
}

std::size_t lp_bytes(const model& m) {
  return hulk::milp::dense_solve_bytes(m.num_rows(), m.num_cols(), hulk::milp::count_nonzeros(m));
}

TEST(MilpLimits, EstimatesFollowTheDocumentedFormula) {
  using hulk::milp::dense_model_bytes;
  using hulk::milp::dense_solve_bytes;
  // 2 m n + 4 m^2 + 32 (m + n) doubles and 24 bytes per nonzero.
  constexpr std::size_t cells = 2000 * 2000;
  EXPECT_EQ(dense_solve_bytes(2000, 2000, cells),
            std::size_t{8} * (2 * cells + 4 * cells + 32 * 4000) + 24 * cells);
  EXPECT_EQ(dense_model_bytes(10, 20), std::size_t{8} * (200 + 60 + 20));
  // The 11,000 x 11,000 model with one nonzero per column (3.8 GB before) needs 5.4 GiB.
  EXPECT_GT(dense_solve_bytes(11000, 11000, 11000), std::size_t{5} << 30);
  EXPECT_GT(dense_solve_bytes(100, 100, 100, true, 400), dense_solve_bytes(100, 100, 100));
  // Sizes whose product overflows saturate instead of wrapping round.
  const std::size_t huge = std::size_t{1} << 40;
  EXPECT_EQ(dense_solve_bytes(huge, huge, 0), static_cast<std::size_t>(-1));
  EXPECT_EQ(hulk::milp::too_large_message(12000, 12000, dense_model_bytes(12000, 12000),
                                         hulk::milp::default_memory_budget),
            "too large for the dense model: 12000 x 12000 needs 1100 MiB, budget 1024 MiB");
}

TEST(MilpLimits, MemoryBudgetRefusesBeforeSolving) {
  const separable s = separable_lp(120, 120);
  const auto needed = lp_bytes(s.m);
  const hulk::milp::lp_options small{.memory_budget = needed - 1};
  const auto r = hulk::milp::solve_lp(s.m, small);
  EXPECT_EQ(r.status, status::invalid_input);
  EXPECT_EQ(r.message.rfind("too large for the dense model: 240 x 120 needs ", 0), 0u) << r.message;
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_EQ(r.x.size(), 0);
  // solve() and the MilpSolver backend give the same refusal.
  const auto via_solve = hulk::milp::solve(s.m, {.lp = small});
  EXPECT_EQ(via_solve.status, status::invalid_input);
  EXPECT_EQ(via_solve.message, r.message);
  const hulk::milp::dense_solver backend(hulk::milp::milp_options{.lp = small});
  EXPECT_EQ(backend.solve(s.m, {}).status, status::invalid_input);
  // The default budget (1 GiB) takes it.
  EXPECT_EQ(hulk::milp::solve_lp(s.m).status, status::optimal);
}

TEST(MilpLimits, ModelAtTheBudgetSolvesToItsKnownOptimum) {
  const separable s = separable_lp(150, 150);
  const auto needed = lp_bytes(s.m);
  const auto r = hulk::milp::solve_lp(s.m, {.memory_budget = needed});
  ASSERT_EQ(r.status, status::optimal) << r.message;
  EXPECT_NEAR(r.objective, s.optimum, tol * s.optimum);
  for (int j = 0; j < 150; ++j) EXPECT_NEAR(r.x[j], 2.0 * (1 + j % 5) / (1.0 + (j % 3)), tol);
}

TEST(MilpLimits, BranchAndBoundBudgetCountsItsCuts) {
  const separable s = separable_lp(60, 4, true);
  const hulk::milp::milp_options defaults{};
  const std::size_t lp_needed = lp_bytes(s.m);
  // A budget that the LP relaxation fits but branch and bound with its cut rows does not.
  hulk::milp::milp_options tight{};
  tight.lp.memory_budget = lp_needed;
  const auto refused = hulk::milp::solve(s.m, tight);
  EXPECT_EQ(refused.status, status::invalid_input);
  EXPECT_NE(refused.message.find("too large for the dense model: 64 x 60"), std::string::npos);
  // Without cuts the same budget still has to hold the saved state: give it exactly that.
  hulk::milp::milp_options no_cuts{};
  no_cuts.cuts = false;
  no_cuts.lp.memory_budget = hulk::milp::dense_solve_bytes(
      s.m.num_rows(), s.m.num_cols(), hulk::milp::count_nonzeros(s.m), true, 0);
  const auto r = hulk::milp::solve(s.m, no_cuts);
  ASSERT_EQ(r.status, status::optimal) << r.message;
  EXPECT_NEAR(r.objective, s.optimum, tol * s.optimum);
  EXPECT_EQ(hulk::milp::solve(s.m, defaults).status, status::optimal);
}

TEST(MilpLimits, StopIsAskedDuringSetup) {
  // A stop that fires on its second question: before, the solver first asked it after 32
  // pivots; now setup (after checking, after scaling, after building the engine) asks too.
  const model m = dense_lp(40);
  int asked = 0;
  auto second = hulk::stop_when([&](const hulk::search_progress&) { return ++asked >= 2; });
  const auto r = hulk::milp::solve_lp(m, {}, second);
  EXPECT_EQ(r.status, status::interrupted);
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_EQ(asked, 2);
  // The same for branch and bound, which asks once before building its engine.
  model mi = m;
  mi.integer.assign(mi.num_cols(), true);
  asked = 0;
  auto first = hulk::stop_when([&](const hulk::search_progress&) { return ++asked >= 1; });
  const auto ri = hulk::milp::solve(mi, {}, first);
  EXPECT_EQ(ri.status, status::interrupted);
  EXPECT_EQ(ri.iterations, 0u);
  EXPECT_EQ(ri.nodes, 0u);
  EXPECT_EQ(ri.bound, infinity);  // a maximization: nothing is proven
}

TEST(MilpLimits, LargeModelsAskTheStopEveryIteration) {
  // m (n + m) = 520 * 1040 >= 2^19: asked every pivot, so the iteration limit is met
  // exactly, not at the next multiple of 32 pivots (deterministic, unlike a time limit).
  const model m = dense_lp(520);
  const auto r = hulk::milp::solve_lp(m, {}, hulk::iteration_limit{37});
  EXPECT_EQ(r.status, status::iteration_limit);
  EXPECT_EQ(r.iterations, 37u);
  // Small models keep asking every 32 pivots, as before.
  const auto small = hulk::milp::solve_lp(dense_lp(60), {}, hulk::iteration_limit{37});
  if (small.status == status::iteration_limit) {
    EXPECT_EQ(small.iterations, 64u);
  }
}

TEST(MilpLimits, TimeLimitStopsALargeDenseLp) {
  // 1000 x 1000 dense (Release; 300 x 300 under the sanitizers) needs seconds of pivots and
  // refactorizations; a 50 ms limit stops it. The wall-time bound is only a sanity check.
  const int n = HULK_TEST_CASE_DIVISOR > 1 ? 300 : 1000;
  const model m = dense_lp(n);
  const double limit = 0.05;
  const auto r = hulk::milp::solve_lp(m, {}, hulk::time_limit(limit));
  EXPECT_EQ(r.status, status::time_limit);
  EXPECT_FALSE(r.has_incumbent);
  EXPECT_LT(r.time_s, 20.0 * limit * HULK_TEST_CASE_DIVISOR);
}

TEST(MilpLimits, ReaderRefusesAHugeFileWithTheBudgetSentence) {
  // 12,000 rows and columns, one nonzero per column: the file is small and well formed, its
  // dense matrix is 1.1 GB. Before, the reader's guard threw a parse error at line 0 and
  // automatic format detection reported fixed format's "line 12005: missing coefficient".
  const int n = 12000;
  std::ostringstream mps;
  mps << "NAME huge\nROWS\n N obj\n";
  for (int i = 0; i < n; ++i) mps << " L r" << i << '\n';
  mps << "COLUMNS\n";
  for (int j = 0; j < n; ++j) mps << "    x" << j << " obj 1 r" << j << " 1\n";
  mps << "RHS\n";
  for (int i = 0; i < n; ++i) mps << "    rhs r" << i << " 1\n";
  mps << "ENDATA\n";
  std::istringstream in(mps.str());
  try {
    (void)hulk::milp::read_mps(in);
    ADD_FAILURE() << "a 12000 x 12000 model was read";
  } catch (const hulk::parse_error& e) {
    ADD_FAILURE() << "parse error instead of the budget: " << e.what();
  } catch (const hulk::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "too large for the dense model: 12000 x 12000 needs 1100 MiB, budget 1024 MiB");
  }
}

}  // namespace
}  // namespace limits_test
