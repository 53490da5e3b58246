// SPDX-License-Identifier: MIT
// Type-constrained decoding: even a random network only produces complete programs that expand
// to formulas the LTL parser reads and that use every slot the command offers; beam search
// never scores below greedy.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <limits>
#include <set>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/model/seq2seq.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/decode.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {
namespace {

std::shared_ptr<const model::weights> tiny() {
  return std::make_shared<const model::weights>(
      model::load_weights(std::string(L2L_TEST_DATA) + "/tiny_model/tiny.l2lw"));
}

TEST(LiftedDecode, RandomNetworkGivesOnlyWellFormedPrograms) {
  model::seq2seq net(tiny());
  std::mt19937 rng(3);
  auto toks = program_tokens();
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::int32_t> src(1 + rng() % 12);
    for (auto& t : src) t = static_cast<std::int32_t>(2 + rng() % 18);
    int n_slots = 1 + static_cast<int>(rng() % 5), n_counts = static_cast<int>(rng() % 3);
    decode_options o{.beam = 1 + trial % 3, .max_length = 8 + trial % 40};
    auto d = decode_program(net, src, n_slots, n_counts, o);
    ASSERT_LE(static_cast<int>(d.tokens.size()), o.max_length);
    std::vector<std::string> prog;
    for (auto id : d.tokens) prog.emplace_back(toks[static_cast<std::size_t>(id)]);
    tokenized_command cmd;
    for (int i = 0; i < n_slots; ++i) cmd.letters.push_back(std::string(1, "abcdh"[i]));
    for (int i = 0; i < n_counts; ++i) cmd.counts.push_back(3 + i);
    auto f = expand_program(prog, cmd);
    ASSERT_TRUE(f.ok()) << f.message();
    auto parsed = ltl::parse_lbt(f.value);
    EXPECT_TRUE(parsed.ok()) << f.value;
    // every slot is used whenever the length bound can hold them all (`visit @0 .. ;`)
    if (o.max_length >= n_slots + 2) {
      for (int i = 0; i < n_slots; ++i)
        EXPECT_NE(std::find(prog.begin(), prog.end(), "@" + std::to_string(i)), prog.end())
            << "@" << i << " unused in " << f.value;
    }
  }
}

TEST(LiftedDecode, CoverageGivesWayWhenTheLengthBoundCannotHoldEverySlot) {
  model::seq2seq net(tiny());
  std::vector<std::int32_t> src{2, 5, 7};
  auto d = decode_program(net, src, 16, 0, {.beam = 2, .max_length = 6});
  EXPECT_LE(d.tokens.size(), 6u);
  auto all = decode_program(net, src, 16, 0, {.beam = 1, .max_length = 96});
  std::set<std::int32_t> slots;
  for (auto t : all.tokens)
    if (program_tokens()[static_cast<std::size_t>(t)][0] == '@') slots.insert(t);
  EXPECT_EQ(slots.size(), 16u);
}

TEST(LiftedDecode, BeamScoresAtLeastGreedy) {
  model::seq2seq net(tiny());
  std::vector<std::int32_t> src{2, 5, 7, 19, 3};
  auto g = decode_program(net, src, 3, 1, {.beam = 1, .max_length = 24});
  auto b = decode_program(net, src, 3, 1, {.beam = 6, .max_length = 24});
  EXPECT_GE(b.log_prob, g.log_prob - 1e-4f);
  EXPECT_THROW(decode_program(net, {}, 1, 0), std::invalid_argument);
}

TEST(LiftedDecode, EveryFinishedProgramComesBestFirst) {
  // decode_programs: the beam's finished programs, best first, at most `beam` of them, the
  // first being decode_program's; greedy finishes exactly one.
  model::seq2seq net(tiny());
  std::mt19937 rng(9);
  int several = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::int32_t> src(1 + rng() % 10);
    for (auto& t : src) t = static_cast<std::int32_t>(2 + rng() % 18);
    const int n_slots = 1 + static_cast<int>(rng() % 4);
    const decode_options o{.beam = 2 + trial % 5, .max_length = 24};
    const ensemble_member one{&net, src};
    const auto all = decode_programs(std::span(&one, 1), n_slots, 0, o);
    ASSERT_FALSE(all.empty());
    EXPECT_LE(static_cast<int>(all.size()), o.beam);
    several += all.size() > 1;
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_GE(all[i - 1].log_prob, all[i].log_prob);
    const auto best = decode_program(net, src, n_slots, 0, o);
    EXPECT_EQ(all.front().tokens, best.tokens);
    EXPECT_EQ(all.front().log_prob, best.log_prob);
    EXPECT_EQ(decode_programs(std::span(&one, 1), n_slots, 0, {.beam = 1, .max_length = 24}).size(), 1u);
  }
  EXPECT_GT(several, 10);
}

