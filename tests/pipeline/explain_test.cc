// SPDX-License-Identifier: MIT
// The read-back: golden texts for every catalogue pattern at n = 1..3, compositions of
// patterns, compositional renderings of non-pattern formulas, and robustness on random formulas.
#include "lang2ltl/pipeline/explain.hh"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/ltl/random.hh"

namespace {

using lang2ltl::ltl::formula;
namespace ltl = lang2ltl::ltl;
namespace pl = lang2ltl::pipeline;

std::string landmark(formula p) {
  static const std::map<std::string, std::string> names{
      {"a", "desk A"}, {"b", "kitchen counter"}, {"c", "bookshelf"}};
  auto it = names.find(p.ap_name());
  return it == names.end() ? std::string() : it->second;
}

formula parse(const std::string& text) {
  auto r = ltl::parse_formula(text);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message();
  return r.value;
}

struct golden {
  const char* pattern;
  int n;
  const char* text;
};

// Every (pattern, n) of catalogue(3, true), in catalogue order.
const golden goldens[] = {
    {"visit", 1, "visit desk A"},
    {"visit", 2, "visit desk A and the kitchen counter in any order"},
    {"visit", 3, "visit desk A, the kitchen counter and the bookshelf in any order"},
    {"sequenced_visit", 2, "visit desk A, then the kitchen counter"},
    {"sequenced_visit", 3, "visit desk A, then the kitchen counter, then the bookshelf"},
    {"ordered_visit", 2,
     "visit desk A and the kitchen counter in this order, never visiting the kitchen counter "
     "before desk A"},
    {"ordered_visit", 3,
     "visit desk A, the kitchen counter and the bookshelf in this order, never visiting the "
     "kitchen counter before desk A or the bookshelf before the kitchen counter"},
    {"strictly_ordered_visit", 2,
     "visit desk A and the kitchen counter in this order (desk A before the kitchen counter), "
     "visiting desk A only once before moving on to the next"},
    {"strictly_ordered_visit", 3,
     "visit desk A, the kitchen counter and the bookshelf in this order (desk A before the kitchen "
     "counter, the kitchen counter before the bookshelf), visiting desk A and the kitchen counter "
     "only once each before moving on to the next"},
    {"patrolling", 1, "visit desk A infinitely often"},
    {"patrolling", 2, "visit desk A and the kitchen counter infinitely often"},
    {"patrolling", 3, "visit desk A, the kitchen counter and the bookshelf infinitely often"},
    {"past_avoidance", 2, "avoid desk A until you reach the kitchen counter"},
    {"future_avoidance", 2,
     "once you have visited desk A, never go to the kitchen counter after that"},
    {"global_avoidance", 1, "never go to desk A"},
    {"global_avoidance", 2, "never go to desk A or the kitchen counter"},
    {"global_avoidance", 3, "never go to desk A, the kitchen counter or the bookshelf"},
    {"upper_restricted_avoidance", 1, "visit desk A at most once"},
    {"upper_restricted_avoidance", 2, "visit desk A at most twice"},
    {"upper_restricted_avoidance", 3, "visit desk A at most three times"},
    {"lower_restricted_avoidance", 1, "visit desk A"},
    {"lower_restricted_avoidance", 2, "visit desk A at least twice"},
    {"lower_restricted_avoidance", 3, "visit desk A at least three times"},
    {"exact_restricted_avoidance", 1, "visit desk A exactly once"},
    {"exact_restricted_avoidance", 2, "visit desk A exactly twice"},
    {"exact_restricted_avoidance", 3, "visit desk A exactly three times"},
    {"delayed_reaction", 2, "whenever you visit desk A, visit the kitchen counter afterwards"},
    {"prompt_reaction", 2, "whenever you visit desk A, go to the kitchen counter right after"},
    {"bound_delay", 2,
     "go to the kitchen counter right after each visit to desk A, and only right after desk A"},
    {"wait", 2, "stay at desk A until you reach the kitchen counter"},
    {"fair_visit", 2,
     "visit desk A and the kitchen counter, and after each visit to one of them do not return to "
     "it before visiting the next one in the cycle desk A, the kitchen counter, desk A"},
    {"fair_visit", 3,
     "visit desk A, the kitchen counter and the bookshelf, and after each visit to one of them do "
     "not return to it before visiting the next one in the cycle desk A, the kitchen counter, the "
     "bookshelf, desk A"},
    {"sequenced_patrolling", 2, "forever, repeatedly visit desk A, then the kitchen counter"},
    {"sequenced_patrolling", 3,
     "forever, repeatedly visit desk A, then the kitchen counter, then the bookshelf"},
    {"ordered_patrolling", 2,
     "patrol desk A and the kitchen counter in this order forever (desk A before the kitchen "
     "counter), and after each visit to one of them do not return to it before visiting the one "
     "before it in the cycle desk A, the kitchen counter, desk A"},
    {"ordered_patrolling", 3,
     "patrol desk A, the kitchen counter and the bookshelf in this order forever (desk A before "
     "the kitchen counter, the kitchen counter before the bookshelf), and after each visit to one "
     "of them do not return to it before visiting the one before it in the cycle desk A, the "
     "kitchen counter, the bookshelf, desk A"},
    {"strictly_ordered_patrolling", 2,
     "patrol desk A and the kitchen counter in this order forever (desk A before the kitchen "
     "counter), and after each visit to one of them do not return to it before visiting the one "
     "before it in the cycle desk A, the kitchen counter, desk A"},
    {"strictly_ordered_patrolling", 3,
     "patrol desk A, the kitchen counter and the bookshelf strictly in this order forever (desk A "
     "before the kitchen counter, the kitchen counter before the bookshelf), after each visit to "
     "one of them do not return to it before visiting the one before it in the cycle desk A, the "
     "kitchen counter, the bookshelf, desk A, and after each visit to desk A or the kitchen "
     "counter do not return to it before visiting the next one in the list"},
    {"fair_patrolling", 2,
     "visit desk A and the kitchen counter infinitely often, and after each visit to one of them "
     "do not return to it before visiting the next one in the cycle desk A, the kitchen counter, "
     "desk A"},
    {"fair_patrolling", 3,
     "visit desk A, the kitchen counter and the bookshelf infinitely often, and after each visit "
     "to one of them do not return to it before visiting the next one in the cycle desk A, the "
     "kitchen counter, the bookshelf, desk A"},
    {"instantaneous_reaction", 2, "whenever you are at desk A, be at the kitchen counter as well"},
    {"bound_reaction", 2, "be at desk A exactly when you are at the kitchen counter"},
};

TEST(Explain, EveryPatternHasItsGoldenReadBack) {
  const auto entries = ltl::catalogue(3, true);
  ASSERT_EQ(entries.size(), std::size(goldens));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    ASSERT_EQ(ltl::pattern_name(e.p), goldens[i].pattern);
    ASSERT_EQ(e.n, goldens[i].n);
    EXPECT_EQ(pl::explain(e.formula.f, landmark), goldens[i].text)
        << ltl::pattern_name(e.p) << " n=" << e.n << ": " << e.formula.lbt;
  }
}

