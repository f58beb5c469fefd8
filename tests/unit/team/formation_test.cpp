// Subteam formation (Sec. III-A.3) against brute force on tiny fleets, under both readings
// of the bounds (covering, the default, and roles), with multi-capable, pinned and
// unreachable agents; roles also against the paper's plain 0-1 MILP solved by hulk::milp.
#include <gtest/gtest.h>

#include <hulk/milp.hpp>
#include <hulk/team.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace {

using hulk::action_id;
using hulk::agent_id;
using hulk::capability_set;
using hulk::infinity;
using hulk::team::form_subteams;
using hulk::team::formation_input;
using hulk::team::formation_options;
using hulk::team::formation_semantics;
using hulk::team::subteam_request;
using agent = hulk::basic_agent<2>;

constexpr std::size_t num_actions = 3;

// The paper's three types (A {0,1}, B {0,2}, C {1,2}), plus single- and triple-capable
// agents so that every covering pattern occurs.
capability_set random_caps(std::mt19937& rng) {
  switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
    case 0:
      return capability_set{action_id{0u}, action_id{1u}};
    case 1:
      return capability_set{action_id{0u}, action_id{2u}};
    case 2:
      return capability_set{action_id{1u}, action_id{2u}};
    case 3:
      return capability_set{action_id{1u}, action_id{2u}};
    case 4:
      return capability_set{action_id{std::uniform_int_distribution<unsigned>(0, 2)(rng)}};
    default:
      return capability_set{action_id{0u}, action_id{1u}, action_id{2u}};
  }
}

// n agents, k requests needing 0..max_need per action; about 10 % of the pairs are
// unreachable and one agent in eight is unavailable (infinite everywhere); start times are
// drawn from a few values so that ties occur; sometimes an agent is pinned.
formation_input random_input(std::mt19937& rng, int n, int k_count, int max_need,
                             bool with_pinned) {
  formation_input in;
  in.num_actions = num_actions;
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> need(0, max_need), tick(0, 6);
  for (int i = 0; i < n; ++i) {
    in.ids.push_back(agent_id{100 + i});
    in.caps.push_back(random_caps(rng));
  }
  in.start.resize(n, k_count);
  for (int i = 0; i < n; ++i) {
    const bool gone = unit(rng) < 0.125;
    for (int k = 0; k < k_count; ++k) {
      const bool far = unit(rng) < 0.1;
      const double base = 2.0 * tick(rng);
      const double jitter = unit(rng) < 0.5 ? 0.5 * unit(rng) : 0.0;
      in.start(i, k) = gone || far ? infinity : base + jitter;
    }
  }
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < k_count; ++k) {
    subteam_request r;
    for (std::size_t a = 0; a < num_actions; ++a)
      r.lower[a] = static_cast<std::uint16_t>(need(rng));
    if (r.lower.total() == 0) r.lower[static_cast<std::size_t>(k) % num_actions] = 1;
    if (with_pinned && unit(rng) < 0.5) {
      const int i = std::uniform_int_distribution<int>(0, n - 1)(rng);
      if (!used[static_cast<std::size_t>(i)] && in.start(i, k) < infinity) {
        used[static_cast<std::size_t>(i)] = 1;
        r.pinned.push_back(static_cast<std::size_t>(i));
      }
    }
    in.requests.push_back(r);
  }
  return in;
}

int upper_of(const formation_input& in, std::size_t k, std::size_t a, double rho) {
  const auto& r = in.requests[k];
  if (r.upper != hulk::capacity_vector{}) return std::max<int>(r.upper[a], r.lower[a]);
  return static_cast<int>(std::floor((1 + rho) * r.lower[a] + 0.5));
}

struct optimum {
  double latest = infinity;
  double total = infinity;
};

// Enumerates every choice (none, or one subteam) for every agent that is not pinned.
template <class Visit>
void for_each_choice(std::size_t n, std::size_t k_count, const std::vector<int>& pinned_to,
                     Visit&& visit) {
  std::vector<int> choice(n, -1);
  for (std::size_t i = 0; i < n; ++i) choice[i] = pinned_to[i];
  for (;;) {
    visit(choice);
    std::size_t p = 0;
    while (p < n) {
      if (pinned_to[p] >= 0) {
        ++p;
        continue;
      }
      if (++choice[p] < static_cast<int>(k_count)) break;
      choice[p] = -1;
      ++p;
    }
    if (p == n) return;
  }
}

