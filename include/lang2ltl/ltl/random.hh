// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Seeded random formulas in the style of Spot's `randltl` and random lasso words (ltl stage),
/// for the differential tests. Deterministic across platforms (own PRNG and distributions).
/// Entry points: `random_formula_generator::next`, `random_lasso_generator::next`.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lang2ltl/ltl/evaluate.hh"
#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// Relative priorities of the node kinds (0 disables one); randltl's defaults.
struct operator_weights {
  unsigned ap = 3;
  unsigned tt = 1;
  unsigned ff = 1;
  unsigned Not = 1;
  unsigned X = 1;
  unsigned F = 1;
  unsigned G = 1;
  unsigned And = 1;
  unsigned Or = 1;
  unsigned Xor = 1;
  unsigned Implies = 1;
  unsigned Equiv = 1;
  unsigned U = 1;
  unsigned R = 1;
  unsigned W = 1;
  unsigned M = 1;
};

/// Options of the formula generator.
struct random_formula_options {
  /// Seed of the generator; equal seeds give equal sequences.
  std::uint64_t seed = 0;
  /// Tree size (number of nodes before trivial identities apply), drawn uniformly in
  /// [min_size, max_size] for each formula, like `randltl --tree-size=5..15`.
  std::size_t min_size = 5;
  std::size_t max_size = 15;
  /// Names of the propositions to draw from (must be non-empty).
  std::vector<std::string> propositions = {"p0", "p1", "p2"};
  /// Priorities of the node kinds.
  operator_weights weights = {};
};

/// Draws formulas: a node of size 1 is a leaf (ap/tt/ff), of size 2 a unary operator, larger
/// ones any operator with the remaining size split uniformly between the operands.
class random_formula_generator {
 public:
  /// \throws std::invalid_argument on empty propositions, min_size > max_size, min_size 0,
  /// or weights that leave no leaf / no operator for some size.
  explicit random_formula_generator(random_formula_options options);
  formula next();
  /// A formula of exactly this tree size (before trivial identities).
  formula next_of_size(std::size_t size);

 private:
  std::uint64_t draw(std::uint64_t bound);  // uniform in [0, bound)
  random_formula_options options_;
  std::vector<formula> aps_;
  std::uint64_t state_;
};

/// Options of the lasso generator.
struct random_lasso_options {
  std::uint64_t seed = 0;
  std::size_t max_prefix = 4;  ///< prefix length uniform in [0, max_prefix]
  std::size_t min_cycle = 1;   ///< cycle length uniform in [min_cycle, max_cycle], min >= 1
  std::size_t max_cycle = 4;
  /// The propositions; each is true at each position with probability 1/2.
  std::vector<formula> propositions;
};

class random_lasso_generator {
 public:
  explicit random_lasso_generator(random_lasso_options options);
  lasso next();

 private:
  std::uint64_t draw(std::uint64_t bound);
  random_lasso_options options_;
  std::uint64_t state_;
};

}  // namespace lang2ltl::ltl
