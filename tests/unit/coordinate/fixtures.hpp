// Shared by the coordinate tests: seeded local problems, an independent feasibility checker
// for case-1 plans, and a brute-force optimum for tiny routing instances. Nothing here uses
// the library's routing internals.
#pragma once

#include <hulk/coordinate.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace coord_fixture {

using hulk::action_id;
using hulk::agent_id;
using hulk::capability_set;
using hulk::subtask_id;
using vec = Eigen::Vector2d;
using agent = hulk::coordinate::agent_state<2>;
using subtask = hulk::coordinate::subtask_state<2>;
using problem = hulk::coordinate::local_problem<hulk::saturating_duration, 2>;
using plan = hulk::coordinate::agent_plan<2>;

inline const action_id perception{0u}, delivery{1u}, grasping{2u};

/// The paper's three agent types (docs/scenario.md): A {perception, delivery},
/// B {perception, grasping}, C {delivery, grasping}.
inline capability_set type_caps(int type) {
  switch (type) {
    case 0:
      return capability_set{perception, delivery};
    case 1:
      return capability_set{perception, grasping};
    default:
      return capability_set{delivery, grasping};
  }
}

/// Owns the arrays a `local_problem` views.
struct instance {
  std::vector<agent> agents;
  std::vector<subtask> subtasks;
  hulk::saturating_duration eta{{2.0, 3.0, 4.0}};
  hulk::region<2> area{};
  hulk::task_kind kind = hulk::task_kind::static_known;
  double now = 0.0;
  double not_before = -hulk::infinity;

  [[nodiscard]] problem view() const {
    problem p;
    p.now = now;
    p.not_before = not_before;
    p.kind = kind;
    p.area = area;
    p.agents = agents;
    p.subtasks = subtasks;
    p.eta = &eta;
    return p;
  }
};

/// A delivery-like task: subtasks of delivery or grasping inside a disc of radius 3,
/// agents of random types around it (some busy until later, some slower).
inline instance random_delivery(std::mt19937& rng, int num_agents, int num_subtasks,
                                int max_required, double now = 0.0) {
  instance in;
  in.now = now;
  in.area.center = vec(12.0, 9.0);
  in.area.radius = 3.0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> type(0, 2), need(1, max_required), act(1, 2);
  for (int i = 0; i < num_agents; ++i) {
    agent a;
    a.id = agent_id{i};
    const double ang = 6.283185307179586 * unit(rng), r = 3.0 + 5.0 * unit(rng);
    a.pos = in.area.center + r * vec(std::cos(ang), std::sin(ang));
    a.free_pos = a.pos;
    a.free_at = now;
    a.speed = unit(rng) < 0.25 ? 1.0 : 1.5;
    a.caps = type_caps(type(rng));
    if (unit(rng) < 0.2) {
      a.free_at = now + 4.0 * unit(rng);
      a.free_pos = in.area.center + 2.0 * vec(unit(rng) - 0.5, unit(rng) - 0.5);
    }
    in.agents.push_back(a);
  }
  for (int j = 0; j < num_subtasks; ++j) {
    subtask s;
    s.id = subtask_id{j};
    s.action = action_id{static_cast<unsigned>(act(rng))};
    s.required = static_cast<std::size_t>(need(rng));
    const double ang = 6.283185307179586 * unit(rng), r = 3.0 * std::sqrt(unit(rng));
    s.location = in.area.center + r * vec(std::cos(ang), std::sin(ang));
    in.subtasks.push_back(s);
  }
  return in;
}

struct check_report {
  bool ok = true;
  std::string problem;
  double makespan = 0.0;  ///< from `now`
  /// Every subtask starts exactly when its last member can be there, or at `not_before`:
  /// the plan's times are the travel model's predictions, not just compatible with them.
  bool tight = true;
};

/// Straight-line travel at the agent's max speed (the default model), written out again.
struct straight_travel {
  template <class Agent>
  double operator()(const Agent& a, const vec& from, const vec& to) const {
    return (to - from).norm() / a.speed;
  }
};

