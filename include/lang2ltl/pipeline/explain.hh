// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Read-back (pipeline stage): a plain-English rendering of a grounded formula, so a person can
/// confirm what the robot understood before it moves. Pattern instances (ltl/recognize.hh) get
/// one natural clause each; anything else gets a faithful compositional rendering. Phrasing
/// rules: docs/explanations.md. Entry point: `explain`.

#include <functional>
#include <string>

#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/ltl/patterns.hh"
#include "lang2ltl/ltl/recognize.hh"

namespace lang2ltl::pipeline {

/// How `explain` names places and reads formulas.
struct explain_options {
  /// The landmark name of an atomic proposition ("desk A", "kitchen counter"). Empty: the
  /// proposition's own name with `_` read as a space.
  std::function<std::string(ltl::formula prop)> name_of;
  /// Put "the" before names that are all lower case and have no article yet
  /// ("kitchen counter" -> "the kitchen counter"; "desk A", "Dunkin' Donuts", "a" unchanged).
  bool articles = true;
  /// Read pattern instances as patterns (off: compositional rendering only).
  bool use_patterns = true;
  /// Options of the pattern recognizer.
  ltl::recognize_options recognize = {};
};

/// The read-back of `f`: never empty, never throws for a well-formed formula.
std::string explain(ltl::formula f, const explain_options& options = {});

/// As `explain`, naming propositions with `name_of`.
std::string explain(ltl::formula f, const std::function<std::string(ltl::formula prop)>& name_of);

/// The clause of one pattern instance ("visit desk A exactly twice"), with the same naming.
std::string explain_instance(const ltl::pattern_instance& instance,
                             const explain_options& options = {});

/// A count as the read-back says it: "once", "twice", "three times" ... "twelve times",
/// "13 times".
std::string count_phrase(int n);

}  // namespace lang2ltl::pipeline
