// Branch and bound prunes with the objective's step (`detect_objective_step`): a min-max
// makespan T >= t_ik b_ik with times on a lattice (tenths, quarters, hundredths) can only
// take lattice values at an optimum. Seeded small min-max assignments against enumeration
// of every assignment: with the step the optimum must stay exact, and so must it when the
// lattice is broken (times in thirds, which no decimal scaling makes integral, or time rows
// T + r_i z_i >= t_ik b_ik with a continuous z_i, which leave T off the lattice).
#include <gtest/gtest.h>

#include <hulk/milp.hpp>

#include "minmax_instances.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace objective_step_test {

using namespace hulk::milp;
using minmax_instances::build;
using minmax_instances::enumerate;
using minmax_instances::instance;
using minmax_instances::random_instance;

void run(double grain, bool relief, std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  int feasible = 0;
  for (int c = 0; c < count; ++c) {
    const instance in = random_instance(rng, grain, relief);
    const double truth = enumerate(in);
    // Without cuts and heuristics the tree does the work, and its pruning uses the step;
    // with the defaults, propagation's cutoff row does.
    milp_options plain;
    plain.cuts = false;
    plain.heuristics = false;
    const solve_result r = solve(build(in), c % 2 == 0 || relief ? plain : milp_options{});
    if (!std::isfinite(truth)) {
      EXPECT_EQ(r.status, hulk::status::infeasible) << "case " << c;
      continue;
    }
    ++feasible;
    ASSERT_EQ(r.status, hulk::status::optimal) << "case " << c;
    EXPECT_NEAR(r.objective, truth, 1e-6 * (1.0 + truth)) << "case " << c << ", grain " << grain;
  }
  EXPECT_GE(feasible, count / 2);
}

int cases(int n) { return std::max(1, n / HULK_TEST_CASE_DIVISOR); }

TEST(MilpObjectiveStep, MinMaxOnALatticeMatchesEnumeration) {
  run(0.1, false, 101, cases(300));
  run(0.25, false, 102, cases(300));
  run(0.01, false, 103, cases(300));
}

TEST(MilpObjectiveStep, OffLatticeModelsMatchEnumeration) {
  run(1.0 / 3.0, false, 201, cases(300));  // thirds: no decimal lattice
  run(0.1, true, 202, cases(1000));         // T + r_i z_i >= t_ik b_ik, z_i continuous
}

}  // namespace objective_step_test
