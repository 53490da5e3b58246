// SPDX-License-Identifier: MIT
// Referring-expression recognition: tokenization, training, weights files, pronouns, and the
// shipped tagger on held-out cities.
#include "lang2ltl/nlp/rer.hh"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/synthetic.hh"
#include "lang2ltl/nlp/reg.hh"
#include "lang2ltl/nlp/rer_corpus.hh"

namespace lang2ltl::nlp::rer {
namespace {

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  for (auto t : tokenize(text)) out.emplace_back(text.substr(t.begin, t.end - t.begin));
  return out;
}

std::vector<std::string> texts(const std::vector<span>& spans, bool pronouns = false) {
  std::vector<std::string> out;
  for (const auto& s : spans)
    if (pronouns || s.kind == span_kind::expression) out.push_back(s.text);
  return out;
}

TEST(RerTokenize, KeepsNameShapesTogether) {
  EXPECT_EQ(words("go to Dunkin' Donuts, then 7-Eleven."),
            (std::vector<std::string>{"go", "to", "Dunkin'", "Donuts", ",", "then", "7-Eleven", "."}));
  EXPECT_EQ(words("visit St. James Church"),
            (std::vector<std::string>{"visit", "St", ".", "James", "Church"}));
  EXPECT_EQ(words("(\"Stuart St @ Tremont St\")"),
            (std::vector<std::string>{"(", "\"", "Stuart", "St", "@", "Tremont", "St", "\"", ")"}));
  EXPECT_TRUE(tokenize("   ").empty());
}

TEST(RerTagger, UntrainedFindsNothing) {
  tagger t;
  EXPECT_TRUE(t.empty());
  EXPECT_TRUE(t.find("go to the bank").empty());
}

// A tiny corpus is enough to learn "after go to / visit, up to the connective".
std::vector<example> tiny_corpus() {
  const char* names[] = {"the bank", "Panera Bread", "the red chair", "Happy Lamb Hot Pot",
                         "the office with the wooden door", "Citibank", "the post office"};
  const char* frames[][3] = {{"go to ", " then ", ""}, {"visit ", " and ", ""},
                             {"reach ", " exactly twice, then ", ""}, {"avoid ", " until you see ", ""}};
  std::vector<example> out;
  for (int f = 0; f < 4; ++f)
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) {
        if (i == j) continue;
        example e;
        e.text = frames[f][0];
        std::size_t b = e.text.size();
        e.text += names[i];
        e.spans.emplace_back(b, e.text.size());
        e.text += frames[f][1];
        b = e.text.size();
        e.text += names[j];
        e.spans.emplace_back(b, e.text.size());
        e.text += frames[f][2];
        out.push_back(std::move(e));
      }
  return out;
}

TEST(RerTagger, LearnsSpansAndRoundTrips) {
  auto corpus = tiny_corpus();
  train_report rep;
  tagger t = train(corpus, {.epochs = 5, .hash_bits = 16}, &rep);
  EXPECT_EQ(rep.num_examples, corpus.size());
  EXPECT_EQ(rep.num_misaligned, 0u);
  ASSERT_EQ(rep.epoch_token_error.size(), 5u);
  EXPECT_LT(rep.epoch_token_error.back(), rep.epoch_token_error.front());
  auto found = t.find("visit Panera Bread exactly twice, then the post office");
  EXPECT_EQ(texts(found), (std::vector<std::string>{"Panera Bread", "the post office"}));
  tagger u = tagger::deserialize(t.serialize());
  EXPECT_EQ(u.labels("go to the bank then Citibank"), t.labels("go to the bank then Citibank"));
  EXPECT_EQ(u.num_weights(), t.num_weights());
}

TEST(RerTagger, RejectsCorruptWeights) {
  EXPECT_THROW(tagger::deserialize("nonsense"), lang2ltl::error);
  std::string s = train(tiny_corpus(), {.epochs = 1, .hash_bits = 12}).serialize();
  EXPECT_THROW(tagger::deserialize(std::string_view(s).substr(0, s.size() - 3)), lang2ltl::error);
  EXPECT_THROW(load_tagger("/nonexistent/tagger.bin"), lang2ltl::error);
}

