// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/lifted.hh"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lang2ltl/data/splits.hh"

namespace lang2ltl::eval {
namespace {

data::split_row row(std::string pattern, int n, std::string ltl, std::string out, bool ok) {
  data::split_row r;
  r.pattern_type = std::move(pattern);
  r.nprops = n;
  r.ltl = std::move(ltl);
  r.t5_tcd_output = std::move(out);
  r.t5_tcd_correct = ok;
  r.utterance = "go to a";
  return r;
}

std::vector<data::split_row> read_split(const std::string& name) {
  const std::string path =
      std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted/splits/" + name + ".test.tsv.gz";
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f) << path;
  std::string gz((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto rows = data::parse_split_tsv(data::gunzip(gz));
  EXPECT_TRUE(rows.ok()) << rows.message();
  return rows.value;
}

TEST(MeanStddev, Population) {
  std::vector<double> xs{2, 4, 4, 4, 5, 5, 7, 9};
  auto [m, sd] = mean_stddev(xs);
  EXPECT_DOUBLE_EQ(m, 5.0);
  EXPECT_DOUBLE_EQ(sd, 2.0);
  auto [m0, sd0] = mean_stddev({});
  EXPECT_EQ(m0, 0.0);
  EXPECT_EQ(sd0, 0.0);
}

TEST(EvaluateSplit, TalliesBreakdownsAndDisagreements) {
  std::vector<data::split_row> rows{
      row("visit", 2, "& F a F b", "& F b F a", true),
      row("visit", 2, "& F a F c", "& G F a G F c", false),
      row("visit", 1, "F a", "F a", false),  // the column is wrong here on purpose
      row("global_avoidance", 1, "G ! a", "G !", false),
  };
  auto source = paper_replay_source();
  EXPECT_TRUE(source.is_paper_replay);
  auto preds = source.predict("utt_0.2_0", rows);
  ASSERT_EQ(preds.size(), 4u);
  EXPECT_EQ(preds[1], "& G F a G F c");
  scorer s;
  error_classifier c;
  auto r = evaluate_split("utt_0.2_0", rows, preds, true, s, c);
  EXPECT_EQ(r.protocol, data::holdout::utterance);
  EXPECT_EQ(r.total.rows, 4u);
  EXPECT_EQ(r.total.correct, 2u);
  EXPECT_EQ(r.total.paper_correct, 1u);
  EXPECT_EQ(r.by_pattern.at("visit").rows, 3u);
  EXPECT_EQ(r.by_pattern.at("visit").correct, 2u);
  EXPECT_EQ(r.by_nprops.at(1).rows, 2u);
  EXPECT_EQ(r.errors.at(error_category::misclassified_type), 1u);
  EXPECT_EQ(r.errors.at(error_category::syntax_error), 1u);
  EXPECT_EQ(r.checked_rows, 4u);
  ASSERT_EQ(r.num_disagreements, 1u);
  ASSERT_EQ(r.disagreements.size(), 1u);
  EXPECT_EQ(r.disagreements[0].line, 4u);  // header is line 1, third row is line 4
  EXPECT_TRUE(r.disagreements[0].ours);
  EXPECT_FALSE(r.disagreements[0].column);

  // Without the column check nothing is compared.
  auto r2 = evaluate_split("ltl_type_3_42_fold1", rows, preds, false, s, c);
  EXPECT_EQ(r2.protocol, data::holdout::type);
  EXPECT_EQ(r2.checked_rows, 0u);
  EXPECT_EQ(r2.num_disagreements, 0u);

  std::vector<std::string> too_few{"F a"};
  EXPECT_THROW(evaluate_split("utt_0.2_0", rows, too_few, true, s, c), std::invalid_argument);
}

TEST(EvaluateSplit, TranslatorSource) {
  std::vector<std::string> splits_seen;
  auto source = translator_source("echo", [&](std::string_view split) -> translator {
    splits_seen.emplace_back(split);
    return [](std::string_view cmd) { return cmd == "go to a" ? "F a" : "G a"; };
  });
  EXPECT_FALSE(source.is_paper_replay);
  std::vector<data::split_row> rows{row("visit", 1, "F a", "", true)};
  auto p = source.predict("utt_0.2_1", rows);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "F a");
  ASSERT_EQ(splits_seen.size(), 1u);
  EXPECT_EQ(splits_seen[0], "utt_0.2_1");
}

TEST(Summarize, MeansAndRowWeighted) {
  split_result a, b, c;
  a.name = "utt_0.2_0";
  a.protocol = data::holdout::utterance;
  for (int i = 0; i < 10; ++i) a.total.add(i < 9, i < 8);  // 90 %, paper 80 %
  b.name = "utt_0.2_1";
  b.protocol = data::holdout::utterance;
  for (int i = 0; i < 30; ++i) b.total.add(i < 15, i < 30);  // 50 %, paper 100 %
  c.name = "ltl_type_3_42_fold0";
  c.protocol = data::holdout::type;
  c.total.add(false, false);
  std::vector<split_result> all{a, b, c};
  auto s = summarize(all);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].protocol, data::holdout::utterance);
  EXPECT_DOUBLE_EQ(s[0].mean, 70.0);
  EXPECT_DOUBLE_EQ(s[0].stddev, 20.0);
  EXPECT_DOUBLE_EQ(s[0].total.accuracy(), 60.0);  // 24 of 40
  EXPECT_DOUBLE_EQ(s[0].paper_mean, 90.0);
  EXPECT_DOUBLE_EQ(s[0].total.paper_accuracy(), 95.0);
  EXPECT_EQ(s[1].protocol, data::holdout::type);
  EXPECT_EQ(s[1].splits.size(), 1u);
}

