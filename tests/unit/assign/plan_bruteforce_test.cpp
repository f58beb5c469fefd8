// Alg. 1 (the search and `plan`) against exhaustive enumeration on small instances with
// multi-capable, busy, failed (unavailable), unreachable agents and existing subteams.
//
// The brute force shares only the model with the search: task profiles and the duration
// estimate (estimate.hpp). Everything else is computed here independently: the usable
// fleet, eq. (9) arrivals, gathering, the subteams' travel, eq. (7), and formability, which
// is decided by trying every agent in every subteam (covering: a member counts for every
// action it can perform; roles: for the one it is recruited for). It enumerates every
// subset of pending tasks and every arrangement of it into ordered sequences given to new
// or existing subteams, and times each by fixed-point iteration over its dependencies
// instead of the search's canonical insertion order.
#include <gtest/gtest.h>

#include <hulk/assign.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <type_traits>
#include <vector>

#include "fixtures.hpp"

namespace {

using namespace assign_fixture;
using hulk::capacity_vector;
using hulk::infinity;
using hulk::assign::task_state;
using hulk::team::formation_semantics;

/// Agents whose id is a multiple of 3 cannot reach the east of the map (x > 20): a
/// navigation model that reads the agent (agent-aware form).
struct walled_navigation {
  double travel_time(const agent& a, const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
    if (a.id.value() % 3 == 0 && (p.x() > 20.0 || q.x() > 20.0)) return infinity;
    return (q - p).norm() / a.speed;
  }
};

template <class Nav>
struct brute_force {
  const instance& in;
  hulk::assign::search_options opt;
  formation_semantics sem;
  Nav nav;
  // The usable fleet.
  std::vector<std::size_t> rows;          // indices into in.agents
  std::vector<double> free_at;            // per row
  std::vector<Eigen::Vector2d> free_pos;  // per row
  std::vector<int> team_of;               // per row: existing subteam or -1
  const agent* slowest = nullptr;
  // Existing subteams with usable members.
  struct existing {
    std::vector<std::size_t> members;  // rows
    capacity_vector members_cap;
    double prefix_end;
    Eigen::Vector2d prefix_center;
  };
  std::vector<existing> subteams;
  std::vector<int> pending;                      // entry indices, not dead
  std::vector<hulk::assign::task_profile> prof;  // by entry
  std::vector<capacity_vector> req;              // by entry
  double total_pending_work = 0;
  capacity_vector fleet;
  std::map<std::vector<int>, bool> memo;

