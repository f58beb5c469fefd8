#pragma once
/// @file
/// Deterministic automaton of good prefixes by formula progression (Bacchus and Kabanza,
/// "Planning for temporally extended goals", 1998; the residual-formula view of co-safe
/// LTL of Kupferman and Vardi, "Model checking of safety properties", 2001).
///
/// A state is the residual obligation left after reading a prefix: a positive Boolean
/// combination of the formula's temporal subformulas ("atoms"), kept as a BDD over atom
/// variables, so equivalent residuals are one state and the state space is finite. One
/// step substitutes every atom by its one-step unfolding (`F a = a | X F a`,
/// `a U b = b | (a & X(a U b))`, `a M b = b & (a | X(a M b))`), which yields a BDD over the
/// current propositions (upper levels) and the next obligations (lower levels). The nodes
/// where the proposition levels end are exactly the successor states; the part above them,
/// copied into a multi-terminal decision diagram whose leaves are those successors, is the
/// state's whole transition function. No letter is ever enumerated.
///
/// Exactness. For sc-LTL, an infinite word satisfies a residual iff its progression reaches
/// the residual `true` after finitely many steps. Hence a residual is valid (every
/// continuation satisfies it; a good prefix has been read) iff no infinite path from it
/// avoids `true`, and unsatisfiable iff `true` is unreachable from it. Both are computed on
/// the finite progression graph, and Moore refinement then yields the minimal DFA of good
/// prefixes, with one accepting sink and one rejecting sink.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hulk/core/assert.hpp"
#include "hulk/core/error.hpp"
#include "hulk/ltl/detail/bdd.hpp"
#include "hulk/ltl/detail/decision_diagram.hpp"
#include "hulk/ltl/formula.hpp"

namespace hulk::ltl::detail {

using bdd_ref = bdd_manager::ref;

using dd_ref = decision_diagram::ref;

/// The DFA before minimization. State `s` steps by walking `trans` from `root[s]`; the
/// leaves are successor states.
struct raw_dfa {
  decision_diagram trans;
  std::uint32_t prop_count = 0;
  std::vector<bdd_ref> residual;                       ///< Per state, over obligation variables.
  std::vector<dd_ref> root;                            ///< Per state.
  std::vector<std::vector<std::uint32_t>> successors;  ///< Per state, distinct.
  bool truncated = false;                              ///< Stopped at a limit.
  std::string limit;                                   ///< Which limit, when truncated.
};

/// The limits of one construction (see `automaton_options`).
struct progression_budget {
  std::size_t max_states = std::numeric_limits<std::size_t>::max();
  std::size_t max_bdd_nodes = std::numeric_limits<std::size_t>::max();
  std::size_t max_work = std::numeric_limits<std::size_t>::max();
  std::size_t max_variables = std::numeric_limits<std::size_t>::max();
};

class progression_builder {
 public:
  progression_builder(const formula& nnf, const progression_budget& budget)
      : f_(nnf), budget_(budget) {
    dfa_.prop_count = static_cast<std::uint32_t>(nnf.propositions().size());
    bdd_.set_budget(budget.max_bdd_nodes, budget.max_work);
  }

  raw_dfa build() {
    intern_all();
    // Every atom and every proposition is one BDD level, and the BDD operations recurse
    // once per level: the variable count bounds their stack use. atom() stops creating
    // levels past the limit.
    if (dfa_.prop_count > budget_.max_variables) return stop(variables_message());
    for (std::uint32_t p = 0; p < dfa_.prop_count; ++p) subst_.push_back(bdd_.variable(p));
    const bdd_ref initial = encode(term_of_[f_.root()]);
    while (!pending_.empty() && !bdd_.exhausted() && !too_many_variables_) {
      const std::uint32_t t = pending_.back();
      pending_.pop_back();
      const bdd_ref u = unfold(t);
      subst_[atom_var_[t]] = u;
    }
    if (too_many_variables_) return stop(variables_message());
    if (over_budget()) return stop(budget_message());
    state_id(initial);
    for (std::size_t s = 0; s < dfa_.residual.size(); ++s) {
      const bdd_ref r = dfa_.residual[s];
      if (bdd_manager::is_terminal(r)) {
        dfa_.root[s] = decision_diagram::leaf(static_cast<std::uint32_t>(s));
        dfa_.successors[s] = {static_cast<std::uint32_t>(s)};
        continue;
      }
      // A scratch list: state_id() may grow dfa_.successors while transition() runs.
      const bdd_ref composed = compose(r);
      if (over_budget()) return stop(budget_message());
      const dd_ref root = transition(composed, successors_);
      if (dfa_.truncated) return std::move(dfa_);
      if (over_budget()) return stop(budget_message());
      dfa_.root[s] = root;
      dfa_.successors[s] = successors_;
    }
    return std::move(dfa_);
  }

