// SPDX-License-Identifier: MIT
// Clause boundaries of lifted commands: connectives after punctuation, "in addition" anywhere,
// and the commas that are no boundary (lists, sequences).
#include "lang2ltl/nlp/clauses.hh"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace lang2ltl::nlp {
namespace {

using pairs = std::vector<std::pair<std::string, std::string>>;

pairs splits(std::string_view command) {
  pairs out;
  for (const auto& s : clause_splits(command)) out.emplace_back(s.left, s.right);
  return out;
}

TEST(ClauseSplits, ACommaWithAConnective) {
  EXPECT_EQ(splits("go to a , then b , and once you have visited a , never go to b after that"),
            (pairs{{"go to a , then b", "once you have visited a , never go to b after that"}}));
  EXPECT_EQ(splits("go to a, but never go to b"), (pairs{{"go to a", "never go to b"}}));
}

TEST(ClauseSplits, InAdditionWithOrWithoutPunctuation) {
  EXPECT_EQ(splits("visit a at most once, and in addition, go to b"),
            (pairs{{"visit a at most once", "go to b"}}));
  EXPECT_EQ(splits("visit a at most once and in addition go to b"),
            (pairs{{"visit a at most once", "go to b"}}));
  EXPECT_EQ(splits("go to a. Additionally never go to b"), (pairs{{"go to a", "never go to b"}}));
}

TEST(ClauseSplits, InAdditionToIsAPreposition) {
  EXPECT_TRUE(splits("visit b in addition to a").empty());
  EXPECT_TRUE(splits("in addition to a , visit b").empty());
  EXPECT_EQ(splits("visit b , and in addition to a , visit c"),
            (pairs{{"visit b", "in addition to a , visit c"}}));
}

TEST(ClauseSplits, StrongConnectivesAreMarked) {
  auto strong = [](std::string_view command) {
    std::vector<bool> out;
    for (const auto& s : clause_splits(command)) out.push_back(s.strong);
    return out;
  };
  EXPECT_EQ(strong("go to a, but never go to b, and in addition visit c"),
            (std::vector<bool>{false, true}));
  EXPECT_EQ(strong("go to a moreover go to b"), (std::vector<bool>{true}));
  EXPECT_EQ(strong("go to a. Furthermore, go to b; go to c"), (std::vector<bool>{true, false}));
  EXPECT_EQ(strong("go to a ; and additionally go to b"), (std::vector<bool>{true}));
}

TEST(ClauseSplits, SemicolonsAndFullStops) {
  EXPECT_EQ(splits("go to a; never go to b."), (pairs{{"go to a", "never go to b."}}));
}

TEST(ClauseSplits, NoBoundaryInListsAndSequences) {
  EXPECT_TRUE(splits("go to a, b, c").empty());
  EXPECT_TRUE(splits("go to a , and then b , and finally c").empty());
  EXPECT_TRUE(splits("visit a only once. followed by one visit to b").empty());
  EXPECT_TRUE(splits("go to a and b").empty());
  EXPECT_TRUE(splits("").empty());
  EXPECT_TRUE(splits(", and ;").empty());
  // the list's last item is a right part, one that names no place of its own clause
  EXPECT_EQ(splits("visit a, b, and c"), (pairs{{"visit a, b", "c"}}));
}

using strings = std::vector<std::string>;

strings parts(std::string_view command) {
  strings out;
  for (auto p : split_clauses(command)) out.emplace_back(p);
  return out;
}

TEST(SplitClauses, EveryBoundaryCuts) {
  EXPECT_EQ(parts("go to a, but never go to b, and in addition visit c"),
            (strings{"go to a", "never go to b", "visit c"}));
  EXPECT_EQ(parts("go to a then b"), (strings{"go to a then b"}));
  EXPECT_EQ(parts(""), (strings{""}));
}

TEST(SplitClauses, StrongBoundariesOnly) {
  const auto strong = [](std::string_view command) {
    strings out;
    for (auto p : split_clauses(command, clause_boundaries::strong)) out.emplace_back(p);
    return out;
  };
  EXPECT_EQ(strong("go to a, but never go to b, and in addition visit c"),
            (strings{"go to a, but never go to b", "visit c"}));
  EXPECT_EQ(strong("go to a; never go to b"), (strings{"go to a; never go to b"}));
  EXPECT_EQ(strong("visit a twice, and moreover at most three times"),
            (strings{"visit a twice, and moreover at most three times"}));
}

TEST(SplitClauses, APartWithoutAPlaceStaysJoined) {
  EXPECT_EQ(parts("visit a at least three times, but at most twice"),
            (strings{"visit a at least three times, but at most twice"}));
  EXPECT_EQ(parts("please, and also go to a; never go to b"),
            (strings{"please, and also go to a", "never go to b"}));
}

}  // namespace
}  // namespace lang2ltl::nlp
