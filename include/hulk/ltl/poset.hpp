#pragma once
/// @file
/// Posets of tasks (paper, eq. 3): the tasks of one way to satisfy a mission and their
/// temporal relations, `before` (finish before start) and `together` (start at the same
/// time). Underneath are Liu, Guo and Li's R-posets (Automatica 2024, "Partial relations"):
/// subtasks `(l, sigma_l, sigma^s_l)` with a minimal enabling label and a self-loop
/// forbidden set, the relation "less-equal" (start after start) and the relation "opposed"
/// (not simultaneously), both kept here as the finer information.
///
/// Mapping to HULK (related work, Sec. 1.10): each proposition of a subtask's label is one
/// HULK task; the tasks of one label must start together. Between subtasks, Liu's
/// less-equal with opposed is HULK's `before`; less-equal alone (overlap allowed) is
/// promoted to `before` (safe, loses some concurrency); opposed alone (mutual exclusion in
/// any order) is oriented by the run's order into `before`; neither relation leaves the
/// tasks free. Extraction then checks every schedule the result admits against the
/// automaton and adds orderings until none fails (see poset_extraction.hpp).
///
/// Schedules. A schedule of a poset is a finite word in which every task's proposition
/// holds at exactly one step, tasks of a `together` group at the same step, `before` pairs
/// at strictly increasing steps, unrelated tasks at any steps (possibly the same), and no
/// other proposition holds; steps where nothing happens may be inserted anywhere.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"

namespace hulk::ltl {

/// Liu et al.'s subtask omega_l of an accepting run.
struct subtask {
  std::vector<std::string> label;  ///< sigma_l: a minimal enabling label of the run's edge.
  /// sigma^s_l: the propositions that must stay false while waiting for this subtask
  /// (on hulk's DFA: those whose letter leads from the waiting state to the rejecting
  /// sink); empty optional when the waiting state has no self-loop.
  std::optional<std::vector<std::string>> self_loop_forbidden;
  std::size_t run_index = 0;  ///< l: position in the accepting run it came from.
  std::size_t part = 0;       ///< Independent part of the mission (see mission.hpp).
};

/// How Liu's relations order two subtasks.
enum class liu_relation : std::uint8_t {
  none,                    ///< Fully parallel.
  less_equal,              ///< Starts after the other started; may overlap.
  opposed,                 ///< Not at the same time, either order.
  less_equal_and_opposed,  ///< Starts after the other ended.
};

class poset {
 public:
  /// The empty poset: no task is needed (the mission already holds).
  poset() = default;

  /// Builds a poset over `units` (subtasks). `before` is the HULK order between units,
  /// `less_equal` and `opposed` Liu's relations, each a row-major n x n 0/1 matrix; `before`
  /// must be acyclic, and is closed transitively here.
  poset(std::vector<subtask> units, std::vector<char> before, std::vector<char> less_equal,
        std::vector<char> opposed)
      : units_(std::move(units)),
        before_(std::move(before)),
        less_equal_(std::move(less_equal)),
        opposed_(std::move(opposed)) {
    const std::size_t n = units_.size();
    if (before_.size() != n * n || less_equal_.size() != n * n || opposed_.size() != n * n) {
      throw invalid_argument("poset: relation matrices must be n x n for n subtasks");
    }
    close(before_, n);
    close(less_equal_, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (before_[i * n + i]) throw graph_error("poset: the before relation has a cycle");
    }
    finish();
  }

  // --- HULK view -------------------------------------------------------------------------
  [[nodiscard]] std::size_t task_count() const noexcept { return task_name_.size(); }
  [[nodiscard]] bool empty() const noexcept { return task_name_.empty(); }
  /// The task's proposition.
  [[nodiscard]] const std::string& task_name(std::size_t t) const { return task_name_.at(t); }
  [[nodiscard]] std::size_t subtask_of(std::size_t t) const { return task_unit_.at(t); }
  /// True when task `a` must finish before task `b` starts (transitively closed).
  [[nodiscard]] bool before(std::size_t a, std::size_t b) const {
    return unit_before(task_unit_.at(a), task_unit_.at(b));
  }
  /// True when tasks `a` and `b` (distinct) must start at the same time.
  [[nodiscard]] bool together(std::size_t a, std::size_t b) const {
    return a != b && task_unit_.at(a) == task_unit_.at(b);
  }
  /// The covering pairs of `before` (its transitive reduction), by task index.
  [[nodiscard]] const std::vector<std::pair<std::size_t, std::size_t>>& before_pairs()
      const noexcept {
    return before_pairs_;
  }
  /// Groups of two or more tasks that start together.
  [[nodiscard]] const std::vector<std::vector<std::size_t>>& together_groups() const noexcept {
    return together_groups_;
  }
  /// Covering `before` pairs plus, per together group, its size minus one.
  [[nodiscard]] std::size_t constraint_count() const noexcept {
    std::size_t n = before_pairs_.size();
    for (const auto& g : together_groups_) n += g.size() - 1;
    return n;
  }
  /// The largest number of tasks that may run at once (largest antichain of `before`).
  [[nodiscard]] std::size_t width() const noexcept { return width_; }