TEST(Explain, InequivalentTemplatesReadDifferently) {
  // The 48 dataset templates at n <= 5 are 47 distinct formulas (lower restricted avoidance
  // with n = 1 is visit); a faithful read-back must tell every pair apart.
  std::map<formula, std::string> by_formula;
  std::set<std::string> texts;
  for (const auto& e : ltl::catalogue(5, true)) {
    const std::string text = pl::explain(e.formula.f, landmark);
    EXPECT_FALSE(text.empty());
    auto [it, fresh] = by_formula.emplace(e.formula.f, text);
    if (fresh) {
      EXPECT_TRUE(texts.insert(text).second) << "duplicate read-back: " << text;
    }
  }
  EXPECT_GE(texts.size(), 47u);
}

TEST(Explain, CountsAreWordsUpToTwelve) {
  EXPECT_EQ(pl::count_phrase(1), "once");
  EXPECT_EQ(pl::count_phrase(2), "twice");
  EXPECT_EQ(pl::count_phrase(3), "three times");
  EXPECT_EQ(pl::count_phrase(12), "twelve times");
  EXPECT_EQ(pl::count_phrase(13), "13 times");
  const std::vector<std::string> a{"a"};
  EXPECT_EQ(
      pl::explain(ltl::instantiate(ltl::pattern::exact_restricted_avoidance, a, 5).f, landmark),
      "visit desk A exactly five times");
  EXPECT_EQ(
      pl::explain(ltl::instantiate(ltl::pattern::upper_restricted_avoidance, a, 13).f, landmark),
      "visit desk A at most 13 times");
  EXPECT_EQ(pl::explain_instance({ltl::pattern::lower_restricted_avoidance, {parse("a")}, 1}, {}),
            "visit a at least once");
}

