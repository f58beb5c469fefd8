#pragma once
/// @file
/// Negation normal form and the syntactic co-safety check (paper, Sec. II-B: missions are
/// sc-LTL formulas). In NNF negation applies only to propositions, `->` and `<->` are
/// expanded, constant operands are folded (`G true` is `true`, `false R a` is `G a`,
/// `a W false` is `G a`, ...) and so are repeated `F` and `G` (`F F a` is `F a`). A formula is
/// syntactically co-safe when its NNF uses only `X`, `F`, `U`, `M`, `&`, `|` over literals; `G`,
/// `R` and `W` may appear only where constant folding removes them. Violations name the offending
/// operator and its column.
///
/// Size. Every operator but `<->` rewrites to at most two nodes per input node, but `<->`
/// needs both polarities of both operands, so nesting it doubles the formula per level
/// (20 nested `<->` over atoms give 7.9 million nodes). The rewrite stops with a
/// `hulk::parse_error` naming the outermost `<->` it was expanding once the NNF would pass
/// `nnf_node_budget(f)` nodes: 4 |f| + `nnf_extra_nodes`, which only `<->` can reach.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/ltl/formula.hpp"

namespace hulk::ltl {

/// Nodes an NNF may have beyond four per input node (see the file comment).
inline constexpr std::size_t nnf_extra_nodes = std::size_t{1} << 16;

/// The most nodes `to_nnf(f)` makes; past them it throws `hulk::parse_error`.
[[nodiscard]] inline std::size_t nnf_node_budget(const formula& f) noexcept {
  return 4 * f.size() + nnf_extra_nodes;
}

/// Where and why a formula is not syntactically co-safe.
struct co_safety_violation {
  op offending = op::always;          ///< The operator in negation normal form: G, R or W.
  std::uint32_t column = 0;           ///< Column of the source operator it comes from.
  op source = op::always;             ///< The operator as written (F under a negation gives G).
  std::uint32_t negation_column = 0;  ///< Column of the negating operator, 0 if none.
  std::string message;                ///< A sentence for the user (without the column prefix).
};

/// Thrown for a formula that is not syntactically co-safe. `column()` points at the
/// offending operator.
class co_safety_error : public parse_error {
 public:
  explicit co_safety_error(const co_safety_violation& v)
      : parse_error(v.message, 0, v.column), violation_(v) {}
  [[nodiscard]] const co_safety_violation& violation() const noexcept { return violation_; }

 private:
  co_safety_violation violation_;
};

namespace detail {

class nnf_rewriter {
 public:
  explicit nnf_rewriter(const formula& f)
      : in_(f), out_(f.propositions()), budget_(nnf_node_budget(f)) {}

  formula run() {
    const node_index root = rewrite(in_.root(), false, 0, op::not_);
    if (out_.size() > budget_) too_large();
    // Only a G, R or W that the result still uses counts: constant folding may drop one
    // after it was made (`true <-> (c M d)` is `c M d`). Operands precede their operators,
    // so one backward pass marks what the root reaches, and the smallest such node is the
    // first one made (innermost, leftmost).
    std::vector<char> used(out_.size(), 0);
    used[root] = 1;
    for (std::size_t i = out_.size(); i-- > 0;) {
      if (!used[i]) continue;
      const formula_node& n = out_.node(static_cast<node_index>(i));
      if (n.left != no_node) used[n.left] = 1;
      if (n.right != no_node) used[n.right] = 1;
    }
    for (auto& [node, v] : candidates_) {
      if (used[node]) {
        violation_ = std::move(v);
        break;
      }
    }
    return out_.build(root);
  }
  [[nodiscard]] const std::optional<co_safety_violation>& violation() const { return violation_; }

 private:
  bool is_const(node_index i, bool value) const {
    return out_.node(i).kind == (value ? op::true_ : op::false_);
  }
  bool is_const(node_index i) const { return is_const(i, true) || is_const(i, false); }

