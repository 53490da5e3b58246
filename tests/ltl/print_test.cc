// SPDX-License-Identifier: MIT
// The printers: exact expected strings, quoting, and the round trips parse(print(f)) == f on
// 100,000 random formulas (scaled by L2L_TEST_SCALE) over awkward proposition names.
#include "lang2ltl/ltl/print.hh"

#include <gtest/gtest.h>

#include <sstream>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/random.hh"
#include "ltl/test_util.hh"

namespace lang2ltl::ltl {
namespace {

using F = formula;

formula ap(const char* n) {
  return formula::ap(n);
}

const formula a = ap("a"), b = ap("b"), c = ap("c");

TEST(PrintLbt, Shapes) {
  EXPECT_EQ(to_lbt(F::And(F::F(a), F::F(b))), "& F a F b");
  EXPECT_EQ(to_lbt(F::And({F::F(a), F::F(b), F::F(c)})), "& F a & F b F c");
  EXPECT_EQ(to_lbt(F::Or({a, b, c, ap("d")})), "| a | b | c d");
  EXPECT_EQ(to_lbt(F::G(F::Equiv(a, F::X(b)))), "G e a X b");
  EXPECT_EQ(to_lbt(F::U(F::Not(a), b)), "U ! a b");
  EXPECT_EQ(to_lbt(F::R(a, b)), "V a b");
  EXPECT_EQ(to_lbt(F::W(a, b)), "W a b");
  EXPECT_EQ(to_lbt(F::M(a, b)), "M a b");
  EXPECT_EQ(to_lbt(F::Implies(a, b)), "i a b");
  EXPECT_EQ(to_lbt(F::Xor(a, b)), "^ a b");
  EXPECT_EQ(to_lbt(F::tt()), "t");
  EXPECT_EQ(to_lbt(F::ff()), "f");
  std::ostringstream os;
  print_lbt(os, F::F(a));
  EXPECT_EQ(os.str(), "F a");
}

TEST(PrintLbt, Quoting) {
  EXPECT_EQ(to_lbt(ap("t")), "\"t\"");
  EXPECT_EQ(to_lbt(ap("e")), "\"e\"");
  EXPECT_EQ(to_lbt(ap("U")), "\"U\"");
  EXPECT_EQ(to_lbt(ap("tree")), "tree");
  EXPECT_EQ(to_lbt(ap("Fa")), "Fa");
  EXPECT_EQ(to_lbt(ap("S")), "S");
  EXPECT_EQ(to_lbt(ap("desk a")), "\"desk a\"");
  EXPECT_EQ(to_lbt(ap("1a")), "\"1a\"");
  EXPECT_EQ(to_lbt(ap("q\"\\")), "\"q\\\"\\\\\"");
}

TEST(PrintInfix, Shapes) {
  EXPECT_EQ(to_infix(F::G(F::F(a))), "GFa");
  EXPECT_EQ(to_infix(F::U(a, F::U(b, c))), "a U (b U c)");
  EXPECT_EQ(to_infix(F::U(F::U(a, b), c)), "(a U b) U c");
  EXPECT_EQ(to_infix(F::U(F::Not(a), F::F(b))), "!a U Fb");
  EXPECT_EQ(to_infix(F::And(a, F::Not(b))), "a & !b");
  EXPECT_EQ(to_infix(F::Or({a, b, F::And(a, c)})), "a | b | (a & c)");
  EXPECT_EQ(to_infix(F::G(F::Implies(a, F::F(b)))), "G(a -> Fb)");
  EXPECT_EQ(to_infix(F::Not(F::U(a, b))), "!(a U b)");
  EXPECT_EQ(to_infix(F::Xor(a, b)), "a xor b");
  EXPECT_EQ(to_infix(F::Equiv(a, b)), "a <-> b");
  EXPECT_EQ(to_infix(F::R(a, b)), "a R b");
  EXPECT_EQ(to_infix(F::W(a, b)), "a W b");
  EXPECT_EQ(to_infix(F::M(a, b)), "a M b");
  EXPECT_EQ(to_infix(F::tt()), "1");
  EXPECT_EQ(to_infix(F::ff()), "0");
  std::ostringstream os;
  print_infix(os, F::X(a));
  EXPECT_EQ(os.str(), "Xa");
}

TEST(PrintInfix, Quoting) {
  EXPECT_EQ(to_infix(ap("t")), "t");
  EXPECT_EQ(to_infix(ap("aUb")), "aUb");
  EXPECT_EQ(to_infix(ap("F")), "\"F\"");
  EXPECT_EQ(to_infix(ap("Fa")), "\"Fa\"");
  EXPECT_EQ(to_infix(ap("F1")), "\"F1\"");
  EXPECT_EQ(to_infix(ap("U")), "\"U\"");
  EXPECT_EQ(to_infix(ap("V")), "\"V\"");
  EXPECT_EQ(to_infix(ap("xor")), "\"xor\"");
  EXPECT_EQ(to_infix(ap("True")), "\"True\"");
  EXPECT_EQ(to_infix(ap("1a")), "\"1a\"");
  EXPECT_EQ(to_infix(ap("desk a")), "\"desk a\"");
  EXPECT_EQ(to_infix(F::F(ap("desk a"))), "F\"desk a\"");
}

// Proposition names chosen to hit every quoting rule of both syntaxes.
const std::vector<std::string> awkward = {
    "a",   "b",           "t",      "f",         "e",        "i",           "F",
    "G",   "X",           "U",      "R",         "V",        "W",           "M",
    "S",   "Fa",          "F1",     "X0y",       "aUb",      "true",        "FALSE",
    "xor", "first_match", "desk a", "1a",        "q\"uote",  "back\\slash", "caf\xC3\xA9",
    "_x",  ".y",          "p0",     "tab\there", "new\nline"};

TEST(PrintRoundTrip, RandomFormulas) {
  random_formula_options o;
  o.seed = 20261213;
  o.min_size = 1;
  o.max_size = 20;
  o.propositions = awkward;
  random_formula_generator gen(o);
  const std::size_t n = test::scaled(100000);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const formula f = gen.next();
    const std::string s_lbt = to_lbt(f);
    const std::string s_inf = to_infix(f);
    auto r1 = parse_lbt(s_lbt);
    ASSERT_TRUE(r1.ok()) << s_lbt << ": " << r1.message();
    ASSERT_EQ(r1.value, f) << s_lbt << " reads back as " << to_lbt(r1.value);
    auto r2 = parse_infix(s_inf);
    ASSERT_TRUE(r2.ok()) << s_inf << ": " << r2.message();
    ASSERT_EQ(r2.value, f) << s_inf << " reads back as " << to_infix(r2.value);
    // Spot's dispatch reads infix output as infix.
    ASSERT_EQ(parse_formula(s_inf).value, f) << s_inf;
    ++checked;
  }
  EXPECT_EQ(checked, n);
}

TEST(PrintRoundTrip, DeepFormulaPrintsWithoutRecursion) {
  formula f = a;
  for (int i = 0; i < 200000; ++i) f = (i % 2) ? F::X(f) : F::U(b, f);
  const std::string s = to_infix(f);
  EXPECT_GT(s.size(), 200000u);
  EXPECT_GT(to_lbt(f).size(), 200000u);
  // Too deep for the readers' default limit, fine with a raised one.
  EXPECT_FALSE(parse_lbt(to_lbt(f)).ok());
  parse_options big;
  big.max_depth = 300000;
  EXPECT_EQ(parse_lbt(to_lbt(f), big).value, f);
}

}  // namespace
}  // namespace lang2ltl::ltl
