#pragma once
// Seeded small min-max assignments (the subteam formation of the HULK paper's eq. (8)):
// minimize T s.t. T >= t_ik b_ik (optionally T + r_i z_i >= t_ik b_ik with a continuous
// z_i in [0, 1]), each robot in at most one team, each team's capability need; and their
// optimum by enumeration of every assignment. Shared by objective_step_test and
// objective_probe_test.
#include <hulk/milp.hpp>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace minmax_instances {

using namespace hulk::milp;

struct instance {
  int robots = 0, teams = 0;
  std::vector<std::vector<double>> time;  // [robot][team]
  std::vector<int> cap;                   // one capability per robot, 0..2
  std::vector<double> need;               // per team
  // Relief: robot i's time rows read T + r_i z_i >= t_ik b_ik with a continuous z_i in
  // [0, 1], so that the makespan max (t_ik - r_i) leaves the lattice by different amounts.
  std::vector<double> relief;
};

inline model build(const instance& in) {
  model_builder b("minmax", objective_sense::minimize);
  const auto t = b.add_variable({.lower = 0, .upper = hulk::infinity, .cost = 1, .name = "T"});
  std::vector<std::vector<std::size_t>> x(static_cast<std::size_t>(in.robots));
  for (int i = 0; i < in.robots; ++i)
    for (int k = 0; k < in.teams; ++k)
      x[i].push_back(b.add_variable({.lower = 0, .upper = 1, .cost = 0, .integer = true,
                                     .name = "b" + std::to_string(i) + "_" + std::to_string(k)}));
  for (int i = 0; i < in.robots; ++i) {
    std::vector<term> relief;
    if (!in.relief.empty())
      relief.push_back({b.add_variable({.lower = 0, .upper = 1, .cost = 0,
                                        .name = "z" + std::to_string(i)}),
                        in.relief[i]});
    for (int k = 0; k < in.teams; ++k) {
      std::vector<term> row{{t, 1.0}, {x[i][k], -in.time[i][k]}};
      row.insert(row.end(), relief.begin(), relief.end());
      b.add_row(0, row, hulk::infinity);
    }
  }
  for (int i = 0; i < in.robots; ++i) {
    std::vector<term> one;
    for (int k = 0; k < in.teams; ++k) one.push_back({x[i][k], 1.0});
    b.add_row(-hulk::infinity, one, 1);
  }
  for (int k = 0; k < in.teams; ++k) {
    std::vector<term> supply;
    for (int i = 0; i < in.robots; ++i)
      if (in.cap[i] > 0) supply.push_back({x[i][k], static_cast<double>(in.cap[i])});
    if (!supply.empty() && in.need[k] > 0) b.add_row(in.need[k], supply, hulk::infinity);
  }
  return b.build();
}

// Every assignment of each robot to a team or to none; +infinity if none meets the needs.
inline double enumerate(const instance& in) {
  double best = hulk::infinity;
  std::vector<int> choice(static_cast<std::size_t>(in.robots), 0);  // 0: none, k+1: team k
  for (;;) {
    std::vector<double> supply(static_cast<std::size_t>(in.teams), 0.0);
    double makespan = 0.0;
    for (int i = 0; i < in.robots; ++i)
      if (choice[i] > 0) {
        supply[choice[i] - 1] += in.cap[i];
        const double relief = in.relief.empty() ? 0.0 : in.relief[i];
        makespan = std::max(makespan, in.time[i][choice[i] - 1] - relief);
      }
    // A team's need is a row only when some robot has the capability (see `build`).
    const bool any_capable = std::any_of(in.cap.begin(), in.cap.end(), [](int c) { return c > 0; });
    bool ok = true;
    for (int k = 0; k < in.teams; ++k) ok = ok && (!any_capable || supply[k] >= in.need[k] - 1e-9);
    if (ok) best = std::min(best, makespan);
    int i = 0;
    while (i < in.robots && ++choice[i] > in.teams) choice[i++] = 0;
    if (i == in.robots) break;
  }
  return best;
}

inline instance random_instance(std::mt19937_64& rng, double grain, bool relief) {
  std::uniform_int_distribution<int> robots(5, 8), teams(2, 3), cap(0, 2), ticks(1, 400);
  instance in;
  in.robots = robots(rng);
  in.teams = teams(rng);
  in.time.assign(static_cast<std::size_t>(in.robots), {});
  for (int i = 0; i < in.robots; ++i) {
    in.cap.push_back(cap(rng));
    for (int k = 0; k < in.teams; ++k) in.time[i].push_back(ticks(rng) * grain);
  }
  for (int k = 0; k < in.teams; ++k) in.need.push_back(static_cast<double>(cap(rng)));
  std::uniform_real_distribution<double> r(0.0, grain);
  if (relief)
    for (int i = 0; i < in.robots; ++i) in.relief.push_back(r(rng));
  return in;
}

}  // namespace minmax_instances
