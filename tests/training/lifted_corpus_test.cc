// SPDX-License-Identifier: MIT
// The lifted translator's training corpus: list-length variants, and the leak control of the
// formula and type holdouts, checked against the held-out test formulas by language
// equivalence (an oracle independent of the corpus's own syntactic guard).
#include "training/lifted_corpus.hh"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/random.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::training {
namespace {

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

pair_example example(std::string_view pattern, std::string_view source, std::string_view program) {
  pair_example e;
  e.pattern = pattern;
  e.source = words(source);
  e.program = words(program);
  std::set<std::string> places;  // distinct, as the dataset's props
  for (const auto& t : e.source)
    if (t[0] == '@') places.insert(t);
  e.n = static_cast<int>(places.size());
  return e;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& t : v) {
    if (!s.empty()) s += ' ';
    s += t;
  }
  return s;
}

TEST(LiftedCorpus, ClauseVariantsKeepTheOpeningAndClosingWords) {
  const auto e = example("sequenced_visit",
                         "first go to @0 and then go to @1 and then go to @2 and finally go to @3",
                         "sequenced_visit @0 @1 @2 @3 ;");
  pair_example v;
  ASSERT_TRUE(clause_variant(e, 2, v));
  EXPECT_EQ(joined(v.source), "first go to @0 and finally go to @1");
  EXPECT_EQ(joined(v.program), "sequenced_visit @0 @1 ;");
  EXPECT_EQ(v.n, 2);
  ASSERT_TRUE(clause_variant(e, 3, v));
  EXPECT_EQ(joined(v.source), "first go to @0 and then go to @1 and finally go to @2");
  ASSERT_TRUE(clause_variant(e, 6, v));
  EXPECT_EQ(joined(v.source),
            "first go to @0 and then go to @1 and then go to @2 and then go to @3 and then go to "
            "@4 and finally go to @5");
  EXPECT_EQ(joined(v.program), "sequenced_visit @0 @1 @2 @3 @4 @5 ;");
  EXPECT_FALSE(clause_variant(e, 1, v));

  // two places: the only clause repeats unless it closes the list
  ASSERT_TRUE(clause_variant(example("visit", "reach @0 also walk to @1 please", "visit @0 @1 ;"), 3, v));
  EXPECT_EQ(joined(v.source), "reach @0 also walk to @1 also walk to @2 please");
  EXPECT_FALSE(clause_variant(example("sequenced_visit", "go to @0 and finally @1", "sequenced_visit @0 @1 ;"), 3, v));
}

TEST(LiftedCorpus, VariantsNeedEveryPlaceOnceInTheProgramsOrder) {
  pair_example v;
  // a place named twice
  EXPECT_FALSE(clause_variant(example("strictly_ordered_visit", "go to @0 then @1 never return to @0",
                                      "strictly_ordered_visit @0 @1 ;"), 3, v));
  // the program lists the places in another order ("go to a after b")
  EXPECT_FALSE(clause_variant(example("sequenced_visit", "go to @0 after you go to @1",
                                      "sequenced_visit @1 @0 ;"), 3, v));
  // a quantifier over the whole list
  EXPECT_FALSE(clause_variant(example("visit", "go to @0 go to @1 and go to @2 all of them",
                                      "visit @0 @1 @2 ;"), 4, v));
  // a count
  EXPECT_FALSE(clause_variant(example("visit", "go to @0 #1 times and go to @1", "visit @0 @1 ;"), 3, v));
  // an enumeration is list_variant's: it also goes down to one place
  const auto list = example("visit", "visit @0 @1 and @2 in any order", "visit @0 @1 @2 ;");
  ASSERT_TRUE(list_variant(list, 1, v));
  EXPECT_EQ(joined(v.source), "visit @0 in any order");
  ASSERT_TRUE(list_variant(list, 4, v));
  EXPECT_EQ(joined(v.source), "visit @0 @1 @2 and @3 in any order");
  EXPECT_FALSE(list_variant(example("visit", "go to @0 and then go to @1", "visit @0 @1 ;"), 3, v));
}

