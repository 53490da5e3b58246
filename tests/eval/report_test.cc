// SPDX-License-Identifier: MIT
#include "lang2ltl/eval/report.hh"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace lang2ltl::eval {
namespace {

lifted_report sample() {
  lifted_report r;
  r.source = "test source";
  r.paper_replay = true;
  split_result s;
  s.name = "utt_0.2_0";
  s.protocol = data::holdout::utterance;
  for (int i = 0; i < 4; ++i) {
    s.total.add(i < 3, i < 3);
    s.by_pattern[i < 2 ? "visit" : "wait"].add(i < 3, i < 3);
    s.by_nprops[i < 2 ? 1 : 2].add(i < 3, i < 3);
  }
  s.errors[error_category::unknown_template] = 1;
  s.checked_rows = 4;
  s.num_disagreements = 1;
  s.disagreements.push_back({5, "U! a | b", "U ! a b", false, true, true});
  r.splits.push_back(s);
  r.protocols = summarize(r.splits);
  r.prov.command = "lang2ltl eval lifted --split utt_0.2_0";
  r.prov.threads = 2;
  return r;
}

TEST(Report, PublishedFigures) {
  EXPECT_DOUBLE_EQ(published_paper_accuracy(data::holdout::utterance), 92.0);
  EXPECT_DOUBLE_EQ(published_paper_accuracy(data::holdout::formula), 75.2);
  EXPECT_DOUBLE_EQ(published_paper_accuracy(data::holdout::type), 8.3);
}

TEST(Report, Markdown) {
  std::ostringstream os;
  print_markdown(os, sample());
  const auto md = os.str();
  EXPECT_NE(md.find("# Lifted translation evaluation"), std::string::npos);
  EXPECT_NE(md.find("| utterance | 1 | 4 | 75.00 | 75.00 ± 0.00 | 75.00 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("agrees with the `t5_tcd_correct` column on 3 of 4 rows"), std::string::npos);
  // The disagreement row, with the '|' of the formula escaped for Markdown.
  EXPECT_NE(md.find("| utt_0.2_0 | 5 | `U! a \\| b` |"), std::string::npos) << md;
  EXPECT_NE(md.find("| unknown template | 1 | 100.00 |"), std::string::npos);
}

TEST(Report, JsonHasEveryFigure) {
  auto j = nlohmann::json::parse(to_json(sample()));
  EXPECT_EQ(j["format"], "lang2ltl-eval-lifted");
  ASSERT_EQ(j["protocols"].size(), 1u);
  EXPECT_EQ(j["protocols"][0]["protocol"], "utterance");
  EXPECT_DOUBLE_EQ(j["protocols"][0]["total"]["accuracy"].get<double>(), 75.0);
  EXPECT_EQ(j["protocols"][0]["by_pattern"]["visit"]["rows"], 2);
  EXPECT_EQ(j["protocols"][0]["errors"]["unknown_template"], 1);
  EXPECT_EQ(j["splits"][0]["disagreements"][0]["prediction"], "U! a | b");
  EXPECT_EQ(j["provenance"]["threads"], 2);
}

TEST(Report, GnuplotScripts) {
  auto charts = lifted_charts(sample());
  ASSERT_EQ(charts.size(), 3u);  // by pattern, by nprops, error categories
  EXPECT_EQ(charts[0].name, "accuracy_by_pattern_utterance");
  EXPECT_EQ(charts[1].name, "accuracy_by_nprops_utterance");
  EXPECT_EQ(charts[2].name, "error_categories");
  EXPECT_NE(charts[0].body.find("\"visit\" 100.00 100.00"), std::string::npos) << charts[0].body;
  EXPECT_NE(charts[0].body.find("\"wait\" 50.00 50.00"), std::string::npos);
  auto script = gnuplot_script(charts[0], "/tmp/x \"1\".png");
  EXPECT_EQ(script.rfind("set terminal pngcairo", 0), 0u);
  EXPECT_NE(script.find("set output \"/tmp/x \\\"1\\\".png\""), std::string::npos) << script;
}

}  // namespace
}  // namespace lang2ltl::eval
