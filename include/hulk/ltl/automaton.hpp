#pragma once
/// @file
/// The deterministic automaton of good prefixes of an sc-LTL mission (paper, Sec. III-A.1
/// builds the mission automaton B of `phi`; hulk builds its own instead of calling ltl2ba).
/// The API follows OMPL's `Automaton` for co-safe LTL: `step`, `run`, `accepts`, distance to
/// accepting, plus a three-valued verdict on finite prefixes.
///
/// Semantics: a finite word is a *good* prefix of `phi` when every infinite continuation
/// satisfies `phi` (standard LTL over infinite words), *bad* when none does, *inconclusive*
/// otherwise. The automaton is complete and minimal: the good prefixes are exactly the words
/// that end in its single accepting state (a sink), the bad ones those that end in its
/// rejecting sink. Edge guards are BDDs over the propositions, never lists of letters.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/units.hpp"
#include "hulk/ltl/detail/decision_diagram.hpp"
#include "hulk/ltl/detail/progression.hpp"
#include "hulk/ltl/formula.hpp"
#include "hulk/ltl/letter.hpp"
#include "hulk/ltl/nnf.hpp"
#include "hulk/ltl/parser.hpp"

namespace hulk::ltl {

/// What a finite prefix says about a co-safe formula.
enum class prefix_verdict : std::uint8_t {
  good,          ///< Every continuation satisfies the formula.
  bad,           ///< No continuation satisfies it.
  inconclusive,  ///< Some continuations do, some do not.
};

[[nodiscard]] constexpr std::string_view to_string(prefix_verdict v) noexcept {
  switch (v) {
    case prefix_verdict::good:
      return "good";
    case prefix_verdict::bad:
      return "bad";
    case prefix_verdict::inconclusive:
      return "inconclusive";
  }
  return "?";
}

inline std::ostream& operator<<(std::ostream& os, prefix_verdict v) { return os << to_string(v); }

/// A conjunction of literals: every proposition of `positive` true, every one of
/// `negative` false.
struct cube {
  letter positive;
  letter negative;
};

/// An infinite word `prefix loop loop loop ...`.
struct lasso {
  word prefix;
  word loop;
};

/// Limits of the construction. Each one, when hit, makes `build_automaton` return status
/// `node_limit` with a message naming it; together they bound time and memory, not only the
/// size of the result (the transition function of one state of `F p1 & ... & F pk` already
/// has 2^k paths, so a state count checked between states comes too late).
struct automaton_options {
  /// Residual states the progression may create before the construction gives up (the
  /// DFA of a conjunction of k independent tasks has about 2^k states).
  std::size_t max_states = std::size_t{1} << 16;
  /// Decision-diagram nodes (Boolean functions over propositions and obligations) the
  /// construction may create, checked as each node is made: about 50 bytes each, so the
  /// default (2^22) bounds this part of the memory to about 200 MB.
  std::size_t max_bdd_nodes = std::size_t{1} << 22;
  /// Elementary steps (if-then-else recursions that miss the computed table, plus nodes
  /// visited while cutting transition functions), checked as they happen; the default
  /// (2^26) is a few seconds.
  std::size_t max_work = std::size_t{1} << 26;
  /// Propositions plus temporal subformulas of one formula (the levels of its decision
  /// diagrams, which the operations recurse over; bounds their stack use).
  std::size_t max_variables = 4096;
};

struct automaton_result;

class automaton {
 public:
  using state_type = std::uint32_t;
  /// Handle of an edge guard; see `holds`, `cubes`, `minimal_letters`.
  using guard_type = std::uint32_t;

  struct edge {
    guard_type guard;
    state_type target;
  };

  static constexpr std::size_t unreachable = std::numeric_limits<std::size_t>::max();

  /// The propositions, indexed as in letters (the formula's order of first appearance).
  [[nodiscard]] const std::vector<std::string>& propositions() const noexcept { return props_; }
  /// The formula text the automaton was built from.
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

