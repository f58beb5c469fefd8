// Limits and hardening (issue 11): formulas nested past max_formula_depth are rejected
// with a parse_error that names the limit and the column instead of overflowing the
// stack; the automaton construction stops at its node, work and variable budgets with
// status node_limit; bytes that are not printable are escaped in messages; F F and G G
// fold; posets of many independent parts combine at once.
#include <hulk/core/error.hpp>
#include <hulk/core/status.hpp>
#include <hulk/ltl/automaton.hpp>
#include <hulk/core/escape.hpp>
#include <hulk/ltl/formula.hpp>
#include <hulk/ltl/letter.hpp>
#include <hulk/ltl/mission.hpp>
#include <hulk/ltl/nnf.hpp>
#include <hulk/ltl/parser.hpp>
#include <hulk/ltl/poset.hpp>
#include <hulk/ltl/poset_extraction.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

using hulk::ltl::max_formula_depth;
using hulk::ltl::parse;

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t k = 0; k < n; ++k) out += s;
  return out;
}

// a0 U (a1 U (... U a<n-1>))
std::string until_chain(std::size_t n) {
  std::string u;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    u += 'a';
    u += std::to_string(k);
    u += " U ";
  }
  u += 'a';
  u += std::to_string(n - 1);
  return u;
}

// The parse_error of `text`, which must not parse.
hulk::parse_error parse_failure(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const hulk::parse_error& e) {
    return e;
  }
  ADD_FAILURE() << "parsed: " << text.substr(0, 80);
  return hulk::parse_error("", 0, 0);
}

bool names_depth_limit(const hulk::parse_error& e) {
  return std::string(e.what()).find("max_formula_depth = 1000") != std::string::npos;
}

// `op` between `n` operands "<prefix>0", "<prefix>1", ..., parenthesized in groups of
// `group` so that the tree stays shallow.
std::string grouped(const std::string& prefix, const std::string& op, std::size_t n,
                    std::size_t group) {
  std::string out;
  for (std::size_t g = 0; g * group < n; ++g) {
    if (g != 0) out += " " + op + " ";
    out += "(";
    for (std::size_t k = g * group; k < n && k < (g + 1) * group; ++k) {
      if (k != g * group) out += " " + op + " ";
      out += prefix;
      out += std::to_string(k);
    }
    out += ")";
  }
  return out;
}

TEST(Limits, ParenthesesUpToTheDepthLimitParse) {
  const std::size_t d = max_formula_depth;
  EXPECT_EQ(parse(repeat("(", d) + "a" + repeat(")", d)), parse("a"));
  const auto e = parse_failure(repeat("(", d + 1) + "a" + repeat(")", d + 1));
  EXPECT_TRUE(names_depth_limit(e)) << e.what();
  EXPECT_EQ(e.column(), d + 1) << "the parenthesis one past the limit";
}

TEST(Limits, DeepNestingIsAParseErrorNotAStackOverflow) {
  // The inputs that used to crash (issue 11).
  for (const std::string& text :
       {repeat("(", 11000) + "a" + repeat(")", 11000), repeat("!", 60000) + "a",
        repeat("X", 100000) + "a", repeat("F", 100000) + "a", repeat("a U ", 100000) + "a",
        repeat("a -> ", 100000) + "a"}) {
    const auto e = parse_failure(text);
    EXPECT_TRUE(names_depth_limit(e)) << e.what();
    EXPECT_GT(e.column(), 0u);
  }
}

TEST(Limits, LongFlatChainsAreRejectedAtTheOperandPastTheLimit) {
  // The tree is binary: an '&' chain of m operands has height m. "a&a&...": the k-th '&'
  // is at column 2k, and the 1000th one makes 1001 operands.
  const auto e = parse_failure("a" + repeat("&a", 75000));
  EXPECT_TRUE(names_depth_limit(e)) << e.what();
  EXPECT_EQ(e.column(), 2 * max_formula_depth);
  EXPECT_NO_THROW((void)parse("a" + repeat("&a", max_formula_depth - 1)));
  EXPECT_TRUE(names_depth_limit(parse_failure("a" + repeat(" | a", 5000))));
}

