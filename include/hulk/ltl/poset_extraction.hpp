#pragma once
/// @file
/// Poset extraction after Liu, Guo, Li, "Time minimization and online synchronization for
/// multi-agent systems under collaborative temporal logic tasks" (Automatica 2024, cited
/// by HULK as [liu2024time]; Alg. "compute_poset"), on hulk's deterministic automaton:
///
/// 1. Accepting runs: simple paths from the initial to the accepting state, shortest first
///    (iterative deepening pruned by the distance to acceptance), over labelled edges whose
///    label is a
///    minimal enabling letter of the guard. Edges whose label splits into two sequential
///    steps through a third state are pruned ("decomposable transitions"), so that
///    simultaneous completion is only kept where the mission demands it.
/// 2. Per run, the subtasks with their labels and self-loop forbidden sets, the total order
///    relaxed by adjacent swaps checked against the automaton (breadth-first over the
///    permutations reached; a pair whose swap fails anywhere stays ordered), and the
///    "opposed" test by merging adjacent letters into one.
/// 3. The result is mapped onto HULK's relations (see poset.hpp) and then checked
///    exactly: every schedule the poset admits is run through the automaton (schedule
///    check), and each failing schedule adds the ordering it violated, until none fails.
///    This makes every produced poset sound by construction, also when the swap
///    exploration was capped or the mission needs idle steps to be harmless.
///    Before that, subtasks whose removal keeps the run's order sound are dropped (a run
///    may pass through useless events), and duplicate posets are merged.
/// 4. Anytime: runs whose order is already admitted by a found poset are skipped; the
///    search stops at a stop condition or limit, and posets are ranked by fewest tasks,
///    then fewest constraints, then largest width.
///
/// `extract_posets` on a mission (mission.hpp) extracts per independent part and combines
/// the parts' posets side by side. That is sound when idle steps are allowed: a schedule of
/// the combination, seen by one part, is a schedule of that part's poset with idle steps
/// where other parts act.

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "hulk/core/concepts.hpp"
#include "hulk/core/observer.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/core/units.hpp"
#include "hulk/ltl/automaton.hpp"
#include "hulk/ltl/detail/schedule_check.hpp"
#include "hulk/ltl/formula.hpp"
#include "hulk/ltl/letter.hpp"
#include "hulk/ltl/mission.hpp"
#include "hulk/ltl/poset.hpp"

namespace hulk::ltl {

struct poset_options {
  /// Schedules may contain steps where no task happens (tasks take time in HULK). With
  /// `false`, every step completes at least one task, and missions are not split into parts.
  bool idle_steps = true;
  std::size_t max_posets = 4;            ///< Stop (status `feasible`) after this many posets.
  std::size_t max_runs = 20000;          ///< Stop (status `node_limit`) after this many runs.
  std::size_t max_swap_words = 5000;     ///< Permutations explored per run by the swap relaxation.
  std::size_t max_check_nodes = 200000;  ///< Search nodes of one exact schedule check.
  /// Work of the whole extraction (status `node_limit` when exceeded), checked as it goes:
  /// one unit per search edge, automaton step of the run checks, relaxed word and node of
  /// the exact checks. The other limits bound each part of the work, this one their
  /// product (e.g. many long runs through a deep until chain); the default is seconds.
  std::size_t max_work = std::size_t{1} << 26;
  bool prune_decomposable = true;  ///< Drop edges whose label splits into two steps.
};

struct poset_statistics {
  std::size_t runs = 0;              ///< Accepting runs found.
  std::size_t runs_covered = 0;      ///< Skipped: already admitted by a found poset.
  std::size_t runs_discarded = 0;    ///< No sound poset from the run (e.g. it needs X).
  std::size_t swap_checks = 0;       ///< Swapped or merged words run through the automaton.
  std::size_t orderings_added = 0;   ///< Pairs the exact check had to order.
  std::size_t subtasks_dropped = 0;  ///< Subtasks of runs that the mission did not need.
  std::size_t check_nodes = 0;       ///< Search nodes of the exact checks.
  std::size_t work = 0;              ///< Counted against `poset_options::max_work`.
};

/// Outcome of `extract_posets`. `optimal`: every accepting run was considered and
/// `posets` (best first) holds the best ones; `feasible`: stopped at `max_posets`;
/// `node_limit`: stopped at `max_runs` or `max_work` (`message` says which); a stop
/// condition's status when it fired;
/// `infeasible`: no run gives a sound poset. Posets are sound in every case.
struct [[nodiscard]] poset_result {
  hulk::status status = hulk::status::invalid_input;
  std::string message;
  std::vector<poset> posets;
  poset_statistics statistics;
  duration time_s = 0.0;

