#pragma once
/// @file
/// Can a node of the assignment search be formed? (Alg. 1 runs the subteam formation of
/// Sec. III-A.3 on its best assignment; an assignment no formation can serve is useless.)
///
/// A node's subteams each need their capacity covered by distinct usable agents that can
/// reach the subteam's first new region (finite eq. 9 arrival); an extended existing
/// subteam keeps its members (they count for it and for nobody else) and must be able to
/// take them to its next region. The answer is exactly formation's feasibility with no
/// deadline (`team::can_cover`), asked on classes of interchangeable agents built once.
///
/// Formability is monotone along the search tree (a child adds a subteam, raises a
/// capacity, or extends an existing subteam, which pins its members): once a node cannot
/// be formed, no descendant can, so the search prunes it. Answers are cached by the node's
/// multiset of (existing subteam, first task, requirement).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "hulk/assign/detail/problem.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/units.hpp"
#include "hulk/team/feasibility.hpp"

namespace hulk::assign::detail {

/// One subteam of a node, as formability sees it.
struct demand {
  int existing = -1;      ///< Existing subteam index, or -1 for a new subteam
  int first = -1;         ///< Its first new task (search index)
  capacity_vector req{};  ///< The largest requirement over its new tasks (eq. 6)
  friend bool operator<(const demand& a, const demand& b) {
    for (std::size_t q = 0; q < max_capacity_actions; ++q)
      if (a.req[q] != b.req[q]) return a.req[q] < b.req[q];
    return std::tie(a.existing, a.first) < std::tie(b.existing, b.first);
  }
};

template <class P>
class formability_oracle {
 public:
  /// Groups the usable agents once into classes with the same capabilities, the same
  /// existing subteam (or none) and the same set of reachable task regions.
  explicit formability_oracle(const search_problem<P>& p) : p_(p) {
    const std::size_t nt = p.tasks.size();
    words_ = (nt + 63) / 64;
    std::map<std::vector<std::uint64_t>, std::size_t> index;
    std::vector<std::uint64_t> key(words_ + 2);
    for (std::size_t r = 0; r < p.agents.size(); ++r) {
      std::fill(key.begin(), key.end(), 0);
      key[0] = p.agents[r].caps.mask();
      key[1] = static_cast<std::uint64_t>(p.agents[r].existing + 1);
      for (std::size_t t = 0; t < nt; ++t)
        if (p.arrival(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) < infinity)
          key[2 + t / 64] |= std::uint64_t{1} << (t % 64);
      auto [it, fresh] = index.emplace(key, classes_.size());
      if (fresh)
        classes_.push_back({key[0], p.agents[r].existing, {key.begin() + 2, key.end()}, {}});
      classes_[it->second].rows.push_back(r);
    }
    members_reach_.assign(p.subteams.size(), std::vector<char>(nt, 1));
    for (std::size_t k = 0; k < p.subteams.size(); ++k)
      for (std::size_t r : p.subteams[k].members)
        for (std::size_t t = 0; t < nt; ++t)
          if (!(p.arrival(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) < infinity))
            members_reach_[k][t] = 0;
  }

  /// True when the subteams `d` can be formed at once. `d` is reordered.
  bool formable(std::vector<demand>& d) {
    std::sort(d.begin(), d.end());
    key_.clear();
    for (const demand& x : d) {
      key_.append(reinterpret_cast<const char*>(&x.existing), sizeof x.existing);
      key_.append(reinterpret_cast<const char*>(&x.first), sizeof x.first);
      for (std::size_t a = 0; a < p_.num_actions; ++a) {
        key_.push_back(static_cast<char>(x.req[a] & 0xffu));
        key_.push_back(static_cast<char>(x.req[a] >> 8));
      }
    }
    const auto it = cache_.find(key_);
    if (it != cache_.end()) return it->second;
    ++checks_;
    const bool ok = decide(d);
    cache_.emplace(key_, ok);
    return ok;
  }
  [[nodiscard]] std::size_t checks() const noexcept { return checks_; }

 private:
  struct agent_class {
    std::uint64_t caps;
    int existing;
    std::vector<std::uint64_t> reach;  ///< Bit t: every agent of the class can reach task t
    std::vector<std::size_t> rows;
  };

  [[nodiscard]] static bool reaches(const agent_class& c, int task) {
    return ((c.reach[static_cast<std::size_t>(task) / 64] >>
             (static_cast<std::size_t>(task) % 64)) &
            1u) != 0;
  }

  bool decide(const std::vector<demand>& d) {
    const std::size_t nk = d.size(), na = p_.num_actions;
    const bool covering = p_.semantics == team::formation_semantics::covering;
    std::vector<int> extended_as(p_.subteams.size(), -1);
    need_.assign(nk, {});
    for (std::size_t k = 0; k < nk; ++k) {
      need_[k] = d[k].req;
      if (d[k].existing < 0) continue;
      const auto e = static_cast<std::size_t>(d[k].existing);
      if (!members_reach_[e][static_cast<std::size_t>(d[k].first)])
        return false;  // a member cannot follow
      extended_as[e] = static_cast<int>(k);
      if (covering) {  // the members already count for it
        const auto& have = p_.subteams[e].members_cap;
        for (std::size_t a = 0; a < na; ++a)
          need_[k][a] = need_[k][a] > have[a]
                            ? static_cast<capacity_vector::value_type>(need_[k][a] - have[a])
                            : 0;
      }
    }
    // Classes for this node: under covering the members of extended subteams are counted
    // already; under roles they may join their own subteam only.
    classes_now_.clear();
    for (const agent_class& c : classes_) {
      const int own = c.existing >= 0 ? extended_as[static_cast<std::size_t>(c.existing)] : -1;
      if (covering && own >= 0) continue;
      team::agent_class cl;
      cl.caps = capability_set::from_mask(c.caps);
      cl.count = c.rows.size();
      cl.may_join.assign(nk, 0);
      bool any = false;
      for (std::size_t k = 0; k < nk; ++k) {
        if (own >= 0 && own != static_cast<int>(k)) continue;
        if (!reaches(c, d[k].first)) continue;
        cl.may_join[k] = 1;
        any = true;
      }
      if (any) classes_now_.push_back(std::move(cl));
    }
    return team::can_cover(classes_now_, need_, na, p_.semantics);
  }

  const search_problem<P>& p_;
  std::size_t words_ = 0;
  std::vector<agent_class> classes_;
  std::vector<std::vector<char>> members_reach_;
  std::vector<team::agent_class> classes_now_;
  std::vector<capacity_vector> need_;
  std::unordered_map<std::string, bool> cache_;
  std::string key_;
  std::size_t checks_ = 0;
};

}  // namespace hulk::assign::detail