TEST(Limits, DeepButAllowedFormulasGoThroughEveryPass) {
  // 999 negations of `a`: odd, so the NNF is `!a` (counted here, not by the library).
  const auto f = parse(repeat("!", max_formula_depth - 1) + "a");
  EXPECT_EQ(hulk::ltl::to_nnf(f), parse("!a"));
  EXPECT_EQ(parse(hulk::ltl::to_string(f)), f);
  // 999 nested X print and parse back.
  const auto x = parse(repeat("X ", max_formula_depth - 1) + "a");
  EXPECT_EQ(parse(hulk::ltl::to_string(x)), x);
  EXPECT_EQ(hulk::ltl::to_sc_ltl(x), x);
  EXPECT_EQ(hulk::ltl::independent_parts(x).size(), 1u);
  // The automaton of a shallower chain (its minimization is quadratic in the chain).
  const auto a = hulk::ltl::make_automaton(repeat("X ", 199) + "a");
  EXPECT_EQ(a.distance_to_accepting(a.initial()), 200u);
  // A until chain (right-associative) a0 U (a1 U (... U a7)).
  const auto uf = parse(until_chain(8));
  EXPECT_EQ(parse(hulk::ltl::to_string(uf)), uf);
  const auto ua = hulk::ltl::make_automaton(uf);
  // `a7` alone is good at once; `a0` keeps waiting; nothing at all is bad.
  EXPECT_TRUE(ua.accepts(ua.parse_word("{a7}")));
  EXPECT_TRUE(ua.accepts(ua.parse_word("{a0} {a0} {a1} {a7}")));
  EXPECT_EQ(ua.verdict(ua.parse_word("{a0} {a0}")), hulk::ltl::prefix_verdict::inconclusive);
  EXPECT_EQ(ua.verdict(ua.parse_word("{}")), hulk::ltl::prefix_verdict::bad);
  EXPECT_EQ(ua.verdict(ua.parse_word("{a1} {a0}")), hulk::ltl::prefix_verdict::bad);
}

TEST(Limits, LongUntilChainsStopAtTheNodeBudget) {
  // Propositions sit above obligations in the decision diagrams, so the unfolding of a
  // k-deep until chain has about 2^k nodes: a known cost, bounded by the budget.
  hulk::ltl::automaton_options o;
  o.max_bdd_nodes = 1 << 14;
  const auto r = hulk::ltl::build_automaton(parse(until_chain(300)), o);
  EXPECT_EQ(r.status, hulk::status::node_limit);
  EXPECT_NE(r.message.find("max_bdd_nodes"), std::string::npos) << r.message;
}

TEST(Limits, GroupedChainsOfThousandsOfOperandsParse) {
  const auto f = parse(grouped("p", "&", 4000, 500));
  EXPECT_EQ(f.propositions().size(), 4000u);
  EXPECT_EQ(parse(hulk::ltl::to_string(f)), f);
}

TEST(Limits, BuilderRefusesFormulasHigherThanItsLimit) {
  hulk::ltl::formula_builder b;
  hulk::ltl::node_index i = b.proposition("a");
  for (std::size_t k = 1; k < hulk::ltl::max_formula_height; ++k) {
    i = b.unary(hulk::ltl::op::next, i);
  }
  EXPECT_EQ(b.height(i), hulk::ltl::max_formula_height);
  EXPECT_THROW((void)b.unary(hulk::ltl::op::next, i), hulk::invalid_argument);
}

// F(a<n> <-> (a<n-1> <-> ... (a1 <-> a0)...)): its NNF doubles per level.
std::string nested_equivalences(std::size_t n) {
  std::string s = "a0";
  for (std::size_t k = 1; k <= n; ++k) s = "(a" + std::to_string(k) + " <-> " + s + ")";
  return "F" + s;
}

