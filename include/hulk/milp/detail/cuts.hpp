#pragma once
/// @file
/// Cut separators of branch and bound's root cut loop (branch_and_bound.hpp, `add_root_cuts`)
/// and the filter every cut passes before the loop's selection. A separator reads one row
/// `a'x <= b` of the (scaled) model (`aggregated_mir`: a start row and the rows it may add),
/// the column bounds and the LP point, and returns a cut `coef' x >= rhs` over the structural
/// columns that the point violates, or nothing.
///
/// - `knapsack_cover`: lifted cover inequalities (Crowder, Johnson & Padberg 1983) for rows
///   over binaries, with binaries of negative coefficient complemented and other columns at
///   the bound that makes the row weakest. The cover is the greedy one of Gu, Nemhauser &
///   Savelsbergh, "Lifted cover inequalities for 0-1 integer programs: computation", INFORMS
///   J. Computing 10 (1998), Sec. 3 (items by (1 - y*_j) / a_j), made minimal; the columns
///   outside it are lifted sequentially and exactly (Padberg 1975; Wolsey 1975), in the
///   order of GNS 1998 (decreasing y*_j), by a dynamic program over the lifted values.
/// - `complemented_mir`: the c-MIR heuristic of Marchand & Wolsey, "Aggregation and mixed
///   integer rounding to solve MIPs", Oper. Res. 49 (2001), Sec. 3, on one row: bound
///   substitution by the closest bound, divisors from the integer coefficients of columns
///   strictly inside their bounds (then halved up to three times), complementation of
///   integer columns tried one at a time; the MIR function of Marchand, Martin, Weismantel &
///   Wolsey, "Cutting planes in integer and mixed integer programming", Discrete Appl. Math.
///   123 (2002), Sec. 3.3, and Achterberg's thesis "Constraint Integer Programming" (TU
///   Berlin 2007), Sec. 8.2.
/// - `aggregated_mir`: the aggregation heuristic of Marchand & Wolsey 2001, Sec. 4, with the
///   variable-bound substitution of Achterberg 2007, Sec. 8.2.1: from a start row, continuous
///   columns are substituted by their closest simple or variable bound (x_j <= d y_k + e from
///   two-column rows, `make_aggregation_rows`) and the c-MIR heuristic is tried; without a
///   violated cut the continuous column farthest from its bounds is eliminated with another
///   row (row slacks enter as continuous columns >= 0), up to `mir_max_aggregations` times.
///   `complemented_mir` and `aggregated_mir` share the c-MIR core `mir_detail::cmir`.
/// - `finish_cut`: the numerical safeguards of Achterberg 2007, Sec. 8.9: tiny coefficients
///   relaxed by their bounds, cuts of too large a dynamism or density rejected, efficacy
///   (violation over the Euclidean norm) measured.
///
/// Every separator here derives its cut from a valid inequality by steps that are valid for
/// every integer point within the bounds (see each function); tolerances only ever weaken
/// the cut.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace hulk::milp::detail {

/// A cut `coef' x >= rhs` over the structural columns (the engine's scaled space).
struct cut_candidate {
  Eigen::VectorXd coef;
  double rhs = 0.0;
  double efficacy = 0.0;  ///< (rhs - coef' x*) / ||coef|| at the LP point x*.
  const char* separator = "";
};

/// What the separators read: column bounds, integrality and the LP point (structural
/// columns first; longer vectors are fine).
struct cut_context {
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  const Eigen::VectorXd& x;
  const std::vector<bool>& integer;  ///< One flag per structural column.
  int n = 0;                         ///< Structural columns.
  double zero = 1e-9;                ///< Relative size below which a coefficient is noise.
  [[nodiscard]] bool is_integer(int j) const {
    return static_cast<std::size_t>(j) < integer.size() && integer[static_cast<std::size_t>(j)];
  }
};

/// The filter of `finish_cut`.
struct cut_limits {
  double min_efficacy = 1e-4;
  double max_dynamism = 1e6;
  std::size_t max_nonzeros = std::numeric_limits<std::size_t>::max();
  /// The kept cut's right-hand side is lowered by this times max(1, |rhs|) (after scaling
  /// to max|coef| = 1), against rounding. Cuts are often tight at integer points; with
  /// 1e-9 those points sat exactly on the LP's faces and bell5's tree grew past 900k nodes
  /// (1e-6: 14k). The margin leaves LP vertices off integers by up to about the integrality
  /// tolerance; branch and bound's `try_integral` and `offer_incumbent` recompute the
  /// continuous columns of such points with a clean-up LP and branch the node when that
  /// point is worse than its bound (ip_enumeration_test's mixed instances check this).
  double safety = 1e-6;
};

