// SPDX-License-Identifier: MIT
// The lasso evaluator: hand-checked cases for every operator (including the U/R/W/M
// fixpoints on loops), invariance under re-writing the same word, and agreement with a naive
// test-only evaluator that follows the textbook definitions on the unrolled word.
#include "lang2ltl/ltl/evaluate.hh"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"
#include "ltl/test_util.hh"

namespace lang2ltl::ltl {
namespace {

// A letter is written as the string of its one-character propositions: "ab", "".
std::vector<valuation> letters(std::initializer_list<const char*> ls) {
  std::vector<valuation> out;
  for (const char* l : ls) {
    valuation v;
    for (const char* p = l; *p; ++p) v.push_back(formula::ap(std::string(1, *p)));
    out.push_back(v);
  }
  return out;
}

lasso word(std::initializer_list<const char*> prefix, std::initializer_list<const char*> cycle) {
  return {letters(prefix), letters(cycle)};
}

formula f(const char* text) {
  auto r = parse_infix(text);
  EXPECT_TRUE(r.ok()) << text << ": " << r.message();
  return r.value;
}

bool on(const char* text, const lasso& w) {
  return holds(f(text), w);
}

std::vector<bool> at(const char* text, const lasso& w) {
  return holds_at_positions(f(text), w.prefix, w.cycle);
}

TEST(Evaluate, BooleanOperators) {
  const lasso w = word({"a"}, {""});
  EXPECT_TRUE(on("1", w));
  EXPECT_FALSE(on("0", w));
  EXPECT_TRUE(on("a", w));
  EXPECT_FALSE(on("b", w));
  EXPECT_TRUE(on("!b", w));
  EXPECT_FALSE(on("!a", w));
  EXPECT_FALSE(on("a & b", w));
  EXPECT_TRUE(on("a | b", w));
  EXPECT_TRUE(on("a xor b", w));
  EXPECT_TRUE(on("a xor c", w));
  EXPECT_FALSE(on("a xor a", w));
  EXPECT_FALSE(on("a -> b", w));
  EXPECT_TRUE(on("b -> a", w));
  EXPECT_TRUE(on("b -> c", w));
  EXPECT_FALSE(on("a <-> b", w));
  EXPECT_TRUE(on("b <-> c", w));
}

TEST(Evaluate, Next) {
  EXPECT_TRUE(on("Xa", word({"", "a"}, {""})));
  EXPECT_FALSE(on("Xa", word({"a"}, {""})));
  // On the loop the successor of the last position is the loop start.
  EXPECT_EQ(at("Xa", word({}, {"", "a"})), (std::vector<bool>{true, false}));
  EXPECT_EQ(at("Xa", word({"b"}, {"a", ""})), (std::vector<bool>{true, false, true}));
  EXPECT_TRUE(on("XXXa", word({}, {"a"})));
}

TEST(Evaluate, EventuallyAndGlobally) {
  EXPECT_TRUE(on("Fa", word({}, {"", "", "a"})));
  EXPECT_TRUE(on("Fa", word({"a"}, {""})));
  EXPECT_FALSE(on("Fa", word({""}, {""})));
  EXPECT_EQ(at("Fa", word({"a", ""}, {""})), (std::vector<bool>{true, false, false}));
  EXPECT_TRUE(on("Ga", word({"a"}, {"a"})));
  EXPECT_FALSE(on("Ga", word({"a"}, {"a", ""})));
  EXPECT_FALSE(on("Ga", word({""}, {"a"})));
  EXPECT_TRUE(on("GFa", word({}, {"", "a"})));
  EXPECT_FALSE(on("GFa", word({"a", "a"}, {""})));
  EXPECT_TRUE(on("FGa", word({"", ""}, {"a"})));
  EXPECT_FALSE(on("FGa", word({}, {"a", ""})));
  EXPECT_EQ(at("FGa", word({"", "a"}, {"a", "a"})), (std::vector<bool>{true, true, true, true}));
}

TEST(Evaluate, Until) {
  EXPECT_TRUE(on("a U b", word({"a", "a", "b"}, {""})));
  EXPECT_FALSE(on("a U b", word({"a", "", "b"}, {""})));
  EXPECT_TRUE(on("a U b", word({"b"}, {""})));
  // Least fixpoint on a loop: a forever without b does not satisfy a U b.
  EXPECT_FALSE(on("a U b", word({}, {"a"})));
  EXPECT_FALSE(on("a U b", word({"a"}, {"a", "a"})));
  // The witness may be later in the cycle, and the value wraps around the loop.
  EXPECT_EQ(at("a U b", word({}, {"a", "a", "b"})), (std::vector<bool>{true, true, true}));
  EXPECT_EQ(at("a U b", word({}, {"a", "", "b"})), (std::vector<bool>{false, false, true}));
  EXPECT_EQ(at("a U b", word({}, {"b", "a", "a"})), (std::vector<bool>{true, true, true}));
  EXPECT_EQ(at("a U b", word({"a"}, {"", "b", "a"})),
            (std::vector<bool>{false, false, true, false}));
  EXPECT_EQ(at("a U b", word({"a"}, {"a", "b", "a"})), (std::vector<bool>{true, true, true, true}));
}

TEST(Evaluate, WeakUntil) {
  // Greatest fixpoint: a forever satisfies a W b.
  EXPECT_TRUE(on("a W b", word({}, {"a"})));
  EXPECT_TRUE(on("a W b", word({"a", "a"}, {"a", "a"})));
  EXPECT_TRUE(on("a W b", word({"a"}, {"b"})));
  EXPECT_FALSE(on("a W b", word({"a", ""}, {"b"})));
  EXPECT_EQ(at("a W b", word({}, {"a", "", "b"})), (std::vector<bool>{false, false, true}));
}

TEST(Evaluate, Release) {
  // Greatest fixpoint: b forever satisfies a R b.
  EXPECT_TRUE(on("a R b", word({}, {"b"})));
  EXPECT_TRUE(on("a R b", word({"b", "ab"}, {""})));
  EXPECT_FALSE(on("a R b", word({"b", "a"}, {"b"})));
  EXPECT_FALSE(on("a R b", word({""}, {"b"})));
  EXPECT_EQ(at("a R b", word({}, {"b", "b", ""})), (std::vector<bool>{false, false, false}));
  EXPECT_EQ(at("a R b", word({}, {"b", "ab", ""})), (std::vector<bool>{true, true, false}));
}

TEST(Evaluate, StrongRelease) {
  // Least fixpoint: b forever without a does not satisfy a M b.
  EXPECT_FALSE(on("a M b", word({}, {"b"})));
  EXPECT_FALSE(on("a M b", word({"b"}, {"b", "b"})));
  EXPECT_TRUE(on("a M b", word({"b", "ab"}, {""})));
  EXPECT_FALSE(on("a M b", word({"b", "a"}, {"ab"})));
  EXPECT_EQ(at("a M b", word({}, {"b", "ab", "b"})), (std::vector<bool>{true, true, true}));
}

TEST(Evaluate, NestedFixpointsOnLoops) {
  EXPECT_TRUE(on("G(a U b)", word({}, {"a", "b"})));
  EXPECT_FALSE(on("G(a U b)", word({"b"}, {"a"})));
  EXPECT_TRUE(on("G(a W b)", word({"b"}, {"a"})));
  EXPECT_TRUE(on("F(a & Xb)", word({}, {"a", "b"})));
  EXPECT_TRUE(on("F(a & Xb)", word({}, {"a", "a", "b"})));
  EXPECT_FALSE(on("F(a & Xb)", word({}, {"a", "", "b"})));
  EXPECT_TRUE(on("G(a -> F b)", word({}, {"a", "", "", "b"})));
  EXPECT_FALSE(on("G(a -> F b)", word({"b"}, {"a", ""})));
  EXPECT_TRUE(on("(a U b) U c", word({"a", "b", "a", "b"}, {"c"})));
  EXPECT_FALSE(on("(a U b) U c", word({"a", "", "b"}, {"c"})));
  EXPECT_TRUE(on("GF(a & X!a)", word({}, {"a", ""})));
  EXPECT_FALSE(on("GF(a & X!a)", word({}, {"a"})));
  // Dataset patterns: "visit a at least twice" (stutter-invariant counting of a-blocks).
  auto at_least_two = f("F(a & (a U (!a & (!a U Fa))))");
  EXPECT_TRUE(holds(at_least_two, word({"a", "", "a"}, {""})));
  EXPECT_FALSE(holds(at_least_two, word({"a", "a", "a"}, {""})));
  EXPECT_TRUE(holds(at_least_two, word({"", "a"}, {"", "a"})));
}

TEST(Evaluate, Preconditions) {
  const formula a = formula::ap("a");
  std::vector<valuation> none;
  EXPECT_THROW(holds(a, none, none), std::invalid_argument);
  std::vector<valuation> bad{{formula::F(a)}};
  EXPECT_THROW(holds(a, none, bad), std::invalid_argument);
  // Propositions absent from the formula and duplicates are harmless.
  std::vector<valuation> cyc{{a, a, formula::ap("zz")}};
  EXPECT_TRUE(holds(a, none, cyc));
  EXPECT_EQ(to_string(word({"ba"}, {"", "a"})), "{a,b};cycle{{};{a}}");
}

// ---- a naive evaluator: the definitions, on the unrolled word, no fixpoints ---------------

class naive {
 public:
  explicit naive(const lasso& w) : w_(w), n_(w.prefix.size() + w.cycle.size()) {}

