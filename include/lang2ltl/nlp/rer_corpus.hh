// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Training and evaluation corpora for referring-expression recognition and grounding (nlp
/// stage): the held-out protocol of issue 5 (half of the city landmark databases never seen in
/// training), grounded commands generated from lifted commands over those databases, and the
/// conversion to tagger examples. Entry points: `split_databases`, `generate_corpus`,
/// `load_city_databases`.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "lang2ltl/data/grounded.hh"
#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/nlp/embeddings.hh"
#include "lang2ltl/nlp/lexicon.hh"
#include "lang2ltl/nlp/reg.hh"
#include "lang2ltl/nlp/rer.hh"

namespace lang2ltl::nlp::rer {

/// A named landmark database.
struct database {
  std::string name;  ///< file stem, e.g. "boston"
  maps::semantic_map map;
};

/// Which databases train and which are held out: sorted by name, even positions train, odd
/// positions are held out (for the 11 shared cities: 6 train, 5 held out).
struct database_split {
  std::vector<std::string> train;
  std::vector<std::string> held_out;
};
database_split split_databases(std::vector<std::string> names);

/// Reads every `*.json` of `dir` as a landmark database (maps::parse_semantic_map), sorted by
/// name. \throws lang2ltl::error{kind::io} when unreadable, {kind::input} when a file is not
/// a map.
std::vector<database> load_databases(const std::string& dir);

/// Lifted commands are split by CSV row too: rows with csv_row % holdout_mod == 0 are kept for
/// evaluation only (so held-out figures also use unseen sentences).
inline bool is_eval_row(int csv_row, int holdout_mod = 5) {
  return holdout_mod > 0 && csv_row >= 0 && csv_row % holdout_mod == 0;
}

struct corpus_options {
  int passes = 2;          ///< each lifted command is grounded this many times per database
  std::uint64_t seed = 1;
  data::grounded_options grounding{};  ///< seed is derived from `seed` and the database
  bool skip_adjacent = true;  ///< leave out commands with has_adjacent_placeholders
};

/// Grounded commands: every lifted command, `passes` times, over every database.
std::vector<data::grounded_command> generate_corpus(std::span<const database> databases,
                                                    std::span<const data::lifted_example> lifted,
                                                    const corpus_options& options = {});

/// True when two placeholders follow each other with no separator ("visit k b and h"): with
/// multi-word names such lists are ambiguous even for people, so training skips them.
bool has_adjacent_placeholders(const data::lifted_example& e);

/// The tagger example of a grounded command (its non-pronoun spans).
example to_example(const data::grounded_command& g);

/// The lifted commands of the shared CSV (`symbolic_batch12_noperm_pun.csv`, punctuation
/// kept), split into training rows and evaluation rows by `is_eval_row`.
/// \throws lang2ltl::error{kind::io} / {kind::input}.
struct lifted_split {
  std::vector<data::lifted_example> train, eval;
};
lifted_split load_lifted_split(const std::string& csv_path, int holdout_mod = 5);

/// The shipped tagger's recipe: what `train_city_tagger` trains on.
struct city_tagger_recipe {
  int passes = 3;                 ///< groundings of each training sentence per database
  std::size_t synthetic = 3000;   ///< synthetic lifted commands (data::synthesizer), grounded once
  double composition_rate = 0.3;  ///< share of those that are compositions
  std::uint64_t seed = 1;
  train_options training{.epochs = 10, .hash_bits = 20};
};

/// What `train_city_tagger` trained on.
struct city_tagger_report {
  std::vector<std::string> databases;  ///< the training databases (cities and indoor maps)
  std::size_t commands = 0;
  train_report training;
};

/// Trains the shipped tagger: the training half of the city databases in `landmarks_dir`
/// (split_databases) and every indoor map in `indoor_dir` (may be empty), grounded with the
/// training rows of `lifted_csv` (is_eval_row false) and synthetic commands; word classes from
/// `vectors` and `lex` (either may be empty). Deterministic for a recipe.
/// \throws lang2ltl::error (io / input) when a database or the CSV cannot be read.
tagger train_city_tagger(const std::string& landmarks_dir, const std::string& indoor_dir,
                         const std::string& lifted_csv, const embeddings& vectors,
                         const lexicon& lex, const city_tagger_recipe& recipe = {},
                         city_tagger_report* report = nullptr);

/// The held-out RER evaluation set of issue 5: the evaluation rows of `lifted_csv`
/// (is_eval_row) grounded `passes` times over each of the held-out half of `databases`
/// (split_databases). \throws lang2ltl::error (io / input) when the CSV cannot be read.
std::vector<data::grounded_command> held_out_commands(std::span<const database> databases,
                                                      const std::string& lifted_csv, int passes,
                                                      std::uint64_t seed);

/// RER accuracy: the share of commands whose expression spans are exactly the gold ones.
struct rer_accuracy {
  double alone = 0;           ///< the tagger's spans
  double with_map_check = 0;  ///< after reg::cross_check against the command's database
  std::size_t commands = 0;
};

/// Scores `t` on grounded commands over `databases` (each command names its database in
/// `rec.source`, "grounded NAME"). `on_miss`, if set, sees each command the map check leaves
/// wrong with the spans found. \throws std::out_of_range when a command's database is absent.
rer_accuracy score_tagger(
    const tagger& t, std::span<const data::grounded_command> commands,
    std::span<const database> databases, const reg::resources& resources,
    const std::function<void(const data::grounded_command&, const std::vector<span>&)>& on_miss =
        {});

/// Word classes for the tagger: k-means clusters of the `max_words` most frequent vectors and
/// the WordNet parts of speech of those words (either resource may be empty).
word_class_table make_word_classes(const embeddings& vectors, const lexicon& lex,
                                   std::size_t max_words = 30000, int clusters = 128);

}  // namespace lang2ltl::nlp::rer