  /// The best poset; throws `hulk::invalid_argument` when there is none.
  [[nodiscard]] const poset& best() const {
    if (posets.empty()) throw invalid_argument("poset_result::best: no poset was found");
    return posets.front();
  }
};

/// Reported to observers for every accepting run.
struct run_event {
  std::size_t part;
  std::size_t run_length;
  std::size_t runs;
};
/// Reported to observers for every poset found (within a part).
struct poset_event {
  std::size_t part;
  const poset& found;
};

namespace detail {

[[nodiscard]] inline bool better_poset(const poset& a, const poset& b) {
  if (a.task_count() != b.task_count()) return a.task_count() < b.task_count();
  if (a.constraint_count() != b.constraint_count())
    return a.constraint_count() < b.constraint_count();
  return a.width() > b.width();
}

class liu_extractor {
 public:
  liu_extractor(const automaton& a, const poset_options& options, std::size_t part)
      : a_(a), options_(options), part_(part) {}

  template <class Stop, class Observer>
  status run(const Stop& stop, Observer& obs, std::vector<poset>& out, poset_statistics& stats) {
    stats_ = &stats;
    const auto accepting = a_.accepting_state();
    if (!accepting) return status::infeasible;
    accept_ = *accepting;
    if (a_.is_accepting(a_.initial())) {
      out.push_back(poset{});
      return status::optimal;
    }
    build_edges();
    // Iterative deepening over the run length, pruned by the distance to acceptance, so
    // that short runs (few subtasks) come first; each round reports the runs of exactly
    // its length.
    const std::size_t shortest = a_.distance_to_accepting(a_.initial());
    if (shortest == automaton::unreachable) return status::infeasible;
    std::vector<automaton::state_type> states;
    std::vector<const labeled_edge*> edges;
    std::vector<std::size_t> next;
    std::vector<char> on_path(a_.state_count(), 0);
    search_progress progress;
    for (std::size_t length = shortest; length < a_.state_count(); ++length) {
      states.assign(1, a_.initial());
      next.assign(1, 0);
      edges.clear();
      std::fill(on_path.begin(), on_path.end(), 0);
      on_path[a_.initial()] = 1;
      bool longer_exists = false;
      while (!states.empty()) {
        if (++stats.work > options_.max_work) return status::node_limit;
        const automaton::state_type s = states.back();
        const std::size_t k = next.back()++;
        if (k >= out_[s].size()) {
          on_path[s] = 0;
          states.pop_back();
          next.pop_back();
          if (!edges.empty()) edges.pop_back();
          continue;
        }
        const labeled_edge& e = out_[s][k];
        if (on_path[e.target]) continue;
        const std::size_t depth = edges.size() + 1;  // edges of the path including e
        if (e.target != accept_) {
          if (depth + a_.distance_to_accepting(e.target) > length) {
            longer_exists = true;
            continue;
          }
          on_path[e.target] = 1;
          states.push_back(e.target);
          next.push_back(0);
          edges.push_back(&e);
          continue;
        }
        if (depth != length) continue;  // reported in an earlier round
        edges.push_back(&e);
        ++stats.runs;
        progress.nodes = stats.runs;
        progress.iterations = stats.swap_checks;
        if constexpr (requires { obs.on_run(run_event{part_, edges.size(), stats.runs}); }) {
          obs.on_run(run_event{part_, edges.size(), stats.runs});
        }
        process_run(states, edges, out, obs);
        edges.pop_back();
        if (stats.work > options_.max_work) return status::node_limit;
        if (out.size() >= options_.max_posets) return status::feasible;
        if (stats.runs >= options_.max_runs) return status::node_limit;
        if (stop.should_stop(progress)) return stop.reason();
      }
      if (!longer_exists) break;
    }
    return out.empty() ? status::infeasible : status::optimal;
  }

