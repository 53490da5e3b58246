// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The paper's error categories for wrong lifted translations (eval stage), decided with the
/// ltl stage's pattern recognizer (`ltl::recognize`): syntax error, misclassified formula type,
/// incorrect propositions, incorrect permutation, unknown template, composition error.
/// Entry point: `error_classifier::classify`; exact definitions in docs/evaluation.md.

#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lang2ltl/eval/scorer.hh"
#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/ltl/recognize.hh"

namespace lang2ltl::eval {

/// Why a prediction is wrong (`none` when it is right).
enum class error_category {
  none,                    ///< the prediction is correct
  syntax_error,            ///< the prediction does not parse
  undecided,               ///< equivalence to the gold formula exceeded the checker's limits
  misclassified_type,      ///< a recognized pattern (or composition of them) of the wrong type
  incorrect_propositions,  ///< the right pattern type, other propositions or another count n
  incorrect_permutation,   ///< the right pattern and propositions, in the wrong places
  unknown_template,        ///< parses, but is no pattern instance or composition of them
  composition_error,       ///< the gold command composes patterns, and the prediction is wrong
  other,                   ///< none of the above (should not happen; counted, never hidden)
};

/// The error categories in report order (without `none`).
std::span<const error_category> all_error_categories() noexcept;

/// Snake-case name ("syntax_error", ...), as used in JSON.
std::string_view to_string(error_category c) noexcept;

/// Human name ("syntax error", ...), as used in reports and charts.
std::string_view display_name(error_category c) noexcept;

/// Classifies scored predictions; memoizes the recognizer's answer per formula. Not
/// thread-safe (one per thread).
class error_classifier {
 public:
  explicit error_classifier(ltl::recognize_options options = {}) : options_(options) {}

  /// The category of `v` for a row labelled `gold_pattern` (the dataset's pattern type;
  /// compositions are labelled "p1+p2").
  error_category classify(const verdict& v, std::string_view gold_pattern);

 private:
  const ltl::recognition& recognized(ltl::formula f);

  ltl::recognize_options options_;
  std::unordered_map<ltl::formula, ltl::recognition> memo_;
};

}  // namespace lang2ltl::eval
