// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/categories.hh"

#include <gtest/gtest.h>

#include <string>

#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::eval {
namespace {

error_category classify(std::string_view pred, std::string_view gold, std::string_view label) {
  scorer s;
  scoring_pair p{pred, gold};
  auto v = s.score({&p, 1});
  error_classifier c;
  return c.classify(v[0], label);
}

TEST(ErrorCategories, Correct) {
  EXPECT_EQ(classify("& F b F a", "& F a F b", "visit"), error_category::none);
}

TEST(ErrorCategories, SyntaxError) {
  EXPECT_EQ(classify("& F a", "& F a F b", "visit"), error_category::syntax_error);
}

TEST(ErrorCategories, MisclassifiedType) {
  // Patrolling where visiting was asked.
  EXPECT_EQ(classify("& G F a G F b", "& F a F b", "visit"), error_category::misclassified_type);
  // Sequenced visit where ordered visit was asked.
  EXPECT_EQ(classify("F & a F b", "& U ! b a F b", "ordered_visit"),
            error_category::misclassified_type);
  // A composition of patterns where one pattern was asked.
  EXPECT_EQ(classify("& F a G ! b", "& F a F b", "visit"), error_category::misclassified_type);
}

TEST(ErrorCategories, IncorrectPropositions) {
  EXPECT_EQ(classify("& F a F c", "& F a F b", "visit"), error_category::incorrect_propositions);
  EXPECT_EQ(classify("& F a & F b F c", "& F a F b", "visit"),
            error_category::incorrect_propositions);
  // Restricted avoidance with the wrong visit count.
  EXPECT_EQ(classify("F & a U a & ! a U ! a F a", "F & a U a & ! a U ! a F & a U a & ! a U ! a F a",
                     "lower_restricted_avoidance"),
            error_category::incorrect_propositions);
}

TEST(ErrorCategories, IncorrectPermutation) {
  EXPECT_EQ(classify("& U ! a b & U ! c a F c", "& U ! b a & U ! c b F c", "ordered_visit"),
            error_category::incorrect_permutation);
  EXPECT_EQ(classify("G i b F a", "G i a F b", "delayed_reaction"),
            error_category::incorrect_permutation);
}

TEST(ErrorCategories, UnknownTemplate) {
  EXPECT_EQ(classify("& a b", "& F a F b", "visit"), error_category::unknown_template);
  EXPECT_EQ(classify("X X a", "F a", "visit"), error_category::unknown_template);
}

TEST(ErrorCategories, CompositionError) {
  EXPECT_EQ(classify("& F a G ! c", "& F a G ! b", "visit+global_avoidance"),
            error_category::composition_error);
  EXPECT_EQ(classify("& F a", "& F a G ! b", "visit+global_avoidance"),
            error_category::syntax_error);
}

TEST(ErrorCategories, UndecidedIsItsOwnCategory) {
  // A verdict the checker could not reach (an automaton over its limits) is wrong, and says so.
  verdict v;
  v.parsed = true;
  v.undecided = true;
  v.gold = ltl::parse_formula("& F a F b").value;
  v.predicted = ltl::parse_formula("& G F a G F b").value;
  error_classifier c;
  EXPECT_EQ(c.classify(v, "visit"), error_category::undecided);
}

TEST(ErrorCategories, Names) {
  EXPECT_EQ(all_error_categories().size(), 8u);
  EXPECT_EQ(to_string(error_category::undecided), "undecided");
  EXPECT_EQ(to_string(error_category::incorrect_permutation), "incorrect_permutation");
  EXPECT_EQ(display_name(error_category::misclassified_type), "misclassified formula type");
}

}  // namespace
}  // namespace lang2ltl::eval