TEST(LiftedCorpus, PeriodVariantsTakeAChainedPlaceOutOrPutOneIn) {
  // "do not go to c until you visit b and do not go to b until you visit a and make sure you
  // visit c": c = @0, b = @1, a = @2, the order a b c
  const auto e = example("ordered_visit",
                         "do not go to @0 until you visit @1 and do not go to @1 until you visit "
                         "@2 and make sure you visit @0",
                         "ordered_visit @2 @1 @0 ;");
  pair_example v;
  ASSERT_TRUE(period_variant(e, 2, v));
  EXPECT_EQ(joined(v.source), "do not go to @0 until you visit @1 and make sure you visit @0");
  EXPECT_EQ(joined(v.program), "ordered_visit @1 @0 ;");
  EXPECT_EQ(v.n, 2);
  EXPECT_FALSE(v.human);
  ASSERT_TRUE(period_variant(e, 4, v));
  EXPECT_EQ(joined(v.source),
            "do not go to @0 until you visit @1 and do not go to @1 until you visit @2 and do not "
            "go to @2 until you visit @3 and make sure you visit @0");
  EXPECT_EQ(joined(v.program), "ordered_visit @3 @2 @1 @0 ;");
  ASSERT_TRUE(period_variant(e, 5, v));
  EXPECT_EQ(joined(v.program), "ordered_visit @4 @3 @2 @1 @0 ;");

  // the chain after an opening clause that names its first place, in the list's order, the
  // last clause without "and"
  const auto f = example("strictly_ordered_visit",
                         "visit @0 first and do not go to @1 before @0 and do not go to @2 before "
                         "@1 never return to a place",
                         "strictly_ordered_visit @0 @1 @2 ;");
  ASSERT_TRUE(period_variant(f, 2, v));
  EXPECT_EQ(joined(v.source), "visit @0 first and do not go to @1 before @0 never return to a place");
  EXPECT_EQ(joined(v.program), "strictly_ordered_visit @0 @1 ;");
  ASSERT_TRUE(period_variant(f, 4, v));
  EXPECT_EQ(joined(v.source),
            "visit @0 first and do not go to @1 before @0 and do not go to @2 before @1 and do "
            "not go to @3 before @2 never return to a place");
  EXPECT_EQ(joined(v.program), "strictly_ordered_visit @0 @1 @2 @3 ;");

  // no chain: one place per clause, a chain against the program's order, a count
  EXPECT_FALSE(period_variant(example("sequenced_visit", "go to @0 then go to @1 then go to @2",
                                      "sequenced_visit @0 @1 @2 ;"), 4, v));
  EXPECT_FALSE(period_variant(example("ordered_visit",
                                      "do not go to @0 until @1 and do not go to @1 until @2",
                                      "ordered_visit @0 @2 @1 ;"), 4, v));
  EXPECT_FALSE(period_variant(example("ordered_visit",
                                      "do not go to @0 until @1 and do not go to @1 until @2 #1 times",
                                      "ordered_visit @2 @1 @0 ;"), 4, v));
}

TEST(LiftedCorpus, PostposedRowsKeepTheirFormulaAndSpareTheValidationRows) {
  const std::string data_dir = std::string(L2L_SHARED_DIR) + "/data";
  corpus_options o;
  o.split = "utt_0.2_1";
  o.compositions = 0;
  o.validation = 200;
  o.postposed_clauses = true;
  const auto c = build_corpus(data_dir, o);
  ASSERT_GT(c.postposed, 10u);
  o.postposed_clauses = false;
  const auto plain = build_corpus(data_dir, o);
  EXPECT_EQ(plain.postposed, 0u);
  EXPECT_EQ(c.human_rows, plain.human_rows);
  // a program with its slots renamed in order of appearance: the formula up to place names
  const auto by_appearance = [](std::vector<std::string> program) {
    std::map<std::string, std::string> name;
    for (auto& t : program)
      if (t[0] == '@') t = name.emplace(t, "@" + std::to_string(name.size())).first->second;
    return program;
  };
  std::set<std::vector<std::string>> sources;
  std::map<std::string, std::set<std::vector<std::string>>> programs;
  for (const auto& e : plain.examples) {
    sources.insert(e.source);
    programs[e.pattern].insert(by_appearance(e.program));
  }
  std::set<std::vector<std::string>> validation;
  for (const auto& r : c.validation) validation.insert(nlp::tokenize_lifted(r.utterance).tokens);
  std::size_t added = 0;
  for (const auto& e : c.examples) {
    if (sources.count(e.source)) continue;
    ++added;
    EXPECT_FALSE(e.human);
    EXPECT_FALSE(validation.count(e.source)) << joined(e.source);
    // a training row's formula, its places renamed by their new order of mention
    EXPECT_TRUE(programs[e.pattern].count(by_appearance(e.program))) << joined(e.source);
  }
  EXPECT_GE(added, c.postposed);  // each is repeated like a human row
}

