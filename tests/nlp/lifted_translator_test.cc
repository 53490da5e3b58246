// SPDX-License-Identifier: MIT
// The shipped default lifted translator (models/lifted_default.l2lw): counts beyond the human
// data, letters preserved, batch = one by one, and clean errors for files that are not models.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/model/weights.hh"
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

TEST(LiftedTranslator, AlternativesAreOtherFormulasBestFirst) {
  const auto t = shipped().translate("go to a then b", {.beam = 6});
  ASSERT_FALSE(t.alternatives.empty());
  std::set<std::string> seen{t.ltl};
  float last = t.log_prob;
  for (const auto& a : t.alternatives) {
    EXPECT_TRUE(seen.insert(a.ltl).second) << a.ltl << " twice";
    EXPECT_LE(a.log_prob, last);
    last = a.log_prob;
    EXPECT_TRUE(ltl::parse_lbt(a.ltl).ok()) << a.ltl;
  }
  EXPECT_TRUE(shipped().translate("go to a then b", {.beam = 1}).alternatives.empty());
}

// Sentences of a sequence and a reaction to it whose reading whole may lose a clause. Which of
// them the shipped default loses depends on its training draw, so the test takes the first it
// does lose; a default model that reads every one whole needs a new candidate here.
struct clause_candidate {
  std::string command, first_clause, second_clause, reaction;
  std::vector<std::string> reaction_places;
};
const clause_candidate clause_candidates[] = {
    {"go to a then b , and every time you reach a , go to b at the next step", "go to a then b",
     "every time you reach a , go to b at the next step", "prompt_reaction", {"a", "b"}},
    {"go to a then b , and whenever you visit a , go to b right after", "go to a then b",
     "whenever you visit a , go to b right after", "prompt_reaction", {"a", "b"}},
    {"go to a , then b , and once you have been to b , never visit a again", "go to a , then b",
     "once you have been to b , never visit a again", "future_avoidance", {"b", "a"}},
    {"go to a , then b , and once you have visited a , never go to b after that",
     "go to a , then b", "once you have visited a , never go to b after that",
     "future_avoidance", {"a", "b"}},
};

// A sentence read whole without its second clause: clause by clause it keeps it, and the
// sentence model puts that reading within the default margin of its best.
TEST(LiftedTranslator, ADroppedClauseIsReadClauseByClause) {
  const clause_candidate* picked = nullptr;
  for (const auto& c : clause_candidates) {
    if (!shipped().translate(c.command).clauses.empty()) {
      picked = &c;
      break;
    }
  }
  ASSERT_NE(picked, nullptr) << "the shipped default reads every candidate whole: add one it "
                                "reads clause by clause";
  const std::string& cmd = picked->command;
  const auto whole = shipped().translate(cmd, {.clause_margin = 0});
  EXPECT_TRUE(whole.clauses.empty());
  const auto t = shipped().translate(cmd);
  EXPECT_EQ(t.ltl, "& " + pattern("sequenced_visit", {"a", "b"}) + " " +
                       pattern(picked->reaction, picked->reaction_places));
  EXPECT_NE(whole.ltl, t.ltl);
  EXPECT_EQ(t.clauses, (std::vector<std::string>{picked->first_clause, picked->second_clause}));
  EXPECT_EQ(t.sentence_ltl, whole.ltl);
  EXPECT_GT(t.sentence_margin, 0.f);
  EXPECT_LE(t.sentence_margin, decode_options{}.clause_margin);
  EXPECT_TRUE(t.alternatives.empty());
  // the program is the clauses' programs in the sentence's numbering, and expands to `ltl`
  EXPECT_EQ(expand_program(t.program, tokenize_lifted(cmd)).value, t.ltl);
  // a margin below the sentence model's keeps the sentence reading
  EXPECT_EQ(shipped().translate(cmd, {.clause_margin = t.sentence_margin / 2}).ltl, whole.ltl);
}

// Clause by clause, b is the right clause's @0 but the sentence's @1 (the parts around
// "moreover" are always read one by one, whatever the sentence model reads).
TEST(LiftedTranslator, ClauseProgramsAreRenumbered) {
  const auto t = shipped().translate(
      "go to a , then b . moreover , once you have been to b , never visit a again");
  ASSERT_EQ(t.clauses.size(), 2u);
  EXPECT_EQ(t.program, (std::vector<std::string>{"&", "sequenced_visit", "@0", "@1", ";",
                                                 "future_avoidance", "@1", "@0"}));
  EXPECT_EQ(t.ltl, "& " + pattern("sequenced_visit", {"a", "b"}) + " " +
                       pattern("future_avoidance", {"b", "a"}));
}

