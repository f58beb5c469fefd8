// Negation normal form, constant folding and the syntactic co-safety check, including every
// kind of violation with its column.
#include <hulk/ltl/nnf.hpp>
#include <hulk/ltl/parser.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using hulk::ltl::op;
using hulk::ltl::parse;

hulk::ltl::formula nnf(const char* text) { return hulk::ltl::to_nnf(parse(text)); }

TEST(Nnf, PushesNegationsToPropositions) {
  EXPECT_EQ(nnf("!(a & X !b)"), parse("!a | X b"));
  EXPECT_EQ(nnf("!(a U b)"), parse("!a R !b"));
  EXPECT_EQ(nnf("!(a R b)"), parse("!a U !b"));
  EXPECT_EQ(nnf("!(a W b)"), parse("!a M !b"));
  EXPECT_EQ(nnf("!(a M b)"), parse("!a W !b"));
  EXPECT_EQ(nnf("!F a"), parse("G !a"));
  EXPECT_EQ(nnf("!G a"), parse("F !a"));
  EXPECT_EQ(nnf("!!a"), parse("a"));
  EXPECT_EQ(nnf("~X~a"), parse("X a"));
}

TEST(Nnf, ExpandsImplicationAndEquivalence) {
  EXPECT_EQ(nnf("a -> b"), parse("!a | b"));
  EXPECT_EQ(nnf("!(a -> b)"), parse("a & !b"));
  EXPECT_EQ(nnf("a <-> b"), parse("(a & b) | (!a & !b)"));
  EXPECT_EQ(nnf("!(a <-> b)"), parse("(a & !b) | (!a & b)"));
}

TEST(Nnf, FoldsConstantOperands) {
  EXPECT_EQ(nnf("a & true"), parse("a"));
  EXPECT_EQ(nnf("a & false"), parse("false"));
  EXPECT_EQ(nnf("a | true"), parse("true"));
  EXPECT_EQ(nnf("!true | a"), parse("a"));
  EXPECT_EQ(nnf("X true"), parse("true"));
  EXPECT_EQ(nnf("F false"), parse("false"));
  EXPECT_EQ(nnf("G true"), parse("true"));
  EXPECT_EQ(nnf("G false"), parse("false"));
  EXPECT_EQ(nnf("true U a"), parse("F a"));
  EXPECT_EQ(nnf("false U a"), parse("a"));
  EXPECT_EQ(nnf("a U true"), parse("true"));
  EXPECT_EQ(nnf("a R true"), parse("true"));
  EXPECT_EQ(nnf("true R a"), parse("a"));
  EXPECT_EQ(nnf("false R a"), parse("G a"));
  EXPECT_EQ(nnf("a W false"), parse("G a"));
  EXPECT_EQ(nnf("false W a"), parse("a"));
  EXPECT_EQ(nnf("a W true"), parse("true"));
  EXPECT_EQ(nnf("a M true"), parse("F a"));
  EXPECT_EQ(nnf("true M a"), parse("a"));
  EXPECT_EQ(nnf("a M false"), parse("false"));
}

// fuzz_ltl finding: `true U F a` folded to `F F a`, which a second NNF folds to `F a`.
// The binary folds that make an F or G fold repeated ones too, so NNF is idempotent.
TEST(Nnf, FoldsRepeatedEventuallyMadeByBinaryFolds) {
  EXPECT_EQ(nnf("true U F a"), parse("F a"));
  EXPECT_EQ(nnf("F b M true"), parse("F b"));
  EXPECT_EQ(nnf("false R G a"), parse("G a"));
  EXPECT_EQ(nnf("G a W false"), parse("G a"));
  EXPECT_EQ(nnf("F true U F (a & F b)"), parse("F (a & F b)"));
  for (const char* text : {"true U F a", "F b M true", "false R G a", "G a W false",
                           "F a & F true U F (a & F b & (d U F (a & F c))) & (!c U a)"}) {
    const auto once = nnf(text);
    EXPECT_EQ(hulk::ltl::to_nnf(once), once) << text;
  }
}

TEST(Nnf, KeepsThePropositionTable) {
  const auto f = nnf("b & true | !a");
  ASSERT_EQ(f.propositions().size(), 2u);
  EXPECT_EQ(f.propositions()[0], "b");
  EXPECT_EQ(f.propositions()[1], "a");
}