std::vector<int> pinned_of(const formation_input& in) {
  std::vector<int> p(in.caps.size(), -1);
  for (std::size_t k = 0; k < in.requests.size(); ++k)
    for (std::size_t i : in.requests[k].pinned) p[i] = static_cast<int>(k);
  return p;
}

// Covering: members capable of a count for a. Lexicographic (latest start, total start).
std::optional<optimum> brute_covering(const formation_input& in) {
  const std::size_t n = in.caps.size(), kc = in.requests.size();
  std::optional<optimum> best;
  for_each_choice(n, kc, pinned_of(in), [&](const std::vector<int>& c) {
    std::vector<std::array<int, num_actions>> count(kc, {0, 0, 0});
    double latest = 0, total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (c[i] < 0) continue;
      const double t = in.start(static_cast<Eigen::Index>(i), c[i]);
      if (!(t < infinity)) return;
      latest = std::max(latest, t);
      total += t;
      for (std::size_t a = 0; a < num_actions; ++a)
        if (in.caps[i].contains_index(a)) ++count[static_cast<std::size_t>(c[i])][a];
    }
    for (std::size_t k = 0; k < kc; ++k)
      for (std::size_t a = 0; a < num_actions; ++a)
        if (count[k][a] < in.requests[k].lower[a]) return;
    if (!best || latest < best->latest - 1e-12 ||
        (std::abs(latest - best->latest) <= 1e-12 && total < best->total - 1e-12))
      best = optimum{latest, total};
  });
  return best;
}

// Covering redundancy given the formation's non-redundant members: the most extra members
// arriving by T*, each capable of a needed action, keeping every needed action's count
// within max(u, the count before); then their least total start.
std::pair<int, double> brute_redundancy(const formation_input& in,
                                        const hulk::team::formation_result& f, double rho) {
  const std::size_t n = in.caps.size(), kc = in.requests.size();
  std::vector<int> fixed(n, -1);
  std::vector<std::array<int, num_actions>> base(kc, {0, 0, 0});
  for (std::size_t k = 0; k < kc; ++k)
    for (const auto& m : f.subteams[k])
      if (!m.redundant) {
        fixed[m.index] = static_cast<int>(k);
        for (std::size_t a = 0; a < num_actions; ++a)
          base[k][a] += in.caps[m.index].contains_index(a);
      }
  int most = 0;
  double least = 0;
  for_each_choice(n, kc, fixed, [&](const std::vector<int>& c) {
    auto count = base;
    int extra = 0;
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (c[i] < 0 || fixed[i] >= 0) continue;
      const std::size_t k = static_cast<std::size_t>(c[i]);
      const double t = in.start(static_cast<Eigen::Index>(i), c[i]);
      if (!(t <= f.latest_start)) return;
      bool useful = false;
      for (std::size_t a = 0; a < num_actions; ++a)
        if (in.caps[i].contains_index(a)) {
          ++count[k][a];
          useful = useful || in.requests[k].lower[a] > 0;
        }
      if (!useful) return;
      ++extra;
      total += t;
    }
    for (std::size_t k = 0; k < kc; ++k)
      for (std::size_t a = 0; a < num_actions; ++a)
        if (in.requests[k].lower[a] > 0 &&
            count[k][a] > std::max(upper_of(in, k, a, rho), base[k][a]))
          return;
    if (extra > most || (extra == most && total < least - 1e-12)) {
      most = extra;
      least = total;
    }
  });
  return {most, least};
}