 private:
  struct term {
    op kind;
    std::uint32_t a;
    std::uint32_t b;
    std::uint32_t prop;
  };
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  // Hash-conses the syntax tree, so repeated subformulas (the same F(del & surv) in two
  // conjuncts) become one atom.
  void intern_all() {
    std::map<std::tuple<int, std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> ids;
    term_of_.assign(f_.size(), none);
    for (std::size_t i = 0; i < f_.size(); ++i) {
      const formula_node& n = f_.node(static_cast<node_index>(i));
      const std::uint32_t a = n.left == no_node ? none : term_of_[n.left];
      const std::uint32_t b = n.right == no_node ? none : term_of_[n.right];
      const std::uint32_t p = n.kind == op::prop ? n.prop : none;
      auto key = std::make_tuple(static_cast<int>(n.kind), a, b, p);
      if (n.kind == op::and_ || n.kind == op::or_) {
        if (std::get<1>(key) > std::get<2>(key)) std::swap(std::get<1>(key), std::get<2>(key));
      }
      auto [it, inserted] = ids.try_emplace(key, static_cast<std::uint32_t>(terms_.size()));
      if (inserted) {
        terms_.push_back({n.kind, std::get<1>(key), std::get<2>(key), p});
        atom_var_.push_back(none);
        unfold_.push_back(bdd_manager::no_ref);
      }
      term_of_[i] = it->second;
    }
  }

  bdd_ref atom(std::uint32_t t) {
    if (atom_var_[t] == none && subst_.size() >= budget_.max_variables) {
      too_many_variables_ = true;
      return bdd_manager::false_ref;
    }
    if (atom_var_[t] == none) {
      atom_var_[t] = static_cast<std::uint32_t>(subst_.size());
      subst_.push_back(bdd_manager::no_ref);
      pending_.push_back(t);
    }
    return bdd_.variable(atom_var_[t]);
  }

  // The obligation `t` as a Boolean function of atoms (to be met from the next step on).
  bdd_ref encode(std::uint32_t t) {
    const term& x = terms_[t];
    switch (x.kind) {
      case op::true_:
        return bdd_manager::true_ref;
      case op::false_:
        return bdd_manager::false_ref;
      case op::and_:
        return bdd_.land(encode(x.a), encode(x.b));
      case op::or_:
        return bdd_.lor(encode(x.a), encode(x.b));
      default:
        return atom(t);
    }
  }

