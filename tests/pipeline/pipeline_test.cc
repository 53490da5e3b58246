// SPDX-License-Identifier: MIT
// The pipeline with the shipped models: lifting (letters by first mention, articles, pronouns,
// the same landmark named twice), grounding outcomes (grounded, ambiguous, unknown), the
// grounded formula, bad input, batches in order, and the other reading of an unsure translation.
#include "lang2ltl/pipeline/pipeline.hh"

#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/pipeline/json.hh"
#include <nlohmann/json.hpp>

namespace {

namespace pl = lang2ltl::pipeline;
using lang2ltl::error;

std::shared_ptr<const pl::components> shipped() {
  static auto parts = std::make_shared<const pl::components>(
      pl::load_components(pl::default_component_paths(L2L_SOURCE_DIR)));
  return parts;
}

const pl::prepared_map& house() {
  static const pl::prepared_map m = [] {
    std::ifstream in(std::string(L2L_SHARED_DIR) + "/data/maps/indoor_house.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto parsed = lang2ltl::maps::parse_semantic_map(text);
    EXPECT_TRUE(parsed.ok()) << parsed.message();
    return pl::prepared_map(std::move(parsed.value), shipped()->grounding);
  }();
  return m;
}

std::vector<std::string> placeholders(const pl::translation& t) {
  std::vector<std::string> out;
  for (const auto& p : t.places) out.push_back(p.placeholder);
  return out;
}

TEST(Pipeline, WithoutAMapPlacesAreNamedAfterTheirText) {
  pl::pipeline p(shipped());
  auto t = p.translate("go to the bank then the post office");
  ASSERT_EQ(t.places.size(), 2u);
  EXPECT_EQ(t.lifted_command, "go to a then b");
  EXPECT_EQ(t.places[0].landmark, "bank");
  EXPECT_EQ(t.places[0].proposition, "bank");
  EXPECT_EQ(t.places[1].proposition, "post_office");
  ASSERT_TRUE(t.grounded());
  // The grounded formula is the lifted one with a -> bank, b -> post_office.
  auto lifted = lang2ltl::ltl::parse_lbt(t.lifted.ltl);
  ASSERT_TRUE(lifted.ok());
  std::string expect = t.lifted.ltl;
  std::string got = lang2ltl::ltl::to_lbt(*t.formula);
  for (auto& [letter, prop] : std::vector<std::pair<char, std::string>>{{'a', "bank"}, {'b', "post_office"}}) {
    for (std::size_t i = 0; i < expect.size(); ++i) {
      const bool alone = (i == 0 || expect[i - 1] == ' ') && (i + 1 == expect.size() || expect[i + 1] == ' ');
      if (expect[i] == letter && alone) {
        expect.replace(i, 1, prop);
        i += prop.size();
      }
    }
  }
  EXPECT_EQ(got, lang2ltl::ltl::to_lbt(lang2ltl::ltl::parse_lbt(expect).value));
  EXPECT_EQ(t.propositions.at("post_office"), "post office");
  EXPECT_FALSE(t.explanation.empty());
}

TEST(Pipeline, TheArticleABeforeAPlaceIsNotALetter) {
  pl::pipeline p(shipped());
  auto t = p.translate("find a sofa, then go to the bookshelf", &house());
  ASSERT_EQ(t.places.size(), 2u) << t.lifted_command;
  EXPECT_EQ(t.places[0].landmark, "couch");
  EXPECT_EQ(t.places[1].landmark, "bookshelf");
  EXPECT_EQ(t.lifted_command, "find a, then go to b");
}

TEST(Pipeline, OneLandmarkNamedTwiceGetsOneLetter) {
  pl::pipeline p(shipped());
  auto t = p.translate("go to the couch, then the bookshelf, then the sofa", &house());
  ASSERT_EQ(t.places.size(), 3u);
  EXPECT_EQ(placeholders(t), (std::vector<std::string>{"a", "b", "a"}));
  EXPECT_EQ(t.lifted_command, "go to a, then b, then a");
}

TEST(Pipeline, PronounsTakeTheirAntecedentsLetter) {
  pl::pipeline p(shipped());
  auto t = p.translate("go to the kitchen counter and then leave it", &house());
  ASSERT_EQ(t.places.size(), 2u);
  EXPECT_EQ(t.places[1].span.kind, lang2ltl::nlp::rer::span_kind::pronoun);
  EXPECT_EQ(t.places[1].landmark, "kitchen counter");
  EXPECT_EQ(t.lifted_command, "go to a and then leave a");
}

TEST(Pipeline, TwoEquallyGoodLandmarksAreAmbiguousAndGiveNoFormula) {
  pl::pipeline p(shipped());
  auto t = p.translate("go to the desk", &house());
  ASSERT_EQ(t.places.size(), 1u);
  EXPECT_EQ(t.places[0].status, pl::place_status::ambiguous);
  EXPECT_EQ(t.places[0].candidates.size(), 2u);
  EXPECT_FALSE(t.grounded());
  EXPECT_TRUE(t.explanation.empty());
  EXPECT_FALSE(t.warnings.empty());
  auto j = nlohmann::json::parse(pl::translation_json(t));
  EXPECT_TRUE(j["ltl"].is_null());
  EXPECT_EQ(j["grounding"], "ambiguous");
}

TEST(Pipeline, APlaceTheMapLacksIsNotGuessed) {
  pl::pipeline p(shipped());
  auto t = p.translate("go to the swimming pool", &house());
  EXPECT_FALSE(t.grounded());
  EXPECT_FALSE(t.warnings.empty());
}

TEST(Pipeline, AttributesGround) {
  pl::pipeline p(shipped());
  auto t = p.translate("visit the white metal desk", &house());
  ASSERT_EQ(t.places.size(), 1u);
  EXPECT_EQ(t.places[0].landmark, "desk B");
  ASSERT_TRUE(t.grounded());
  EXPECT_EQ(lang2ltl::ltl::to_lbt(*t.formula), "F desk_b");
  ASSERT_TRUE(t.places[0].runner_up.has_value());
  EXPECT_GT(t.places[0].margin, 0);
}

TEST(Pipeline, BadCommandsAreInputErrors) {
  pl::pipeline p(shipped());
  auto kind_of = [&](const std::string& command) {
    try {
      p.translate(command, &house());
    } catch (const error& e) {
      return e.which();
    }
    return error::kind::internal;
  };
  EXPECT_EQ(kind_of(""), error::kind::input);
  EXPECT_EQ(kind_of("   \t "), error::kind::input);
  EXPECT_EQ(kind_of("go to the caf\xc3"), error::kind::input);
  EXPECT_EQ(kind_of(std::string(5000, 'x')), error::kind::input);
}

// A batch translates its requests in groups of four (their lifted commands encoded together):
// each answer must be byte for byte the one the command gets alone, and a bad request fails
// alone, wherever it falls in a group.
TEST(Pipeline, BatchesKeepTheOrderAndFlagBadLines) {
  pl::pipeline p(shipped());
  std::vector<pl::pipeline::request> reqs{{"go to the couch", &house()},
                                         {"", &house()},
                                         {"go to the bookshelf then the table", &house()},
                                         {"go to the bank", nullptr},
                                         {"always avoid the table and visit the couch twice", &house()},
                                         {"go to the caf\xc3", &house()},
                                         {"   ", nullptr},
                                         {"go to the bookshelf, then the couch, and in addition "
                                          "never go to the table", &house()},
                                         {"visit the couch", &house()},
                                         {"go to the post office after the bank", nullptr}};
  const std::vector<bool> bad{false, true, false, false, false, true, true, false, false, false};
  for (unsigned threads : {1u, 2u}) {
    std::vector<bool> failed;
    auto out = p.translate_batch(reqs, threads, &failed);
    ASSERT_EQ(out.size(), reqs.size());
    EXPECT_EQ(failed, bad);
    for (std::size_t i = 0; i < reqs.size(); ++i) {
      if (bad[i]) {
        EXPECT_EQ(out[i].command, reqs[i].command);
        EXPECT_EQ(out[i].warnings.size(), 1u) << i;
        continue;
      }
      auto one = p.translate(reqs[i].command, reqs[i].map);
      EXPECT_EQ(pl::translation_json(out[i]), pl::translation_json(one)) << i;
    }
  }
}

TEST(Pipeline, AnotherReadingCloseToTheBestIsReportedWithItsReadBack) {
  // unsure_margin decides: at 0 nothing is flagged; with a wide margin the best other reading of
  // another language is reported, read back, warned about and written to JSON.
  const std::string command = "go to the kitchen counter then the bookshelf";
  pl::pipeline_options never;
  never.unsure_margin = 0;
  const auto quiet = pl::pipeline(shipped(), never).translate(command, &house());
  ASSERT_TRUE(quiet.grounded());
  EXPECT_FALSE(quiet.other_reading);
  ASSERT_FALSE(quiet.lifted.alternatives.empty());  // beam 4 finishes more than one program

  pl::pipeline_options wide;
  wide.unsure_margin = 1000;
  const auto t = pl::pipeline(shipped(), wide).translate(command, &house());
  ASSERT_TRUE(t.grounded());
  ASSERT_TRUE(t.other_reading);
  EXPECT_TRUE(*t.formula == *quiet.formula);  // the answer itself is the same
  EXPECT_GE(t.other_reading->margin, 0.f);
  EXPECT_FALSE(t.other_reading->explanation.empty());
  lang2ltl::automata::language_checker checker;
  EXPECT_FALSE(checker.are_equivalent(t.other_reading->formula, *t.formula));
  // every proposition of the other reading is a place of the command
  for (auto ap : t.other_reading->formula.atomic_propositions())
    EXPECT_TRUE(t.propositions.count(ap.ap_name())) << ap.ap_name();
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_NE(t.warnings.back().find(t.other_reading->explanation), std::string::npos);
  const auto j = nlohmann::json::parse(pl::translation_json(t));
  EXPECT_EQ(j["other_reading"]["explanation"], t.other_reading->explanation);
  EXPECT_TRUE(j["lifted"]["alternatives"].is_array());
  EXPECT_TRUE(nlohmann::json::parse(pl::translation_json(quiet))["other_reading"].is_null());

  // the default margin flags only readings closer than it
  const auto d = pl::pipeline(shipped()).translate(command, &house());
  if (d.other_reading) {
    EXPECT_LT(d.other_reading->margin, pl::pipeline_options{}.unsure_margin);
  }
}

// A reading that only forbids places is questioned exactly when the command has no word of
// negation or avoidance: an avoidance said with one never is; a permission or a visit is
// whenever the model reads it as an avoidance, and not otherwise.
TEST(Pipeline, AReadingThatOnlyForbidsIsQuestionedWhenTheCommandForbidsNothing) {
  const auto questioned = [](const pl::translation& t) {
    return std::any_of(t.warnings.begin(), t.warnings.end(), [](const std::string& w) {
      return w.rfind("the reading only forbids places", 0) == 0;
    });
  };
  const auto only_forbids = [](const pl::translation& t) {
    return t.pattern_shape != "unknown" && !t.patterns.empty() &&
           std::all_of(t.patterns.begin(), t.patterns.end(), [](const std::string& p) {
             return p.rfind("global_avoidance(", 0) == 0;
           });
  };
  const pl::pipeline p(shipped());
  const auto said = p.translate("never go to the couch or the table", &house());
  ASSERT_TRUE(said.grounded());
  EXPECT_TRUE(only_forbids(said)) << said.lifted.ltl;
  EXPECT_FALSE(questioned(said));
  for (const char* c : {"you can go to the couch or the table", "you may visit the bookshelf",
                        "go to the couch and the table", "visit the door"}) {
    const auto t = p.translate(c, &house());
    ASSERT_TRUE(t.grounded()) << c;
    EXPECT_EQ(questioned(t), only_forbids(t)) << c << ": " << t.lifted.ltl;
  }
}

// A command read clause by clause says so: the clauses, the sentence's own reading read back
// in a warning, and both in the JSON answer.
// (which of the candidates the shipped default reads clause by clause depends on its training
// draw: the test takes the first it does; add one when it reads them all whole)
TEST(Pipeline, AClauseByClauseReadingIsReadBackAsAWarning) {
  const std::string candidates[] = {
      "go to the kitchen counter then the bookshelf, and every time you reach the kitchen "
      "counter, go to the bookshelf at the next step",
      "go to the kitchen counter then the bookshelf, and whenever you visit the kitchen "
      "counter, go to the bookshelf right after",
      "go to the kitchen counter, then the bookshelf, and once you have been to the bookshelf, "
      "never visit the kitchen counter again",
      "go to the kitchen counter, then the bookshelf, and once you have visited the kitchen "
      "counter, never go to the bookshelf after that",
  };
  std::string command;
  for (const auto& c : candidates) {
    if (!pl::pipeline(shipped()).translate(c, &house()).lifted.clauses.empty()) {
      command = c;
      break;
    }
  }
  ASSERT_FALSE(command.empty()) << "the shipped default reads every candidate whole";
  const auto t = pl::pipeline(shipped()).translate(command, &house());
  ASSERT_TRUE(t.grounded());
  ASSERT_EQ(t.lifted.clauses.size(), 2u);
  const auto warning = std::find_if(t.warnings.begin(), t.warnings.end(), [](const std::string& w) {
    return w.rfind("read clause by clause", 0) == 0;
  });
  ASSERT_NE(warning, t.warnings.end());
  EXPECT_NE(warning->find("kitchen counter"), std::string::npos) << *warning;
  const auto j = nlohmann::json::parse(pl::translation_json(t));
  EXPECT_EQ(j["lifted"]["clauses"].size(), 2u);
  EXPECT_EQ(j["lifted"]["sentence_ltl"], t.lifted.sentence_ltl);
  EXPECT_TRUE(j["lifted"]["sentence_margin"].is_number());
  // read whole, nothing of it
  const auto whole = pl::pipeline(shipped(), {.decode = {.clause_margin = 0}}).translate(command, &house());
  EXPECT_TRUE(whole.lifted.clauses.empty());
  EXPECT_TRUE(nlohmann::json::parse(pl::translation_json(whole))["lifted"]["sentence_ltl"].is_null());
  EXPECT_FALSE(*whole.formula == *t.formula);
}

}  // namespace