// Roles: each member takes one action it can perform; counts by role within [l, u].
std::optional<optimum> brute_roles(const formation_input& in, double rho) {
  const std::size_t n = in.caps.size(), kc = in.requests.size();
  const auto pinned_to = pinned_of(in);
  std::vector<std::vector<std::pair<int, int>>> options(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (pinned_to[i] < 0) options[i].push_back({-1, -1});
    for (std::size_t k = 0; k < kc; ++k) {
      if (pinned_to[i] >= 0 && pinned_to[i] != static_cast<int>(k)) continue;
      bool any = false;
      for (std::size_t a = 0; a < num_actions; ++a)
        if (in.caps[i].contains_index(a) && in.requests[k].lower[a] > 0) {
          options[i].push_back({static_cast<int>(k), static_cast<int>(a)});
          any = true;
        }
      if (pinned_to[i] >= 0 && !any) options[i].push_back({static_cast<int>(k), -1});
    }
  }
  std::optional<optimum> best;
  std::vector<std::size_t> idx(n, 0);
  for (;;) {
    std::vector<std::array<int, num_actions>> count(kc, {0, 0, 0});
    double latest = 0, total = 0;
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) {
      const auto [k, a] = options[i][idx[i]];
      if (k < 0) continue;
      const double t = in.start(static_cast<Eigen::Index>(i), k);
      if (!(t < infinity)) ok = false;
      latest = std::max(latest, t);
      total += t;
      if (a >= 0) ++count[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)];
    }
    for (std::size_t k = 0; k < kc && ok; ++k)
      for (std::size_t a = 0; a < num_actions; ++a) {
        const int l = in.requests[k].lower[a];
        if (count[k][a] < l || count[k][a] > std::max(l, upper_of(in, k, a, rho))) ok = false;
      }
    if (ok && (!best || latest < best->latest - 1e-12 ||
               (std::abs(latest - best->latest) <= 1e-12 && total < best->total - 1e-12)))
      best = optimum{latest, total};
    std::size_t p = 0;
    while (p < n && ++idx[p] == options[p].size()) idx[p++] = 0;
    if (p == n) break;
  }
  return best;
}

// Structural checks every formation must pass.
void check_structure(const formation_input& in, const hulk::team::formation_result& f, double rho,
                     formation_semantics sem) {
  ASSERT_EQ(f.subteams.size(), in.requests.size());
  std::vector<int> seen(in.caps.size(), 0);
  const auto pinned_to = pinned_of(in);
  std::size_t redundant = 0;
  for (std::size_t k = 0; k < f.subteams.size(); ++k) {
    std::array<int, num_actions> cover{0, 0, 0}, roles{0, 0, 0};
    for (const auto& m : f.subteams[k]) {
      ASSERT_LT(m.index, in.caps.size());
      EXPECT_EQ(m.agent, in.ids[m.index]);
      EXPECT_EQ(seen[m.index]++, 0) << "agent " << m.agent << " in two subteams";
      EXPECT_EQ(f.subteam_of[m.index], static_cast<int>(k));
      EXPECT_EQ(m.start,
                in.start(static_cast<Eigen::Index>(m.index), static_cast<Eigen::Index>(k)));
      EXPECT_LT(m.start, infinity) << "an agent that cannot get there was counted";
      EXPECT_EQ(m.pinned, pinned_to[m.index] == static_cast<int>(k));
      if (m.redundant) {
        ++redundant;
        EXPECT_LE(m.start, f.latest_start) << "redundancy delayed the subteam";
      } else {
        EXPECT_LE(m.start, f.latest_start);
      }
      for (std::size_t a = 0; a < num_actions; ++a) cover[a] += in.caps[m.index].contains_index(a);
      if (sem == formation_semantics::roles && in.requests[k].lower[m.role] > 0) {
        EXPECT_TRUE(in.caps[m.index].contains_index(m.role));
        ++roles[m.role];
      }
    }
    for (std::size_t i : in.requests[k].pinned)
      EXPECT_EQ(f.subteam_of[i], static_cast<int>(k)) << "pinned member lost";
    for (std::size_t a = 0; a < num_actions; ++a) {
      const int l = in.requests[k].lower[a];
      if (sem == formation_semantics::covering)
        EXPECT_GE(cover[a], l);
      else {
        EXPECT_GE(roles[a], l);
        EXPECT_LE(roles[a], std::max(l, upper_of(in, k, a, rho)));
      }
    }
  }
  EXPECT_EQ(redundant, f.redundant);
}