/// Independent feasibility check of case-1 plans (paper, Sec. III-B): every pending subtask
/// that has enough capable live agents is served once, by >= n_j distinct capable agents
/// whose entries share one start time, no earlier than the problem's `not_before`; entries
/// sit at the subtask's location with its action; each agent's entries leave time for its
/// travel, `travel(agent, from, to)`, from where it is free, and for the duration
/// eta(n_j, a_j, k) of the previous subtask.
template <class Problem, class Travel>
check_report check_case1_with(const Problem& p, const std::vector<plan>& plans, Travel travel,
                              double tol = 1e-6) {
  using agent_type = typename Problem::agent_type;
  check_report rep;
  auto fail = [&](const std::string& why) {
    if (rep.ok) rep.problem = why;
    rep.ok = false;
  };
  std::map<std::uint32_t, const agent_type*> agents;
  for (const agent_type& a : p.agents) agents[a.id.value()] = &a;
  std::map<std::uint32_t, const subtask*> subs;
  for (const subtask& s : p.subtasks) subs[s.id.value()] = &s;
  struct visit {
    std::uint32_t agent;
    double time;
  };
  std::map<std::uint32_t, std::vector<visit>> by_subtask;
  std::set<std::uint32_t> seen_agents;
  for (const plan& pl : plans) {
    auto it = agents.find(pl.agent.value());
    if (it == agents.end() || !it->second->alive) {
      if (!pl.entries.empty()) fail("plan for an unknown or failed agent");
      continue;
    }
    if (!seen_agents.insert(pl.agent.value()).second) fail("two plans for one agent");
    for (const auto& e : pl.entries) {
      auto s = subs.find(e.subtask.value());
      if (s == subs.end()) {
        fail("entry for an unknown subtask");
        continue;
      }
      const subtask& st = *s->second;
      if (st.phase != hulk::coordinate::subtask_phase::pending)
        fail("entry for a non-pending subtask");
      if (e.action != st.action) fail("entry action differs from the subtask's");
      if (!it->second->caps.contains(st.action)) fail("agent not capable of the subtask's action");
      if ((e.goal - st.location).norm() > tol) fail("entry goal is not the subtask location");
      if (e.time < p.not_before - tol) fail("an entry starts before not_before");
      by_subtask[st.id.value()].push_back({pl.agent.value(), e.time});
    }
  }
  std::map<std::uint32_t, double> length, start, last_arrival;
  for (const subtask& st : p.subtasks) {
    if (st.phase != hulk::coordinate::subtask_phase::pending) continue;
    std::size_t capable = 0;
    for (const agent_type& a : p.agents)
      capable += (a.alive && a.caps.contains(st.action) &&
                  travel(a, a.free_pos, st.location) < hulk::infinity)
                     ? 1
                     : 0;
    auto it = by_subtask.find(st.id.value());
    if (capable < st.required) {
      if (it != by_subtask.end()) fail("an unservable subtask is planned");
      continue;
    }
    if (it == by_subtask.end()) {
      fail("subtask " + std::to_string(st.id.value()) + " is not planned");
      continue;
    }
    std::set<std::uint32_t> team;
    for (const visit& v : it->second) {
      if (!team.insert(v.agent).second) fail("an agent serves one subtask twice");
      if (std::abs(v.time - it->second.front().time) > tol)
        fail("team members start at different times");
    }
    if (team.size() < st.required) fail("fewer than n_j agents");
    length[st.id.value()] = (*p.eta)(st.required, st.action.index(), team.size());
    start[st.id.value()] = it->second.front().time;
    last_arrival[st.id.value()] = p.not_before;
    rep.makespan = std::max(rep.makespan, start[st.id.value()] + length[st.id.value()] - p.now);
  }
  for (const plan& pl : plans) {
    auto it = agents.find(pl.agent.value());
    if (it == agents.end() || !it->second->alive) continue;
    const agent_type& a = *it->second;
    double t = std::max(a.free_at, p.now);
    vec at = a.free_pos;
    double prev = -hulk::infinity;
    for (const auto& e : pl.entries) {
      if (e.time < prev - tol) fail("entries out of time order");
      prev = e.time;
      const double arrive = t + travel(a, at, e.goal);
      if (e.time < arrive - tol)
        fail("agent " + std::to_string(a.id.value()) + " cannot arrive in time");
      double& last = last_arrival[e.subtask.value()];
      last = std::max(last, arrive);
      t = e.time + length[e.subtask.value()];
      at = e.goal;
    }
  }
  for (const auto& [id, s] : start)
    if (std::abs(s - last_arrival[id]) > tol) rep.tight = false;
  return rep;
}

