// The simplex engine's warm-start interface, used by branch and bound: bound changes, basis
// installation (including singular bases), added and removed rows.
#include <gtest/gtest.h>

#include <hulk/milp/detail/dense_simplex.hpp>

#include <cmath>
#include <random>

namespace {

using namespace hulk::milp;
using namespace hulk::milp::detail;
using hulk::infinity;

// min -x0 - x1 s.t. x0 + x1 <= 4 (row 0), x0 - x1 <= 2 (row 1), 0 <= x <= 3.
dense_simplex make_engine() {
  Eigen::MatrixXd a(2, 2);
  a << 1, 1, 1, -1;
  Eigen::VectorXd c(4), lo(4), hi(4);
  c << -1, -1, 0, 0;
  lo << 0, 0, -infinity, -infinity;
  hi << 3, 3, 4, 2;
  return dense_simplex(a, c, lo, hi, lp_options{});
}

TEST(DenseSimplex, ReSolvesAfterBoundChange) {
  auto lp = make_engine();
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  EXPECT_NEAR(lp.objective(), -4.0, 1e-9);
  lp.set_bounds(0, 0, 0.5);
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  EXPECT_NEAR(lp.objective(), -3.5, 1e-9);  // x0 = 0.5, x1 = 3
  lp.set_bounds(0, 2.5, 3);
  lp.set_bounds(1, 2.5, 3);
  EXPECT_EQ(lp.solve(), lp_outcome::infeasible);  // 2.5 + 2.5 > 4
}

TEST(DenseSimplex, SingularBasisIsRepaired) {
  // Columns 0 and 2 are equal, so a basis holding both is singular.
  Eigen::MatrixXd a(2, 3);
  a << 1, 2, 1, 1, 1, 1;
  Eigen::VectorXd c(5), lo(5), hi(5);
  c << 1, 1, 1, 0, 0;
  lo << 0, 0, 0, 1, 1;
  hi << 10, 10, 10, infinity, infinity;
  dense_simplex lp(a, c, lo, hi, lp_options{});
  basis_statuses st(5, var_status::at_lower);
  st[0] = var_status::basic;
  st[2] = var_status::basic;
  lp.set_basis(st);
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  EXPECT_GE(lp.repairs(), 1u);
  // min x0 + x1 + x2 s.t. x0 + 2x1 + x2 >= 1, x0 + x1 + x2 >= 1  ->  1.
  EXPECT_NEAR(lp.objective(), 1.0, 1e-9);
}

TEST(DenseSimplex, AddedRowsKeepTheBasisAndCut) {
  auto lp = make_engine();
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  Eigen::MatrixXd cut(1, 2);
  cut << 1, 2;  // x0 + 2 x1 <= 4
  Eigen::VectorXd lo(1), hi(1);
  lo << -infinity;
  hi << 4;
  lp.add_rows(cut, lo, hi);
  ASSERT_EQ(lp.rows(), 3);
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  // x0 = 3 is now impossible (x0 - x1 <= 2 needs x1 >= 1, the cut x1 <= 0.5); the best
  // vertex is x0 - x1 = 2, x0 + 2 x1 = 4: x1 = 2/3, x0 = 8/3, objective -10/3.
  EXPECT_NEAR(lp.objective(), -10.0 / 3.0, 1e-9);
  // Remove the cut again if its logical is basic; otherwise the call refuses.
  const bool removed = lp.remove_rows({2});
  if (removed) {
    ASSERT_EQ(lp.solve(), lp_outcome::optimal);
    EXPECT_NEAR(lp.objective(), -4.0, 1e-9);
  } else {
    EXPECT_EQ(lp.rows(), 3);
  }
}

TEST(DenseSimplex, SaveAndRestoreState) {
  auto lp = make_engine();
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  const auto saved = lp.save_state();
  const double before = lp.objective();
  lp.set_bounds(1, 0, 0);
  ASSERT_EQ(lp.solve(), lp_outcome::optimal);
  EXPECT_NEAR(lp.objective(), -2.0, 1e-9);  // x1 = 0 leaves x0 <= 2 through x0 - x1 <= 2
  lp.restore_state(saved);
  EXPECT_NEAR(lp.objective(), before, 1e-12);
  EXPECT_EQ(lp.upper()[1], 3.0);
}

// A seeded boxed LP with rows a x - s = 0: integer entries in [-10, 10] at the given
// density, costs uniform in [cost_lo, cost_hi], columns in [0, 1..6], rows <= 0..10.
struct random_lp {
  Eigen::MatrixXd a;
  Eigen::VectorXd c, lo, hi;
};
random_lp make_random_lp(std::mt19937_64& rng, int m, int n, double density, double cost_lo,
                         double cost_hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  random_lp r{Eigen::MatrixXd::Zero(m, n), Eigen::VectorXd(n + m), Eigen::VectorXd(n + m),
              Eigen::VectorXd(n + m)};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      if (u(rng) < density) r.a(i, j) = std::round(u(rng) * 20.0 - 10.0);
  for (int j = 0; j < n; ++j) {
    r.c[j] = cost_lo + u(rng) * (cost_hi - cost_lo);
    r.lo[j] = 0.0;
    r.hi[j] = 1.0 + std::round(u(rng) * 5.0);
  }
  for (int i = 0; i < m; ++i) {
    r.c[n + i] = 0.0;
    r.lo[n + i] = -infinity;
    r.hi[n + i] = std::round(u(rng) * 10.0);
  }
  return r;
}

// The refactorization builds B^-1 from the structural kernel and the sparse rows of A
// (`refactor`): B^-1 B must be the identity, B's columns being A's for structurals and -e_i
// for the slack of row i, on seeded random sparse LPs whose optimal bases mix both kinds.
TEST(DenseSimplex, RefactorizedInverseTimesBasisIsIdentity) {
  std::mt19937_64 rng(7);
  int mixed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 20 + trial % 15, n = 30 + trial % 11;
    const random_lp r = make_random_lp(rng, m, n, 0.15, -10.0, 0.0);
    const Eigen::MatrixXd& a = r.a;
    dense_simplex lp(r.a, r.c, r.lo, r.hi, lp_options{});
    ASSERT_EQ(lp.solve(), lp_outcome::optimal) << "trial " << trial;
    lp.set_basis(lp.statuses());  // installs the optimal basis anew: a refactorization
    ASSERT_EQ(lp.solve(), lp_outcome::optimal) << "trial " << trial;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m, m);
    int structurals = 0;
    for (int p = 0; p < m; ++p) {
      const int j = lp.basic_variables()[static_cast<std::size_t>(p)];
      if (j < n) {
        b.col(p) = a.col(j);
        ++structurals;
      } else {
        b(j - n, p) = -1.0;
      }
    }
    if (structurals > 0 && structurals < m) ++mixed;
    const Eigen::MatrixXd product = lp.basis_inverse() * b;
    EXPECT_LT((product - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff(), 1e-9)
        << "trial " << trial;
  }
  EXPECT_GE(mixed, 20);  // the slack rows of B^-1 were exercised
}

