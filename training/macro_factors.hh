// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Factors of the program vocabulary for a factored output layer (training/; no libtorch). Each
/// pattern macro is described by the root, the operators and the parent-child operator pairs
/// of its formula ("root:&", "has:G", "G>F", "F>ap"), every other program token by itself. A
/// network whose macro scores and embeddings are averages (or sums) of these factors can score
/// a macro it never saw as a target from the factors it shares with those it saw (type
/// holdout: "visit" shares "&>F" with the ordered visit and "F>ap" with patrolling). Derived
/// from the pattern catalogue alone, never from data. `add_open_bias` then calibrates such a
/// model's unseen macros against the seen ones.

#include <string>
#include <vector>

#include "lang2ltl/model/weights.hh"

namespace lang2ltl::training {

/// One entry per program token (nlp::program_tokens() order): the factor ids it is made of.
struct program_factors {
  std::vector<std::string> names;             ///< factor id -> name
  std::vector<std::vector<int>> of_token;     ///< token id -> its factor ids (non-empty)
};

/// The factors. A macro's are read off its instance over three places (list patterns), two
/// (pair patterns) or one place visited twice (counted patterns); every other token is its own
/// single factor.
program_factors macro_factors(bool operators_as_tokens = false);

/// Calibrated stacking for a factored model (Chao et al., ECCV 2016): adds `delta` to the output
/// bias of each token in `tokens` (program token names: the macros its training never
/// targeted), in every member of `w`, and records the shift in metadata `open_bias`
/// ("DELTA TOKEN..."). A positive delta favours the unseen macros over the seen ones, which an
/// open model otherwise under-scores; it is chosen on an inner type holdout, never on test rows.
/// Throws error{kind::input} for a token not in the model's program vocabulary, or when `w`
/// already has an `open_bias`.
void add_open_bias(model::weights& w, float delta, const std::vector<std::string>& tokens);

}  // namespace lang2ltl::training