/// Cleans and measures a cut `coef' x >= rhs`: coefficients below `ctx.zero` times the
/// largest are moved to the right-hand side at the bound that keeps the cut valid (for
/// coef_j > 0, coef_j x_j <= coef_j u_j); then the cut is rejected if its dynamism
/// max|coef| / min|coef| or its nonzeros exceed the limits, or if its efficacy is too small.
/// The kept cut is scaled to max|coef| = 1 and relaxed by `lim.safety`.
inline std::optional<cut_candidate> finish_cut(Eigen::VectorXd coef, double rhs,
                                               const cut_context& ctx, const cut_limits& lim,
                                               const char* separator) {
  const int n = ctx.n;
  if (!std::isfinite(rhs)) return std::nullopt;
  double cmax = 0.0;
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(coef[j])) return std::nullopt;
    cmax = std::max(cmax, std::abs(coef[j]));
  }
  if (!(cmax > 0.0)) return std::nullopt;
  double cmin = std::numeric_limits<double>::infinity();
  std::size_t nonzeros = 0;
  for (int j = 0; j < n; ++j) {
    if (coef[j] == 0.0) continue;
    if (std::abs(coef[j]) <= ctx.zero * cmax || ctx.lower[j] == ctx.upper[j]) {
      const double b = coef[j] > 0.0 ? ctx.upper[j] : ctx.lower[j];
      if (!std::isfinite(b)) return std::nullopt;
      rhs -= coef[j] * b;
      coef[j] = 0.0;
      continue;
    }
    cmin = std::min(cmin, std::abs(coef[j]));
    ++nonzeros;
  }
  if (nonzeros == 0 || nonzeros > lim.max_nonzeros) return std::nullopt;
  if (cmax / cmin > lim.max_dynamism) return std::nullopt;
  coef /= cmax;
  rhs /= cmax;
  const double norm = coef.norm();
  const double violation = rhs - coef.dot(ctx.x.head(n));
  const double efficacy = violation / norm;
  if (!(efficacy > lim.min_efficacy)) return std::nullopt;
  rhs -= lim.safety * std::max(1.0, std::abs(rhs));
  return cut_candidate{std::move(coef), rhs, efficacy, separator};
}

/// One row `sum vals[q] x[cols[q]] <= rhs` (a `>=` row is passed negated).
struct cut_row {
  const int* cols;
  const double* vals;
  int count;
  double rhs;
};