TEST(Explain, ManyPropositions) {
  const std::vector<std::string> ps{"a", "b", "c", "d"};
  EXPECT_EQ(
      pl::explain(ltl::instantiate(ltl::pattern::ordered_visit, ps).f, landmark),
      "visit desk A, the kitchen counter, the bookshelf and d in this order, never visiting the "
      "kitchen counter before desk A, the bookshelf before the kitchen counter or d before the "
      "bookshelf");
  EXPECT_EQ(pl::explain(ltl::instantiate(ltl::pattern::sequenced_visit, ps).f, landmark),
            "visit desk A, then the kitchen counter, then the bookshelf, then d");
}

TEST(Explain, ConjunctionsAndDisjunctionsOfPatterns) {
  EXPECT_EQ(pl::explain(parse("F kitchen_counter & G !doorway"), pl::explain_options{}),
            "visit the kitchen counter, and never go to the doorway");
  EXPECT_EQ(pl::explain(parse("& F a G ! b"), landmark),
            "visit desk A, and never go to the kitchen counter");
  EXPECT_EQ(pl::explain(parse("| U ! a b G i a F c"), landmark),
            "whenever you visit desk A, visit the bookshelf afterwards; or alternatively, avoid "
            "desk A until you reach the kitchen counter");
  const std::vector<std::string> a{"a"};
  const formula twice = ltl::instantiate(ltl::pattern::exact_restricted_avoidance, a, 2).f;
  EXPECT_EQ(pl::explain(formula::And(twice, parse("!a U c")), landmark),
            "avoid desk A until you reach the bookshelf, and visit desk A exactly twice");
  // A visit and a bound on the same place are one clause ("visit a , but at most twice").
  const formula at_most_twice = ltl::instantiate(ltl::pattern::upper_restricted_avoidance, a, 2).f;
  EXPECT_EQ(pl::explain(formula::And(parse("F a"), at_most_twice), landmark),
            "visit desk A at least once, but at most twice");
  EXPECT_EQ(pl::explain(formula::And(
                            formula::And(parse("G ! b"), at_most_twice), parse("F a")), landmark),
            "never go to the kitchen counter, and visit desk A at least once, but at most twice");
  const formula at_most_once = ltl::instantiate(ltl::pattern::upper_restricted_avoidance, a, 1).f;
  EXPECT_EQ(pl::explain(formula::And(at_most_once, parse("F a")), landmark),
            "visit desk A exactly once");
  // a bound on another place keeps both clauses
  EXPECT_EQ(pl::explain(formula::And(parse("F c"), at_most_twice), landmark),
            "visit the bookshelf, and visit desk A at most twice");
  // Part recognized, part not: the rest is rendered compositionally.
  EXPECT_EQ(pl::explain(parse("F a | X b"), landmark),
            "visit desk A; or alternatively, at the next step be at the kitchen counter");
}

