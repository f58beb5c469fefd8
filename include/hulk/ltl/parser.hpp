#pragma once
/// @file
/// Parser for LTL formulas in Spot/ltl2ba syntax: `true false`, propositions
/// `[a-z_][a-z0-9_]*`, `! ~`, `& &&`, `| ||`, `-> <->`, `X`, `F <>`, `G []`, `U`, `R V`,
/// `W`, `M` and parentheses. Unary operators bind tightest, then the binary temporal
/// operators (right-associative), then `&`, `|`, `->` (right-associative) and `<->`
/// (left-associative). A syntax error throws `hulk::parse_error` whose column points at the
/// offending token and whose message says what was expected there.
///
/// Depth. A formula may nest at most `max_formula_depth` levels, counted two ways that are
/// both checked: the nesting of parentheses, unary operators and right-associative binary
/// operators in the text (the parser recurses once per such level), and the height of the
/// syntax tree (every later pass recurses once per level). The syntax tree is binary, so
/// an `&` or `|` chain counts one level per operand: `F p1 & ... & F p1000` is too deep, while
/// the same conjunction parenthesized in groups, `(F p1 & ... & F p500) & (...)`, is not.
/// A formula past the limit throws `hulk::parse_error` naming the limit, with the column of
/// the operator or parenthesis where it was exceeded. Bytes that are not printable are
/// shown as `\xNN` in messages (see core/escape.hpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "hulk/core/error.hpp"
#include "hulk/core/escape.hpp"
#include "hulk/ltl/formula.hpp"

namespace hulk::ltl {

/// The deepest nesting `parse` accepts (see the file comment).
inline constexpr std::size_t max_formula_depth = 1000;
static_assert(2 * max_formula_depth <= max_formula_height,
              "the negation normal form of a parsed formula must fit max_formula_height");

namespace detail {

class formula_parser {
 public:
  explicit formula_parser(std::string_view text) : text_(text) { advance(); }

  formula parse() {
    if (token_.kind == tok::end) {
      fail("expected a formula but found end of formula");
    }
    const node_index root = parse_equiv();
    if (token_.kind != tok::end) {
      fail("expected a binary operator or end of formula but found " + describe(token_));
    }
    return builder_.build(root);
  }

 private:
  enum class tok : std::uint8_t {
    end,
    ident,
    kw_true,
    kw_false,
    lparen,
    rparen,
    not_,
    and_,
    or_,
    implies,
    equiv,
    next,
    eventually,
    always,
    until,
    release,
    weak_until,
    strong_release,
  };
  struct token {
    tok kind = tok::end;
    std::size_t column = 0;  // 1-based
    std::string_view text;
  };

  [[noreturn]] void fail(const std::string& message) const {
    throw parse_error(message, 0, token_.column);
  }
  [[noreturn]] static void fail_at(const std::string& message, std::size_t column) {
    throw parse_error(message, 0, column);
  }

  // Appends instead of `"'" + std::string(...)`: g++ 12 -O3 gives a false -Wrestrict on
  // a literal plus a string temporary.
  static std::string quoted(std::string_view text, std::string_view before = "'") {
    std::string out(before);
    out.append(text);
    out.push_back('\'');
    return out;
  }

  static std::string describe(const token& t) {
    switch (t.kind) {
      case tok::end:
        return "end of formula";
      case tok::ident:
        return quoted(t.text, "proposition '");
      default:
        return quoted(t.text);
    }
  }

  static bool lower(char c) { return (c >= 'a' && c <= 'z') || c == '_'; }
  static bool ident_char(char c) { return lower(c) || (c >= '0' && c <= '9'); }

  void advance() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
    token_ = token{tok::end, pos_ + 1, {}};
    if (pos_ >= text_.size()) return;
    const char c = text_[pos_];
    const auto take = [&](tok kind, std::size_t length) {
      token_ = token{kind, pos_ + 1, text_.substr(pos_, length)};
      pos_ += length;
    };
    const auto next_is = [&](std::string_view s) { return text_.substr(pos_, s.size()) == s; };
    if (lower(c)) {
      std::size_t end = pos_ + 1;
      while (end < text_.size() && ident_char(text_[end])) ++end;
      const std::string_view word = text_.substr(pos_, end - pos_);
      take(word == "true"    ? tok::kw_true
           : word == "false" ? tok::kw_false
                             : tok::ident,
           end - pos_);
      return;
    }
    switch (c) {
      case '(':
        take(tok::lparen, 1);
        return;
      case ')':
        take(tok::rparen, 1);
        return;
      case '!':
      case '~':
        take(tok::not_, 1);
        return;
      case '&':
        take(tok::and_, next_is("&&") ? 2 : 1);
        return;
      case '|':
        take(tok::or_, next_is("||") ? 2 : 1);
        return;
      case 'X':
        take(tok::next, 1);
        return;
      case 'F':
        take(tok::eventually, 1);
        return;
      case 'G':
        take(tok::always, 1);
        return;
      case 'U':
        take(tok::until, 1);
        return;
      case 'R':
      case 'V':
        take(tok::release, 1);
        return;
      case 'W':
        take(tok::weak_until, 1);
        return;
      case 'M':
        take(tok::strong_release, 1);
        return;
      default:
        break;
    }
    if (next_is("->")) return take(tok::implies, 2);
    if (next_is("<->")) return take(tok::equiv, 3);
    if (next_is("<>")) return take(tok::eventually, 2);
    if (next_is("[]")) return take(tok::always, 2);
    const std::string shown = escape_character_at(text_, pos_);
    if (c == '-' || c == '<' || c == '[') {
      fail_at("unexpected '" + shown + "': did you mean " +
                  (c == '-'   ? std::string("'->'")
                   : c == '<' ? std::string("'<->' or '<>'")
                              : std::string("'[]'")) +
                  "?",
              pos_ + 1);
    }
    if (c >= 'A' && c <= 'Z') {
      fail_at("unexpected '" + shown +
                  "': propositions are lower case and the only upper-case operators are "
                  "X F G U R V W M",
              pos_ + 1);
    }
    fail_at("unexpected character '" + shown + "'", pos_ + 1);
  }