TEST(RerPronouns, LinkToTheNearestEarlierExpression) {
  std::string cmd = "go to the bank and then leave it, never visit Citibank";
  std::vector<span> spans = {{.begin = 6, .end = 14, .text = "the bank"},
                             {.begin = 46, .end = 54, .text = "Citibank"}};
  resolve_pronouns(cmd, spans);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[1].kind, span_kind::pronoun);
  EXPECT_EQ(spans[1].text, "it");
  EXPECT_EQ(spans[1].antecedent, 0);
  // The subject of a passive of going somewhere, and "except it", are places too.
  cmd = "visit the bank . only after it is visited , go to Citibank , otherwise it should not be "
        "visited , and it is important to visit nowhere except it";
  spans = {{.begin = 6, .end = 14, .text = "the bank"}, {.begin = 50, .end = 58, .text = "Citibank"}};
  resolve_pronouns(cmd, spans);
  ASSERT_EQ(spans.size(), 5u);
  EXPECT_EQ(spans[1].kind, span_kind::pronoun);
  EXPECT_EQ(spans[1].begin, cmd.find("it is visited"));
  EXPECT_EQ(spans[1].antecedent, 0);
  EXPECT_EQ(spans[3].begin, cmd.find("it should"));
  EXPECT_EQ(spans[3].antecedent, 2);
  EXPECT_EQ(spans[4].begin, cmd.rfind("it"));  // "it is important" is no place
  // "make it" with nothing before is not a pronoun of a place.
  std::vector<span> none;
  resolve_pronouns("make it to the bank", none);
  EXPECT_TRUE(none.empty());
}

TEST(RerCorpus, SplitHoldsOutHalf) {
  auto s = split_databases({"b", "a", "d", "c", "e"});
  EXPECT_EQ(s.train, (std::vector<std::string>{"a", "c", "e"}));
  EXPECT_EQ(s.held_out, (std::vector<std::string>{"b", "d"}));
}

std::string shipped_weights() { return std::string(L2L_SOURCE_DIR) + "/models/rer/tagger.bin"; }

/// The held-out evaluation set: lifted evaluation rows over the held-out cities.
std::vector<data::grounded_command> held_out_commands(int passes, std::uint64_t seed) {
  return held_out_commands(load_databases(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks"),
                           std::string(L2L_SHARED_DIR) +
                               "/data/lang2ltl_lifted/symbolic_batch12_noperm_pun.csv",
                           passes, seed);
}

/// RER accuracy (span sets exact) on held-out commands: tagger alone, and tagger + map check;
/// `verbose` prints the first misses.
std::pair<double, double> rer_accuracy(const tagger& t, const std::vector<data::grounded_command>& cmds,
                                       bool verbose) {
  const auto dbs = load_databases(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks");
  const auto res = reg::load_resources(std::string(L2L_SOURCE_DIR) + "/.cache/lexicon");
  int shown = 0;
  const auto acc = score_tagger(t, cmds, dbs, res, [&](const data::grounded_command& c,
                                                       const std::vector<span>& found) {
    if (!verbose || shown++ >= 30) return;
    std::fprintf(stderr, "MISS(map) %s\n   gold:", c.rec.text.c_str());
    for (auto [b, en] : to_example(c).spans)
      std::fprintf(stderr, " [%s]", c.rec.text.substr(b, en - b).c_str());
    std::fprintf(stderr, "\n   got: ");
    for (const auto& s : found)
      if (s.kind == span_kind::expression) std::fprintf(stderr, " [%s]", s.text.c_str());
    std::fprintf(stderr, "\n");
  });
  return {acc.alone, acc.with_map_check};
}

TEST(RerShipped, HeldOutCities) {
  tagger t = load_tagger(shipped_weights());
  auto cmds = held_out_commands(1, 4242);
  ASSERT_GT(cmds.size(), 500u);
  auto [alone, checked] = rer_accuracy(t, cmds, false);
  RecordProperty("tagger_alone", std::to_string(alone));
  RecordProperty("with_map", std::to_string(checked));
  EXPECT_GE(alone, 0.80);
  // The map check needs the lexicon and vectors for its grounding step (setup-lexicon.sh).
  const bool resources = std::filesystem::exists(std::string(L2L_SOURCE_DIR) + "/.cache/lexicon/vectors.bin");
  EXPECT_GE(checked, resources ? 0.975 : 0.90);
}

TEST(RerShipped, CountsConnectivesListsAndAttributes) {
  tagger t = load_tagger(shipped_weights());
  EXPECT_EQ(texts(t.find("visit Panera Bread exactly twice")), (std::vector<std::string>{"Panera Bread"}));
  EXPECT_EQ(texts(t.find("go to the office with the wooden door, then the table in the atrium")),
            (std::vector<std::string>{"the office with the wooden door", "the table in the atrium"}));
  EXPECT_EQ(texts(t.find("visit Dunkin' Donuts, 7-Eleven and Seoul Tofu House & Korean BBQ")),
            (std::vector<std::string>{"Dunkin' Donuts", "7-Eleven", "Seoul Tofu House & Korean BBQ"}));
  auto p = t.find("go to Stuart St @ Tremont St and then leave it");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].text, "Stuart St @ Tremont St");
  EXPECT_EQ(p[1].kind, span_kind::pronoun);
  EXPECT_EQ(p[1].antecedent, 0);
}