 private:
  struct labeled_edge {
    letter label;
    automaton::state_type target;
  };

  void build_edges() {
    const std::size_t n = a_.state_count();
    out_.assign(n, {});
    for (automaton::state_type s = 0; s < n; ++s) {
      if (a_.is_accepting(s) || a_.is_rejecting(s)) continue;
      for (const automaton::edge& e : a_.edges(s)) {
        if (e.target == s || a_.is_rejecting(e.target)) continue;
        if (a_.distance_to_accepting(e.target) == automaton::unreachable) continue;
        for (letter& l : a_.minimal_letters(e.guard)) {
          if (l.empty()) continue;  // waiting, not a task
          if (options_.prune_decomposable && l.size() >= 2 && decomposable(s, l, e.target))
            continue;
          out_[s].push_back({std::move(l), e.target});
        }
      }
      std::stable_sort(out_[s].begin(), out_[s].end(),
                       [&](const labeled_edge& x, const labeled_edge& y) {
                         const std::size_t dx = a_.distance_to_accepting(x.target);
                         const std::size_t dy = a_.distance_to_accepting(y.target);
                         if (dx != dy) return dx < dy;
                         return x.label.size() < y.label.size();
                       });
    }
  }

  // Liu et al.'s decomposable transition: the label splits into two non-empty parts that
  // lead to the same target through a third state.
  bool decomposable(automaton::state_type s, const letter& l, automaton::state_type t) const {
    const std::vector<std::size_t> props = l.elements();
    if (props.size() > 16) return false;
    const std::uint32_t full = (std::uint32_t{1} << props.size()) - 1;
    for (std::uint32_t m = 1; m < full; ++m) {
      letter first, second;
      for (std::size_t k = 0; k < props.size(); ++k)
        ((m >> k) & 1u ? first : second).insert(props[k]);
      const automaton::state_type mid = a_.step(s, first);
      if (mid == s || mid == t || a_.is_rejecting(mid)) continue;
      if (a_.step(mid, second) == t) return true;
    }
    return false;
  }

  bool over_budget() const { return stats_->work > options_.max_work; }

  // Whether the run (as a strict sequence of its labels) is a schedule of a found poset.
  bool covered(const std::vector<letter>& labels) const {
    for (const found_poset& f : found_) {
      if (f.labels.size() != labels.size()) continue;
      const std::size_t n = labels.size();
      std::vector<std::size_t> unit(n);
      std::vector<char> used(n, 0);
      bool matched = true;
      for (std::size_t k = 0; k < n && matched; ++k) {
        matched = false;
        for (std::size_t u = 0; u < n; ++u) {
          if (!used[u] && f.labels[u] == labels[k]) {
            used[u] = 1;
            unit[k] = u;
            matched = true;
            break;
          }
        }
      }
      if (!matched) continue;
      bool ok = true;
      for (std::size_t i = 0; i < n && ok; ++i)
        for (std::size_t j = i + 1; j < n && ok; ++j) ok = !f.before[unit[j] * n + unit[i]];
      if (ok) return true;
    }
    return false;
  }

  static void close(std::vector<char>& m, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        if (m[i * n + k])
          for (std::size_t j = 0; j < n; ++j)
            if (m[k * n + j]) m[i * n + j] = 1;
  }

  automaton::state_type run_from(automaton::state_type s, const std::vector<letter>& labels,
                                 const std::vector<std::uint16_t>& perm, std::size_t from) {
    for (std::size_t k = from; k < perm.size(); ++k) s = a_.step(s, labels[perm[k]]);
    return s;
  }