  brute_force(const instance& i, const hulk::assign::search_options& o, formation_semantics s,
              Nav n = {})
      : in(i), opt(o), sem(s), nav(n) {
    std::vector<int> member_of(in.agents.size(), -1);
    std::vector<double> release(in.agents.size(), 0);
    std::vector<Eigen::Vector2d> where(in.agents.size());
    for (std::size_t k = 0; k < in.subteams.size(); ++k)
      for (auto id : in.subteams[k].members)
        for (std::size_t a = 0; a < in.agents.size(); ++a)
          if (in.agents[a].id == id) {
            member_of[a] = static_cast<int>(k);
            const auto& e = in.entries[in.subteams[k].executing.index()];
            release[a] = std::max(in.now, e.expected_end);
            where[a] = e.task->area.center;
          }
    std::vector<int> row_of(in.agents.size(), -1);
    for (std::size_t a = 0; a < in.agents.size(); ++a) {
      const auto& ag = in.agents[a];
      if (std::find(in.unavailable.begin(), in.unavailable.end(), ag.id) != in.unavailable.end())
        continue;
      if (!(ag.free_at < infinity)) continue;
      row_of[a] = static_cast<int>(rows.size());
      rows.push_back(a);
      const bool busy = member_of[a] >= 0 && ag.free_at < release[a];
      free_at.push_back(busy ? release[a] : ag.free_at);
      free_pos.push_back(busy ? where[a] : ag.free_pos);
      team_of.push_back(member_of[a]);
      for (std::size_t q = 0; q < in.num_actions; ++q) fleet[q] += ag.caps.contains_index(q);
      if (slowest == nullptr || ag.speed < slowest->speed) slowest = &ag;
    }
    for (std::size_t k = 0; k < in.subteams.size(); ++k) {
      existing e;
      const auto& en = in.entries[in.subteams[k].executing.index()];
      e.prefix_end = std::max(in.now, en.expected_end);
      e.prefix_center = en.task->area.center;
      for (std::size_t r = 0; r < rows.size(); ++r)
        if (team_of[r] == static_cast<int>(k)) {
          e.members.push_back(r);
          for (std::size_t q = 0; q < in.num_actions; ++q)
            e.members_cap[q] += in.agents[rows[r]].caps.contains_index(q);
        }
      subteams.push_back(e);  // kept even when empty (never extended then)
    }
    prof.resize(in.entries.size());
    req.resize(in.entries.size());
    std::vector<char> dead(in.entries.size(), 0);
    for (std::size_t e = 0; e < in.entries.size(); ++e) {
      if (in.entries[e].state != task_state::pending) continue;
      for (const auto& s : in.entries[e].task->subtasks)
        req[e][s.action.index()] = std::max<std::uint16_t>(req[e][s.action.index()],
                                                           static_cast<std::uint16_t>(s.required));
      // Alone in a new subteam of every usable agent that can get there?
      std::vector<std::size_t> all;
      for (std::size_t r = 0; r < rows.size(); ++r)
        if (arrival(r, static_cast<int>(e)) < infinity) all.push_back(r);
      dead[e] = !coverable_by(all, req[e]);
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t e = 0; e < in.entries.size(); ++e) {
        const auto& en = in.entries[e];
        if (en.state != task_state::pending || dead[e]) continue;
        bool d = false;
        for (auto q : en.before)
          d = d || (in.entries[q.index()].state == task_state::pending && dead[q.index()]);
        for (std::size_t f = 0; f < in.entries.size(); ++f)
          d = d || (en.together_group >= 0 && in.entries[f].state == task_state::pending &&
                    dead[f] && in.entries[f].together_group == en.together_group);
        if (d) dead[e] = changed = true;
      }
    }
    capacity_vector largest;
    for (std::size_t e = 0; e < in.entries.size(); ++e)
      if (in.entries[e].state == task_state::pending && !dead[e])
        largest = largest.max_with(req[e]);
    for (const auto& s : subteams) largest = largest.max_with(s.members_cap);
    for (std::size_t e = 0; e < in.entries.size(); ++e) {
      if (in.entries[e].state != task_state::pending) continue;
      prof[e] =
          hulk::assign::make_profile(*in.entries[e].task, in.eta, in.num_actions, {}, largest, sem);
      total_pending_work += prof[e].total_work;
      if (!dead[e]) pending.push_back(static_cast<int>(e));
    }
  }

  double arrival(std::size_t r, int e) const {
    const auto& ag = in.agents[rows[r]];
    const Eigen::Vector2d to = in.entries[static_cast<std::size_t>(e)].task->area.center;
    double d;
    if constexpr (std::is_same_v<Nav, hulk::straight_line_navigation>)
      d = (to - free_pos[r]).norm() / ag.speed;
    else
      d = nav.travel_time(ag, free_pos[r], to);
    return std::max(in.now, free_at[r]) + d;
  }

  double move(const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
    if constexpr (std::is_same_v<Nav, hulk::straight_line_navigation>) {
      return (q - p).norm() / std::min(1.5, slowest->speed);
    } else {
      return nav.travel_time(*slowest, p, q);
    }
  }

  // One subteam, every agent of `members` in it: does it cover `need`?
  bool coverable_by(const std::vector<std::size_t>& members, const capacity_vector& need) const {
    if (sem == formation_semantics::covering) {
      capacity_vector c;
      for (std::size_t r : members)
        for (std::size_t q = 0; q < in.num_actions; ++q)
          c[q] += in.agents[rows[r]].caps.contains_index(q);
      return need.fits_in(c);
    }
    // Roles: try every role for every member.
    std::vector<std::size_t> role(members.size(), 0);
    for (;;) {
      capacity_vector c;
      for (std::size_t m = 0; m < members.size(); ++m)
        if (role[m] > 0 && in.agents[rows[members[m]]].caps.contains_index(role[m] - 1))
          ++c[role[m] - 1];
      if (need.fits_in(c)) return true;
      std::size_t p = 0;
      while (p < members.size() && ++role[p] > in.num_actions) role[p++] = 0;
      if (p == members.size()) return false;
    }
  }