TEST(LiftedCorpus, ACompositionThatIsAHeldOutFormulaLeaks) {
  data::held_out h;
  h.pattern_n = {{"visit", 2}, {"visit", 1}, {"ordered_visit", 2}};
  leak_guard held(h);
  auto composed = example("visit&visit", "go to @0 and also go to @1", "& visit @0 ; visit @1 ;");
  EXPECT_TRUE(held.leaks(composed));  // visit(a, b)
  auto same_place = example("visit&visit", "go to @0 and also go to @0", "& visit @0 ; visit @0 ;");
  EXPECT_TRUE(held.leaks(same_place));  // F a
  auto ordered = example("visit&past_avoidance", "go to @0 but not before @1", "& visit @0 ; U ! @0 @1");
  EXPECT_TRUE(held.leaks(ordered));  // ordered_visit(b, a)
  auto counted = example("visit&lower_restricted_avoidance", "go to @0 and go to @1 #1 times",
                         "& visit @0 ; lower_restricted_avoidance @1 #1");
  counted.counts = {1};
  EXPECT_TRUE(held.leaks(counted));
  counted.counts = {3};
  EXPECT_FALSE(held.leaks(counted));
  // read by language, not by shape: "exactly once, or never" is "at most once"
  data::held_out types;
  types.pattern_types = {"upper_restricted_avoidance"};
  leak_guard by_type(types);
  auto at_most_once = example("exact_restricted_avoidance|global_avoidance",
                              "visit @0 exactly once or never visit @0",
                              "| exact_restricted_avoidance @0 =1 global_avoidance @0 ;");
  EXPECT_TRUE(by_type.leaks(at_most_once));
  auto at_least_once = example("lower_restricted_avoidance|global_avoidance",
                               "visit @0 at least once or never visit @0",
                               "| lower_restricted_avoidance @0 =1 global_avoidance @0 ;");
  EXPECT_FALSE(by_type.leaks(at_least_once));
  auto avoid = example("visit&global_avoidance", "go to @0 and never go to @1", "& visit @0 ; global_avoidance @1 ;");
  EXPECT_FALSE(held.leaks(avoid));
  EXPECT_FALSE(leak_guard(data::held_out{}).leaks(composed));
}

// 1500 compositions and grammar commands, fewer under L2L_TEST_SCALE (the sanitizer build).
int scaled_count() {
  double scale = 1.0;
  if (const char* s = std::getenv("L2L_TEST_SCALE")) scale = std::atof(s);
  return std::max(300, static_cast<int>(1500 * scale));
}

// Whether one of a few thousand random lasso words satisfies exactly one of f and g (the
// independent evaluator; a proof that they differ where the automata are too large to compare).
bool a_word_separates(const ltl::formula& f, const ltl::formula& g, std::uint64_t seed) {
  ltl::random_lasso_options o;
  o.seed = seed;
  o.max_prefix = 16;
  o.max_cycle = 6;
  for (const auto& x : {f, g})
    for (const auto& a : x.atomic_propositions())
      if (std::find(o.propositions.begin(), o.propositions.end(), a) == o.propositions.end())
        o.propositions.push_back(a);
  ltl::random_lasso_generator words(o);
  for (int i = 0; i < 5000; ++i) {
    const auto w = words.next();
    if (ltl::holds(f, w) != ltl::holds(g, w)) return true;
  }
  return false;
}