  // One-step unfolding of `t`: current propositions and next obligations.
  bdd_ref unfold(std::uint32_t t) {
    if (unfold_[t] != bdd_manager::no_ref) return unfold_[t];
    const term x = terms_[t];
    bdd_manager& m = bdd_;
    bdd_ref r = bdd_manager::false_ref;
    switch (x.kind) {
      case op::true_:
        r = bdd_manager::true_ref;
        break;
      case op::false_:
        r = bdd_manager::false_ref;
        break;
      case op::prop:
        r = m.variable(x.prop);
        break;
      case op::not_:
        HULK_ASSERT(terms_[x.a].kind == op::prop, "negation normal form expected");
        r = m.negated_variable(terms_[x.a].prop);
        break;
      case op::and_: {
        const bdd_ref a = unfold(x.a);
        r = m.land(a, unfold(x.b));
        break;
      }
      case op::or_: {
        const bdd_ref a = unfold(x.a);
        r = m.lor(a, unfold(x.b));
        break;
      }
      case op::next:
        r = encode(x.a);
        break;
      case op::eventually: {
        const bdd_ref a = unfold(x.a);
        r = m.lor(a, atom(t));
        break;
      }
      case op::until: {
        const bdd_ref b = unfold(x.b);
        const bdd_ref a = unfold(x.a);
        r = m.lor(b, m.land(a, atom(t)));
        break;
      }
      case op::strong_release: {
        const bdd_ref b = unfold(x.b);
        const bdd_ref a = unfold(x.a);
        r = m.land(b, m.lor(a, atom(t)));
        break;
      }
      default:
        throw internal_error("progression: operator '" + std::string(to_string(x.kind)) +
                             "' is not sc-LTL; call to_sc_ltl first");
    }
    unfold_[t] = r;
    return r;
  }

  // Substitutes every atom of `f` by its unfolding. The substitution is fixed for the
  // whole construction, so the memo is shared by all states.
  bdd_ref compose(bdd_ref f) {
    if (bdd_manager::is_terminal(f)) return f;
    if (f < compose_memo_.size() && compose_memo_[f] != bdd_manager::no_ref) {
      return compose_memo_[f];
    }
    bdd_manager& m = bdd_;
    const std::uint32_t v = m.level(f);
    const bdd_ref lo = m.low(f);
    const bdd_ref hi = m.high(f);
    const bdd_ref h = compose(hi);
    const bdd_ref l = compose(lo);
    const bdd_ref r = m.ite(subst_[v], h, l);
    if (compose_memo_.size() <= f) compose_memo_.resize(m.size(), bdd_manager::no_ref);
    compose_memo_[f] = r;
    return r;
  }

  // Cuts `f` at the boundary between proposition and obligation levels: the nodes below
  // the cut are the successor residuals, the part above it becomes the state's transition
  // diagram with those successors as leaves.
  dd_ref transition(bdd_ref f, std::vector<std::uint32_t>& successors) {
    successors.clear();
    bdd_manager& m = bdd_;
    const std::uint32_t props = dfa_.prop_count;
    if (m.level(f) >= props) {
      const std::uint32_t s = state_id(f);
      successors.push_back(s);
      return decision_diagram::leaf(s);
    }
    ++epoch_;
    if (stamp_.size() < m.size()) {
      stamp_.resize(m.size(), 0);
      slot_.resize(m.size(), 0);
    }
    inner_.clear();
    value_.clear();
    std::vector<bdd_ref>& stack = stack_;
    stack.clear();
    const auto visit = [&](bdd_ref n) {
      if (stamp_[n] == epoch_) return;
      stamp_[n] = epoch_;
      slot_[n] = static_cast<std::uint32_t>(value_.size());
      if (m.level(n) < props) {
        value_.push_back(0);
        inner_.push_back(n);
        stack.push_back(n);
      } else {
        const std::uint32_t s = state_id(n);
        successors.push_back(s);
        value_.push_back(decision_diagram::leaf(s));
      }
    };
    visit(f);
    while (!stack.empty()) {
      const bdd_ref n = stack.back();
      stack.pop_back();
      visit(m.high(n));
      visit(m.low(n));
    }
    // Children sit on deeper levels than their parents: deepest first is bottom-up.
    visited_ += inner_.size() + successors.size();
    std::sort(inner_.begin(), inner_.end(), [&](bdd_ref a, bdd_ref b) {
      return m.level(a) != m.level(b) ? m.level(a) > m.level(b) : a < b;
    });
    for (bdd_ref n : inner_) {
      value_[slot_[n]] =
          dfa_.trans.make(m.level(n), value_[slot_[m.low(n)]], value_[slot_[m.high(n)]]);
    }
    std::sort(successors.begin(), successors.end());
    successors.erase(std::unique(successors.begin(), successors.end()), successors.end());
    return value_[slot_[f]];
  }

