// SPDX-License-Identifier: MIT
// Choosing a reading by its meaning: probabilities summed over equivalent formulas.
#include "lang2ltl/nlp/readings.hh"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lang2ltl::nlp {
namespace {

float lp(double p) { return static_cast<float>(std::log(p)); }

TEST(LikeliestLanguage, TheBestProgramWhenItOutweighsTheRest) {
  EXPECT_EQ(likeliest_language(std::vector<scored_formula>{}), 0u);
  EXPECT_EQ(likeliest_language(std::vector<scored_formula>{{"F a", lp(0.1)}}), 0u);
  // b's two spellings (0.45 together) do not outweigh a alone (0.5)
  const std::vector<scored_formula> r{{"F a", lp(0.5)}, {"F b", lp(0.25)}, {"F F b", lp(0.2)}};
  EXPECT_EQ(likeliest_language(r), 0u);
}

TEST(LikeliestLanguage, EquivalentSpellingsAddUp) {
  // "visit b and a" twice spelled, 0.3 + 0.3, beats the sequence's 0.4
  const std::vector<scored_formula> r{
      {"F & a F b", lp(0.4)}, {"& F a F b", lp(0.3)}, {"& F b F a", lp(0.3)}};
  EXPECT_EQ(likeliest_language(r), 1u);
  // the same text twice is one language
  const std::vector<scored_formula> same{{"G ! a", lp(0.4)}, {"F a", lp(0.3)}, {"F a", lp(0.3)}};
  EXPECT_EQ(likeliest_language(same), 1u);
}

TEST(LikeliestLanguage, DifferentMeaningsStayApart) {
  // three meanings, none summed: the likeliest program stays
  const std::vector<scored_formula> r{{"F a", lp(0.4)}, {"G a", lp(0.3)}, {"X a", lp(0.3)}};
  EXPECT_EQ(likeliest_language(r), 0u);
  // a tie keeps the earlier language
  const std::vector<scored_formula> tie{
      {"F a", lp(0.4)}, {"G a", lp(0.2)}, {"G G a", lp(0.2)}, {"X a", lp(0.2)}};
  EXPECT_EQ(likeliest_language(tie), 0u);
}

TEST(LikeliestLanguage, UnparsableFormulasAreTheirOwnLanguage) {
  const std::vector<scored_formula> r{{"F a", lp(0.4)}, {"& a", lp(0.3)}, {"& a", lp(0.3)}};
  EXPECT_EQ(likeliest_language(r), 1u);  // the same text, whatever it is
  const std::vector<scored_formula> apart{{"F a", lp(0.4)}, {"& a", lp(0.3)}, {"| a", lp(0.3)}};
  EXPECT_EQ(likeliest_language(apart), 0u);
}

}  // namespace
}  // namespace lang2ltl::nlp
