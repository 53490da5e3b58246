// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The accuracy scorer (eval stage): a predicted formula is correct when it parses (infix first,
/// then LBT, as Spot's `spot::formula`) and has the same language as the gold formula. Texts
/// are parsed once and verdicts memoized per (prediction, gold) formula pair; the distinct pairs
/// are decided in parallel, one equivalence checker per thread. Entry point: `scorer::score`.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::eval {

/// Called on the calling thread as work advances: `done` of `total` units (distinct pairs).
using progress_fn = std::function<void(std::size_t done, std::size_t total)>;

/// What the scorer needs to know about one prediction.
struct scoring_pair {
  std::string_view prediction;  ///< the predicted formula's text (may be malformed)
  std::string_view gold;        ///< the gold formula's text (must parse)
};

/// The scorer's verdict on one pair.
struct verdict {
  bool parsed = false;                    ///< the prediction parsed (false: a syntax error)
  bool correct = false;                   ///< parsed and equivalent to the gold formula
  /// Parsed, but the equivalence check exceeded the checker's limits (an automaton too large
  /// to build): not counted as correct, and reported in its own error category.
  bool undecided = false;
  std::optional<ltl::formula> predicted;  ///< the parsed prediction, when `parsed`
  ltl::formula gold;                      ///< the parsed gold formula
};

struct scorer_options {
  /// Worker threads for equivalence checks (each owns a checker); 0 means the hardware's.
  unsigned threads = 1;
};

/// Memo and thread pool of the accuracy scorer. Not itself thread-safe: one caller at a time;
/// the memo is kept across calls, so scoring several splits shares verdicts.
class scorer {
 public:
  explicit scorer(scorer_options options = {});
  ~scorer();
  scorer(const scorer&) = delete;
  scorer& operator=(const scorer&) = delete;

  /// One verdict per pair, in order. Throws `error{kind::input}` naming the gold text when a
  /// gold formula does not parse. Deterministic: independent of the number of threads.
  std::vector<verdict> score(std::span<const scoring_pair> pairs, const progress_fn& progress = {});

  /// Whether `predicted` and `gold` have the same language (memoized; on the calling thread);
  /// false when the check exceeds the checker's limits.
  bool equivalent(ltl::formula predicted, ltl::formula gold);

  /// The parsed formula of `text`, or nothing when it does not parse (memoized).
  std::optional<ltl::formula> read(std::string_view text);

  /// Distinct (prediction, gold) formula pairs decided so far.
  std::size_t num_memoized_verdicts() const noexcept;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace lang2ltl::eval
