// SPDX-License-Identifier: MIT
// `lang2ltl model`: what it reports of the shipped files (checked against the files themselves
// through the library) and its errors. Runs the built executable.
#include "apps/cli_runner.hh"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "lang2ltl/model/weights.hh"

namespace {

lang2ltl::test::cli_result run(const std::string& args, bool with_stderr = false) {
  return lang2ltl::test::run_lang2ltl(args + (with_stderr ? " 2>&1" : " 2>/dev/null"));
}

const std::string models = std::string(L2L_SOURCE_DIR) + "/models";

TEST(ModelCli, JsonAgreesWithTheFileItDescribes) {
  for (const std::string split : {"", "utt_0.2_0", "ltl_type_3_42_fold0"}) {
    const auto r = run("model --json" + (split.empty() ? std::string() : " --split " + split));
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    const std::string file = models + "/lifted_" + (split.empty() ? "default" : split) + ".l2lw";
    EXPECT_EQ(j["bytes"], std::filesystem::file_size(file));
    EXPECT_EQ(j["split"], split.empty() ? "all" : split);
    // every member, in order, with the parameters the file holds
    auto members = lang2ltl::model::ensemble_members(lang2ltl::model::load_weights(file));
    ASSERT_EQ(j["members"].size(), members.size());
    std::int64_t total = 0;
    std::size_t translators = 0;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const auto& m = j["members"][i];
      EXPECT_EQ(m["parameters"], members[i].num_parameters()) << split << " member " << i;
      const bool classifier = members[i].meta.at("model") == "pattern_classifier";
      EXPECT_EQ(m["kind"], classifier ? "pattern_classifier" : "translator");
      if (m["kind"] == "translator") {
        ++translators;
        EXPECT_EQ(m["metadata"]["split"], split.empty() ? "all" : split);
        EXPECT_EQ(m["metadata"]["seed"], members[i].meta.at("seed"));
        EXPECT_EQ(m["tables"]["source_vocab"], std::stoi(members[i].meta.at("vocab_in")));
      }
      total += members[i].num_parameters();
    }
    EXPECT_EQ(j["parameters"], total);
    EXPECT_EQ(j["translators"], translators);
    EXPECT_EQ(j["pattern_classifier"], true);  // every shipped file carries one
  }
}

TEST(ModelCli, TextNamesTheFileAndEachMember) {
  const auto r = run("model --split utt_0.2_1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("lifted_utt_0.2_1.l2lw"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("trained on split utt_0.2_1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("member 0: translator"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": pattern_classifier"), std::string::npos) << r.out;
}

TEST(ModelCli, BadFilesAreErrorsNamingTheFile) {
  const auto not_weights =
      std::filesystem::temp_directory_path() / "l2l_model_cli_not_weights.l2lw";
  std::ofstream(not_weights) << "not a model\n";
  auto r = run("model --model " + not_weights.string(), true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(not_weights.string()), std::string::npos) << r.out;
  // a weights file of another kind (the parity test's fixture)
  const std::string tiny = std::string(L2L_SOURCE_DIR) + "/tests/data/tiny_model/tiny.l2lw";
  r = run("model --model " + tiny, true);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("tiny.l2lw"), std::string::npos) << r.out;
  r = run("model --model /nonexistent/x.l2lw", true);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(run("model --split no_such_split").status, 2);
  EXPECT_EQ(run("model --split utt_0.2_0 --model " + tiny).status, 2);
  std::filesystem::remove(not_weights);
}

}  // namespace
