// The cut separators of detail/cuts.hpp on hand examples with known cuts, and the root cut
// loop's limits and events (branch_and_bound.hpp, `add_root_cuts`).
#include <gtest/gtest.h>

#include <hulk/milp.hpp>
#include <hulk/milp/detail/cuts.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

// A named namespace: the test binaries are unity builds.
namespace cuts_unit_test {

using hulk::infinity;
using namespace hulk::milp;
using namespace hulk::milp::detail;

struct example {
  Eigen::VectorXd lower, upper, x;
  std::vector<bool> integer;
  std::vector<int> cols;
  std::vector<double> vals;
  double rhs;
  [[nodiscard]] cut_context context() const {
    return cut_context{lower, upper, x, integer, static_cast<int>(x.size())};
  }
  [[nodiscard]] cut_row row() const {
    return cut_row{cols.data(), vals.data(), static_cast<int>(cols.size()), rhs};
  }
};

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index k = 0;
  for (double e : v) out[k++] = e;
  return out;
}

/// Expects `cut` to be `expected' x >= rhs` up to a positive factor and the safety margin.
void expect_cut(const cut_candidate& cut, const Eigen::VectorXd& expected, double rhs) {
  const double factor = cut.coef.cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
  ASSERT_GT(factor, 0.0);
  for (Eigen::Index j = 0; j < expected.size(); ++j)
    EXPECT_NEAR(cut.coef[j], factor * expected[j], 1e-9) << "coefficient " << j;
  EXPECT_NEAR(cut.rhs, factor * rhs, 1e-5);
  EXPECT_LE(cut.rhs, factor * rhs);  // relaxed, never strengthened
  EXPECT_GT(cut.efficacy, 0.0);
}

TEST(KnapsackCover, LiftsAHeavyItemToTwo) {
  // 5 x1 + 5 x2 + 5 x3 + 8 x4 <= 12: cover {1, 2, 3}, x1 + x2 + x3 <= 2; with x4 = 1 the
  // others must be 0 (weight 5 > 4), so x4 lifts to 2.
  example e{vec({0, 0, 0, 0}),
            vec({1, 1, 1, 1}),
            vec({0.8, 0.8, 0.8, 0}),
            {true, true, true, true},
            {0, 1, 2, 3},
            {5, 5, 5, 8},
            12};
  const auto cut = knapsack_cover(e.row(), e.context(), {});
  ASSERT_TRUE(cut);
  EXPECT_STREQ(cut->separator, "cover");
  expect_cut(*cut, vec({-1, -1, -1, -2}), -2);  // x1 + x2 + x3 + 2 x4 <= 2
}

TEST(KnapsackCover, ComplementsNegativeCoefficients) {
  // 5 x1 + 5 x2 - 5 x3 <= 7 is 5 x1 + 5 x2 + 5 (1 - x3) <= 12: cover of all three,
  // x1 + x2 + (1 - x3) <= 2, i.e. x1 + x2 - x3 <= 1.
  example e{vec({0, 0, 0}),
            vec({1, 1, 1}),
            vec({0.8, 0.8, 0.2}),
            {true, true, true},
            {0, 1, 2},
            {5, 5, -5},
            7};
  const auto cut = knapsack_cover(e.row(), e.context(), {});
  ASSERT_TRUE(cut);
  expect_cut(*cut, vec({-1, -1, 1}), -1);
}

TEST(KnapsackCover, PutsOtherColumnsAtTheirWeakestBound) {
  // 4 x1 + 4 x2 + 4 x3 - z <= 7, z in [0, 1] continuous: with z = 1 the row is a knapsack
  // of capacity 8 and {1, 2, 3} a cover: x1 + x2 + x3 <= 2.
  example e{vec({0, 0, 0, 0}),
            vec({1, 1, 1, 1}),
            vec({0.75, 0.75, 0.75, 1}),
            {true, true, true, false},
            {0, 1, 2, 3},
            {4, 4, 4, -1},
            7};
  const auto cut = knapsack_cover(e.row(), e.context(), {});
  ASSERT_TRUE(cut);
  expect_cut(*cut, vec({-1, -1, -1, 0}), -2);
}

