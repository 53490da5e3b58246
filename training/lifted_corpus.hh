// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The lifted translator's training corpus (training/, no libtorch): a split's human training
/// rows as (source tokens, program) pairs, plus synthetic variants made from those rows only
/// (list lengths the split does not hold out, and/or compositions) and grammar commands, none
/// of which may be a held-out formula (`leak_guard`), and the source vocabulary.

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/data/splits.hh"
#include "lang2ltl/data/synthetic.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/nlp/program.hh"
#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::training {

/// One training pair in model tokens.
struct pair_example {
  std::vector<std::string> source;   ///< tokenize_lifted(...).tokens
  std::vector<std::string> program;  ///< without <s> / </s>
  std::string pattern;               ///< the pattern (or "a&b" / "a|b" for compositions)
  int n = 0;
  std::vector<int> counts;           ///< the values of the count tokens #1, #2, ...
  bool human = false;                ///< a row of the split's training set, as it is
};

struct corpus_options {
  std::string split;             ///< empty: all human rows (the default model)
  /// More human rows, from CSV files of the dataset's format (`pattern_type,props,utterance,
  /// ltl_formula`): a user's own phrasings, trained on like the split's rows (fine-tuning).
  std::vector<std::string> extra_csv;
  nlp::target_style style = nlp::target_style::macro;
  int human_repeat = 4;          ///< each human row appears this many times per epoch
  int max_list = 7;              ///< synthetic list lengths 1..max_list
  int compositions = 6000;       ///< synthetic and/or compositions of two human rows
  /// Chance that each part of such a composition is drawn from the rows that name one place
  /// and no count ("go to a" + "but" + "never go to b"): people join short clauses most.
  double short_parts = 0.0;
  /// Chance that the second part names a place of the first ("go to a" + "and" + "whenever
  /// you visit a , go to b right after"), and that a choice starts with "either".
  double shared_places = 0.0;
  double either = 0.0;
  /// List-length variants also of rows that name one place per clause ("go to a and then go
  /// to b and then go to c" → two, four, ... places), not only of plain enumerations ("a , b
  /// and c"): a pattern's phrasings then come with every list length the split allows.
  bool clause_lists = false;
  /// List-length variants also of rows whose clauses each link two consecutive places of a
  /// chain ("do not go to c until b is visited and do not go to b until a is visited"): the
  /// ordered family's phrasings, with a place taken out or put in (`period_variant`).
  bool period_lists = false;
  /// Each training row that opens a sentence with an adverbial clause ("as soon as you get to
  /// a , you have to move to b") also as the same sentence with that clause put after its main
  /// clause ("you have to move to b as soon as you get to a"), same formula: which place
  /// triggers and which reacts is told by the subordinator, not by the order of mention. Read
  /// from the dataset's punctuated CSV, whose commas mark where the clause ends
  /// (`data::postposed_clauses`). The grammar commands of such forms come so half the time
  /// (`data::synth_options::postposed_clauses`).
  bool postposed_clauses = false;
  /// Commands drawn from the project's English grammar (data::synthesizer), with the split's
  /// held-out (pattern, n) pairs and types excluded (data::exclude_held_out).
  int synthetic = 0;
  double synthetic_composition_rate = 0.25;  ///< share of those that are 2-3 pattern compositions
  double synthetic_reused_places = data::synth_options{}.reused_places;
  double synthetic_choice_parts = 0.0;  ///< data::synth_options::choice_parts
  double synthetic_counted_steps = 0.0;  ///< data::synth_options::counted_steps
  double synthetic_stays = 0.0;          ///< data::synth_options::stays
  double synthetic_revisits = 0.0;       ///< data::synth_options::revisits
  double synthetic_afterthoughts = 0.0;  ///< data::synth_options::afterthoughts
  /// Human rows of a pattern type with few rows are repeated until the type has at least this
  /// many examples per epoch (0: no upsampling beyond human_repeat).
  int min_type_examples = 0;
  /// Distinct human training sentences moved to `corpus::validation` (seeded choice), never
  /// trained on, nor used for synthetic variants or compositions. The choice depends only on the
  /// split and this number, so runs with different seeds share it.
  int validation = 0;
  /// Pattern types whose every training row moves to `corpus::validation` and which are then
  /// held out like a type-holdout split's (synthetic data and compositions included): an inner
  /// type holdout, to choose a type-holdout configuration without the split's test rows.
  std::vector<std::string> validation_types;
  std::uint64_t seed = 1;
};

