// Every cut the root cut loop adds (reported by `cut_event`) is valid for the integer hull:
// seeded random small models whose integer points can all be enumerated (at most 6 integer
// columns with small ranges), each cut checked against every feasible point. Mixed models
// have one continuous column; for each integer point the rows leave it an interval, and the
// cut must hold at the interval's end that minimizes its left side (a linear function of
// one variable is smallest at an end). The cut loop is driven hard (no stall rule, many
// rounds, small efficacy) so that second-round cuts (cuts from cuts) are checked too.
// Fixed-charge flow models (`family::flow`) have two or three continuous columns, each with
// a variable upper bound x_c <= u y on an integer column, and flow-balance-like rows, so
// that the aggregated MIR separator substitutes variable bounds and aggregates rows; for an
// integer point the rows leave the continuous columns a polytope, and the cut must hold at
// each of its vertices (a linear function is smallest over a polytope at a vertex).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <hulk/milp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

// A named namespace: the test binaries are unity builds.
namespace cut_validity_test {

using hulk::infinity;
using namespace hulk::milp;

/// Integers from the raw engine output (the same on every standard library).
struct draw {
  std::mt19937 rng;
  int between(int lo, int hi) {
    return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1));
  }
  double unit() { return static_cast<double>(rng() % 1000000u) / 1e6; }
};

struct instance {
  model m;
  int n_int = 0;
  bool has_continuous = false;
  int n_cont = 0;  ///< Continuous columns after the integer ones (family::flow).
};

enum class family { general, binary_knapsack, mixed, flow };

/// A fixed-charge flow model: integer columns y (mostly binary, with positive fixed costs),
/// continuous flows x_c in [0, U_c] with x_c - u_c y_b(c) <= e_c, one balance row over the
/// flows (an equality, or a demand row with an integer column), and sometimes a random row.
instance random_flow_instance(draw& d) {
  model_builder b("flow", objective_sense::minimize);
  instance in;
  in.n_int = d.between(2, 4);
  in.n_cont = d.between(2, 3);
  std::vector<std::size_t> ys, xs;
  for (int j = 0; j < in.n_int; ++j)
    ys.push_back(b.add_variable({.lower = 0,
                                 .upper = d.between(0, 4) == 0 ? 2.0 : 1.0,
                                 .cost = double(d.between(1, 8)),
                                 .integer = true}));
  for (int c = 0; c < in.n_cont; ++c)
    xs.push_back(b.add_variable(
        {.lower = 0, .upper = double(d.between(3, 8)), .cost = d.between(-2, 3) * 0.5}));
  for (int c = 0; c < in.n_cont; ++c) {
    // x_c <= u y + e: mostly e = 0 (fixed charge), sometimes a base capacity e = 1, and
    // sometimes scaled (2 x_c - 2 u y <= 2 e) so that the bound's d and e are quotients.
    const auto y = ys[static_cast<std::size_t>(d.between(0, in.n_int - 1))];
    const double u = d.between(2, 6), e = d.between(0, 2) == 0 ? 1.0 : 0.0;
    const double scale = d.between(0, 2) == 0 ? 2.0 : 1.0;
    b.add_row(-infinity, {{xs[static_cast<std::size_t>(c)], scale}, {y, -scale * u}}, scale * e);
  }
  std::vector<term> balance;
  for (int c = 0; c < in.n_cont; ++c)
    balance.push_back(
        {xs[static_cast<std::size_t>(c)], c == 0 || d.between(0, 2) != 0 ? 1.0 : -1.0});
  const double demand = d.between(1, 6) + (d.between(0, 1) == 0 ? 0.5 : 0.0);
  switch (d.between(0, 2)) {
    case 0:
      b.add_row(demand, balance, demand);
      break;
    case 1:
      b.add_row(demand, balance, infinity);
      break;
    default:
      balance.push_back({ys[static_cast<std::size_t>(d.between(0, in.n_int - 1))], 1.0});
      b.add_row(demand - 1.0, balance, demand + 2.0);
      break;
  }
  if (d.between(0, 1) == 0) {
    std::vector<term> t;
    for (std::size_t j = 0; j < ys.size() + xs.size(); ++j) {
      const double a = d.between(-3, 4) * (j < ys.size() ? 1.0 : 0.5);
      if (a != 0) t.push_back({j < ys.size() ? ys[j] : xs[j - ys.size()], a});
    }
    if (!t.empty()) b.add_row(-infinity, t, d.between(2, 10) + 0.5);
  }
  in.m = b.build();
  return in;
}