// Every synthetic example of a holdout's corpus, read as a formula over a b c d h, against every
// formula of the split's test rows on the same letters: none may have the same language.
void expect_no_held_out_formula(const std::string& split, nlp::target_style style) {
  const std::string data_dir = std::string(L2L_SHARED_DIR) + "/data";
  corpus_options o;
  o.split = split;
  o.style = style;
  o.compositions = scaled_count();
  o.short_parts = 0.5;
  o.shared_places = 0.3;
  o.either = 0.5;
  o.synthetic = scaled_count();
  o.clause_lists = true;
  o.period_lists = true;
  o.postposed_clauses = true;
  const auto c = build_corpus(data_dir, o);
  ASSERT_GT(c.synthetic, static_cast<std::size_t>(o.compositions)) << split;

  std::ifstream gz(data_dir + "/lang2ltl_lifted/splits/" + split + ".test.tsv.gz", std::ios::binary);
  std::stringstream bytes;
  bytes << gz.rdbuf();
  const auto test = data::parse_split_tsv(data::gunzip(bytes.str()));
  ASSERT_TRUE(test.ok()) << test.message();
  std::map<std::set<std::string>, std::set<std::string>> held_by_letters;
  for (const auto& r : test.value) {
    auto f = ltl::parse_lbt(r.ltl);
    ASSERT_TRUE(f.ok()) << r.ltl;
    std::set<std::string> letters;
    for (const auto& w : words(r.ltl))
      if (w.size() == 1 && std::islower(static_cast<unsigned char>(w[0]))) letters.insert(w);
    held_by_letters[letters].insert(r.ltl);
  }

  automata::language_checker checker;
  std::set<std::vector<std::string>> seen;
  std::size_t compared = 0;
  for (const auto& e : c.examples) {
    if (e.human || !seen.insert(e.program).second) continue;  // the split's own rows are its training set
    nlp::tokenized_command cmd;
    int slots = 0;
    for (const auto& t : e.program)
      if (t[0] == '@') slots = std::max(slots, std::stoi(t.substr(1)) + 1);
    if (slots > 5) continue;  // no held-out formula has more than five places
    for (int i = 0; i < slots; ++i) cmd.letters.emplace_back(1, "abcdh"[i]);
    cmd.counts = e.counts;
    while (cmd.counts.size() < 8) cmd.counts.push_back(1);
    const auto lbt = nlp::expand_program(e.program, cmd);
    ASSERT_TRUE(lbt.ok()) << joined(e.program);
    std::set<std::string> letters;
    for (const auto& w : words(lbt.value))
      if (w.size() == 1 && std::islower(static_cast<unsigned char>(w[0]))) letters.insert(w);
    const auto it = held_by_letters.find(letters);
    if (it == held_by_letters.end()) continue;
    const auto f = ltl::parse_lbt(lbt.value).value;
    for (const auto& h : it->second) {
      ++compared;
      const auto held_formula = ltl::parse_lbt(h).value;
      bool same = false;
      try {
        same = checker.are_equivalent(f, held_formula);
      } catch (const error& x) {
        if (x.which() != error::kind::limit) throw;
        // too large for the automata: a word that tells them apart proves them different
        same = !a_word_separates(f, held_formula, compared);
      }
      ASSERT_FALSE(same)
          << split << ": the training example \"" << joined(e.source) << "\" (" << e.pattern
          << ", " << lbt.value << ") is the held-out formula " << h;
    }
  }
  EXPECT_GT(compared, 0u) << split;
}

TEST(LiftedCorpus, FormulaHoldoutsNeverTrainOnAHeldOutFormula) {
  for (int fold = 0; fold < 5; ++fold)
    expect_no_held_out_formula("ltl_formula_9_42_fold" + std::to_string(fold), nlp::target_style::macro);
}

