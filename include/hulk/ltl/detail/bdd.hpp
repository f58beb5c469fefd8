#pragma once
/// @file
/// A small reduced ordered binary decision diagram package (Bryant 1986), used for two
/// things: the symbolic edge guards of automata (over propositions, so that a guard never
/// lists the 2^|AP| letters it admits) and the canonical form of progressed formulas (over
/// obligations, so that equivalent residual formulas are one state). Nodes are hash-consed,
/// so equal functions are equal references; the single operation is if-then-else with a
/// lossy computed table.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "hulk/core/assert.hpp"

namespace hulk::ltl::detail {

class bdd_manager {
 public:
  using ref = std::uint32_t;
  static constexpr ref false_ref = 0;
  static constexpr ref true_ref = 1;
  static constexpr std::uint32_t terminal_level = std::numeric_limits<std::uint32_t>::max();

  bdd_manager() {
    nodes_.push_back({terminal_level, false_ref, false_ref});
    nodes_.push_back({terminal_level, true_ref, true_ref});
    table_.assign(1024, table_slot{});
    cache_.assign(1024, cache_entry{});
  }

  [[nodiscard]] std::size_t size() const noexcept { return nodes_.size(); }

  /// Work budget: once `max_nodes` nodes exist or `max_steps` if-then-else steps (computed
  /// table misses) have run, the manager is exhausted: `make` and `ite` return `false_ref`
  /// at once, so a caller unwinds in time linear in its recursion depth and must discard
  /// every result computed since (see `exhausted`).
  void set_budget(std::size_t max_nodes, std::size_t max_steps) noexcept {
    max_nodes_ = max_nodes;
    max_steps_ = max_steps;
  }
  [[nodiscard]] bool exhausted() const noexcept { return exhausted_; }
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }

  [[nodiscard]] static bool is_terminal(ref f) noexcept { return f <= true_ref; }
  [[nodiscard]] std::uint32_t level(ref f) const noexcept { return nodes_[f].level; }
  [[nodiscard]] ref low(ref f) const noexcept { return nodes_[f].lo; }
  [[nodiscard]] ref high(ref f) const noexcept { return nodes_[f].hi; }

  [[nodiscard]] ref variable(std::uint32_t v) { return make(v, false_ref, true_ref); }
  [[nodiscard]] ref negated_variable(std::uint32_t v) { return make(v, true_ref, false_ref); }

  /// The node `v ? hi : lo`; both operands must sit below level `v`.
  [[nodiscard]] ref make(std::uint32_t v, ref lo, ref hi) {
    if (lo == hi) return lo;
    if (exhausted_) return false_ref;
    HULK_ASSERT(v < level(lo) && v < level(hi), "bdd variable order violated");
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = hash3(v, lo, hi) & mask;
    while (table_[slot].id != 0) {
      const table_slot& t = table_[slot];
      if (t.level == v && t.lo == lo && t.hi == hi) return t.id;
      slot = (slot + 1) & mask;
    }
    if (nodes_.size() >= max_nodes_ || nodes_.size() >= no_ref - 1) {
      exhausted_ = true;
      return false_ref;
    }
    const ref r = static_cast<ref>(nodes_.size());
    nodes_.push_back({v, lo, hi});
    table_[slot] = table_slot{v, lo, hi, r};
    if (nodes_.size() * 2 > table_.size()) grow();
    return r;
  }

  [[nodiscard]] ref ite(ref f, ref g, ref h) {
    if (f == true_ref) return g;
    if (f == false_ref) return h;
    if (g == f) g = true_ref;
    if (h == f) h = false_ref;
    if (g == h) return g;
    if (g == true_ref && h == false_ref) return f;
    cache_entry& e = cache_[hash3(f, g, h) & (cache_.size() - 1)];
    if (e.f == f && e.g == g && e.h == h) return e.r;
    if (exhausted_) return false_ref;
    if (++steps_ > max_steps_) {
      exhausted_ = true;
      return false_ref;
    }
    const std::uint32_t v = std::min({level(f), level(g), level(h)});
    const ref t = ite(cofactor(f, v, true), cofactor(g, v, true), cofactor(h, v, true));
    const ref el = ite(cofactor(f, v, false), cofactor(g, v, false), cofactor(h, v, false));
    const ref r = make(v, el, t);
    // Re-fetch: make() may have grown the cache.
    cache_entry& slot = cache_[hash3(f, g, h) & (cache_.size() - 1)];
    slot = cache_entry{f, g, h, r};
    return r;
  }

