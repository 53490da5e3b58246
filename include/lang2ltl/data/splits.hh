// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The paper's 15 holdout splits (`splits/<name>.test.tsv.gz`): gzip in memory, the test-set
/// TSV reader, and each split's training set (the CSV rows no test row names, expanded), plus
/// what a split holds out so that synthetic data can avoid leaking it.

#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/lifted_dataset.hh"

namespace lang2ltl::data {

/// One row of a split's test set, columns as in the shared TSV.
struct split_row {
  std::string pattern_type;
  int nprops = 0;          ///< distinct letters (1 for restricted avoidances)
  std::string prop_perm;   ///< space-separated; prop_perm[i] replaced the i-th of a b c d h
  std::string utterance;
  std::string ltl;
  std::string t5_tcd_output;  ///< the paper model's output on this row (may be malformed)
  bool t5_tcd_correct = false;
  int csv_row = -1;        ///< 0-based data row of symbolic_batch12_noperm.csv
};

/// Decompresses gzip (or zlib) bytes, all members; throws `error{kind::input}` on corrupt or
/// truncated data.
std::string gunzip(std::string_view gz_bytes);

/// Reads a split's test TSV (header line with the 8 columns above, tab-separated, no quoting).
/// Diagnostics carry 1-based line numbers.
parsed<std::vector<split_row>> parse_split_tsv(std::string_view tsv_text);

/// The 15 split names: utt_0.2_{0,1,2,42,111}, ltl_formula_9_42_fold{0..4},
/// ltl_type_3_42_fold{0..4}.
std::vector<std::string> split_names();

/// The three protocols of the paper.
enum class holdout { utterance, formula, type };

/// The protocol a split name belongs to; throws std::invalid_argument for an unknown name.
holdout holdout_of(std::string_view split_name);

/// "utterance", "formula" or "type".
std::string_view to_string(holdout h) noexcept;

/// How the training set treats CSV rows that repeat another row's utterance and formula (the
/// CSV has 54 such groups, e.g. "visit a" / F a four times). The shared test files name only the
/// first row of such a group, once for every copy that was in the test set (the test set holds
/// that row's permutations several times over).
enum class duplicates {
  /// The paper's partition: a test row standing for m copies removes m rows of its group, so
  /// test + training = 49,655 rows for every split and held-out types never reach training.
  /// Utterance holdouts may then still train on a copy of a tested utterance, as the paper did.
  as_paper,
  /// Additionally drop every CSV row whose utterance and formula equal a tested row's: no tested
  /// text is ever trained on.
  drop_all,
};

/// The CSV rows (unexpanded) a split trains on: every row no test row's csv_row names, where a
/// csv_row named k times its expansion size stands for k copies of the row (see `duplicates`).
std::vector<lifted_example> training_rows(std::span<const lifted_example> csv_rows,
                                          std::span<const split_row> test_rows,
                                          duplicates dups = duplicates::as_paper);

/// A split's training set: training_rows expanded to all permutations (expand_permutations).
std::vector<lifted_example> training_set(std::span<const lifted_example> csv_rows,
                                         std::span<const split_row> test_rows,
                                         duplicates dups = duplicates::as_paper);

/// What a split keeps out of its training set.
struct held_out {
  std::set<std::pair<std::string, int>> pattern_n;  ///< (pattern_type, n) with no training row
  std::set<std::string> pattern_types;              ///< types with no training row at all

  /// True when an example of this pattern and n would leak held-out material.
  bool excludes(std::string_view pattern_type, int n) const;
};

/// The (pattern, n) pairs and pattern types that occur in the CSV but not in the split's
/// training set (n as in num_props). Empty for utterance holdouts.
held_out held_out_by(std::span<const lifted_example> csv_rows,
                     std::span<const split_row> test_rows);

/// The test row's formula rebuilt from its CSV row: the CSV formula with letter i of a b c d h
/// replaced by prop_perm[i]. The shared data promise this equals `row.ltl`.
std::string permuted_formula(const lifted_example& csv_row, const split_row& row);

/// The same for the CSV row's utterance, word by word: a letter of a b c d h that stands as a
/// word ("a," "b.") is replaced, and everything else, punctuation and spacing included, is kept.
/// With the punctuated CSV's row this is the test row's command with the commas people typed.
std::string permuted_utterance(const lifted_example& csv_row, const split_row& row);

}  // namespace lang2ltl::data