  bool eval(formula f, std::size_t i) {
    i = norm(i);
    const auto key = std::make_pair(f.id(), i);
    if (auto it = memo_.find(key); it != memo_.end())
      return it->second;
    const bool r = compute(f, i);
    memo_[key] = r;
    return r;
  }

 private:
  std::size_t norm(std::size_t i) const {
    const std::size_t l = w_.prefix.size();
    return i < n_ ? i : l + (i - l) % w_.cycle.size();
  }

  // Within n steps every position reachable from i has been seen, so witnesses lie in
  // [i, i + n].
  bool until(formula a, formula b, std::size_t i) {
    for (std::size_t j = i; j <= i + n_; ++j) {
      if (eval(b, j))
        return true;
      if (!eval(a, j))
        return false;
    }
    return false;
  }

  bool always(formula a, std::size_t i) {
    for (std::size_t j = i; j <= i + n_; ++j) {
      if (!eval(a, j))
        return false;
    }
    return true;
  }

  bool compute(formula f, std::size_t i) {
    switch (f.kind()) {
      case op::tt:
        return true;
      case op::ff:
        return false;
      case op::ap: {
        const auto& v = i < w_.prefix.size() ? w_.prefix[i] : w_.cycle[i - w_.prefix.size()];
        return std::find(v.begin(), v.end(), f) != v.end();
      }
      case op::Not:
        return !eval(f[0], i);
      case op::And:
        for (auto c : f.children())
          if (!eval(c, i))
            return false;
        return true;
      case op::Or:
        for (auto c : f.children())
          if (eval(c, i))
            return true;
        return false;
      case op::Xor:
        return eval(f[0], i) != eval(f[1], i);
      case op::Equiv:
        return eval(f[0], i) == eval(f[1], i);
      case op::Implies:
        return !eval(f[0], i) || eval(f[1], i);
      case op::X:
        return eval(f[0], i + 1);
      case op::F:
        return until(formula::tt(), f[0], i);
      case op::G:
        return always(f[0], i);
      case op::U:
        return until(f[0], f[1], i);
      case op::W:
        return until(f[0], f[1], i) || always(f[0], i);
      case op::M:
        return until(f[1], formula::And(f[0], f[1]), i);
      case op::R:
        return until(f[1], formula::And(f[0], f[1]), i) || always(f[1], i);
    }
    return false;
  }