TEST(Limits, NestedEquivalencesStopAtTheNnfBudget) {
  // Each level rewrites its inner formula in both polarities: 2 S + 6 nodes per level.
  std::size_t pos = 1;  // a0
  std::size_t neg = 2;  // !a0
  for (std::size_t n = 1; n <= 20; ++n) {
    const std::size_t level = 1 + 2 + 3;  // a_n, !a_n, two '&' and one '|'
    const std::size_t p = level + pos + neg;
    const std::size_t q = level + neg + pos;
    pos = p;
    neg = q;
    const std::string text = nested_equivalences(n);
    const auto f = parse(text);
    const std::size_t expected = pos + 1;  // and the F
    if (expected <= hulk::ltl::nnf_node_budget(f)) {
      EXPECT_EQ(hulk::ltl::to_nnf(f).size(), expected) << n;
      continue;
    }
    try {
      (void)hulk::ltl::to_nnf(f);
      ADD_FAILURE() << n << " levels: an NNF of " << expected << " nodes passed the budget";
    } catch (const hulk::parse_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("nnf_node_budget"), std::string::npos) << what;
      EXPECT_EQ(e.column(), text.find("<->") + 1) << "the outermost '<->': " << what;
    }
    EXPECT_THROW((void)hulk::ltl::to_sc_ltl(f), hulk::parse_error);
    EXPECT_THROW((void)hulk::ltl::build_automaton(f), hulk::parse_error);
    EXPECT_GE(n, 13u) << "12 levels (30,715 nodes) fit the budget";
  }
}

TEST(Limits, NnfBudgetGrowsWithTheFormula) {
  // Without '<->' the NNF has at most two nodes per input node (a negated proposition),
  // so the budget never stops it, even past nnf_extra_nodes.
  const auto f = parse("!(" + grouped("p", "|", 30000, 500) + ")");
  const auto nnf = hulk::ltl::to_nnf(f);
  EXPECT_GT(nnf.size(), hulk::ltl::nnf_extra_nodes);
  EXPECT_LE(nnf.size(), 2 * f.size());
  EXPECT_EQ(nnf.node(nnf.root()).kind, hulk::ltl::op::and_);
}

TEST(Limits, NnfFoldsRepeatedEventuallyAndAlways) {
  EXPECT_EQ(hulk::ltl::to_nnf(parse("F F F a")), parse("F a"));
  EXPECT_EQ(hulk::ltl::to_nnf(parse("G G a")), parse("G a"));
  EXPECT_EQ(hulk::ltl::to_nnf(parse("!G !F a")), parse("F a"));
  EXPECT_EQ(hulk::ltl::to_nnf(parse("X X a")), parse("X X a")) << "X does not fold";
  EXPECT_EQ(hulk::ltl::to_nnf(parse(repeat("F ", max_formula_depth - 2) + "(a U b)")),
            parse("F (a U b)"));
  // Same language: the automata agree on state count and on words.
  const auto a = hulk::ltl::make_automaton("F F (a & F F b)");
  const auto b = hulk::ltl::make_automaton("F (a & F b)");
  EXPECT_EQ(a.state_count(), b.state_count());
  EXPECT_TRUE(a.accepts(a.parse_word("{a} {} {b}")));
  EXPECT_FALSE(a.accepts(a.parse_word("{b} {a}")));
}

hulk::ltl::formula independent_eventualities(std::size_t k) {
  std::string f = "F p0";
  for (std::size_t i = 1; i < k; ++i) {
    f += " & F p";
    f += std::to_string(i);
  }
  return parse(f);
}

