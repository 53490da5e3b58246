// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTL to TGBA translation (automata stage): formula simplification (ltl::simplify), then a
/// tableau expansion of the negation normal form in the style of Couvreur (FM'99) and
/// Duret-Lutz (IJCCBS'14), one acceptance mark per eventuality (F, U, M), followed by
/// post-processing. Entry point: `translate`.
/// Every optimization has a flag in `translate_options`, so differential tests can blame one.

#include <cstdint>

#include "lang2ltl/automata/tgba.hh"
#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::automata {

struct translate_options {
  /// Drop successor obligations implied by another one that re-expands them (f next to G f,
  /// g next to f R g or f M g) and satisfied untils (f U g next to g).
  bool simplify_successors = true;
  /// Drop expansion terms subsumed by another (weaker label, fewer obligations, more marks).
  bool prune_subsumed = true;
  /// Remove states that cannot reach an accepting cycle.
  bool trim = true;
  /// Remove useless, implied and duplicated acceptance marks.
  bool reduce_marks = true;
  /// Merge bisimilar states (same labels and marks to the same classes of states).
  bool merge_states = true;
  /// Merge edges that differ in a single literal, and edges subsumed by another edge.
  bool merge_edges = true;
  /// Merge states that are direct-simulation equivalent and prune edges to simulated states.
  bool simulation = true;
  /// Give each state the obligations it stands for as its name (used by dot and HOA).
  bool name_states = true;
  /// Translation throws lang2ltl::error (kind limit) beyond this many states.
  std::uint32_t max_states = 1u << 16;
  /// Rewrite the formula with ltl::simplify first (e.g. `G F` over a long restricted-avoidance
  /// chain becomes a few independent `G F`s); the automaton keeps all its propositions.
  bool simplify_formula = true;
};

/// Translates `f` (any operators; it is simplified with ltl::simplify unless
/// `simplify_formula` is off, and put in negation normal form) into a TGBA over
/// the formula's propositions, sorted by name. The result accepts exactly the models of `f`.
/// \throws lang2ltl::error kind limit: over `max_states` states, over 64 propositions or
/// over 32 acceptance sets after reduction.
tgba translate(ltl::formula f, const translate_options& options = {});

/// The post-processing steps of `translate`, usable on any automaton (trim, mark reduction,
/// state merging, edge merging as enabled in `options`). The language is preserved.
tgba postprocess(const tgba& a, const translate_options& options = {});

/// A state-based Büchi automaton with the same language: at most one acceptance set, and the
/// edges leaving an accepting state all carry it (and no other edge does). Automata with no
/// acceptance set come back with one set on every edge.
tgba degeneralize(const tgba& a);

/// Negation normal form used by the translator: `!` only on propositions, no `^ -> <->`;
/// keeps X F G U R W M.
ltl::formula negation_normal_form(ltl::formula f);

}  // namespace lang2ltl::automata