/// Lifted knapsack cover cut of one row (see the file comment). Binaries (integer columns
/// with bounds [0, 1]) with a < 0 are complemented, y_j = 1 - x_j; every other column is
/// replaced by the bound that minimizes its term, which leaves a relaxation
/// sum w_j y_j <= beta, w > 0, valid for every point in the bounds. For a cover C
/// (sum_C w_j > beta) and values alpha_j from exact sequential lifting, sum_C y_j +
/// sum alpha_j y_j <= |C| - 1 holds for every binary y of the relaxation.
inline std::optional<cut_candidate> knapsack_cover(const cut_row& row, const cut_context& ctx,
                                                   const cut_limits& lim) {
  struct item {
    int col;
    double w;      ///< > 0
    bool flipped;  ///< y = 1 - x
    double y;      ///< y at the LP point, in [0, 1]
    double alpha = 0.0;
  };
  std::vector<item> items;
  double beta = row.rhs;
  double wmax = 0.0;
  for (int q = 0; q < row.count; ++q) {
    const int j = row.cols[q];
    const double a = row.vals[q];
    if (a == 0.0) continue;
    const double lo = ctx.lower[j], hi = ctx.upper[j];
    if (ctx.is_integer(j) && lo == 0.0 && hi == 1.0) {
      const double xj = std::clamp(ctx.x[j], 0.0, 1.0);
      if (a > 0.0) {
        items.push_back({j, a, false, xj});
      } else {
        items.push_back({j, -a, true, 1.0 - xj});
        beta -= a;
      }
      wmax = std::max(wmax, std::abs(a));
    } else {
      const double b = a > 0.0 ? lo : hi;
      if (!std::isfinite(b)) return std::nullopt;
      beta -= a * b;
    }
  }
  if (items.size() < 2 || !std::isfinite(beta)) return std::nullopt;
  const double tol = 1e-9 * std::max({1.0, std::abs(beta), wmax});
  if (beta < -tol) return std::nullopt;  // no binary point; propagation's business
  // Greedy cover (GNS 1998): cheapest (1 - y*) per unit of weight first; ties by column.
  std::vector<std::size_t> order(items.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    const double rp = (1.0 - items[p].y) / items[p].w, rq = (1.0 - items[q].y) / items[q].w;
    if (rp != rq) return rp < rq;
    return items[p].col < items[q].col;
  });
  std::vector<char> in_cover(items.size(), 0);
  std::vector<std::size_t> cover;
  double weight = 0.0;
  for (std::size_t k : order) {
    if (weight > beta + tol) break;
    in_cover[k] = 1;
    cover.push_back(k);
    weight += items[k].w;
  }
  if (!(weight > beta + tol)) return std::nullopt;
  // Minimal: drop the items of least y* (then lightest) while a cover remains.
  std::vector<std::size_t> by_y = cover;
  std::sort(by_y.begin(), by_y.end(), [&](std::size_t p, std::size_t q) {
    if (items[p].y != items[q].y) return items[p].y < items[q].y;
    if (items[p].w != items[q].w) return items[p].w < items[q].w;
    return items[p].col < items[q].col;
  });
  for (std::size_t k : by_y) {
    if (weight - items[k].w > beta + tol) {
      weight -= items[k].w;
      in_cover[k] = 0;
    }
  }
  cover.clear();
  for (std::size_t k = 0; k < items.size(); ++k)
    if (in_cover[k]) cover.push_back(k);
  const int rhs_k = static_cast<int>(cover.size()) - 1;
  // min_weight[v]: least weight of a binary point whose lifted left side reaches v (the
  // cover's items have alpha = 1, so initially the v lightest of them).
  std::vector<double> cover_w;
  for (std::size_t k : cover) cover_w.push_back(items[k].w);
  std::sort(cover_w.begin(), cover_w.end());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> min_weight(static_cast<std::size_t>(rhs_k) + 1, inf);
  min_weight[0] = 0.0;
  for (int v = 1; v <= rhs_k; ++v)
    min_weight[static_cast<std::size_t>(v)] =
        min_weight[static_cast<std::size_t>(v) - 1] + cover_w[static_cast<std::size_t>(v) - 1];
  for (std::size_t k : cover) items[k].alpha = 1.0;
  std::vector<std::size_t> lift;
  for (std::size_t k = 0; k < items.size(); ++k)
    if (!in_cover[k]) lift.push_back(k);
  std::sort(lift.begin(), lift.end(), [&](std::size_t p, std::size_t q) {
    if (items[p].y != items[q].y) return items[p].y > items[q].y;
    if (items[p].w != items[q].w) return items[p].w > items[q].w;
    return items[p].col < items[q].col;
  });
  for (std::size_t k : lift) {
    // alpha_k = K - max{lifted left side : weight <= beta - w_k}; a tolerance admits more
    // points, which only lowers alpha_k.
    const double budget = beta - items[k].w + tol;
    int reach = -1;
    for (int v = rhs_k; v >= 0; --v)
      if (min_weight[static_cast<std::size_t>(v)] <= budget) {
        reach = v;
        break;
      }
    const int alpha = reach < 0 ? rhs_k : rhs_k - reach;
    items[k].alpha = alpha;
    if (alpha <= 0) continue;
    for (int v = rhs_k; v >= 1; --v) {
      const double from = min_weight[static_cast<std::size_t>(std::max(0, v - alpha))];
      min_weight[static_cast<std::size_t>(v)] =
          std::min(min_weight[static_cast<std::size_t>(v)], from + items[k].w);
    }
  }
  // Violation at the LP point before building anything.
  double lhs = 0.0;
  for (const item& it : items) lhs += it.alpha * it.y;
  if (!(lhs > rhs_k + 1e-6)) return std::nullopt;
  // sum alpha_j y_j <= K over x, negated to the >= form.
  Eigen::VectorXd coef = Eigen::VectorXd::Zero(ctx.n);
  double rhs = -static_cast<double>(rhs_k);
  for (const item& it : items) {
    if (it.alpha == 0.0) continue;
    if (it.flipped) {  // alpha (1 - x) -> -alpha x, alpha to the right side
      coef[it.col] += it.alpha;
      rhs += it.alpha;
    } else {
      coef[it.col] -= it.alpha;
    }
  }
  return finish_cut(std::move(coef), rhs, ctx, lim, "cover");
}

/// The MIR coefficient of a term g x' of a row divided by delta, with f0 = frac(beta /
/// delta) in (0, 1) (Marchand et al. 2002, Sec. 3.3): F(g / delta) for an integer x', and
/// g / (delta (1 - f0)) for a continuous x' with g < 0 (0 for g >= 0: the term is dropped).
inline double mir_coefficient(double g, bool integral, double delta, double f0) {
  if (integral) {
    const double d = g / delta;
    const double fd = d - std::floor(d);
    return std::floor(d) + std::max(0.0, fd - f0) / (1.0 - f0);
  }
  return g < 0.0 ? g / (delta * (1.0 - f0)) : 0.0;
}

/// The model's rows `lower_r <= a_r' x <= upper_r` (structural columns, the engine's scaled
/// space) as the aggregation separator reads them, with the column-wise index, the row
/// activities at the LP point and the variable bounds found in two-column rows. Build it with
/// `make_aggregation_rows`.
struct aggregation_rows {
  /// x_col <= d y + e (in `vub`) or x_col >= d y + e (in `vlb`), y = x_bin integer.
  struct variable_bound {
    int bin = -1;
    double d = 0.0;
    double e = 0.0;
  };
  const int* cols = nullptr;
  const double* vals = nullptr;
  std::vector<int> begin;  ///< Row r holds entries [begin[r], begin[r + 1]).
  std::vector<double> lower, upper, activity;
  std::vector<std::vector<int>> rows_of;  ///< Rows holding each structural column.
  std::vector<std::vector<variable_bound>> vub, vlb;
  [[nodiscard]] int rows() const { return static_cast<int>(lower.size()); }
};