TEST(LiftedCorpus, TypeHoldoutsNeverTrainOnAHeldOutFormula) {
  for (int fold = 0; fold < 5; ++fold)
    for (auto style : {nlp::target_style::macro, nlp::target_style::raw})
      expect_no_held_out_formula("ltl_type_3_42_fold" + std::to_string(fold), style);
}

TEST(LiftedCorpus, ValidationTypesAreHeldOutLikeATypeHoldout) {
  const std::string data_dir = std::string(L2L_SHARED_DIR) + "/data";
  corpus_options o;
  o.split = "ltl_type_3_42_fold0";  // holds out visit, the lower restricted avoidance, ...
  o.compositions = scaled_count();
  o.short_parts = 0.5;
  o.synthetic = scaled_count();
  o.validation_types = {"patrolling", "global_avoidance"};
  const auto c = build_corpus(data_dir, o);
  ASSERT_FALSE(c.validation.empty());
  for (const auto& r : c.validation)
    EXPECT_TRUE(r.pattern_type == "patrolling" || r.pattern_type == "global_avoidance") << r.utterance;
  EXPECT_TRUE(c.held.pattern_types.contains("patrolling"));
  EXPECT_TRUE(c.held.pattern_types.contains("visit"));
  std::size_t synthetic = 0;
  for (const auto& e : c.examples) {
    synthetic += !e.human;
    for (const auto& t : e.program)
      ASSERT_TRUE(t != "patrolling" && t != "global_avoidance")
          << (e.human ? "human" : "synthetic") << " example \"" << joined(e.source) << "\": " << joined(e.program);
  }
  EXPECT_GT(synthetic, 0u);

  o.validation_types = {"visits"};
  try {
    build_corpus(data_dir, o);
    FAIL() << "an unknown validation type was accepted";
  } catch (const error& x) {
    EXPECT_EQ(x.which(), error::kind::input);
    EXPECT_NE(std::string(x.what()).find("visits"), std::string::npos);
  }
}

TEST(LiftedCorpus, ExtraRowsAreTrainedOnAsHumanRows) {
  const std::string data_dir = std::string(L2L_SHARED_DIR) + "/data";
  const auto dir = std::filesystem::temp_directory_path() / "l2l_extra_rows_test";
  std::filesystem::create_directories(dir);
  const auto csv = (dir / "mine.csv").string();
  {
    std::ofstream f(csv);
    f << "pattern_type,props,utterance,ltl_formula\n"
         "patrolling,\"['a', 'b']\",never cease roaming between a and b,& G F a G F b\n"
         "visit,['a'],swing past a,F a\n";
  }
  corpus_options o;
  o.split = "utt_0.2_0";
  o.compositions = 0;
  const auto plain = build_corpus(data_dir, o);
  o.extra_csv = {csv};
  o.postposed_clauses = true;  // extra rows have no punctuated version: left alone
  const auto c = build_corpus(data_dir, o);
  EXPECT_EQ(c.extra_rows, 2);
  EXPECT_EQ(c.human_rows, plain.human_rows + 2);
  const auto has = [&](std::string_view source, std::string_view program) {
    return std::any_of(c.examples.begin(), c.examples.end(), [&](const pair_example& e) {
      return e.human && joined(e.source) == source && joined(e.program) == program;
    });
  };
  EXPECT_TRUE(has("never cease roaming between @0 and @1", "patrolling @0 @1 ;"));
  EXPECT_TRUE(has("swing past @0", "visit @0 ;"));

  {
    std::ofstream f(csv);
    f << "pattern_type,props,utterance,ltl_formula\nvisit,['a'],\"swing past a,F a\n";
  }
  try {
    build_corpus(data_dir, o);
    FAIL() << "a malformed extra CSV was accepted";
  } catch (const error& x) {
    EXPECT_EQ(x.which(), error::kind::input);
    EXPECT_NE(std::string(x.what()).find("mine.csv"), std::string::npos) << x.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lang2ltl::training
