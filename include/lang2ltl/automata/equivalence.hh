// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Satisfiability, implication and equivalence of LTL formulas (automata stage), as Spot's
/// language containment checker does it: L(f) ⊆ L(g) iff A_f ⊗ A_¬g is empty; no automaton
/// is complemented. Cheap filters first (equal ids, a few random lassos checked with the
/// lasso evaluator), translations cached per formula. Entry point: `language_checker`.

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lang2ltl/automata/emptiness.hh"
#include "lang2ltl/automata/tgba.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::automata {

/// A word `prefix · cycle^ω`, each position the list of propositions that hold there
/// (the same shape as ltl::lasso), that is in exactly one of two languages.
struct counterexample {
  std::vector<std::vector<ltl::formula>> prefix;
  std::vector<std::vector<ltl::formula>> cycle;
  /// True when the word is in L(f) and not in L(g) (for difference(f, g)).
  bool in_first = true;
};

/// Spot's word syntax: `a&!b;cycle{!a}` (each position a conjunction of literals over
/// `props`, sorted by name; `1` when `props` is empty).
std::string to_string(const counterexample& w, std::span<const ltl::formula> props);

struct checker_options {
  /// Options of every translation.
  translate_options translation = {};
  /// Random lassos evaluated with ltl::holds before any product (0 disables the filter).
  unsigned random_lassos = 8;
  /// Translations are first tried within this many tableau states; a direction of the
  /// check whose two automata fit is decided first, so that a difference that small automata
  /// show is found without translating a formula whose tableau is large. Then every
  /// translation runs under `translation.max_states`. 0 skips the first round.
  std::uint32_t first_round_states = 1024;
  /// Seed of those lassos (the checker is deterministic).
  std::uint64_t seed = 0x2545f4914f6cdd1dull;
};

/// Owns a cache formula -> automaton; thread-compatible (use one checker per thread).
class language_checker {
 public:
  explicit language_checker(checker_options options = {});

  bool is_satisfiable(ltl::formula f);
  /// L(f) ⊆ L(g).
  bool implies(ltl::formula f, ltl::formula g);
  bool are_equivalent(ltl::formula f, ltl::formula g);
  /// A word in exactly one of L(f), L(g), or nullopt when they are equivalent.
  /// \throws lang2ltl::error kind limit when a translation needed exceeds the limits of
  /// `checker_options::translation`.
  std::optional<counterexample> difference(ltl::formula f, ltl::formula g);

  /// The cached automaton of `f`.
  const tgba& automaton(ltl::formula f);
  std::size_t cache_size() const noexcept { return cache_.size(); }
  void clear_cache() {
    cache_.clear();
    too_large_.clear();
  }

 private:
  std::optional<counterexample> lasso_filter(ltl::formula f, ltl::formula g);
  std::optional<counterexample> product_witness(ltl::formula f, ltl::formula g, bool in_first);
  /// The automaton of `f` if its translation stays within `first_round_states`, else null
  /// (remembered, so a formula is tried once).
  const tgba* small_automaton(ltl::formula f);

  checker_options options_;
  std::unordered_map<std::uint32_t, std::shared_ptr<const tgba>> cache_;
  std::unordered_set<std::uint32_t> too_large_;  // over first_round_states
  std::uint64_t rng_;
};

}  // namespace lang2ltl::automata
