// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The human lifted dataset of the Lang2LTL paper (`symbolic_batch12_noperm.csv`): a reader for
/// its CSV text and the paper's expansion of every row to all permutations of the placeholder
/// letters a b c d h (1,156 rows -> 49,655 rows).

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::data {

/// One lifted command: English over placeholder letters and its gold LTL formula (LBT tokens).
struct lifted_example {
  std::string pattern_type;        ///< dataset name, e.g. "ordered_visit"; "a+b" for compositions
  std::vector<std::string> props;  ///< as in the CSV; restricted avoidances repeat one letter n times
  std::string utterance;           ///< lower-case English, placeholders are whole words
  std::string ltl;                 ///< gold formula, space-separated LBT prefix tokens
  int csv_row = -1;                ///< 0-based data row of the CSV this came from; -1 if none
};

/// The five placeholder letters of the paper's dataset, in permutation order: a b c d h.
std::span<const std::string_view> paper_letters() noexcept;

/// True for the three restricted-avoidance patterns (props repeat one letter n times).
bool is_restricted_avoidance(std::string_view pattern_type) noexcept;

/// The pattern's "n": the number of props for most patterns, the visit count for restricted
/// avoidances (both are `props.size()` in the dataset).
inline int num_props(const lifted_example& e) noexcept { return static_cast<int>(e.props.size()); }

/// Reads the dataset's CSV text (header `pattern_type,props,utterance,ltl_formula`, RFC-4180
/// quoting, LF or CRLF). `props` is a Python-style list such as `['a', 'b']`. Diagnostics carry
/// the 1-based line of the offending record. `csv_row` is set to the 0-based data row.
parsed<std::vector<lifted_example>> parse_lifted_csv(std::string_view csv_text);

/// Parses a Python-style list of quoted strings, `['a', 'b']` or `["a"]`; false on bad syntax.
bool parse_python_string_list(std::string_view text, std::vector<std::string>& out);

/// Replaces whole whitespace-separated tokens of `text` by their image in `subst` (tokens not
/// in the map are kept); runs of whitespace become single spaces.
std::string substitute_tokens(std::string_view text,
                              const std::map<std::string, std::string, std::less<>>& subst);

/// The paper's permutation expansion. A row with k distinct letters becomes one row per
/// k-permutation of a b c d h (in lexicographic order of the chosen letters, as Python's
/// itertools.permutations gives them): letter i of a b c d h is replaced by the i-th chosen
/// letter, token-wise in utterance and formula, and in props. Restricted avoidances (one letter
/// repeated) give 5 rows. `csv_row` is kept.
std::vector<lifted_example> expand_permutations(std::span<const lifted_example> rows);

/// The permutations `expand_permutations` uses for a row with `k` distinct letters: each entry
/// lists the replacement of a, b, ... (its first k letters are the ones that matter).
std::vector<std::vector<std::string>> letter_permutations(int k);

}  // namespace lang2ltl::data
