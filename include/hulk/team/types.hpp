#pragma once
/// @file
/// The vocabulary of subteam formation (paper, Sec. III-A.3): what is asked (one request per
/// subteam of the chosen assignment: per-action lower and upper bounds, members that stay),
/// the fleet as formation sees it (plain data: capabilities and the start times t_ik of
/// eq. 9), and the answer (members by `agent_id`, their start times, T* and the total).
///
/// Semantics of the bounds (`formation_semantics`):
///  - `covering` (the default, paper eq. 7 read per action): subteam k has at least l_k^a
///    members *capable of* a, for every action a. A member capable of several actions counts
///    for each of them, because a subteam performs its task's subtasks one after another:
///    three type-C agents (delivery + grasping) serve a task needing 3 x delivery and
///    3 x grasping.
///  - `roles`: each member is recruited for one action (its role) and counts for that one
///    only, so the task above needs six agents. Kept for fleets whose agents cannot switch
///    actions within a task (a tool or payload fitted per task); it is never smaller than
///    the covering formation, and feasible only if distinct agents cover all lower bounds.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"

namespace hulk::team {

enum class formation_semantics {
  covering,  ///< A member counts for every action it can perform (the default).
  roles,     ///< A member counts for the one action it is recruited for.
};

struct formation_options {
  formation_semantics semantics = formation_semantics::covering;
  /// rho: u_k^a = round((1 + rho) l_k^a) for the requests whose `upper` is left all zero.
  double redundancy = 0.5;
  /// Step 3: extra members up to the upper bounds, none arriving after T*.
  bool fill_redundancy = true;
};

/// One subteam to form.
struct subteam_request {
  capacity_vector lower{};  ///< l_k^a: members needed per action (the capacity m_k, eq. 6)
  /// u_k^a; entries below `lower` are raised to it. Left all zero, it is derived from
  /// `formation_options::redundancy`. Under `covering` it bounds the members capable of a
  /// (for the actions the subteam needs); under `roles`, the members recruited for a.
  capacity_vector upper{};
  /// Members that stay (an existing subteam being extended, paper Alg. 1: executing
  /// assignments remain). They count toward the bounds, are never given to another
  /// subteam, and their start times enter T* like any member's. Indices into the fleet.
  std::vector<std::size_t> pinned{};
};

/// The fleet as formation sees it: plain data, one row per agent.
struct formation_input {
  std::size_t num_actions = 0;
  std::vector<agent_id> ids{};         ///< Per agent (distinct).
  std::vector<capability_set> caps{};  ///< A_i per agent.
  /// start(i, k) = t_ik (eq. 9): when agent i can start subteam k's first task; infinity
  /// when it cannot get there (never counted for k). Rows: agents, columns: requests.
  Eigen::MatrixXd start{};
  std::vector<subteam_request> requests{};
};

struct member {
  agent_id agent{};
  std::size_t index = 0;   ///< Row of the agent in `formation_input`.
  time_point start = 0.0;  ///< t_ik
  bool redundant = false;  ///< Recruited in step 3, beyond the lower bounds.
  bool pinned = false;     ///< Stayed from the existing subteam.
  /// Under `roles`: the action the member was recruited for; under `covering`: the
  /// smallest needed action it can perform (informative only; it serves all of them).
  std::size_t role = 0;
};

/// `status`: optimal (the lexicographic optimum: least T*, then least total start of the
/// members meeting the lower bounds, then the most redundant members, then their least
/// total start), or infeasible when no formation meets every lower bound (see `message`).
struct [[nodiscard]] formation_result {
  hulk::status status = hulk::status::infeasible;
  std::vector<std::vector<member>> subteams{};  ///< Per request, by increasing agent row.
  std::vector<int> subteam_of{};                ///< Per agent row: its request, or -1.
  time_point latest_start = 0.0;  ///< T* over the non-redundant members (pinned included)
  double total_start = 0.0;       ///< Sum of their t_ik
  std::size_t redundant = 0;      ///< Members recruited in step 3
  std::size_t milp_solves = 0;    ///< Exact subproblems solved (0 when bounds settled it)
  std::string message{};
};

}  // namespace hulk::team
