// SPDX-License-Identifier: MIT
// `lang2ltl eval`: the lifted replay on a real split (report files, the scorer check, exit
// codes), the model source's clear refusal, bad arguments, and grounded scoring of JSONL files.
#include "apps/cli_runner.hh"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

lang2ltl::test::cli_result run_eval_cli(const std::string& args) {
  return lang2ltl::test::run_lang2ltl(args + " 2>&1 </dev/null");
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

struct temp_dir {
  fs::path path;

  temp_dir() {
    char tmpl[] = "/tmp/l2l_eval_cli_XXXXXX";
    path = ::mkdtemp(tmpl);
  }

  ~temp_dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string data_arg() {
  return " --data '" + std::string(L2L_SHARED_DIR) + "/data'";
}

TEST(EvalCli, LiftedReplayWritesReportsAndPassesTheCheck) {
  temp_dir t;
  auto r = run_eval_cli(
      "eval lifted --source paper --split ltl_type_3_42_fold1 --threads 2"
      " --no-progress --no-charts --check --out '"
      + t.path.string() + "'" + data_arg());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("type"), std::string::npos) << r.out;
  const auto md = slurp(t.path / "report.md");
  EXPECT_NE(md.find("agrees with the `t5_tcd_correct` column on 1540 of 1540 rows"),
            std::string::npos)
      << md;
  auto j = nlohmann::json::parse(slurp(t.path / "report.json"));
  ASSERT_EQ(j["splits"].size(), 1u);
  EXPECT_EQ(j["splits"][0]["name"], "ltl_type_3_42_fold1");
  EXPECT_EQ(j["splits"][0]["total"]["rows"], 1540);
  EXPECT_EQ(j["splits"][0]["checked_rows"], 1540);
  EXPECT_EQ(j["splits"][0]["num_disagreements"], 0);
  // The paper model's row count on this split: 380 of 1540 correct.
  EXPECT_EQ(j["splits"][0]["total"]["correct"], 380);
  EXPECT_EQ(j["splits"][0]["total"]["paper_correct"], 380);
  EXPECT_FALSE(fs::exists(t.path / "charts"));
}

TEST(EvalCli, LiftedMarkdownOnStdoutAndJson) {
  auto r = run_eval_cli("eval lifted --split ltl_type_3_42_fold1 --no-progress" + data_arg());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("# Lifted translation evaluation"), std::string::npos);
  EXPECT_NE(r.out.find("| ltl_type_3_42_fold1 | type | 1540 | 24.68 | 24.68 | 0 |"),
            std::string::npos)
      << r.out;
  r = run_eval_cli("eval lifted --split ltl_type_3_42_fold1 --no-progress --json" + data_arg());
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["protocols"][0]["protocol"], "type");
}

TEST(EvalCli, ChartsArePngFiles) {
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no gnuplot";
  temp_dir t;
  auto r = run_eval_cli("eval lifted --split ltl_type_3_42_fold1 --no-progress --out '"
                        + t.path.string() + "'" + data_arg());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* name :
       {"accuracy_by_pattern_type", "accuracy_by_nprops_type", "error_categories"}) {
    const auto png = t.path / "charts" / (std::string(name) + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(slurp(png).substr(1, 3), "PNG") << png;
    EXPECT_TRUE(fs::exists(t.path / "charts" / (std::string(name) + ".gp")));
  }
}

TEST(EvalCli, ModelSourceWithoutModelSaysSo) {
  // A project home with no models folder: the split's shipped model is missing.
  temp_dir home;
  ::setenv("LANG2LTL_HOME", home.path.c_str(), 1);
  auto r = run_eval_cli("eval lifted --source model --split ltl_type_3_42_fold1" + data_arg());
  ::unsetenv("LANG2LTL_HOME");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no shipped model for split ltl_type_3_42_fold1"), std::string::npos)
      << r.out;
}

TEST(EvalCli, BadArguments) {
  auto r = run_eval_cli("eval lifted --split utt_0.3_0" + data_arg());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("unknown split 'utt_0.3_0'"), std::string::npos) << r.out;
  r = run_eval_cli("eval lifted --source gpt");
  EXPECT_EQ(r.status, 2) << r.out;
  r = run_eval_cli("eval lifted --split utt_0.2_0 --data /nonexistent/data");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/data"), std::string::npos) << r.out;
  r = run_eval_cli("eval");
  EXPECT_EQ(r.status, 2) << r.out;
}

TEST(EvalCli, Grounded) {
  temp_dir t;
  {
    std::ofstream g(t.path / "gold.jsonl");
    g << R"({"text":"go to the desk","ltl":"F \"desk A\"","pattern_type":"visit",)"
      << R"("spans":[{"begin":6,"end":14,"prop":"a"}],"groundings":{"a":"desk A"}})"
      << "\n";
    g << R"({"text":"avoid the door","ltl":"G ! door","pattern_type":"global_avoidance",)"
      << R"("spans":[{"begin":6,"end":14,"prop":"a"}],"groundings":{"a":"door"}})"
      << "\n";
    std::ofstream p(t.path / "pred.jsonl");
    p << R"({"command":"go to the desk","ltl":"F desk_a","spans":[{"start":6,"end":14,"landmark":"desk A"}]})"
      << "\n";
    p << R"({"command":"avoid the door","ltl":"F door","spans":[{"start":10,"end":14,"landmark":"door"}]})"
      << "\n";
  }
  auto r = run_eval_cli("eval grounded '" + (t.path / "gold.jsonl").string() + "' --predictions '"
                        + (t.path / "pred.jsonl").string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["total"]["commands"], 2);
  EXPECT_EQ(j["total"]["rer_correct"], 1);
  EXPECT_EQ(j["total"]["reg_correct"], 1);
  EXPECT_EQ(j["total"]["system_correct"], 1);
  // Without predictions: a clear message.
  r = run_eval_cli("eval grounded '" + (t.path / "gold.jsonl").string() + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--predictions"), std::string::npos) << r.out;
  // A malformed gold file names its line.
  {
    std::ofstream g(t.path / "bad.jsonl");
    g << "{\"text\":\"x\",\"ltl\":\"F a\"}\n{oops\n";
  }
  r = run_eval_cli("eval grounded '" + (t.path / "bad.jsonl").string() + "' --predictions '"
                   + (t.path / "pred.jsonl").string() + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("line 2"), std::string::npos) << r.out;
}

}  // namespace
