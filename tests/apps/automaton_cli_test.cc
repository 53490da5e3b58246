// SPDX-License-Identifier: MIT
// `lang2ltl automaton`: HOA, dot, stats (text and JSON), --ba, errors.
#include "apps/cli_runner.hh"
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

lang2ltl::test::cli_result run_cli(const std::string& args) { return lang2ltl::test::run_lang2ltl(args + " 2>&1"); }

TEST(AutomatonCli, StatsJson) {
  auto r = run_cli("automaton '& F a & F b F c' --stats --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("states"), 8);
  EXPECT_EQ(j.at("acceptance_sets"), 1);
  EXPECT_GE(j.at("edges").get<int>(), 8);
  r = run_cli("automaton 'GFa & GFb' --stats --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("states"), 1);
  EXPECT_EQ(nlohmann::json::parse(r.out).at("acceptance_sets"), 2);
}

TEST(AutomatonCli, StatsTextAndBa) {
  auto r = run_cli("automaton 'GFa & GFb' --stats");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("states: 1\n"), std::string::npos) << r.out;
  r = run_cli("automaton 'GFa & GFb' --stats --json --ba");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("acceptance_sets"), 1);
  EXPECT_GE(j.at("states").get<int>(), 2);
}

TEST(AutomatonCli, HoaAndDot) {
  auto r = run_cli("automaton 'a U b'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("HOA: v1\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("AP: 2 \"a\" \"b\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--END--"), std::string::npos);
  EXPECT_EQ(run_cli("automaton 'a U b' --hoa").out, r.out);
  r = run_cli("automaton --lbt 'U a b' --dot");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("digraph", 0), 0u) << r.out;
}

TEST(AutomatonCli, Errors) {
  EXPECT_EQ(run_cli("automaton 'F ('").status, 2);
  EXPECT_EQ(run_cli("automaton").status, 2);
  EXPECT_EQ(run_cli("automaton a --hoa --dot").status, 2);
}

}  // namespace
