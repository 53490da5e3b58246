// SPDX-License-Identifier: MIT
// The differential core: >= 10,000 seeded random formulas (sizes 5-25, 1-5 propositions,
// scaled by L2L_TEST_SCALE). Automaton membership equals the lasso evaluator; L(f) and
// L(!f) are disjoint; the simplifier preserves equivalence; equivalence verdicts agree with
// the evaluator.
#include <gtest/gtest.h>

#include "aut_util.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/automata/emptiness.hh"
#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"
#include "lang2ltl/ltl/simplify.hh"

namespace lang2ltl::automata {
namespace {

using ltl::formula;

std::vector<std::string> props(unsigned n) {
  std::vector<std::string> v;
  for (unsigned i = 0; i < n; ++i) v.push_back("p" + std::to_string(i));
  return v;
}

// Checks that `w` really distinguishes f and g, as difference() claims.
void expect_distinguishes(formula f, formula g, const counterexample& w) {
  const bool in_f = ltl::holds(f, w.prefix, w.cycle);
  const bool in_g = ltl::holds(g, w.prefix, w.cycle);
  EXPECT_NE(in_f, in_g) << ltl::to_infix(f) << " vs " << ltl::to_infix(g);
  EXPECT_EQ(in_f, w.in_first);
}

TEST(Random, MembershipAndComplementOn10000Formulas) {
  const std::size_t total = test::scaled(10000);
  std::size_t done = 0, nonempty = 0, universal = 0;
  for (unsigned np = 1; np <= 5; ++np) {
    ltl::random_formula_options ro;
    ro.seed = 1000 + np;
    ro.min_size = 5;
    ro.max_size = 25;
    ro.propositions = props(np);
    ltl::random_formula_generator gen(ro);
    ltl::random_lasso_options lo;
    lo.seed = 2000 + np;
    for (const auto& p : ro.propositions) lo.propositions.push_back(formula::ap(p));
    ltl::random_lasso_generator words(lo);
    for (std::size_t i = 0; i < total / 5; ++i, ++done) {
      const formula f = gen.next();
      const formula nf = formula::Not(f);
      const tgba a = translate(f);
      const tgba n = translate(nf);
      ASSERT_FALSE(intersects(a, n)) << "L(f) & L(!f) non-empty for " << ltl::to_infix(f);
      nonempty += !is_empty(a);
      universal += is_empty(n);
      for (int k = 0; k < 6; ++k) {
        const ltl::lasso w = words.next();
        const bool expected = ltl::holds(f, w);
        ASSERT_EQ(accepts(a, test::to_letters(a, w.prefix), test::to_letters(a, w.cycle)),
                  expected)
            << ltl::to_infix(f) << " on " << ltl::to_string(w);
        ASSERT_EQ(accepts(n, test::to_letters(n, w.prefix), test::to_letters(n, w.cycle)),
                  !expected)
            << "!(" << ltl::to_infix(f) << ") on " << ltl::to_string(w);
      }
      // A witness of a non-empty automaton is a model of the formula.
      if (auto run = find_accepting_run(a)) {
        std::vector<ltl::valuation> pre(run->prefix.size()), cyc(run->cycle.size());
        for (std::size_t j = 0; j < run->prefix.size(); ++j) {
          for (std::size_t b = 0; b < a.aps().size(); ++b) {
            if (run->prefix[j] >> b & 1) pre[j].push_back(a.aps()[b]);
          }
        }
        for (std::size_t j = 0; j < run->cycle.size(); ++j) {
          for (std::size_t b = 0; b < a.aps().size(); ++b) {
            if (run->cycle[j] >> b & 1) cyc[j].push_back(a.aps()[b]);
          }
        }
        ASSERT_TRUE(ltl::holds(f, pre, cyc)) << "witness of " << ltl::to_infix(f);
      }
    }
  }
  EXPECT_GE(done, total - 5);
  // The generator must produce a mix (or the checks above prove little).
  EXPECT_GT(nonempty, done / 4);
  EXPECT_LT(universal, done / 2);
}

TEST(Random, SimplifierPreservesEquivalence) {
  language_checker lc;
  ltl::random_formula_options ro;
  ro.seed = 77;
  ro.min_size = 5;
  ro.max_size = 25;
  ro.propositions = props(3);
  ltl::random_formula_generator gen(ro);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < test::scaled(2000); ++i) {
    const formula f = gen.next();
    const formula s = ltl::simplify(f);
    const formula n = ltl::to_nnf(f);
    changed += s != f;
    auto d = lc.difference(f, s);
    EXPECT_FALSE(d.has_value()) << ltl::to_infix(f) << " simplified to " << ltl::to_infix(s);
    if (d) expect_distinguishes(f, s, *d);
    EXPECT_TRUE(lc.are_equivalent(f, n)) << ltl::to_infix(f);
  }
  EXPECT_GT(changed, 10u);
}

// Random pairs over the same propositions: most are not equivalent. Every verdict is checked
// against the evaluator: counterexamples must distinguish; "equivalent" must survive many
// random lassos; the product-only checker (no lasso filter) must give the same verdict.
TEST(Random, EquivalenceVerdictsAgreeWithEvaluator) {
  language_checker lc;
  checker_options no_filter;
  no_filter.random_lassos = 0;
  language_checker lc_products(no_filter);
  // A first round so small that most formulas miss it: both rounds and every mix of them run.
  checker_options tiny_first_round = no_filter;
  tiny_first_round.first_round_states = 3;
  language_checker lc_rounds(tiny_first_round);
  ltl::random_formula_options ro;
  ro.seed = 99;
  ro.min_size = 3;
  ro.max_size = 10;
  ro.propositions = props(2);
  ltl::random_formula_generator gen(ro);
  ltl::random_lasso_options lo;
  lo.seed = 5;
  lo.propositions = {formula::ap("p0"), formula::ap("p1")};
  ltl::random_lasso_generator words(lo);
  std::size_t equivalent = 0, different = 0;
  for (std::size_t i = 0; i < test::scaled(3000); ++i) {
    const formula f = gen.next();
    // Mix unrelated pairs with pairs that are often equivalent (f vs. a rewriting of f).
    const formula g = (i % 3 == 0) ? ltl::to_nnf(formula::Not(formula::Not(f)))
                      : (i % 3 == 1) ? gen.next()
                                     : ltl::simplify(formula::Or(f, formula::And(f, gen.next())));
    const auto d = lc.difference(f, g);
    const auto d2 = lc_products.difference(f, g);
    ASSERT_EQ(d.has_value(), d2.has_value()) << ltl::to_infix(f) << " vs " << ltl::to_infix(g);
    const auto d3 = lc_rounds.difference(f, g);
    ASSERT_EQ(d.has_value(), d3.has_value()) << ltl::to_infix(f) << " vs " << ltl::to_infix(g);
    if (d3) expect_distinguishes(f, g, *d3);
    ASSERT_EQ(lc.are_equivalent(f, g), !d.has_value());
    if (d) {
      ++different;
      expect_distinguishes(f, g, *d);
      expect_distinguishes(f, g, *d2);
      EXPECT_EQ(lc.implies(f, g) && lc.implies(g, f), false);
    } else {
      ++equivalent;
      for (int k = 0; k < 20; ++k) {
        const ltl::lasso w = words.next();
        ASSERT_EQ(ltl::holds(f, w), ltl::holds(g, w))
            << ltl::to_infix(f) << " vs " << ltl::to_infix(g) << " on " << ltl::to_string(w);
      }
    }
    // Satisfiability agrees with a witness.
    if (lc.is_satisfiable(f)) {
      const auto w = lc.difference(f, formula::ff());
      ASSERT_TRUE(w.has_value());
      ASSERT_TRUE(ltl::holds(f, w->prefix, w->cycle));
    } else {
      ASSERT_TRUE(lc.are_equivalent(f, formula::ff()));
    }
  }
  // Both kinds must be well represented: about 1 in 30 pairs each at least.
  EXPECT_GT(equivalent, test::scaled(100));
  EXPECT_GT(different, test::scaled(100));
}

// A pair the model output of the type-holdout evaluation gave: unsimplified, the first
// formula's tableau has tens of thousands of states (concurrent attempts at a long
// restricted-avoidance chain under G F), the other three automata are small and already show
// a difference. The checker must find it without the large translation, which here exceeds
// the state limit. (Simplification, off here, makes this formula small; others stay large.)
TEST(Checker, SmallAutomataDecideBeforeALargeTableauIsBuilt) {
  const auto chain = [](int n) {  // F(d & (d U (!d & (!d U F(...)))))), n blocks of d
    std::string s = "Fh";
    for (int i = 0; i < n; ++i) s = "F(d & (d U (!d & (!d U " + s + "))))";
    return s;
  };
  const formula f = ltl::parse_formula("Fa & GFb & GFc & GF" + chain(7)).value;
  const formula g = ltl::parse_formula("F(b & F(a & F(c & F(d & Fh))))").value;
  checker_options o;
  o.random_lassos = 0;  // the product must find the difference, not a lucky lasso
  o.translation.max_states = 2048;
  o.translation.simplify_formula = false;
  EXPECT_THROW(translate(f, o.translation), error);
  language_checker lc(o);
  const auto d = lc.difference(f, g);
  ASSERT_TRUE(d.has_value());
  expect_distinguishes(f, g, *d);
  // When the large automaton is needed (both sides hold the chain), the limit is reported.
  EXPECT_THROW(lc.difference(f, formula::And(f, formula::X(formula::F(formula::ap("a"))))), error);
}

}  // namespace
}  // namespace lang2ltl::automata
