#pragma once
// The seeded instance families of examples/milp_generate (dense LPs, 0-1 knapsacks,
// multi-dimensional knapsacks, set covers, min-max robot-to-subteam assignments), for the
// side-by-side backend benchmarks. Same construction as the generator, without names and
// without the rounding to short decimals; random numbers from std::mt19937_64 through
// portable conversions (never std::uniform_*_distribution).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <hulk/core/units.hpp>
#include <hulk/milp/builder.hpp>
#include <hulk/milp/model.hpp>

namespace hulk_bench {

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

inline double round_to(double v, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(v * scale) / scale;
}

using hulk::infinity;
using hulk::milp::model;
using hulk::milp::model_builder;
using hulk::milp::objective_sense;
using hulk::milp::term;

inline model family_lp(std::size_t rows, std::size_t cols, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("dense_lp");
  std::vector<double> x0(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    const bool signed_col = rnd.chance(0.2);
    x0[j] = round_to(rnd.uniform(signed_col ? -10.0 : 0.5, 10.0), 1);
    b.add_variable({.lower = signed_col ? -20.0 : 0.0,
                    .upper = 20.0,
                    .cost = round_to(rnd.uniform(-10, 10), 2)});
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
      lo = up = activity;
    }
    b.add_row(lo, terms, up);
  }
  return b.build();
}

inline model family_knapsack(std::size_t items, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("knapsack", objective_sense::maximize);
  std::vector<term> weight;
  double total = 0.0;
  for (std::size_t j = 0; j < items; ++j) {
    const double w = static_cast<double>(rnd.integer(10, 100));
    const double v = std::max(1.0, w + static_cast<double>(rnd.integer(-10, 10)));
    weight.push_back({b.add_variable({.lower = 0, .upper = 1, .cost = v, .integer = true}), w});
    total += w;
  }
  b.add_row(-infinity, weight, std::floor(total / 2));
  return b.build();
}

inline model family_mknapsack(std::size_t dims, std::size_t items, std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("multi_knapsack", objective_sense::maximize);
  for (std::size_t j = 0; j < items; ++j)
    b.add_variable({.lower = 0,
                    .upper = 1,
                    .cost = static_cast<double>(rnd.integer(1, 100)),
                    .integer = true});
  std::vector<term> weight(items);
  for (std::size_t i = 0; i < dims; ++i) {
    double total = 0.0;
    for (std::size_t j = 0; j < items; ++j) {
      weight[j] = {j, static_cast<double>(rnd.integer(1, 100))};
      total += weight[j].coefficient;
    }
    b.add_row(-infinity, weight, std::floor(total / 2));
  }
  return b.build();
}

inline model family_setcover(std::size_t elements, std::size_t sets, double density,
                             std::uint64_t seed) {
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

/// Min-max subteam formation (the HULK paper's eq. (8) start times), feasible by
/// construction: see examples/milp_generate.
inline model family_assign(std::size_t robots, std::size_t teams, std::size_t capabilities,
                           std::uint64_t seed) {
  random_source rnd(seed);
  model_builder b("team_assignment");
  const std::size_t makespan = b.add_variable({.lower = 0, .upper = infinity, .cost = 1});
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
  std::vector<std::vector<double>> achieved(teams, std::vector<double>(capabilities, 0.0));
  for (std::size_t i = 0; i < robots; ++i) {
    if (!rnd.chance(0.85)) continue;
    const auto k = static_cast<std::size_t>(rnd.integer(0, static_cast<long>(teams) - 1));
    for (std::size_t c = 0; c < capabilities; ++c) achieved[k][c] += cap[i][c];
  }
  std::vector<std::vector<std::size_t>> var(robots, std::vector<std::size_t>(teams));
  for (std::size_t i = 0; i < robots; ++i)
    for (std::size_t k = 0; k < teams; ++k)
      var[i][k] = b.add_variable({.lower = 0, .upper = 1, .cost = 0, .integer = true});
  for (std::size_t i = 0; i < robots; ++i)
    for (std::size_t k = 0; k < teams; ++k) {
      const double t = round_to(ready[i] + std::hypot(x[i] - tx[k], y[i] - ty[k]) / speed[i], 1);
      b.add_row(0, {{makespan, 1.0}, {var[i][k], -t}}, infinity);
    }
  for (std::size_t i = 0; i < robots; ++i) {
    std::vector<term> one;
    for (std::size_t k = 0; k < teams; ++k) one.push_back({var[i][k], 1.0});
    b.add_row(-infinity, one, 1);
  }
  for (std::size_t k = 0; k < teams; ++k)
    for (std::size_t c = 0; c < capabilities; ++c) {
      const double need = std::floor(0.6 * achieved[k][c]);
      if (need <= 0) continue;
      std::vector<term> supply;
      for (std::size_t i = 0; i < robots; ++i)
        if (cap[i][c] > 0) supply.push_back({var[i][k], cap[i][c]});
      b.add_row(need, supply, infinity);
    }
  return b.build();
}

}  // namespace hulk_bench
