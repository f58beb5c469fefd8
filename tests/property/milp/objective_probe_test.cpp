// Objective probing at the root (branch_and_bound.hpp, `probe_objective`): the largest cap
// U on the objective at which bound propagation fails is a lower bound on the optimum. On
// min-max assignments a cap T <= U fixes every b_ik with t_ik > U to 0, so the root bound
// must reach each team's capability threshold (the smallest time at which the team's
// capable robots, alone, meet its need), and must never pass the optimum found by
// enumeration. Without the probe (and before the propagation could bound a column that is
// unbounded on that side, such as T) the root bound is the LP's, far below.
#include <gtest/gtest.h>

#include <hulk/milp.hpp>

#include "minmax_instances.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace objective_probe_test {

using namespace hulk::milp;
using minmax_instances::build;
using minmax_instances::enumerate;
using minmax_instances::instance;
using minmax_instances::random_instance;

struct root_bound {
  double value = std::numeric_limits<double>::quiet_NaN();
  void on_node(const node_event& e) {
    if (std::isnan(value) && e.depth == 0) value = e.bound;
  }
};

// max over teams of the smallest t at which the capable robots with t_ik <= t meet the
// need (each robot counted for every team: a weaker bound than the model's).
double capability_threshold(const instance& in) {
  double worst = 0.0;
  for (int k = 0; k < in.teams; ++k) {
    std::vector<std::pair<double, int>> capable;
    for (int i = 0; i < in.robots; ++i)
      if (in.cap[i] > 0) capable.emplace_back(in.time[i][k], in.cap[i]);
    if (capable.empty() || in.need[k] <= 0) continue;  // no row (see `build`)
    std::sort(capable.begin(), capable.end());
    double supply = 0.0, at = hulk::infinity;
    for (const auto& [t, c] : capable) {
      supply += c;
      if (supply >= in.need[k] - 1e-9) {
        at = t;
        break;
      }
    }
    worst = std::max(worst, at);
  }
  return worst;
}

struct outcome {
  solve_result result;
  double root = 0.0;
};

outcome solve_with(const instance& in, std::size_t probe_steps) {
  milp_options o;
  o.cuts = false;  // the root event then carries the probed bound itself
  o.heuristics = false;
  o.objective_probe_steps = probe_steps;
  root_bound obs;
  outcome out;
  out.result = solve(build(in), o, hulk::never_stop{}, obs);
  out.root = obs.value;
  return out;
}

int cases(int n) { return std::max(1, n / HULK_TEST_CASE_DIVISOR); }

// Solves `in` with the probe on and checks the status and optimum against `truth`
// (enumeration); returns whether the instance is feasible (and so worth more checks).
bool probed_matches_enumeration(const instance& in, double truth, int c, outcome& probed) {
  probed = solve_with(in, milp_options{}.objective_probe_steps);
  if (!std::isfinite(truth)) {
    EXPECT_EQ(probed.result.status, hulk::status::infeasible) << "case " << c;
    return false;
  }
  EXPECT_EQ(probed.result.status, hulk::status::optimal) << "case " << c;
  EXPECT_NEAR(probed.result.objective, truth, 1e-6 * (1.0 + truth)) << "case " << c;
  return probed.result.status == hulk::status::optimal;
}

TEST(MilpObjectiveProbe, RootBoundReachesTheCapabilityThresholdAndNeverPassesTheOptimum) {
  std::mt19937_64 rng(301);
  const int count = cases(400);
  int feasible = 0, raised = 0;
  for (int c = 0; c < count; ++c) {
    const instance in = random_instance(rng, 0.1, false);
    const double truth = enumerate(in);
    outcome probed;
    if (!probed_matches_enumeration(in, truth, c, probed)) continue;
    ++feasible;
    if (std::isnan(probed.root)) continue;  // closed before any node event
    const double tol = 1e-6 * (1.0 + truth);
    EXPECT_LE(probed.root, truth + tol) << "case " << c << ": the probe cut off the optimum";
    const double threshold = capability_threshold(in);
    // The probe's bisection resolves to 1e-3 of the objective's step (0.1 here).
    EXPECT_GE(probed.root, threshold - 1e-3 - tol) << "case " << c;
    const outcome plain = solve_with(in, 0);
    ASSERT_EQ(plain.result.status, hulk::status::optimal) << "case " << c;
    EXPECT_NEAR(plain.result.objective, truth, 1e-6 * (1.0 + truth)) << "case " << c;
    if (!std::isnan(plain.root) && probed.root > plain.root + tol) ++raised;
  }
  EXPECT_GE(feasible, count / 2);
  // The probe matters on most of these: the LP spreads fractions of far robots.
  EXPECT_GE(raised, feasible / 2) << raised << " of " << feasible;
}

TEST(MilpObjectiveProbe, OffLatticeRootBoundNeverPassesTheOptimum) {
  // T + r_i z_i >= t_ik b_ik with a continuous z_i: propagation chains through z_i, and
  // the optimum is off any lattice.
  std::mt19937_64 rng(302);
  const int count = cases(400);
  for (int c = 0; c < count; ++c) {
    const instance in = random_instance(rng, 0.1, true);
    const double truth = enumerate(in);
    outcome probed;
    if (!probed_matches_enumeration(in, truth, c, probed)) continue;
    if (!std::isnan(probed.root)) {
      EXPECT_LE(probed.root, truth + 1e-6 * (1.0 + truth)) << "case " << c;
    }
  }
}

}  // namespace objective_probe_test
