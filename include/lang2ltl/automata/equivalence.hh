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
  std::optional<counterexample> difference(ltl::formula f, ltl::formula g);

  /// The cached automaton of `f`.
  const tgba& automaton(ltl::formula f);
  std::size_t cache_size() const noexcept { return cache_.size(); }
  void clear_cache() { cache_.clear(); }

 private:
  std::optional<counterexample> lasso_filter(ltl::formula f, ltl::formula g);
  std::optional<counterexample> product_witness(ltl::formula f, ltl::formula g, bool in_first);

  checker_options options_;
  std::unordered_map<std::uint32_t, std::shared_ptr<const tgba>> cache_;
  std::uint64_t rng_;
};

}  // namespace lang2ltl::automata