  std::uint32_t state_id(bdd_ref residual) {
    auto [it, inserted] =
        state_of_.try_emplace(residual, static_cast<std::uint32_t>(dfa_.residual.size()));
    if (inserted) {
      if (dfa_.residual.size() >= budget_.max_states) {
        dfa_.truncated = true;
        dfa_.limit =
            "the automaton has more than max_states = " + std::to_string(budget_.max_states) +
            " residual states";
        return 0;
      }
      dfa_.residual.push_back(residual);
      dfa_.root.push_back(0);
      dfa_.successors.emplace_back();
    }
    return it->second;
  }

  raw_dfa stop(std::string why) {
    dfa_.truncated = true;
    dfa_.limit = std::move(why);
    return std::move(dfa_);
  }
  bool over_budget() const {
    return bdd_.exhausted() || bdd_.steps() + visited_ > budget_.max_work;
  }
  std::string variables_message() const {
    return "the formula needs more than max_variables = " + std::to_string(budget_.max_variables) +
           " propositions and temporal subformulas";
  }
  std::string budget_message() const {
    if (bdd_.size() >= budget_.max_bdd_nodes) {
      return "the construction needs more than max_bdd_nodes = " +
             std::to_string(budget_.max_bdd_nodes) + " decision-diagram nodes";
    }
    return "the construction needs more than max_work = " + std::to_string(budget_.max_work) +
           " steps";
  }