TEST(CoveringFormation, MatchesBruteForceOnTinyFleets) {
  std::mt19937 rng(5);
  int feasible = 0, infeasible = 0, with_extra = 0;
  const int reps = 240 / HULK_TEST_CASE_DIVISOR;
  for (int rep = 0; rep < reps; ++rep) {
    const int n = 3 + rep % 5;   // 3..7 agents
    const int kc = 1 + rep % 3;  // 1..3 subteams
    const formation_input in = random_input(rng, n, kc, 2, rep % 2 == 1);
    const auto truth = brute_covering(in);
    for (double rho : {0.0, 0.5, 1.0}) {
      const auto f = form_subteams(in, {.redundancy = rho});
      if (!truth) {
        EXPECT_EQ(f.status, hulk::status::infeasible) << "instance " << rep;
        EXPECT_FALSE(f.message.empty());
        continue;
      }
      ASSERT_EQ(f.status, hulk::status::optimal) << "instance " << rep;
      EXPECT_DOUBLE_EQ(f.latest_start, truth->latest) << "instance " << rep;
      EXPECT_NEAR(f.total_start, truth->total, 1e-9) << "instance " << rep;
      check_structure(in, f, rho, formation_semantics::covering);
      const auto [most, least] = brute_redundancy(in, f, rho);
      EXPECT_EQ(static_cast<int>(f.redundant), most) << "instance " << rep << " rho " << rho;
      double extra_total = 0;
      for (const auto& s : f.subteams)
        for (const auto& m : s) extra_total += m.redundant ? m.start : 0.0;
      EXPECT_NEAR(extra_total, least, 1e-9) << "instance " << rep << " rho " << rho;
      with_extra += most > 0;
    }
    (truth ? feasible : infeasible) += 1;
  }
  EXPECT_GT(feasible, reps / 4);
  EXPECT_GT(infeasible, reps / 20);
  EXPECT_GT(with_extra, reps / 10);
}

TEST(CoveringFormation, LargerFleetsAgreeWithBruteForceOnTheCore) {
  // 8 agents, 2 subteams, up to 3 per action: (2+1)^8 choices, fine for brute force.
  std::mt19937 rng(8);
  for (int rep = 0; rep < 12 / HULK_TEST_CASE_DIVISOR + 2; ++rep) {
    const formation_input in = random_input(rng, 8, 2, 3, rep % 2 == 0);
    const auto truth = brute_covering(in);
    const auto f = form_subteams(in, {.redundancy = 0.0});
    if (!truth) {
      EXPECT_EQ(f.status, hulk::status::infeasible);
      continue;
    }
    ASSERT_EQ(f.status, hulk::status::optimal);
    EXPECT_DOUBLE_EQ(f.latest_start, truth->latest);
    EXPECT_NEAR(f.total_start, truth->total, 1e-9);
  }
}

TEST(RoleFormation, MatchesBruteForceOnTinyFleets) {
  std::mt19937 rng(6);
  int feasible = 0;
  const int reps = 120 / HULK_TEST_CASE_DIVISOR;
  for (int rep = 0; rep < reps; ++rep) {
    const formation_input in = random_input(rng, 3 + rep % 4, 1 + rep % 3, 2, rep % 2 == 1);
    const auto truth = brute_roles(in, 0.0);
    const auto f = form_subteams(in, {.semantics = formation_semantics::roles, .redundancy = 0.0});
    if (!truth) {
      EXPECT_EQ(f.status, hulk::status::infeasible) << "instance " << rep;
      continue;
    }
    ++feasible;
    ASSERT_EQ(f.status, hulk::status::optimal) << "instance " << rep;
    EXPECT_DOUBLE_EQ(f.latest_start, truth->latest) << "instance " << rep;
    EXPECT_NEAR(f.total_start, truth->total, 1e-5) << "instance " << rep;
    check_structure(in, f, 0.0, formation_semantics::roles);
  }
  EXPECT_GT(feasible, reps / 12);
}

