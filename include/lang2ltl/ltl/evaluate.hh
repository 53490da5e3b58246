// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The direct evaluator of LTL on ultimately periodic words (ltl stage): `holds(f, prefix,
/// cycle)` decides `prefix · cycle^ω ⊨ f` by fixpoints over the lasso's positions. It uses no
/// automaton code at all, so it is the independent oracle of the randomized tests
/// (translation, emptiness, simplifier, planner). Cost O(|f| · (|prefix| + |cycle|)).

#include <span>
#include <string>
#include <vector>

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// The atomic propositions true at one position, in any order (duplicates allowed).
using valuation = std::vector<formula>;

/// An ultimately periodic word `prefix · cycle^ω`; `cycle` must not be empty.
struct lasso {
  std::vector<valuation> prefix;
  std::vector<valuation> cycle;
};

/// Whether the infinite word `prefix · cycle^ω` satisfies `f` (at position 0).
/// \pre `cycle` is non-empty and every valuation holds only propositions; otherwise throws
/// std::invalid_argument. Iterative (no recursion on the formula), memoized per subformula.
bool holds(formula f, std::span<const valuation> prefix, std::span<const valuation> cycle);
bool holds(formula f, const lasso& word);

/// The truth value of `f` at every position 0 .. |prefix|+|cycle|-1 of the lasso (position
/// i >= |prefix| stands for all positions i + k·|cycle|).
std::vector<bool> holds_at_positions(formula f, std::span<const valuation> prefix,
                                     std::span<const valuation> cycle);

/// The word in the style of Spot's `--accept-word`: `{a,b};{};cycle{{a};{b}}` (names sorted).
std::string to_string(const lasso& word);

}  // namespace lang2ltl::ltl
