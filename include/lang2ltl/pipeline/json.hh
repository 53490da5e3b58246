// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The pipeline's JSON answers (pipeline stage), shared by the CLI and the server: the fields
/// of `translate --json` and `plan --json` (DESIGN §4; fields may be added, these stay).
/// Entry points: `translation_json`, `plan_json`, `model_json`.

#include <string>

#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/nlp/model_summary.hh"
#include "lang2ltl/pipeline/pipeline.hh"
#include "lang2ltl/planning/plan.hh"

namespace lang2ltl::pipeline {

/// `translate --json`: {"command", "status", "ltl", "infix" (null without a grounded formula),
/// "propositions", "spans": [{"text", "start", "end" (byte offsets), "char_start", "char_end"
/// (code-point offsets), "kind", "placeholder", "status", "landmark", "proposition", "score",
/// "runner_up", "margin", "candidates", ...}], "lifted": {"command", "ltl", "program",
/// "log_prob", "alternatives": [{"ltl", "log_prob"}]}, "patterns", "pattern_shape",
/// "explanation", "other_reading": null or {"ltl", "infix", "explanation", "margin"},
/// "warnings"}. One line, no trailing newline.
std::string translation_json(const translation& t);

/// `plan --json` for formula `f` on `map`: the translation's fields when `t` is given, plus
/// {"status": "plan" | "unsat", "prefix", "cycle", "visits", "reason", "cause", "conflict",
/// "obstacles", "missing_propositions", "warnings", "length", "optimal"}; the node
/// coordinates ("xy") of the walk are included when the map has them. `steps` names the trace
/// semantics used ("entering" or "raw").
std::string plan_json(const maps::semantic_map& map, ltl::formula f,
                      const planning::plan_result& r, const std::string& steps,
                      const translation* t = nullptr);

/// `plan --json` when the command could not be grounded (no formula to plan for): the
/// translation's fields plus {"status": "ungrounded", "reason"}.
std::string ungrounded_plan_json(const translation& t);

/// `lang2ltl model --json` and /api/health's "model": {"split", "parameters", "translators",
/// "channels", "pattern_classifier", "members": [{"kind", "parameters", "storage", "metadata":
/// {key: value}, "tables": {key: lines}}]}. One line.
std::string model_json(const nlp::model_summary& s);

/// {"error": message, "kind": "input" | "model" | "io" | "limit" | "internal"}.
std::string error_json(const std::string& message, const std::string& kind = "input");

}  // namespace lang2ltl::pipeline