// Issue 8, point 1: a SCENARIO delivery task (3 x delivery, 3 x grasping) needs three type-C
// agents under covering; the role reading needs six and fails with three.
TEST(CoveringFormation, MultiCapableAgentsCountForEveryActionTheyCanPerform) {
  std::vector<agent> fleet(3);
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    fleet[i].id = agent_id{i};
    fleet[i].caps = capability_set{action_id{1u}, action_id{2u}};
  }
  subteam_request r;
  r.lower[1] = 3;
  r.lower[2] = 3;
  const std::vector<Eigen::Vector2d> where{Eigen::Vector2d(3, 0)};
  const auto in = hulk::team::make_formation_input(
      std::span<const agent>(fleet), {r}, std::span<const Eigen::Vector2d>(where), num_actions);
  const auto covering = form_subteams(in);
  ASSERT_EQ(covering.status, hulk::status::optimal);
  EXPECT_EQ(covering.subteams[0].size(), 3u);
  EXPECT_DOUBLE_EQ(covering.latest_start, 2.0);  // 3 m at 1.5 m/s
  const auto roles = form_subteams(in, {.semantics = formation_semantics::roles});
  EXPECT_EQ(roles.status, hulk::status::infeasible);
}

// Issue 8, point 2 (formation side): an agent that can never be there is never counted, and
// T* is never infinite.
TEST(CoveringFormation, InfiniteStartTimesAreNeverCounted) {
  std::vector<agent> fleet(3);
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    fleet[i].id = agent_id{i};
    fleet[i].caps = capability_set{action_id{0u}};
  }
  fleet[1].free_at = infinity;
  fleet[2].free_at = infinity;
  std::vector<subteam_request> rs(3);
  for (auto& r : rs) r.lower[0] = 1;
  const std::vector<Eigen::Vector2d> where(3, Eigen::Vector2d(1.5, 0));
  const auto in = hulk::team::make_formation_input(std::span<const agent>(fleet), rs,
                                                   std::span<const Eigen::Vector2d>(where), 1);
  for (auto sem : {formation_semantics::covering, formation_semantics::roles}) {
    const auto f = form_subteams(in, {.semantics = sem});
    EXPECT_EQ(f.status, hulk::status::infeasible);
  }
  rs.resize(1);
  const std::vector<Eigen::Vector2d> one(1, Eigen::Vector2d(1.5, 0));
  const auto in1 = hulk::team::make_formation_input(std::span<const agent>(fleet), rs,
                                                    std::span<const Eigen::Vector2d>(one), 1);
  const auto f = form_subteams(in1);
  ASSERT_EQ(f.status, hulk::status::optimal);
  ASSERT_EQ(f.subteams[0].size(), 1u);
  EXPECT_EQ(f.subteams[0][0].agent, agent_id{0u});
  EXPECT_DOUBLE_EQ(f.latest_start, 1.0);
}

// Issue 8, point 4 (formation side): eq. (9) clamps the availability to the clock.
TEST(CoveringFormation, StartTimesUseTheClock) {
  std::vector<agent> fleet(1);
  fleet[0].caps = capability_set{action_id{0u}};
  subteam_request r;
  r.lower[0] = 1;
  const std::vector<Eigen::Vector2d> where{Eigen::Vector2d(3, 0)};
  const auto in = hulk::team::make_formation_input(
      std::span<const agent>(fleet), {r}, std::span<const Eigen::Vector2d>(where), 1, 100.0);
  const auto f = form_subteams(in);
  ASSERT_EQ(f.status, hulk::status::optimal);
  EXPECT_DOUBLE_EQ(f.latest_start, 102.0);
}