  [[nodiscard]] std::size_t state_count() const noexcept { return states_.size(); }
  [[nodiscard]] std::size_t edge_count() const noexcept { return edges_.size(); }
  [[nodiscard]] state_type initial() const noexcept { return 0; }
  [[nodiscard]] bool is_accepting(state_type s) const { return states_.at(s).accepting; }
  [[nodiscard]] bool is_rejecting(state_type s) const { return states_.at(s).rejecting; }
  [[nodiscard]] std::optional<state_type> accepting_state() const { return find(true); }
  [[nodiscard]] std::optional<state_type> rejecting_state() const { return find(false); }

  /// Outgoing edges of `s`, one per target, sorted by target; their guards partition the
  /// letters.
  [[nodiscard]] std::span<const edge> edges(state_type s) const {
    const state_data& d = states_.at(s);
    return {edges_.data() + d.first_edge, d.edge_count};
  }
  /// The guard of the self-loop of `s`, if it has one.
  [[nodiscard]] std::optional<guard_type> self_loop(state_type s) const {
    for (const edge& e : edges(s))
      if (e.target == s) return e.guard;
    return std::nullopt;
  }

  [[nodiscard]] state_type step(state_type s, const letter& l) const {
    const auto leaf =
        trans_.walk(states_.at(s).root, [&](std::uint32_t p) { return l.contains(p); });
    return detail::decision_diagram::leaf_value(leaf);
  }
  [[nodiscard]] state_type run(state_type s, std::span<const letter> w) const {
    for (const letter& l : w) s = step(s, l);
    return s;
  }
  [[nodiscard]] state_type run(std::span<const letter> w) const { return run(initial(), w); }
  /// True when `w` is a good prefix: every infinite continuation satisfies the formula.
  [[nodiscard]] bool accepts(std::span<const letter> w) const { return is_accepting(run(w)); }
  [[nodiscard]] prefix_verdict verdict(state_type s) const {
    return is_accepting(s)   ? prefix_verdict::good
           : is_rejecting(s) ? prefix_verdict::bad
                             : prefix_verdict::inconclusive;
  }
  [[nodiscard]] prefix_verdict verdict(std::span<const letter> w) const { return verdict(run(w)); }

  /// Fewest steps from `s` to the accepting state (OMPL's distance to accepting);
  /// `unreachable` from the rejecting sink or when nothing is accepted.
  [[nodiscard]] std::size_t distance_to_accepting(state_type s) const {
    return states_.at(s).distance;
  }

  [[nodiscard]] bool holds(guard_type g, const letter& l) const {
    const guard_data& d = guards_.at(g);
    return trans_.walk(states_[d.state].root, [&](std::uint32_t p) { return l.contains(p); }) ==
           detail::decision_diagram::leaf(d.target);
  }
  /// True when the guard admits every letter (its state has a single successor).
  [[nodiscard]] bool is_true(guard_type g) const {
    const guard_data& d = guards_.at(g);
    return states_[d.state].root == detail::decision_diagram::leaf(d.target);
  }
  /// The guard as a disjunction of disjoint cubes (one per BDD path to true).
  [[nodiscard]] std::vector<cube> cubes(guard_type g) const {
    std::vector<cube> out;
    cube current;
    const guard_data& d = guards_.at(g);
    collect_cubes(states_[d.state].root, detail::decision_diagram::leaf(d.target), current, out);
    return out;
  }
  /// Guards with more path cubes than this print unmerged: merging is cubic in the cubes,
  /// and a guard such as the parity of k propositions has 2^(k-1) of them.
  static constexpr std::size_t max_merged_cubes = 128;

