// SPDX-License-Identifier: MIT
#pragma once
// A translation's places as failure diagnostics for the pipeline tests: one line per place
// with its span, placeholder, status, landmark, score, runner-up and RER note.
#include <cstdio>
#include <string>

#include "lang2ltl/pipeline/pipeline.hh"

namespace lang2ltl::pipeline::testing {

inline std::string describe_places(const translation& t) {
  std::string out;
  for (const auto& p : t.places) {
    char score[32];
    std::snprintf(score, sizeof score, "%.2f", p.score);
    out += "    \"" + p.span.text + "\" -> " + p.placeholder + " " + to_string(p.status);
    if (p.status == place_status::grounded) out += " " + p.landmark + " (" + p.proposition + ")";
    out += std::string(" score ") + score;
    if (p.runner_up) out += ", runner-up " + p.runner_up->key;
    if (!p.span.note.empty()) out += " [" + p.span.note + "]";
    out += "\n";
  }
  if (t.places.empty()) out += "    (no places)\n";
  return out;
}

}  // namespace lang2ltl::pipeline::testing