/// Indexes the rows for `aggregated_mir`. A row of two columns a x_j + c y_k in [lo, hi],
/// x_j continuous and y_k integer with finite integral bounds, gives x_j <= (hi - c y_k) / a
/// and x_j >= (lo - c y_k) / a for a > 0 (the two swap for a < 0): variable bounds that hold
/// at every feasible point (Marchand & Wolsey 2001, Sec. 4; Achterberg 2007, Sec. 8.2.1).
inline aggregation_rows make_aggregation_rows(const int* cols, const double* vals,
                                              std::vector<int> begin, std::vector<double> lower,
                                              std::vector<double> upper, const cut_context& ctx) {
  aggregation_rows out;
  out.cols = cols;
  out.vals = vals;
  out.begin = std::move(begin);
  out.lower = std::move(lower);
  out.upper = std::move(upper);
  const int m = out.rows();
  const auto n = static_cast<std::size_t>(ctx.n);
  out.rows_of.assign(n, {});
  out.vub.assign(n, {});
  out.vlb.assign(n, {});
  out.activity.assign(static_cast<std::size_t>(m), 0.0);
  constexpr std::size_t max_bounds = 4;  // per column and kind
  for (int r = 0; r < m; ++r) {
    const int b0 = out.begin[static_cast<std::size_t>(r)];
    const int b1 = out.begin[static_cast<std::size_t>(r) + 1];
    double act = 0.0;
    int count = 0;
    for (int q = b0; q < b1; ++q) {
      if (vals[q] == 0.0) continue;
      act += vals[q] * ctx.x[cols[q]];
      out.rows_of[static_cast<std::size_t>(cols[q])].push_back(r);
      ++count;
    }
    out.activity[static_cast<std::size_t>(r)] = act;
    if (count != 2 || b1 - b0 != 2) continue;
    for (int side = 0; side < 2; ++side) {
      const int jq = b0 + side, kq = b0 + 1 - side;
      const int j = cols[jq], k = cols[kq];
      const double a = vals[jq], c = vals[kq];
      if (ctx.is_integer(j) || !ctx.is_integer(k)) continue;
      const double ylo = ctx.lower[k], yhi = ctx.upper[k];
      if (!std::isfinite(ylo) || !std::isfinite(yhi) || ylo != std::floor(ylo) ||
          yhi != std::floor(yhi))
        continue;
      const double lo = out.lower[static_cast<std::size_t>(r)];
      const double hi = out.upper[static_cast<std::size_t>(r)];
      auto& to_upper =
          a > 0.0 ? out.vub[static_cast<std::size_t>(j)] : out.vlb[static_cast<std::size_t>(j)];
      auto& to_lower =
          a > 0.0 ? out.vlb[static_cast<std::size_t>(j)] : out.vub[static_cast<std::size_t>(j)];
      if (std::isfinite(hi) && to_upper.size() < max_bounds)
        to_upper.push_back({k, -c / a, hi / a});
      if (std::isfinite(lo) && to_lower.size() < max_bounds)
        to_lower.push_back({k, -c / a, lo / a});
    }
  }
  return out;
}