TEST(Limits, NodeBudgetStopsTheConstructionInsideOneState) {
  // One state of F p0 & ... & F p29 has 2^30 transition paths: only a budget checked
  // while the state is built can stop it.
  hulk::ltl::automaton_options o;
  o.max_bdd_nodes = 1 << 14;
  const auto r = hulk::ltl::build_automaton(independent_eventualities(30), o);
  EXPECT_EQ(r.status, hulk::status::node_limit);
  EXPECT_FALSE(r.dfa.has_value());
  EXPECT_NE(r.message.find("max_bdd_nodes = 16384"), std::string::npos) << r.message;
  EXPECT_THROW((void)hulk::ltl::make_automaton(independent_eventualities(30), o),
               hulk::invalid_argument);
}

TEST(Limits, WorkBudgetStopsTheConstruction) {
  hulk::ltl::automaton_options o;
  o.max_work = 5000;
  const auto r = hulk::ltl::build_automaton(independent_eventualities(10), o);
  EXPECT_EQ(r.status, hulk::status::node_limit);
  EXPECT_NE(r.message.find("max_work = 5000"), std::string::npos) << r.message;
  // Within the budgets the answer is unchanged: 2^10 states.
  const auto full = hulk::ltl::build_automaton(independent_eventualities(10));
  ASSERT_EQ(full.status, hulk::status::optimal) << full.message;
  EXPECT_EQ(full.dfa->state_count(), 1024u);
}

TEST(Limits, VariableBudget) {
  hulk::ltl::automaton_options o;
  o.max_variables = 3;  // F a & F b: two propositions and two eventualities
  const auto r = hulk::ltl::build_automaton(parse("F a & F b"), o);
  EXPECT_EQ(r.status, hulk::status::node_limit);
  EXPECT_NE(r.message.find("max_variables = 3"), std::string::npos) << r.message;
  o.max_variables = 4;
  EXPECT_EQ(hulk::ltl::build_automaton(parse("F a & F b"), o).status, hulk::status::optimal);
  // 5000 propositions under one F: past the default.
  const auto wide = hulk::ltl::build_automaton(parse("F(" + grouped("p", "&", 5000, 500) + ")"));
  EXPECT_EQ(wide.status, hulk::status::node_limit);
  EXPECT_NE(wide.message.find("max_variables = 4096"), std::string::npos) << wide.message;
}

TEST(Limits, MissionPartsSharingAPropositionHitTheBudget) {
  std::string f;
  for (int i = 0; i < 30; ++i) {
    f += i ? " & F(p" : "F(p";
    f += std::to_string(i);
    f += " & F z)";
  }
  hulk::ltl::automaton_options o;
  o.max_bdd_nodes = 1 << 14;
  const auto r = hulk::ltl::build_mission_automaton(parse(f), o);
  EXPECT_EQ(r.status, hulk::status::node_limit);
  EXPECT_NE(r.message.find("part 0"), std::string::npos) << r.message;
}

TEST(Limits, LargeGroupsAreRegroupedWithinTheHeightLimit) {
  // 3000 conjuncts sharing z form one part: as a left-deep chain it would be higher than
  // max_formula_height, so it is regrouped as a balanced conjunction.
  std::string f;
  for (std::size_t g = 0; g < 6; ++g) {
    f += g ? " & (" : "(";
    for (std::size_t k = 0; k < 500; ++k) {
      f += k ? " & F(z & q" : "F(z & q";
      f += std::to_string(g * 500 + k);
      f += ')';
    }
    f += ")";
  }
  const auto parts = hulk::ltl::independent_parts(parse(f));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].propositions().size(), 3001u);
  // 3000 conjunctions of two propositions under F, 2999 joining them.
  std::size_t ands = 0;
  for (const auto& n : parts[0].nodes()) ands += n.kind == hulk::ltl::op::and_;
  EXPECT_EQ(ands, 3000u + 2999u);
}

