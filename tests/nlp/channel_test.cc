// SPDX-License-Identifier: MIT
// The channel network (nlp/channel.hh): tests/data/channel_utt_0.2_0.l2lw is a real one (seed 1,
// trained on utt_0.2_0's training rows, docs/training.md, "Reranking with a channel network";
// float16), joined here to the shipped utt_0.2_0 model. It prefers the reading that explains the
// words, reranks the beam by log-probability plus its weighted log-likelihood, changes nothing
// at weight 0, and files that are not channel networks are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/nlp/channel.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {
namespace {

const model::weights& channel_weights() {
  static const auto w = model::load_weights(std::string(L2L_TEST_DATA) + "/channel_utt_0.2_0.l2lw");
  return w;
}

const channel_model& fixture_channel() {
  static const channel_model c(std::make_shared<const model::weights>(channel_weights()));
  return c;
}

// The shipped utt_0.2_0 model with the channel network beside its two members.
const lifted_translator& reranking_translator() {
  static const lifted_translator t = [] {
    auto members = model::ensemble_members(
        model::load_weights(std::string(L2L_SOURCE_DIR) + "/models/lifted_utt_0.2_0.l2lw"));
    members.push_back(channel_weights());
    return lifted_translator(model::make_ensemble(std::move(members)));
  }();
  return t;
}

std::vector<std::int32_t> ids(const std::vector<std::string>& program) {
  std::vector<std::int32_t> out;
  for (const auto& t : program) out.push_back(program_token_id(t));
  return out;
}

float likelihood(std::string_view command, const std::vector<std::string>& program) {
  return fixture_channel().log_likelihood(tokenize_lifted(command), ids(program));
}

TEST(ChannelModel, TravelsInAnEnsembleFileBesideTheDecodingMembers) {
  EXPECT_EQ(reranking_translator().channel_size(), 1u);
  EXPECT_EQ(reranking_translator().ensemble_size(), 4u);
  EXPECT_EQ(load_lifted_translator(std::string(L2L_SOURCE_DIR) + "/models/lifted_utt_0.2_0.l2lw")
                .channel_size(),
            0u);
}

// The reading that would have produced the words explains them better: the argument order of
// an ordered pair, the direction of a count, avoidance against visit.
TEST(ChannelModel, PrefersTheReadingThatExplainsTheWords) {
  EXPECT_GT(likelihood("go to a and then go to b", {"sequenced_visit", "@0", "@1", ";"}),
            likelihood("go to a and then go to b", {"sequenced_visit", "@1", "@0", ";"}));
  EXPECT_GT(likelihood("visit a at least 3 times", {"lower_restricted_avoidance", "@0", "#1"}),
            likelihood("visit a at least 3 times", {"upper_restricted_avoidance", "@0", "#1"}));
  EXPECT_GT(likelihood("never go to a", {"global_avoidance", "@0", ";"}),
            likelihood("never go to a", {"visit", "@0", ";"}));
  // a probability of a whole command: negative, finite
  const float l = likelihood("never go to a", {"global_avoidance", "@0", ";"});
  EXPECT_LT(l, 0.0f);
  EXPECT_TRUE(std::isfinite(l));
}

// Each reading's score is its log-probability plus the weight times the channel term, and the
// readings come best first by it; at weight 0 the search's own scores and order stand.
TEST(ChannelModel, RerankingAddsTheWeightedChannelTerm) {
  const auto& translator = reranking_translator();
  int same_program = 0;
  for (const std::string cmd : {"go to a and then go to b", "b can never be visited once a occurs",
                                "visit a at least 3 times but never go to b"}) {
    const auto plain = translator.translate(cmd, {.clause_margin = 0, .channel_weight = 0});
    const float w = 0.5f;
    const auto reranked = translator.translate(cmd, {.clause_margin = 0, .channel_weight = w});
    // the same program's score moved by w times its channel log-likelihood
    const auto cmd_tokens = tokenize_lifted(cmd);
    const auto channel = fixture_channel().log_likelihood(cmd_tokens, ids(reranked.program));
    if (reranked.program == plain.program) {
      EXPECT_NEAR(reranked.log_prob, plain.log_prob + w * channel, 1e-3) << cmd;
      ++same_program;
    }
    for (std::size_t i = 1; i < reranked.alternatives.size(); ++i)
      EXPECT_GE(reranked.alternatives[i - 1].log_prob, reranked.alternatives[i].log_prob) << cmd;
  }
  EXPECT_GT(same_program, 0);
}

// At weight 0 a file with a channel network reads as the file without it.
TEST(ChannelModel, WeightZeroReadsAsWithout) {
  const auto plain =
      load_lifted_translator(std::string(L2L_SOURCE_DIR) + "/models/lifted_utt_0.2_0.l2lw");
  for (const std::string cmd : {"go to a and then go to b", "never visit c but keep visiting d",
                                "b can never be visited once a occurs"}) {
    const auto x = plain.translate(cmd);
    const auto y = reranking_translator().translate(cmd, {.channel_weight = 0});
    EXPECT_EQ(x.ltl, y.ltl) << cmd;
    EXPECT_FLOAT_EQ(x.log_prob, y.log_prob) << cmd;
    EXPECT_EQ(x.alternatives.size(), y.alternatives.size()) << cmd;
  }
}

TEST(ChannelModel, RefusesWhatIsNoChannelNetwork) {
  const auto forward = model::ensemble_members(
      model::load_weights(std::string(L2L_SOURCE_DIR) + "/models/lifted_utt_0.2_0.l2lw"));
  EXPECT_THROW(channel_model{std::make_shared<const model::weights>(forward.front())}, error);
  // its words must number vocab_out - 2
  auto cut = std::make_shared<model::weights>(channel_weights());
  cut->meta["command_vocab"] = "<pad>\n<unk>\n";
  EXPECT_THROW(channel_model{cut}, error);
  // a channel network alone translates nothing
  EXPECT_THROW(lifted_translator{std::make_shared<const model::weights>(channel_weights())}, error);
}

}  // namespace
}  // namespace lang2ltl::nlp