namespace mir_detail {

/// An integer column of a row in the MIR's form: x = lo + x' or x = hi - x'.
struct integer_term {
  int col;
  double a;  ///< Coefficient of x in the row.
  double lo, hi;
  bool at_upper;
};

/// A continuous x' >= 0 of the row, with coefficient g, as an affine function of the
/// structural columns: x' = col_coef x_col + bin_coef x_bin + row_sign a_row' x + constant
/// (a part is absent where its index is -1).
struct continuous_term {
  double g;
  double value;  ///< x' at the LP point.
  int col = -1;
  double col_coef = 0.0;
  int bin = -1;
  double bin_coef = 0.0;
  int row = -1;
  double row_sign = 0.0;
  double constant = 0.0;
};

/// The c-MIR heuristic of Marchand & Wolsey 2001, Sec. 3, on a row
///   sum_I a_j x_j + sum_C g_t x'_t <= beta,  x'_t >= 0 continuous,
/// which must hold at every feasible point: integer columns moved to the bound in
/// `at_upper` (integral x'_j >= 0), divisors from the integer coefficients of columns strictly
/// inside their bounds, the best halved up to three times, then integer columns complemented
/// one at a time while that helps. The cut is the MIR inequality of `mir_coefficient` (terms
/// g_t x'_t with g_t >= 0 dropped, the rest forming the continuous part s >= 0), mapped back
/// to the structural columns through the affine forms of x'. `rows` is needed for continuous
/// terms that are row slacks.
inline std::optional<cut_candidate> cmir(std::vector<integer_term>& ints,
                                         const std::vector<continuous_term>& conts, double beta,
                                         const aggregation_rows* rows, const cut_context& ctx,
                                         const cut_limits& lim, const char* separator) {
  if (!std::isfinite(beta)) return std::nullopt;
  struct evaluation {
    double efficacy = -std::numeric_limits<double>::infinity();
    double delta = 0.0;
  };
  auto substituted_rhs = [&] {
    double b = beta;
    for (const integer_term& t : ints) b -= t.a * (t.at_upper ? t.hi : t.lo);
    return b;
  };
  auto evaluate = [&](double delta) {
    const double bd = substituted_rhs() / delta;
    const double f0 = bd - std::floor(bd);
    evaluation e;
    if (f0 < 0.01 || f0 > 0.99 || !std::isfinite(bd)) return e;
    double lhs = 0.0, norm2 = 0.0;
    for (const integer_term& t : ints) {
      const double xp = t.at_upper ? t.hi - ctx.x[t.col] : ctx.x[t.col] - t.lo;
      const double pi = mir_coefficient(t.at_upper ? -t.a : t.a, true, delta, f0);
      lhs += pi * xp;
      norm2 += pi * pi;
    }
    for (const continuous_term& t : conts) {
      const double pi = mir_coefficient(t.g, false, delta, f0);
      lhs += pi * t.value;
      norm2 += pi * pi;
    }
    if (!(norm2 > 0.0)) return e;
    e.efficacy = (lhs - std::floor(bd)) / std::sqrt(norm2);
    e.delta = delta;
    return e;
  };
  std::vector<double> divisors;
  for (const integer_term& t : ints) {
    if (t.lo == t.hi) continue;
    const double xj = ctx.x[t.col];
    if (xj - t.lo <= 1e-6 || t.hi - xj <= 1e-6) continue;
    const double d = std::abs(t.a);
    if (std::find(divisors.begin(), divisors.end(), d) == divisors.end()) divisors.push_back(d);
    if (divisors.size() >= 8) break;
  }
  if (divisors.empty()) return std::nullopt;
  evaluation best;
  for (double d : divisors) {
    const evaluation e = evaluate(d);
    if (e.efficacy > best.efficacy) best = e;
  }
  if (!(best.delta > 0.0)) return std::nullopt;
  for (int halvings = 0; halvings < 3; ++halvings) {
    const evaluation e = evaluate(best.delta / 2.0);
    if (!(e.efficacy > best.efficacy)) break;
    best = e;
  }
  // Complement integer columns one at a time, closest to the middle of their range first.
  std::vector<std::size_t> flips;
  for (std::size_t k = 0; k < ints.size(); ++k) {
    const integer_term& t = ints[k];
    if (std::isfinite(t.lo) && std::isfinite(t.hi) && t.lo != t.hi) flips.push_back(k);
  }
  std::sort(flips.begin(), flips.end(), [&](std::size_t p, std::size_t q) {
    const double mp = std::abs(ctx.x[ints[p].col] - 0.5 * (ints[p].lo + ints[p].hi));
    const double mq = std::abs(ctx.x[ints[q].col] - 0.5 * (ints[q].lo + ints[q].hi));
    if (mp != mq) return mp < mq;
    return ints[p].col < ints[q].col;
  });
  if (flips.size() > 8) flips.resize(8);
  for (std::size_t k : flips) {
    ints[k].at_upper = !ints[k].at_upper;
    const evaluation e = evaluate(best.delta);
    if (e.efficacy > best.efficacy)
      best = e;
    else
      ints[k].at_upper = !ints[k].at_upper;
  }
  if (!(best.efficacy > lim.min_efficacy)) return std::nullopt;
  // The cut sum pi_t x'_t <= floor(beta' / delta) with each x' = e' x + c replaced, i.e.
  // coef += pi e and rhs -= pi c.
  const double delta = best.delta;
  const double bd = substituted_rhs() / delta;
  const double f0 = bd - std::floor(bd);
  Eigen::VectorXd coef = Eigen::VectorXd::Zero(ctx.n);
  double rhs = std::floor(bd);
  for (const integer_term& t : ints) {
    const double pi = mir_coefficient(t.at_upper ? -t.a : t.a, true, delta, f0);
    if (pi == 0.0) continue;
    const double sigma = t.at_upper ? -1.0 : 1.0;  // x' = sigma (x - bound)
    coef[t.col] += pi * sigma;
    rhs += pi * sigma * (t.at_upper ? t.hi : t.lo);
  }
  for (const continuous_term& t : conts) {
    const double pi = mir_coefficient(t.g, false, delta, f0);
    if (pi == 0.0) continue;
    if (t.col >= 0) coef[t.col] += pi * t.col_coef;
    if (t.bin >= 0) coef[t.bin] += pi * t.bin_coef;
    if (t.row >= 0) {
      if (rows == nullptr) return std::nullopt;
      const int b1 = rows->begin[static_cast<std::size_t>(t.row) + 1];
      for (int q = rows->begin[static_cast<std::size_t>(t.row)]; q < b1; ++q)
        coef[rows->cols[q]] += pi * t.row_sign * rows->vals[q];
    }
    rhs -= pi * t.constant;
  }
  return finish_cut(-coef, -rhs, ctx, lim, separator);
}

}  // namespace mir_detail

