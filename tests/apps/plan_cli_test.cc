// SPDX-License-Identifier: MIT
// `lang2ltl plan` end to end: JSON fields, exit codes, and messages for bad input.
#include "apps/cli_runner.hh"
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

namespace {

// Runs `lang2ltl plan ARGS`; the output holds stderr too unless with_stderr is false.
lang2ltl::test::cli_result run_cli(const std::string& args, bool with_stderr = true) {
  return lang2ltl::test::run_lang2ltl("plan " + args + (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

std::string house() { return std::string(L2L_SHARED_DIR) + "/data/maps/indoor_house.json"; }

std::string temp_file(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() / ("l2l_plan_cli_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

TEST(PlanCli, PlanAsJson) {
  auto r = run_cli("--map " + house() + " --ltl 'F desk_a & F couch' --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "plan");
  ASSERT_TRUE(j["prefix"].is_array());
  EXPECT_EQ(j["prefix"][0], "entrance");
  EXPECT_EQ(j["cycle"], nlohmann::json::array({"couch"}));
  ASSERT_TRUE(j["visits"].is_array());
  bool saw_desk = false;
  for (const auto& v : j["visits"]) saw_desk |= v["landmark"] == "desk A";
  EXPECT_TRUE(saw_desk);
  EXPECT_EQ(j["propositions"]["desk_a"], "desk A");
  EXPECT_TRUE(j["conflict"].empty());
}

TEST(PlanCli, LbtInputAndRawSteps) {
  auto r = run_cli("--map " + house() + " --ltl '& F desk_a F couch' --steps raw --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "plan");
}

TEST(PlanCli, UnsatAsJsonExitsOne) {
  auto r = run_cli("--map " + house() + " --ltl 'F kitchen_counter & G !doorway' --json", false);
  ASSERT_EQ(r.status, 1) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "unsat");
  EXPECT_EQ(j["cause"], "map_conflict");
  EXPECT_EQ(j["conflict"].size(), 2u);
  EXPECT_NE(j["reason"].get<std::string>().find(
                "every path from entrance to kitchen_counter passes doorway"),
            std::string::npos);
  EXPECT_TRUE(j["prefix"].empty());
}

TEST(PlanCli, HumanOutput) {
  auto r = run_cli("--map " + house() + " --ltl 'F table'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("walk: entrance hall_1 hall_2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("then stay at: table"), std::string::npos) << r.out;
}

TEST(PlanCli, BadMapNamesFileAndField) {
  const auto path = temp_file("bad.json", R"({"name": "x", "landmarks": {"a": {}},
  "graph": {"start": "s", "nodes": [{"id": "s", "landmark": "a"}], "edges": [["s", "t"]]}})");
  auto r = run_cli("--map " + path + " --ltl 'F a'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("line 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("graph.edges[0][1]: unknown node \"t\""), std::string::npos) << r.out;
}

TEST(PlanCli, OtherBadInputExitsTwo) {
  EXPECT_EQ(run_cli("--map /nonexistent/map.json --ltl 'F a'").status, 2);
  auto bad_formula = run_cli("--map " + house() + " --ltl 'F (a &'");
  EXPECT_EQ(bad_formula.status, 2);
  EXPECT_NE(bad_formula.out.find("--ltl"), std::string::npos) << bad_formula.out;
  auto no_graph = run_cli("--map " + std::string(L2L_SHARED_DIR) + "/data/osm_landmarks/boston.json --ltl 'F citibank'");
  EXPECT_EQ(no_graph.status, 2);
  EXPECT_NE(no_graph.out.find("no \"graph\""), std::string::npos) << no_graph.out;
  auto both = run_cli("--map " + house() + " --ltl 'F couch' 'go to the couch'");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.out.find("not both"), std::string::npos) << both.out;
  EXPECT_EQ(run_cli("--map " + house() + " --ltl 'F couch' --steps sideways").status, 2);
  const auto utf8 = temp_file("utf8.json", "{\"caf\xc3\": {}}");
  auto bad_utf8 = run_cli("--map " + utf8 + " --ltl 'F a'");
  EXPECT_EQ(bad_utf8.status, 2);
  EXPECT_NE(bad_utf8.out.find("invalid UTF-8"), std::string::npos) << bad_utf8.out;
}

TEST(PlanCli, TranslatesACommandFirst) {
  auto r = run_cli("--map " + house() + " --json 'go to the couch'", false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "plan");
  EXPECT_EQ(j["ltl"], "F couch");
  EXPECT_EQ(j["spans"][0]["landmark"], "couch");
  EXPECT_EQ(j["cycle"].size(), 1u);
  EXPECT_FALSE(j["explanation"].get<std::string>().empty());
  bool visits_couch = false;
  for (const auto& v : j["visits"]) visits_couch |= v["landmark"] == "couch";
  EXPECT_TRUE(visits_couch) << r.out;
}

}  // namespace