TEST(KnapsackCover, NothingWhenThePointSatisfiesEveryCover) {
  // Every cover here is a pair, lifted to the clique x1 + x2 + x3 <= 1, which holds.
  example e{vec({0, 0, 0}),
            vec({1, 1, 1}),
            vec({0.3, 0.3, 0.3}),
            {true, true, true},
            {0, 1, 2},
            {5, 5, 5},
            7};
  EXPECT_FALSE(knapsack_cover(e.row(), e.context(), {}));
  // A general integer column with an infinite bound on the weak side: no relaxation.
  example g{vec({0, 0, -infinity}),
            vec({1, 1, 3}),
            vec({0.9, 0.9, 0}),
            {true, true, true},
            {0, 1, 2},
            {5, 5, 1},
            7};
  EXPECT_FALSE(knapsack_cover(g.row(), g.context(), {}));
}

TEST(ComplementedMir, RoundsTheClassicMixedIntegerSet) {
  // x - s <= 2.5, x integer in [0, 10], s >= 0: the MIR cut x - 2 s <= 2 (f0 = 1/2).
  example e{vec({0, 0}), vec({10, 10}), vec({2.5, 0}), {true, false}, {0, 1}, {1, -1}, 2.5};
  const auto cut = complemented_mir(e.row(), e.context(), {});
  ASSERT_TRUE(cut);
  EXPECT_STREQ(cut->separator, "mir");
  expect_cut(*cut, vec({-1, 2}), -2);
}

TEST(ComplementedMir, DividesByAnIntegerCoefficient) {
  // 2 x1 + 2 x2 <= 3 over integers in [0, 3]: divided by 2, x1 + x2 <= floor(1.5) = 1.
  example e{vec({0, 0}), vec({3, 3}), vec({0.75, 0.75}), {true, true}, {0, 1}, {2, 2}, 3};
  const auto cut = complemented_mir(e.row(), e.context(), {});
  ASSERT_TRUE(cut);
  expect_cut(*cut, vec({-1, -1}), -1);
}

TEST(ComplementedMir, ComplementsColumnsNearTheirUpperBound) {
  // -x <= -1.5 (x >= 1.5), x integer in [0, 2] at 1.5: x = 2 - x' gives x' <= 0.5, so
  // x' <= 0, i.e. x >= 2.
  example e{vec({0}), vec({2}), vec({1.5}), {true}, {0}, {-1}, -1.5};
  const auto cut = complemented_mir(e.row(), e.context(), {});
  ASSERT_TRUE(cut);
  expect_cut(*cut, vec({1}), 2);
}

TEST(ComplementedMir, NothingWithoutAFractionalIntegerColumn) {
  example e{vec({0, 0}), vec({10, 10}), vec({2, 0.5}), {true, false}, {0, 1}, {1, -1}, 1.5};
  EXPECT_FALSE(complemented_mir(e.row(), e.context(), {}));
  example free{
      vec({0, -infinity}), vec({10, infinity}), vec({2.5, 0}), {true, false}, {0, 1}, {1, -1}, 2.5};
  EXPECT_FALSE(complemented_mir(free.row(), free.context(), {}));
}

/// Rows in the CSR form of `make_aggregation_rows`, kept alive next to their index.
struct row_set {
  std::vector<int> cols;
  std::vector<double> vals;
  std::vector<int> begin{0};
  std::vector<double> lower, upper;
  void add(std::vector<int> c, std::vector<double> v, double lo, double hi) {
    cols.insert(cols.end(), c.begin(), c.end());
    vals.insert(vals.end(), v.begin(), v.end());
    begin.push_back(static_cast<int>(cols.size()));
    lower.push_back(lo);
    upper.push_back(hi);
  }
  [[nodiscard]] aggregation_rows index(const cut_context& ctx) const {
    return make_aggregation_rows(cols.data(), vals.data(), begin, lower, upper, ctx);
  }
  /// complemented_mir on both sides of every row.
  [[nodiscard]] bool any_single_row_mir(const cut_context& ctx) const {
    for (std::size_t r = 0; r + 1 < begin.size(); ++r) {
      const int b = begin[r], count = begin[r + 1] - b;
      std::vector<double> neg(vals.begin() + b, vals.begin() + b + count);
      for (double& v : neg) v = -v;
      if (std::isfinite(upper[r]) &&
          complemented_mir(cut_row{cols.data() + b, vals.data() + b, count, upper[r]}, ctx, {}))
        return true;
      if (std::isfinite(lower[r]) &&
          complemented_mir(cut_row{cols.data() + b, neg.data(), count, -lower[r]}, ctx, {}))
        return true;
    }
    return false;
  }
};

