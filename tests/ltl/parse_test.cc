// SPDX-License-Identifier: MIT
// The LBT and infix readers and Spot's dispatch: lexing quirks, precedences, spellings,
// located errors, the nesting limit, UTF-8 checks.
#include "lang2ltl/ltl/parse.hh"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "lang2ltl/ltl/print.hh"

namespace lang2ltl::ltl {
namespace {

formula ap(const char* n) {
  return formula::ap(n);
}

const formula a = ap("a"), b = ap("b"), c = ap("c");

formula lbt(std::string_view s) {
  auto r = parse_lbt(s);
  EXPECT_TRUE(r.ok()) << s << ": " << r.message();
  return r.value;
}

formula infix(std::string_view s) {
  auto r = parse_infix(s);
  EXPECT_TRUE(r.ok()) << s << ": " << r.message();
  return r.value;
}

// Expects a failure whose first diagnostic starts at `where` and mentions `needle`.
void expect_error(const parsed<formula>& r, std::size_t where, const std::string& needle,
                  const std::string& input) {
  ASSERT_FALSE(r.ok()) << input;
  EXPECT_EQ(r.errors.front().where.begin, where) << input << ": " << r.message();
  EXPECT_NE(r.errors.front().message.find(needle), std::string::npos)
      << input << ": " << r.message();
}

TEST(ParseLbt, DatasetShapes) {
  EXPECT_EQ(lbt("& F a F b"), formula::And(formula::F(a), formula::F(b)));
  EXPECT_EQ(lbt("G e a X b"), formula::G(formula::Equiv(a, formula::X(b))));
  EXPECT_EQ(lbt("U ! a b"), formula::U(formula::Not(a), b));
  EXPECT_EQ(lbt("G i a X G ! b"),
            formula::G(formula::Implies(a, formula::X(formula::G(formula::Not(b))))));
  EXPECT_EQ(lbt("M a | ! a G | a G ! a"),
            formula::M(a, formula::Or(formula::Not(a),
                                      formula::G(formula::Or(a, formula::G(formula::Not(a)))))));
}

TEST(ParseLbt, GluedNegation) {
  EXPECT_EQ(lbt("& U! b a F b"), formula::And(formula::U(formula::Not(b), a), formula::F(b)));
  EXPECT_EQ(lbt("&!a!b"), formula::And(formula::Not(a), formula::Not(b)));
  EXPECT_EQ(lbt("U b! b"), formula::U(b, formula::Not(b)));
  // U(!a, !a) is !a by the trivial identity f U f = f.
  EXPECT_EQ(lbt("U! a! a"), formula::Not(a));
  EXPECT_EQ(lbt("G!a"), formula::G(formula::Not(a)));
}

TEST(ParseLbt, AllOperators) {
  EXPECT_EQ(lbt("t"), formula::tt());
  EXPECT_EQ(lbt("f"), formula::ff());
  EXPECT_EQ(lbt("! a"), formula::Not(a));
  EXPECT_EQ(lbt("& a b"), formula::And(a, b));
  EXPECT_EQ(lbt("| a b"), formula::Or(a, b));
  EXPECT_EQ(lbt("^ a b"), formula::Xor(a, b));
  EXPECT_EQ(lbt("i a b"), formula::Implies(a, b));
  EXPECT_EQ(lbt("e a b"), formula::Equiv(a, b));
  EXPECT_EQ(lbt("X a"), formula::X(a));
  EXPECT_EQ(lbt("F a"), formula::F(a));
  EXPECT_EQ(lbt("G a"), formula::G(a));
  EXPECT_EQ(lbt("U a b"), formula::U(a, b));
  EXPECT_EQ(lbt("W a b"), formula::W(a, b));
  EXPECT_EQ(lbt("M a b"), formula::M(a, b));
  EXPECT_EQ(lbt("R a b"), formula::R(a, b));
  EXPECT_EQ(lbt("V a b"), formula::R(a, b));
  EXPECT_EQ(lbt("| t f"), formula::tt());
  EXPECT_EQ(lbt("F t"), formula::tt());  // in LBT t is true
}

TEST(ParseLbt, Propositions) {
  EXPECT_EQ(lbt("tree"), ap("tree"));
  EXPECT_EQ(lbt("Fa"), ap("Fa"));  // no compact unary operators in LBT
  EXPECT_EQ(lbt("S"), ap("S"));    // S is not an LBT operator in Spot's lexer
  EXPECT_EQ(lbt("p0"), ap("p0"));
  EXPECT_EQ(lbt("_x.y"), ap("_x.y"));
  EXPECT_EQ(lbt("\"desk a\""), ap("desk a"));
  EXPECT_EQ(lbt("& \"t\" t"), ap("t"));
  EXPECT_EQ(lbt("\"a\\\"b\\\\\""), ap("a\"b\\"));
  EXPECT_EQ(lbt("\"caf\xC3\xA9\""), ap("caf\xC3\xA9"));
  EXPECT_EQ(lbt("  & /* c */ a\n\tb  "), formula::And(a, b));
}

TEST(ParseLbt, NaryChainsAreFlat) {
  std::string s;
  for (int i = 0; i < 5000; ++i) s += "& a" + std::to_string(i) + " ";
  s += "z";
  auto r = parse_lbt(s);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r.value.num_children(), 5001u);
  EXPECT_EQ(r.value.depth(), 2u);
}

TEST(ParseLbt, Errors) {
  expect_error(parse_lbt(""), 0, "empty input", "");
  expect_error(parse_lbt("   "), 3, "empty input", "blank");
  expect_error(parse_lbt("& a"), 3, "missing operand for `&'", "& a");
  expect_error(parse_lbt("U a b c"), 6, "after a complete formula", "U a b c");
  expect_error(parse_lbt("( a )"), 0, "unexpected character", "( a )");
  expect_error(parse_lbt("& a \"b"), 4, "unclosed string", "unclosed");
  expect_error(parse_lbt("\"\""), 0, "empty atomic proposition", "empty name");
  expect_error(parse_lbt("& a /* b"), 4, "unclosed comment", "comment");
  expect_error(parse_lbt("& a \xFF"), 4, "invalid UTF-8", "bad utf8");
  expect_error(parse_lbt("& a \xC3\xA9"), 4, "unexpected character", "e acute");
  EXPECT_EQ(parse_lbt("& a \xC3\xA9").errors.front().where.end, 6u);
}

TEST(ParseLbt, DepthLimit) {
  std::string ok, bad;
  for (int i = 0; i < 1999; ++i) ok += "X ";
  ok += "a";
  bad = "X " + ok;
  EXPECT_TRUE(parse_lbt(ok).ok());
  expect_error(parse_lbt(bad), 0, "nested too deeply", "X^2000");
  parse_options small;
  small.max_depth = 3;
  EXPECT_TRUE(parse_lbt("X X a", small).ok());
  EXPECT_FALSE(parse_lbt("X X X a", small).ok());
  // A million nested negations cancel out: no recursion, no depth.
  std::string nots(1000000, '!');
  EXPECT_EQ(parse_lbt(nots + " a").value, a);
}

TEST(ParseInfix, CompactUnaryOperators) {
  EXPECT_EQ(infix("GFa"), formula::G(formula::F(a)));
  EXPECT_EQ(infix("Fa"), formula::F(a));
  EXPECT_EQ(infix("Fab"), formula::F(ap("ab")));
  EXPECT_EQ(infix("FINISHED"), formula::F(ap("INISHED")));
  EXPECT_EQ(infix("F1x"), ap("F1x"));
  EXPECT_EQ(infix("X0"), ap("X0"));
  EXPECT_EQ(infix("FX100"), formula::F(ap("X100")));
  EXPECT_EQ(infix("F 1"), formula::tt());
  EXPECT_EQ(infix("XXa"), formula::X(formula::X(a)));
  EXPECT_EQ(infix("!Fa"), formula::Not(formula::F(a)));
  EXPECT_EQ(infix("X[]a"), formula::X(formula::G(a)));
}

TEST(ParseInfix, WordsAfterAProposition) {
  // Spot's lexer: a word at the start is one proposition ...
  EXPECT_EQ(infix("aUb"), ap("aUb"));
  EXPECT_EQ(infix("Ua"), ap("Ua"));
  // ... but right after a proposition or `)`, U R V W M start an operator.
  EXPECT_EQ(infix("a Ub"), formula::U(a, b));
  EXPECT_EQ(infix("(a)Ub"), formula::U(a, b));
  EXPECT_EQ(infix("a Wb"), formula::W(a, b));
  EXPECT_EQ(infix("p=0Uq=1"), formula::U(formula::Not(ap("p")), ap("q")));
  EXPECT_FALSE(parse_infix("a Sb").ok());
  EXPECT_FALSE(parse_infix("a b").ok());
}

TEST(ParseInfix, Precedence) {
  using F = formula;
  EXPECT_EQ(infix("a U b U c"), F::U(a, F::U(b, c)));
  EXPECT_EQ(infix("a U b R c"), F::U(a, F::R(b, c)));
  EXPECT_EQ(infix("F a U b"), F::U(F::F(a), b));
  EXPECT_EQ(infix("X a U b"), F::U(F::X(a), b));
  EXPECT_EQ(infix("!a U b"), F::U(F::Not(a), b));
  EXPECT_EQ(infix("a & b U c"), F::And(a, F::U(b, c)));
  EXPECT_EQ(infix("a U b & c"), F::And(F::U(a, b), c));
  EXPECT_EQ(infix("a | b & c"), F::Or(a, F::And(b, c)));
  EXPECT_EQ(infix("a & b | c"), F::Or(F::And(a, b), c));
  EXPECT_EQ(infix("a ^ b | c"), F::Or(F::Xor(a, b), c));
  EXPECT_EQ(infix("a xor b & c"), F::Xor(a, F::And(b, c)));
  EXPECT_EQ(infix("a xor b xor c"), F::Xor(F::Xor(a, b), c));
  EXPECT_EQ(infix("a -> b -> c"), F::Implies(a, F::Implies(b, c)));
  EXPECT_EQ(infix("a <-> b -> c"), F::Equiv(a, F::Implies(b, c)));
  EXPECT_EQ(infix("a -> b <-> c"), F::Implies(a, F::Equiv(b, c)));
  EXPECT_EQ(infix("a | b -> c | a"), F::Implies(F::Or(a, b), F::Or(c, a)));
  EXPECT_EQ(infix("(a -> b) -> c"), F::Implies(F::Implies(a, b), c));
  EXPECT_EQ(infix("G(a -> Fb)"), F::G(F::Implies(a, F::F(b))));
  EXPECT_EQ(infix("a * b | c"), F::Or(F::And(a, b), c));
  EXPECT_EQ(infix("a & b & c & a"), F::And({a, b, c}));
}

TEST(ParseInfix, Spellings) {
  using F = formula;
  EXPECT_EQ(infix("true"), F::tt());
  EXPECT_EQ(infix("TRUE"), F::tt());
  EXPECT_EQ(infix("False"), F::ff());
  EXPECT_EQ(infix("1"), F::tt());
  EXPECT_EQ(infix("0"), F::ff());
  EXPECT_EQ(infix("t"), ap("t"));  // propositions in infix
  EXPECT_EQ(infix("f"), ap("f"));
  EXPECT_EQ(infix("trueish"), ap("trueish"));
  EXPECT_EQ(infix("a && b || c"), F::Or(F::And(a, b), c));
  EXPECT_EQ(infix("a /\\ b \\/ c"), F::Or(F::And(a, b), c));
  EXPECT_EQ(infix("a + b"), F::Or(a, b));
  EXPECT_EQ(infix("~a"), F::Not(a));
  EXPECT_EQ(infix("[]<>a"), F::G(F::F(a)));
  EXPECT_EQ(infix("()a"), F::X(a));
  EXPECT_EQ(infix("a => b"), F::Implies(a, b));
  EXPECT_EQ(infix("a --> b"), F::Implies(a, b));
  EXPECT_EQ(infix("a <=> b"), F::Equiv(a, b));
  EXPECT_EQ(infix("a <--> b"), F::Equiv(a, b));
  EXPECT_EQ(infix("a V b"), F::R(a, b));
  EXPECT_EQ(infix("a M b"), F::M(a, b));
  EXPECT_EQ(infix("a W b"), F::W(a, b));
  EXPECT_EQ(infix("a ^ b"), F::Xor(a, b));
  EXPECT_EQ(infix("\xE2\x96\xA1\xE2\x97\x87"
                  "a"),
            F::G(F::F(a)));  // □◇a
  EXPECT_EQ(infix("\xC2\xAC"
                  "a \xE2\x88\xA7 b"),
            F::And(F::Not(a), b));                         // ¬a ∧ b
  EXPECT_EQ(infix("a \xE2\x86\x92 b"), F::Implies(a, b));  // a → b
  EXPECT_EQ(infix("a=0 & b=1"), F::And(F::Not(a), b));
  EXPECT_EQ(infix("\"a b\" U \"F\""), F::U(ap("a b"), ap("F")));
  EXPECT_EQ(infix("\"x\\\"y\""), ap("x\"y"));
  EXPECT_EQ(infix("a /* note */ & b"), F::And(a, b));
}

TEST(ParseInfix, Errors) {
  expect_error(parse_infix(""), 0, "empty input", "");
  expect_error(parse_infix("a &"), 3, "missing right operand", "a &");
  expect_error(parse_infix("a U"), 3, "missing right operand for \"until operator\"", "a U");
  expect_error(parse_infix("(a"), 0, "missing closing parenthesis", "(a");
  expect_error(parse_infix("a)"), 1, "unexpected closing parenthesis", "a)");
  expect_error(parse_infix("a b"), 2, "after a complete formula", "a b");
  expect_error(parse_infix("()"), 2, "missing right operand for \"next operator\"", "()");
  expect_error(parse_infix("( )"), 0, "empty parentheses", "( )");
  expect_error(parse_infix("{a}"), 0, "not supported", "{a}");
  expect_error(parse_infix("a S b"), 2, "not supported", "a S b");
  expect_error(parse_infix("X[2] a"), 0, "not supported", "X[2]");
  expect_error(parse_infix("a # b"), 2, "unexpected character", "a # b");
  expect_error(parse_infix("a & \xC3\xA9"), 4, "unexpected character", "e acute");
  expect_error(parse_infix("\xC3\x28"), 0, "invalid UTF-8", "bad utf8");
  expect_error(parse_infix("a & \xED\xA0\x80"), 4, "invalid UTF-8", "surrogate");
  expect_error(parse_infix("\"\""), 0, "empty atomic proposition", "empty name");
  expect_error(parse_infix("a & \"b"), 4, "unclosed string", "unclosed");
  expect_error(parse_infix("& F a F b"), 0, "unexpected and operator", "LBT text");
}

TEST(ParseInfix, DepthLimit) {
  auto parens = [](int n) { return std::string(n, '(') + "a" + std::string(n, ')'); };
  EXPECT_EQ(infix(parens(1000)), a);
  // Redundant parentheses do not nest the formula, and the reader does not recurse.
  EXPECT_EQ(infix(parens(200000)), a);
  std::string nested = "a";
  for (int i = 0; i < 2500; ++i) nested = "X(" + nested + ")";
  const auto deep = parse_infix(nested);
  ASSERT_FALSE(deep.ok());
  EXPECT_NE(deep.message().find("nested too deeply"), std::string::npos);
  EXPECT_EQ(deep.errors.front().where.begin, 2 * (2500 - 2000));
  std::string until;
  for (int i = 0; i < 3000; ++i) until += "a" + std::to_string(i) + " U ";
  until += "z";
  EXPECT_FALSE(parse_infix(until).ok());
  EXPECT_NE(parse_infix(until).message().find("limit is 2000"), std::string::npos);
  std::string xs;
  for (int i = 0; i < 1999; ++i) xs += "X";
  EXPECT_TRUE(parse_infix(xs + "a").ok());
  EXPECT_FALSE(parse_infix(xs + "Xa").ok());
  // Long chains of one associative operator, and long negation chains, are fine.
  std::string chain = "a0";
  for (int i = 1; i < 5000; ++i) chain += " & a" + std::to_string(i);
  auto r = parse_infix(chain);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r.value.num_children(), 5000u);
  EXPECT_EQ(parse_infix(std::string(1000000, '!') + "a").value, a);
}