TEST(Limits, PosetsOfManyIndependentPartsCombineAtOnce) {
  const std::size_t k = 300;
  const auto m = hulk::ltl::make_mission_automaton(independent_eventualities(k));
  ASSERT_EQ(m.part_count(), k);
  const auto r = hulk::ltl::extract_posets(m);
  ASSERT_FALSE(r.posets.empty());
  const auto& best = r.best();
  EXPECT_EQ(best.task_count(), k);
  EXPECT_EQ(best.width(), k) << "independent tasks are all parallel";
  EXPECT_EQ(best.constraint_count(), 0u);
  // The n-ary union equals folding the binary one.
  const auto a = hulk::ltl::extract_posets(hulk::ltl::make_automaton("F(a & F b)")).best();
  const auto b = hulk::ltl::extract_posets(hulk::ltl::make_automaton("F c")).best();
  const auto c = hulk::ltl::extract_posets(hulk::ltl::make_automaton("F(d & F e)")).best();
  const hulk::ltl::poset* parts[] = {&a, &b, &c};
  const auto all = hulk::ltl::poset::disjoint_union(parts);
  EXPECT_EQ(all, hulk::ltl::poset::disjoint_union(hulk::ltl::poset::disjoint_union(a, b), c));
  EXPECT_EQ(all.task_count(), 5u);
  EXPECT_TRUE(all.before(0, 1));   // a before b
  EXPECT_FALSE(all.before(0, 2));  // a and c are free
  EXPECT_TRUE(all.before(3, 4));   // d before e
}

TEST(Limits, PosetWorkBudgetStopsTheExtraction) {
  // A long until chain has many long accepting runs; every one is checked. Negated left
  // operands, so that idle steps are harmless and posets exist.
  std::string chain;
  for (int k = 0; k < 6; ++k) {
    chain += "!a";
    chain += std::to_string(k);
    chain += " U (";
  }
  chain += "a6" + std::string(6, ')');
  const auto a = hulk::ltl::make_automaton(chain);
  hulk::ltl::poset_options o;
  o.max_work = 200;
  const auto r = hulk::ltl::extract_posets(a, o);
  EXPECT_EQ(r.status, hulk::status::node_limit);
  EXPECT_EQ(r.message, "stopped at max_work = 200");
  EXPECT_GT(r.statistics.work, 200u);
  for (const auto& p : r.posets) EXPECT_GE(p.task_count(), 1u);
  // Without the budget the extraction ends on its own (801 units of work) with a poset; the
  // best one is the single task a6 (a6 at once satisfies the chain).
  const auto full = hulk::ltl::extract_posets(a);
  ASSERT_FALSE(full.posets.empty()) << full.message;
  EXPECT_EQ(full.best().task_count(), 1u);
  EXPECT_EQ(full.best().task_name(0), "a6");
  // On a mission the message names the part that got no poset, shortened.
  const auto m = hulk::ltl::make_mission_automaton(parse(chain + " & F(b & F c)"));
  o.max_work = 5;
  const auto mr = hulk::ltl::extract_posets(m, o);
  EXPECT_EQ(mr.status, hulk::status::node_limit);
  EXPECT_TRUE(mr.posets.empty());
  EXPECT_EQ(mr.message,
            "part 0 (!a0 U (!a1 U (!a2 U (!a3 U (!a4 U (!a5 U a6)))))) has no sound poset: "
            "stopped at max_work = 5");
  // Longer part formulas are shortened in messages.
  EXPECT_EQ(hulk::ltl::to_short_string(parse(chain), 20), "!a0 U (!a1 U (!a2...");
}

TEST(Limits, GuardsWithManyCubesPrintUnmerged) {
  // F(parity of a0..a10): the edge to acceptance holds on the 2^10 letters of odd weight,
  // each its own path cube; merging them pairwise was cubic (fuzz/ltl/regressions).
  std::string f = "a0";
  for (int i = 1; i <= 10; ++i) {
    std::string next = "a";
    next += std::to_string(i);
    next += " <-> (";
    next += f;
    next += ')';
    f = std::move(next);
  }
  const auto a = hulk::ltl::make_automaton("F(" + f + ")");
  const auto accept = a.accepting_state();
  ASSERT_TRUE(accept.has_value());
  std::optional<hulk::ltl::automaton::guard_type> g;
  for (const auto& e : a.edges(a.initial()))
    if (e.target == *accept) g = e.guard;
  ASSERT_TRUE(g.has_value());
  const auto cubes = a.cubes(*g);
  EXPECT_EQ(cubes.size(), 1024u);
  EXPECT_GT(cubes.size(), hulk::ltl::automaton::max_merged_cubes);
  EXPECT_EQ(a.merged_cubes(*g).size(), cubes.size());
  for (const auto& c : cubes) EXPECT_EQ(c.positive.size() + c.negative.size(), 11u);
}