instance random_instance(draw& d, family f) {
  model_builder b("cuts",
                  d.between(0, 1) == 0 ? objective_sense::minimize : objective_sense::maximize);
  instance in;
  in.has_continuous = f == family::mixed;
  const bool binary = f == family::binary_knapsack;
  in.n_int = binary ? d.between(3, 6) : d.between(2, f == family::mixed ? 4 : 5);
  std::vector<std::size_t> cols;
  for (int j = 0; j < in.n_int; ++j) {
    const double lo = binary ? 0.0 : d.between(-2, 1);
    const double hi = binary ? 1.0 : lo + d.between(1, 4);
    cols.push_back(b.add_variable(
        {.lower = lo, .upper = hi, .cost = double(d.between(-6, 6)), .integer = true}));
  }
  if (in.has_continuous)
    cols.push_back(b.add_variable({.lower = -4, .upper = 6, .cost = d.between(-6, 6) * 0.5}));
  const int rows = d.between(1, 4);
  for (int i = 0; i < rows; ++i) {
    std::vector<term> t;
    double positive = 0.0;
    for (std::size_t j = 0; j < cols.size(); ++j) {
      double a = d.between(-7, 9);
      if (binary) a = d.between(-3, 12);  // knapsack-like: mostly positive weights
      if (j + 1 == cols.size() && in.has_continuous) a *= 0.5;
      if (a != 0) t.push_back({cols[j], a});
      positive += std::max(a, 0.0);
    }
    const double frac = d.unit();
    switch (binary ? 0 : d.between(0, 3)) {
      case 0:
        b.add_row(-infinity, t, std::floor(positive * (0.3 + 0.5 * d.unit())) + frac);
        break;
      case 1:
        b.add_row(d.between(-6, 6) + frac, t, infinity);
        break;
      case 2:
        b.add_row(d.between(-6, 6) + frac - 3.0, t, d.between(-6, 6) + frac + 3.0);
        break;
      default: {
        const double rhs = d.between(-4, 6);
        b.add_row(rhs, t, rhs);
        break;
      }
    }
  }
  in.m = b.build();
  return in;
}

struct recorded_cut {
  std::vector<double> coef;
  double lower;
  std::string separator;
  std::size_t round;
};

struct cut_recorder {
  std::vector<recorded_cut> cuts;
  void on_cut(const cut_event& e) {
    cuts.push_back({std::vector<double>(e.coefficients.begin(), e.coefficients.end()), e.lower,
                    e.separator, e.round});
  }
};

/// Calls `visit(x, zlo, zhi)` for every integer point whose rows leave the continuous column
/// a nonempty interval [zlo, zhi] (both 0 in a pure model).
template <class Visit>
void for_each_feasible(const instance& in, Visit&& visit) {
  const model& m = in.m;
  const int n = in.n_int;
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) x[static_cast<std::size_t>(j)] = m.col_lower[j];
  for (;;) {
    double zlo = in.has_continuous ? m.col_lower[n] : 0.0;
    double zhi = in.has_continuous ? m.col_upper[n] : 0.0;
    bool ok = true;
    for (Eigen::Index i = 0; i < m.matrix.rows() && ok; ++i) {
      double act = 0.0;
      for (int j = 0; j < n; ++j) act += m.matrix(i, j) * x[static_cast<std::size_t>(j)];
      const double bz = in.has_continuous ? m.matrix(i, n) : 0.0;
      const double lo = m.row_lower[i] - act, hi = m.row_upper[i] - act;  // lo <= bz z <= hi
      if (bz == 0.0) {
        ok = lo <= 1e-9 && hi >= -1e-9;
      } else if (bz > 0.0) {
        zlo = std::max(zlo, lo / bz);
        zhi = std::min(zhi, hi / bz);
      } else {
        zlo = std::max(zlo, hi / bz);
        zhi = std::min(zhi, lo / bz);
      }
    }
    if (ok && zlo <= zhi + 1e-9) visit(x, zlo, std::max(zlo, zhi));
    int j = 0;
    while (j < n && ++x[static_cast<std::size_t>(j)] > m.col_upper[j]) {
      x[static_cast<std::size_t>(j)] = m.col_lower[j];
      ++j;
    }
    if (j == n) break;
  }
}

struct tally {
  std::map<std::string, std::size_t> checked;  // cuts per separator
  std::size_t later_rounds = 0;                // cuts from round 1 on
  std::size_t points = 0;                      // (cut, point) pairs checked
  std::size_t instances_with_cuts = 0;
};