TEST(ParseFormula, SpotDispatch) {
  auto any = [](std::string_view s) { return parse_any(s); };
  // Infix first: both syntaxes agree on unary-only formulas.
  auto r = any("F a");
  ASSERT_TRUE(r.result.ok());
  EXPECT_EQ(r.used, syntax::infix);
  EXPECT_EQ(r.result.value, formula::F(a));
  // The documented quirk: `F t` is infix F(t) with t a proposition, not F(true) = true.
  r = any("F t");
  ASSERT_TRUE(r.result.ok());
  EXPECT_EQ(r.used, syntax::infix);
  EXPECT_EQ(r.result.value, formula::F(ap("t")));
  EXPECT_EQ(any("X f").result.value, formula::X(ap("f")));
  // Binary prefix operators fail as infix, so LBT is used.
  r = any("& U! b a F b");
  ASSERT_TRUE(r.result.ok()) << r.result.message();
  EXPECT_EQ(r.used, syntax::lbt);
  EXPECT_EQ(r.result.value, lbt("& U! b a F b"));
  r = any("G e a X b");
  ASSERT_TRUE(r.result.ok());
  EXPECT_EQ(r.used, syntax::lbt);
  EXPECT_EQ(parse_formula("a U (b | c)").value, formula::U(a, formula::Or(b, c)));
  // Both fail: the diagnostics of the reader that got further.
  r = any("& a");  // infix stops at 0, LBT at 3
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.used, syntax::lbt);
  EXPECT_EQ(r.result.errors.front().where.begin, 3u);
  r = any("a &&");  // infix stops at 4, LBT at 2
  ASSERT_FALSE(r.result.ok());
  EXPECT_EQ(r.used, syntax::infix);
  EXPECT_EQ(r.result.errors.front().where.begin, 4u);
}

TEST(ParseFormula, ReentrantAcrossThreads) {
  // No shared parser state: parsing the same texts from several threads agrees.
  const formula expect = lbt("& U! b a & U! c b F c");
  std::vector<std::thread> ts;
  std::atomic<int> bad{0};
  for (int t = 0; t < 4; ++t) {
    ts.emplace_back([&] {
      for (int i = 0; i < 2000; ++i) {
        if (parse_formula("& U! b a & U! c b F c").value != expect)
          ++bad;
        if (parse_infix(to_infix(expect)).value != expect)
          ++bad;
      }
    });
  }
  for (auto& t : ts) t.join();
  EXPECT_EQ(bad.load(), 0);
}

}  // namespace
}  // namespace lang2ltl::ltl
