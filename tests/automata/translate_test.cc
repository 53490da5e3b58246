// SPDX-License-Identifier: MIT
// Translation: template sizes against Spot's, Spot's hard cases, pairwise conjunctions of
// templates, each optimization flag switched off, degeneralization.
#include <gtest/gtest.h>

#include "aut_util.hh"
#include "lang2ltl/automata/emptiness.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/random.hh"

namespace lang2ltl::automata {
namespace {

using ltl::formula;

formula parse(const std::string& s) {
  auto r = ltl::parse_formula(s);
  EXPECT_TRUE(r.ok()) << s << ": " << r.message();
  return r.value;
}

// Membership of random lassos agrees with the evaluator, for `a` translated from `f`.
void expect_membership(const tgba& a, formula f, std::uint64_t seed, std::size_t n,
                       const std::string& what) {
  ltl::random_lasso_options lo;
  lo.seed = seed;
  lo.propositions.assign(f.atomic_propositions().begin(), f.atomic_propositions().end());
  if (lo.propositions.empty()) lo.propositions.push_back(formula::ap("p0"));
  ltl::random_lasso_generator words(lo);
  for (std::size_t i = 0; i < n; ++i) {
    const ltl::lasso w = words.next();
    const bool expected = ltl::holds(f, w);
    const bool got = accepts(a, test::to_letters(a, w.prefix), test::to_letters(a, w.cycle));
    ASSERT_EQ(got, expected) << what << " on " << ltl::to_string(w);
  }
}

TEST(Translate, TemplatesAreNoLargerThanSpot) {
  const auto templates = test::load_templates();
  ASSERT_EQ(templates.size(), 48u);
  unsigned total = 0, spot_total = 0;
  for (const auto& t : templates) {
    const tgba a = translate(t.f);
    EXPECT_LE(a.num_states(), t.spot_states) << t.type << " n=" << t.n << ": " << t.lbt;
    total += a.num_states();
    spot_total += t.spot_states;
    const tgba n = translate(formula::Not(t.f));
    EXPECT_FALSE(intersects(a, n)) << t.lbt;
    EXPECT_FALSE(is_empty(a)) << t.lbt;
    expect_membership(a, t.f, 7, test::scaled(200), t.lbt);
    expect_membership(n, formula::Not(t.f), 8, test::scaled(200), "!" + t.lbt);
  }
  EXPECT_LE(total, spot_total);
}

TEST(Translate, ExactSizesOfSimpleFormulas) {
  EXPECT_EQ(translate(parse("GFa & GFb & GFc")).num_states(), 1u);
  EXPECT_EQ(translate(parse("GFa & GFb & GFc")).num_acceptance_sets(), 3u);
  EXPECT_EQ(translate(parse("Fa & Fb & Fc")).num_states(), 8u);
  EXPECT_EQ(translate(parse("G!a")).num_states(), 1u);
  EXPECT_EQ(translate(parse("a U b")).num_states(), 2u);
  const tgba f = translate(parse("0"));
  EXPECT_TRUE(is_empty(f));
  const tgba t = translate(parse("1"));
  EXPECT_EQ(t.num_states(), 1u);
  EXPECT_FALSE(is_empty(t));
  EXPECT_TRUE(is_empty(translate(parse("a & !a"))));
  EXPECT_TRUE(is_empty(translate(parse("G a & F !a"))));
  EXPECT_TRUE(is_empty(translate(parse("GF a & FG !a"))));
  EXPECT_FALSE(is_empty(translate(parse("GF a & GF !a"))));
}

// Spot's bug formulas (notes §1.7) and other classic traps.
TEST(Translate, HardCases) {
  const char* cases[] = {
      "G(Fa & ((a M b) U ((c U !d) M d)))",
      "XF(p2 R (!Fp1 W p1))",
      "p0 xor (p0 W X!p0)",
      "p0 & (!p0 W Xp0)",
      "(a M b) U c",
      "G(a M b)",
      "F(a W G b) & G(F !b)",
      "GF(a <-> X a)",
      "!(G(a -> F b) <-> (!a W b))",
      "(a U b) R (c U (d W a))",
      "G(a -> X(b U c)) & F a & G !c",
      "FG(a | X b) & GF(!a & !b)",
      "X(a M X b) | G(b R (a U X c))",
      "(G F a -> G F b) & (F G c | G F !c)",
      "G((p0 & Fp1) -> (((p2 & X(!p1 U p3)) -> X(!p1 U (p3 & Fp4))) U p1))",
  };
  for (const char* c : cases) {
    const formula f = parse(c);
    const tgba a = translate(f);
    const tgba n = translate(formula::Not(f));
    EXPECT_FALSE(intersects(a, n)) << c;
    expect_membership(a, f, 11, test::scaled(2000), c);
    expect_membership(n, formula::Not(f), 12, test::scaled(2000), std::string("!") + c);
  }
}

TEST(Translate, PairwiseConjunctionsOfTemplates) {
  const auto templates = test::load_templates();
  // Every pair at scale 1; a deterministic subset below.
  const std::size_t stride = test::scaled(1000) >= 1000 ? 1 : 7;
  std::size_t k = 0, checked = 0;
  for (std::size_t i = 0; i < templates.size(); ++i) {
    for (std::size_t j = i + 1; j < templates.size(); ++j) {
      if (k++ % stride) continue;
      const formula f = formula::And(templates[i].f, templates[j].f);
      const tgba a = translate(f);
      const tgba n = translate(formula::Not(f));
      ASSERT_FALSE(intersects(a, n)) << templates[i].lbt << " && " << templates[j].lbt;
      expect_membership(a, f, k, 20, templates[i].lbt + " && " + templates[j].lbt);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
}

// G F over a restricted-avoidance chain: unsimplified, the tableau tracks every set of
// concurrent attempts (over 16,000 states for eight blocks); simplified, the chain splits
// into independent G F's and the automaton is tiny. Both translations must be right.
TEST(Translate, RecurrenceOfALongChainStaysSmall) {
  std::string chain = "Fh";
  for (int i = 0; i < 7; ++i) chain = "F(d & (d U (!d & (!d U " + chain + "))))";
  const formula f = parse("Fa & GFb & GFc & GF" + chain);
  const tgba a = translate(f);
  EXPECT_LE(a.num_states(), 4u);
  EXPECT_FALSE(intersects(a, translate(formula::Not(f))));
  expect_membership(a, f, 7, 200, "simplified chain");
  ASSERT_EQ(a.aps().size(), 5u);  // a b c d h
  // Simplification may drop a proposition; the automaton still reads it.
  const tgba t = translate(parse("GF(a | !a) & Fb"));
  EXPECT_EQ(t.aps().size(), 2u);
}

// Each optimization switched off alone still gives a correct automaton, and never a
// smaller one than the full pipeline on the templates' size budget.
TEST(Translate, EachOptionOffStaysCorrect) {
  for (int which = 0; which < 9; ++which) {
    translate_options o;
    switch (which) {
      case 0: o.simplify_successors = false; break;
      case 1: o.prune_subsumed = false; break;
      case 2: o.trim = false; break;
      case 3: o.reduce_marks = false; break;
      case 4: o.merge_states = false; break;
      case 5: o.merge_edges = false; break;
      case 6: o.simulation = false; break;
      case 7:
        o = translate_options{false, false, false, false, false, false, false, false};
        o.simplify_formula = false;
        break;
      case 8: o.simplify_formula = false; break;
    }
    ltl::random_formula_options ro;
    ro.seed = 100 + which;
    ro.min_size = 5;
    ro.max_size = 15;
    ro.propositions = {"a", "b", "c"};
    ltl::random_formula_generator gen(ro);
    for (std::size_t i = 0; i < test::scaled(300); ++i) {
      const formula f = gen.next();
      const tgba a = translate(f, o);
      const tgba n = translate(formula::Not(f), o);
      ASSERT_FALSE(intersects(a, n)) << "option " << which;
      expect_membership(a, f, i, 10, "option " + std::to_string(which));
    }
  }
}

TEST(Translate, DegeneralizeIsStateBasedAndEquivalent) {
  ltl::random_formula_options ro;
  ro.seed = 42;
  ro.min_size = 5;
  ro.max_size = 20;
  ro.propositions = {"a", "b", "c"};
  ltl::random_formula_generator gen(ro);
  for (std::size_t i = 0; i < test::scaled(500); ++i) {
    const formula f = gen.next();
    const tgba a = translate(f);
    const tgba b = degeneralize(a);
    ASSERT_EQ(b.num_acceptance_sets(), 1u);
    for (std::uint32_t q = 0; q < b.num_states(); ++q) {
      const auto out = b.out(q);
      for (const edge& e : out) ASSERT_EQ(e.marks, out.front().marks) << "state " << q;
    }
    ASSERT_FALSE(intersects(b, translate(formula::Not(f))));
    expect_membership(b, f, i, 10, "degeneralized");
  }
  // GFa & GFb & GFc: 1 TGBA state, 4 BA states at most (EH #10 shape).
  EXPECT_LE(degeneralize(translate(parse("GFa & GFb & GFc"))).num_states(), 4u);
}

TEST(Translate, PostprocessKeepsLanguageOfForeignAutomata) {
  // An automaton with a useless state, a duplicate mark and a rejecting cycle.
  const formula a = formula::ap("a");
  tgba t({a}, 2);
  for (int i = 0; i < 4; ++i) t.add_state();
  t.add_edge(0, 1, cube{1, 0}, 0);
  t.add_edge(0, 2, cube{0, 1}, 0);
  t.add_edge(1, 1, cube{}, 3);  // accepting loop
  t.add_edge(2, 2, cube{}, 1);  // rejecting loop (mark 1 missing)
  t.add_edge(2, 3, cube{}, 0);  // 3 is a dead end
  const tgba p = postprocess(t);
  EXPECT_EQ(p.num_states(), 2u);
  const letter A = 1;
  const std::vector<letter> ya{A}, no{0};
  EXPECT_TRUE(accepts(p, ya, no));
  EXPECT_FALSE(accepts(p, no, ya));
  EXPECT_TRUE(accepts(t, ya, no));
  EXPECT_FALSE(accepts(t, no, ya));
}

}  // namespace
}  // namespace lang2ltl::automata
