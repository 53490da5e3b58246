// SPDX-License-Identifier: MIT
// Sanity of the cached syntactic classes: a table of known cases, then semantic checks on
// random formulas and lassos: a syntactic guarantee formula that holds keeps holding when the
// word is cut after a long enough prefix and continued arbitrarily (a good prefix exists);
// dually a violated safety formula stays violated (a bad prefix exists); a formula without X
// does not notice stuttering.
#include <gtest/gtest.h>

#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"
#include "ltl/test_util.hh"

namespace lang2ltl::ltl {
namespace {

formula f(const char* text) {
  auto r = parse_formula(text);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message();
  return r.value;
}

struct row {
  const char* text;
  bool safety, guarantee, no_x, boolean, nnf;
};

TEST(Classes, KnownCases) {
  const row rows[] = {
      {"a & !b", true, true, true, true, true},
      {"a -> b", true, true, true, true, false},
      {"Fa", false, true, true, false, true},
      {"Ga", true, false, true, false, true},
      {"Xa", true, true, false, false, true},
      {"a U b", false, true, true, false, true},
      {"a W b", true, false, true, false, true},
      {"a R b", true, false, true, false, true},
      {"a M b", false, true, true, false, true},
      {"GFa", false, false, true, false, true},
      {"!Fa", true, false, true, false, false},
      {"!Ga", false, true, true, false, false},
      {"Fa -> Gb", true, false, true, false, false},
      {"Ga -> Fb", false, true, true, false, false},
      {"G(a -> Xb)", true, false, false, false, false},
      {"& U ! b a F b", false, true, true, false, true},  // ordered visit
      {"& G ! a G ! b", true, false, true, false, true},  // global avoidance
      {"G i a F b", false, false, true, false, false},    // delayed reaction
      {"G e a X b", true, false, false, false, false},    // bound delay
  };
  for (const auto& r : rows) {
    const formula x = f(r.text);
    EXPECT_EQ(x.is_syntactic_safety(), r.safety) << r.text;
    EXPECT_EQ(x.is_syntactic_guarantee(), r.guarantee) << r.text;
    EXPECT_EQ(x.is_syntactic_stutter_invariant(), r.no_x) << r.text;
    EXPECT_EQ(x.is_boolean(), r.boolean) << r.text;
    EXPECT_EQ(x.is_nnf(), r.nnf) << r.text;
  }
  EXPECT_EQ(f("& F a F b").atomic_propositions().size(), 2u);
  EXPECT_EQ(f("a U (b U c)").length(), 5u);
  EXPECT_EQ(f("a & b & c").length(), 5u);
  EXPECT_EQ(f("a U (b U c)").depth(), 3u);
}

std::vector<valuation> unroll(const lasso& w, std::size_t len) {
  std::vector<valuation> out;
  for (std::size_t i = 0; i < len; ++i) {
    out.push_back(i < w.prefix.size() ? w.prefix[i]
                                      : w.cycle[(i - w.prefix.size()) % w.cycle.size()]);
  }
  return out;
}

lasso stutter(const lasso& w, std::size_t seed) {
  // Repeat some letters; the cycle keeps its letters in order.
  lasso r;
  std::size_t k = seed;
  for (const auto& v : w.prefix) {
    r.prefix.push_back(v);
    if ((k++ % 3) == 0)
      r.prefix.push_back(v);
  }
  for (const auto& v : w.cycle) {
    r.cycle.push_back(v);
    if ((k++ % 2) == 0)
      r.cycle.push_back(v);
  }
  return r;
}

TEST(Classes, SemanticSanityOnRandomLassos) {
  random_formula_options fo;
  fo.seed = 2026;
  fo.min_size = 3;
  fo.max_size = 12;
  fo.propositions = {"a", "b"};
  random_formula_generator gen(fo);
  const std::vector<formula> props{formula::ap("a"), formula::ap("b")};
  random_lasso_generator words({.seed = 8, .max_prefix = 3, .max_cycle = 3, .propositions = props});
  random_lasso_generator tails({.seed = 9, .max_prefix = 3, .max_cycle = 3, .propositions = props});
  std::size_t good = 0, bad = 0, stutters = 0;
  for (std::size_t i = 0; i < test::scaled(20000); ++i) {
    const formula phi = gen.next();
    const lasso w = words.next();
    const bool v = holds(phi, w);
    // Every U/F/M witness of a lasso is met within |prefix|+|cycle| steps, per nesting level.
    const std::size_t cut = (w.prefix.size() + w.cycle.size() + 1) * (phi.depth() + 1);
    lasso cont = tails.next();
    lasso spliced{unroll(w, cut), cont.cycle};
    spliced.prefix.insert(spliced.prefix.end(), cont.prefix.begin(), cont.prefix.end());
    if (phi.is_syntactic_guarantee() && v) {
      ++good;
      ASSERT_TRUE(holds(phi, spliced)) << to_infix(phi) << " on " << to_string(w);
    }
    if (phi.is_syntactic_safety() && !v) {
      ++bad;
      ASSERT_FALSE(holds(phi, spliced)) << to_infix(phi) << " on " << to_string(w);
    }
    if (phi.is_syntactic_stutter_invariant()) {
      ++stutters;
      ASSERT_EQ(v, holds(phi, stutter(w, i))) << to_infix(phi) << " on " << to_string(w);
    }
  }
  EXPECT_GT(good, 100u);
  EXPECT_GT(bad, 100u);
  EXPECT_GT(stutters, 100u);
}

TEST(Classes, EventualAndUniversalAreSemantic) {
  // u·v ⊨ e whenever v ⊨ e; v ⊨ u whenever w ⊨ u for a word w with suffix v.
  random_formula_options fo;
  fo.seed = 31;
  fo.propositions = {"a", "b"};
  random_formula_generator gen(fo);
  const std::vector<formula> props{formula::ap("a"), formula::ap("b")};
  random_lasso_generator words({.seed = 4, .propositions = props});
  std::size_t ev = 0, un = 0;
  for (std::size_t i = 0; i < test::scaled(20000); ++i) {
    const formula phi = gen.next();
    const lasso w = words.next();
    if (w.prefix.empty())
      continue;
    const lasso suffix{{w.prefix.begin() + 1, w.prefix.end()}, w.cycle};
    if (phi.is_eventual() && holds(phi, suffix)) {
      ++ev;
      ASSERT_TRUE(holds(phi, w)) << to_infix(phi) << " on " << to_string(w);
    }
    if (phi.is_universal() && holds(phi, w)) {
      ++un;
      ASSERT_TRUE(holds(phi, suffix)) << to_infix(phi) << " on " << to_string(w);
    }
  }
  EXPECT_GT(ev, 50u);
  EXPECT_GT(un, 50u);
}

}  // namespace
}  // namespace lang2ltl::ltl