TEST(AggregatedMir, SubstitutesVariableUpperBounds) {
  // Columns y1, y2 binary, x1, x2 in [0, 10]; rows x1 - 4 y1 <= 0, x2 - 4 y2 <= 0 (variable
  // upper bounds x_j <= 4 y_j) and the demand x1 + x2 >= 5, at y = (1, 1/4), x = (4, 1).
  // No single row has a MIR cut (the demand row has no integer column, the bound rows have
  // f0 = 0). On the demand row, x_j = 4 y_j - x'_j (both at their variable bound) gives
  // -4 y1 - 4 y2 + x'_1 + x'_2 <= -5; with y1 = 1 - y1' and delta = 4, y1' - y2 <= -1/4
  // rounds to y1' - y2 <= -1, i.e. y1 + y2 >= 2 (5 > 4: both facilities must be open).
  const Eigen::VectorXd lower = vec({0, 0, 0, 0}), upper = vec({1, 1, 10, 10});
  const Eigen::VectorXd x = vec({1, 0.25, 4, 1});
  const std::vector<bool> integer{true, true, false, false};
  const cut_context ctx{lower, upper, x, integer, 4};
  row_set rs;
  rs.add({2, 0}, {1, -4}, -infinity, 0);
  rs.add({3, 1}, {1, -4}, -infinity, 0);
  rs.add({2, 3}, {1, 1}, 5, infinity);
  EXPECT_FALSE(rs.any_single_row_mir(ctx));
  const aggregation_rows rows = rs.index(ctx);
  ASSERT_EQ(rows.vub[2].size(), 1u);
  EXPECT_EQ(rows.vub[2][0].bin, 0);
  EXPECT_DOUBLE_EQ(rows.vub[2][0].d, 4.0);
  EXPECT_DOUBLE_EQ(rows.vub[2][0].e, 0.0);
  EXPECT_TRUE(rows.vlb[2].empty());
  const auto cut = aggregated_mir(rows, 2, false, ctx, {}, 0);  // no aggregation needed
  ASSERT_TRUE(cut);
  EXPECT_STREQ(cut->separator, "aggregated_mir");
  expect_cut(*cut, vec({1, 1, 0, 0}), 2);
  // The demand row's <= side is infinite: nothing to start from.
  EXPECT_FALSE(aggregated_mir(rows, 2, true, ctx, {}, 5));
}

TEST(AggregatedMir, AggregatesACapacityRowIntoAFlowCover) {
  // Columns y1, y2 binary, x1, x2, x3 in [0, 10]; rows x1 - 4 y1 <= 0 (a variable bound),
  // x2 + x3 - 3 y2 <= 0 (a capacity of three columns: no variable bound) and the demand
  // x1 + x2 + x3 >= 5, at y = (1, 1/3), x = (4, 1/2, 1/2). 4 + 3 y2 >= 5 needs y2 = 1: the
  // flow cover of C = {1, 2} (capacity 7, excess 2) is y1 + y2 >= 2.
  // Single rows give nothing; the demand row alone (-x1 - x2 - x3 <= -5, x1 = 4 y1 - x'_1,
  // x2, x3 at 0) has no fractional integer column. Aggregation eliminates x2 (farthest from
  // its bounds, 1/2; x3 ties and comes later) with the capacity row (slack 0) times 1:
  // -x1 - 3 y2 + s_cap <= -5, so -4 y1 - 3 y2 + x'_1 <= -5; y1 = 1 - y1', delta = 3:
  // 4/3 y1' - y2 <= -1/3, f0 = 2/3, F(4/3) = 1, F(-1) = -1: y1' - y2 <= -1, i.e.
  // y1 + y2 >= 2.
  const Eigen::VectorXd lower = vec({0, 0, 0, 0, 0}), upper = vec({1, 1, 10, 10, 10});
  const Eigen::VectorXd x = vec({1, 1.0 / 3.0, 4, 0.5, 0.5});
  const std::vector<bool> integer{true, true, false, false, false};
  const cut_context ctx{lower, upper, x, integer, 5};
  row_set rs;
  rs.add({2, 0}, {1, -4}, -infinity, 0);
  rs.add({3, 4, 1}, {1, 1, -3}, -infinity, 0);
  rs.add({2, 3, 4}, {1, 1, 1}, 5, infinity);
  EXPECT_FALSE(rs.any_single_row_mir(ctx));
  const aggregation_rows rows = rs.index(ctx);
  EXPECT_TRUE(rows.vub[3].empty());
  EXPECT_FALSE(aggregated_mir(rows, 2, false, ctx, {}, 0));  // single row: nothing
  const auto cut = aggregated_mir(rows, 2, false, ctx, {}, 1);
  ASSERT_TRUE(cut);
  EXPECT_STREQ(cut->separator, "aggregated_mir");
  expect_cut(*cut, vec({1, 1, 0, 0, 0}), 2);
}