// A separator the tagger takes into a span is left out of it: the shipped tagger tags this
// colon as the start of the first place, and the lifted command lost its place to
// "locationsa" before.
TEST(RerShipped, SeparatorsStayOutOfNames) {
  tagger t = load_tagger(shipped_weights());
  EXPECT_EQ(texts(t.find("reach all the following locations: UPS, Bon-e-jour, Betsy Ross House "
                         "park, and the beauty salon")),
            (std::vector<std::string>{"UPS", "Bon-e-jour", "Betsy Ross House park",
                                      "the beauty salon"}));
  for (const auto& c : held_out_commands(1, 4242))
    for (const auto& s : t.find(c.rec.text)) {
      ASSERT_FALSE(s.text.empty()) << c.rec.text;
      EXPECT_EQ(std::string_view(",;:!?").find(s.text.front()), std::string_view::npos) << c.rec.text;
      EXPECT_EQ(std::string_view(",;:!?").find(s.text.back()), std::string_view::npos) << c.rec.text;
    }
}

// Retrains the shipped tagger with the recipe `lang2ltl train rer` uses (run: test_nlp
// --gtest_also_run_disabled_tests --gtest_filter='*TrainShipped*'); writes models/rer/tagger.bin.
TEST(RerShipped, DISABLED_TrainShipped) {
  const std::string res = std::string(L2L_SOURCE_DIR) + "/.cache/lexicon/";
  lexicon lex;
  embeddings vec;
  if (std::filesystem::exists(res + "lexicon.txt")) lex = load_lexicon(res + "lexicon.txt");
  if (std::filesystem::exists(res + "vectors.bin")) vec = load_embeddings(res + "vectors.bin");
  city_tagger_recipe recipe;
  recipe.training.on_epoch = [](int e, double err) {
    std::fprintf(stderr, "epoch %d token error %.5f\n", e, err);
  };
  city_tagger_report rep;
  tagger t = train_city_tagger(std::string(L2L_SHARED_DIR) + "/data/osm_landmarks",
                               std::string(L2L_SHARED_DIR) + "/data/maps",
                               std::string(L2L_SHARED_DIR) +
                                   "/data/lang2ltl_lifted/symbolic_batch12_noperm_pun.csv",
                               vec, lex, recipe, &rep);
  std::fprintf(stderr, "commands %zu tokens %zu misaligned %zu weights %zu\n", rep.commands,
               rep.training.num_tokens, rep.training.num_misaligned, t.num_weights());
  std::filesystem::create_directories(std::filesystem::path(shipped_weights()).parent_path());
  save_tagger(t, shipped_weights());
  auto held = held_out_commands(2, 4242);
  auto [alone, checked] = rer_accuracy(t, held, true);
  std::fprintf(stderr, "held-out RER: tagger alone %.4f, with map check %.4f (%zu commands)\n",
               alone, checked, held.size());
  std::size_t ok = 0;
  int shown = 0;
  for (const auto& c : held) {
    auto e = to_example(c);
    auto found = t.find(c.rec.text);
    bool good = same_spans(found, e.spans);
    ok += good;
    if (!good && shown++ < 0) {
      std::fprintf(stderr, "MISS %s\n   gold:", c.rec.text.c_str());
      for (auto [b, en] : e.spans) std::fprintf(stderr, " [%s]", c.rec.text.substr(b, en - b).c_str());
      std::fprintf(stderr, "\n   got: ");
      for (const auto& s : found)
        if (s.kind == span_kind::expression) std::fprintf(stderr, " [%s]", s.text.c_str());
      std::fprintf(stderr, "\n");
    }
  }
  std::fprintf(stderr, "held-out RER accuracy %.4f (%zu / %zu)\n",
               static_cast<double>(ok) / static_cast<double>(held.size()), ok, held.size());
}

}  // namespace
}  // namespace lang2ltl::nlp::rer
