#pragma once
/// @file
/// Cut separators of branch and bound's root cut loop (branch_and_bound.hpp, `add_root_cuts`)
/// and the filter every cut passes before the loop's selection. A separator reads one row
/// `a'x <= b` of the (scaled) model, the column bounds and the LP point, and returns a cut
/// `coef' x >= rhs` over the structural columns that the point violates, or nothing.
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
  struct term {
    int col;
    double a;  ///< Row coefficient.
    bool integral;
    double lo, hi;  ///< Bounds (finite where used).
    bool at_upper;  ///< x = hi - x' (else x = lo + x')
  };
  std::vector<term> terms;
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
    terms.push_back({j, a, integral, lo, hi, at_upper});
    any_integer = any_integer || (integral && lo != hi);
  }
  if (!any_integer || !std::isfinite(row.rhs)) return std::nullopt;
  // The substituted row at one choice of bounds; evaluates the MIR cut for a divisor.
  struct evaluation {
    double efficacy = -std::numeric_limits<double>::infinity();
    double delta = 0.0;
  };
  auto evaluate = [&](double delta) {
    double beta = row.rhs;
    for (const term& t : terms) beta -= t.a * (t.at_upper ? t.hi : t.lo);
    const double bd = beta / delta;
    const double f0 = bd - std::floor(bd);
    evaluation e;
    if (f0 < 0.01 || f0 > 0.99 || !std::isfinite(bd)) return e;
    double lhs = 0.0, norm2 = 0.0;
    for (const term& t : terms) {
      const double g = t.at_upper ? -t.a : t.a;
      const double xp = t.at_upper ? t.hi - ctx.x[t.col] : ctx.x[t.col] - t.lo;
      double pi;
      if (t.integral) {
        const double d = g / delta;
        const double fd = d - std::floor(d);
        pi = std::floor(d) + std::max(0.0, fd - f0) / (1.0 - f0);
      } else {
        if (g >= 0.0) continue;
        pi = g / (delta * (1.0 - f0));
      }
      lhs += pi * xp;
      norm2 += pi * pi;
    }
    if (!(norm2 > 0.0)) return e;
    e.efficacy = (lhs - std::floor(bd)) / std::sqrt(norm2);
    e.delta = delta;
    return e;
  };
  std::vector<double> divisors;
  for (const term& t : terms) {
    if (!t.integral || t.lo == t.hi) continue;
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
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const term& t = terms[k];
    if (t.integral && std::isfinite(t.lo) && std::isfinite(t.hi) && t.lo != t.hi)
      flips.push_back(k);
  }
  std::sort(flips.begin(), flips.end(), [&](std::size_t p, std::size_t q) {
    const double mp = std::abs(ctx.x[terms[p].col] - 0.5 * (terms[p].lo + terms[p].hi));
    const double mq = std::abs(ctx.x[terms[q].col] - 0.5 * (terms[q].lo + terms[q].hi));
    if (mp != mq) return mp < mq;
    return terms[p].col < terms[q].col;
  });
  if (flips.size() > 8) flips.resize(8);
  for (std::size_t k : flips) {
    terms[k].at_upper = !terms[k].at_upper;
    const evaluation e = evaluate(best.delta);
    if (e.efficacy > best.efficacy)
      best = e;
    else
      terms[k].at_upper = !terms[k].at_upper;
  }
  if (!(best.efficacy > lim.min_efficacy)) return std::nullopt;
  // The cut in the <= form over x': each term pi * sigma (x - bound), sigma = +1 at the
  // lower bound, -1 at the upper.
  const double delta = best.delta;
  double beta = row.rhs;
  for (const term& t : terms) beta -= t.a * (t.at_upper ? t.hi : t.lo);
  const double bd = beta / delta;
  const double f0 = bd - std::floor(bd);
  Eigen::VectorXd coef = Eigen::VectorXd::Zero(ctx.n);
  double rhs = std::floor(bd);
  for (const term& t : terms) {
    const double g = t.at_upper ? -t.a : t.a;
    double pi;
    if (t.integral) {
      const double d = g / delta;
      const double fd = d - std::floor(d);
      pi = std::floor(d) + std::max(0.0, fd - f0) / (1.0 - f0);
    } else {
      if (g >= 0.0) continue;
      pi = g / (delta * (1.0 - f0));
    }
    if (pi == 0.0) continue;
    const double sigma = t.at_upper ? -1.0 : 1.0;
    const double bound = t.at_upper ? t.hi : t.lo;
    coef[t.col] += pi * sigma;
    rhs += pi * sigma * bound;
  }
  return finish_cut(-coef, -rhs, ctx, lim, "mir");
}

}  // namespace hulk::milp::detail