/// Complemented MIR cut of one row `a'x <= b` (see the file comment). Each column is moved to
/// a bound: x_j = l_j + x'_j or x_j = u_j - x'_j with x'_j >= 0, integral for integer
/// columns (their bounds are integers). Continuous terms with a positive coefficient are
/// dropped (x' >= 0), which leaves sum_I g_j x'_j - s <= beta, s >= 0 the continuous rest.
/// For a divisor delta > 0 with f0 = frac(beta / delta) in (0, 1), the MIR inequality
///   sum_I F(g_j / delta) x'_j - s / (delta (1 - f0)) <= floor(beta / delta),
///   F(d) = floor(d) + max(0, frac(d) - f0) / (1 - f0),
/// holds for every such point (Marchand et al. 2002, Sec. 3.3).
inline std::optional<cut_candidate> complemented_mir(const cut_row& row, const cut_context& ctx,
                                                     const cut_limits& lim) {
  std::vector<mir_detail::integer_term> ints;
  std::vector<mir_detail::continuous_term> conts;
  double beta = row.rhs;
  bool any_integer = false;
  for (int q = 0; q < row.count; ++q) {
    const int j = row.cols[q];
    const double a = row.vals[q];
    if (a == 0.0) continue;
    const double lo = ctx.lower[j], hi = ctx.upper[j];
    const bool integral = ctx.is_integer(j);
    const bool lo_ok = std::isfinite(lo), hi_ok = std::isfinite(hi);
    if (!lo_ok && !hi_ok) return std::nullopt;
    if (integral && ((lo_ok && lo != std::floor(lo)) || (hi_ok && hi != std::floor(hi))))
      return std::nullopt;
    bool at_upper;
    if (lo_ok && hi_ok)
      at_upper = ctx.x[j] - lo > hi - ctx.x[j];
    else
      at_upper = hi_ok;
    if (lo == hi) at_upper = false;
    if (integral) {
      ints.push_back({j, a, lo, hi, at_upper});
      any_integer = any_integer || lo != hi;
    } else {
      // x = hi - x' (a x = a hi - a x') or x = lo + x' (a x = a lo + a x').
      mir_detail::continuous_term t{at_upper ? -a : a, at_upper ? hi - ctx.x[j] : ctx.x[j] - lo};
      t.col = j;
      t.col_coef = at_upper ? -1.0 : 1.0;
      t.constant = at_upper ? hi : -lo;
      beta -= a * (at_upper ? hi : lo);
      conts.push_back(t);
    }
  }
  if (!any_integer || !std::isfinite(row.rhs)) return std::nullopt;
  return mir_detail::cmir(ints, conts, beta, nullptr, ctx, lim, "mir");
}

