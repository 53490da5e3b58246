// SPDX-License-Identifier: MIT
// Tokenization of lifted commands: slots, counts, casing, punctuation, contractions.
#include "lang2ltl/nlp/tokenizer.hh"

#include <gtest/gtest.h>

namespace lang2ltl::nlp {
namespace {

using strings = std::vector<std::string>;

TEST(Tokenizer, SlotsFollowFirstMention) {
  auto t = tokenize_lifted("Go to B, then A -- and B again!");
  EXPECT_EQ(t.tokens, (strings{"go", "to", "@0", "then", "@1", "and", "@0", "again"}));
  EXPECT_EQ(t.letters, (strings{"b", "a"}));
}

TEST(Tokenizer, CountsAreLifted) {
  auto t = tokenize_lifted("visit a at least SIX times, or twice, or 12 times");
  EXPECT_EQ(t.tokens, (strings{"visit", "@0", "at", "least", "#1", "times", "or", "#2", "times",
                               "or", "#3", "times"}));
  EXPECT_EQ(t.counts, (std::vector<int>{6, 2, 12}));
  EXPECT_EQ(number_value("twenty"), 20);
  EXPECT_EQ(number_value("word"), -1);
}

TEST(Tokenizer, ContractionsAndApostrophes) {
  auto t = tokenize_lifted("Don't go to a; you can't, you cannot, you won\xE2\x80\x99t");
  EXPECT_EQ(t.tokens, (strings{"do", "not", "go", "to", "@0", "you", "can", "not", "you", "can",
                               "not", "you", "will", "not"}));
}

TEST(Tokenizer, NonPlaceholderLettersStayWords) {
  auto t = tokenize_lifted("i think x then z");
  EXPECT_EQ(t.tokens, (strings{"i", "think", "x", "then", "@0"}));
  EXPECT_EQ(t.letters, (strings{"z"}));
  EXPECT_TRUE(is_placeholder("q"));
  EXPECT_FALSE(is_placeholder("e"));
}

TEST(Vocabulary, FallsBackToStemsThenUnk) {
  vocabulary v;
  auto go = v.add("visit");
  EXPECT_EQ(v.id("visit"), go);
  EXPECT_EQ(v.id("visiting"), go);
  EXPECT_EQ(v.id("visits"), go);
  EXPECT_EQ(v.id("zebra"), vocabulary::unk_id);
  EXPECT_EQ(v.exact_id("visits"), -1);
  EXPECT_THROW(vocabulary(strings{"x"}), std::invalid_argument);
}

}  // namespace
}  // namespace lang2ltl::nlp