TEST(FinishCut, RejectsBadDynamismDensityAndWeakCuts) {
  example e{vec({0, 0, 0}), vec({1, 1, 1}), vec({0.5, 0.5, 0.5}), {true, true, true}, {}, {}, 0};
  const cut_context ctx = e.context();
  // Violated by 0.5 (of a norm near 1): kept, scaled to max |coef| = 1.
  auto kept = finish_cut(vec({2, 0, 0}), 2, ctx, {}, "test");
  ASSERT_TRUE(kept);
  EXPECT_DOUBLE_EQ(kept->coef[0], 1.0);
  EXPECT_NEAR(kept->efficacy, 0.5, 1e-6);
  cut_limits lim;
  lim.max_dynamism = 100;
  EXPECT_FALSE(finish_cut(vec({1, 1e-3, 0}), 1, ctx, lim, "test"));
  EXPECT_TRUE(finish_cut(vec({1, 1e-1, 0}), 1, ctx, lim, "test"));
  lim.max_nonzeros = 1;
  EXPECT_FALSE(finish_cut(vec({1, 1e-1, 0}), 1, ctx, lim, "test"));
  EXPECT_FALSE(finish_cut(vec({1, 0, 0}), 0.5, ctx, {}, "test"));  // satisfied
}

TEST(FinishCut, MovesTinyCoefficientsToTheRightSideValidly) {
  // x0 + 1e-12 x1 >= 0.8 at x1's upper bound 1 becomes x0 >= 0.8 - 1e-12.
  example e{vec({0, 0}), vec({1, 1}), vec({0.5, 1}), {true, true}, {}, {}, 0};
  auto cut = finish_cut(vec({1, 1e-12}), 0.8, e.context(), {}, "test");
  ASSERT_TRUE(cut);
  EXPECT_EQ(cut->coef[1], 0.0);
  EXPECT_LT(cut->rhs, 0.8 - 1e-12);
}

struct cut_counter {
  std::vector<std::string> separators;
  std::vector<std::vector<double>> coefficients;
  std::vector<double> lowers;
  std::vector<std::size_t> rounds;
  void on_cut(const cut_event& e) {
    rounds.push_back(e.round);
    separators.emplace_back(e.separator);
    coefficients.emplace_back(e.coefficients.begin(), e.coefficients.end());
    lowers.push_back(e.lower);
  }
};

model knapsack_model() {
  // max 5 x1 + 4 x2 + 3 x3 + 3 x4 + 2 x5, 6 x1 + 5 x2 + 4 x3 + 4 x4 + 3 x5 <= 10, binary
  // (optimum 8: x1 + x3 or x1 + x4; the LP point has x2 = 4/5).
  model_builder b("knap", objective_sense::maximize);
  const double value[] = {5, 4, 3, 3, 2}, weight[] = {6, 5, 4, 4, 3};
  std::vector<term> row;
  for (int j = 0; j < 5; ++j)
    row.push_back({b.add_variable({.upper = 1, .cost = value[j], .integer = true}), weight[j]});
  b.add_row(-infinity, row, 10);
  return b.build();
}

