#pragma once
/// @file
/// Missions as products of independent parts. HULK's missions are conjunctions of task
/// templates over distinct regions (paper, Sec. V; tasks of different missions, and of
/// different templates, are independent), and the minimal DFA of a conjunction of k
/// independent parts has about the product of their sizes: 8^k states for k templates.
/// Following Liu, Guo, Bao, Li (Research 2024, "poset products"), which never builds the
/// automaton of the whole conjunction, `mission_automaton` splits the top-level conjunction
/// into groups of conjuncts over pairwise disjoint propositions, builds one minimal DFA per
/// group, and runs them side by side.
///
/// Exactness: for conjuncts over disjoint propositions, a prefix is good for the
/// conjunction iff it is good for every part, and bad iff it is bad for some part
/// (continuations of different parts can be chosen independently). So `verdict` and
/// `accepts` are exactly those of the monolithic automaton.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hulk/core/status.hpp"
#include "hulk/ltl/automaton.hpp"
#include "hulk/ltl/formula.hpp"
#include "hulk/ltl/letter.hpp"
#include "hulk/ltl/nnf.hpp"
#include "hulk/ltl/parser.hpp"

namespace hulk::ltl {

namespace detail {

inline void collect_conjuncts(const formula& f, node_index i, std::vector<node_index>& out) {
  const formula_node& n = f.node(i);
  if (n.kind == op::and_) {
    collect_conjuncts(f, n.left, out);
    collect_conjuncts(f, n.right, out);
    return;
  }
  out.push_back(i);
}

inline void collect_props(const formula& f, node_index i, std::vector<std::uint32_t>& out) {
  const formula_node& n = f.node(i);
  if (n.kind == op::prop) out.push_back(n.prop);
  if (n.left != no_node) collect_props(f, n.left, out);
  if (n.right != no_node) collect_props(f, n.right, out);
}

inline node_index copy_subtree(const formula& f, node_index i, formula_builder& b) {
  const formula_node& n = f.node(i);
  switch (n.kind) {
    case op::true_:
      return b.constant(true, n.column);
    case op::false_:
      return b.constant(false, n.column);
    case op::prop:
      return b.proposition(f.proposition_name(n), n.column);
    default:
      break;
  }
  const node_index l = copy_subtree(f, n.left, b);
  if (is_unary(n.kind)) return b.unary(n.kind, l, n.column);
  const node_index r = copy_subtree(f, n.right, b);
  return b.binary(n.kind, l, r, n.column);
}

}  // namespace detail

/// The top-level conjunction of `f` (brought to sc-LTL normal form) split into groups of
/// conjuncts whose propositions are disjoint from every other group's, in order of first
/// appearance. A formula without such structure is one group. A group's conjuncts are
/// joined left to right, or as a balanced tree when the chain would be higher than
/// `max_formula_height`.
[[nodiscard]] inline std::vector<formula> independent_parts(const formula& f) {
  const formula nnf = to_sc_ltl(f);
  std::vector<node_index> conjuncts;
  detail::collect_conjuncts(nnf, nnf.root(), conjuncts);
  const std::size_t props = nnf.propositions().size();
  std::vector<std::uint32_t> parent(props);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::vector<std::uint32_t>> conjunct_props(conjuncts.size());
  for (std::size_t c = 0; c < conjuncts.size(); ++c) {
    detail::collect_props(nnf, conjuncts[c], conjunct_props[c]);
    for (std::size_t k = 1; k < conjunct_props[c].size(); ++k) {
      parent[find(conjunct_props[c][k])] = find(conjunct_props[c][0]);
    }
  }
  // Constant conjuncts (only possible when the whole formula is constant) join group 0.
  std::vector<std::uint32_t> group_of_root(props, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::vector<node_index>> groups;
  for (std::size_t c = 0; c < conjuncts.size(); ++c) {
    std::size_t g = 0;
    if (!conjunct_props[c].empty()) {
      const std::uint32_t root = find(conjunct_props[c][0]);
      if (group_of_root[root] == std::numeric_limits<std::uint32_t>::max()) {
        group_of_root[root] = static_cast<std::uint32_t>(groups.size());
        groups.emplace_back();
      }
      g = group_of_root[root];
    } else if (groups.empty()) {
      groups.emplace_back();
    }
    groups[g].push_back(conjuncts[c]);
  }
  // Heights, to keep a regrouped conjunction within max_formula_height: a group is a
  // left-deep chain (as written) when that fits, else a balanced tree.
  std::vector<std::size_t> height(nnf.size(), 1);
  for (std::size_t i = 0; i < nnf.size(); ++i) {
    const formula_node& n = nnf.node(static_cast<node_index>(i));
    if (n.left != no_node) height[i] = std::max(height[i], height[n.left] + 1);
    if (n.right != no_node) height[i] = std::max(height[i], height[n.right] + 1);
  }
  std::vector<formula> out;
  for (const auto& group : groups) {
    formula_builder b;
    std::size_t tallest = 0;
    for (node_index c : group) tallest = std::max(tallest, height[c]);
    std::vector<node_index> roots;
    for (node_index c : group) roots.push_back(detail::copy_subtree(nnf, c, b));
    if (group.size() - 1 + tallest <= max_formula_height) {
      node_index root = roots[0];
      for (std::size_t k = 1; k < group.size(); ++k) {
        root = b.binary(op::and_, root, roots[k], nnf.node(group[k]).column);
      }
      out.push_back(b.build(root));
      continue;
    }
    while (roots.size() > 1) {
      std::vector<node_index> paired;
      for (std::size_t k = 0; k + 1 < roots.size(); k += 2) {
        paired.push_back(b.binary(op::and_, roots[k], roots[k + 1], b.node(roots[k + 1]).column));
      }
      if (roots.size() % 2 != 0) paired.push_back(roots.back());
      roots = std::move(paired);
    }
    out.push_back(b.build(roots[0]));
  }
  return out;
}

class mission_automaton;

struct mission_automaton_result;

/// Independent parts of a mission, each with its minimal DFA, run as a product.
class mission_automaton {
 public:
  /// One automaton state per part.
  using state_type = std::vector<automaton::state_type>;

  /// All propositions of the mission, as in its letters.
  [[nodiscard]] const std::vector<std::string>& propositions() const noexcept { return props_; }
  [[nodiscard]] std::size_t part_count() const noexcept { return parts_.size(); }
  [[nodiscard]] const automaton& part(std::size_t i) const { return parts_.at(i); }
  [[nodiscard]] const formula& part_formula(std::size_t i) const { return formulas_.at(i); }
  /// For each proposition of part `i`, its index among the mission's propositions.
  [[nodiscard]] std::span<const std::size_t> part_propositions(std::size_t i) const {
    return prop_map_.at(i);
  }
  /// Total number of states over the parts (the product is never built).
  [[nodiscard]] std::size_t state_count() const noexcept {
    std::size_t n = 0;
    for (const automaton& a : parts_) n += a.state_count();
    return n;
  }

  /// The mission letter `l` seen by part `i`.
  [[nodiscard]] letter project(const letter& l, std::size_t i) const {
    letter out;
    const auto& map = prop_map_.at(i);
    for (std::size_t p = 0; p < map.size(); ++p)
      if (l.contains(map[p])) out.insert(p);
    return out;
  }

  [[nodiscard]] state_type initial() const {
    state_type s(parts_.size());
    for (std::size_t i = 0; i < parts_.size(); ++i) s[i] = parts_[i].initial();
    return s;
  }
  [[nodiscard]] state_type step(state_type s, const letter& l) const {
    for (std::size_t i = 0; i < parts_.size(); ++i) s[i] = parts_[i].step(s[i], project(l, i));
    return s;
  }
  [[nodiscard]] state_type run(state_type s, std::span<const letter> w) const {
    for (const letter& l : w) s = step(std::move(s), l);
    return s;
  }
  [[nodiscard]] state_type run(std::span<const letter> w) const { return run(initial(), w); }
  [[nodiscard]] bool is_accepting(const state_type& s) const {
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!parts_[i].is_accepting(s.at(i))) return false;
    return true;
  }
  [[nodiscard]] bool is_rejecting(const state_type& s) const {
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (parts_[i].is_rejecting(s.at(i))) return true;
    return false;
  }
  [[nodiscard]] prefix_verdict verdict(const state_type& s) const {
    return is_accepting(s)   ? prefix_verdict::good
           : is_rejecting(s) ? prefix_verdict::bad
                             : prefix_verdict::inconclusive;
  }
  [[nodiscard]] prefix_verdict verdict(std::span<const letter> w) const { return verdict(run(w)); }
  [[nodiscard]] bool accepts(std::span<const letter> w) const { return is_accepting(run(w)); }
  /// Fewest steps to acceptance: the parts progress in parallel, so the largest distance.
  [[nodiscard]] std::size_t distance_to_accepting(const state_type& s) const {
    std::size_t d = 0;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      const std::size_t di = parts_[i].distance_to_accepting(s.at(i));
      if (di == automaton::unreachable) return automaton::unreachable;
      d = std::max(d, di);
    }
    return d;
  }

