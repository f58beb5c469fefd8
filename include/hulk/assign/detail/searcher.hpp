#pragma once
/// @file
/// The branch and bound of Alg. 1 (paper, Sec. III-A.2, eqs. 4-8) over a built
/// `search_problem` (problem.hpp); see assign/search.hpp for the method and its bounds.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "hulk/assign/detail/formability.hpp"
#include "hulk/assign/detail/problem.hpp"
#include "hulk/assign/estimate.hpp"
#include "hulk/assign/types.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"

namespace hulk::assign::detail {

template <class P>
class searcher {
 public:
  searcher(const search_problem<P>& p, const search_options& opt) : p_(p), opt_(opt), oracle_(p) {
    const std::size_t n = p.tasks.size();
    assigned_.assign(n, 0);
    sub_of_.assign(n, -1);
    prev_.assign(n, -1);
    dependents_.assign(n, 0);
    start_.assign(n, 0.0);
    end_.assign(n, 0.0);
    lb_end_.assign(n, 0.0);
    macro_assigned_.assign(p.macros.size(), 0);
    memo_.assign(n, 0.0);
    stamp_.assign(n, 0);
    for (std::size_t k = 0; k < p.subteams.size(); ++k) {
      subteam s;
      s.existing = static_cast<int>(k);
      s.cap = p.subteams[k].members_cap;
      subs_.push_back(s);
    }
  }

  template <class Stop, class Observer>
  assignment_result run(std::size_t depth_target, std::size_t max_subteams, const Stop& stop,
                        Observer& obs) {
    depth_target_ = depth_target;
    max_subteams_ = max_subteams;
    best_per_k_.assign(max_subteams + 1, infinity);
    std::vector<int> order(p_.tasks.size());
    std::iota(order.begin(), order.end(), 0);
    static_order_ = order;
    std::sort(static_order_.begin(), static_order_.end(),
              [&](int a, int b) { return task(a).static_lb_end < task(b).static_lb_end; });
    work_order_ = order;
    std::sort(work_order_.begin(), work_order_.end(), [&](int a, int b) {
      return task(a).profile.total_work > task(b).profile.total_work;
    });
    // The least progress term of any leaf: all pending work but the depth_target largest.
    double top = 0.0;
    for (std::size_t q = 0; q < std::min(depth_target, work_order_.size()); ++q)
      top += task(work_order_[q]).profile.total_work;
    least_progress_ = std::max(p_.pending_work - top, 0.0) / p_.fleet_size;
    stopwatch watch;
    stopped_ = false;
    dfs(stop, obs);
    assignment_result out;
    out.stats = stats_;
    out.stats.formability_checks = oracle_.checks();
    out.stats.time_s = watch.elapsed();
    out.status = stopped_ ? stop_reason_
                          : (ranked_.empty() ? hulk::status::infeasible : hulk::status::optimal);
    out.ranked = ranked_;
    if (!ranked_.empty()) out.best = ranked_.front();
    out.best_per_k.assign(best_per_k_.begin() + 1, best_per_k_.end());
    return out;
  }

  [[nodiscard]] std::size_t deepest() const noexcept { return deepest_; }

 private:
  using task_t = typename search_problem<P>::task;
  struct subteam {
    capacity_vector cap{};  ///< What it holds of the fleet in eq. (7): its requirement, and for
                            ///< an existing subteam at least its members
    capacity_vector req{};  ///< m_k of eq. (6) over its new tasks
    int last = -1;
    int first = -1;
    std::size_t length = 0;  ///< New tasks
    int existing = -1;       ///< Index of the existing subteam, or -1 for a new one
  };
  struct undo {
    int macro;
    std::vector<int> targets;
    std::vector<capacity_vector> old_caps, old_reqs;
    std::vector<int> old_last;
    std::size_t old_num_subs, old_open;
    capacity_vector old_used;
  };

