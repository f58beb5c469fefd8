#pragma once
/// @file
/// LTL formulas over task propositions as a compact syntax tree (paper, Sec. II-B: missions
/// are sc-LTL formulas over the tasks' propositions). A `formula` is a value: a vector of
/// nodes in which every operand precedes the operator that uses it, plus the table of
/// proposition names. Each node remembers the source column it was parsed from, so that the
/// co-safety check can point at the offending operator.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hulk/core/assert.hpp"
#include "hulk/core/error.hpp"

namespace hulk::ltl {

/// Operators, named after Spot/ltl2ba's syntax (`M` is strong release, `W` weak until).
enum class op : std::uint8_t {
  true_,
  false_,
  prop,            ///< An atomic proposition.
  not_,            ///< `!`, `~`
  and_,            ///< `&`, `&&`
  or_,             ///< `|`, `||`
  implies,         ///< `->`
  equiv,           ///< `<->`
  next,            ///< `X`
  eventually,      ///< `F`, `<>`
  always,          ///< `G`, `[]`
  until,           ///< `U`
  release,         ///< `R`, `V`
  weak_until,      ///< `W`
  strong_release,  ///< `M`
};

/// The canonical spelling of an operator in hulk's output syntax.
[[nodiscard]] constexpr std::string_view to_string(op o) noexcept {
  switch (o) {
    case op::true_:
      return "true";
    case op::false_:
      return "false";
    case op::prop:
      return "proposition";
    case op::not_:
      return "!";
    case op::and_:
      return "&";
    case op::or_:
      return "|";
    case op::implies:
      return "->";
    case op::equiv:
      return "<->";
    case op::next:
      return "X";
    case op::eventually:
      return "F";
    case op::always:
      return "G";
    case op::until:
      return "U";
    case op::release:
      return "R";
    case op::weak_until:
      return "W";
    case op::strong_release:
      return "M";
  }
  return "?";
}

[[nodiscard]] constexpr bool is_unary(op o) noexcept {
  return o == op::not_ || o == op::next || o == op::eventually || o == op::always;
}
[[nodiscard]] constexpr bool is_binary(op o) noexcept {
  return o == op::and_ || o == op::or_ || o == op::implies || o == op::equiv || o == op::until ||
         o == op::release || o == op::weak_until || o == op::strong_release;
}
[[nodiscard]] constexpr bool is_temporal(op o) noexcept {
  return o == op::next || o == op::eventually || o == op::always || o == op::until ||
         o == op::release || o == op::weak_until || o == op::strong_release;
}

/// Index of a node inside its formula; `no_node` marks an absent operand.
using node_index = std::uint32_t;
inline constexpr node_index no_node = std::numeric_limits<node_index>::max();

/// The largest height (atoms have height 1) of a formula that `formula_builder` builds.
/// Every pass over a formula (printing, comparison, negation normal form, progression, the
/// mission split) recurses once per level, so this bounds their stack use (a few hundred
/// kilobytes, also under AddressSanitizer). It is twice the parser's `max_formula_depth`,
/// so that the negation normal form of every parsed formula fits (`<->` and negated
/// propositions add at most one level each).
inline constexpr std::size_t max_formula_height = 2048;

/// One operator or atom. Unary operators use `left` only.
struct formula_node {
  op kind = op::true_;
  node_index left = no_node;
  node_index right = no_node;
  std::uint32_t prop = std::numeric_limits<std::uint32_t>::max();  ///< For `op::prop`.
  std::uint32_t column = 0;  ///< 1-based source column; 0 when synthesized.
};

class formula_builder;

/// An LTL formula. Operands precede their operators in `nodes()`, so a loop over the
/// nodes in order visits every subformula after its operands.
class formula {
 public:
  /// The formula `true`.
  formula() : nodes_{formula_node{op::true_}}, root_(0) {}

  [[nodiscard]] node_index root() const noexcept { return root_; }
  [[nodiscard]] const formula_node& node(node_index i) const {
    HULK_ASSERT(i < nodes_.size(), "formula node index out of range");
    return nodes_[i];
  }
  [[nodiscard]] const formula_node& top() const { return nodes_[root_]; }
  [[nodiscard]] std::span<const formula_node> nodes() const noexcept { return nodes_; }
  [[nodiscard]] std::size_t size() const noexcept { return nodes_.size(); }

  /// Proposition names in order of first appearance in the source text.
  [[nodiscard]] const std::vector<std::string>& propositions() const noexcept {
    return propositions_;
  }
  [[nodiscard]] const std::string& proposition_name(const formula_node& n) const {
    HULK_ASSERT(n.kind == op::prop && n.prop < propositions_.size(), "not a proposition");
    return propositions_[n.prop];
  }

  /// Structural equality: same operators and proposition names (columns are ignored).
  [[nodiscard]] bool same_as(const formula& other) const { return same(root_, other, other.root_); }
  friend bool operator==(const formula& a, const formula& b) { return a.same_as(b); }

 private:
  friend class formula_builder;

  bool same(node_index a, const formula& other, node_index b) const {
    const formula_node& x = nodes_[a];
    const formula_node& y = other.nodes_[b];
    if (x.kind != y.kind) return false;
    if (x.kind == op::prop) return propositions_[x.prop] == other.propositions_[y.prop];
    if (is_unary(x.kind)) return same(x.left, other, y.left);
    if (is_binary(x.kind)) return same(x.left, other, y.left) && same(x.right, other, y.right);
    return true;
  }