  // --- Liu's R-poset ----------------------------------------------------------------------
  [[nodiscard]] std::size_t subtask_count() const noexcept { return units_.size(); }
  [[nodiscard]] const std::vector<subtask>& subtasks() const noexcept { return units_; }
  [[nodiscard]] bool unit_before(std::size_t i, std::size_t j) const {
    return before_.at(i * units_.size() + j) != 0;
  }
  /// Liu's less-equal (closed transitively): subtask j starts only after i started.
  [[nodiscard]] bool less_equal(std::size_t i, std::size_t j) const {
    return less_equal_.at(i * units_.size() + j) != 0;
  }
  /// Liu's opposed relation on pairs: i and j may not run simultaneously.
  [[nodiscard]] bool opposed(std::size_t i, std::size_t j) const {
    return opposed_.at(i * units_.size() + j) != 0;
  }
  [[nodiscard]] liu_relation relation(std::size_t i, std::size_t j) const {
    const bool le = less_equal(i, j);
    const bool op = opposed(i, j);
    return le && op ? liu_relation::less_equal_and_opposed
           : le     ? liu_relation::less_equal
           : op     ? liu_relation::opposed
                    : liu_relation::none;
  }
  /// The covering pairs of Liu's less-equal, by subtask index.
  [[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> less_equal_pairs() const {
    return reduction(less_equal_, units_.size());
  }
  /// Opposed pairs (i < j), by subtask index.
  [[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> opposed_pairs() const {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    const std::size_t n = units_.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (opposed_[i * n + j]) out.emplace_back(i, j);
    return out;
  }

  /// The poset of two independent parts side by side (no relation between them).
  [[nodiscard]] static poset disjoint_union(const poset& a, const poset& b) {
    const poset* parts[] = {&a, &b};
    return disjoint_union(parts);
  }

  /// The posets of independent parts side by side, in order, built at once: quadratic in
  /// the total number of subtasks, where folding `disjoint_union(a, b)` over k parts redoes
  /// the closure and the matching k times.
  [[nodiscard]] static poset disjoint_union(std::span<const poset* const> parts) {
    std::size_t n = 0;
    for (const poset* p : parts) n += p->units_.size();
    std::vector<subtask> units;
    units.reserve(n);
    std::vector<char> before(n * n, 0), le(n * n, 0), opp(n * n, 0);
    std::size_t offset = 0;
    for (const poset* p : parts) {
      const std::size_t m = p->units_.size();
      units.insert(units.end(), p->units_.begin(), p->units_.end());
      for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < m; ++j) {
          before[(offset + i) * n + offset + j] = p->before_[i * m + j];
          le[(offset + i) * n + offset + j] = p->less_equal_[i * m + j];
          opp[(offset + i) * n + offset + j] = p->opposed_[i * m + j];
        }
      offset += m;
    }
    return poset(std::move(units), std::move(before), std::move(le), std::move(opp));
  }

  friend bool operator==(const poset& a, const poset& b) {
    if (a.units_.size() != b.units_.size()) return false;
    for (std::size_t i = 0; i < a.units_.size(); ++i)
      if (a.units_[i].label != b.units_[i].label) return false;
    return a.before_ == b.before_;
  }

 private:
  static void close(std::vector<char>& m, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t i = 0; i < n; ++i)
        if (m[i * n + k])
          for (std::size_t j = 0; j < n; ++j)
            if (m[k * n + j]) m[i * n + j] = 1;
  }
  static std::vector<std::pair<std::size_t, std::size_t>> reduction(const std::vector<char>& m,
                                                                    std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j || !m[i * n + j]) continue;
        bool covered = false;
        for (std::size_t k = 0; k < n && !covered; ++k)
          covered = k != i && k != j && m[i * n + k] && m[k * n + j];
        if (!covered) out.emplace_back(i, j);
      }
    return out;
  }