  struct sub {
    int existing;  // or -1
    int first;     // entry
    capacity_vector need;
  };

  // Every agent tries none or one of the subteams it can reach (pinned members stay).
  bool formable(const std::vector<sub>& subs) {
    std::vector<int> key;
    for (const auto& s : subs) {
      key.push_back(s.existing);
      key.push_back(s.first);
      for (std::size_t q = 0; q < in.num_actions; ++q) key.push_back(s.need[q]);
      key.push_back(-7);
    }
    const auto it = memo.find(key);
    if (it != memo.end()) return it->second;
    const std::size_t n = rows.size(), kc = subs.size();
    std::vector<int> fixed(n, -1);
    for (std::size_t k = 0; k < kc; ++k)
      if (subs[k].existing >= 0)
        for (std::size_t r : subteams[static_cast<std::size_t>(subs[k].existing)].members) {
          if (!(arrival(r, subs[k].first) < infinity)) return memo[key] = false;
          fixed[r] = static_cast<int>(k);
        }
    std::vector<int> choice = fixed;
    bool ok = false;
    for (;;) {
      std::vector<std::vector<std::size_t>> members(kc);
      bool reach = true;
      for (std::size_t r = 0; r < n; ++r)
        if (choice[r] >= 0) {
          members[static_cast<std::size_t>(choice[r])].push_back(r);
          reach = reach && arrival(r, subs[static_cast<std::size_t>(choice[r])].first) < infinity;
        }
      if (reach) {
        bool all = true;
        for (std::size_t k = 0; k < kc && all; ++k) all = coverable_by(members[k], subs[k].need);
        if (all) {
          ok = true;
          break;
        }
      }
      std::size_t p = 0;
      while (p < n) {
        if (fixed[p] >= 0) {
          ++p;
          continue;
        }
        if (++choice[p] < static_cast<int>(kc)) break;
        choice[p] = -1;
        ++p;
      }
      if (p == n) break;
    }
    return memo[key] = ok;
  }

  double gather(int e, const capacity_vector& m) const {
    double g = 0;
    for (std::size_t q = 0; q < in.num_actions; ++q) {
      if (m[q] == 0) continue;
      std::vector<double> arr;
      for (std::size_t r = 0; r < rows.size(); ++r)
        if (in.agents[rows[r]].caps.contains_index(q) && arrival(r, e) < infinity)
          arr.push_back(arrival(r, e));
      if (arr.size() < m[q]) return infinity;
      std::sort(arr.begin(), arr.end());
      g = std::max(g, arr[m[q] - 1]);
    }
    return g;
  }