/// Calls `visit(x, vertices)` for every integer point x of a flow instance whose rows leave
/// the continuous columns a nonempty polytope, with the polytope's vertices: every choice of
/// n_cont tight constraints with a unique solution that satisfies all constraints.
void for_each_polytope(const instance& in,
                       const std::function<void(const std::vector<double>&,
                                                const std::vector<Eigen::VectorXd>&)>& visit) {
  const model& m = in.m;
  const int n = in.n_int, k = in.n_cont;
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) x[static_cast<std::size_t>(j)] = m.col_lower[j];
  for (;;) {
    // g' z <= h over the continuous columns z.
    std::vector<Eigen::VectorXd> g;
    std::vector<double> h;
    bool ok = true;
    for (int c = 0; c < k; ++c) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(k);
      e[c] = 1.0;
      g.push_back(e);
      h.push_back(m.col_upper[n + c]);
      g.push_back(-e);
      h.push_back(-m.col_lower[n + c]);
    }
    for (Eigen::Index i = 0; i < m.matrix.rows() && ok; ++i) {
      double act = 0.0;
      for (int j = 0; j < n; ++j) act += m.matrix(i, j) * x[static_cast<std::size_t>(j)];
      Eigen::VectorXd a(k);
      for (int c = 0; c < k; ++c) a[c] = m.matrix(i, n + c);
      if (a.cwiseAbs().maxCoeff() == 0.0) {
        ok = m.row_lower[i] - act <= 1e-9 && m.row_upper[i] - act >= -1e-9;
        continue;
      }
      if (std::isfinite(m.row_upper[i])) {
        g.push_back(a);
        h.push_back(m.row_upper[i] - act);
      }
      if (std::isfinite(m.row_lower[i])) {
        g.push_back(-a);
        h.push_back(act - m.row_lower[i]);
      }
    }
    std::vector<Eigen::VectorXd> vertices;
    const int rows = static_cast<int>(g.size());
    std::vector<int> pick(static_cast<std::size_t>(k));
    std::function<void(int, int)> choose = [&](int from, int depth) {
      if (depth == k) {
        Eigen::MatrixXd a(k, k);
        Eigen::VectorXd rhs(k);
        for (int r = 0; r < k; ++r) {
          a.row(r) = g[static_cast<std::size_t>(pick[static_cast<std::size_t>(r)])].transpose();
          rhs[r] = h[static_cast<std::size_t>(pick[static_cast<std::size_t>(r)])];
        }
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
        if (lu.rank() < k) return;
        const Eigen::VectorXd z = lu.solve(rhs);
        for (int r = 0; r < rows; ++r)
          if (g[static_cast<std::size_t>(r)].dot(z) >
              h[static_cast<std::size_t>(r)] +
                  1e-9 * (1.0 + std::abs(h[static_cast<std::size_t>(r)])))
            return;
        vertices.push_back(z);
        return;
      }
      for (int r = from; r < rows; ++r) {
        pick[static_cast<std::size_t>(depth)] = r;
        choose(r + 1, depth + 1);
      }
    };
    if (ok) choose(0, 0);
    if (!vertices.empty()) visit(x, vertices);
    int j = 0;
    while (j < n && ++x[static_cast<std::size_t>(j)] > m.col_upper[j]) {
      x[static_cast<std::size_t>(j)] = m.col_lower[j];
      ++j;
    }
    if (j == n) break;
  }
}