  [[nodiscard]] word parse_word(std::string_view text) const {
    return ltl::parse_word(text, props_);
  }

 private:
  friend mission_automaton_result build_mission_automaton(const formula&, const automaton_options&);
  mission_automaton() = default;

  std::vector<std::string> props_;
  std::vector<formula> formulas_;
  std::vector<automaton> parts_;
  std::vector<std::vector<std::size_t>> prop_map_;
};

/// Outcome of `build_mission_automaton`: `optimal`, or `node_limit` when some part hit
/// `max_states` (then `dfa` is empty and `message` names the part).
struct [[nodiscard]] mission_automaton_result {
  hulk::status status = hulk::status::invalid_input;
  std::string message;
  std::optional<mission_automaton> dfa;
  duration time_s = 0.0;
};

/// Splits `f` into independent parts and builds each part's automaton. Throws like
/// `build_automaton` for a formula that is not sc-LTL.
[[nodiscard]] inline mission_automaton_result build_mission_automaton(
    const formula& f, const automaton_options& options = {}) {
  const auto start = std::chrono::steady_clock::now();
  mission_automaton_result result;
  mission_automaton m;
  m.props_ = f.propositions();
  m.formulas_ = independent_parts(f);
  for (std::size_t i = 0; i < m.formulas_.size(); ++i) {
    automaton_result r = build_automaton(m.formulas_[i], options);
    if (!r.dfa) {
      result.status = r.status;
      result.message =
          "part " + std::to_string(i) + " (" + to_short_string(m.formulas_[i]) + "): " + r.message;
      return result;
    }
    std::vector<std::size_t> map;
    for (const std::string& name : r.dfa->propositions()) map.push_back(*index_of(m.props_, name));
    m.prop_map_.push_back(std::move(map));
    m.parts_.push_back(std::move(*r.dfa));
  }
  result.status = status::optimal;
  result.dfa = std::move(m);
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// `build_mission_automaton(f).dfa`; throws `hulk::invalid_argument` at the state limit.
[[nodiscard]] inline mission_automaton make_mission_automaton(
    const formula& f, const automaton_options& options = {}) {
  mission_automaton_result r = build_mission_automaton(f, options);
  if (!r.dfa) throw invalid_argument("make_mission_automaton: " + r.message);
  return std::move(*r.dfa);
}

[[nodiscard]] inline mission_automaton make_mission_automaton(
    std::string_view text, const automaton_options& options = {}) {
  return make_mission_automaton(parse(text), options);
}

}  // namespace hulk::ltl