  [[nodiscard]] const task_t& task(int t) const { return p_.tasks[static_cast<std::size_t>(t)]; }
  [[nodiscard]] double travel(int from, int to) const { return p_.travel(from, to); }
  [[nodiscard]] double from_prefix(int k, int to) const { return p_.from_prefix(k, to); }

  // ---- timing ---------------------------------------------------------------------------
  [[nodiscard]] time_point gather_time(int t, const capacity_vector& m) const {
    const auto& g = task(t).gather;
    time_point out = 0.0;
    for (std::size_t a = 0; a < p_.num_actions; ++a) {
      if (m[a] == 0) continue;
      if (m[a] > g[a].size()) return infinity;
      out = std::max(out, g[a][m[a] - 1]);
    }
    return out;
  }

  /// Earliest start of t as the first new task of subteam k (eq. 8 with eq. 9 gathering).
  [[nodiscard]] time_point first_start(int t, const subteam& s) const {
    time_point g = gather_time(t, s.cap);
    if (s.existing >= 0) {
      const auto& e = p_.subteams[static_cast<std::size_t>(s.existing)];
      g = std::max(g, e.prefix_end + from_prefix(s.existing, t));
    }
    return g;
  }

  /// Re-times every assigned task in insertion order. With `bound`, durations use the most
  /// capacity each subteam could still reach (an admissible re-timing). Returns the makespan.
  double retime(bool bound, std::vector<double>& end) {
    double makespan = 0.0;
    for (int m : inserted_) {
      const auto& members = p_.macros[static_cast<std::size_t>(m)];
      double common = 0.0;
      for (int t : members) {
        const auto& tk = task(t);
        const subteam& s = subs_[static_cast<std::size_t>(sub_of_[static_cast<std::size_t>(t)])];
        double st = tk.ready_after;
        for (int q : tk.preds) st = std::max(st, end[static_cast<std::size_t>(q)]);
        const int prev = prev_[static_cast<std::size_t>(t)];
        if (prev < 0)
          st = std::max(st, first_start(t, s));
        else
          st = std::max(st, end[static_cast<std::size_t>(prev)] + travel(prev, t));
        start_[static_cast<std::size_t>(t)] = st;
        common = std::max(common, st);
      }
      for (int t : members) {
        const std::size_t k = static_cast<std::size_t>(sub_of_[static_cast<std::size_t>(t)]);
        const capacity_vector cap = bound ? reachable_capacity(k) : subs_[k].cap;
        const double d = estimate_duration(task(t).profile, cap);
        start_[static_cast<std::size_t>(t)] = common;
        end[static_cast<std::size_t>(t)] = common + d;
        makespan = std::max(makespan, end[static_cast<std::size_t>(t)]);
      }
    }
    return makespan;
  }

  /// The most capacity subteam k can reach in any descendant: at most the largest
  /// requirement of any task (or what it holds already), and eq. (7) leaves it at most what
  /// the other subteams do not use.
  [[nodiscard]] capacity_vector reachable_capacity(std::size_t k) const {
    capacity_vector c = p_.fleet;
    c -= used_;
    if (subs_[k].length > 0) c += subs_[k].cap;
    const capacity_vector grow = subs_[k].cap.max_with(p_.max_requirement);
    for (std::size_t a = 0; a < p_.num_actions; ++a) c[a] = std::min(c[a], grow[a]);
    return c;
  }