  template <class Observer>
  void process_run(const std::vector<automaton::state_type>& run_states,
                   const std::vector<const labeled_edge*>& edges, std::vector<poset>& out,
                   Observer& obs) {
    std::vector<letter> labels;
    for (const labeled_edge* e : edges) labels.push_back(e->label);
    // Drop subtasks the mission does not need (a run may pass through useless events,
    // e.g. `a` before `c` in F(a & F b) | F c): one goes when the run's order without it
    // is still sound. Checked on the total order, where it is cheap.
    std::size_t dropped = 0;
    for (std::size_t k = labels.size(); k-- > 0;) {
      stats_->work += (labels.size() + 1) * a_.state_count();
      if (over_budget()) return;
      std::vector<letter> rest = labels;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
      if (chain_is_sound(a_, rest, options_.idle_steps)) {
        labels = std::move(rest);
        ++dropped;
      }
    }
    stats_->subtasks_dropped += dropped;
    if (covered(labels)) {
      ++stats_->runs_covered;
      return;
    }
    std::vector<automaton::state_type> path_states = run_states;
    if (dropped != 0) {
      path_states.assign(1, a_.initial());
      for (std::size_t k = 0; k + 1 < labels.size(); ++k)
        path_states.push_back(a_.step(path_states.back(), labels[k]));
    }
    const std::size_t n = labels.size();
    // Adjacent-swap relaxation and merge test (Liu et al., Alg. compute_poset).
    std::vector<char> swap_ok(n * n, 0), swap_failed(n * n, 0), merge_tested(n * n, 0),
        merge_ok(n * n, 0);
    struct word_state {
      std::vector<std::uint16_t> perm;
      std::vector<automaton::state_type> states;
    };
    std::deque<word_state> queue;
    std::unordered_set<std::string> explored;
    const auto key = [](const std::vector<std::uint16_t>& p) {
      return std::string(reinterpret_cast<const char*>(p.data()), p.size() * sizeof(std::uint16_t));
    };
    {
      word_state w;
      w.perm.resize(n);
      std::iota(w.perm.begin(), w.perm.end(), std::uint16_t{0});
      w.states = path_states;
      w.states.push_back(accept_);
      explored.insert(key(w.perm));
      queue.push_back(std::move(w));
    }
    while (!queue.empty()) {
      stats_->work += n;
      if (over_budget()) return;
      word_state w = std::move(queue.front());
      queue.pop_front();
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const std::size_t x = w.perm[i];
        const std::size_t y = w.perm[i + 1];
        const std::size_t lo = std::min(x, y);
        const std::size_t hi = std::max(x, y);
        const automaton::state_type s1 = a_.step(w.states[i], labels[y]);
        const automaton::state_type s2 = a_.step(s1, labels[x]);
        ++stats_->swap_checks;
        const bool same = s2 == w.states[i + 2];
        const bool accepted = same || a_.is_accepting(run_from(s2, labels, w.perm, i + 2));
        if (accepted) {
          swap_ok[lo * n + hi] = 1;
          std::vector<std::uint16_t> p = w.perm;
          std::swap(p[i], p[i + 1]);
          if (explored.size() < options_.max_swap_words && explored.insert(key(p)).second) {
            word_state v;
            v.states.assign(w.states.begin(),
                            w.states.begin() + static_cast<std::ptrdiff_t>(i) + 1);
            v.states.push_back(s1);
            v.states.push_back(s2);
            for (std::size_t k = i + 2; k < n; ++k)
              v.states.push_back(a_.step(v.states.back(), labels[p[k]]));
            v.perm = std::move(p);
            queue.push_back(std::move(v));
          }
        } else {
          swap_failed[lo * n + hi] = 1;
        }
        if (!merge_tested[lo * n + hi]) {
          merge_tested[lo * n + hi] = 1;
          ++stats_->swap_checks;
          const automaton::state_type m = a_.step(w.states[i], labels[x] | labels[y]);
          merge_ok[lo * n + hi] = a_.is_accepting(run_from(m, labels, w.perm, i + 2)) ? 1 : 0;
        }
      }
    }
    // Liu's relations over run positions (i < j), and HULK's before.
    std::vector<char> less_equal(n * n, 0), opposed(n * n, 0), before(n * n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool relaxed = swap_ok[i * n + j] && !swap_failed[i * n + j];
        less_equal[i * n + j] = relaxed ? 0 : 1;
        opposed[i * n + j] = opposed[j * n + i] = merge_ok[i * n + j] ? 0 : 1;
        before[i * n + j] = (less_equal[i * n + j] || opposed[i * n + j]) ? 1 : 0;
      }
    close(less_equal, n);
    close(before, n);
    if (!make_sound(labels, before)) {
      if (over_budget()) return;
      ++stats_->runs_discarded;
      return;
    }
    const std::string signature = canonical(labels, before);
    for (const found_poset& f : found_) {
      if (f.signature == signature) {
        ++stats_->runs_covered;
        return;
      }
    }
    std::vector<subtask> units(n);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t p : labels[k].elements()) units[k].label.push_back(a_.propositions()[p]);
      units[k].run_index = k;
      units[k].part = part_;
      // On a DFA a letter that leaves the self-loop may also make progress, so the
      // forbidden set is what Liu's sigma^s is for: the propositions that, while waiting
      // here, would make the mission fail.
      const automaton::state_type q = path_states[k];
      if (a_.self_loop(q)) {
        std::vector<std::string> forbidden;
        for (std::size_t p = 0; p < a_.propositions().size(); ++p) {
          if (a_.is_rejecting(a_.step(q, letter{p}))) forbidden.push_back(a_.propositions()[p]);
        }
        units[k].self_loop_forbidden = std::move(forbidden);
      }
    }
    found_.push_back({labels, before, signature});
    out.emplace_back(std::move(units), std::move(before), std::move(less_equal),
                     std::move(opposed));
    if constexpr (requires { obs.on_poset(poset_event{part_, out.back()}); }) {
      obs.on_poset(poset_event{part_, out.back()});
    }
  }

  // The exact schedule check with repair: orders the pair a failing schedule inverted or
  // merged, until every schedule is accepted. Falls back to the run's total order when the
  // check is too large; false when even that fails.
  bool make_sound(const std::vector<letter>& labels, std::vector<char>& before) {
    const std::size_t n = labels.size();
    if (n <= 64) {
      while (true) {
        std::vector<std::uint64_t> preds(n, 0);
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = 0; j < n; ++j)
            if (before[i * n + j]) preds[j] |= std::uint64_t{1} << i;
        const check_result r =
            check_schedules(a_, labels, preds, options_.idle_steps, options_.max_check_nodes);
        stats_->check_nodes += r.nodes;
        stats_->work += r.nodes;
        if (over_budget()) return false;
        if (r.outcome == check_outcome::sound) return true;
        if (r.outcome == check_outcome::unknown) break;
        std::vector<std::size_t> step_of(n, std::numeric_limits<std::size_t>::max());
        for (std::size_t k = 0; k < r.counterexample.size(); ++k)
          for (std::uint64_t bits = r.counterexample[k]; bits != 0; bits &= bits - 1)
            step_of[static_cast<std::size_t>(std::countr_zero(bits))] = k;
        // The earliest place where the schedule left the run's order.
        std::size_t best_i = n, best_j = n, best_step = std::numeric_limits<std::size_t>::max();
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = i + 1; j < n; ++j) {
            if (before[i * n + j] || step_of[j] == std::numeric_limits<std::size_t>::max())
              continue;
            if (step_of[j] <= step_of[i] && step_of[j] < best_step) {
              best_step = step_of[j];
              best_i = i;
              best_j = j;
            }
          }
        if (best_i == n) return false;  // the run's own order fails (it needs X or no idling)
        before[best_i * n + best_j] = 1;
        close(before, n);
        ++stats_->orderings_added;
      }
    }
    if (!chain_is_sound(a_, labels, options_.idle_steps)) return false;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) before[i * n + j] = 1;
    return true;
  }

  // Labels sorted, with the order between them: equal strings are equal posets (up to
  // the order of equally labelled subtasks).
  static std::string canonical(const std::vector<letter>& labels, const std::vector<char>& before) {
    const std::size_t n = labels.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return labels[x] < labels[y]; });
    std::string key;
    for (std::size_t x : order) {
      for (std::size_t p : labels[x].elements()) key += std::to_string(p) + ",";
      key += ';';
    }
    for (std::size_t x : order)
      for (std::size_t y : order) key += before[x * n + y] ? '1' : '0';
    return key;
  }

  struct found_poset {
    std::vector<letter> labels;
    std::vector<char> before;
    std::string signature;
  };

  const automaton& a_;
  const poset_options& options_;
  std::size_t part_;
  automaton::state_type accept_ = 0;
  std::vector<std::vector<labeled_edge>> out_;
  std::vector<found_poset> found_;
  poset_statistics* stats_ = nullptr;
};