  // Evaluates one arrangement (sequences, and for each the existing subteam or -1).
  std::optional<double> evaluate(const std::vector<std::vector<int>>& seqs,
                                 const std::vector<int>& owner) {
    const std::size_t ne = in.entries.size();
    std::vector<int> sub_of(ne, -1);
    capacity_vector used;
    std::vector<sub> subs;
    std::vector<capacity_vector> cap(seqs.size());
    for (std::size_t k = 0; k < seqs.size(); ++k) {
      if (opt.max_tasks_per_subteam > 0 && seqs[k].size() > opt.max_tasks_per_subteam)
        return std::nullopt;
      capacity_vector need;
      for (int e : seqs[k]) {
        sub_of[static_cast<std::size_t>(e)] = static_cast<int>(k);
        need = need.max_with(req[static_cast<std::size_t>(e)]);
      }
      if (owner[k] >= 0) {
        if (subteams[static_cast<std::size_t>(owner[k])].members.empty()) return std::nullopt;
        cap[k] = need.max_with(subteams[static_cast<std::size_t>(owner[k])].members_cap);
        subs.push_back({owner[k], seqs[k].front(), need});  // its members are counted in `formable`
      } else {
        cap[k] = need;
        subs.push_back({-1, seqs[k].front(), need});
      }
      used += cap[k];
    }
    if (!used.fits_in(fleet)) return std::nullopt;
    // Closure: pending predecessors assigned; groups whole, in distinct subteams.
    for (std::size_t k = 0; k < seqs.size(); ++k)
      for (int e : seqs[k]) {
        const auto& en = in.entries[static_cast<std::size_t>(e)];
        for (auto q : en.before)
          if (in.entries[q.index()].state == task_state::pending && sub_of[q.index()] < 0)
            return std::nullopt;
        if (en.together_group >= 0)
          for (std::size_t f = 0; f < ne; ++f)
            if (static_cast<int>(f) != e && in.entries[f].state == task_state::pending &&
                in.entries[f].together_group == en.together_group &&
                (sub_of[f] < 0 || sub_of[f] == sub_of[static_cast<std::size_t>(e)]))
              return std::nullopt;
      }
    // Fixed point of the start/end equations; a cycle never settles.
    std::vector<double> start(ne, 0.0), end(ne, 0.0);
    bool settled = false;
    for (std::size_t round = 0; round < 4 * ne + 4 && !settled; ++round) {
      settled = true;
      for (std::size_t k = 0; k < seqs.size(); ++k)
        for (std::size_t l = 0; l < seqs[k].size(); ++l) {
          const int e = seqs[k][l];
          const auto& en = in.entries[static_cast<std::size_t>(e)];
          double s = in.now;
          for (auto q : en.before) {
            const auto& pq = in.entries[q.index()];
            if (pq.state == task_state::executing) s = std::max(s, pq.expected_end);
            if (pq.state == task_state::pending) s = std::max(s, end[q.index()]);
          }
          if (l == 0) {
            s = std::max(s, gather(e, cap[k]));
            if (owner[k] >= 0) {
              const auto& x = subteams[static_cast<std::size_t>(owner[k])];
              s = std::max(s, x.prefix_end + move(x.prefix_center, en.task->area.center));
            }
          } else {
            const int p = seqs[k][l - 1];
            s = std::max(s, end[static_cast<std::size_t>(p)] +
                                move(in.entries[static_cast<std::size_t>(p)].task->area.center,
                                     en.task->area.center));
          }
          if (en.together_group >= 0)
            for (std::size_t f = 0; f < ne; ++f)
              if (sub_of[f] >= 0 && in.entries[f].together_group == en.together_group)
                s = std::max(s, start[f]);
          const double d =
              hulk::assign::estimate_duration(prof[static_cast<std::size_t>(e)], cap[k]);
          if (s != start[static_cast<std::size_t>(e)] || s + d != end[static_cast<std::size_t>(e)])
            settled = false;
          start[static_cast<std::size_t>(e)] = s;
          end[static_cast<std::size_t>(e)] = s + d;
        }
    }
    if (!settled) return std::nullopt;
    double makespan = 0, work = 0;
    for (const auto& sq : seqs)
      for (int e : sq) {
        makespan = std::max(makespan, end[static_cast<std::size_t>(e)]);
        work += prof[static_cast<std::size_t>(e)].total_work;
      }
    const double xi = makespan + std::max(0.0, total_pending_work - work) /
                                     std::max<double>(1.0, double(rows.size()));
    if (!std::isfinite(xi)) return std::nullopt;
    if (!formable(subs)) return std::nullopt;
    return xi;
  }

  struct result {
    double best = infinity;
    std::vector<double> per_k;
    std::size_t depth = 0;
  };