// `safe_dual_bound` is a lower bound for any multipliers: at an optimal basis it equals the
// optimum; after bound changes that make the old basis primal infeasible (the multipliers
// of a basis that is no longer optimal) it stays at or below the new optimum. Seeded random
// boxed LPs, against the engine's own re-solve.
TEST(DenseSimplex, SafeDualBoundNeverExceedsTheOptimum) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int below = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 10 + trial % 9, n = 15 + trial % 7;
    const random_lp r = make_random_lp(rng, m, n, 0.3, -10.0, 10.0);
    const Eigen::VectorXd& hi = r.hi;
    dense_simplex lp(r.a, r.c, r.lo, r.hi, lp_options{});
    ASSERT_EQ(lp.solve(), lp_outcome::optimal) << "trial " << trial;
    const double opt = lp.objective();
    EXPECT_NEAR(lp.safe_dual_bound(), opt, 1e-7 * (1.0 + std::abs(opt))) << "trial " << trial;
    // Tighten a few columns to a random point of their range: the basis stays, the optimum
    // can only rise.
    for (int k = 0; k < 3; ++k) {
      const int j = static_cast<int>(u(rng) * n) % n;
      const double v = std::round(u(rng) * hi[j]);
      lp.set_bounds(j, v, v);
    }
    const double before = lp.safe_dual_bound();
    const lp_outcome o = lp.solve();
    if (o != lp_outcome::optimal) continue;  // infeasible: any bound holds
    EXPECT_LE(before, lp.objective() + 1e-7 * (1.0 + std::abs(lp.objective())))
        << "trial " << trial;
    if (before < lp.objective() - 1e-6) ++below;
  }
  EXPECT_GE(below, 10);  // the changed bases were not optimal: the bound was strict
}

}  // namespace