  std::vector<formula_node> nodes_;
  std::vector<std::string> propositions_;
  node_index root_;
};

/// Builds a formula bottom-up: operands are added before the operators that use them.
/// Used by the parser and by the normal-form rewrites; handy for generating formulas.
class formula_builder {
 public:
  formula_builder() = default;
  /// Starts with the proposition table of `names` (indices are kept).
  explicit formula_builder(std::vector<std::string> names) : propositions_(std::move(names)) {
    for (std::size_t k = 0; k < propositions_.size(); ++k) {
      prop_index_.try_emplace(propositions_[k], static_cast<std::uint32_t>(k));
    }
  }

  node_index constant(bool value, std::uint32_t column = 0) {
    return push({value ? op::true_ : op::false_, no_node, no_node, no_prop, column}, 1);
  }
  node_index proposition(std::string_view name, std::uint32_t column = 0) {
    std::uint32_t index = static_cast<std::uint32_t>(propositions_.size());
    if (auto it = prop_index_.find(name); it != prop_index_.end()) {
      index = it->second;
    } else {
      propositions_.emplace_back(name);
      prop_index_.emplace(std::string(name), index);
    }
    return push({op::prop, no_node, no_node, index, column}, 1);
  }
  /// Throws `hulk::invalid_argument` when the result would be higher than
  /// `max_formula_height`, like `binary`.
  node_index unary(op kind, node_index operand, std::uint32_t column = 0) {
    if (!is_unary(kind)) throw invalid_argument("formula_builder::unary: not a unary operator");
    check(operand);
    return push({kind, operand, no_node, no_prop, column}, heights_[operand] + 1);
  }
  node_index binary(op kind, node_index left, node_index right, std::uint32_t column = 0) {
    if (!is_binary(kind)) throw invalid_argument("formula_builder::binary: not a binary operator");
    check(left);
    check(right);
    return push({kind, left, right, no_prop, column},
                std::max(heights_[left], heights_[right]) + 1);
  }
  [[nodiscard]] const formula_node& node(node_index i) const { return nodes_[i]; }
  [[nodiscard]] std::size_t size() const noexcept { return nodes_.size(); }
  /// Height of the subformula at `i` (1 for an atom).
  [[nodiscard]] std::size_t height(node_index i) const {
    check(i);
    return heights_[i];
  }

  /// The formula rooted at `root`. The builder is left empty.
  [[nodiscard]] formula build(node_index root) {
    check(root);
    formula f;
    f.nodes_ = std::move(nodes_);
    f.propositions_ = std::move(propositions_);
    f.root_ = root;
    nodes_.clear();
    propositions_.clear();
    heights_.clear();
    prop_index_.clear();
    return f;
  }

 private:
  static constexpr std::uint32_t no_prop = std::numeric_limits<std::uint32_t>::max();

  void check(node_index i) const {
    if (i >= nodes_.size()) throw invalid_argument("formula_builder: operand index out of range");
  }
  node_index push(formula_node n, std::uint32_t height) {
    if (height > max_formula_height) {
      throw invalid_argument("formula_builder: the formula would be higher than " +
                             std::string("max_formula_height = ") +
                             std::to_string(max_formula_height) + " levels");
    }
    nodes_.push_back(n);
    heights_.push_back(height);
    return static_cast<node_index>(nodes_.size() - 1);
  }

  std::vector<formula_node> nodes_;
  std::vector<std::uint32_t> heights_;
  std::vector<std::string> propositions_;
  std::map<std::string, std::uint32_t, std::less<>> prop_index_;
};

namespace detail {

inline void print_formula(const formula& f, node_index i, bool outer, std::string& out) {
  const formula_node& n = f.node(i);
  switch (n.kind) {
    case op::true_:
      out += "true";
      return;
    case op::false_:
      out += "false";
      return;
    case op::prop:
      out += f.proposition_name(n);
      return;
    default:
      break;
  }
  if (is_unary(n.kind)) {
    out += to_string(n.kind);
    const op child = f.node(n.left).kind;
    if (n.kind != op::not_ && !is_unary(child)) out += ' ';
    print_formula(f, n.left, false, out);
    return;
  }
  if (!outer) out += '(';
  // `&` and `|` chains parse left-associatively, so a left operand of the same kind needs
  // no parentheses.
  const bool chain = (n.kind == op::and_ || n.kind == op::or_) && f.node(n.left).kind == n.kind;
  print_formula(f, n.left, chain, out);
  out += ' ';
  out += to_string(n.kind);
  out += ' ';
  print_formula(f, n.right, false, out);
  if (!outer) out += ')';
}

}  // namespace detail

/// The formula in hulk's input syntax; binary operands are parenthesized, so
/// `parse(to_string(f)) == f`.
[[nodiscard]] inline std::string to_string(const formula& f) {
  std::string out;
  detail::print_formula(f, f.root(), true, out);
  return out;
}

/// `to_string(f)` cut to at most `max_chars` characters (ending in "..."), for messages.
[[nodiscard]] inline std::string to_short_string(const formula& f, std::size_t max_chars = 80) {
  std::string out = to_string(f);
  if (out.size() > max_chars && max_chars >= 3)
    out.replace(max_chars - 3, std::string::npos, "...");
  return out;
}

}  // namespace hulk::ltl