  node_index mk_and(node_index a, node_index b, std::uint32_t col) {
    if (is_const(a, false) || is_const(b, false)) return out_.constant(false, col);
    if (is_const(a, true)) return b;
    if (is_const(b, true)) return a;
    return out_.binary(op::and_, a, b, col);
  }
  node_index mk_or(node_index a, node_index b, std::uint32_t col) {
    if (is_const(a, true) || is_const(b, true)) return out_.constant(true, col);
    if (is_const(a, false)) return b;
    if (is_const(b, false)) return a;
    return out_.binary(op::or_, a, b, col);
  }
  // Every F and G goes through here, also those the binary folds make (`true U F a` is
  // `F a`, not `F F a`: a second pass would fold that, and NNF must be idempotent).
  node_index mk_unary(op kind, node_index a, std::uint32_t col) {
    if (is_const(a)) return a;  // X, F and G of a constant are that constant
    // F F a == F a and G G a == G a (idempotence); X does not fold.
    if ((kind == op::eventually || kind == op::always) && out_.node(a).kind == kind) return a;
    return out_.unary(kind, a, col);
  }
  node_index mk_until(node_index a, node_index b, std::uint32_t col) {
    if (is_const(b)) return b;
    if (is_const(a, false)) return b;
    if (is_const(a, true)) return mk_unary(op::eventually, b, col);
    return out_.binary(op::until, a, b, col);
  }
  node_index mk_strong_release(node_index a, node_index b, std::uint32_t col) {
    if (is_const(a, false) || is_const(b, false)) return out_.constant(false, col);
    if (is_const(b, true)) return mk_unary(op::eventually, a, col);
    if (is_const(a, true)) return b;
    return out_.binary(op::strong_release, a, b, col);
  }
  node_index mk_release(node_index a, node_index b, std::uint32_t col) {
    if (is_const(b)) return b;
    if (is_const(a, true)) return b;
    if (is_const(a, false)) return mk_unary(op::always, b, col);
    return out_.binary(op::release, a, b, col);
  }
  node_index mk_weak_until(node_index a, node_index b, std::uint32_t col) {
    if (is_const(b, true) || is_const(a, true)) return out_.constant(true, col);
    if (is_const(a, false)) return b;
    if (is_const(b, false)) return mk_unary(op::always, a, col);
    return out_.binary(op::weak_until, a, b, col);
  }

  // Records every G, R or W made, with where it comes from (see run()).
  node_index note(node_index result, const formula_node& source, bool negated,
                  std::uint32_t neg_col, op neg_op) {
    const op kind = out_.node(result).kind;
    if (candidates_.count(result) != 0 ||
        (kind != op::always && kind != op::release && kind != op::weak_until)) {
      return result;
    }
    co_safety_violation v;
    v.offending = kind;
    v.column = source.column;
    v.source = source.kind;
    v.negation_column = negated ? neg_col : 0;
    const std::string allowed = "sc-LTL allows only X, F, U, M, &, | and negated propositions";
    const std::string written = "'" + std::string(to_string(source.kind)) + "'";
    const std::string became = "'" + std::string(to_string(kind)) + "'";
    if (!negated) {
      v.message = written + " is not syntactically co-safe";
      if (kind != source.kind) v.message += " (it amounts to " + became + ")";
      v.message += ": " + allowed;
    } else {
      std::string where;
      if (neg_op == op::implies) {
        where = "on the left of '->' at column " + std::to_string(neg_col);
      } else if (neg_op == op::equiv) {
        where = "inside '<->' at column " + std::to_string(neg_col);
      } else {
        where = "under '!' at column " + std::to_string(neg_col);
      }
      v.message = written + " " + where + " becomes " + became +
                  ", which is not syntactically co-safe: " + allowed;
    }
    candidates_.emplace(result, std::move(v));
    return result;
  }