  result run() {
    result r;
    const std::size_t max_k = opt.max_subteams == 0 ? opt.horizon : opt.max_subteams;
    r.per_k.assign(max_k + 1, infinity);
    const std::size_t np = pending.size(), ex = subteams.size();
    for (std::size_t depth = std::min(opt.horizon, np); depth >= 1; --depth) {
      std::vector<char> mask(np, 0);
      std::fill(mask.begin(), mask.begin() + static_cast<std::ptrdiff_t>(depth), 1);
      do {
        std::vector<int> subset;
        for (std::size_t i = 0; i < np; ++i)
          if (mask[i]) subset.push_back(pending[i]);
        std::sort(subset.begin(), subset.end());
        do {
          for (unsigned cuts = 0; cuts < (1u << (depth - 1)); ++cuts) {
            std::vector<std::vector<int>> seqs(1);
            for (std::size_t i = 0; i < depth; ++i) {
              if (i > 0 && ((cuts >> (i - 1)) & 1u)) seqs.emplace_back();
              seqs.back().push_back(subset[i]);
            }
            if (seqs.size() > max_k) continue;
            // Each sequence goes to a new subteam or to a distinct existing one.
            std::vector<int> owner(seqs.size(), -1);
            for (;;) {
              std::vector<int> seen(ex, 0);
              bool distinct = true;
              for (int o : owner)
                if (o >= 0 && seen[static_cast<std::size_t>(o)]++) distinct = false;
              if (distinct) {
                if (auto xi = evaluate(seqs, owner)) {
                  r.best = std::min(r.best, *xi);
                  r.per_k[seqs.size()] = std::min(r.per_k[seqs.size()], *xi);
                }
              }
              std::size_t p = 0;
              while (p < owner.size() && ++owner[p] >= static_cast<int>(ex)) owner[p++] = -1;
              if (p == owner.size()) break;
            }
          }
        } while (std::next_permutation(subset.begin(), subset.end()));
      } while (std::prev_permutation(mask.begin(), mask.end()));
      if (r.best < infinity) {
        r.depth = depth;
        break;
      }
    }
    return r;
  }
};

struct variant {
  bool together = false, executing = false, existing = false, unavailable = false, late = false;
  std::size_t horizon = 3, per_subteam = 0;
  formation_semantics sem = formation_semantics::covering;
};

instance make(std::mt19937& rng, const variant& v) {
  std::uniform_int_distribution<int> nt(3, 5), na(3, 6);
  instance in = random_instance(rng, nt(rng), na(rng), v.together, v.executing);
  if (v.existing) add_existing_subteams(rng, in);
  if (v.unavailable)
    for (const auto& a : in.agents)
      if (rng() % 5 == 0) in.unavailable.push_back(a.id);
  if (v.late) {
    in.now = 4.0;
    for (auto& a : in.agents)
      if (rng() % 6 == 0) a.free_at = infinity;  // never available
  }
  return in;
}