TEST(Limits, CoSafetyIgnoresOperatorsThatConstantFoldingDrops) {
  // Found by fuzz_ltl (fuzz/ltl/regressions/cosafety_folded_equiv.ltl): `true <-> x` is x,
  // but the negated side !x = !c W !d was reported although folding drops it.
  const auto f = parse("true <-> (c M d)");
  EXPECT_FALSE(hulk::ltl::find_co_safety_violation(f).has_value());
  EXPECT_EQ(hulk::ltl::to_sc_ltl(f), parse("c M d"));
  EXPECT_EQ(hulk::ltl::make_automaton(f).state_count(),
            hulk::ltl::make_automaton("c M d").state_count());
  // With `false` the negated side is what remains: W, at the column of M.
  const auto v = hulk::ltl::find_co_safety_violation(parse("false <-> (c M d)"));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->offending, hulk::ltl::op::weak_until);
  EXPECT_EQ(v->column, 14u);
  // The reported violation is still the innermost, leftmost one that remains.
  const auto w = hulk::ltl::find_co_safety_violation(parse("(true | G a) & F(b R c) & G d"));
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->offending, hulk::ltl::op::release);
  EXPECT_EQ(w->column, 20u) << "not the G at column 9, which `true |` drops";
}

TEST(Escape, PrintableTextStaysOtherBytesAreEscaped) {
  using hulk::escape_text;
  EXPECT_EQ(escape_text("F (a & b)"), "F (a & b)");
  EXPECT_EQ(escape_text(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escape_text("a\nb\x7f"), "a\\x0ab\\x7f");
  EXPECT_EQ(escape_text("\\"), "\\\\");
  EXPECT_EQ(escape_text("caf\xc3\xa9"), "caf\xc3\xa9") << "well-formed UTF-8 stays";
  EXPECT_EQ(escape_text("\xe2\x97\x87"), "\xe2\x97\x87");
  EXPECT_EQ(escape_text("\xff"), "\\xff");
  EXPECT_EQ(escape_text("\xc3"), "\\xc3") << "truncated sequence";
  EXPECT_EQ(escape_text("\xc0\xaf"), "\\xc0\\xaf") << "overlong";
  EXPECT_EQ(escape_text("\xed\xa0\x80"), "\\xed\\xa0\\x80") << "surrogate";
  EXPECT_EQ(escape_text("\xc2\x85"), "\\xc2\\x85") << "C1 control";
}

TEST(Escape, ParseErrorsShowBadBytesEscaped) {
  const auto nul = parse_failure(std::string("a & \0b", 6));
  EXPECT_EQ(std::string(nul.what()), "column 5: unexpected character '\\x00'");
  EXPECT_EQ(nul.column(), 5u);
  EXPECT_EQ(std::string(parse_failure("a & \xff").what()),
            "column 5: unexpected character '\\xff'");
  EXPECT_EQ(std::string(parse_failure("F \xc3\xa9").what()),
            "column 3: unexpected character '\xc3\xa9'");
  try {
    (void)hulk::ltl::parse_word(std::string("{a}\x1b[31m", 8), std::vector<std::string>{"a"});
    ADD_FAILURE() << "parsed";
  } catch (const hulk::parse_error& e) {
    EXPECT_EQ(std::string(e.what()), "column 4: expected '{' to start a step but found '\\x1b'");
  }
}

}  // namespace
