// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Grounded evaluation (eval stage) on any JSONL set of the project's records: RER accuracy
/// (the set of predicted expression spans equals the gold set; pronouns left out of both), REG
/// accuracy (each gold span grounded to its gold landmark key) and whole-system accuracy (the
/// grounded formula is equivalent to the gold one; no formula counts as wrong). Entry point: `evaluate_grounded`; definitions in docs/evaluation.md.

#include <cstddef>
#include <iosfwd>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/jsonl.hh"
#include "lang2ltl/eval/scorer.hh"

namespace lang2ltl::eval {

/// A span the system found and what it grounded it to.
struct output_span {
  std::size_t begin = 0;  ///< byte offsets in the command, [begin, end)
  std::size_t end = 0;
  std::string landmark;  ///< the landmark key it was grounded to (empty: none)
  bool pronoun = false;  ///< "kind": "pronoun" — not a referring expression of its own
};

/// One command's system output: the fields of `lang2ltl translate --json` the scorer reads
/// ("command", "ltl", "spans": [{"start", "end", "landmark"}]; other fields are ignored).
struct system_output {
  std::string command;
  std::string ltl;  ///< grounded formula (LBT or infix)
  bool abstained = false;  ///< "ltl": null — the system declined (a place it could not ground)
  std::vector<output_span> spans;
};

/// Reads one system output per non-blank line; diagnostics carry 1-based line numbers.
parsed<std::vector<system_output>> parse_system_outputs(std::string_view jsonl_text);

/// Counts for one group of commands.
struct grounded_counts {
  std::size_t commands = 0;
  std::size_t rer_correct = 0;     ///< commands whose span set is exact
  std::size_t spans = 0;           ///< gold spans
  std::size_t reg_correct = 0;     ///< gold spans found exactly and grounded to the gold key
  std::size_t spans_found = 0;     ///< gold spans the system found exactly
  std::size_t system_correct = 0;  ///< commands whose grounded formula is equivalent to gold
  std::size_t syntax_errors = 0;   ///< outputs whose formula did not parse
  std::size_t abstained = 0;       ///< outputs with no formula ("ltl": null); counted wrong

  grounded_counts& operator+=(const grounded_counts& o);
  double rer_accuracy() const noexcept;
  double reg_accuracy() const noexcept;            ///< over all gold spans
  double reg_accuracy_given_rer() const noexcept;  ///< over the gold spans found
  double system_accuracy() const noexcept;
};

struct grounded_result {
  grounded_counts total;
  std::map<std::size_t, grounded_counts> by_num_spans;  ///< by number of gold spans
  std::map<std::string, grounded_counts> by_pattern;    ///< by pattern_type label
  std::map<std::string, grounded_counts> by_source;     ///< by record source
  std::string command;                                  ///< provenance, set by the caller
};

/// Scores `outputs[i]` against `gold[i]`. Gold formulas may name landmark keys: every
/// proposition of both formulas is mapped through maps::base_proposition_name before the
/// equivalence check. Throws std::invalid_argument when the sizes differ, and
/// `error{kind::input}` when an output's command differs from its gold record's text.
grounded_result evaluate_grounded(std::span<const data::record> gold,
                                  std::span<const system_output> outputs, scorer& s);

void print_markdown(std::ostream& os, const grounded_result& r);
std::string to_json(const grounded_result& r);

}  // namespace lang2ltl::eval