// The proof of the scorer on a subset: our verdict on the paper model's logged output agrees
// with t5_tcd_correct on every row. (The full 152,935-row check is `test_eval_slow`.)
void expect_full_agreement(const std::string& split, std::size_t first, std::size_t count) {
  auto rows = read_split(split);
  ASSERT_GE(rows.size(), first + count);
  std::vector<data::split_row> subset(rows.begin() + first, rows.begin() + first + count);
  auto source = paper_replay_source();
  auto preds = source.predict(split, subset);
  scorer s({.threads = 2});
  error_classifier c;
  auto r = evaluate_split(split, subset, preds, true, s, c, {.max_disagreements = 20});
  EXPECT_EQ(r.checked_rows, count);
  for (const auto& d : r.disagreements) {
    ADD_FAILURE() << split << " line " << d.line << ": prediction \"" << d.prediction
                  << "\" gold \"" << d.gold << "\": ours " << d.ours << ", column " << d.column;
  }
  EXPECT_EQ(r.num_disagreements, 0u);
  EXPECT_EQ(r.total.correct, r.total.paper_correct);
  EXPECT_GT(r.total.correct, 0u);
  EXPECT_LT(r.total.correct, count);  // the subset has wrong rows too, so both verdicts occur
}

TEST(PaperReplay, AgreesWithColumnOnUtteranceSubset) {
  expect_full_agreement("utt_0.2_0", 0, 2000);
}

TEST(PaperReplay, AgreesWithColumnOnTypeHoldoutSubset) {
  expect_full_agreement("ltl_type_3_42_fold1", 0, 1540);
}

}  // namespace
}  // namespace lang2ltl::eval

namespace lang2ltl::eval {
namespace {

// The whole proof: all 15 splits, 152,935 rows. Every verdict agrees with t5_tcd_correct and
// the row-weighted accuracies are the published 92.0 / 75.2 / 8.3 % to within 0.1 point.
TEST(PaperReplay, AllSplitsReproduceThePublishedAccuracies) {
  scorer s({.threads = 2});
  error_classifier c;
  auto source = paper_replay_source();
  std::vector<split_result> results;
  std::size_t rows = 0;
  for (const auto& name : data::split_names()) {
    auto split_rows = read_split(name);
    auto preds = source.predict(name, split_rows);
    results.push_back(
        evaluate_split(name, split_rows, preds, true, s, c, {.max_disagreements = 10}));
    rows += results.back().checked_rows;
    for (const auto& d : results.back().disagreements) {
      ADD_FAILURE() << name << " line " << d.line << ": \"" << d.prediction << "\" vs \"" << d.gold
                    << "\": ours " << d.ours << ", column " << d.column;
    }
    EXPECT_EQ(results.back().num_disagreements, 0u) << name;
  }
  EXPECT_EQ(rows, 152935u);
  auto summary = summarize(results);
  ASSERT_EQ(summary.size(), 3u);
  const double published[] = {92.0, 75.2, 8.3};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(summary[i].total.accuracy(), published[i], 0.1)
        << data::to_string(summary[i].protocol);
    EXPECT_EQ(summary[i].splits.size(), 5u);
  }
}

}  // namespace
}  // namespace lang2ltl::eval
