// SPDX-License-Identifier: MIT
// The lifted CSV reader, the permutation expansion, the split files and training sets.
#include "lang2ltl/data/lifted_dataset.hh"

#include <gtest/gtest.h>

#include "data/shared_data.hh"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lang2ltl/data/splits.hh"

namespace lang2ltl::data {
namespace {

using test::csv_rows;
using test::k_lifted;
using test::slurp;

TEST(lifted_csv, reads_quoted_fields_and_python_lists) {
  const auto p = parse_lifted_csv(
      "pattern_type,props,utterance,ltl_formula\r\n"
      "visit,['a'],visit a,F a\r\n"
      "visit,\"['a', 'b']\",\"go to a, then \"\"b\"\"\",& F a F b\n"
      "wait,\"['a',\n 'b']\",\"multi\nline\",U a b\n");
  ASSERT_TRUE(p.ok()) << p.message();
  ASSERT_EQ(p.value.size(), 3u);
  EXPECT_EQ(p.value[1].props, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(p.value[1].utterance, "go to a, then \"b\"");
  EXPECT_EQ(p.value[1].csv_row, 1);
  EXPECT_EQ(p.value[2].utterance, "multi\nline");
  EXPECT_EQ(p.value[2].props, (std::vector<std::string>{"a", "b"}));
}

TEST(lifted_csv, reports_the_line_of_a_bad_record) {
  const auto p = parse_lifted_csv(
      "pattern_type,props,utterance,ltl_formula\n"
      "visit,['a'],visit a,F a\n"
      "visit,[a],visit a,F a\n"
      "visit,['a'],visit a\n"
      "visit,\"['a'],visit a,F a\n");
  std::set<std::size_t> lines;
  for (const auto& d : p.errors) lines.insert(d.where.line);
  EXPECT_EQ(lines, (std::set<std::size_t>{3, 4, 5})) << p.message();
  EXPECT_NE(p.message().find("line 5, col 7: unterminated quoted field"), std::string::npos);
  EXPECT_FALSE(parse_lifted_csv("a,b\n1,2\n").ok());
  EXPECT_FALSE(parse_lifted_csv("").ok());
}

TEST(lifted_csv, reads_the_shared_file) {
  const auto& rows = csv_rows();
  ASSERT_EQ(rows.size(), 1156u);
  EXPECT_EQ(rows[3].pattern_type, "visit");
  EXPECT_EQ(rows[3].props, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(rows[3].ltl, "& F a F b");
  std::set<std::string> types;
  for (const auto& r : rows) {
    types.insert(r.pattern_type);
    // The letters a row uses are the first k of a b c d h (what the expansion assumes).
    std::set<std::string> distinct(r.props.begin(), r.props.end());
    std::size_t k = 0;
    for (auto l : paper_letters()) {
      if (k < distinct.size()) {
        EXPECT_TRUE(distinct.contains(std::string(l))) << r.csv_row;
      }
      ++k;
    }
    if (is_restricted_avoidance(r.pattern_type)) {
      EXPECT_EQ(distinct.size(), 1u);
    }
  }
  EXPECT_EQ(types.size(), 15u);
}

TEST(lifted_csv, punctuated_variant_has_the_same_rows) {
  auto p = parse_lifted_csv(slurp(k_lifted + "symbolic_batch12_noperm_pun.csv"));
  ASSERT_TRUE(p.ok()) << p.message();
  ASSERT_EQ(p.value.size(), csv_rows().size());
  for (std::size_t i = 0; i < p.value.size(); ++i) {
    EXPECT_EQ(p.value[i].ltl, csv_rows()[i].ltl);
  }
}

TEST(expand, substitutes_whole_tokens) {
  const std::map<std::string, std::string, std::less<>> m{{"a", "b"}, {"b", "a"}};
  EXPECT_EQ(substitute_tokens("go to a  and then b, avoid ab", m), "go to b and then b, avoid ab");
  EXPECT_EQ(letter_permutations(2).size(), 20u);
  EXPECT_EQ(letter_permutations(5).size(), 120u);
  EXPECT_EQ(letter_permutations(2)[4], (std::vector<std::string>{"b", "a"}));
}

TEST(expand, yields_49655_rows_from_the_paper_csv) {
  const auto all = expand_permutations(csv_rows());
  EXPECT_EQ(all.size(), 49655u);
  std::map<int, int> per_row;
  for (const auto& e : all) ++per_row[e.csv_row];
  EXPECT_EQ(per_row.size(), 1156u);
  for (const auto& r : csv_rows()) {
    const int want = is_restricted_avoidance(r.pattern_type) ? 5
                     : r.props.size() == 1 ? 5
                     : r.props.size() == 2 ? 20
                     : r.props.size() == 3 ? 60
                                           : 120;
    EXPECT_EQ(per_row[r.csv_row], want) << r.csv_row;
  }
  // Row 3 "visit a and b": its 5th permutation maps a->b, b->a.
  const auto one = expand_permutations(std::span(csv_rows()).subspan(3, 1));
  ASSERT_EQ(one.size(), 20u);
  EXPECT_EQ(one[4].utterance, "visit b and a");
  EXPECT_EQ(one[4].ltl, "& F b F a");
  EXPECT_EQ(one[4].props, (std::vector<std::string>{"b", "a"}));
}

}  // namespace
}  // namespace lang2ltl::data
