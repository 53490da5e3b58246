// SPDX-License-Identifier: MIT
// The shipped default lifted translator (models/lifted_default.l2lw): counts beyond the human
// data, letters preserved, batch = one by one, and clean errors for files that are not models.
#include <gtest/gtest.h>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {
namespace {

const std::string model_path = std::string(L2L_SOURCE_DIR) + "/models/lifted_default.l2lw";

const lifted_translator& shipped() {
  static const lifted_translator t = load_lifted_translator(model_path);
  return t;
}

std::string pattern(std::string_view name, std::vector<std::string> props, int n = 0) {
  return expand_pattern(name, props, n);
}

TEST(LiftedTranslator, CountsBeyondTheHumanData) {
  EXPECT_EQ(shipped().translate_lifted("visit a at least six times"),
            pattern("lower_restricted_avoidance", {"a"}, 6));
  EXPECT_EQ(shipped().translate_lifted("go to b at most 12 times"),
            pattern("upper_restricted_avoidance", {"b"}, 12));
  EXPECT_EQ(shipped().translate_lifted("visit c exactly 7 times"),
            pattern("exact_restricted_avoidance", {"c"}, 7));
}

TEST(LiftedTranslator, LettersArePreserved) {
  EXPECT_EQ(shipped().translate_lifted("never go to z"), pattern("global_avoidance", {"z"}));
  EXPECT_EQ(shipped().translate_lifted("Visit Q, then visit K."),
            pattern("sequenced_visit", {"q", "k"}));
}

TEST(LiftedTranslator, BatchMatchesOneByOne) {
  std::vector<std::string> cmds{"visit a", "never visit b", "go to a then b", "", "keep visiting d",
                                "zzz qqq unknown words only"};
  auto batch = shipped().translate_batch(cmds, 2);
  ASSERT_EQ(batch.size(), cmds.size());
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    EXPECT_EQ(batch[i].ltl, shipped().translate_lifted(cmds[i])) << cmds[i];
    EXPECT_TRUE(ltl::parse_lbt(batch[i].ltl).ok()) << batch[i].ltl;
  }
}

TEST(LiftedTranslator, RejectsFilesThatAreNotModels) {
  try {
    load_lifted_translator(std::string(L2L_TEST_DATA) + "/tiny_model/tiny.l2lw");
    FAIL() << "the parity fixture is not a lifted translator";
  } catch (const error& e) {
    EXPECT_EQ(e.which(), error::kind::model);
  }
  try {
    load_lifted_translator(std::string(L2L_TEST_DATA) + "/tiny_model/logits.txt");
    FAIL() << "a text file is not a model";
  } catch (const error& e) {
    EXPECT_EQ(e.which(), error::kind::model);
  }
}

}  // namespace
}  // namespace lang2ltl::nlp