// "in addition" only ever adds a command: the parts around it are conjoined although the
// sentence model (which reads this sentence as an ordered visit and h) puts that 10 nats below
// its best. The parts are read as they read best, here the first one whole.
TEST(LiftedTranslator, AStrongConnectiveAlwaysConjoins) {
  const std::string cmd = "go to a , but never go to b , and in addition visit h";
  const auto whole = shipped().translate(cmd, {.clause_margin = 0});
  const auto t = shipped().translate(cmd);
  EXPECT_EQ(t.ltl, "& & " + pattern("visit", {"a"}) + " " + pattern("global_avoidance", {"b"}) +
                       " " + pattern("visit", {"h"}));
  EXPECT_NE(whole.ltl, t.ltl);
  EXPECT_EQ(t.clauses, (std::vector<std::string>{"go to a , but never go to b", "visit h"}));
  EXPECT_EQ(t.sentence_ltl, whole.ltl);
  EXPECT_GT(t.sentence_margin, decode_options{}.clause_margin);
  EXPECT_EQ(expand_program(t.program, tokenize_lifted(cmd)).value, t.ltl);
  // "in addition to" is a preposition: one clause
  EXPECT_TRUE(shipped().translate("visit b in addition to a").clauses.empty());
}

// The utt_0.2_2 file's first two networks (those of 2026-12-17; the file's other two are them
// fine-tuned) make "never visit any" the likeliest single program for this test sentence, but
// spread more probability over patrolling programs that list the places in other orders:
// summed by meaning, patrolling wins. (With all four networks patrolling wins outright.)
TEST(LiftedTranslator, TheLikeliestMeaningSumsItsSpellings) {
  static const lifted_translator split_model = [] {
    auto members = model::ensemble_members(
        model::load_weights(std::string(L2L_SOURCE_DIR) + "/models/lifted_utt_0.2_2.l2lw"));
    members.resize(2);
    return lifted_translator(model::make_ensemble(std::move(members)));
  }();
  const std::string cmd = "you are not allowed to cease exploring a b c d and h";
  const auto program = split_model.translate(cmd, {.likeliest_language = false});
  EXPECT_EQ(program.ltl, pattern("global_avoidance", {"a", "b", "c", "d", "h"}));
  const auto meaning = split_model.translate(cmd);
  EXPECT_EQ(meaning.ltl, pattern("patrolling", {"a", "b", "c", "d", "h"}));
  // the single program that lost is the first other reading, likelier on its own
  ASSERT_FALSE(meaning.alternatives.empty());
  EXPECT_EQ(meaning.alternatives.front().ltl, program.ltl);
  EXPECT_GT(meaning.alternatives.front().log_prob, meaning.log_prob);
}

// A list is one clause, and a reading the sentence model finds far less likely than its own is
// not taken: "you can go to a" permits, the clause alone would demand.
TEST(LiftedTranslator, ASentenceReadWholeStaysWhole) {
  for (const std::string cmd : {"visit a , b , and c", "go to a , then b , and always avoid c",
                                "you can go to a , but you must go to b as soon as you go to a"}) {
    const auto t = shipped().translate(cmd);
    EXPECT_TRUE(t.clauses.empty()) << cmd;
    EXPECT_EQ(t.ltl, shipped().translate(cmd, {.clause_margin = 0}).ltl) << cmd;
  }
}

// The batch encodes its commands' sentences in groups; every reading, alternative and score
// must be the one the command gets alone, whatever the group.
TEST(LiftedTranslator, BatchMatchesOneByOne) {
  std::vector<std::string> cmds{"visit a", "never visit b", "go to a then b", "", "keep visiting d",
                                "zzz qqq unknown words only",
                                "go to a , then b , and always avoid c",
                                "visit a at least twice , but never go to b before c",
                                "a", "do not go to h until d is visited , and then go to a"};
  for (unsigned threads : {1u, 2u}) {
    auto batch = shipped().translate_batch(cmds, threads);
    ASSERT_EQ(batch.size(), cmds.size());
    for (std::size_t i = 0; i < cmds.size(); ++i) {
      const auto alone = shipped().translate(cmds[i]);
      EXPECT_EQ(batch[i].ltl, alone.ltl) << cmds[i];
      EXPECT_EQ(batch[i].log_prob, alone.log_prob) << cmds[i];
      ASSERT_EQ(batch[i].alternatives.size(), alone.alternatives.size()) << cmds[i];
      for (std::size_t k = 0; k < alone.alternatives.size(); ++k) {
        EXPECT_EQ(batch[i].alternatives[k].ltl, alone.alternatives[k].ltl) << cmds[i];
        EXPECT_EQ(batch[i].alternatives[k].log_prob, alone.alternatives[k].log_prob) << cmds[i];
      }
      EXPECT_TRUE(ltl::parse_lbt(batch[i].ltl).ok()) << batch[i].ltl;
    }
  }
}