template <class Nav>
void compare(unsigned seed, int count, const variant& v) {
  std::mt19937 rng(seed);
  int nontrivial = 0, extended = 0, blocked = 0;
  count = std::max(8, count / HULK_TEST_CASE_DIVISOR);
  for (int k = 0; k < count; ++k) {
    const instance in = make(rng, v);
    hulk::assign::search_options opt;
    opt.horizon = v.horizon;
    opt.exact_per_k = true;
    opt.max_tasks_per_subteam = v.per_subteam;
    opt.semantics = v.sem;
    brute_force<Nav> bf(in, opt, v.sem);
    const auto truth = bf.run();
    auto problem = hulk::assign::assignment_problem<task, agent, hulk::saturating_duration, Nav>{};
    const auto base = in.view();
    problem.now = base.now;
    problem.num_actions = base.num_actions;
    problem.tasks = base.tasks;
    problem.agents = base.agents;
    problem.unavailable = base.unavailable;
    problem.subteams = base.subteams;
    problem.first_new_team = base.first_new_team;
    problem.eta = base.eta;
    const auto r = hulk::assign::assign_tasks(problem, opt);
    hulk::assign::plan_options popt;
    popt.search = opt;
    popt.search.exact_per_k = false;
    popt.formation.semantics = v.sem;
    const auto pl = hulk::assign::plan(problem, popt);
    if (truth.best == infinity) {
      EXPECT_TRUE(r.ranked.empty()) << "instance " << k;
      EXPECT_TRUE(pl.subteams.empty()) << "instance " << k;
      EXPECT_NE(pl.status, hulk::status::numerical_error) << "instance " << k;
      continue;
    }
    ++nontrivial;
    blocked += r.stats.unformable > 0;
    for (const auto& s : r.best.subteams) extended += s.existing;
    ASSERT_EQ(r.status, hulk::status::optimal) << "instance " << k;
    EXPECT_NEAR(r.best.xi, truth.best, 1e-9) << "instance " << k;
    EXPECT_EQ(r.best.num_tasks(), truth.depth) << "instance " << k;
    for (std::size_t kk = 1; kk < truth.per_k.size(); ++kk) {
      if (truth.per_k[kk] == infinity) {
        EXPECT_EQ(r.best_per_k[kk - 1], infinity) << "instance " << k << " K " << kk;
      } else {
        EXPECT_NEAR(r.best_per_k[kk - 1], truth.per_k[kk], 1e-9) << "instance " << k << " K " << kk;
      }
    }
    // plan: the same optimum, and a formation that serves it.
    ASSERT_EQ(pl.status, hulk::status::optimal) << "instance " << k << ": " << pl.message;
    EXPECT_NEAR(pl.chosen.xi, truth.best, 1e-9) << "instance " << k;
    ASSERT_EQ(pl.subteams.size(), pl.chosen.subteams.size());
    std::vector<int> seen(in.agents.size(), 0);
    for (const auto& s : pl.subteams) {
      capacity_vector have;
      for (const auto& m : s.members) {
        const auto it = std::find_if(in.agents.begin(), in.agents.end(),
                                     [&](const agent& a) { return a.id == m.agent; });
        ASSERT_NE(it, in.agents.end());
        EXPECT_EQ(seen[static_cast<std::size_t>(it - in.agents.begin())]++, 0)
            << "agent in two subteams";
        EXPECT_EQ(std::find(in.unavailable.begin(), in.unavailable.end(), m.agent),
                  in.unavailable.end())
            << "an unavailable agent was recruited";
        EXPECT_LT(m.start, infinity);
        if (v.sem == formation_semantics::covering || m.redundant == false)
          for (std::size_t q = 0; q < in.num_actions; ++q) {
            if (v.sem == formation_semantics::covering)
              have[q] += it->caps.contains_index(q);
            else if (m.role == q && !m.redundant)
              have[q] += 1;
          }
      }
      EXPECT_TRUE(s.schedule.capacity.fits_in(have)) << "instance " << k << ": lower bounds unmet";
      if (s.schedule.existing)
        for (const auto& x : in.subteams)
          if (x.id == s.schedule.id)
            for (auto id : x.members)
              if (std::find(in.unavailable.begin(), in.unavailable.end(), id) ==
                  in.unavailable.end()) {
                const bool kept = std::any_of(s.members.begin(), s.members.end(),
                                              [&](const auto& m) { return m.agent == id; });
                const auto& ag = *std::find_if(in.agents.begin(), in.agents.end(),
                                               [&](const agent& a) { return a.id == id; });
                if (ag.free_at < infinity) {
                  EXPECT_TRUE(kept) << "instance " << k << ": a member left its subteam";
                }
              }
    }
  }
  EXPECT_GT(nontrivial, count / 3);
  // The cases this suite exists for do occur: nodes eq. (7) allows but no formation serves,
  // and existing subteams extended.
  EXPECT_GT(blocked, 0);
  if (v.existing) {
    EXPECT_GT(extended, 0);
  }
}

using straight = hulk::straight_line_navigation;

TEST(AssignBruteForce, Chains) { compare<straight>(1, 200, {.horizon = 3}); }
TEST(AssignBruteForce, TogetherGroups) {
  compare<straight>(2, 200, {.together = true, .horizon = 4});
}
TEST(AssignBruteForce, ExecutingTasks) {
  compare<straight>(3, 200, {.together = true, .executing = true, .horizon = 4});
}
TEST(AssignBruteForce, ExistingSubteams) {
  compare<straight>(5, 200, {.together = true, .executing = true, .existing = true, .horizon = 3});
}
TEST(AssignBruteForce, UnavailableAndNeverAvailableAgentsAndALaterClock) {
  compare<straight>(
      6, 200,
      {.executing = true, .existing = true, .unavailable = true, .late = true, .horizon = 3});
}
TEST(AssignBruteForce, UnreachableRegions) {
  compare<walled_navigation>(
      7, 150, {.executing = true, .existing = true, .unavailable = true, .horizon = 3});
}
TEST(AssignBruteForce, GreedyVariant) {
  compare<straight>(
      4, 100,
      {.together = true, .executing = true, .existing = true, .horizon = 4, .per_subteam = 1});
}
TEST(AssignBruteForce, RoleSemantics) {
  compare<straight>(
      8, 100,
      {.executing = true, .existing = true, .horizon = 3, .sem = formation_semantics::roles});
}

}  // namespace