/// Aggregated c-MIR cut from the row `start` (its `<= upper` side, or its `>= lower` side
/// negated), after Marchand & Wolsey 2001, Sec. 4 (aggregation and bound substitution) and
/// Achterberg 2007, Sec. 8.2 (variable bounds). The current aggregated row is an equality
///   sum_j alpha_j x_j + sum_r gamma_r s_r = beta
/// over the structural columns and the slacks s_r >= 0 of the inequality rows used (row r on
/// its upper side is a_r x + s_r = upper_r, on its lower side a_r x - s_r = lower_r, so
/// s_r = sigma_r (b_r - a_r x) with sigma_r = +1 / -1; equality rows have no slack). Any
/// multiple of such an equality holds at every feasible point, and so does a sum of them.
/// At each step the row, relaxed to `<=`, gets the c-MIR heuristic (`mir_detail::cmir`) with
/// every continuous column substituted by its closest bound: a simple bound or a variable
/// bound x_j <= d y + e (x_j = d y + e - x') or x_j >= d y + e (x_j = d y + e + x'), which
/// moves alpha_j d onto the integer y (Achterberg 2007, Sec. 8.2.1); a slack enters as a
/// continuous x' = s_r >= 0. Without a violated cut, the continuous column farthest from its
/// bounds is eliminated by adding the multiple -alpha_j / a_rj of an unused row r holding it
/// (the row of least slack at the LP point), at most `max_aggregations` times. With
/// `skip_plain_start`, the start row alone is tried only if a variable bound was substituted
/// (otherwise its cut is `complemented_mir`'s, which the caller already has).
inline std::optional<cut_candidate> aggregated_mir(const aggregation_rows& rows, int start,
                                                   bool upper_side, const cut_context& ctx,
                                                   const cut_limits& lim,
                                                   std::size_t max_aggregations,
                                                   bool skip_plain_start = false) {
  using variable_bound = aggregation_rows::variable_bound;
  const int n = ctx.n;
  Eigen::VectorXd alpha = Eigen::VectorXd::Zero(n);
  double beta = 0.0;
  struct slack {
    int row;
    double sigma;  ///< s = sigma (b - a_r x)
    double b;
    double gamma;  ///< Coefficient of s in the aggregated row.
  };
  std::vector<slack> slacks;
  std::vector<int> used;
  auto add_row = [&](int r, double lambda, bool upper) {
    const auto ru = static_cast<std::size_t>(r);
    const double b = upper ? rows.upper[ru] : rows.lower[ru];
    for (int q = rows.begin[ru]; q < rows.begin[ru + 1]; ++q)
      alpha[rows.cols[q]] += lambda * rows.vals[q];
    beta += lambda * b;
    if (rows.lower[ru] != rows.upper[ru]) {
      const double sigma = upper ? 1.0 : -1.0;
      slacks.push_back({r, sigma, b, lambda * sigma});
    }
    used.push_back(r);
  };
  {
    const auto su = static_cast<std::size_t>(start);
    const double b = upper_side ? rows.upper[su] : rows.lower[su];
    if (!std::isfinite(b)) return std::nullopt;
    // The `>=` side times -1: -a x + s = -lower, so s enters with +1 as on the `<=` side.
    add_row(start, upper_side ? 1.0 : -1.0, upper_side);
  }
  // The closest bound of a continuous column at the LP point: kind 0 lower, 1 upper, 2 a
  // variable lower, 3 a variable upper bound (index vb); variable bounds win ties.
  struct choice {
    int kind = -1;
    std::size_t vb = 0;
    double distance = std::numeric_limits<double>::infinity();
  };
  auto closest_bound = [&](int j) {
    const auto ju = static_cast<std::size_t>(j);
    const double xj = ctx.x[j];
    choice c;
    for (std::size_t k = 0; k < rows.vlb[ju].size(); ++k) {
      const variable_bound& v = rows.vlb[ju][k];
      const double dist = std::max(0.0, xj - (v.d * ctx.x[v.bin] + v.e));
      if (dist < c.distance) c = {2, k, dist};
    }
    for (std::size_t k = 0; k < rows.vub[ju].size(); ++k) {
      const variable_bound& v = rows.vub[ju][k];
      const double dist = std::max(0.0, v.d * ctx.x[v.bin] + v.e - xj);
      if (dist < c.distance) c = {3, k, dist};
    }
    const double tie = 1e-9;
    if (std::isfinite(ctx.lower[j]) && std::max(0.0, xj - ctx.lower[j]) + tie < c.distance)
      c = {0, 0, std::max(0.0, xj - ctx.lower[j])};
    if (std::isfinite(ctx.upper[j]) && std::max(0.0, ctx.upper[j] - xj) + tie < c.distance)
      c = {1, 0, std::max(0.0, ctx.upper[j] - xj)};
    return c;
  };
  Eigen::VectorXd int_coef(n);
  std::vector<mir_detail::integer_term> ints;
  std::vector<mir_detail::continuous_term> conts;
  auto try_cut = [&](bool need_variable_bound) -> std::optional<cut_candidate> {
    ints.clear();
    conts.clear();
    int_coef.setZero();
    double b = beta;
    for (int j = 0; j < n; ++j) {
      const double a = alpha[j];
      if (a == 0.0) continue;
      if (ctx.is_integer(j)) {
        int_coef[j] += a;
        continue;
      }
      const double lo = ctx.lower[j], hi = ctx.upper[j];
      if (lo == hi) {
        b -= a * lo;
        continue;
      }
      const choice c = closest_bound(j);
      mir_detail::continuous_term t{0.0, c.distance};
      t.col = j;
      switch (c.kind) {
        case 0:  // x = lo + x'
          t.g = a;
          t.col_coef = 1.0;
          t.constant = -lo;
          b -= a * lo;
          break;
        case 1:  // x = hi - x'
          t.g = -a;
          t.col_coef = -1.0;
          t.constant = hi;
          b -= a * hi;
          break;
        case 2: {  // x = d y + e + x'
          const variable_bound& v = rows.vlb[static_cast<std::size_t>(j)][c.vb];
          t.g = a;
          t.col_coef = 1.0;
          t.bin = v.bin;
          t.bin_coef = -v.d;
          t.constant = -v.e;
          int_coef[v.bin] += a * v.d;
          b -= a * v.e;
          break;
        }
        case 3: {  // x = d y + e - x'
          const variable_bound& v = rows.vub[static_cast<std::size_t>(j)][c.vb];
          t.g = -a;
          t.col_coef = -1.0;
          t.bin = v.bin;
          t.bin_coef = v.d;
          t.constant = v.e;
          int_coef[v.bin] += a * v.d;
          b -= a * v.e;
          break;
        }
        default:
          return std::nullopt;  // no finite bound: not yet eliminated
      }
      if (c.kind >= 2) need_variable_bound = false;
      conts.push_back(t);
    }
    for (const slack& s : slacks) {
      // s = sigma (b_r - a_r x) = -sigma a_r x + sigma b_r.
      const double act = rows.activity[static_cast<std::size_t>(s.row)];
      mir_detail::continuous_term t{s.gamma, std::max(0.0, s.sigma * (s.b - act))};
      t.row = s.row;
      t.row_sign = -s.sigma;
      t.constant = s.sigma * s.b;
      conts.push_back(t);
    }
    bool any_integer = false;
    for (int j = 0; j < n; ++j) {
      const double a = int_coef[j];
      if (a == 0.0) continue;
      const double lo = ctx.lower[j], hi = ctx.upper[j];
      const bool lo_ok = std::isfinite(lo), hi_ok = std::isfinite(hi);
      if (!lo_ok && !hi_ok) return std::nullopt;
      if ((lo_ok && lo != std::floor(lo)) || (hi_ok && hi != std::floor(hi))) return std::nullopt;
      if (lo == hi) {
        b -= a * lo;
        continue;
      }
      const bool at_upper = lo_ok && hi_ok ? ctx.x[j] - lo > hi - ctx.x[j] : hi_ok;
      ints.push_back({j, a, lo, hi, at_upper});
      any_integer = true;
    }
    if (!any_integer || need_variable_bound) return std::nullopt;
    return mir_detail::cmir(ints, conts, b, &rows, ctx, lim, "aggregated_mir");
  };
  for (std::size_t step = 0;; ++step) {
    if (auto cut = try_cut(step == 0 && skip_plain_start)) return cut;
    if (step >= max_aggregations) return std::nullopt;
    // The continuous columns of the row by decreasing distance from their closest bound.
    std::vector<std::pair<double, int>> candidates;
    for (int j = 0; j < n; ++j) {
      if (alpha[j] == 0.0 || ctx.is_integer(j) || ctx.lower[j] == ctx.upper[j]) continue;
      const double dist = closest_bound(j).distance;
      if (dist > 1e-6) candidates.emplace_back(dist, j);
    }
    std::sort(candidates.begin(), candidates.end(), [](const auto& p, const auto& q) {
      if (p.first != q.first) return p.first > q.first;
      return p.second < q.second;
    });
    int pick_row = -1, pick_col = -1;
    bool pick_upper = true;
    double pick_coef = 0.0;
    for (const auto& cand : candidates) {
      const int j = cand.second;
      double best_slack = std::numeric_limits<double>::infinity();
      std::size_t best_size = 0;
      for (int r : rows.rows_of[static_cast<std::size_t>(j)]) {
        if (std::find(used.begin(), used.end(), r) != used.end()) continue;
        const auto ru = static_cast<std::size_t>(r);
        double arj = 0.0, amax = 0.0;
        for (int q = rows.begin[ru]; q < rows.begin[ru + 1]; ++q) {
          if (rows.cols[q] == j) arj += rows.vals[q];
          amax = std::max(amax, std::abs(rows.vals[q]));
        }
        if (!(std::abs(arj) > 1e-6 * amax)) continue;  // no wild multipliers
        const double act = rows.activity[ru];
        const double up = std::isfinite(rows.upper[ru]) ? std::max(0.0, rows.upper[ru] - act)
                                                        : std::numeric_limits<double>::infinity();
        const double down = std::isfinite(rows.lower[ru]) ? std::max(0.0, act - rows.lower[ru])
                                                          : std::numeric_limits<double>::infinity();
        const double sl = std::min(up, down);
        if (!std::isfinite(sl)) continue;
        const std::size_t size = static_cast<std::size_t>(rows.begin[ru + 1] - rows.begin[ru]);
        if (sl < best_slack || (sl == best_slack && size < best_size)) {
          best_slack = sl;
          best_size = size;
          pick_row = r;
          pick_upper = up <= down;
          pick_coef = arj;
        }
      }
      if (pick_row >= 0) {
        pick_col = j;
        break;
      }
    }
    if (pick_row < 0) return std::nullopt;
    add_row(pick_row, -alpha[pick_col] / pick_coef, pick_upper);
    // alpha_j is now zero up to rounding. The row is relaxed to `<=` from here on (adding
    // multiples of equalities keeps it valid): a remainder rho x_j is dropped with
    // rho x_j >= rho l_j for rho > 0 (rho u_j for rho < 0), or, where that bound is
    // infinite, ignored (a few ulps, far below `finish_cut`'s safety margin).
    const double rest = alpha[pick_col];
    const double bound = rest > 0.0 ? ctx.lower[pick_col] : ctx.upper[pick_col];
    if (rest != 0.0 && std::isfinite(bound)) beta -= rest * bound;
    alpha[pick_col] = 0.0;
  }
}

}  // namespace hulk::milp::detail