TEST(LiftedDecode, ScoringAFinishedProgramGivesItsSearchScore) {
  // score_program re-scores what the search finished to the same log-probability, and gives
  // -infinity to a program the grammar forbids.
  model::seq2seq net(tiny());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<std::int32_t> src(1 + rng() % 10);
    for (auto& t : src) t = static_cast<std::int32_t>(2 + rng() % 18);
    const int n_slots = 1 + static_cast<int>(rng() % 4);
    const decode_options o{.beam = 1 + trial % 4, .max_length = 24};
    const ensemble_member one{&net, src};
    for (const auto& d : decode_programs(std::span(&one, 1), n_slots, 0, o))
      EXPECT_NEAR(score_program(std::span(&one, 1), n_slots, 0, d.tokens, o), d.log_prob, 1e-4);
    // a program that leaves offered slots unused, or stops half-way, is not one the grammar allows
    const std::vector<std::int32_t> half{program_token_id("&")};
    EXPECT_EQ(score_program(std::span(&one, 1), n_slots, 0, half, o),
              -std::numeric_limits<float>::infinity());
  }
}

TEST(LiftedDecode, SourcesEncodedOnceGiveTheSameSearchAndScores) {
  // The translator encodes a command once for its search and for scoring its clause reading:
  // the results must be those of encoding it for each.
  model::seq2seq net(tiny());
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::int32_t> src(1 + rng() % 10);
    for (auto& t : src) t = static_cast<std::int32_t>(2 + rng() % 18);
    const int n_slots = 1 + static_cast<int>(rng() % 4);
    const decode_options o{.beam = 1 + trial % 4, .max_length = 24};
    const std::vector<ensemble_member> members{{&net, src}, {&net, src}};
    const auto encoded = encode_sources(members);
    const auto fresh = decode_programs(members, n_slots, 0, o);
    const auto reused = decode_programs(members, encoded, n_slots, 0, o);
    ASSERT_EQ(fresh.size(), reused.size());
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      EXPECT_EQ(fresh[i].tokens, reused[i].tokens);
      EXPECT_EQ(fresh[i].log_prob, reused[i].log_prob);
      // the same encoding serves any number of scorings
      EXPECT_EQ(score_program(members, encoded, n_slots, 0, fresh[i].tokens, o),
                score_program(members, n_slots, 0, fresh[i].tokens, o));
    }
  }
  const std::vector<ensemble_member> one{{&net, std::span<const std::int32_t>()}};
  EXPECT_THROW(encode_sources(one), std::invalid_argument);
}

TEST(LiftedDecode, CommandsEncodedTogetherGetTheirOwnEncodings) {
  // A batch's commands are encoded together; each must search as if encoded alone, and the
  // commands must be read by the same networks.
  model::seq2seq net(tiny()), other(tiny());
  std::mt19937 rng(9);
  std::vector<std::vector<std::int32_t>> sources;
  for (int c = 0; c < 6; ++c) {
    std::vector<std::int32_t> src(1 + rng() % 10);
    for (auto& t : src) t = static_cast<std::int32_t>(2 + rng() % 18);
    sources.push_back(std::move(src));
  }
  std::vector<std::vector<ensemble_member>> commands;
  for (const auto& s : sources) commands.push_back({{&net, s}, {&net, s}});
  const auto together = encode_sources(std::span<const std::vector<ensemble_member>>(commands));
  ASSERT_EQ(together.size(), commands.size());
  const decode_options o{.beam = 3, .max_length = 24};
  for (std::size_t c = 0; c < commands.size(); ++c) {
    const auto alone = decode_programs(commands[c], 2, 0, o);
    const auto grouped = decode_programs(commands[c], together[c], 2, 0, o);
    ASSERT_EQ(alone.size(), grouped.size()) << c;
    for (std::size_t i = 0; i < alone.size(); ++i) {
      EXPECT_EQ(alone[i].tokens, grouped[i].tokens) << c;
      EXPECT_EQ(alone[i].log_prob, grouped[i].log_prob) << c;
    }
  }
  auto mixed = commands;
  mixed[1][0].net = &other;  // another network in member 0's place
  EXPECT_THROW(encode_sources(std::span<const std::vector<ensemble_member>>(mixed)),
               std::invalid_argument);
  mixed = commands;
  mixed[2].pop_back();  // fewer members
  EXPECT_THROW(encode_sources(std::span<const std::vector<ensemble_member>>(mixed)),
               std::invalid_argument);
  EXPECT_TRUE(encode_sources(std::span<const std::vector<ensemble_member>>()).empty());
}

}  // namespace
}  // namespace lang2ltl::nlp