  /// Lower bound on xi over the leaves below the current node (lb_end_ holds its bound
  /// re-timing). A leaf adds r more tasks S; its makespan is at least the node's bound, the
  /// r-th smallest end bound e_t of the unassigned tasks, and e_t of the member of S that
  /// comes last in standalone-end order; its progress term is at least the unassigned work
  /// minus the r largest works among the tasks up to that member. The bound is the least of
  /// these over the possible last members, scanned in standalone-end order.
  double lower_bound(double bound_makespan) const {
    const std::size_t r = depth_target_ - depth_;
    const double work_left = std::max(p_.pending_work - assigned_work_, 0.0);
    if (r == 0) return bound_makespan + work_left / p_.fleet_size;
    const double base = std::max(bound_makespan, remaining_end_bound(r));
    if (!std::isfinite(base)) return infinity;
    double best = infinity;
    works_.clear();  // min-heap of the r largest works so far
    double top = 0.0;
    for (int t : static_order_) {
      if (assigned_[static_cast<std::size_t>(t)]) continue;
      const auto& tk = task(t);
      if (std::max(base, tk.static_lb_end) >= best) break;
      const double e = stamp_[static_cast<std::size_t>(t)] == bound_round_
                           ? memo_[static_cast<std::size_t>(t)]
                           : end_bound(t);
      if (!std::isfinite(e)) continue;
      const double w = tk.profile.total_work;
      if (works_.size() < r) {
        works_.push_back(w);
        std::push_heap(works_.begin(), works_.end(), std::greater<>());
        top += w;
      } else if (w > works_.front()) {
        top += w - works_.front();
        std::pop_heap(works_.begin(), works_.end(), std::greater<>());
        works_.back() = w;
        std::push_heap(works_.begin(), works_.end(), std::greater<>());
      }
      if (works_.size() == r)
        best = std::min(best, std::max(base, e) + std::max(work_left - top, 0.0) / p_.fleet_size);
    }
    return best;
  }

  /// A lower bound on the end of unassigned task t in any leaf below: in a new subteam only
  /// if eq. (7) still leaves room for its requirement (the room only shrinks further down),
  /// otherwise after the last task of a subteam that can still take it, or after an
  /// existing subteam's executing task. Infinite if it fits nowhere.
  [[nodiscard]] double end_bound(int t) const {
    const auto& tk = task(t);
    capacity_vector room = p_.fleet;
    room -= used_;
    const bool can_open = open_ < max_subteams_;
    if (can_open && tk.profile.requirement.fits_in(room)) return tk.static_lb_end;
    double e = infinity;
    for (std::size_t k = 0; k < subs_.size(); ++k) {
      const subteam& s = subs_[k];
      if (s.length == 0) {  // an existing subteam not extended yet
        if (!can_open || !s.cap.max_with(tk.profile.requirement).fits_in(room)) continue;
        e = std::min(e, p_.subteams[static_cast<std::size_t>(s.existing)].prefix_end +
                            from_prefix(s.existing, t));
        continue;
      }
      if (opt_.max_tasks_per_subteam > 0 && s.length >= opt_.max_tasks_per_subteam) continue;
      if (!tk.profile.requirement.fits_in(room + s.cap)) continue;  // eq. (7)
      e = std::min(e, lb_end_[static_cast<std::size_t>(s.last)] + travel(s.last, t));
    }
    return std::max(e + tk.min_duration, tk.static_lb_end);
  }