void check_instance(const instance& in, const milp_options& o, tally& t, int k) {
  cut_recorder rec;
  const auto r = solve(in.m, o, hulk::never_stop{}, rec);
  ASSERT_NE(r.status, hulk::status::numerical_error) << "instance " << k;
  if (!rec.cuts.empty()) ++t.instances_with_cuts;
  const int n = in.n_int;
  for (std::size_t c = 0; c < rec.cuts.size(); ++c) {
    const recorded_cut& cut = rec.cuts[c];
    ++t.checked[cut.separator];
    if (cut.round > 0) ++t.later_rounds;
    if (in.n_cont > 0) {
      for_each_polytope(
          in, [&](const std::vector<double>& x, const std::vector<Eigen::VectorXd>& vertices) {
            double act = 0.0, scale = std::max(1.0, std::abs(cut.lower));
            for (int j = 0; j < n; ++j) {
              act += cut.coef[static_cast<std::size_t>(j)] * x[static_cast<std::size_t>(j)];
              scale = std::max(scale, std::abs(cut.coef[static_cast<std::size_t>(j)] *
                                               x[static_cast<std::size_t>(j)]));
            }
            double least = std::numeric_limits<double>::infinity();
            for (const Eigen::VectorXd& z : vertices) {
              double v = 0.0;
              for (int c = 0; c < in.n_cont; ++c) {
                v += cut.coef[static_cast<std::size_t>(n + c)] * z[c];
                scale = std::max(scale, std::abs(cut.coef[static_cast<std::size_t>(n + c)] * z[c]));
              }
              least = std::min(least, v);
            }
            ++t.points;
            EXPECT_GE(act + least, cut.lower - 1e-6 * scale)
                << "instance " << k << ": " << cut.separator << " cut " << c << " (round "
                << cut.round << ") cuts off a feasible point";
          });
      continue;
    }
    for_each_feasible(in, [&](const std::vector<double>& x, double zlo, double zhi) {
      double act = 0.0, scale = std::max(1.0, std::abs(cut.lower));
      for (int j = 0; j < n; ++j) {
        act += cut.coef[static_cast<std::size_t>(j)] * x[static_cast<std::size_t>(j)];
        scale = std::max(scale, std::abs(cut.coef[static_cast<std::size_t>(j)] *
                                         x[static_cast<std::size_t>(j)]));
      }
      if (in.has_continuous) {
        const double cz = cut.coef[static_cast<std::size_t>(n)];
        act += std::min(cz * zlo, cz * zhi);
      }
      ++t.points;
      EXPECT_GE(act, cut.lower - 1e-6 * scale)
          << "instance " << k << ": " << cut.separator << " cut " << c << " (round " << cut.round
          << ") cuts off a feasible point";
    });
  }
}

void run(family f, unsigned seed, int count, tally& t) {
  draw d{std::mt19937(seed)};
  for (int k = 0; k < count; ++k) {
    const instance in = f == family::flow ? random_flow_instance(d) : random_instance(d, f);
    milp_options o;
    if (k % 2 == 0) {  // drive the loop: every round that gains anything runs
      o.cut_rounds = 12;
      o.cut_stall_fraction = 0.0;
      o.cut_min_efficacy = 1e-6;
    }
    check_instance(in, o, t, k);
  }
}

int cases(int n) { return std::max(1, n / HULK_TEST_CASE_DIVISOR); }

void report(const tally& t, int count) {
  std::cout << "[ cuts     ] " << count << " instances, " << t.instances_with_cuts
            << " with cuts; cuts checked:";
  for (const auto& entry : t.checked) std::cout << ' ' << entry.first << ' ' << entry.second;
  std::cout << "; from round 1 on " << t.later_rounds << "; (cut, point) pairs " << t.points
            << '\n';
}

TEST(MilpCutValidity, GeneralIntegerCutsHoldAtEveryIntegerPoint) {
  tally t;
  run(family::general, 7, cases(2000), t);
  report(t, cases(2000));
  EXPECT_GT(t.checked["gomory"], 100u);
  EXPECT_GT(t.checked["mir"], 20u);
  EXPECT_GT(t.later_rounds, 20u);
  EXPECT_GT(t.points, 1000u);
}

TEST(MilpCutValidity, BinaryKnapsackCutsHoldAtEveryBinaryPoint) {
  tally t;
  run(family::binary_knapsack, 11, cases(2000), t);
  report(t, cases(2000));
  EXPECT_GT(t.checked["cover"], 50u);
  EXPECT_GT(t.checked["gomory"], 50u);
  EXPECT_GT(t.checked["implied_bound"], static_cast<std::size_t>(cases(100)));
  EXPECT_GT(t.points, 1000u);
}

TEST(MilpCutValidity, MixedCutsHoldAtEveryFeasiblePoint) {
  tally t;
  run(family::mixed, 13, cases(2000), t);
  report(t, cases(2000));
  EXPECT_GT(t.checked["gomory"], 100u);
  EXPECT_GT(t.checked["mir"], 20u);
  EXPECT_GT(t.points, 1000u);
}

TEST(MilpCutValidity, FlowCutsHoldAtEveryVertexOfEveryIntegerPoint) {
  tally t;
  run(family::flow, 17, cases(1500), t);
  report(t, cases(1500));
  EXPECT_GT(t.checked["aggregated_mir"], 100u);
  EXPECT_GT(t.checked["implied_bound"], static_cast<std::size_t>(cases(100)));
  EXPECT_GT(t.points, 1000u);
}

}  // namespace cut_validity_test
