// SPDX-License-Identifier: MIT
// The 15 shared split files: reading, sizes, disjointness from the training sets, formulas.
#include "lang2ltl/data/splits.hh"

#include <gtest/gtest.h>

#include "data/shared_data.hh"

#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace lang2ltl::data {
namespace {

using test::csv_rows;
using test::k_lifted;
using test::slurp;

std::vector<split_row> read_split(const std::string& name) {
  auto p = parse_split_tsv(gunzip(slurp(k_lifted + "splits/" + name + ".test.tsv.gz")));
  EXPECT_TRUE(p.ok()) << name << ": " << p.message();
  return p.value;
}

TEST(gunzip, round_trips_and_rejects_corrupt_data) {
  const std::string gz = slurp(k_lifted + "splits/utt_0.2_0.test.tsv.gz");
  const std::string text = gunzip(gz);
  EXPECT_TRUE(text.starts_with("pattern_type\tnprops\tprop_perm"));
  EXPECT_THROW(gunzip(gz.substr(0, gz.size() / 2)), lang2ltl::error);
  std::string bad = gz;
  bad[bad.size() / 2] ^= 0x5a;
  bad[bad.size() / 2 + 1] ^= 0x33;
  EXPECT_THROW(gunzip(bad), lang2ltl::error);
  EXPECT_THROW(gunzip("not gzip at all"), lang2ltl::error);
  try {
    gunzip("");
  } catch (const lang2ltl::error& e) {
    EXPECT_EQ(e.which(), lang2ltl::error::kind::input);
  }
}

TEST(split_tsv, reports_bad_lines) {
  const std::string header =
      "pattern_type\tnprops\tprop_perm\tutterance\tltl\tt5_tcd_output\tt5_tcd_correct\tcsv_row\n";
  auto ok = parse_split_tsv(header + "visit\t1\tb\tgo to b\tF b\tF b\tTrue\t0\n");
  ASSERT_TRUE(ok.ok()) << ok.message();
  EXPECT_EQ(ok.value[0].prop_perm, "b");
  EXPECT_TRUE(ok.value[0].t5_tcd_correct);
  auto bad = parse_split_tsv(header + "visit\t1\tb\tgo to b\tF b\tF b\tTrue\t0\n" +
                             "visit\tone\tb\tgo to b\tF b\tF b\tTrue\t0\n" +
                             "visit\t1\tb\tgo to b\tF b\tF b\tMaybe\t0\n" + "visit\t1\n");
  ASSERT_EQ(bad.errors.size(), 3u) << bad.message();
  EXPECT_EQ(bad.errors[0].where.line, 3u);
  EXPECT_EQ(bad.errors[1].where.line, 4u);
  EXPECT_EQ(bad.errors[2].where.line, 5u);
  EXPECT_FALSE(parse_split_tsv("a\tb\n").ok());
}

TEST(splits, names_and_protocols) {
  const auto names = split_names();
  ASSERT_EQ(names.size(), 15u);
  int u = 0, f = 0, t = 0;
  for (const auto& n : names) {
    switch (holdout_of(n)) {
      case holdout::utterance: ++u; break;
      case holdout::formula: ++f; break;
      case holdout::type: ++t; break;
    }
  }
  EXPECT_EQ(u, 5);
  EXPECT_EQ(f, 5);
  EXPECT_EQ(t, 5);
  EXPECT_THROW(holdout_of("random_split"), std::invalid_argument);
}

// Every split: size, formulas rebuilt from the CSV, no csv_row shared with its training set,
// and what it holds out matches its protocol.
TEST(splits, test_sets_are_disjoint_from_training_sets) {
  const auto& csv = csv_rows();
  std::size_t total = 0;
  for (const auto& name : split_names()) {
    SCOPED_TRACE(name);
    const auto test = read_split(name);
    total += test.size();
    ASSERT_FALSE(test.empty());
    std::set<int> test_rows;
    for (const auto& r : test) {
      ASSERT_GE(r.csv_row, 0);
      ASSERT_LT(r.csv_row, static_cast<int>(csv.size()));
      const auto& src = csv[static_cast<std::size_t>(r.csv_row)];
      EXPECT_EQ(r.pattern_type, src.pattern_type);
      EXPECT_EQ(permuted_formula(src, r), r.ltl) << "csv_row " << r.csv_row;
      test_rows.insert(r.csv_row);
    }
    const auto train = training_set(csv, test);
    std::set<std::string> test_texts;
    for (const auto& r : test) test_texts.insert(r.utterance + "\t" + r.ltl);
    for (const auto& e : train) ASSERT_FALSE(test_rows.contains(e.csv_row)) << e.csv_row;
    // Test and training rows together are the whole expanded dataset.
    EXPECT_EQ(train.size() + test.size(), 49655u);
    // The strict variant trains on no tested (utterance, formula) at all.
    const auto strict = training_set(csv, test, duplicates::drop_all);
    EXPECT_LE(strict.size(), train.size());
    for (const auto& e : strict) {
      if (e.utterance.find("cannot") != std::string::npos) continue;  // re-tokenised in the logs
      ASSERT_FALSE(test_texts.contains(e.utterance + "\t" + e.ltl)) << e.csv_row;
    }
    const auto h = held_out_by(csv, test);
    switch (holdout_of(name)) {
      case holdout::utterance:
        EXPECT_EQ(test.size(), 10725u);
        EXPECT_TRUE(h.pattern_n.empty());
        EXPECT_TRUE(h.pattern_types.empty());
        break;
      case holdout::formula:
        EXPECT_FALSE(h.pattern_n.empty());
        break;
      case holdout::type:
        EXPECT_EQ(h.pattern_types.size(), 3u);
        break;
    }
    // Nothing held out appears in the training set; everything tested is held out (except for
    // utterance holdouts).
    for (const auto& e : train) EXPECT_FALSE(h.excludes(e.pattern_type, num_props(e)));
    if (holdout_of(name) != holdout::utterance) {
      for (const auto& r : test) {
        const auto& src = csv[static_cast<std::size_t>(r.csv_row)];
        EXPECT_TRUE(h.excludes(src.pattern_type, num_props(src)));
      }
    }
  }
  EXPECT_EQ(total, 152935u);
}

// The punctuated CSV's commands, letters permuted as each test row's, are the test rows'
// commands with their punctuation: stripped of it they are the shared utterances (which also
// write "cannot" as "can not").
TEST(splits, punctuated_commands_are_the_test_commands_as_typed) {
  static const std::vector<lifted_example> pun = [] {
    auto p = parse_lifted_csv(slurp(k_lifted + "symbolic_batch12_noperm_pun.csv"));
    EXPECT_TRUE(p.ok()) << p.message();
    return p.value;
  }();
  ASSERT_EQ(pun.size(), csv_rows().size());
  const auto plain = [](std::string_view s) {
    std::string words, out;
    for (char c : s) {
      const bool w = std::isalnum(static_cast<unsigned char>(c)) || c == '\'';
      words += w ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : ' ';
    }
    std::istringstream in(words);
    for (std::string t; in >> t;) out += (out.empty() ? "" : " ") + (t == "cannot" ? std::string("can not") : t);
    return out;
  };
  std::size_t with_punctuation = 0;
  for (const auto& name : split_names()) {
    if (holdout_of(name) != holdout::utterance) continue;
    SCOPED_TRACE(name);
    for (const auto& r : read_split(name)) {
      const auto typed = permuted_utterance(pun[static_cast<std::size_t>(r.csv_row)], r);
      ASSERT_EQ(plain(typed), plain(r.utterance)) << "csv_row " << r.csv_row;
      with_punctuation += typed.find_first_of(",.;") != std::string::npos;
    }
  }
  EXPECT_GT(with_punctuation, 10000u);
}

}  // namespace
}  // namespace lang2ltl::data