inline check_report check_case1(const problem& p, const std::vector<plan>& plans,
                                double tol = 1e-6) {
  return check_case1_with(p, plans, straight_travel{}, tol);
}

/// Optimal makespan by enumeration: every order of the pending subtasks and every team
/// (capable live agents, sizes n_j .. n_j + max_extra); a schedule sorted by start times is
/// one of these orders, and for a fixed order and teams the earliest start (the last
/// member's arrival under `travel`, or `not_before`) is optimal.
template <class Problem, class Travel>
double brute_force_makespan_with(const Problem& p, std::size_t max_extra, Travel travel) {
  using agent_type = typename Problem::agent_type;
  std::vector<const subtask*> jobs;
  for (const subtask& s : p.subtasks)
    if (s.phase == hulk::coordinate::subtask_phase::pending) jobs.push_back(&s);
  std::vector<const agent_type*> live;
  for (const agent_type& a : p.agents)
    if (a.alive) live.push_back(&a);
  const std::size_t J = jobs.size(), N = live.size();
  std::vector<std::vector<std::vector<std::size_t>>> teams(J);
  for (std::size_t j = 0; j < J; ++j)
    for (std::uint32_t mask = 1; mask < (1u << N); ++mask) {
      std::vector<std::size_t> t;
      bool ok = true;
      for (std::size_t i = 0; i < N; ++i)
        if ((mask >> i) & 1u) {
          if (!live[i]->caps.contains(jobs[j]->action)) ok = false;
          t.push_back(i);
        }
      if (ok && t.size() >= jobs[j]->required && t.size() <= jobs[j]->required + max_extra)
        teams[j].push_back(t);
    }
  for (const auto& t : teams)
    if (t.empty()) return hulk::infinity;
  std::vector<std::size_t> order(J);
  std::iota(order.begin(), order.end(), std::size_t{0});
  double best = hulk::infinity;
  std::vector<std::size_t> choice(J);
  do {
    // odometer over team choices
    std::fill(choice.begin(), choice.end(), 0);
    while (true) {
      std::vector<double> avail(N);
      std::vector<vec> at(N);
      for (std::size_t i = 0; i < N; ++i) {
        avail[i] = std::max(live[i]->free_at, p.now);
        at[i] = live[i]->free_pos;
      }
      double mk = 0.0;
      for (std::size_t j : order) {
        const auto& t = teams[j][choice[j]];
        double s = std::max(0.0, p.not_before);
        for (std::size_t i : t)
          s = std::max(s, avail[i] + travel(*live[i], at[i], jobs[j]->location));
        const double e = s + (*p.eta)(jobs[j]->required, jobs[j]->action.index(), t.size());
        for (std::size_t i : t) {
          avail[i] = e;
          at[i] = jobs[j]->location;
        }
        mk = std::max(mk, e - p.now);
      }
      best = std::min(best, mk);
      std::size_t d = 0;
      while (d < J && ++choice[d] == teams[d].size()) choice[d++] = 0;
      if (d == J) break;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return J == 0 ? 0.0 : best;
}

inline double brute_force_makespan(const problem& p, std::size_t max_extra) {
  return brute_force_makespan_with(p, max_extra, straight_travel{});
}

}  // namespace coord_fixture
