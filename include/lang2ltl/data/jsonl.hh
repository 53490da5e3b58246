// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The project's dataset format: JSON Lines, one object per command (text, gold formula,
/// referring-expression spans, groundings, pattern labels). Conversion of one record to and
/// from a line, and a reader for whole files that names the line of every bad record.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/data/lifted_dataset.hh"

namespace lang2ltl::data {

/// A referring expression in `record::text`: bytes [begin, end), standing for placeholder `prop`.
struct text_ref {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::string prop;

  bool operator==(const text_ref&) const = default;
};

/// One command of a dataset. Lifted records leave `spans` and `groundings` empty and have
/// `text == lifted_text`, `ltl == lifted_ltl`.
struct record {
  std::string text;          ///< the command as given to the system
  std::string ltl;           ///< gold formula (LBT tokens); grounded records use landmark keys
  std::string lifted_text;   ///< the command with placeholders (may be empty if unknown)
  std::string lifted_ltl;    ///< gold formula over the placeholders
  std::string pattern_type;  ///< dataset pattern name; "p1+p2" for compositions
  std::vector<std::string> props;          ///< placeholders, as lifted_example::props
  std::vector<text_ref> spans;             ///< referring expressions in `text`
  std::map<std::string, std::string> groundings;  ///< placeholder -> landmark key
  std::string source;        ///< provenance, e.g. "csv", "synth seed=7", "grounded osm/boston"
  int csv_row = -1;          ///< CSV row it came from, -1 if none

  bool operator==(const record&) const = default;
};

/// The pattern labels of a record: `pattern_type` split at '+'.
std::vector<std::string> pattern_labels(std::string_view pattern_type);

/// A lifted record from a lifted example (text and formula twice, no spans or groundings).
record to_record(const lifted_example& e, std::string_view source = {});

/// The lifted example a record carries (lifted_text/lifted_ltl, or text/ltl when those are empty).
lifted_example to_lifted_example(const record& r);

/// One JSON object on one line, no trailing newline. Fields: text, ltl, lifted_text,
/// lifted_ltl, pattern_type, patterns (labels), props, spans [{begin,end,prop}], groundings
/// {prop: key}, source, csv_row. Empty optional fields are left out.
std::string to_json_line(const record& r);

/// Reads one line; `line_no` goes into the diagnostics. `text` and `ltl` are required.
parsed<record> parse_json_line(std::string_view line, std::size_t line_no = 0);

/// Reads a JSONL text; blank lines are skipped; every bad line gives a diagnostic with its
/// 1-based line number (good lines are still returned).
parsed<std::vector<record>> parse_jsonl(std::string_view text);

}  // namespace lang2ltl::data
