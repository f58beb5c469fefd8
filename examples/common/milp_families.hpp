#pragma once
// The seeded MILP instance families of milp_generate (dense LPs, 0-1 knapsacks,
// multi-dimensional knapsacks, set covers, min-max robot-to-subteam assignments), shared with
// bench_milp's side-by-side backend benchmarks. The same seed gives the same models on every
// platform: random numbers come from std::mt19937_64 through our own (portable) conversions,
// never from std::uniform_*_distribution.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/units.hpp"
#include "hulk/milp/builder.hpp"
#include "hulk/milp/model.hpp"

namespace milp_families {

using hulk::infinity;
using hulk::milp::model;
using hulk::milp::model_builder;
using hulk::milp::objective_sense;
using hulk::milp::term;

/// Portable random numbers on top of mt19937_64 (whose output the standard fixes).
class random_source {
 public:
  explicit random_source(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
  /// Uniform integer in [lo, hi].
  long integer(long lo, long hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<long>(engine_() % span);
  }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 engine_;
};

/// Rounds to `digits` decimals so that files stay short and readable.
inline double round_to(double v, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(v * scale) / scale;
}

inline std::string numbered(std::string_view prefix, std::size_t k) {
  std::string s(prefix);
  s += std::to_string(k);
  return s;
}

/// A dense LP, feasible and bounded by construction.
inline model dense_lp(std::size_t rows, std::size_t cols, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("dense_lp", objective_sense::minimize);
  std::vector<double> x0(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    // A fifth of the columns may go negative; all are boxed, so the LP is bounded.
    const bool signed_col = rnd.chance(0.2);
    const double lo = signed_col ? -20.0 : 0.0, up = 20.0;
    x0[j] = round_to(rnd.uniform(signed_col ? -10.0 : 0.5, 10.0), 1);
    b.add_variable({.lower = lo,
                    .upper = up,
                    .cost = round_to(rnd.uniform(-10, 10), 2),
                    .integer = false,
                    .name = numbered("x", j)});
  }
  std::vector<term> terms(cols);
  for (std::size_t i = 0; i < rows; ++i) {
    double activity = 0.0;
    for (std::size_t j = 0; j < cols; ++j) {
      terms[j] = {j, round_to(rnd.uniform(-10, 10), 2)};
      activity += terms[j].coefficient * x0[j];
    }
    const double kind = rnd.uniform(0, 1);
    double lo = -infinity, up = infinity;
    if (kind < 0.4) {
      up = round_to(activity + rnd.uniform(0.5, 20), 2);
    } else if (kind < 0.8) {
      lo = round_to(activity - rnd.uniform(0.5, 20), 2);
    } else if (kind < 0.9) {
      lo = round_to(activity - rnd.uniform(0.5, 20), 2);
      up = round_to(activity + rnd.uniform(0.5, 20), 2);
    } else {
      lo = up = activity;  // x0 satisfies it up to rounding in the last bit.
    }
    b.add_row(lo, terms, up, numbered("r", i));
  }
  return b.build();
}

/// A 0-1 knapsack: maximize value within half the total weight.
inline model knapsack(std::size_t items, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("knapsack", objective_sense::maximize);
  std::vector<term> weight(items);
  double total = 0.0;
  for (std::size_t j = 0; j < items; ++j) {
    const double w = static_cast<double>(rnd.integer(10, 100));
    const double v = std::max(1.0, w + static_cast<double>(rnd.integer(-10, 10)));
    b.add_variable(
        {.lower = 0, .upper = 1, .cost = v, .integer = true, .name = numbered("item", j)});
    weight[j] = {j, w};
    total += w;
  }
  b.add_row(-infinity, weight, std::floor(total / 2), "capacity");
  return b.build();
}

/// A multi-dimensional 0-1 knapsack with uncorrelated weights and values.
inline model multi_knapsack(std::size_t dims, std::size_t items, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("multi_knapsack", objective_sense::maximize);
  for (std::size_t j = 0; j < items; ++j)
    b.add_variable({.lower = 0,
                    .upper = 1,
                    .cost = static_cast<double>(rnd.integer(1, 100)),
                    .integer = true,
                    .name = numbered("item", j)});
  std::vector<term> weight(items);
  for (std::size_t i = 0; i < dims; ++i) {
    double total = 0.0;
    for (std::size_t j = 0; j < items; ++j) {
      weight[j] = {j, static_cast<double>(rnd.integer(1, 100))};
      total += weight[j].coefficient;
    }
    b.add_row(-infinity, weight, std::floor(total / 2), numbered("capacity", i));
  }
  return b.build();
}

/// A weighted set cover: every element (row) covered by at least one chosen set (column).
inline model set_cover(std::size_t elements, std::size_t sets, double density, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("set_cover", objective_sense::minimize);
  for (std::size_t j = 0; j < sets; ++j)
    b.add_variable({.lower = 0,
                    .upper = 1,
                    .cost = static_cast<double>(rnd.integer(1, 100)),
                    .integer = true,
                    .name = numbered("set", j)});
  for (std::size_t i = 0; i < elements; ++i) {
    std::vector<term> covering;
    for (std::size_t j = 0; j < sets; ++j)
      if (rnd.chance(density)) covering.push_back({j, 1.0});
    while (covering.size() < 2) {
      const auto j = static_cast<std::size_t>(rnd.integer(0, static_cast<long>(sets) - 1));
      if (std::none_of(covering.begin(), covering.end(),
                       [&](const term& t) { return t.column == j; }))
        covering.push_back({j, 1.0});
    }
    b.add_row(1, covering, infinity, numbered("elem", i));
  }
  return b.build();
}

/// Min-max subteam formation: robots with capabilities, subteams with per-capability
/// lower bounds (from a random feasible assignment, so the instance is feasible), start
/// times t_ik = availability + distance / speed.
inline model team_assignment(std::size_t robots, std::size_t teams, std::size_t capabilities,
                      std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("team_assignment", objective_sense::minimize);
  const std::size_t makespan =
      b.add_variable({.lower = 0, .upper = infinity, .cost = 1, .integer = false, .name = "T"});
  std::vector<std::vector<double>> cap(robots, std::vector<double>(capabilities));
  std::vector<double> x(robots), y(robots), speed(robots), ready(robots);
  for (std::size_t i = 0; i < robots; ++i) {
    for (auto& c : cap[i]) c = static_cast<double>(rnd.integer(0, 2));
    x[i] = rnd.uniform(0, 100);
    y[i] = rnd.uniform(0, 100);
    speed[i] = rnd.uniform(0.5, 2.0);
    ready[i] = rnd.uniform(0, 20);
  }
  std::vector<double> tx(teams), ty(teams);
  for (std::size_t k = 0; k < teams; ++k) {
    tx[k] = rnd.uniform(0, 100);
    ty[k] = rnd.uniform(0, 100);
  }
  // A witness assignment fixes what each subteam can be asked for.
  std::vector<std::vector<double>> achieved(teams, std::vector<double>(capabilities, 0.0));
  for (std::size_t i = 0; i < robots; ++i) {
    if (!rnd.chance(0.85)) continue;
    const auto k = static_cast<std::size_t>(rnd.integer(0, static_cast<long>(teams) - 1));
    for (std::size_t c = 0; c < capabilities; ++c) achieved[k][c] += cap[i][c];
  }
  std::vector<std::vector<std::size_t>> var(robots, std::vector<std::size_t>(teams));
  for (std::size_t i = 0; i < robots; ++i)
    for (std::size_t k = 0; k < teams; ++k)
      var[i][k] = b.add_variable({.lower = 0,
                                  .upper = 1,
                                  .cost = 0,
                                  .integer = true,
                                  .name = "b_" + std::to_string(i) + "_" + std::to_string(k)});
  for (std::size_t i = 0; i < robots; ++i)
    for (std::size_t k = 0; k < teams; ++k) {
      const double t = round_to(ready[i] + std::hypot(x[i] - tx[k], y[i] - ty[k]) / speed[i], 1);
      b.add_row(0, {{makespan, 1.0}, {var[i][k], -t}}, infinity,
                "time_" + std::to_string(i) + "_" + std::to_string(k));
    }
  for (std::size_t i = 0; i < robots; ++i) {
    std::vector<term> one;
    for (std::size_t k = 0; k < teams; ++k) one.push_back({var[i][k], 1.0});
    b.add_row(-infinity, one, 1, numbered("one_", i));
  }
  for (std::size_t k = 0; k < teams; ++k)
    for (std::size_t c = 0; c < capabilities; ++c) {
      const double need = std::floor(0.6 * achieved[k][c]);
      if (need <= 0) continue;
      std::vector<term> supply;
      for (std::size_t i = 0; i < robots; ++i)
        if (cap[i][c] > 0) supply.push_back({var[i][k], cap[i][c]});
      b.add_row(need, supply, infinity, "need_" + std::to_string(k) + "_" + std::to_string(c));
    }
  return b.build();
}

}  // namespace milp_families
