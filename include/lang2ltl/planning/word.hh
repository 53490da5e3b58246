// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The word a walk on a semantic map spells (planning stage): the label sets of its positions
/// as an ultimately periodic word for `ltl::holds`, under raw or entering semantics
/// (entering destutters: one letter per maximal block of equal label sets, DESIGN §3).
/// Entry point: `walk_word`. This is how plans are re-checked independently of automata.

#include <cstdint>
#include <span>

#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/planning/product.hh"

namespace lang2ltl::planning {

/// The label set of a node: the propositions of its landmarks, sorted by name.
ltl::valuation node_label(const maps::semantic_map& m, std::uint32_t node);

/// The word of the walk `prefix · cycle^ω` (node indices; cycle non-empty). Raw: one letter
/// per position. Entering: consecutive equal label sets collapse into one letter, and an
/// eventually constant walk ends with that label set repeated for ever.
/// \pre m.has_graph(), !cycle.empty()
ltl::lasso walk_word(const maps::semantic_map& m, std::span<const std::uint32_t> prefix,
                     std::span<const std::uint32_t> cycle, step_semantics steps);

/// Collapses an ultimately periodic word as entering semantics does (see walk_word).
ltl::lasso destutter(const ltl::lasso& word);

}  // namespace lang2ltl::planning