  /// The r-th smallest `end_bound` over the unassigned tasks (a leaf below places r of
  /// them). Infinite when fewer than r tasks can still be placed.
  double remaining_end_bound(std::size_t r) const {
    heap_.clear();
    ++bound_round_;  // end bounds computed here are reused by `lower_bound`
    for (int t : static_order_) {
      if (assigned_[static_cast<std::size_t>(t)]) continue;
      if (heap_.size() == r && task(t).static_lb_end >= heap_.front()) break;
      const double e = end_bound(t);
      memo_[static_cast<std::size_t>(t)] = e;
      stamp_[static_cast<std::size_t>(t)] = bound_round_;
      if (heap_.size() < r) {
        heap_.push_back(e);
        std::push_heap(heap_.begin(), heap_.end());
      } else if (e < heap_.front()) {
        std::pop_heap(heap_.begin(), heap_.end());
        heap_.back() = e;
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
    return heap_.size() < r ? infinity : heap_.front();
  }

  // ---- node changes ---------------------------------------------------------------------
  /// Places macro m with member i in subteam targets[i] (an index == subs_.size() or above
  /// opens new subteams in order). Returns false (changing nothing) if eq. (7), the number of
  /// subteams or the per-subteam task limit breaks.
  bool place(int m, std::span<const int> targets, undo& u) {
    const auto& members = p_.macros[static_cast<std::size_t>(m)];
    u.macro = m;
    u.targets.assign(targets.begin(), targets.end());
    u.old_num_subs = subs_.size();
    u.old_open = open_;
    u.old_used = used_;
    u.old_caps.clear();
    u.old_reqs.clear();
    u.old_last.clear();
    capacity_vector used = used_;
    std::size_t open = open_;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(targets[i]);
      const auto& req = task(members[i]).profile.requirement;
      if (k >= subs_.size()) {
        used += req;
        ++open;
        continue;
      }
      const subteam& s = subs_[k];
      if (opt_.max_tasks_per_subteam > 0 && s.length + 1 > opt_.max_tasks_per_subteam) return false;
      const capacity_vector merged = s.cap.max_with(req);
      if (s.length > 0)
        used -= s.cap;
      else
        ++open;
      used += merged;
    }
    if (open > max_subteams_ || !used.fits_in(p_.fleet)) return false;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const int t = members[i];
      const std::size_t k = static_cast<std::size_t>(targets[i]);
      if (k >= subs_.size()) subs_.emplace_back();
      subteam& s = subs_[k];
      u.old_caps.push_back(s.cap);
      u.old_reqs.push_back(s.req);
      u.old_last.push_back(s.last);
      const auto& req = task(t).profile.requirement;
      s.cap = s.cap.max_with(req);
      s.req = s.req.max_with(req);
      prev_[static_cast<std::size_t>(t)] = s.last;
      if (s.first < 0) s.first = t;
      s.last = t;
      ++s.length;
      sub_of_[static_cast<std::size_t>(t)] = static_cast<int>(k);
      assigned_[static_cast<std::size_t>(t)] = 1;
      assigned_work_ += task(t).profile.total_work;
      for (int q : task(t).preds) ++dependents_[static_cast<std::size_t>(q)];
    }
    used_ = used;
    open_ = open;
    macro_assigned_[static_cast<std::size_t>(m)] = 1;
    inserted_.push_back(m);
    depth_ += members.size();
    return true;
  }

  void unplace(const undo& u) {
    const auto& members = p_.macros[static_cast<std::size_t>(u.macro)];
    for (std::size_t i = members.size(); i-- > 0;) {
      const int t = members[i];
      subteam& s = subs_[static_cast<std::size_t>(u.targets[i])];
      s.cap = u.old_caps[i];
      s.req = u.old_reqs[i];
      s.last = u.old_last[i];
      --s.length;
      if (s.length == 0) s.first = -1;
      sub_of_[static_cast<std::size_t>(t)] = -1;
      prev_[static_cast<std::size_t>(t)] = -1;
      assigned_[static_cast<std::size_t>(t)] = 0;
      assigned_work_ -= task(t).profile.total_work;
      for (int q : task(t).preds) --dependents_[static_cast<std::size_t>(q)];
    }
    subs_.resize(u.old_num_subs);
    used_ = u.old_used;
    open_ = u.old_open;
    macro_assigned_[static_cast<std::size_t>(u.macro)] = 0;
    inserted_.pop_back();
    depth_ -= members.size();
  }

  /// Can the current node be formed (formability.hpp)?
  bool formable() {
    demands_.clear();
    for (const subteam& s : subs_)
      if (s.length > 0) demands_.push_back({s.existing, s.first, s.req});
    return oracle_.formable(demands_);
  }

  /// Canonical generation: the macro just placed must outrank every other removable one
  /// (all members last in their subteams, no assigned task depending on them).
  [[nodiscard]] bool canonical(int m) const {
    const int rank = p_.macro_rank[static_cast<std::size_t>(m)];
    for (const subteam& s : subs_) {
      if (s.last < 0) continue;
      const int u = task(s.last).macro;
      if (u == m || p_.macro_rank[static_cast<std::size_t>(u)] < rank) continue;
      bool removable = true;
      for (int t : p_.macros[static_cast<std::size_t>(u)]) {
        const int k = sub_of_[static_cast<std::size_t>(t)];
        if (subs_[static_cast<std::size_t>(k)].last != t ||
            dependents_[static_cast<std::size_t>(t)] > 0) {
          removable = false;
          break;
        }
      }
      if (removable) return false;
    }
    return true;
  }