  std::uint32_t column() const { return static_cast<std::uint32_t>(token_.column); }

  [[noreturn]] static void too_deep(std::size_t column) {
    fail_at(
        "the formula nests deeper than max_formula_depth = " + std::to_string(max_formula_depth) +
            " levels (parentheses, operators, or operands of one '&' or '|' chain)",
        column);
  }

  // One level of recursion in the parser (see the file comment).
  class nesting_guard {
   public:
    nesting_guard(formula_parser& p, std::size_t column) : p_(p) {
      if (++p_.nesting_ > max_formula_depth) too_deep(column);
    }
    ~nesting_guard() { --p_.nesting_; }
    nesting_guard(const nesting_guard&) = delete;
    nesting_guard& operator=(const nesting_guard&) = delete;

   private:
    formula_parser& p_;
  };

  node_index checked(node_index r, std::uint32_t col) const {
    if (builder_.height(r) > max_formula_depth) too_deep(col);
    return r;
  }
  node_index unary(op kind, node_index a, std::uint32_t col) {
    return checked(builder_.unary(kind, a, col), col);
  }
  node_index binary(op kind, node_index a, node_index b, std::uint32_t col) {
    return checked(builder_.binary(kind, a, b, col), col);
  }

  node_index parse_equiv() {
    node_index left = parse_implies();
    while (token_.kind == tok::equiv) {
      const std::uint32_t col = column();
      advance();
      left = binary(op::equiv, left, operand_after("'<->'", &formula_parser::parse_implies), col);
    }
    return left;
  }

  node_index parse_implies() {
    const node_index left = parse_or();
    if (token_.kind != tok::implies) return left;
    const std::uint32_t col = column();
    advance();
    const nesting_guard guard(*this, col);
    return binary(op::implies, left, operand_after("'->'", &formula_parser::parse_implies), col);
  }

  node_index parse_or() {
    node_index left = parse_and();
    while (token_.kind == tok::or_) {
      const std::uint32_t col = column();
      advance();
      left = binary(op::or_, left, operand_after("'|'", &formula_parser::parse_and), col);
    }
    return left;
  }

  node_index parse_and() {
    node_index left = parse_binary_temporal();
    while (token_.kind == tok::and_) {
      const std::uint32_t col = column();
      advance();
      left =
          binary(op::and_, left, operand_after("'&'", &formula_parser::parse_binary_temporal), col);
    }
    return left;
  }

  node_index parse_binary_temporal() {
    const node_index left = parse_unary();
    op kind;
    switch (token_.kind) {
      case tok::until:
        kind = op::until;
        break;
      case tok::release:
        kind = op::release;
        break;
      case tok::weak_until:
        kind = op::weak_until;
        break;
      case tok::strong_release:
        kind = op::strong_release;
        break;
      default:
        return left;
    }
    const std::uint32_t col = column();
    const std::string name = quoted(token_.text);
    advance();
    const nesting_guard guard(*this, col);
    return binary(kind, left, operand_after(name, &formula_parser::parse_binary_temporal), col);
  }

  node_index parse_unary() {
    op kind;
    switch (token_.kind) {
      case tok::not_:
        kind = op::not_;
        break;
      case tok::next:
        kind = op::next;
        break;
      case tok::eventually:
        kind = op::eventually;
        break;
      case tok::always:
        kind = op::always;
        break;
      default:
        return parse_atom();
    }
    const std::uint32_t col = column();
    const std::string name = quoted(token_.text);
    advance();
    const nesting_guard guard(*this, col);
    return unary(kind, operand_after(name, &formula_parser::parse_unary), col);
  }

  node_index parse_atom() {
    const std::uint32_t col = column();
    switch (token_.kind) {
      case tok::kw_true:
        advance();
        return builder_.constant(true, col);
      case tok::kw_false:
        advance();
        return builder_.constant(false, col);
      case tok::ident: {
        const std::string_view name = token_.text;
        advance();
        return builder_.proposition(name, col);
      }
      case tok::lparen: {
        const nesting_guard guard(*this, col);
        advance();
        if (token_.kind == tok::rparen) fail("expected a formula inside '(' but found ')'");
        const node_index inner = parse_equiv();
        if (token_.kind != tok::rparen) {
          fail("expected ')' to close '(' at column " + std::to_string(col) + " but found " +
               describe(token_));
        }
        advance();
        return inner;
      }
      default:
        fail("expected a proposition, 'true', 'false', a unary operator or '(' but found " +
             describe(token_));
    }
  }

  static bool starts_operand(tok t) {
    return t == tok::ident || t == tok::kw_true || t == tok::kw_false || t == tok::lparen ||
           t == tok::not_ || t == tok::next || t == tok::eventually || t == tok::always;
  }

  /// Parses the operand of an operator, with an error message naming that operator.
  node_index operand_after(const std::string& what, node_index (formula_parser::*parse)()) {
    if (!starts_operand(token_.kind)) {
      fail("expected an operand after " + what + " but found " + describe(token_));
    }
    return (this->*parse)();
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t nesting_ = 0;
  token token_;
  formula_builder builder_;
};

}  // namespace detail

/// Parses `text` (see the file comment for the syntax). Throws `hulk::parse_error`, whose
/// `column()` is 1-based, for any syntax error.
[[nodiscard]] inline formula parse(std::string_view text) {
  return detail::formula_parser(text).parse();
}

}  // namespace hulk::ltl