TEST(CoSafety, AcceptsScLtl) {
  for (const char* text : {"F a",
                           "a U b",
                           "X a",
                           "!a U b",
                           "F(del & F surv) & (!cap U surv) & F cap",
                           "!G a",
                           "!(a R b)",
                           "a M b",
                           "!(a W b)",
                           "G true",
                           "true R a",
                           "a R true",
                           "G false",
                           "a -> F b",
                           "X G true",
                           "!(F a -> G b)",
                           "false W a",
                           "F a & (b | X c)",
                           "true",
                           "false"}) {
    EXPECT_TRUE(hulk::ltl::is_co_safe(parse(text))) << text;
    EXPECT_NO_THROW((void)hulk::ltl::to_sc_ltl(parse(text))) << text;
  }
}

struct violation_case {
  const char* text;
  std::size_t column;
  op offending;
  const char* message;
};

TEST(CoSafety, EveryViolationNamesTheOperatorAndItsColumn) {
  const violation_case cases[] = {
      {"G a", 1, op::always, "'G' is not syntactically co-safe"},
      {"F a & G b", 7, op::always, "'G' is not syntactically co-safe"},
      {"a R b", 3, op::release, "'R' is not syntactically co-safe"},
      {"a V b", 3, op::release, "'R' is not syntactically co-safe"},
      {"a W b", 3, op::weak_until, "'W' is not syntactically co-safe"},
      {"false R a", 7, op::always, "'R' is not syntactically co-safe (it amounts to 'G')"},
      {"a W false", 3, op::always, "'W' is not syntactically co-safe (it amounts to 'G')"},
      {"!F a", 2, op::always, "'F' under '!' at column 1 becomes 'G'"},
      {"!(a U b)", 5, op::release, "'U' under '!' at column 1 becomes 'R'"},
      {"!(a M b)", 5, op::weak_until, "'M' under '!' at column 1 becomes 'W'"},
      {"F a -> b", 1, op::always, "'F' on the left of '->' at column 5 becomes 'G'"},
      {"a <-> F b", 7, op::always, "'F' inside '<->' at column 3 becomes 'G'"},
      {"G(a U G b)", 7, op::always, "'G' is not syntactically co-safe"},
      {"X G a", 3, op::always, "'G' is not syntactically co-safe"},
      {"F(del & F surv) & (!cap U surv) & !F cap", 36, op::always,
       "'F' under '!' at column 35 becomes 'G'"},
  };
  for (const auto& c : cases) {
    const auto v = hulk::ltl::find_co_safety_violation(parse(c.text));
    ASSERT_TRUE(v.has_value()) << c.text;
    EXPECT_EQ(v->column, c.column) << c.text;
    EXPECT_EQ(v->offending, c.offending) << c.text;
    EXPECT_FALSE(hulk::ltl::is_co_safe(parse(c.text)));
    try {
      (void)hulk::ltl::to_sc_ltl(parse(c.text));
      ADD_FAILURE() << "no error for " << c.text;
    } catch (const hulk::ltl::co_safety_error& e) {
      EXPECT_EQ(e.column(), c.column) << c.text;
      const std::string what = e.what();
      EXPECT_NE(what.find(c.message), std::string::npos) << c.text << ": " << what;
      EXPECT_EQ(what.rfind("column " + std::to_string(c.column) + ": ", 0), 0u) << what;
    }
  }
}

TEST(CoSafety, ErrorIsAParseErrorAndAHulkError) {
  EXPECT_THROW((void)hulk::ltl::to_sc_ltl(parse("G a")), hulk::parse_error);
  EXPECT_THROW((void)hulk::ltl::to_sc_ltl(parse("G a")), hulk::error);
}

TEST(CoSafety, NnfHasNegationOnlyOnPropositions) {
  const auto f = hulk::ltl::to_sc_ltl(parse("!(a -> !F(b & !X(c | !d))) | !(e R (f <-> g))"));
  for (const auto& n : f.nodes()) {
    if (n.kind == op::not_) {
      EXPECT_EQ(f.node(n.left).kind, op::prop);
    }
    EXPECT_NE(n.kind, op::implies);
    EXPECT_NE(n.kind, op::equiv);
  }
}

}  // namespace
