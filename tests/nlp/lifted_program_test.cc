// SPDX-License-Identifier: MIT
// The lifted translator's output language: grammar, expansion, and gold formula -> program.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/nlp/program.hh"
#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::nlp {
namespace {

std::vector<std::string> split(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Program, ExpandsPatternsAsTheDatasetWritesThem) {
  std::vector<std::string> abc{"a", "b", "c"};
  EXPECT_EQ(expand_pattern("visit", abc), "& F a & F b F c");
  EXPECT_EQ(expand_pattern("ordered_visit", abc), "& U ! b a & U ! c b F c");
  EXPECT_EQ(expand_pattern("strictly_ordered_visit", abc),
            "& & U ! b a & U ! c b F c & U ! a U a U ! a b U ! b U b U ! b c");
  std::vector<std::string> a{"a"};
  EXPECT_EQ(expand_pattern("exact_restricted_avoidance", a, 2),
            "M & a F & ! a F a | ! a G | a G | ! a G | a G ! a");
  EXPECT_EQ(expand_pattern("upper_restricted_avoidance", a, 1), "! F & a U a & ! a U ! a F a");
  EXPECT_THROW(expand_pattern("wait", a), std::invalid_argument);
  EXPECT_THROW(expand_pattern("no_such_pattern", a), std::invalid_argument);
}

TEST(Program, MacrosAgreeWithTheLtlPatternCatalogue) {
  const std::vector<std::string> letters{"a", "b", "c", "d", "h", "j", "k", "l"};
  for (auto name : pattern_names()) {
    auto p = ltl::pattern_from_name(name);
    ASSERT_TRUE(p.has_value()) << name;
    auto ar = ltl::arity(*p);
    for (int n = 1; n <= 8; ++n) {
      std::vector<std::string> props;
      int count = 0;
      if (ar.kind == ltl::arity_kind::counted) {
        props = {"b"};
        count = n;
      } else {
        if (static_cast<std::size_t>(n) < ar.min_props) continue;
        if (ar.max_props != 0 && static_cast<std::size_t>(n) > ar.max_props) continue;
        props.assign(letters.begin(), letters.begin() + n);
      }
      EXPECT_EQ(expand_pattern(name, props, count), ltl::instantiate(*p, props, count).lbt)
          << name << " n=" << n;
    }
  }
}

TEST(Program, EveryHumanRowHasAMacroProgramThatExpandsBackExactly) {
  auto rows = data::parse_lifted_csv(
      read(std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted/symbolic_batch12_noperm.csv"));
  ASSERT_TRUE(rows.ok()) << rows.message();
  ASSERT_GT(rows.value.size(), 1000u);
  int failed = 0, reversed = 0;
  for (const auto& r : rows.value) {
    auto cmd = tokenize_lifted(r.utterance);
    for (auto style : {target_style::macro, target_style::raw}) {
      auto prog = program_for_formula(r.ltl, cmd, style, r.pattern_type);
      if (!prog) {
        ++failed;
        continue;
      }
      if (style == target_style::macro) {
        // the row's pattern is the program's macro (after the raw operators that shift a count
        // by one: "not two or more times" is `! lower_restricted_avoidance @0 #1`)
        auto macro = std::find_if(prog->begin(), prog->end(), [](const std::string& t) {
          return std::find(pattern_names().begin(), pattern_names().end(), t) !=
                 pattern_names().end();
        });
        ASSERT_NE(macro, prog->end()) << r.utterance;
        if (macro != prog->begin()) {
          EXPECT_EQ(*macro, "lower_restricted_avoidance") << r.utterance;
          EXPECT_TRUE(r.pattern_type == "upper_restricted_avoidance" ||
                      r.pattern_type == "lower_restricted_avoidance") << r.utterance;
        } else {
          EXPECT_EQ(*macro, r.pattern_type) << r.utterance;
        }
      }
      // the program and its reversed-list form expand back, and the grammar accepts both
      const auto marked = mark_reversed_lists(*prog);
      if (marked != *prog) ++reversed;
      for (const auto& p : {*prog, marked}) {
        auto back = expand_program(p, cmd);
        ASSERT_TRUE(back.ok()) << back.message();
        EXPECT_EQ(back.value, r.ltl) << r.utterance;
        program_grammar g(static_cast<int>(cmd.letters.size()),
                          static_cast<int>(cmd.counts.size()), 256);
        for (const auto& t : p) {
          auto id = program_token_id(t);
          ASSERT_TRUE(g.allows(id)) << t << " in " << r.utterance;
          g.push(id);
        }
        EXPECT_TRUE(g.complete());
        EXPECT_TRUE(g.allows(program_eos));
      }
    }
  }
  EXPECT_LE(failed, 10);  // rows whose formula names a letter the utterance does not
  EXPECT_GT(reversed, 20);  // chains told against their order ("c , but only after b ...")
}

TEST(Program, AReversedListIsWrittenInMentionOrder) {
  // "visit a only after b , and b only after c" is ordered_visit(c, b, a)
  const auto cmd = tokenize_lifted("visit a only after b , and b only after c");
  const auto plain = split("ordered_visit @2 @1 @0 ;");
  const auto marked = mark_reversed_lists(plain);
  EXPECT_EQ(marked, split("ordered_visit reversed @0 @1 @2 ;"));
  const std::vector<std::string> cba{"c", "b", "a"};
  EXPECT_EQ(expand_program(marked, cmd).value, expand_pattern("ordered_visit", cba));
  // only strictly falling lists of two or more places, inside compositions too
  EXPECT_EQ(mark_reversed_lists(split("& visit @0 ; ordered_visit @1 @0 @2 ;")),
            split("& visit @0 ; ordered_visit @1 @0 @2 ;"));
  EXPECT_EQ(mark_reversed_lists(split("& patrolling @2 @0 ; G ! @1")),
            split("& patrolling reversed @0 @2 ; G ! @1"));
  // the grammar: `reversed` opens a list only, once, and the list then needs two places
  program_grammar g(3, 0);
  EXPECT_FALSE(g.allows(program_token_id(reversed_token)));
  g.push(program_token_id("ordered_visit"));
  ASSERT_TRUE(g.allows(program_token_id(reversed_token)));
  g.push(program_token_id(reversed_token));
  EXPECT_FALSE(g.allows(program_token_id(reversed_token)));
  g.push(program_token_id("@0"));
  EXPECT_FALSE(g.allows(program_token_id(";")));
  EXPECT_FALSE(g.allows(program_token_id(reversed_token)));
  g.push(program_token_id("@1"));
  EXPECT_TRUE(g.allows(program_token_id(";")));
  EXPECT_FALSE(expand_program(split("ordered_visit reversed @0 ;"), cmd).ok());
}

TEST(Program, CountsComeFromTheCommand) {
  auto cmd = tokenize_lifted("visit b at least 12 times");
  auto prog = split("lower_restricted_avoidance @0 #1");
  auto f = expand_program(prog, cmd);
  ASSERT_TRUE(f.ok());
  std::vector<std::string> b{"b"};
  EXPECT_EQ(f.value, expand_pattern("lower_restricted_avoidance", b, 12));
}

TEST(Program, ACountOneOffTheCommandsNumberKeepsItsToken) {
  const std::vector<std::string> b{"b"};
  // The target of `pattern`(b, count) for `command`, which must expand back to the formula.
  auto target = [&](std::string_view command, std::string_view pattern, int count) {
    const auto cmd = tokenize_lifted(command);
    const auto ltl = expand_pattern(pattern, b, count);
    auto prog = program_for_formula(ltl, cmd, target_style::macro, pattern);
    if (!prog) return std::string("(none)");
    auto back = expand_program(*prog, cmd);
    EXPECT_TRUE(back.ok() && back.value == ltl) << command;
    std::string out;
    for (const auto& t : *prog) out += (out.empty() ? "" : " ") + t;
    return out;
  };
  // "not 8 or more times" is at most 7: the program names the command's 8, not a literal 7
  EXPECT_EQ(target("you can not visit b 8 or more times", "upper_restricted_avoidance", 7),
            "! lower_restricted_avoidance @0 #1");
  // "more than 9 times" is at least 10: one visit more before lower_restricted_avoidance #1
  EXPECT_EQ(target("visit b more than 9 times", "lower_restricted_avoidance", 10),
            "F & @0 U @0 & ! @0 U ! @0 lower_restricted_avoidance @0 #1");
  // the count itself offered: the macro takes it as it is
  EXPECT_EQ(target("never visit b more than 7 times", "upper_restricted_avoidance", 7),
            "upper_restricted_avoidance @0 #1");
}

TEST(Program, CoverageAdmitsOnlyProgramsUsingEverySlot) {
  program_grammar g(3, 0, 96, /*cover_slots=*/true);
  g.push(program_token_id("visit"));
  g.push(program_token_id("@0"));
  EXPECT_FALSE(g.allows(program_token_id(";")));  // @1 and @2 would be left out
  g.push(program_token_id("@2"));
  EXPECT_FALSE(g.allows(program_token_id(";")));
  EXPECT_TRUE(g.allows(program_token_id("@0")));  // a repeat is fine: the list can grow
  g.push(program_token_id("@1"));
  EXPECT_TRUE(g.allows(program_token_id(";")));
  // a pair macro takes exactly two places: with three slots only a composition can hold them
  program_grammar p(3, 0, 96, true);
  EXPECT_FALSE(p.allows(program_token_id("prompt_reaction")));
  p.push(program_token_id("&"));
  p.push(program_token_id("prompt_reaction"));
  p.push(program_token_id("@0"));
  p.push(program_token_id("@1"));
  EXPECT_FALSE(p.allows(program_token_id("@0")));  // the last expression must bring @2
  EXPECT_TRUE(p.allows(program_token_id("@2")));
  EXPECT_TRUE(p.allows(program_token_id("F")));
  // without coverage the same prefix may end with a used slot
  program_grammar q(3, 0, 96);
  for (auto t : {"&", "prompt_reaction", "@0", "@1"}) q.push(program_token_id(t));
  EXPECT_TRUE(q.allows(program_token_id("@0")));
}

TEST(Program, GrammarOnlyAdmitsCompletePrograms) {
  program_grammar g(2, 0, 8);
  EXPECT_FALSE(g.allows(program_eos));
  EXPECT_FALSE(g.allows(program_token_id("@2")));  // the command offers two slots
  EXPECT_FALSE(g.allows(program_token_id(";")));
  EXPECT_FALSE(g.allows(program_token_id("#1")));
  g.push(program_token_id("&"));
  g.push(program_token_id("visit"));
  EXPECT_FALSE(g.allows(program_token_id(";")));  // a list needs a place first
  g.push(program_token_id("@0"));
  g.push(program_token_id(";"));
  g.push(program_token_id("G"));
  g.push(program_token_id("!"));
  // two tokens used of 8 ... 6 used, 2 left: a binary operator cannot be completed
  EXPECT_FALSE(g.allows(program_token_id("&")));
  EXPECT_FALSE(g.allows(program_token_id("visit")));
  EXPECT_TRUE(g.allows(program_token_id("@1")));
  g.push(program_token_id("@1"));
  EXPECT_TRUE(g.complete());
  EXPECT_THROW(g.push(program_token_id("@1")), std::invalid_argument);
  auto bad = expand_program(split("& visit @0 ;"), tokenize_lifted("a"));
  EXPECT_FALSE(bad.ok());
}

}  // namespace
}  // namespace lang2ltl::nlp