// An ensemble file (members under m0., m1., ...) of one network twice decodes like the network.
TEST(LiftedTranslator, EnsembleOfTwinsDecodesLikeOneMember) {
  const auto& one = shipped().weights();  // the first member if the shipped file is an ensemble
  auto single = std::make_shared<model::weights>(one);
  auto twins = std::make_shared<model::weights>();
  for (int m = 0; m < 2; ++m) {
    const std::string pre = "m" + std::to_string(m) + ".";
    for (const auto& [k, v] : one.meta) twins->meta[pre + k] = v;
    for (const auto& [k, t] : one.tensors) twins->tensors[pre + k] = t;
  }
  twins->meta["ensemble"] = "2";
  twins->meta["model"] = "lifted_translator";
  const lifted_translator a(single), b(twins);
  EXPECT_EQ(a.ensemble_size(), 1u);
  EXPECT_EQ(b.ensemble_size(), 2u);
  for (const char* cmd : {"visit a then b", "never go to c but keep visiting d",
                          "go to a at least 3 times", "patrol a b and c"}) {
    for (int beam : {1, 3}) {
      auto x = a.translate(cmd, {.beam = beam});
      auto y = b.translate(cmd, {.beam = beam});
      EXPECT_EQ(x.ltl, y.ltl) << cmd;
      EXPECT_NEAR(x.log_prob, y.log_prob, 1e-3) << cmd;
    }
  }
  auto bad = std::make_shared<model::weights>(*twins);
  bad->tensors["m7.out.weight"] = bad->tensors.begin()->second;
  EXPECT_THROW(lifted_translator{bad}, error);
}

// A model's program vocabulary may be a prefix of this build's (tokens appended later, such as
// `reversed_token`, it never writes); any other vocabulary is refused.
TEST(LiftedTranslator, ProgramVocabularyMayPredateAppendedTokens) {
  const auto& one = shipped().weights();
  const int v = one.meta_int("vocab_out");
  // `one` with its program vocabulary cut to its first `keep` tokens and `extra` appended
  auto with_vocab = [&](int keep, const std::string& extra) {
    auto w = std::make_shared<model::weights>(one);
    std::string vocab;
    for (int i = 0; i < keep; ++i)
      vocab += std::string(program_tokens()[static_cast<std::size_t>(i)]) + "\n";
    const int size = keep + (extra.empty() ? 0 : 1);
    if (!extra.empty())
      vocab += extra + "\n";
    w->meta["program_vocab"] = vocab;
    w->meta["vocab_out"] = std::to_string(size);
    for (const char* name : {"dec.embedding", "out.weight", "out.bias"}) {
      auto& t = w->tensors.at(name);
      const auto row = t.numel() / t.shape[0];
      t.data.resize(static_cast<std::size_t>(size * row), 0.f);
      t.shape[0] = size;
    }
    return w;
  };
  const lifted_translator older(with_vocab(v - 1, ""));
  EXPECT_EQ(older.translate_lifted("visit a"), "F a");
  EXPECT_THROW(lifted_translator{with_vocab(static_cast<int>(program_tokens().size()), "bogus")},
               error);
  EXPECT_THROW(lifted_translator{with_vocab(v - 1, "bogus")}, error);  // not this build's token
  // members decoded together must write the same tokens
  std::vector<model::weights> mixed{one, *with_vocab(v - 1, "")};
  EXPECT_THROW(lifted_translator{model::make_ensemble(std::move(mixed))}, error);
}

// The baked-in map of unknown words (metadata oov_map) reads a word as its mapped known word.
TEST(LiftedTranslator, OovMapReadsUnknownWordsAsKnownOnes) {
  auto w = std::make_shared<model::weights>(shipped().weights());
  w->meta["oov_map"] = "zqxwv\tnever\n";
  const lifted_translator mapped(w);
  EXPECT_EQ(mapped.translate_lifted("zqxwv go to a"), mapped.translate_lifted("never go to a"));
  w->meta["oov_map"] = "zqxwv\tnotawordweknow\n";
  EXPECT_THROW(lifted_translator{w}, error);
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