TEST(Explain, CompositionalRendering) {
  const std::pair<const char*, const char*> cases[] = {
      {"a", "start at desk A"},
      {"!a", "do not start at desk A"},
      {"a & !b", "start both at desk A and not at the kitchen counter"},
      {"a xor b", "start either at desk A or at the kitchen counter but not both"},
      {"true", "no constraint: any walk will do"},
      {"false", "nothing: no walk can satisfy this"},
      {"F G !b", "from some point on, never be at the kitchen counter"},
      {"X !F(a & b)", "at the next step, never be both at desk A and at the kitchen counter"},
      {"G(a | b)", "always be either at desk A or at the kitchen counter"},
      {"a U (b & c)",
       "stay at desk A until you are both at the kitchen counter and at the bookshelf, which "
       "must eventually happen"},
      {"a W b",
       "stay at desk A until you are at the kitchen counter, or forever if that never happens"},
      {"a R b",
       "stay at the kitchen counter up to and including the moment you are at desk A, or "
       "forever if that never happens"},
      {"b M a",
       "stay at desk A up to and including the moment you are at the kitchen counter, which "
       "must eventually happen"},
      {"G(a -> X X b)",
       "at every step, if you are at desk A, then two steps later be at the kitchen counter"},
      {"!(a U b)",
       "do not do this: (stay at desk A until you are at the kitchen counter, which must "
       "eventually happen)"},
      {"a <-> F b",
       "make sure that you are at desk A exactly when (eventually be at the kitchen counter) "
       "holds"},
      {"F a & X b", "visit desk A, and at the next step be at the kitchen counter"},
      {"F((a | b) & F c)",
       "eventually be either at desk A or at the kitchen counter, and after that eventually be "
       "at the bookshelf"},
      {"F(a & ((b & F(!b & F b)) M (!b | G(b | G(!b | G(b | G !b))))))",
       "eventually be at desk A, and after that visit the kitchen counter exactly twice"},
      {"F(a & F(b & (b U (!b & (!b U F b)))))",
       "eventually be at desk A, and after that visit the kitchen counter at least twice"},
      {"F G a", "go to desk A and stay there"},
      {"F(a & F(b & F a))", "visit desk A, then the kitchen counter, then desk A again"},
      {"F(a & F(b & F(c & F b)))",
       "visit desk A, then the kitchen counter, then the bookshelf, then the kitchen counter "
       "again"},
      {"F(a & F G b) & G !c",
       "never go to the bookshelf, and (eventually be at desk A, and after that go to the "
       "kitchen counter and stay there)"},
      {"(a -> F b) & (b -> F c)",
       "(if you are at desk A, then eventually be at the kitchen counter), and (if you are at "
       "the kitchen counter, then eventually be at the bookshelf)"},
      {"(F a U b) U c",
       "at every step, (at every step, (eventually be at desk A), until you are at the kitchen "
       "counter, which must eventually happen), until you are at the bookshelf, which must "
       "eventually happen"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(pl::explain(parse(text), landmark), expected) << text;
  }
}

TEST(Explain, PatternsCanBeSwitchedOff) {
  pl::explain_options o;
  o.name_of = landmark;
  o.use_patterns = false;
  EXPECT_EQ(pl::explain(parse("F a & G !b"), o),
            "eventually be at desk A, and never be at the kitchen counter");
}

TEST(Explain, Names) {
  EXPECT_EQ(pl::explain(parse("F \"Dunkin' Donuts\""), pl::explain_options{}),
            "visit Dunkin' Donuts");
  EXPECT_EQ(pl::explain(parse("F the_bank"), pl::explain_options{}), "visit the bank");
  pl::explain_options o;
  o.articles = false;
  EXPECT_EQ(pl::explain(parse("F kitchen_counter"), o), "visit kitchen counter");
}

TEST(Explain, RandomFormulasNeverThrowNorComeOutEmpty) {
  ltl::random_formula_options ro;
  ro.seed = 5;
  ro.min_size = 1;
  ro.max_size = 25;
  ro.propositions = {"a", "b", "c", "d"};
  ltl::random_formula_generator gen(ro);
  for (int i = 0; i < 500; ++i) {
    const formula f = gen.next();
    std::string text;
    EXPECT_NO_THROW(text = pl::explain(f, landmark));
    EXPECT_FALSE(text.empty());
    EXPECT_EQ(text.find("?"), std::string::npos) << text;
  }
}

}  // namespace