  /// The guard as a short disjunction of cubes: the disjoint path cubes with pairs that
  /// differ in one literal merged, as long as any such pair exists (for printing), when
  /// there are at most `max_merged_cubes` of them.
  [[nodiscard]] std::vector<cube> merged_cubes(guard_type g) const {
    std::vector<cube> cs = cubes(g);
    for (bool merged = cs.size() <= max_merged_cubes; merged;) {
      merged = false;
      for (std::size_t i = 0; i < cs.size() && !merged; ++i) {
        for (std::size_t j = i + 1; j < cs.size() && !merged; ++j) {
          // Same variables, opposite on exactly one: x & c | !x & c == c.
          const letter vi = cs[i].positive | cs[i].negative;
          if (vi != (cs[j].positive | cs[j].negative)) continue;
          std::size_t differing = 0, var = 0;
          for (std::size_t p : vi.elements()) {
            if (cs[i].positive.contains(p) != cs[j].positive.contains(p)) {
              ++differing;
              var = p;
            }
          }
          if (differing != 1) continue;
          cs[i].positive.erase(var);
          cs[i].negative.erase(var);
          cs.erase(cs.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
    }
    return cs;
  }
  /// The guard in formula syntax over the proposition names, e.g. `a & !b | c`.
  [[nodiscard]] std::string guard_to_string(guard_type g) const {
    if (is_true(g)) return "true";
    std::string out;
    for (const cube& c : merged_cubes(g)) {
      if (!out.empty()) out += " | ";
      std::string term;
      for (std::size_t p = 0; p < props_.size(); ++p) {
        const bool pos = c.positive.contains(p);
        if (!pos && !c.negative.contains(p)) continue;
        if (!term.empty()) term += " & ";
        if (!pos) term += '!';
        term += props_[p];
      }
      out += term.empty() ? "true" : term;
    }
    return out;
  }
  /// The letters that satisfy `g` and have no satisfying proper subset, smallest first.
  /// These are the minimal enabling labels of Liu et al. (Automatica 2024, Def. of subtasks).
  [[nodiscard]] std::vector<letter> minimal_letters(guard_type g) const {
    std::map<detail::decision_diagram::ref, std::vector<letter>> memo;
    const guard_data& d = guards_.at(g);
    std::vector<letter> out =
        minimal_sets(states_[d.state].root, detail::decision_diagram::leaf(d.target), memo);
    std::sort(out.begin(), out.end(), [](const letter& a, const letter& b) {
      return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    return out;
  }

  /// A shortest word from `s` to the accepting state, if there is one.
  [[nodiscard]] std::optional<word> good_continuation(state_type s) const {
    const std::size_t d = distance_to_accepting(s);
    if (d == unreachable) return std::nullopt;
    word w;
    while (!is_accepting(s)) {
      for (const edge& e : edges(s)) {
        if (states_[e.target].distance + 1 == states_[s].distance) {
          w.push_back(minimal_letters(e.guard).front());
          s = e.target;
          break;
        }
      }
    }
    return w;
  }
  /// An infinite continuation from `s` that never reaches the accepting state (so it
  /// violates the formula), if there is one.
  [[nodiscard]] std::optional<lasso> bad_continuation(state_type s) const {
    if (is_accepting(s)) return std::nullopt;
    std::vector<state_type> path{s};
    std::vector<letter> letters;
    std::vector<std::size_t> seen(states_.size(), unreachable);
    seen[s] = 0;
    while (true) {
      // A state that is not accepting is not valid, so some successor is not valid either.
      const edge* chosen = nullptr;
      for (const edge& e : edges(s)) {
        if (!is_accepting(e.target)) {
          chosen = &e;
          break;
        }
      }
      if (chosen == nullptr) throw internal_error("automaton: a non-accepting state is valid");
      letters.push_back(minimal_letters(chosen->guard).front());
      s = chosen->target;
      if (seen[s] != unreachable) {
        lasso l;
        l.prefix.assign(letters.begin(), letters.begin() + static_cast<std::ptrdiff_t>(seen[s]));
        l.loop.assign(letters.begin() + static_cast<std::ptrdiff_t>(seen[s]), letters.end());
        return l;
      }
      seen[s] = letters.size();
      path.push_back(s);
    }
  }

  /// The letter of the named propositions (unknown names are ignored).
  [[nodiscard]] letter make_letter(std::initializer_list<std::string_view> names) const {
    return ltl::make_letter(props_, names);
  }
  /// Parses a word such as `{a,b} {} {c}` over this automaton's propositions.
  [[nodiscard]] word parse_word(std::string_view text) const {
    return ltl::parse_word(text, props_);
  }

 private:
  friend automaton_result build_automaton(const formula&, const automaton_options&);

  struct state_data {
    bool accepting = false;
    bool rejecting = false;
    detail::decision_diagram::ref root = 0;  ///< Transition function; leaves are states.
    std::uint32_t first_edge = 0;
    std::uint32_t edge_count = 0;
    std::size_t distance = unreachable;
  };

  automaton() = default;

  std::optional<state_type> find(bool accepting) const {
    for (std::size_t s = 0; s < states_.size(); ++s) {
      if (accepting ? states_[s].accepting : states_[s].rejecting) {
        return static_cast<state_type>(s);
      }
    }
    return std::nullopt;
  }

  // Paths of the transition diagram that end in `target`, one cube each.
  void collect_cubes(detail::decision_diagram::ref r, detail::decision_diagram::ref target,
                     cube& current, std::vector<cube>& out) const {
    if (detail::decision_diagram::is_leaf(r)) {
      if (r == target) out.push_back(current);
      return;
    }
    const std::uint32_t v = trans_.var(r);
    current.negative.insert(v);
    collect_cubes(trans_.low(r), target, current, out);
    current.negative.erase(v);
    current.positive.insert(v);
    collect_cubes(trans_.high(r), target, current, out);
    current.positive.erase(v);
  }

  // Subset-minimal letters leading from `r` to `target`: those of the low branch, and
  // those of the high branch (plus the tested variable) that contain none of the low ones.
  std::vector<letter> minimal_sets(
      detail::decision_diagram::ref r, detail::decision_diagram::ref target,
      std::map<detail::decision_diagram::ref, std::vector<letter>>& memo) const {
    if (detail::decision_diagram::is_leaf(r)) {
      if (r == target) return {letter{}};
      return {};
    }
    if (auto it = memo.find(r); it != memo.end()) return it->second;
    std::vector<letter> result = minimal_sets(trans_.low(r), target, memo);
    const std::size_t without = result.size();
    for (letter t : minimal_sets(trans_.high(r), target, memo)) {
      bool dominated = false;
      for (std::size_t k = 0; k < without && !dominated; ++k) dominated = result[k].subset_of(t);
      if (dominated) continue;
      t.insert(trans_.var(r));
      result.push_back(std::move(t));
    }
    memo.emplace(r, result);
    return result;
  }

  // Distinct leaves of the state's diagram, i.e. its successors.
  void collect_targets(detail::decision_diagram::ref r, std::vector<state_type>& out,
                       std::vector<std::uint32_t>& seen, std::uint32_t epoch) const {
    if (detail::decision_diagram::is_leaf(r)) {
      out.push_back(detail::decision_diagram::leaf_value(r));
      return;
    }
    if (seen[r] == epoch) return;
    seen[r] = epoch;
    collect_targets(trans_.low(r), out, seen, epoch);
    collect_targets(trans_.high(r), out, seen, epoch);
  }

  void compute_distances() {
    std::vector<std::vector<state_type>> preds(states_.size());
    for (std::size_t s = 0; s < states_.size(); ++s) {
      for (const edge& e : edges(static_cast<state_type>(s))) {
        if (e.target != s) preds[e.target].push_back(static_cast<state_type>(s));
      }
    }
    std::vector<state_type> queue;
    for (std::size_t s = 0; s < states_.size(); ++s) {
      if (states_[s].accepting) {
        states_[s].distance = 0;
        queue.push_back(static_cast<state_type>(s));
      }
    }
    for (std::size_t k = 0; k < queue.size(); ++k) {
      for (state_type p : preds[queue[k]]) {
        if (states_[p].distance == unreachable) {
          states_[p].distance = states_[queue[k]].distance + 1;
          queue.push_back(p);
        }
      }
    }
  }

  std::vector<std::string> props_;
  std::string name_;
  struct guard_data {
    state_type state;
    state_type target;
  };
  detail::decision_diagram trans_;
  std::vector<guard_data> guards_;  ///< One per edge, indexed like `edges_`.
  std::vector<state_data> states_;
  std::vector<edge> edges_;
};

/// Outcome of `build_automaton`: `optimal` with the automaton, or `node_limit` when the
/// construction hit one of the limits of `automaton_options` (then `dfa` is empty and
/// `message` names the limit).
struct [[nodiscard]] automaton_result {
  hulk::status status = hulk::status::invalid_input;
  std::string message;
  std::optional<automaton> dfa;
  std::size_t residual_states = 0;  ///< States before minimization.
  duration time_s = 0.0;
};

[[nodiscard]] automaton_result build_automaton(const formula& f,
                                               const automaton_options& options = {});

/// Builds the minimal automaton of good prefixes of `f` (any LTL formula; it is brought to
/// sc-LTL normal form first, and `co_safety_error` is thrown when it is not sc-LTL).
inline automaton_result build_automaton(const formula& f, const automaton_options& options) {
  const auto start = std::chrono::steady_clock::now();
  const formula nnf = to_sc_ltl(f);
  automaton_result result;
  detail::progression_builder builder(
      nnf, detail::progression_budget{options.max_states, options.max_bdd_nodes, options.max_work,
                                      options.max_variables});
  detail::raw_dfa raw = builder.build();
  result.residual_states = raw.residual.size();
  if (raw.truncated) {
    result.status = status::node_limit;
    result.message = std::move(raw.limit);
    result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  detail::minimal_dfa min = detail::minimize(raw);
  automaton a;
  a.props_ = f.propositions();
  a.name_ = to_string(f);
  a.trans_ = std::move(min.trans);
  std::vector<std::uint32_t> seen(a.trans_.size(), 0);
  std::vector<automaton::state_type> targets;
  for (std::size_t s = 0; s < min.root.size(); ++s) {
    automaton::state_data d;
    d.accepting = min.accepting[s] != 0;
    d.rejecting = min.rejecting[s] != 0;
    d.root = min.root[s];
    d.first_edge = static_cast<std::uint32_t>(a.edges_.size());
    targets.clear();
    a.collect_targets(d.root, targets, seen, static_cast<std::uint32_t>(s + 1));
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (automaton::state_type t : targets) {
      a.edges_.push_back({static_cast<automaton::guard_type>(a.guards_.size()), t});
      a.guards_.push_back({static_cast<automaton::state_type>(s), t});
    }
    d.edge_count = static_cast<std::uint32_t>(targets.size());
    a.states_.push_back(d);
  }
  a.compute_distances();
  result.status = status::optimal;
  result.dfa = std::move(a);
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

/// `build_automaton(f).dfa`; throws `hulk::invalid_argument` when a limit is hit.
[[nodiscard]] inline automaton make_automaton(const formula& f,
                                              const automaton_options& options = {}) {
  automaton_result r = build_automaton(f, options);
  if (!r.dfa) throw invalid_argument("make_automaton: " + r.message);
  return std::move(*r.dfa);
}

/// Parses `text` and builds its automaton (see `parse`, `build_automaton`).
[[nodiscard]] inline automaton make_automaton(std::string_view text,
                                              const automaton_options& options = {}) {
  return make_automaton(parse(text), options);
}

}  // namespace hulk::ltl