  const lasso& w_;
  std::size_t n_;
  std::map<std::pair<std::uint32_t, std::size_t>, bool> memo_;
};

lasso rotate_once(const lasso& w) {
  // p · (c0 c1 .. ck)^ω = (p c0) · (c1 .. ck c0)^ω
  lasso r = w;
  r.prefix.push_back(w.cycle[0]);
  r.cycle.erase(r.cycle.begin());
  r.cycle.push_back(w.cycle[0]);
  return r;
}

lasso double_cycle(const lasso& w) {
  lasso r = w;
  r.cycle.insert(r.cycle.end(), w.cycle.begin(), w.cycle.end());
  return r;
}

TEST(Evaluate, AgreesWithNaiveDefinitionsAndWordRewriting) {
  random_formula_options fo;
  fo.seed = 99;
  fo.min_size = 3;
  fo.max_size = 14;
  fo.propositions = {"a", "b", "c"};
  random_formula_generator gen(fo);
  std::vector<formula> props{formula::ap("a"), formula::ap("b"), formula::ap("c")};
  random_lasso_generator words(
      {.seed = 5, .max_prefix = 3, .min_cycle = 1, .max_cycle = 4, .propositions = props});
  const std::size_t n = test::scaled(20000);
  std::size_t true_count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const formula phi = gen.next();
    const lasso w = words.next();
    const bool v = holds(phi, w);
    true_count += v;
    naive nv(w);
    ASSERT_EQ(v, nv.eval(phi, 0)) << to_infix(phi) << " on " << to_string(w);
    ASSERT_EQ(v, holds(phi, rotate_once(w))) << to_infix(phi) << " on " << to_string(w);
    ASSERT_EQ(v, holds(phi, double_cycle(w))) << to_infix(phi) << " on " << to_string(w);
    ASSERT_NE(v, holds(formula::Not(phi), w));
  }
  // Not a degenerate sample.
  EXPECT_GT(true_count, n / 5);
  EXPECT_LT(true_count, n - n / 5);
}

}  // namespace
}  // namespace lang2ltl::ltl
