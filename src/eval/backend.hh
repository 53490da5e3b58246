// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Private to the eval stage: the two services the scorer needs from lower stages — reading a
/// formula the way Spot's `spot::formula(text)` does, and deciding language equivalence — behind
/// one small interface, so the rest of the harness does not depend on how they are provided.

#include <memory>
#include <optional>
#include <string_view>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::eval::detail {

/// Parses infix first, then LBT prefix (Spot's `parse_formula` rule).
parsed<ltl::formula> read_formula(std::string_view text);

/// A per-thread equivalence oracle (wraps one automata::language_checker).
class equivalence_oracle {
 public:
  equivalence_oracle();
  ~equivalence_oracle();
  equivalence_oracle(const equivalence_oracle&) = delete;
  equivalence_oracle& operator=(const equivalence_oracle&) = delete;

  /// Whether f and g have the same language; nothing when the check exceeds the checker's
  /// limits (an automaton too large to build).
  std::optional<bool> are_equivalent(ltl::formula f, ltl::formula g);

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace lang2ltl::eval::detail