  [[nodiscard]] bool ready(int m) const {
    if (macro_assigned_[static_cast<std::size_t>(m)]) return false;
    const auto& members = p_.macros[static_cast<std::size_t>(m)];
    if (depth_ + members.size() > depth_target_) return false;
    for (int t : members)
      for (int q : task(t).preds)
        if (!assigned_[static_cast<std::size_t>(q)]) return false;
    return true;
  }

  /// Every way to put the members of a macro into distinct subteams: existing ones
  /// (extended or not), or new ones opened in member order (new subteams are
  /// interchangeable).
  /// `out` holds the placements one after the other, one subteam per member each.
  void placements(int m, std::vector<int>& out) const {
    out.clear();
    const std::size_t g = p_.macros[static_cast<std::size_t>(m)].size();
    const int existing = static_cast<int>(subs_.size());
    std::vector<int> cur;
    std::vector<char> used(static_cast<std::size_t>(existing), 0);
    auto rec = [&](auto&& self, std::size_t i, int opened) -> void {
      if (i == g) {
        out.insert(out.end(), cur.begin(), cur.end());
        return;
      }
      for (int k = 0; k < existing; ++k) {
        if (used[static_cast<std::size_t>(k)]) continue;
        used[static_cast<std::size_t>(k)] = 1;
        cur.push_back(k);
        self(self, i + 1, opened);
        cur.pop_back();
        used[static_cast<std::size_t>(k)] = 0;
      }
      if (open_ + static_cast<std::size_t>(opened) < max_subteams_) {
        cur.push_back(existing + opened);
        self(self, i + 1, opened + 1);
        cur.pop_back();
      }
    };
    rec(rec, 0, 0);
  }

  /// Appending to subteam k cannot end before its last task's bound end (or its prefix),
  /// the travel, and the shortest possible duration.
  [[nodiscard]] double append_end_bound(std::size_t k, int t) const {
    const subteam& s = subs_[k];
    if (s.length == 0)
      return p_.subteams[static_cast<std::size_t>(s.existing)].prefix_end +
             from_prefix(s.existing, t) + task(t).min_duration;
    return parent_end_[static_cast<std::size_t>(s.last)] + travel(s.last, t) + task(t).min_duration;
  }