  const formula& f_;
  progression_budget budget_;
  std::size_t visited_ = 0;
  bool too_many_variables_ = false;  // BDD nodes visited by transition(), counted as work
  raw_dfa dfa_;
  bdd_manager bdd_;
  std::vector<term> terms_;
  std::vector<std::uint32_t> term_of_;
  std::vector<std::uint32_t> atom_var_;  // per term: its BDD variable, or none
  std::vector<bdd_ref> unfold_;          // per term
  std::vector<bdd_ref> subst_;           // per BDD variable: its unfolding
  std::vector<std::uint32_t> pending_;   // atoms whose unfolding is still to compute
  std::vector<bdd_ref> compose_memo_;
  std::unordered_map<bdd_ref, std::uint32_t> state_of_;
  // transition() scratch space
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> slot_;
  std::uint32_t epoch_ = 0;
  std::vector<bdd_ref> inner_;
  std::vector<dd_ref> value_;
  std::vector<bdd_ref> stack_;
  std::vector<std::uint32_t> successors_;
};

/// The minimal DFA: state 0 is initial; accepting and rejecting states are sinks.
struct minimal_dfa {
  decision_diagram trans;  ///< Leaves are states of this DFA.
  std::vector<dd_ref> root;
  std::vector<char> accepting;
  std::vector<char> rejecting;
};

/// Decides validity and satisfiability of every residual (see the file comment) and merges
/// equivalent states by Moore refinement. A state's signature is its class and its
/// transition diagram with leaves replaced by classes, which hash-consing makes one integer.
inline minimal_dfa minimize(const raw_dfa& raw) {
  const std::size_t n = raw.residual.size();
  std::vector<std::vector<std::uint32_t>> preds(n);
  std::vector<std::uint32_t> open_successors(n, 0);
  for (std::size_t s = 0; s < n; ++s) {
    open_successors[s] = static_cast<std::uint32_t>(raw.successors[s].size());
    for (std::uint32_t t : raw.successors[s]) preds[t].push_back(static_cast<std::uint32_t>(s));
  }
  // valid: least fixpoint of "true, or every successor valid"
  std::vector<char> valid(n, 0);
  std::vector<std::uint32_t> queue;
  for (std::size_t s = 0; s < n; ++s) {
    if (raw.residual[s] == bdd_manager::true_ref) {
      valid[s] = 1;
      queue.push_back(static_cast<std::uint32_t>(s));
    }
  }
  for (std::size_t k = 0; k < queue.size(); ++k) {
    for (std::uint32_t p : preds[queue[k]]) {
      if (valid[p]) continue;
      if (--open_successors[p] == 0) {
        valid[p] = 1;
        queue.push_back(p);
      }
    }
  }
  // satisfiable: `true` reachable
  std::vector<char> satisfiable(n, 0);
  queue.clear();
  for (std::size_t s = 0; s < n; ++s) {
    if (valid[s]) {
      satisfiable[s] = 1;
      queue.push_back(static_cast<std::uint32_t>(s));
    }
  }
  for (std::size_t k = 0; k < queue.size(); ++k) {
    for (std::uint32_t p : preds[queue[k]]) {
      if (!satisfiable[p]) {
        satisfiable[p] = 1;
        queue.push_back(p);
      }
    }
  }
  constexpr std::uint32_t accept_class = 0;
  constexpr std::uint32_t reject_class = 1;
  constexpr dd_ref unset = std::numeric_limits<dd_ref>::max();
  std::vector<std::uint32_t> cls(n);
  for (std::size_t s = 0; s < n; ++s) {
    cls[s] = valid[s] ? accept_class : !satisfiable[s] ? reject_class : 2;
  }
  std::vector<dd_ref> memo;
  // `raw.trans` with leaf `s` replaced by leaf `label(s)`, into `out`.
  const auto relabel = [&](auto&& self, decision_diagram& out, dd_ref r, auto&& label) -> dd_ref {
    if (decision_diagram::is_leaf(r))
      return decision_diagram::leaf(label(decision_diagram::leaf_value(r)));
    if (memo[r] != unset) return memo[r];
    const dd_ref lo = self(self, out, raw.trans.low(r), label);
    const dd_ref hi = self(self, out, raw.trans.high(r), label);
    return memo[r] = out.make(raw.trans.var(r), lo, hi);
  };
  std::size_t classes = 0;
  while (true) {
    decision_diagram signatures;
    memo.assign(raw.trans.size(), unset);
    std::unordered_map<std::uint64_t, std::uint32_t> ids;
    std::vector<std::uint32_t> next(n);
    const auto by_class = [&](std::uint32_t s) { return cls[s]; };
    for (std::size_t s = 0; s < n; ++s) {
      if (cls[s] == accept_class || cls[s] == reject_class) {
        next[s] = cls[s];
        continue;
      }
      const dd_ref sig = relabel(relabel, signatures, raw.root[s], by_class);
      const std::uint64_t key = (std::uint64_t{cls[s]} << 32) | sig;
      auto [it, inserted] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size() + 2));
      next[s] = it->second;
    }
    const std::size_t count = ids.size() + 2;
    cls = std::move(next);
    if (count == classes) break;
    classes = count;
  }
  // Renumber the reachable classes breadth-first from the initial state.
  std::vector<std::uint32_t> representative(classes, std::numeric_limits<std::uint32_t>::max());
  for (std::size_t s = n; s-- > 0;) representative[cls[s]] = static_cast<std::uint32_t>(s);
  std::vector<std::uint32_t> order_of(classes, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint32_t> order;
  const auto reach = [&](std::uint32_t c) {
    if (order_of[c] == std::numeric_limits<std::uint32_t>::max()) {
      order_of[c] = static_cast<std::uint32_t>(order.size());
      order.push_back(c);
    }
    return order_of[c];
  };
  const auto final_state = [&](std::uint32_t s) { return reach(cls[s]); };
  minimal_dfa out;
  memo.assign(raw.trans.size(), unset);
  reach(cls[0]);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t c = order[k];
    const bool sink = c == accept_class || c == reject_class;
    out.accepting.push_back(c == accept_class);
    out.rejecting.push_back(c == reject_class);
    out.root.push_back(sink
                           ? decision_diagram::leaf(static_cast<std::uint32_t>(k))
                           : relabel(relabel, out.trans, raw.root[representative[c]], final_state));
  }
  return out;
}

}  // namespace hulk::ltl::detail
