// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/scorer.hh"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::eval {
namespace {

std::vector<verdict> score(scorer& s, const std::vector<std::pair<std::string, std::string>>& in) {
  std::vector<scoring_pair> pairs;
  for (const auto& [p, g] : in) pairs.push_back({p, g});
  return s.score(pairs);
}

TEST(Scorer, SemanticEquivalenceNotTextEquality) {
  scorer s;
  auto v = score(s, {{"& F b F a", "& F a F b"},  // operands swapped
                     {"U! a b", "U ! a b"},       // glued tokens
                     {"G ! a", "! F a"},          // different shape, same language
                     {"F a & F b", "& F a F b"},  // infix against LBT
                     {"F a", "F b"},              // other proposition
                     {"G F a", "F G a"}});        // not equivalent
  ASSERT_EQ(v.size(), 6u);
  EXPECT_TRUE(v[0].correct);
  EXPECT_TRUE(v[1].correct);
  EXPECT_TRUE(v[2].correct);
  EXPECT_TRUE(v[3].correct);
  EXPECT_FALSE(v[4].correct);
  EXPECT_TRUE(v[4].parsed);
  EXPECT_FALSE(v[5].correct);
}

TEST(Scorer, UnparsablePredictionIsASyntaxError) {
  scorer s;
  auto v = score(s, {{"& F a", "F a"}, {"", "F a"}, {"F a )", "F a"}});
  for (const auto& x : v) {
    EXPECT_FALSE(x.parsed);
    EXPECT_FALSE(x.correct);
    EXPECT_FALSE(x.predicted.has_value());
  }
}

TEST(Scorer, UnparsableGoldThrows) {
  scorer s;
  EXPECT_THROW(score(s, {{"F a", "& F"}}), lang2ltl::error);
}

TEST(Scorer, MemoizesPerFormulaPair) {
  scorer s;
  // Three texts, one formula pair (the first two predictions are the same formula).
  score(s, {{"& F a F b", "& F b F a"}, {"&  F b F a", "F b & F a"}, {"& F a F b", "F a & F b"}});
  EXPECT_EQ(s.num_memoized_verdicts(), 1u);
  score(s, {{"F a", "F b"}});
  EXPECT_EQ(s.num_memoized_verdicts(), 2u);
  EXPECT_TRUE(s.equivalent(*s.read("G ! a"), *s.read("! F a")));
  EXPECT_EQ(s.num_memoized_verdicts(), 3u);
}

TEST(Scorer, SameVerdictsWithAnyNumberOfThreads) {
  std::vector<std::pair<std::string, std::string>> in;
  const char* preds[] = {"F a",          "G F a",     "& F a F b",
                         "U a b",        "G i a F b", "F & a F b",
                         "U ! b a",      "G e a X b", "M a | ! a G | a G ! a",
                         "& G ! a G ! b"};
  for (const char* p : preds) {
    for (const char* g : preds) in.emplace_back(p, g);
  }
  scorer one({.threads = 1});
  scorer three({.threads = 3});
  std::size_t progress_calls = 0;
  std::size_t last_done = 0;
  std::vector<scoring_pair> pairs;
  for (const auto& [p, g] : in) pairs.push_back({p, g});
  auto a = one.score(pairs);
  auto b = three.score(pairs, [&](std::size_t done, std::size_t total) {
    ++progress_calls;
    EXPECT_LE(done, total);
    last_done = done;
  });
  ASSERT_EQ(a.size(), b.size());
  std::size_t correct = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].correct, b[i].correct) << in[i].first << " vs " << in[i].second;
    correct += a[i].correct;
  }
  EXPECT_EQ(correct, 10u);  // only the diagonal
  EXPECT_GE(progress_calls, 1u);
  EXPECT_EQ(last_done, 100u);
}

}  // namespace
}  // namespace lang2ltl::eval
