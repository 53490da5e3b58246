// SPDX-License-Identifier: MIT
// `lang2ltl translate` end to end: the DESIGN §4 JSON fields of the grounded path, the text
// output, batches (order, per-line maps, bad lines that lose nothing), exit codes and errors.
#include "apps/cli_runner.hh"
#include "lang2ltl/model/weights.hh"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

lang2ltl::test::cli_result run_cli(const std::string& args, bool with_stderr = true) {
  return lang2ltl::test::run_lang2ltl("translate " + args +
                                      (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

std::string house() { return std::string(L2L_SHARED_DIR) + "/data/maps/indoor_house.json"; }

std::string temp_file(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() / ("l2l_translate_cli_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
  return out;
}

TEST(TranslateCli, GroundedJsonHasTheContractFields) {
  auto r = run_cli("--map " + house() + " --json 'go to the white metal desk'", false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  for (const char* field : {"command", "ltl", "infix", "propositions", "spans", "lifted",
                            "patterns", "explanation", "warnings"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["ltl"], "F desk_b");
  EXPECT_EQ(j["propositions"]["desk_b"], "desk B");
  ASSERT_EQ(j["spans"].size(), 1u);
  const auto& s = j["spans"][0];
  EXPECT_EQ(s["text"], "the white metal desk");
  EXPECT_EQ(s["start"], 6);
  EXPECT_EQ(s["end"], 26);
  EXPECT_EQ(s["landmark"], "desk B");
  EXPECT_EQ(s["proposition"], "desk_b");
  EXPECT_GT(s["score"].get<double>(), s["runner_up"]["score"].get<double>());
  EXPECT_EQ(j["lifted"]["command"], "go to a");
  EXPECT_EQ(j["lifted"]["ltl"], "F a");
  EXPECT_EQ(j["patterns"], nlohmann::json::array({"visit(desk_b)"}));
}

TEST(TranslateCli, TextOutputShowsFormulaPlacesAndReadBack) {
  auto r = run_cli("--map " + house() + " 'go to the couch'", false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("F couch"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-> couch"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("read-back:"), std::string::npos) << r.out;
}

TEST(TranslateCli, AnUngroundablePlaceExitsOneWithNoFormula) {
  auto r = run_cli("--map " + house() + " --json 'go to the desk'", false);
  EXPECT_EQ(r.status, 1) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["ltl"].is_null());
  EXPECT_EQ(j["spans"][0]["status"], "ambiguous");
  EXPECT_FALSE(j["warnings"].empty());
}

TEST(TranslateCli, WithoutAMapPlacesBecomePropositions) {
  auto r = run_cli("--json 'go to the bank'", false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ltl"], "F bank");
}

TEST(TranslateCli, BatchKeepsOrderResolvesMapsAndReportsBadLines) {
  const auto dir = std::filesystem::temp_directory_path() / "l2l_translate_cli_batch";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(house(), dir / "house.json",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "cmds.jsonl")
      << R"({"command": "go to the couch", "map": "house.json"})" << "\n"
      << "this is not json\n"
      << "\n"
      << R"({"command": "visit the bookshelf", "map": "house.json"})" << "\n"
      << R"({"map": "house.json"})" << "\n"
      << R"({"command": "go to the bank"})" << "\n"
      << R"({"command": "go to the couch", "map": "missing.json"})" << "\n";
  auto r = run_cli("--batch " + (dir / "cmds.jsonl").string(), false);
  EXPECT_EQ(r.status, 2) << r.out;  // some lines were bad ...
  auto lines = json_lines(r.out);    // ... but every other line was answered, in order
  ASSERT_EQ(lines.size(), 6u) << r.out;
  EXPECT_EQ(lines[0]["ltl"], "F couch");
  EXPECT_TRUE(lines[1].contains("error"));
  EXPECT_NE(lines[1]["error"].get<std::string>().find(":2:"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2]["ltl"], "F bookshelf");
  EXPECT_TRUE(lines[3].contains("error"));
  EXPECT_EQ(lines[4]["ltl"], "F bank");
  EXPECT_TRUE(lines[5].contains("error"));
  EXPECT_NE(lines[5]["error"].get<std::string>().find("missing.json"), std::string::npos);
}

TEST(TranslateCli, BadInputExitsTwoWithAMessage) {
  auto empty = run_cli("--map " + house() + " ''");
  EXPECT_EQ(empty.status, 2);
  auto no_map = run_cli("--map /nonexistent/map.json 'go to the couch'");
  EXPECT_EQ(no_map.status, 2);
  EXPECT_NE(no_map.out.find("/nonexistent/map.json"), std::string::npos) << no_map.out;
  const auto bad_map = temp_file("bad.json", "{\"graph\": 3}");
  auto bad = run_cli("--map " + bad_map + " 'go to the couch'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find(bad_map), std::string::npos) << bad.out;
  EXPECT_EQ(run_cli("--model /nonexistent.l2lw 'go to the couch'").status, 2);
  auto utf8 = run_cli("--map " + house() + " \"$(printf 'go to the caf\\303')\"");
  EXPECT_EQ(utf8.status, 2);
  auto weight = run_cli("--lifted --channel-weight 20 'go to a'");
  EXPECT_EQ(weight.status, 2);
  EXPECT_NE(weight.out.find("--channel-weight"), std::string::npos) << weight.out;
}

// The reading options reach the lifted translator: a file with the test fixture's channel
// network beside the shipped utt_0.2_0 members reads with it, and as without it at weight 0.
TEST(TranslateCli, ChannelWeightReranksWithAChannelNetwork) {
  const auto joined = ::testing::TempDir() + "/with_channel.l2lw";
  {
    auto members = lang2ltl::model::ensemble_members(lang2ltl::model::load_weights(
        std::string(L2L_SOURCE_DIR) + "/models/lifted_utt_0.2_0.l2lw"));
    members.push_back(lang2ltl::model::load_weights(std::string(L2L_TEST_DATA) +
                                                    "/channel_utt_0.2_0.l2lw"));
    lang2ltl::model::save_weights(lang2ltl::model::make_ensemble(std::move(members)), joined);
  }
  const std::string cmd = " --lifted --json 'go to a and then go to b'";
  const auto plain = run_cli("--split utt_0.2_0" + cmd, false);
  const auto off = run_cli("--model " + joined + " --channel-weight 0" + cmd, false);
  const auto on = run_cli("--model " + joined + cmd, false);
  ASSERT_EQ(plain.status, 0) << plain.out;
  ASSERT_EQ(off.status, 0) << off.out;
  ASSERT_EQ(on.status, 0) << on.out;
  const auto p = nlohmann::json::parse(plain.out), f = nlohmann::json::parse(off.out),
             n = nlohmann::json::parse(on.out);
  EXPECT_EQ(p["log_prob"], f["log_prob"]);
  // the default weight adds the channel's (negative) log-likelihood of the whole command
  EXPECT_LT(n["log_prob"].get<double>(), f["log_prob"].get<double>() - 1.0);
  EXPECT_EQ(n["lifted"]["ltl"], "F & a F b");
}

// The shipped formula-fold-0 file trains no strictly ordered visit of four places (a held-out
// formula): its networks read this command as a plain ordered visit, and its pattern
// classifier, asked because the beam holds a four-place strictly ordered visit, puts that first.
TEST(TranslateCli, PatternBackoffRescoresReadingsOfUntrainedArity) {
  const std::string cmd =
      " --split ltl_formula_9_42_fold0 --lifted --json 'go to a but do not visit b c or d and then "
      "go to b but do not visit c or d or revisit a and then go to c but do not visit d or revisit "
      "a or b and then go to d but do not revisit a b or c'";
  const auto on = run_cli(cmd, false);
  const auto off = run_cli("--pattern-backoff off" + cmd, false);
  ASSERT_EQ(on.status, 0) << on.out;
  ASSERT_EQ(off.status, 0) << off.out;
  const auto n = nlohmann::json::parse(on.out), f = nlohmann::json::parse(off.out);
  EXPECT_EQ(n["lifted"]["ltl"],
            "& & U ! b a & U ! c b & U ! d c F d & U ! a U a U ! a b & U ! b U b U ! b c U ! c U c "
            "U ! c d");
  EXPECT_EQ(n["backed_off"], true);
  EXPECT_EQ(f["lifted"]["ltl"], "& U ! b a & U ! c b & U ! d c F d");
  EXPECT_EQ(f["backed_off"], false);
  // in the networks' support nothing changes
  const auto seen = run_cli(" --split ltl_formula_9_42_fold0 --lifted --json 'go to a'", false);
  ASSERT_EQ(seen.status, 0) << seen.out;
  EXPECT_EQ(nlohmann::json::parse(seen.out)["backed_off"], false);
  EXPECT_EQ(run_cli("--pattern-backoff maybe" + cmd, false).status, 2);
}

TEST(TranslateCli, LiftedBatchKeepsBlankLines) {
  const auto f = temp_file("lifted.txt", "go to a\n\nvisit b\n");
  auto r = run_cli("--lifted --batch " + f, false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "F a\n\nF b\n");
}

}  // namespace
