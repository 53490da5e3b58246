// SPDX-License-Identifier: MIT
// Clause order: an opening adverbial clause put after its main clause, in text and in tokens.
#include "lang2ltl/data/clause_order.hh"

#include <gtest/gtest.h>

#include <sstream>

namespace lang2ltl::data {
namespace {

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

TEST(ClauseOrder, AnOpeningClauseGoesAfterItsMainClause) {
  EXPECT_EQ(postposed_clauses("as soon as you get to a, you have to move to b"),
            "you have to move to b as soon as you get to a");
  // the longest subordinator; each sentence on its own
  EXPECT_EQ(postposed_clauses("only after you visit a, you can go to b. only after you visit b, "
                              "you can go to c."),
            "you can go to b only after you visit a you can go to c only after you visit b");
  EXPECT_EQ(postposed_clauses("once b is seen, feel free to leave a. otherwise, stay at a"),
            "feel free to leave a once b is seen otherwise stay at a");
  // commas inside a list of places do not end the clause
  EXPECT_EQ(postposed_clauses("before visiting b, c, d, and h, visit a and never visit it again"),
            "visit a and never visit it again before visiting b c d and h");
  // casing and other punctuation as in the plain CSV
  EXPECT_EQ(postposed_clauses("Whenever you can't see a, go to \"b\"!"),
            "go to b whenever you can't see a");
}

TEST(ClauseOrder, NothingMovesWithoutAnOpeningClauseAndAMainClause) {
  EXPECT_EQ(postposed_clauses("go to a, then go to b"), "");
  EXPECT_EQ(postposed_clauses("after a, b, and c"), "");  // all one list
  EXPECT_EQ(postposed_clauses("if a,"), "");
  EXPECT_EQ(postposed_clauses("once"), "");
  EXPECT_EQ(postposed_clauses(""), "");
  EXPECT_TRUE(postpose_opening_clauses(words("visit a , and never go to b")).empty());
}

TEST(ClauseOrder, TokensKeepTheirMarksAndLoseAnOpeningThen) {
  EXPECT_EQ(postpose_opening_clauses(words("if you go to a , then you must go to b later")),
            words("you must go to b later if you go to a"));
  EXPECT_EQ(postpose_opening_clauses(
                words("go to a . once you reach b , go to c right after . and never go to d")),
            words("go to a . go to c right after once you reach b . and never go to d"));
  // a main clause of several parts stays where it is
  EXPECT_TRUE(postpose_opening_clauses(
                  words("whenever you reach a , go to b next , and never go to b otherwise"))
                  .empty());
}

}  // namespace
}  // namespace lang2ltl::data
