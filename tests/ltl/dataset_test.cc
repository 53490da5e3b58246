// SPDX-License-Identifier: MIT
// Every formula of the lifted dataset and of the 15 test split files (gold `ltl` and the paper
// model's `t5_tcd_output`) parses, round-trips through both printers, and agrees with the
// logged equivalence verdicts on random lassos.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/ltl/random.hh"
#include "ltl/test_util.hh"

namespace lang2ltl::ltl {
namespace {

namespace fs = std::filesystem;

const std::string lifted = test::shared_dir() + "/data/lang2ltl_lifted";

void expect_round_trips(formula f, const std::string& text) {
  EXPECT_EQ(parse_lbt(to_lbt(f)).value, f) << text;
  EXPECT_EQ(parse_infix(to_infix(f)).value, f) << text;
  // Spot's dispatch gives the same formula as the LBT reader on these texts.
  EXPECT_EQ(parse_formula(text).value, f) << text;
}

TEST(Dataset, LiftedCsvFormulasParse) {
  const auto rows =
      test::parse_records(test::read_file(lifted + "/symbolic_batch12_noperm.csv"), ',');
  const auto formulas = test::column(rows, "ltl_formula");
  ASSERT_EQ(formulas.size(), 1156u);
  std::set<std::string> distinct(formulas.begin(), formulas.end());
  EXPECT_EQ(distinct.size(), 47u);
  std::set<formula> parsed_distinct;
  std::size_t same_tokens = 0;
  for (const auto& s : distinct) {
    auto r = parse_lbt(s);
    ASSERT_TRUE(r.ok()) << s << ": " << r.message();
    expect_round_trips(r.value, s);
    parsed_distinct.insert(r.value);
    if (to_lbt(r.value) == s)
      ++same_tokens;
  }
  // The 47 texts are 47 different formulas (no two collapse under the trivial identities).
  EXPECT_EQ(parsed_distinct.size(), 47u);
  // Our canonical operand order differs from the dataset's for some formulas (e.g. the
  // dataset writes `& U ! b a F b`, we sort F b first); count, do not require.
  RecordProperty("lbt_token_identical", static_cast<int>(same_tokens));
}

struct split_row {
  std::string ltl, t5;
  bool correct;
};

std::vector<split_row> read_split(const fs::path& p) {
  const auto rows = test::parse_records(test::read_gz(p.string()), '\t');
  const auto ltl = test::column(rows, "ltl");
  const auto t5 = test::column(rows, "t5_tcd_output");
  const auto ok = test::column(rows, "t5_tcd_correct");
  std::vector<split_row> out;
  for (std::size_t i = 0; i < ltl.size(); ++i) out.push_back({ltl[i], t5[i], ok[i] == "True"});
  return out;
}

TEST(Dataset, SplitFilesParse) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(lifted + "/splits")) {
    if (e.path().string().ends_with(".test.tsv.gz"))
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 15u);

  std::size_t rows = 0, gold_failures = 0, model_failures = 0;
  std::map<std::string, formula> cache;
  std::set<std::pair<std::string, std::string>> pairs_true, pairs_false;
  auto parse_cached = [&](const std::string& s, std::size_t& failures) -> std::optional<formula> {
    if (auto it = cache.find(s); it != cache.end())
      return it->second;
    auto r = parse_formula(s);
    if (!r.ok()) {
      ++failures;
      ADD_FAILURE() << "does not parse: `" << s << "': " << r.message();
      return std::nullopt;
    }
    expect_round_trips(r.value, s);
    cache.emplace(s, r.value);
    return r.value;
  };
  for (const auto& p : files) {
    for (const auto& row : read_split(p)) {
      ++rows;
      auto g = parse_cached(row.ltl, gold_failures);
      auto m = parse_cached(row.t5, model_failures);
      if (!g || !m)
        continue;
      // Identical formulas must have been judged equivalent by Spot.
      if (*g == *m) {
        EXPECT_TRUE(row.correct) << row.ltl << " vs " << row.t5;
      }
      (row.correct ? pairs_true : pairs_false).emplace(row.ltl, row.t5);
    }
  }
  EXPECT_EQ(rows, 152935u);
  // Every gold formula parses, and so does every output of the paper's model (checked by
  // reading them: the outputs contain glued negations such as `U! a! a` and `& U! h! h F h`,
  // which Spot's LBT reader accepts, and no truncated or over-long token sequence).
  EXPECT_EQ(gold_failures, 0u);
  EXPECT_EQ(model_failures, 0u);

  // The logged verdicts come from spot.are_equivalent. Pairs judged equivalent must agree on
  // every lasso; for the others, count how many a few random lassos already separate.
  std::vector<formula> props;
  for (const char* n : {"a", "b", "c", "d", "h"}) props.push_back(formula::ap(n));
  random_lasso_generator words(
      {.seed = 7, .max_prefix = 3, .min_cycle = 1, .max_cycle = 3, .propositions = props});
  // Scaled runs check every k-th pair (all 16 lassos each), so the verdicts stay meaningful.
  const std::size_t per_pair = 16;
  const std::size_t stride = std::max<std::size_t>(1, 1000 / test::scaled(1000));
  std::size_t index = 0, checked_false = 0;
  for (const auto& [x, y] : pairs_true) {
    if (index++ % stride != 0)
      continue;
    const formula fx = cache.at(x), fy = cache.at(y);
    for (std::size_t k = 0; k < per_pair; ++k) {
      const lasso w = words.next();
      ASSERT_EQ(holds(fx, w), holds(fy, w)) << x << " vs " << y << " on " << to_string(w);
    }
  }
  std::size_t separated = 0;
  for (const auto& [x, y] : pairs_false) {
    if (index++ % stride != 0)
      continue;
    ++checked_false;
    const formula fx = cache.at(x), fy = cache.at(y);
    for (std::size_t k = 0; k < per_pair; ++k) {
      const lasso w = words.next();
      if (holds(fx, w) != holds(fy, w)) {
        ++separated;
        break;
      }
    }
  }
  RecordProperty("pairs_equivalent", static_cast<int>(pairs_true.size()));
  RecordProperty("pairs_inequivalent", static_cast<int>(pairs_false.size()));
  RecordProperty("pairs_inequivalent_separated", static_cast<int>(separated));
  EXPECT_GT(pairs_true.size(), 0u);
  EXPECT_GT(separated, checked_false / 2);
  std::printf(
      "[dataset] %zu rows, %zu distinct texts, %zu equivalent pairs, %zu/%zu "
      "inequivalent pairs separated by <= %zu random lassos\n",
      rows, cache.size(), pairs_true.size(), separated, checked_false, per_pair);
}

}  // namespace
}  // namespace lang2ltl::ltl
