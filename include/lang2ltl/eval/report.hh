// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Reports of a lifted evaluation (eval stage): Markdown for people, JSON with every figure for
/// tools, and gnuplot scripts for the charts (self-contained text with inline data; running
/// gnuplot on them is the caller's business — `lang2ltl eval` does it). No I/O here.

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/eval/lifted.hh"

namespace lang2ltl::eval {

/// Where the figures come from, recorded in every report.
struct provenance {
  std::string command;   ///< the command line that produced the report
  std::string commit;    ///< source commit (may be empty when unknown)
  std::string data_dir;  ///< the shared data folder read
  std::string started;   ///< UTC time stamp
  unsigned threads = 1;
  double seconds = 0;  ///< wall time of the scoring
};

/// A whole lifted evaluation.
struct lifted_report {
  std::string source;         ///< prediction_source::name
  bool paper_replay = false;  ///< verdicts were checked against t5_tcd_correct
  std::vector<split_result> splits;
  std::vector<protocol_summary> protocols;
  provenance prov;
};

/// The paper's published row-weighted accuracy of its T5 + TCD model for a protocol (%):
/// utterance 92.0, formula 75.2, type 8.3.
double published_paper_accuracy(data::holdout h) noexcept;

/// Writes the Markdown report.
void print_markdown(std::ostream& os, const lifted_report& r);

/// Every figure of the report as a JSON document (pretty-printed).
std::string to_json(const lifted_report& r);

/// One chart: a file stem and a gnuplot script body (data inline) without terminal and output.
struct chart {
  std::string name;  ///< file stem, e.g. "accuracy_by_pattern_utterance"
  std::string title;
  std::string body;  ///< gnuplot commands after `set terminal` / `set output`
};

/// The charts of a report: accuracy per pattern (ours beside the paper model's) and per number
/// of propositions for each protocol, and the error-category shares per protocol.
std::vector<chart> lifted_charts(const lifted_report& r);

/// A complete gnuplot script writing `c` as a PNG image to `png_path` (pngcairo terminal).
std::string gnuplot_script(const chart& c, std::string_view png_path);

}  // namespace lang2ltl::eval