inline std::string limit_message(const poset_result& r, const poset_options& o) {
  return r.statistics.work > o.max_work
             ? "stopped at max_work = " + std::to_string(o.max_work)
             : "stopped at max_runs = " + std::to_string(o.max_runs) + " accepting runs";
}

inline void rank(std::vector<poset>& posets) {
  std::stable_sort(posets.begin(), posets.end(), better_poset);
}

}  // namespace detail

/// Posets of the automaton's formula (see the file comment). Every returned poset is
/// sound: each schedule it admits is a good prefix.
template <StopCondition Stop = never_stop, class Observer = null_observer>
[[nodiscard]] poset_result extract_posets(const automaton& a, const poset_options& options = {},
                                          const Stop& stop = Stop{}, Observer&& obs = Observer{}) {
  const auto start = std::chrono::steady_clock::now();
  poset_result result;
  detail::liu_extractor x(a, options, 0);
  result.status = x.run(stop, obs, result.posets, result.statistics);
  detail::rank(result.posets);
  if (result.status == status::infeasible) result.message = "no accepting run yields a sound poset";
  if (result.status == status::node_limit) result.message = detail::limit_message(result, options);
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// Posets of a mission, extracted per independent part and combined: the best
/// combination first, then the combinations that swap one part's poset for an
/// alternative. With `idle_steps == false` parts cannot be combined soundly, so the caller
/// should extract from the monolithic `automaton` instead (this overload throws).
template <StopCondition Stop = never_stop, class Observer = null_observer>
[[nodiscard]] poset_result extract_posets(const mission_automaton& m,
                                          const poset_options& options = {},
                                          const Stop& stop = Stop{}, Observer&& obs = Observer{}) {
  if (!options.idle_steps && m.part_count() > 1) {
    throw invalid_argument(
        "extract_posets: independent parts combine soundly only with idle steps; use the "
        "monolithic automaton");
  }
  const auto start = std::chrono::steady_clock::now();
  poset_result result;
  result.status = status::optimal;
  std::vector<std::vector<poset>> per_part(m.part_count());
  for (std::size_t i = 0; i < m.part_count(); ++i) {
    detail::liu_extractor x(m.part(i), options, i);
    const status s = x.run(stop, obs, per_part[i], result.statistics);
    detail::rank(per_part[i]);
    if (per_part[i].empty()) {
      result.status = s == status::optimal ? status::infeasible : s;
      result.message = "part " + std::to_string(i) + " (" + to_short_string(m.part_formula(i)) +
                       ") has no sound poset";
      if (s == status::node_limit) result.message += ": " + detail::limit_message(result, options);
      result.time_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return result;
    }
    if (s != status::optimal && result.status == status::optimal) result.status = s;
  }
  const auto combine = [&](std::size_t swap_part, std::size_t alternative) {
    std::vector<const poset*> chosen;
    for (std::size_t i = 0; i < per_part.size(); ++i)
      chosen.push_back(&per_part[i][i == swap_part ? alternative : 0]);
    return poset::disjoint_union(chosen);
  };
  result.posets.push_back(combine(per_part.size(), 0));
  for (std::size_t i = 0; i < per_part.size() && result.posets.size() < options.max_posets; ++i)
    for (std::size_t k = 1; k < per_part[i].size() && result.posets.size() < options.max_posets;
         ++k)
      result.posets.push_back(combine(i, k));
  detail::rank(result.posets);
  if (result.status == status::node_limit) result.message = detail::limit_message(result, options);
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// Builds the mission automaton of `f` (the monolithic automaton when idle steps are not
/// allowed) and extracts its posets. Throws `hulk::invalid_argument` when an automaton
/// exceeds the state limit.
template <StopCondition Stop = never_stop, class Observer = null_observer>
[[nodiscard]] poset_result extract_posets(const formula& f, const poset_options& options = {},
                                          const Stop& stop = Stop{}, Observer&& obs = Observer{}) {
  if (!options.idle_steps) return extract_posets(make_automaton(f), options, stop, obs);
  return extract_posets(make_mission_automaton(f), options, stop, obs);
}

}  // namespace hulk::ltl