  // neg_col/neg_op: the operator that made the current polarity negative.
  node_index rewrite(node_index i, bool negated, std::uint32_t neg_col, op neg_op) {
    if (out_.size() > budget_) too_large();
    const formula_node& n = in_.node(i);
    const std::uint32_t col = n.column;
    switch (n.kind) {
      case op::true_:
        return out_.constant(!negated, col);
      case op::false_:
        return out_.constant(negated, col);
      case op::prop: {
        const node_index p = out_.proposition(in_.proposition_name(n), col);
        return negated ? out_.unary(op::not_, p, col) : p;
      }
      case op::not_:
        return negated ? rewrite(n.left, false, 0, op::not_) : rewrite(n.left, true, col, op::not_);
      case op::and_:
      case op::or_: {
        const node_index a = rewrite(n.left, negated, neg_col, neg_op);
        const node_index b = rewrite(n.right, negated, neg_col, neg_op);
        return (n.kind == op::and_) != negated ? mk_and(a, b, col) : mk_or(a, b, col);
      }
      case op::implies: {
        // a -> b  ==  !a | b
        const node_index a =
            negated ? rewrite(n.left, false, 0, op::not_) : rewrite(n.left, true, col, op::implies);
        const node_index b = rewrite(n.right, negated, neg_col, neg_op);
        return negated ? mk_and(a, b, col) : mk_or(a, b, col);
      }
      case op::equiv: {
        // a <-> b == (a & b) | (!a & !b);  !(a <-> b) == (a & !b) | (!a & b)
        const std::uint32_t nc = negated ? neg_col : col;
        const op no = negated ? neg_op : op::equiv;
        if (equiv_depth_++ == 0) equiv_column_ = col;
        const node_index pa = rewrite(n.left, false, 0, op::not_);
        const node_index na = rewrite(n.left, true, col, op::equiv);
        const node_index pb = rewrite(n.right, negated, nc, no);
        const node_index nb = rewrite(n.right, !negated, col, op::equiv);
        --equiv_depth_;
        return mk_or(mk_and(pa, pb, col), mk_and(na, nb, col), col);
      }
      case op::next:
        return mk_unary(op::next, rewrite(n.left, negated, neg_col, neg_op), col);
      case op::eventually:
      case op::always: {
        const node_index a = rewrite(n.left, negated, neg_col, neg_op);
        const op kind = (n.kind == op::eventually) != negated ? op::eventually : op::always;
        return note(mk_unary(kind, a, col), n, negated, neg_col, neg_op);
      }
      case op::until:
      case op::release:
      case op::weak_until:
      case op::strong_release: {
        const node_index a = rewrite(n.left, negated, neg_col, neg_op);
        const node_index b = rewrite(n.right, negated, neg_col, neg_op);
        op kind = n.kind;
        if (negated) {
          kind = kind == op::until        ? op::release
                 : kind == op::release    ? op::until
                 : kind == op::weak_until ? op::strong_release
                                          : op::weak_until;
        }
        node_index r = 0;
        switch (kind) {
          case op::until:
            r = mk_until(a, b, col);
            break;
          case op::release:
            r = mk_release(a, b, col);
            break;
          case op::weak_until:
            r = mk_weak_until(a, b, col);
            break;
          default:
            r = mk_strong_release(a, b, col);
            break;
        }
        return note(r, n, negated, neg_col, neg_op);
      }
    }
    return out_.constant(true, col);
  }

  [[noreturn]] void too_large() const {
    throw parse_error("the negation normal form would have more than " +
                          std::to_string(budget_) +
                          " nodes (nnf_node_budget): '<->' copies both operands in both "
                          "polarities, so nested '<->' double the formula per level",
                      0, equiv_column_);
  }

  const formula& in_;
  formula_builder out_;
  std::size_t budget_;
  std::size_t equiv_depth_ = 0;
  std::uint32_t equiv_column_ = 0;  // of the outermost '<->' being expanded
  std::map<node_index, co_safety_violation> candidates_;  // by output node, in order made
  std::optional<co_safety_violation> violation_;
};

}  // namespace detail

/// Negation normal form with constants folded. The result may still contain G, R and W.
/// Throws `hulk::parse_error` past `nnf_node_budget(f)` nodes (nested `<->`).
[[nodiscard]] inline formula to_nnf(const formula& f) { return detail::nnf_rewriter(f).run(); }

/// The first operator (innermost, leftmost) that keeps `f` from being syntactically
/// co-safe, or nothing when `f` is sc-LTL.
[[nodiscard]] inline std::optional<co_safety_violation> find_co_safety_violation(const formula& f) {
  detail::nnf_rewriter r(f);
  (void)r.run();
  return r.violation();
}

[[nodiscard]] inline bool is_co_safe(const formula& f) {
  return !find_co_safety_violation(f).has_value();
}

/// `f` in negation normal form, checked to be syntactically co-safe. Throws
/// `co_safety_error` naming the offending operator and its column otherwise.
[[nodiscard]] inline formula to_sc_ltl(const formula& f) {
  detail::nnf_rewriter r(f);
  formula nnf = r.run();
  if (r.violation()) throw co_safety_error(*r.violation());
  return nnf;
}

}  // namespace hulk::ltl
