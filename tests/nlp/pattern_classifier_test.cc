// SPDX-License-Identifier: MIT
// The arity-free pattern classifier (nlp/pattern_classifier.hh): what counts as one pattern
// instance, the words it reads (place lists as one word), training on a small corpus that it
// then generalizes to numbers of places it never saw, when it is asked (`backs_off`), and the
// round trip through a model file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/pattern_classifier.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {
namespace {

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> v;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto j = std::min(text.find(' ', i), text.size());
    if (j > i) v.push_back(text.substr(i, j - i));
    i = j + 1;
  }
  return v;
}

TEST(PatternClassifier, SinglePatternIsOneMacroWithItsPlaces) {
  using p = std::pair<std::string, int>;
  EXPECT_EQ(single_pattern(words("visit @0 @1 @2 ;")), p("visit", 3));
  EXPECT_EQ(single_pattern(words("ordered_visit reversed @0 @1 ;")), p("ordered_visit", 2));
  EXPECT_EQ(single_pattern(words("upper_restricted_avoidance @0 #1")),
            p("upper_restricted_avoidance", 1));
  EXPECT_EQ(single_pattern(words("exact_restricted_avoidance @0 =2")),
            p("exact_restricted_avoidance", 1));
  EXPECT_EQ(single_pattern(words("patrolling @0 @1 @0 ;")), p("patrolling", 2));  // distinct
  // one place: the ordered visits are the visit
  for (const char* name : {"sequenced_visit", "ordered_visit", "strictly_ordered_visit"}) {
    EXPECT_EQ(single_pattern(words(std::string(name) + " @0 ;")), p("visit", 1)) << name;
    const std::vector<std::string> one{"a"};
    EXPECT_EQ(expand_pattern(name, one), expand_pattern("visit", one)) << name;
  }
  EXPECT_FALSE(single_pattern(words("& visit @0 ; global_avoidance @1 ;")));  // a composition
  EXPECT_FALSE(single_pattern(words("G i @0 X @1")));                          // raw operators
  EXPECT_FALSE(single_pattern(words("visit @0 ; @1")));                        // trailing tokens
  EXPECT_FALSE(single_pattern({}));
}

TEST(PatternClassifier, ReadsEveryPlaceListAlike) {
  EXPECT_EQ(arity_free_words(words("never reach @0 , @1 , @2 or @3")),
            arity_free_words(words("never reach @0 or @1")));
  EXPECT_EQ(arity_free_words(words("visit @0 @1 and @2 then avoid @3")),
            words("visit @list then avoid @"));
  EXPECT_EQ(arity_free_words(words("go to @0 at most #1 times")), words("go to @ at most # times"));
  EXPECT_EQ(arity_free_words(words("and @0 and")), words("and @ and"));  // one slot is no list
}

std::vector<pattern_example> small_corpus() {
  std::vector<pattern_example> c;
  const std::string lists[] = {"@0 and @1", "@0 @1 and @2"};
  const std::string progs[] = {"@0 @1 ;", "@0 @1 @2 ;"};
  for (int k = 0; k < 2; ++k) {
    for (const char* avoid : {"never reach ", "stay away from ", "do not go to "})
      c.push_back({words(avoid + lists[k]), words("global_avoidance " + progs[k])});
    for (const char* visit : {"go to ", "visit ", "make your way to "})
      c.push_back({words(visit + lists[k] + " in any order"), words("visit " + progs[k])});
  }
  c.push_back({words("go to @0 and never reach @1"), words("& visit @0 ; global_avoidance @1 ;")});
  return c;
}

