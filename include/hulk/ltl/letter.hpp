#pragma once
/// @file
/// Letters and finite words. A letter is the set of propositions true at one step, stored
/// as a bit set over the indices of an alphabet (a formula's or an automaton's proposition
/// list). Words are written `{a,b} {} {c}`: one brace-enclosed, comma-separated set per
/// step; `{}` is a step where nothing holds; `-` or an empty text is the empty word.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/escape.hpp"

namespace hulk::ltl {

/// The set of propositions (by index into an alphabet) that hold at one step.
class letter {
 public:
  letter() = default;
  letter(std::initializer_list<std::size_t> props) {
    for (std::size_t p : props) insert(p);
  }

  void insert(std::size_t p) {
    if (p / 64 >= words_.size()) words_.resize(p / 64 + 1, 0);
    words_[p / 64] |= std::uint64_t{1} << (p % 64);
  }
  void erase(std::size_t p) {
    if (p / 64 >= words_.size()) return;
    words_[p / 64] &= ~(std::uint64_t{1} << (p % 64));
    trim();
  }
  [[nodiscard]] bool contains(std::size_t p) const noexcept {
    return p / 64 < words_.size() && ((words_[p / 64] >> (p % 64)) & 1u) != 0;
  }
  [[nodiscard]] bool empty() const noexcept { return words_.empty(); }
  [[nodiscard]] std::size_t size() const noexcept {
    std::size_t n = 0;
    for (std::uint64_t w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  /// The propositions in increasing order.
  [[nodiscard]] std::vector<std::size_t> elements() const {
    std::vector<std::size_t> out;
    for (std::size_t w = 0; w < words_.size(); ++w) {
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
        out.push_back(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      }
    }
    return out;
  }
  letter& operator|=(const letter& other) {
    if (other.words_.size() > words_.size()) words_.resize(other.words_.size(), 0);
    for (std::size_t w = 0; w < other.words_.size(); ++w) words_[w] |= other.words_[w];
    return *this;
  }
  [[nodiscard]] friend letter operator|(letter a, const letter& b) { return a |= b; }
  /// True when every proposition of `*this` is in `other`.
  [[nodiscard]] bool subset_of(const letter& other) const noexcept {
    for (std::size_t w = 0; w < words_.size(); ++w) {
      const std::uint64_t o = w < other.words_.size() ? other.words_[w] : 0;
      if ((words_[w] & ~o) != 0) return false;
    }
    return true;
  }
  friend bool operator==(const letter&, const letter&) = default;
  friend auto operator<=>(const letter& a, const letter& b) {
    return a.elements() <=> b.elements();
  }

 private:
  void trim() {
    while (!words_.empty() && words_.back() == 0) words_.pop_back();
  }
  std::vector<std::uint64_t> words_;  // no trailing zero words, so == is set equality
};

/// A finite word: one letter per step.
using word = std::vector<letter>;

/// The index of `name` in `alphabet`, if present.
[[nodiscard]] inline std::optional<std::size_t> index_of(std::span<const std::string> alphabet,
                                                         std::string_view name) {
  const auto it = std::find(alphabet.begin(), alphabet.end(), name);
  if (it == alphabet.end()) return std::nullopt;
  return static_cast<std::size_t>(it - alphabet.begin());
}

/// The letter of the named propositions. Names outside `alphabet` are ignored: the formula
/// does not mention them, so they cannot change its truth.
[[nodiscard]] inline letter make_letter(std::span<const std::string> alphabet,
                                        std::initializer_list<std::string_view> names) {
  letter l;
  for (std::string_view n : names) {
    if (auto i = index_of(alphabet, n)) l.insert(*i);
  }
  return l;
}

/// Parses a word such as `{a,b} {} {c}` against `alphabet`. Propositions that are not in
/// the alphabet are accepted and ignored (see `make_letter`). Throws `hulk::parse_error`
/// with the column of the first malformed character.
[[nodiscard]] inline word parse_word(std::string_view text, std::span<const std::string> alphabet) {
  word out;
  std::size_t pos = 0;
  const auto skip_space = [&] {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
  };
  const auto fail = [&](const std::string& message) -> void {
    throw parse_error(message, 0, pos + 1);
  };
  const auto found = [&]() -> std::string {
    std::string shown = "end of word";
    if (pos < text.size()) shown = "'" + escape_character_at(text, pos) + "'";
    return shown;
  };
  skip_space();
  if (pos == text.size()) return out;
  if (text[pos] == '-') {
    ++pos;
    skip_space();
    if (pos != text.size())
      fail("expected end of word after '-' (the empty word) but found " + found());
    return out;
  }
  const auto lower = [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; };
  const auto ident = [&](char c) { return lower(c) || (c >= '0' && c <= '9'); };
  while (pos < text.size()) {
    if (text[pos] != '{') fail("expected '{' to start a step but found " + found());
    const std::size_t open = pos;
    ++pos;
    letter l;
    skip_space();
    if (pos < text.size() && text[pos] == '}') {
      ++pos;
    } else {
      while (true) {
        skip_space();
        if (pos >= text.size() || !lower(text[pos])) {
          fail("expected a proposition in the step opened at column " + std::to_string(open + 1) +
               " but found " + found());
        }
        const std::size_t start = pos;
        while (pos < text.size() && ident(text[pos])) ++pos;
        if (auto i = index_of(alphabet, text.substr(start, pos - start))) l.insert(*i);
        skip_space();
        if (pos < text.size() && text[pos] == ',') {
          ++pos;
          continue;
        }
        if (pos < text.size() && text[pos] == '}') {
          ++pos;
          break;
        }
        fail("expected ',' or '}' in the step opened at column " + std::to_string(open + 1) +
             " but found " + found());
      }
    }
    out.push_back(std::move(l));
    skip_space();
  }
  return out;
}

/// The word in the syntax `parse_word` reads; `-` for the empty word.
[[nodiscard]] inline std::string to_string(const word& w, std::span<const std::string> alphabet) {
  if (w.empty()) return "-";
  std::string out;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (k) out += ' ';
    out += '{';
    bool first = true;
    for (std::size_t p : w[k].elements()) {
      if (!first) out += ',';
      first = false;
      if (p < alphabet.size()) {
        out += alphabet[p];
      } else {
        out += '#';
        out += std::to_string(p);
      }
    }
    out += '}';
  }
  return out;
}

}  // namespace hulk::ltl