TEST(RootCuts, ReportsValidCutsInModelUnits) {
  const model m = knapsack_model();
  cut_counter seen;
  const auto r = solve(m, {}, hulk::never_stop{}, seen);
  ASSERT_EQ(r.status, hulk::status::optimal);
  EXPECT_DOUBLE_EQ(r.objective, 8.0);
  ASSERT_FALSE(seen.separators.empty());
  EXPECT_NE(std::find(seen.separators.begin(), seen.separators.end(), "cover"),
            seen.separators.end());
  // Every cut holds at every binary point of the row.
  const double weight[] = {6, 5, 4, 4, 3};
  for (std::size_t c = 0; c < seen.lowers.size(); ++c) {
    ASSERT_EQ(seen.coefficients[c].size(), 5u);
    for (int mask = 0; mask < 32; ++mask) {
      double w = 0.0, act = 0.0;
      for (int j = 0; j < 5; ++j)
        if (mask & (1 << j)) {
          w += weight[j];
          act += seen.coefficients[c][static_cast<std::size_t>(j)];
        }
      if (w <= 10) {
        EXPECT_GE(act, seen.lowers[c] - 1e-9) << "cut " << c << ", point " << mask;
      }
    }
  }
}

TEST(RootCuts, SeparatorsCanBeTurnedOffOneByOne) {
  const model m = knapsack_model();
  for (int off = 0; off < 4; ++off) {
    milp_options o;
    o.gomory_cuts = off != 0;
    o.cover_cuts = off != 1;
    o.mir_cuts = off != 2;
    o.aggregated_mir_cuts = off != 3;
    cut_counter seen;
    const auto r = solve(m, o, hulk::never_stop{}, seen);
    ASSERT_EQ(r.status, hulk::status::optimal);
    EXPECT_DOUBLE_EQ(r.objective, 8.0);
    const char* gone = off == 0   ? "gomory"
                       : off == 1 ? "cover"
                       : off == 2 ? "mir"
                                  : "aggregated_mir";
    EXPECT_EQ(std::find(seen.separators.begin(), seen.separators.end(), gone),
              seen.separators.end());
  }
}

TEST(RootCuts, HeldCutsStayWithinTheRowLimit) {
  // 30 random-ish knapsack rows over 12 binaries; at most max(20, factor * rows) cuts in the
  // LP at once (non-binding ones leave after each round), at most 50 a round.
  model_builder b("many", objective_sense::maximize);
  std::vector<std::size_t> x;
  for (int j = 0; j < 12; ++j)
    x.push_back(b.add_variable({.upper = 1, .cost = 3.0 + (j * 7) % 5, .integer = true}));
  for (int i = 0; i < 30; ++i) {
    std::vector<term> row;
    for (int j = 0; j < 12; ++j)
      row.push_back({x[static_cast<std::size_t>(j)], 1.0 + (i * 5 + j * 3) % 7});
    b.add_row(-infinity, row, 9.5 + i % 4);
  }
  const model m = b.build();
  for (double factor : {0.1, 1.0}) {
    milp_options o;
    o.cut_max_rows_factor = factor;
    o.cut_rounds = 20;
    o.cut_stall_fraction = 0.0;
    cut_counter seen;
    const auto r = solve(m, o, hulk::never_stop{}, seen);
    ASSERT_EQ(r.status, hulk::status::optimal);
    const std::size_t limit = std::max<std::size_t>(20, static_cast<std::size_t>(factor * 30));
    EXPECT_LE(r.root_cuts, limit);
    for (std::size_t round = 0; round < o.cut_rounds; ++round)
      EXPECT_LE(static_cast<std::size_t>(
                    std::count(seen.rounds.begin(), seen.rounds.end(), round)),
                limit);
    EXPECT_LE(seen.lowers.size(), o.cut_rounds * 50);
    o.cuts = false;
    EXPECT_NEAR(solve(m, o).objective, r.objective, 1e-9);
  }
}

TEST(RootCuts, NoTwoCutsAreNearlyParallel) {
  const model m = knapsack_model();
  milp_options o;
  o.cut_rounds = 20;
  o.cut_stall_fraction = 0.0;
  cut_counter seen;
  (void)solve(m, o, hulk::never_stop{}, seen);
  for (std::size_t a = 0; a < seen.lowers.size(); ++a)
    for (std::size_t b = a + 1; b < seen.lowers.size(); ++b) {
      const Eigen::Map<const Eigen::VectorXd> u(seen.coefficients[a].data(), 5);
      const Eigen::Map<const Eigen::VectorXd> v(seen.coefficients[b].data(), 5);
      EXPECT_LE(std::abs(u.dot(v)) / (u.norm() * v.norm()), o.cut_max_parallelism + 1e-12);
    }
}

}  // namespace cuts_unit_test