TEST(CoveringFormation, UnavailableAgentsAreNeverRecruited) {
  std::mt19937 rng(3);
  std::vector<agent> fleet(20);
  std::vector<agent_id> out;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    fleet[i].id = agent_id{i};
    fleet[i].caps = random_caps(rng);
    const double x = static_cast<double>(rng() % 30);
    const double y = static_cast<double>(rng() % 25);
    fleet[i].pos = fleet[i].free_pos = Eigen::Vector2d(x, y);
    if (i % 2 == 0) out.push_back(fleet[i].id);
  }
  std::vector<subteam_request> rs(2);
  rs[0].lower[0] = 2;
  rs[1].lower[1] = 2;
  rs[1].lower[2] = 1;
  const std::vector<Eigen::Vector2d> where{Eigen::Vector2d(5, 5), Eigen::Vector2d(20, 20)};
  const auto in = hulk::team::make_formation_input(
      std::span<const agent>(fleet), rs, std::span<const Eigen::Vector2d>(where), num_actions, 0.0,
      hulk::straight_line_navigation{}, std::span<const agent_id>(out));
  const auto f = form_subteams(in);
  ASSERT_EQ(f.status, hulk::status::optimal);
  for (const auto& s : f.subteams)
    for (const auto& m : s) EXPECT_EQ(m.agent.value() % 2, 1u);
}

TEST(CoveringFormation, PinnedMembersStayAndCount) {
  formation_input in;
  in.num_actions = 2;
  in.ids = {agent_id{7u}, agent_id{8u}, agent_id{9u}};
  in.caps = {capability_set{action_id{0u}, action_id{1u}}, capability_set{action_id{0u}},
             capability_set{action_id{1u}}};
  in.start.resize(3, 2);
  in.start << 9.0, 1.0,  //
      1.0, 1.0,          //
      1.0, 1.0;
  subteam_request a, b;
  a.lower[0] = 1;
  a.lower[1] = 1;
  a.pinned = {0};  // agent 7 covers both and stays, although it is the latest
  b.lower[0] = 1;
  in.requests = {a, b};
  const auto f = form_subteams(in, {.redundancy = 0.0});
  ASSERT_EQ(f.status, hulk::status::optimal);
  ASSERT_EQ(f.subteams[0].size(), 1u);
  EXPECT_TRUE(f.subteams[0][0].pinned);
  EXPECT_EQ(f.subteams[0][0].agent, agent_id{7u});
  ASSERT_EQ(f.subteams[1].size(), 1u);
  EXPECT_EQ(f.subteams[1][0].agent, agent_id{8u});
  EXPECT_DOUBLE_EQ(f.latest_start, 9.0);
  // A pinned member that cannot reach the next region makes the formation infeasible.
  in.start(0, 0) = infinity;
  EXPECT_EQ(form_subteams(in).status, hulk::status::infeasible);
}

TEST(Formation, MalformedInputThrows) {
  formation_input in;
  in.num_actions = 1;
  in.ids = {agent_id{1u}, agent_id{1u}};
  in.caps = {capability_set{action_id{0u}}, capability_set{action_id{0u}}};
  in.start = Eigen::MatrixXd::Zero(2, 1);
  in.requests.resize(1);
  EXPECT_THROW((void)form_subteams(in), hulk::invalid_argument);  // repeated id
  in.ids[1] = agent_id{2u};
  in.start(1, 0) = std::nan("");
  EXPECT_THROW((void)form_subteams(in), hulk::invalid_argument);  // NaN start
  in.start(1, 0) = 0;
  in.requests[0].pinned = {5};
  EXPECT_THROW((void)form_subteams(in), hulk::invalid_argument);  // pinned out of range
  in.requests[0].pinned = {0};
  in.requests.push_back(in.requests[0]);
  in.start = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_THROW((void)form_subteams(in), hulk::invalid_argument);  // pinned twice
  in.requests[1].pinned.clear();
  in.start = Eigen::MatrixXd::Zero(2, 1);
  EXPECT_THROW((void)form_subteams(in), hulk::invalid_argument);  // matrix size
}