  // ---- the search -----------------------------------------------------------------------
  template <class Stop, class Observer>
  void dfs(const Stop& stop, Observer& obs) {
    if (stopped_) return;
    if (stop.should_stop(search_progress{stats_.nodes_expanded, stats_.nodes_generated})) {
      stopped_ = true;
      stop_reason_ = stop.reason();
      return;
    }
    deepest_ = std::max(deepest_, depth_);
    if (depth_ == depth_target_) {
      record_leaf(obs);
      return;
    }
    ++stats_.nodes_expanded;
    struct child {
      int macro;
      std::size_t targets;  // offset into `pool`
      double lb;
      double key;  // visiting order
    };
    std::vector<child> children;
    std::vector<int> options, pool;
    undo u;
    // A task can only be in a leaf that beats the limit if its standalone end plus the least
    // possible progress term does (see `least_progress_`).
    const double limit = global_limit();
    std::vector<double> parent_end(p_.tasks.size(), 0.0);
    retime(true, parent_end);
    parent_end_.swap(parent_end);
    for (int m = 0; m < static_cast<int>(p_.macros.size()); ++m) {
      if (!ready(m)) continue;
      bool hopeless = false;
      for (int t : p_.macros[static_cast<std::size_t>(m)])
        if (std::isfinite(limit) && task(t).static_lb_end + least_progress_ >= limit)
          hopeless = true;
      if (hopeless) {
        ++stats_.nodes_pruned;
        continue;
      }
      placements(m, options);
      const std::size_t g = p_.macros[static_cast<std::size_t>(m)].size();
      for (std::size_t o = 0; o < options.size(); o += g) {
        const std::span<const int> targets(options.data() + o, g);
        bool dead = false;
        for (std::size_t i = 0; i < targets.size() && !dead; ++i) {
          const std::size_t k = static_cast<std::size_t>(targets[i]);
          if (k < subs_.size())
            dead =
                std::isfinite(limit) &&
                append_end_bound(k, p_.macros[static_cast<std::size_t>(m)][i]) + least_progress_ >=
                    limit;
        }
        if (dead) {
          ++stats_.nodes_pruned;
          continue;
        }
        if (!place(m, targets, u)) continue;
        ++stats_.nodes_generated;
        if (canonical(m)) {
          if (!formable()) {
            ++stats_.unformable;
          } else {
            const double bms = retime(true, lb_end_);
            const double lb = lower_bound(bms);
            // Visit first the children whose own schedule ends earliest: the bound favours
            // leaving quick tasks for later, a poor guide towards good leaves.
            const double progress = std::max(p_.pending_work - assigned_work_, 0.0) / p_.fleet_size;
            // (Kept even with an infinite bound: without an incumbent nothing is pruned, so
            // that the deepest reachable nodes are found when depth H_eff is out of reach.)
            children.push_back({m, pool.size(), lb, bms + progress});
            pool.insert(pool.end(), targets.begin(), targets.end());
          }
        }
        unplace(u);
      }
    }
    if constexpr (requires(node_expanded_event e) { obs.on_node_expanded(e); }) {
      obs.on_node_expanded(node_expanded_event{depth_, 0.0});
    }
    std::sort(children.begin(), children.end(), [](const child& a, const child& b) {
      if (a.key != b.key) return a.key < b.key;
      if (a.lb != b.lb) return a.lb < b.lb;
      if (a.macro != b.macro) return a.macro < b.macro;
      return a.targets < b.targets;  // generation order
    });
    parent_end_.clear();
    for (const child& c : children) {
      if (stopped_) return;
      const std::span<const int> targets(pool.data() + c.targets,
                                         p_.macros[static_cast<std::size_t>(c.macro)].size());
      const double lim = prune_limit(c.macro, targets);
      if (std::isfinite(lim) && c.lb >= lim) {
        ++stats_.nodes_pruned;
        if constexpr (requires(node_pruned_event e) { obs.on_node_pruned(e); }) {
          obs.on_node_pruned(node_pruned_event{depth_ + 1, c.lb, lim});
        }
        continue;
      }
      place(c.macro, targets, u);
      dfs(stop, obs);
      unplace(u);
    }
  }

  /// A limit no leaf can need to beat: the keep_best-th best leaf, or with exact_per_k the
  /// worst best over all subteam counts; infinity (prune nothing) until then.
  [[nodiscard]] double global_limit() const {
    double limit =
        ranked_.size() >= std::max<std::size_t>(opt_.keep_best, 1) ? ranked_.back().xi : infinity;
    if (opt_.exact_per_k)
      for (std::size_t k = 1; k < best_per_k_.size(); ++k) limit = std::max(limit, best_per_k_[k]);
    return std::isfinite(limit) ? limit - 1e-12 * std::max(1.0, std::abs(limit)) : infinity;
  }