  [[nodiscard]] ref land(ref a, ref b) { return ite(a, b, false_ref); }
  [[nodiscard]] ref lor(ref a, ref b) { return ite(a, true_ref, b); }
  [[nodiscard]] ref lnot(ref a) { return ite(a, false_ref, true_ref); }

  /// The value of `f` when variable `v` has the value `value(v)`.
  template <class Value>
  [[nodiscard]] bool evaluate(ref f, Value&& value) const {
    while (!is_terminal(f)) f = value(nodes_[f].level) ? nodes_[f].hi : nodes_[f].lo;
    return f == true_ref;
  }

  /// Copies `f` of `other` into this manager (same variable numbering).
  [[nodiscard]] ref import(const bdd_manager& other, ref f, std::vector<ref>& memo) {
    if (is_terminal(f)) return f;
    if (memo.size() < other.size()) memo.resize(other.size(), no_ref);
    if (memo[f] != no_ref) return memo[f];
    const ref lo = import(other, other.low(f), memo);
    const ref hi = import(other, other.high(f), memo);
    const ref r = make(other.level(f), lo, hi);
    memo[f] = r;
    return r;
  }

  static constexpr ref no_ref = std::numeric_limits<ref>::max();

 private:
  static constexpr std::size_t max_cache = std::size_t{1} << 20;

  struct node {
    std::uint32_t level;
    ref lo;
    ref hi;
  };
  struct cache_entry {
    ref f = no_ref;
    ref g = no_ref;
    ref h = no_ref;
    ref r = no_ref;
  };

  static std::size_t hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c) noexcept {
    std::uint64_t x = (std::uint64_t{a} * 0x9E3779B97F4A7C15ull) ^
                      (std::uint64_t{b} * 0xC2B2AE3D27D4EB4Full) ^
                      (std::uint64_t{c} * 0x165667B19E3779F9ull);
    x ^= x >> 29;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 32;
    return static_cast<std::size_t>(x);
  }

  ref cofactor(ref f, std::uint32_t v, bool value) const noexcept {
    if (level(f) != v) return f;
    return value ? nodes_[f].hi : nodes_[f].lo;
  }

  void grow() {
    std::vector<table_slot> bigger(table_.size() * 2);
    const std::size_t mask = bigger.size() - 1;
    for (const table_slot& t : table_) {
      if (t.id == 0) continue;
      std::size_t slot = hash3(t.level, t.lo, t.hi) & mask;
      while (bigger[slot].id != 0) slot = (slot + 1) & mask;
      bigger[slot] = t;
    }
    table_ = std::move(bigger);
    // Entries keep their full key, so the old ones stay valid where they are.
    if (cache_.size() * 4 < table_.size() && cache_.size() < max_cache) {
      cache_.resize(cache_.size() * 2, cache_entry{});
    }
  }

  std::vector<node> nodes_;
  std::size_t max_nodes_ = std::numeric_limits<std::size_t>::max();
  std::size_t max_steps_ = std::numeric_limits<std::size_t>::max();
  std::size_t steps_ = 0;
  bool exhausted_ = false;
  // Open addressing with the key stored in the slot (no indirection on probes); id 0 marks
  // an empty slot, since node 0 is a terminal and never hashed.
  struct table_slot {
    std::uint32_t level = 0;
    ref lo = 0;
    ref hi = 0;
    ref id = 0;
  };
  std::vector<table_slot> table_;
  std::vector<cache_entry> cache_;
};

}  // namespace hulk::ltl::detail