// The paper's formulation with roles as a 0-1 MILP: b_ika for a in A_i; sum_{k,a} b_ika <= 1;
// l_ka <= sum_i b_ika <= u_ka; T >= t_ik b_ika; min T; then, with b_ika = 0 where
// t_ik > T*, min sum t_ik b_ika.
optimum milp_roles(const formation_input& in, bool& feasible) {
  using namespace hulk::milp;
  const std::size_t n = in.caps.size(), kc = in.requests.size();
  auto build = [&](std::optional<double> tmax) {
    model_builder b("formation");
    const auto T = b.add_variable({.lower = 0, .upper = infinity, .cost = tmax ? 0.0 : 1.0});
    std::vector<std::vector<term>> agent_rows(n);
    std::vector<std::vector<term>> slot_rows(kc * num_actions);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < kc; ++k)
        for (std::size_t a = 0; a < num_actions; ++a) {
          const double t = in.start(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
          if (!in.caps[i].contains_index(a) || in.requests[k].lower[a] == 0 || !(t < infinity))
            continue;
          const bool allowed = !tmax || t <= *tmax + 1e-9;
          const auto v = b.add_variable(
              {.upper = allowed ? 1.0 : 0.0, .cost = tmax ? t : 0.0, .integer = true});
          agent_rows[i].push_back({v, 1});
          slot_rows[k * num_actions + a].push_back({v, 1});
          if (!tmax) b.add_row(-infinity, {{v, t}, {T, -1}}, 0);
        }
    for (auto& r : agent_rows)
      if (!r.empty()) b.add_row(-infinity, r, 1);
    for (std::size_t k = 0; k < kc; ++k)
      for (std::size_t a = 0; a < num_actions; ++a) {
        const double l = in.requests[k].lower[a];
        if (l == 0) continue;
        b.add_row(l, slot_rows[k * num_actions + a], l);
      }
    return b.build();
  };
  const auto r1 = solve(build(std::nullopt));
  if (r1.status == hulk::status::infeasible) {
    feasible = false;
    return {};
  }
  feasible = true;
  EXPECT_EQ(r1.status, hulk::status::optimal);
  const auto r2 = solve(build(r1.objective));
  EXPECT_EQ(r2.status, hulk::status::optimal);
  return {r1.objective, r2.objective};
}

TEST(RoleFormation, MatchesPlainMilpOnRandomFleets) {
  std::mt19937 rng(21);
  int checked = 0;
  // Under the sanitizers (HULK_TEST_CASE_DIVISOR > 1) the fleets stop at 30 agents: the
  // reference MILP at 40..60 agents takes minutes there.
  const int sizes = HULK_TEST_CASE_DIVISOR > 1 ? 3 : 6;
  for (int rep = 0; rep < 16; ++rep) {
    const int n = 10 + 10 * (rep % sizes);
    const int subteams = n <= 30 ? 1 + rep % 3 : 1 + rep % 2;
    const formation_input in = random_input(rng, n, subteams, 3 + rep % 3, false);
    bool feasible = false;
    const optimum truth = milp_roles(in, feasible);
    const auto f = form_subteams(in, {.semantics = formation_semantics::roles, .redundancy = 0.0});
    if (!feasible) {
      EXPECT_EQ(f.status, hulk::status::infeasible) << "instance " << rep;
      continue;
    }
    ++checked;
    ASSERT_EQ(f.status, hulk::status::optimal) << "instance " << rep;
    EXPECT_NEAR(f.latest_start, truth.latest, 1e-6) << "instance " << rep;
    EXPECT_NEAR(f.total_start, truth.total, 1e-4) << "instance " << rep;
  }
  EXPECT_GT(checked, 8);
}

// Covering is never worse than roles: every role formation is a covering one.
TEST(CoveringFormation, NeverLaterThanRoles) {
  std::mt19937 rng(31);
  int strictly = 0;
  for (int rep = 0; rep < 60 / HULK_TEST_CASE_DIVISOR; ++rep) {
    const formation_input in = random_input(rng, 30, 1 + rep % 4, 3, rep % 3 == 0);
    const auto roles = form_subteams(in, {.semantics = formation_semantics::roles});
    const auto cover = form_subteams(in);
    if (roles.status != hulk::status::optimal) continue;
    ASSERT_EQ(cover.status, hulk::status::optimal) << "instance " << rep;
    check_structure(in, cover, 0.5, formation_semantics::covering);
    EXPECT_LE(cover.latest_start, roles.latest_start);
    if (cover.latest_start == roles.latest_start) {
      EXPECT_LE(cover.total_start, roles.total_start + 1e-9);
    }
    strictly += cover.latest_start < roles.latest_start;
  }
  EXPECT_GT(strictly, 0);
}

}  // namespace
