// SPDX-License-Identifier: MIT
// The pattern catalogue: token-exact agreement with the lifted dataset, parse/print
// agreement, arity rules, quoting of grounded proposition names.
#include "lang2ltl/ltl/patterns.hh"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"

namespace lang2ltl::ltl {
namespace {

// ---- reading the dataset CSV (RFC 4180 quoting; the props column is a Python list) --------

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

// "['a', 'b']" -> {"a", "b"}
std::vector<std::string> python_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while ((i = text.find('\'', i)) != std::string::npos) {
    const std::size_t j = text.find('\'', i + 1);
    out.push_back(text.substr(i + 1, j - i - 1));
    i = j + 1;
  }
  return out;
}

struct dataset_row {
  std::string pattern_type;
  std::vector<std::string> props;
  std::string ltl;
};

std::vector<dataset_row> read_dataset() {
  std::ifstream in(L2L_SHARED_DIR "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv");
  std::vector<dataset_row> rows;
  std::string line;
  if (!std::getline(in, line))
    return rows;  // header
  EXPECT_EQ(split_csv_line(line),
            (std::vector<std::string>{"pattern_type", "props", "utterance", "ltl_formula"}));
  while (std::getline(in, line)) {
    if (line.empty())
      continue;
    auto f = split_csv_line(line);
    if (f.size() != 4) {
      ADD_FAILURE() << "bad CSV line: " << line;
      continue;
    }
    rows.push_back({f[0], python_list(f[1]), f[3]});
  }
  return rows;
}

// The arguments a dataset row stands for: restricted avoidances repeat one letter n times.
pattern_formula instantiate_row(pattern p, const std::vector<std::string>& props) {
  if (arity(p).kind == arity_kind::counted) {
    return instantiate(p, std::vector<std::string>{props.front()}, static_cast<int>(props.size()));
  }
  return instantiate(p, props);
}

TEST(Patterns, EveryDatasetRowIsTheInstantiationOfItsPatternTokenForToken) {
  const auto rows = read_dataset();
  ASSERT_EQ(rows.size(), 1156u);
  std::set<std::pair<std::string, std::size_t>> pairs;
  std::set<std::string> formulas;
  for (const auto& row : rows) {
    const auto p = pattern_from_name(row.pattern_type);
    ASSERT_TRUE(p.has_value()) << row.pattern_type;
    EXPECT_TRUE(in_paper_dataset(*p));
    EXPECT_EQ(instantiate_row(*p, row.props).lbt, row.ltl)
        << row.pattern_type << " with " << row.props.size() << " props";
    pairs.emplace(row.pattern_type, row.props.size());
    formulas.insert(row.ltl);
  }
  EXPECT_EQ(pairs.size(), 48u);
  EXPECT_EQ(formulas.size(), 47u);
}

TEST(Patterns, CatalogueIsExactlyTheDatasetsPairsAndFormulas) {
  std::set<std::pair<std::string, std::size_t>> dataset_pairs;
  std::map<std::pair<std::string, std::size_t>, std::string> dataset_formula;
  for (const auto& row : read_dataset()) {
    dataset_pairs.emplace(row.pattern_type, row.props.size());
    dataset_formula[{row.pattern_type, row.props.size()}] = row.ltl;
  }
  const auto entries = catalogue(5, false);
  ASSERT_EQ(entries.size(), 48u);
  std::set<std::pair<std::string, std::size_t>> ours;
  std::set<std::string> lbts;
  for (const auto& e : entries) {
    const std::pair<std::string, std::size_t> key{std::string(pattern_name(e.p)),
                                                  static_cast<std::size_t>(e.n)};
    ours.insert(key);
    lbts.insert(e.formula.lbt);
    EXPECT_EQ(e.formula.lbt, dataset_formula[key]) << key.first << " " << key.second;
  }
  EXPECT_EQ(ours, dataset_pairs);
  EXPECT_EQ(lbts.size(), 47u);
  EXPECT_EQ(instantiate(pattern::visit, std::vector<std::string>{"a"}).f,
            instantiate(pattern::lower_restricted_avoidance, std::vector<std::string>{"a"}, 1).f);
}

TEST(Patterns, ExamplesFromTheBrief) {
  const std::vector<std::string> abc{"a", "b", "c"}, ab{"a", "b"}, a{"a"};
  EXPECT_EQ(instantiate(pattern::visit, abc).lbt, "& F a & F b F c");
  EXPECT_EQ(instantiate(pattern::strictly_ordered_visit, ab).lbt,
            "& & U ! b a F b U ! a U a U ! a b");
  EXPECT_EQ(instantiate(pattern::exact_restricted_avoidance, a, 1).lbt, "M a | ! a G | a G ! a");
  EXPECT_EQ(instantiate(pattern::upper_restricted_avoidance, a, 1).lbt,
            "! F & a U a & ! a U ! a F a");
  EXPECT_EQ(instantiate(pattern::past_avoidance, ab).lbt, "U ! a b");
  EXPECT_EQ(instantiate(pattern::bound_delay, ab).infix, "G(a <-> X b)");
  EXPECT_EQ(instantiate(pattern::sequenced_visit, abc).infix, "F(a & F(b & F c))");
  EXPECT_EQ(instantiate(pattern::ordered_visit, abc).infix, "(!b U a) & (!c U b) & F c");
  // Menghi et al.'s patterns.
  EXPECT_EQ(instantiate(pattern::instantaneous_reaction, ab).lbt, "G i a b");
  EXPECT_EQ(instantiate(pattern::bound_reaction, ab).lbt, "G e a b");
  EXPECT_EQ(instantiate(pattern::sequenced_patrolling, abc).lbt, "G F & a F & b F c");
  EXPECT_EQ(instantiate(pattern::fair_visit, ab).lbt,
            "& F a & F b & G i a X W ! a b G i b X W ! b a");
  EXPECT_EQ(instantiate(pattern::fair_patrolling, ab).lbt,
            "& G F a & G F b & G i a X W ! a b G i b X W ! b a");
  EXPECT_EQ(instantiate(pattern::ordered_patrolling, ab).lbt,
            "& G F & a F b & U ! b a & G i b X U ! b a G i a X U ! a b");
  EXPECT_EQ(instantiate(pattern::strictly_ordered_patrolling, abc).lbt,
            "& & G F & a F & b F c & U ! b a & U ! c b & G i b X U ! b a & G i c X U ! c b "
            "G i a X U ! a c & G i a X U ! a b G i b X U ! b c");
}

TEST(Patterns, NamesRoundTripAndPaperFlag) {
  ASSERT_EQ(all_patterns().size(), num_patterns);
  std::set<std::string_view> names;
  std::size_t in_paper = 0;
  for (pattern p : all_patterns()) {
    names.insert(pattern_name(p));
    EXPECT_EQ(pattern_from_name(pattern_name(p)), p);
    EXPECT_FALSE(pattern_description(p).empty());
    in_paper += in_paper_dataset(p) ? 1 : 0;
  }
  EXPECT_EQ(names.size(), num_patterns);
  EXPECT_EQ(in_paper, 15u);
  EXPECT_FALSE(in_paper_dataset(pattern::fair_visit));
  EXPECT_TRUE(in_paper_dataset(pattern::wait));
  EXPECT_EQ(pattern_from_name("visits"), std::nullopt);
  EXPECT_EQ(pattern_from_name(""), std::nullopt);
}

TEST(Patterns, ArityRules) {
  EXPECT_EQ(arity(pattern::visit).kind, arity_kind::list);
  EXPECT_EQ(arity(pattern::visit).min_props, 1u);
  EXPECT_EQ(arity(pattern::sequenced_visit).min_props, 2u);
  EXPECT_EQ(arity(pattern::wait).kind, arity_kind::pair);
  EXPECT_EQ(arity(pattern::exact_restricted_avoidance).kind, arity_kind::counted);
  EXPECT_FALSE(check_arguments(pattern::visit, 7, 0));
  EXPECT_FALSE(check_arguments(pattern::visit, 7, 7));
  EXPECT_TRUE(check_arguments(pattern::visit, 0, 0));
  EXPECT_TRUE(check_arguments(pattern::visit, 3, 2));
  EXPECT_TRUE(check_arguments(pattern::ordered_visit, 1, 0));
  EXPECT_TRUE(check_arguments(pattern::wait, 3, 0));
  EXPECT_TRUE(check_arguments(pattern::wait, 1, 0));
  EXPECT_FALSE(check_arguments(pattern::wait, 2, 0));
  EXPECT_TRUE(check_arguments(pattern::lower_restricted_avoidance, 1, 0));
  EXPECT_TRUE(check_arguments(pattern::lower_restricted_avoidance, 2, 3));
  EXPECT_FALSE(check_arguments(pattern::lower_restricted_avoidance, 1, 30));
  const std::vector<std::string> three{"a", "b", "c"};
  EXPECT_THROW(instantiate(pattern::wait, three), std::invalid_argument);
  EXPECT_THROW(instantiate(pattern::upper_restricted_avoidance, std::vector<std::string>{"a"}),
               std::invalid_argument);
  EXPECT_THROW(instantiate(pattern::visit, std::vector<std::string>{""}), std::invalid_argument);
  EXPECT_THROW(catalogue(0), std::invalid_argument);
}

TEST(Patterns, InstancesUpToTwelveParseBackAndAreDistinct) {
  // Known coincidences: F a is visit 1 and lower restricted avoidance 1; for two places the
  // extra conjunct of strictly ordered patrolling is already part of ordered patrolling.
  std::map<formula, std::string> seen;
  std::size_t coincidences = 0;
  for (const auto& e : catalogue(12, true)) {
    const std::string what = std::string(pattern_name(e.p)) + " " + std::to_string(e.n);
    auto lbt = parse_lbt(e.formula.lbt);
    ASSERT_TRUE(lbt.ok()) << what << ": " << lbt.message();
    EXPECT_EQ(lbt.value, e.formula.f) << what;
    auto infix = parse_infix(e.formula.infix);
    ASSERT_TRUE(infix.ok()) << what << ": " << e.formula.infix << ": " << infix.message();
    EXPECT_EQ(infix.value, e.formula.f) << what << ": " << e.formula.infix;
    EXPECT_EQ(parse_formula(e.formula.lbt).value, e.formula.f) << what;
    // Built without text, the same formula.
    std::vector<formula> aps;
    for (const auto& name : e.props) aps.push_back(formula::ap(name));
    const int n = arity(e.p).kind == arity_kind::counted ? e.n : 0;
    EXPECT_EQ(instantiate_formula(e.p, aps, n), e.formula.f) << what;
    auto [it, fresh] = seen.emplace(e.formula.f, what);
    if (!fresh) {
      ++coincidences;
      const bool known =
          (what == "lower_restricted_avoidance 1" && it->second == "visit 1")
          || (what == "strictly_ordered_patrolling 2" && it->second == "ordered_patrolling 2");
      EXPECT_TRUE(known) << what << " equals " << it->second;
    }
  }
  EXPECT_EQ(coincidences, 2u);
}

TEST(Patterns, RestrictedAvoidanceGrowsByChaining) {
  const std::vector<std::string> a{"a"};
  for (int n = 1; n < 40; ++n) {
    const auto lo = instantiate(pattern::lower_restricted_avoidance, a, n);
    const auto lo1 = instantiate(pattern::lower_restricted_avoidance, a, n + 1);
    EXPECT_EQ(lo1.lbt, "F & a U a & ! a U ! a " + lo.lbt);
    EXPECT_EQ(instantiate(pattern::upper_restricted_avoidance, a, n).lbt, "! " + lo1.lbt);
    const auto ex = instantiate(pattern::exact_restricted_avoidance, a, n);
    EXPECT_EQ(ex.f.kind(), op::M);
    EXPECT_EQ(ex.f[0].atomic_propositions().size(), 1u);
  }
  EXPECT_EQ(instantiate(pattern::exact_restricted_avoidance, a, 2).lbt,
            "M & a F & ! a F a | ! a G | a G | ! a G | a G ! a");
}

TEST(Patterns, GroundedNamesAreQuotedWhereNeeded) {
  const std::vector<std::string> names{"desk_a", "desk a", "t", "F", "true", "U", "x\"y", "9lives"};
  for (const auto& x : names) {
    for (const auto& y : {std::string("b"), std::string("X")}) {
      const std::vector<std::string> props{x, y};
      const auto inst = instantiate(pattern::ordered_visit, props);
      const auto expected = formula::And(formula::U(formula::Not(formula::ap(y)), formula::ap(x)),
                                         formula::F(formula::ap(y)));
      EXPECT_EQ(inst.f, expected) << x;
      auto lbt = parse_lbt(inst.lbt);
      ASSERT_TRUE(lbt.ok()) << inst.lbt << ": " << lbt.message();
      EXPECT_EQ(lbt.value, expected) << inst.lbt;
      auto infix = parse_infix(inst.infix);
      ASSERT_TRUE(infix.ok()) << inst.infix << ": " << infix.message();
      EXPECT_EQ(infix.value, expected) << inst.infix;
    }
  }
  EXPECT_EQ(instantiate(pattern::visit, std::vector<std::string>{"desk_a", "t"}).lbt,
            "& F desk_a F \"t\"");
  EXPECT_EQ(instantiate(pattern::visit, std::vector<std::string>{"desk a"}).lbt, "F \"desk a\"");
}

TEST(Patterns, PlaceholdersAreDistinctAndAvoidOperatorLetters) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < 100; ++i) {
    const std::string p = placeholder(i);
    EXPECT_TRUE(seen.insert(p).second) << p;
    EXPECT_TRUE(is_bare_lbt_name(p)) << p;
    EXPECT_TRUE(is_bare_infix_name(p)) << p;
  }
  EXPECT_EQ(placeholder(0), "a");
  EXPECT_EQ(placeholder(4), "h");
  EXPECT_EQ(placeholder(16), "a1");
}

TEST(Patterns, CanonicalPrinterReadsBackTheSameFormula) {
  for (const auto& e : catalogue(6, true)) {
    EXPECT_EQ(parse_lbt(to_lbt(e.formula.f)).value, e.formula.f);
    EXPECT_EQ(parse_infix(to_infix(e.formula.f)).value, e.formula.f);
  }
}

}  // namespace
}  // namespace lang2ltl::ltl
