#pragma once
/// @file
/// Travel times inside a subteam (paper, Sec. III-B: the plans are "formulated according to
/// the navigation model of each agent"): every travel time of the three strategies, and of the
/// world that executes their plans, comes from the problem's navigation model T_nav (eq. 8)
/// through `travel_time_of` below, which hands the model the user's own agent object. So a
/// roadmap given to Alg. 1 reaches local coordination and execution unchanged, and ground and
/// aerial agents can move differently.

#include <Eigen/Core>

#include <concepts>
#include <optional>
#include <string>
#include <type_traits>

#include "hulk/coordinate/types.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/units.hpp"
#include "hulk/task/navigation.hpp"

namespace hulk::coordinate {

/// The agent type a navigation model sees for an `agent_state<Dim, Data>`: the user's `Data`,
/// or the state itself when `Data` is void.
template <int Dim, class Data>
using navigation_agent_t = std::conditional_t<std::is_void_v<Data>, agent_state<Dim, void>, Data>;

/// The agent object a navigation model sees for `a` (`*a.data`, or `a` when Data is void).
template <int Dim, class Data>
[[nodiscard]] const navigation_agent_t<Dim, Data>& navigation_agent(
    const agent_state<Dim, Data>& a) noexcept {
  if constexpr (std::is_void_v<Data>)
    return a;
  else
    return *a.data;
}

/// T_nav(from, to) of agent `a` under `nav` (`hulk::travel_time` with the agent object the
/// model sees). Throws `hulk::invalid_argument` when the model answers NaN or a negative time.
template <class Nav, int Dim, class Data>
[[nodiscard]] duration travel_time_of(const Nav& nav, const agent_state<Dim, Data>& a,
                                      const Eigen::Matrix<double, Dim, 1>& from,
                                      const Eigen::Matrix<double, Dim, 1>& to) {
  const duration d = hulk::travel_time(nav, navigation_agent(a), from, to);
  if (!(d >= 0.0))
    throw invalid_argument("navigation model: travel time " + std::to_string(d) + " for agent " +
                           std::to_string(a.id.value()) +
                           " (must be >= 0, or infinity for unreachable)");
  return d;
}

namespace detail {

/// True when `Nav` answers from the speed only (no agent-aware form), so that agents of one
/// maximum speed have one travel function (the dispatch rule of `hulk::travel_time`).
template <class Nav, class A, class P>
concept speed_only_navigation = !requires(const Nav& nav, const A& a, const P& p) {
  nav.travel_time(a, p, p);
};

/// The problem's navigation model: `*p.nav`, or a default-constructed `Nav` when it is null.
/// Not copyable (it may own the default).
template <class Nav>
class navigation_ref {
 public:
  navigation_ref(const Nav* given, const char* who) {
    if (given != nullptr) {
      nav_ = given;
    } else if constexpr (std::default_initializable<Nav>) {
      own_.emplace();
      nav_ = &*own_;
    } else {
      throw invalid_argument(std::string(who) +
                             ": the problem has no navigation model, and its type has no default");
    }
  }
  navigation_ref(const navigation_ref&) = delete;
  navigation_ref& operator=(const navigation_ref&) = delete;
  [[nodiscard]] const Nav& get() const noexcept { return *nav_; }

 private:
  std::optional<Nav> own_{};
  const Nav* nav_ = nullptr;
};

/// Validates, where a problem enters a strategy, what the strategies then trust: a duration
/// function, and the user's agent object behind every agent state.
template <class Problem>
void check_problem(const Problem& p, const char* who) {
  if (p.eta == nullptr)
    throw invalid_argument(std::string(who) + ": the problem has no duration function");
  if constexpr (!std::is_void_v<typename Problem::agent_data>)
    for (const auto& a : p.agents)
      if (a.data == nullptr)
        throw invalid_argument(std::string(who) + ": agent " + std::to_string(a.id.value()) +
                               " carries no user agent (`data` is null)");
}

}  // namespace detail
}  // namespace hulk::coordinate