  /// The value a child's bound must beat: the keep_best-th best leaf, and with exact_per_k
  /// the worst best among the subteam counts still reachable.
  [[nodiscard]] double prune_limit(int macro, std::span<const int> targets) const {
    double limit =
        ranked_.size() >= std::max<std::size_t>(opt_.keep_best, 1) ? ranked_.back().xi : infinity;
    if (opt_.exact_per_k) {
      // Subteam counts reachable below the child: from its count to its count plus the
      // tasks still to place.
      std::size_t k_now = open_;
      for (int k : targets)
        if (static_cast<std::size_t>(k) >= subs_.size() ||
            subs_[static_cast<std::size_t>(k)].length == 0)
          ++k_now;
      const std::size_t placed = p_.macros[static_cast<std::size_t>(macro)].size();
      const std::size_t k_max = std::min(max_subteams_, k_now + (depth_target_ - depth_ - placed));
      double worst = -infinity;
      for (std::size_t k = k_now; k <= k_max; ++k) worst = std::max(worst, best_per_k_[k]);
      limit = std::max(limit, worst);
    }
    return std::isfinite(limit) ? limit - 1e-12 * std::max(1.0, std::abs(limit)) : infinity;
  }

  template <class Observer>
  void record_leaf(Observer& obs) {
    ++stats_.leaves;
    const double makespan = retime(false, end_);
    const double progress = std::max(p_.pending_work - assigned_work_, 0.0) / p_.fleet_size;
    const double xi = makespan + progress;
    if (!std::isfinite(xi)) return;  // a subteam can never start: not an assignment
    const std::size_t k = open_;
    if (xi < best_per_k_[k]) best_per_k_[k] = xi;
    const std::size_t keep = std::max<std::size_t>(opt_.keep_best, 1);
    if (ranked_.size() >= keep && xi >= ranked_.back().xi) return;
    assignment a;
    a.xi = xi;
    a.makespan = makespan;
    a.progress = progress;
    for (const subteam& s : subs_) {
      if (s.length == 0) continue;
      planned_subteam ps;
      ps.existing = s.existing >= 0;
      if (ps.existing) ps.id = p_.subteams[static_cast<std::size_t>(s.existing)].id;
      ps.capacity = s.req;
      std::vector<int> seq;
      for (int t = s.last; t >= 0; t = prev_[static_cast<std::size_t>(t)]) seq.push_back(t);
      std::reverse(seq.begin(), seq.end());
      for (int t : seq) {
        ps.tasks.push_back(task(t).id);
        ps.start.push_back(start_[static_cast<std::size_t>(t)]);
        ps.end.push_back(end_[static_cast<std::size_t>(t)]);
      }
      a.subteams.push_back(std::move(ps));
    }
    const bool improves = ranked_.empty() || xi < ranked_.front().xi;
    auto pos = std::upper_bound(ranked_.begin(), ranked_.end(), xi,
                                [](double v, const assignment& b) { return v < b.xi; });
    ranked_.insert(pos, std::move(a));
    if (ranked_.size() > keep) ranked_.pop_back();
    if (improves) {
      if constexpr (requires(incumbent_event e) { obs.on_incumbent(e); }) {
        obs.on_incumbent(incumbent_event{xi, k, stats_.nodes_expanded});
      }
    }
  }

  const search_problem<P>& p_;
  const search_options& opt_;
  formability_oracle<P> oracle_;
  std::size_t depth_target_ = 0, max_subteams_ = 0, depth_ = 0, deepest_ = 0, open_ = 0;
  std::vector<subteam> subs_;
  capacity_vector used_{};
  std::vector<char> assigned_, macro_assigned_;
  std::vector<int> sub_of_, prev_, dependents_, inserted_;
  std::vector<double> start_, end_, lb_end_;
  double assigned_work_ = 0.0;
  std::vector<int> static_order_, work_order_;
  double least_progress_ = 0.0;
  mutable std::vector<double> heap_, works_, memo_;
  mutable std::vector<std::size_t> stamp_;
  mutable std::size_t bound_round_ = 0;
  std::vector<double> parent_end_;
  std::vector<demand> demands_;
  std::vector<assignment> ranked_;
  std::vector<double> best_per_k_;
  search_statistics stats_;
  bool stopped_ = false;
  hulk::status stop_reason_ = hulk::status::interrupted;
};

}  // namespace hulk::assign::detail