struct corpus {
  std::vector<pair_example> examples;
  std::size_t human_rows = 0;       ///< distinct human rows used
  std::size_t skipped_rows = 0;     ///< rows with no program (a letter missing from the text)
  int extra_rows = 0;               ///< rows read from corpus_options::extra_csv
  std::size_t synthetic = 0;
  std::size_t grammar_synthetic = 0;  ///< of `synthetic`, drawn from data::synthesizer
  std::size_t postposed = 0;        ///< rows added by `corpus_options::postposed_clauses`
  /// Synthetic examples dropped because their formula is, as a whole, an instance of a held-out
  /// (pattern, n) or type although their parts are not (`leak_guard`).
  std::size_t dropped_leaks = 0;
  std::vector<data::lifted_example> validation;  ///< held-out human rows (options.validation)
  data::held_out held;              ///< what the split holds out (and synthetic data avoids)
};

/// The list-length variants of a list-pattern example (`visit @0 @1 @2 ;` and the other five
/// list patterns), which give a pattern's human phrasings with other numbers of places. Both
/// need every place named once, in the program's order, and no count or quantifier ("both",
/// "all", "each", "either", "neither", "every"), and return false when the example is not of
/// their shape.
///
/// An enumeration ("visit @0 @1 and @2 in any order", only "and" / "or" / "then" / ... between
/// the places) becomes `k` >= 1 places, the last separator kept before the last place.
bool list_variant(const pair_example& e, int k, pair_example& out);
/// One place per clause ("go to @0 and then go to @1 and then go to @2 and finally go to @3"),
/// `k` >= 2 places: fewer drop middle clauses, more repeat the first clause's words ("and then
/// go to") before the last clause, so the opening and closing words stay. A two-place example
/// whose only clause closes the list ("finally", "lastly", "eventually", ...) is refused.
bool clause_variant(const pair_example& e, int k, pair_example& out);
/// A chain of clauses, each linking two consecutive places with the same words, the next clause
/// naming both one place further ("do not go to @0 until @1 is visited and do not go to @1
/// until @2 is visited and make sure you visit @0"; the ordered family's usual phrasing, which
/// names places twice and so is neither an enumeration nor one place per clause), `k` >= 2
/// places: fewer merge the first two clauses of the chain into one, dropping the place they
/// share ("do not go to @0 until @1 is visited and make sure you visit @0"), more write the
/// first clause twice with a new place between. The program must list each place once, and the
/// chain must run through the list in order or against it; counts are refused.
bool period_variant(const pair_example& e, int k, pair_example& out);

/// Whether a synthetic example's formula, as a whole, has the language of an instance of a
/// (pattern, n) or a type the split holds out, although its parts do not: two training rows
/// joined by "and" or "or" can make one held-out formula ("go to a" + "and" + "visit b" is
/// visit(a, b); "visit a exactly once" + "or" + "never visit a" is "at most once"). Read first
/// by ltl::recognize (on the formula and its simplification), then by language equivalence
/// against the held-out instances over the example's own propositions, in every order (symmetric
/// list patterns in one; orders are not tried beyond five propositions). Counts take the
/// example's values (1 where it has none). Every synthetic example of `build_corpus` passes it.
/// Not thread-safe (it owns a language checker).
class leak_guard {
 public:
  explicit leak_guard(data::held_out held);
  bool leaks(const pair_example& e);

 private:
  data::held_out held_;
  std::vector<std::pair<ltl::pattern, int>> held_pairs_;  ///< n 0: any number of places
  automata::language_checker checker_;
  std::map<std::vector<std::string>, bool> seen_;  ///< program -> verdict
};

/// Builds the corpus from the shared data folder (`data_dir`: the folder holding
/// lang2ltl_lifted/). Throws lang2ltl::error when the files cannot be read.
corpus build_corpus(const std::string& data_dir, const corpus_options& options);

/// The source vocabulary of a corpus: <pad> <unk>, every slot and count token, then the words.
nlp::vocabulary build_vocabulary(const corpus& c);

}  // namespace lang2ltl::training
