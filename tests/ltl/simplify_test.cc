// SPDX-License-Identifier: MIT
// NNF and the simplifier: expected rewrites per rule, and soundness of every rule (alone and
// all together) checked with the lasso evaluator on random formulas and lassos. Also shows
// that the evaluator catches two plausible but wrong until laws.
#include "lang2ltl/ltl/simplify.hh"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"
#include "ltl/test_util.hh"

namespace lang2ltl::ltl {
namespace {

formula f(const char* text) {
  auto r = parse_infix(text);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message();
  return r.value;
}

simplify_options none() {
  simplify_options o;
  o.nnf = o.complement_literals = o.absorption = o.merge_unary = o.merge_binary = o.pull_x =
      o.absorb_temporal = o.eventual_universal = o.split_infinitely_often = false;
  return o;
}

struct rule {
  const char* name;
  bool simplify_options::*flag;
};

const rule rules[] = {
    {"nnf", &simplify_options::nnf},
    {"complement_literals", &simplify_options::complement_literals},
    {"absorption", &simplify_options::absorption},
    {"merge_unary", &simplify_options::merge_unary},
    {"merge_binary", &simplify_options::merge_binary},
    {"pull_x", &simplify_options::pull_x},
    {"absorb_temporal", &simplify_options::absorb_temporal},
    {"eventual_universal", &simplify_options::eventual_universal},
    {"split_infinitely_often", &simplify_options::split_infinitely_often},
};

simplify_options only(bool simplify_options::*flag) {
  simplify_options o = none();
  o.*flag = true;
  return o;
}

void expect_rewrite(const char* in, const char* out, const simplify_options& o) {
  EXPECT_EQ(to_infix(simplify(f(in), o)), to_infix(f(out))) << in;
}

TEST(Nnf, Shapes) {
  EXPECT_EQ(to_nnf(f("!(a U b)")), f("!a R !b"));
  EXPECT_EQ(to_nnf(f("!(a R b)")), f("!a U !b"));
  EXPECT_EQ(to_nnf(f("!(a W b)")), f("!a M !b"));
  EXPECT_EQ(to_nnf(f("!(a M b)")), f("!a W !b"));
  EXPECT_EQ(to_nnf(f("!Xa")), f("X!a"));
  EXPECT_EQ(to_nnf(f("!Fa")), f("G!a"));
  EXPECT_EQ(to_nnf(f("!Ga")), f("F!a"));
  EXPECT_EQ(to_nnf(f("!(a & Fb)")), f("!a | G!b"));
  EXPECT_EQ(to_nnf(f("a -> b")), f("!a | b"));
  EXPECT_EQ(to_nnf(f("!(a -> b)")), f("a & !b"));
  EXPECT_EQ(to_nnf(f("a <-> b")), f("(a & b) | (!a & !b)"));
  EXPECT_EQ(to_nnf(f("a xor b")), f("(a & !b) | (!a & b)"));
  EXPECT_EQ(to_nnf(f("!(a xor b)")), f("(a & b) | (!a & !b)"));
  EXPECT_EQ(to_nnf(f("G(a -> Fb)")), f("G(!a | Fb)"));
  EXPECT_TRUE(to_nnf(f("!(a <-> X(b xor !c)) -> G!(a M b)")).is_nnf());
}

TEST(Simplify, RulesFireAsDocumented) {
  const auto o = simplify_options{};
  expect_rewrite("a & !a & b", "0", only(&simplify_options::complement_literals));
  expect_rewrite("Fa | !Fa", "1", only(&simplify_options::complement_literals));
  expect_rewrite("a & (a | b)", "a", only(&simplify_options::absorption));
  expect_rewrite("Fa | (Fa & Gb)", "Fa", only(&simplify_options::absorption));
  expect_rewrite("Fa | Fb", "F(a | b)", only(&simplify_options::merge_unary));
  expect_rewrite("Ga & Gb & c", "c & G(a & b)", only(&simplify_options::merge_unary));
  expect_rewrite("Xa & Xb", "X(a & b)", only(&simplify_options::merge_unary));
  expect_rewrite("Xa | Xb", "X(a | b)", only(&simplify_options::merge_unary));
  expect_rewrite("(a U b) | (a U c)", "a U (b | c)", only(&simplify_options::merge_binary));
  expect_rewrite("(a U c) & (b U c)", "(a & b) U c", only(&simplify_options::merge_binary));
  expect_rewrite("(a R b) & (a R c)", "a R (b & c)", only(&simplify_options::merge_binary));
  expect_rewrite("(a R c) | (b R c)", "(a | b) R c", only(&simplify_options::merge_binary));
  expect_rewrite("(a W b) | (a W c)", "a W (b | c)", only(&simplify_options::merge_binary));
  expect_rewrite("(a W c) & (b W c)", "(a & b) W c", only(&simplify_options::merge_binary));
  expect_rewrite("(a M b) & (a M c)", "a M (b & c)", only(&simplify_options::merge_binary));
  expect_rewrite("(a M c) | (b M c)", "(a | b) M c", only(&simplify_options::merge_binary));
  // Different left and right operands: nothing to merge.
  expect_rewrite("(a U b) | (c U d)", "(a U b) | (c U d)", only(&simplify_options::merge_binary));
  expect_rewrite("FXa", "XFa", only(&simplify_options::pull_x));
  expect_rewrite("GXa", "XGa", only(&simplify_options::pull_x));
  expect_rewrite("FGFa", "GFa", only(&simplify_options::absorb_temporal));
  expect_rewrite("GFGa", "FGa", only(&simplify_options::absorb_temporal));
  expect_rewrite("F(a U b)", "Fb", only(&simplify_options::absorb_temporal));
  expect_rewrite("G(a R b)", "Gb", only(&simplify_options::absorb_temporal));
  expect_rewrite("F(a M b)", "F(a & b)", only(&simplify_options::absorb_temporal));
  expect_rewrite("G(a W b)", "G(a | b)", only(&simplify_options::absorb_temporal));
  expect_rewrite("F(a & GFb)", "F(a & GFb)", only(&simplify_options::eventual_universal));
  expect_rewrite("FGFb", "GFb", only(&simplify_options::eventual_universal));
  expect_rewrite("a U Fb", "Fb", only(&simplify_options::eventual_universal));
  expect_rewrite("a R Gb", "Gb", only(&simplify_options::eventual_universal));
  expect_rewrite("XGFa", "GFa", only(&simplify_options::eventual_universal));
  expect_rewrite("a U (!a & Fb)", "F(!a & Fb)", only(&simplify_options::eventual_universal));
  expect_rewrite("GF(a & F(b & Fc))", "GFa & GFb & GFc",
                 only(&simplify_options::split_infinitely_often));
  expect_rewrite("FG(a | Gb)", "FGa | FGGb", only(&simplify_options::split_infinitely_often));
  expect_rewrite("GF(a & b)", "GF(a & b)", only(&simplify_options::split_infinitely_often));
  // Together with the other rules a restricted-avoidance chain under G F falls apart.
  expect_rewrite("GF(a & (a U (!a & (!a U F(a & (a U (!a & (!a U Fb))))))))",
                 "G(Fa & F!a & Fb)", simplify_options{});
  expect_rewrite("a U !a", "F!a", only(&simplify_options::eventual_universal));
  expect_rewrite("a R (!a | Gb)", "G(!a | Gb)", only(&simplify_options::eventual_universal));
  expect_rewrite("a U (!a & b)", "a U (!a & b)", only(&simplify_options::eventual_universal));
  expect_rewrite("a U (!b & Fc)", "a U (!b & Fc)", only(&simplify_options::eventual_universal));
  expect_rewrite("G(GFa & FGb)", "GFa & FGb", only(&simplify_options::eventual_universal));
  expect_rewrite("G(Fa & FGb)", "G(Fa & FGb)", only(&simplify_options::eventual_universal));
  expect_rewrite("!(a -> b)", "a & !b", only(&simplify_options::nnf));
  // Everything together, to a fixpoint.
  expect_rewrite("F(X(a U b) | XFc)", "XF((a U b) | Fc)", o);
  expect_rewrite("G(Xa & Xb) | 0", "XG(a & b)", o);
  // With all rules off, simplify is the identity.
  const formula g = f("F(X(a U b) | XFc) & (a | a & b)");
  EXPECT_EQ(simplify(g, none()), g);
}

TEST(Simplify, ClassesOfEventualityAndUniversality) {
  EXPECT_TRUE(is_eventual(f("Fa")));
  EXPECT_TRUE(is_eventual(f("a U Fb")));
  EXPECT_TRUE(is_eventual(f("GFa")));
  EXPECT_TRUE(is_universal(f("GFa")));
  EXPECT_TRUE(is_universal(f("FGa")));
  EXPECT_TRUE(is_universal(f("!Fa")));
  EXPECT_FALSE(is_eventual(f("a")));
  EXPECT_FALSE(is_eventual(f("a U b")));
  EXPECT_FALSE(is_universal(f("Fa")));
  EXPECT_FALSE(is_universal(f("Xa")));
}

// A formula shaped like the left-hand side of one of the rules, over random operands.
formula rule_shaped(std::size_t k, random_formula_generator& sub) {
  using F = formula;
  const formula x = sub.next(), y = sub.next(), z = sub.next();
  switch (k % 20) {
    case 0:
      return F::Or(F::U(x, y), F::U(x, z));
    case 1:
      return F::And(F::U(x, z), F::U(y, z));
    case 2:
      return F::And(F::R(x, y), F::R(x, z));
    case 3:
      return F::Or(F::R(x, z), F::R(y, z));
    case 4:
      return F::Or(F::W(x, y), F::W(x, z));
    case 5:
      return F::And(F::W(x, z), F::W(y, z));
    case 6:
      return F::And(F::M(x, y), F::M(x, z));
    case 7:
      return F::Or(F::M(x, z), F::M(y, z));
    case 8:
      return F::Or({F::F(x), F::F(y), z});
    case 9:
      return F::And({F::G(x), F::G(y), F::X(z), F::X(x)});
    case 10:
      return F::F(F::X(F::Or(x, F::G(F::F(y)))));
    case 11:
      return F::G(F::F(F::G(F::And(x, F::X(y)))));
    case 12:
      return F::And({x, F::Or(x, y), F::Not(z), z});
    case 13:
      return F::Or(F::F(F::U(x, y)), F::G(F::W(y, z)));
    case 14:
      return F::And(F::F(F::M(x, y)), F::G(F::R(z, x)));
    case 15:  // f U (!f & e), e a pure eventuality
      return F::U(x, F::And(F::Not(x), F::F(y)));
    case 16:  // f R (!f | u), u purely universal
      return F::R(x, F::Or(F::Not(x), F::G(y)));
    case 17:  // GF(f & e)
      return F::G(F::F(F::And(x, F::F(F::And(y, F::F(z))))));
    case 18:  // FG(f | u)
      return F::F(F::G(F::Or(x, F::G(y))));
    default:
      return F::U(x, F::U(y, F::F(z)));
  }
}

// Soundness of each rule alone, and of all together: on random formulas and lassos the
// result agrees with the input. Each rule must also actually fire on the sample.
TEST(Simplify, EveryRuleIsSoundOnRandomLassos) {
  random_formula_options fo;
  fo.seed = 4242;
  fo.min_size = 4;
  fo.max_size = 16;
  fo.propositions = {"a", "b", "c"};
  // More n-ary and binary temporal nodes than randltl's defaults, so that the merging rules
  // find material in small samples too.
  fo.weights.And = fo.weights.Or = fo.weights.U = fo.weights.R = fo.weights.W = fo.weights.M = 3;
  std::vector<formula> props{formula::ap("a"), formula::ap("b"), formula::ap("c")};
  // Scaled-down runs keep enough formulas for every rule to fire, with fewer lassos each.
  const std::size_t n_formulas = std::max<std::size_t>(1500, test::scaled(3000));
  const std::size_t n_words = std::max<std::size_t>(4, test::scaled(12));
  std::vector<std::pair<const char*, simplify_options>> configs;
  for (const auto& r : rules) configs.emplace_back(r.name, only(r.flag));
  configs.emplace_back("all", simplify_options{});
  simplify_options all_nnf;
  all_nnf.nnf = true;
  configs.emplace_back("all+nnf", all_nnf);
  for (const auto& [name, opts] : configs) {
    random_formula_generator gen(fo);
    random_lasso_generator words(
        {.seed = 11, .max_prefix = 3, .min_cycle = 1, .max_cycle = 4, .propositions = props});
    random_formula_options so = fo;
    so.min_size = 1;
    so.max_size = 6;
    random_formula_generator sub(so);
    std::size_t fired = 0;
    for (std::size_t i = 0; i < n_formulas; ++i) {
      // Every other formula has the shape of some rule's left-hand side, with random operands.
      const formula phi = i % 2 == 0 ? gen.next() : rule_shaped(i / 2, sub);
      const formula psi = simplify(phi, opts);
      if (psi != phi)
        ++fired;
      if (opts.nnf) {
        ASSERT_TRUE(psi.is_nnf()) << name << ": " << to_infix(psi);
      }
      for (std::size_t k = 0; k < n_words; ++k) {
        const lasso w = words.next();
        ASSERT_EQ(holds(phi, w), holds(psi, w))
            << "rule " << name << ": " << to_infix(phi) << " => " << to_infix(psi) << " on "
            << to_string(w);
      }
    }
    EXPECT_GT(fired, 0u) << "rule " << name << " never fired";
  }
}

TEST(Nnf, SoundOnRandomLassos) {
  random_formula_options fo;
  fo.seed = 77;
  fo.propositions = {"a", "b"};
  random_formula_generator gen(fo);
  random_lasso_generator words({.seed = 3, .propositions = {formula::ap("a"), formula::ap("b")}});
  for (std::size_t i = 0; i < test::scaled(5000); ++i) {
    const formula phi = gen.next();
    const formula psi = to_nnf(phi);
    ASSERT_TRUE(psi.is_nnf()) << to_infix(psi);
    const lasso w = words.next();
    ASSERT_EQ(holds(phi, w), holds(psi, w)) << to_infix(phi) << " on " << to_string(w);
  }
}

// Two laws that look right but are not (they appear in some notes). The oracle must find a
// counterexample quickly, or it could not catch a wrong simplification rule either.
TEST(Simplify, EvaluatorRefutesWrongUntilLaws) {
  const std::pair<const char*, const char*> wrong[] = {
      {"(a U c) | (b U c)", "(a | b) U c"},
      {"(a U b) & (a U c)", "a U (b & c)"},
      {"(a R c) & (b R c)", "(a & b) R c"},
      {"F(a & b)", "Fa & Fb"},
  };
  random_lasso_generator words(
      {.seed = 1, .propositions = {formula::ap("a"), formula::ap("b"), formula::ap("c")}});
  for (const auto& [x, y] : wrong) {
    bool refuted = false;
    for (int k = 0; k < 2000 && !refuted; ++k) {
      const lasso w = words.next();
      refuted = holds(f(x), w) != holds(f(y), w);
    }
    EXPECT_TRUE(refuted) << x << " vs " << y;
  }
}

}  // namespace
}  // namespace lang2ltl::ltl
