// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Lifted-translation evaluation under the paper's three protocols (eval stage): where
/// predictions come from (`prediction_source`: the paper model's logged outputs, or any
/// `translator`), scoring one split's test rows (`evaluate_split`) with breakdowns by pattern,
/// number of propositions and error category, and the per-protocol summary (`summarize`).

#include <cstddef>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/data/splits.hh"
#include "lang2ltl/eval/categories.hh"
#include "lang2ltl/eval/scorer.hh"

namespace lang2ltl::eval {

/// Turns one lifted command ("go to a but avoid b") into a lifted LTL formula, LBT or infix
/// text. May return malformed text: that is scored as a syntax error.
using translator = std::function<std::string(std::string_view lifted_command)>;

/// Where a split's predictions come from.
struct prediction_source {
  std::string name;              ///< shown in reports, e.g. "paper: T5-base + TCD (replayed)"
  bool is_paper_replay = false;  ///< predictions are the rows' t5_tcd_output: check the verdicts
  /// The predictions for `rows` of split `split`, one per row, in order.
  std::function<std::vector<std::string>(std::string_view split,
                                         std::span<const data::split_row> rows)>
      predict;
};

/// Replays the paper model's logged output (the `t5_tcd_output` column).
prediction_source paper_replay_source();

/// Runs a translator on every row's utterance. `make(split)` is called once per split, so a
/// model trained on that split's training set can be chosen; the translator is called from the
/// calling thread only.
prediction_source translator_source(std::string name,
                                    std::function<translator(std::string_view split)> make);

/// Rows and correct rows, for us and for the paper model on the same rows.
struct tally {
  std::size_t rows = 0;
  std::size_t correct = 0;        ///< our verdict: correct
  std::size_t paper_correct = 0;  ///< the `t5_tcd_correct` column

  void add(bool ours, bool paper) {
    ++rows;
    correct += ours ? 1 : 0;
    paper_correct += paper ? 1 : 0;
  }

  tally& operator+=(const tally& o) {
    rows += o.rows;
    correct += o.correct;
    paper_correct += o.paper_correct;
    return *this;
  }

  /// Percentages (0 when there are no rows).
  double accuracy() const noexcept { return rows ? 100.0 * correct / rows : 0.0; }

  double paper_accuracy() const noexcept { return rows ? 100.0 * paper_correct / rows : 0.0; }
};

/// A row where our verdict on the paper model's output differs from `t5_tcd_correct`.
struct disagreement {
  std::size_t line = 0;  ///< 1-based line in the split's TSV (the header is line 1)
  std::string prediction;
  std::string gold;
  bool ours = false;    ///< our verdict
  bool column = false;  ///< t5_tcd_correct
  bool parsed = false;  ///< the prediction parsed
};

/// A wrong row, kept as an example of its error category.
struct error_example {
  std::string pattern_type;
  std::string prediction;
  std::string gold;
};

/// Everything measured on one split.
struct split_result {
  std::string name;
  data::holdout protocol = data::holdout::utterance;
  tally total;
  std::map<std::string, tally> by_pattern;
  std::map<int, tally> by_nprops;
  std::map<error_category, std::size_t> errors;  ///< our wrong rows by category
  /// The first `max_examples` distinct (prediction, gold) pairs of each category.
  std::map<error_category, std::vector<error_example>> examples;
  /// Rows whose verdict was compared with t5_tcd_correct (paper replay only; else 0).
  std::size_t checked_rows = 0;
  std::size_t num_disagreements = 0;
  std::vector<disagreement> disagreements;  ///< the first `max_disagreements` of them
};

struct split_options {
  std::size_t max_disagreements = 200;  ///< how many disagreements to keep row by row
  std::size_t max_examples = 3;         ///< examples kept per error category
  progress_fn progress;                 ///< progress of the equivalence checks
};

/// Scores one split: `predictions[i]` is the prediction for `rows[i]`. With `check_column`,
/// compares each verdict with the row's t5_tcd_correct (meaningful when the predictions are
/// the t5_tcd_output column). Throws std::invalid_argument when the sizes differ.
split_result evaluate_split(std::string name, std::span<const data::split_row> rows,
                            std::span<const std::string> predictions, bool check_column, scorer& s,
                            error_classifier& classifier, const split_options& options = {});

/// Mean and spread over the splits of one protocol.
struct protocol_summary {
  data::holdout protocol = data::holdout::utterance;
  std::vector<std::string> splits;
  tally total;        ///< summed over the splits (row-weighted figures)
  double mean = 0;    ///< unweighted mean of the splits' accuracies (%)
  double stddev = 0;  ///< population standard deviation of the same (%)
  double paper_mean = 0;
  double paper_stddev = 0;
  std::map<std::string, tally> by_pattern;
  std::map<int, tally> by_nprops;
  std::map<error_category, std::size_t> errors;
  std::map<error_category, std::vector<error_example>> examples;  ///< the splits' first ones
  std::size_t checked_rows = 0;
  std::size_t num_disagreements = 0;
};

/// One summary per protocol present in `splits`, in the order utterance, formula, type.
std::vector<protocol_summary> summarize(std::span<const split_result> splits);

/// Population mean and standard deviation (0, 0 for an empty input).
std::pair<double, double> mean_stddev(std::span<const double> xs) noexcept;

}  // namespace lang2ltl::eval