TEST(PatternClassifier, GeneralizesToNumbersOfPlacesItNeverSaw) {
  const auto m = train_pattern_classifier(small_corpus());
  EXPECT_EQ(m.classes(), (std::vector<std::string>{"global_avoidance", "other", "visit"}));
  const auto avoid = m.probabilities(words("never reach @0 @1 @2 @3 and @4"));
  const auto visit = m.probabilities(words("visit @0 @1 @2 @3 and @4 in any order"));
  const int ga = m.class_index("global_avoidance"), v = m.class_index("visit");
  ASSERT_GE(ga, 0);
  ASSERT_GE(v, 0);
  EXPECT_GT(avoid[static_cast<std::size_t>(ga)], 0.5f);
  EXPECT_GT(visit[static_cast<std::size_t>(v)], 0.5f);
  EXPECT_EQ(m.class_index("wait"), -1);

  EXPECT_TRUE(m.trained_on("global_avoidance", 2));
  EXPECT_TRUE(m.trained_on("visit", 3));
  // the composition's instances do not count: only programs that are one instance
  EXPECT_FALSE(m.trained_on("visit", 1));
  EXPECT_FALSE(m.trained_on("global_avoidance", 1));
  EXPECT_FALSE(m.trained_on("global_avoidance", 5));

  const std::vector<std::vector<std::string>> seen{words("visit @0 @1 ;"),
                                                   words("global_avoidance @0 @1 @2 ;")};
  EXPECT_FALSE(m.backs_off(seen));
  auto unseen = seen;
  unseen.push_back(words("global_avoidance @0 @1 @2 @3 @4 ;"));
  EXPECT_TRUE(m.backs_off(unseen));
  // a pattern of one arity cannot: a two-argument pattern that repeats its place has one
  auto with_pair = small_corpus();
  with_pair.push_back({words("once you visit @0 never visit @1"), words("future_avoidance @0 @1")});
  const auto m2 = train_pattern_classifier(with_pair);
  EXPECT_FALSE(m2.trained_on("future_avoidance", 1));
  EXPECT_FALSE(m2.backs_off(std::vector<std::vector<std::string>>{words("future_avoidance @0 @0")}));
  // a pattern it does not know cannot call for it
  EXPECT_FALSE(m.backs_off(std::vector<std::vector<std::string>>{words("wait @0 @1 ;")}));

  // a composition, and a pattern the classifier does not know, count as "other"
  const auto other = static_cast<std::size_t>(m.class_index("other"));
  EXPECT_FLOAT_EQ(m.log_probability(avoid, words("& visit @0 ; global_avoidance @1 ;")),
                  std::log(avoid[other]));
  EXPECT_FLOAT_EQ(m.log_probability(avoid, words("wait @0 @1 ;")), std::log(avoid[other]));
  EXPECT_GT(m.log_probability(avoid, words("global_avoidance @0 @1 @2 @3 @4 ;")),
            m.log_probability(avoid, words("visit @0 @1 @2 @3 @4 ;")));
}

TEST(PatternClassifier, TrainingIsDeterministic) {
  const auto a = train_pattern_classifier(small_corpus()).to_weights();
  const auto b = train_pattern_classifier(small_corpus()).to_weights();
  EXPECT_EQ(model::serialize_weights(a), model::serialize_weights(b));
  pattern_classifier_options o;
  o.seed = 2;
  EXPECT_NE(model::serialize_weights(train_pattern_classifier(small_corpus(), o).to_weights()),
            model::serialize_weights(a));
  EXPECT_THROW((void)train_pattern_classifier({}), std::invalid_argument);
}

TEST(PatternClassifier, RoundTripsThroughAModelFile) {
  const auto m = train_pattern_classifier(small_corpus());
  const auto w = model::parse_weights(model::serialize_weights(m.to_weights()));
  ASSERT_TRUE(is_pattern_classifier(w));
  const pattern_classifier back(w);
  EXPECT_EQ(back.classes(), m.classes());
  EXPECT_FALSE(back.trained_on("global_avoidance", 5));
  EXPECT_TRUE(back.trained_on("global_avoidance", 3));
  const auto cmd = words("stay away from @0 @1 @2 and @3");
  const auto p = m.probabilities(cmd), q = back.probabilities(cmd);
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t c = 0; c < p.size(); ++c) EXPECT_NEAR(p[c], q[c], 1e-2) << c;  // float16

  model::weights not_one;
  not_one.meta["model"] = "lifted_translator";
  EXPECT_FALSE(is_pattern_classifier(not_one));
  EXPECT_THROW(pattern_classifier{not_one}, error);
  auto bad = w;
  bad.tensors["weights"].shape = {1, 1};
  bad.tensors["weights"].data = {0.0f};
  EXPECT_THROW(pattern_classifier{bad}, error);
}

}  // namespace
}  // namespace lang2ltl::nlp