  void finish() {
    const std::size_t n = units_.size();
    std::vector<std::vector<std::size_t>> unit_tasks(n);
    for (std::size_t u = 0; u < n; ++u) {
      for (const std::string& p : units_[u].label) {
        unit_tasks[u].push_back(task_name_.size());
        task_name_.push_back(p);
        task_unit_.push_back(u);
      }
      if (unit_tasks[u].size() >= 2) together_groups_.push_back(unit_tasks[u]);
    }
    for (const auto& [u, v] : reduction(before_, n))
      for (std::size_t a : unit_tasks[u])
        for (std::size_t b : unit_tasks[v]) before_pairs_.emplace_back(a, b);
    std::sort(before_pairs_.begin(), before_pairs_.end());
    // Dilworth: width = tasks - maximum matching in the comparability bipartite graph.
    const std::size_t t = task_name_.size();
    std::vector<std::size_t> match(t, t);
    std::vector<char> seen;
    std::size_t matched = 0;
    const auto augment = [&](auto&& self, std::size_t a) -> bool {
      for (std::size_t b = 0; b < t; ++b) {
        if (!before(a, b) || seen[b]) continue;
        seen[b] = 1;
        if (match[b] == t || self(self, match[b])) {
          match[b] = a;
          return true;
        }
      }
      return false;
    };
    for (std::size_t a = 0; a < t; ++a) {
      seen.assign(t, 0);
      if (augment(augment, a)) ++matched;
    }
    width_ = t - matched;
  }

  std::vector<subtask> units_;
  std::vector<char> before_;
  std::vector<char> less_equal_;
  std::vector<char> opposed_;
  std::vector<std::string> task_name_;
  std::vector<std::size_t> task_unit_;
  std::vector<std::pair<std::size_t, std::size_t>> before_pairs_;
  std::vector<std::vector<std::size_t>> together_groups_;
  std::size_t width_ = 0;
};

namespace detail {

inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

inline void json_pairs(std::ostream& os,
                       const std::vector<std::pair<std::size_t, std::size_t>>& v) {
  os << '[';
  for (std::size_t k = 0; k < v.size(); ++k)
    os << (k ? "," : "") << '[' << v[k].first << ',' << v[k].second << ']';
  os << ']';
}

inline void json_names(std::ostream& os, const std::vector<std::string>& v) {
  os << '[';
  for (std::size_t k = 0; k < v.size(); ++k) os << (k ? "," : "") << json_string(v[k]);
  os << ']';
}

}  // namespace detail

/// The poset as a JSON object: `tasks` (names), `before` (covering pairs of task indices),
/// `together` (groups), `subtasks` (label, self-loop forbidden set or null, run index,
/// part), `less_equal` and `opposed` (pairs of subtask indices, Liu's relations).
inline void write_json(std::ostream& os, const poset& p) {
  os << "{\"tasks\":";
  std::vector<std::string> names;
  for (std::size_t t = 0; t < p.task_count(); ++t) names.push_back(p.task_name(t));
  detail::json_names(os, names);
  os << ",\"before\":";
  detail::json_pairs(os, p.before_pairs());
  os << ",\"together\":[";
  for (std::size_t g = 0; g < p.together_groups().size(); ++g) {
    os << (g ? "," : "") << '[';
    const auto& group = p.together_groups()[g];
    for (std::size_t k = 0; k < group.size(); ++k) os << (k ? "," : "") << group[k];
    os << ']';
  }
  os << "],\"subtasks\":[";
  for (std::size_t i = 0; i < p.subtask_count(); ++i) {
    const subtask& s = p.subtasks()[i];
    os << (i ? "," : "") << "{\"label\":";
    detail::json_names(os, s.label);
    os << ",\"self_loop_forbidden\":";
    if (s.self_loop_forbidden) {
      detail::json_names(os, *s.self_loop_forbidden);
    } else {
      os << "null";
    }
    os << ",\"run_index\":" << s.run_index << ",\"part\":" << s.part << '}';
  }
  os << "],\"less_equal\":";
  detail::json_pairs(os, p.less_equal_pairs());
  os << ",\"opposed\":";
  detail::json_pairs(os, p.opposed_pairs());
  os << '}';
}

[[nodiscard]] inline std::string to_json(const poset& p) {
  std::ostringstream os;
  write_json(os, p);
  return os.str();
}

/// The poset as a Graphviz digraph: solid edges for `before` (covering pairs), dashed
/// undirected edges inside `together` groups, which share a rank.
inline void write_dot(std::ostream& os, const poset& p) {
  os << "digraph poset {\n  rankdir=LR;\n  node [shape=box];\n";
  for (std::size_t t = 0; t < p.task_count(); ++t) {
    os << "  t" << t << " [label=" << detail::json_string(p.task_name(t)) << "];\n";
  }
  for (const auto& [a, b] : p.before_pairs()) os << "  t" << a << " -> t" << b << ";\n";
  for (const auto& g : p.together_groups()) {
    os << "  { rank=same;";
    for (std::size_t t : g) os << " t" << t << ";";
    os << " }\n";
    for (std::size_t k = 1; k < g.size(); ++k) {
      os << "  t" << g[k - 1] << " -> t" << g[k]
         << " [style=dashed, dir=none, label=\"together\"];\n";
    }
  }
  os << "}\n";
}

[[nodiscard]] inline std::string to_dot(const poset& p) {
  std::ostringstream os;
  write_dot(os, p);
  return os.str();
}

}  // namespace hulk::ltl
