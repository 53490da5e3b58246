// SPDX-License-Identifier: MIT
// `lang2ltl patterns`: output format, agreement with the dataset and the library, exit codes.
// Runs the built executable.
#include "apps/cli_runner.hh"
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/patterns.hh"

namespace {

lang2ltl::test::cli_result run(const std::string& args, const std::string& err_file = "/dev/null") {
  return lang2ltl::test::run_lang2ltl(args + " 2>" + err_file);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == '\t') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The ltl_formula column (the last one; LBT formulas contain no commas or quotes).
std::set<std::string> dataset_formulas() {
  std::ifstream in(L2L_SHARED_DIR "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv");
  std::set<std::string> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!line.empty())
      out.insert(line.substr(line.rfind(',') + 1));
  }
  return out;
}

TEST(PatternsCli, DefaultLbtOutputIsTheDatasetCatalogue) {
  const auto r = run("patterns");
  ASSERT_EQ(r.status, 0);
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 48u);
  const auto entries = lang2ltl::ltl::catalogue(5, false);
  std::set<std::string> formulas;
  for (std::size_t i = 0; i < ls.size(); ++i) {
    const auto fields = split_tabs(ls[i]);
    ASSERT_EQ(fields.size(), 3u) << ls[i];
    EXPECT_EQ(fields[0], lang2ltl::ltl::pattern_name(entries[i].p));
    EXPECT_EQ(fields[1], std::to_string(entries[i].n));
    EXPECT_EQ(fields[2], entries[i].formula.lbt);
    formulas.insert(fields[2]);
  }
  EXPECT_EQ(formulas, dataset_formulas());
  EXPECT_EQ(ls.front(), "visit\t1\tF a");
  EXPECT_EQ(run("patterns --lbt").out, r.out);
}

TEST(PatternsCli, InfixOutputReadsAsTheSameFormulas) {
  const auto lbt = lines(run("patterns --lbt --all --max-n 6").out);
  const auto r = run("patterns --infix --all --max-n 6");
  ASSERT_EQ(r.status, 0);
  const auto infix = lines(r.out);
  ASSERT_EQ(lbt.size(), infix.size());
  ASSERT_GT(lbt.size(), 48u);
  for (std::size_t i = 0; i < lbt.size(); ++i) {
    const auto a = split_tabs(lbt[i]), b = split_tabs(infix[i]);
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    auto fa = lang2ltl::ltl::parse_lbt(a[2]);
    auto fb = lang2ltl::ltl::parse_infix(b[2]);
    ASSERT_TRUE(fa.ok() && fb.ok()) << lbt[i] << " / " << infix[i];
    EXPECT_EQ(fa.value, fb.value) << lbt[i] << " / " << infix[i];
  }
}

TEST(PatternsCli, JsonListsEveryEntryWithItsFlag) {
  const auto r = run("patterns --json --all");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.size(), 48u + 22u);  // 5 Menghi list patterns x n = 2..5, two pair patterns
  std::size_t paper = 0;
  for (const auto& e : j) {
    for (const char* key : {"pattern", "n", "props", "lbt", "infix", "in_paper_dataset"}) {
      ASSERT_TRUE(e.contains(key)) << key;
    }
    const auto p = lang2ltl::ltl::pattern_from_name(e["pattern"].get<std::string>());
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(e["in_paper_dataset"].get<bool>(), lang2ltl::ltl::in_paper_dataset(*p));
    paper += e["in_paper_dataset"].get<bool>() ? 1 : 0;
    EXPECT_EQ(lang2ltl::ltl::parse_lbt(e["lbt"].get<std::string>()).value,
              lang2ltl::ltl::parse_infix(e["infix"].get<std::string>()).value);
  }
  EXPECT_EQ(paper, 48u);
  EXPECT_EQ(nlohmann::json::parse(run("patterns --json").out).size(), 48u);
}

TEST(PatternsCli, MaxNBoundsListsAndCounts) {
  const auto r = run("patterns --max-n 7");
  ASSERT_EQ(r.status, 0);
  std::size_t visits = 0, exact = 0, waits = 0;
  for (const auto& line : lines(r.out)) {
    const auto f = split_tabs(line);
    ASSERT_EQ(f.size(), 3u);
    visits += f[0] == "visit";
    exact += f[0] == "exact_restricted_avoidance";
    waits += f[0] == "wait";
    if (f[0] == "lower_restricted_avoidance" && f[1] == "7") {
      EXPECT_EQ(f[2].substr(0, 22), "F & a U a & ! a U ! a ");
    }
  }
  EXPECT_EQ(visits, 7u);
  EXPECT_EQ(exact, 7u);
  EXPECT_EQ(waits, 1u);
  EXPECT_EQ(lines(run("patterns --max-n 1").out).size(), 3u + 3u + 6u);
}

TEST(PatternsCli, ExitCodes) {
  EXPECT_EQ(run("patterns --bogus").status, 2);
  EXPECT_EQ(run("patterns --lbt --infix").status, 2);
  EXPECT_EQ(run("patterns --max-n abc").status, 2);
  EXPECT_EQ(run("patterns --max-n 101").status, 2);
  const std::string err = std::string(L2L_BINARY_DIR) + "/patterns_cli_test.err";
  const auto r = run("patterns --max-n 0", err);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  std::ifstream in(err);
  std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("--max-n"), std::string::npos) << message;
  std::remove(err.c_str());
}

TEST(PatternsCli, HelpDescribesThePatterns) {
  const auto r = run("patterns --help");
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"strictly_ordered_visit", "exact_restricted_avoidance",
                           "fair_patrolling", "--max-n", "--json", "Exit status"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

}  // namespace
