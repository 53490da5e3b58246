// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The specification-pattern catalogue (ltl stage): the 15 patterns of the Lang2LTL paper's
/// table, plus the seven robotic-mission patterns of Menghi et al. that the paper left out,
/// instantiated for any list of propositions and any visit count n >= 1. The LBT text keeps
/// the dataset's token order exactly (`& F a & F b F c`); the formula is its canonical shape.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// The patterns. Names are exactly the dataset's `pattern_type` strings. The first 15 are the
/// paper's (and the dataset's); the last seven are Menghi et al.'s patterns that the paper
/// filtered out (`in_paper_dataset` is false for them).
///
/// Formulas, with props p1..pk (k >= 1 unless said otherwise), `a`, `b` for the two-prop ones,
/// and n the visit count; conjunctions are written right-nested, in the order below:
///  - visit:                      F p1 & ... & F pk
///  - sequenced_visit (k>=2):     F(p1 & F(p2 & ... F pk))
///  - ordered_visit (k>=2):       (!p2 U p1) & ... & (!pk U p(k-1)) & F pk
///  - strictly_ordered_visit (k>=2): ordered_visit & AND_i (!pi U (pi U (!pi U p(i+1))))
///  - patrolling:                 G F p1 & ... & G F pk
///  - past_avoidance:             !a U b   (the dataset's formula; the paper's table says W)
///  - future_avoidance:           G(a -> X G !b)
///  - global_avoidance:           G !p1 & ... & G !pk
///  - lower_restricted_avoidance: L(1) = F a, L(n) = F(a & (a U (!a & (!a U L(n-1)))))
///  - upper_restricted_avoidance: !L(n+1)  (at most n separate visits)
///  - exact_restricted_avoidance: A(n) M B(n), A(1) = a, A(n) = a & F(!a & F A(n-1)),
///                                B(0) = !a, B(n) = !a | G(a | G B(n-1))
///  - delayed_reaction:           G(a -> F b)
///  - prompt_reaction:            G(a -> X b)
///  - bound_delay:                G(a <-> X b)
///  - wait:                       a U b   (the dataset's formula; the paper's table says W)
///
/// Menghi et al.'s patterns (not in the paper's dataset), with succ(i) = i+1 and succ(k) = 1:
///  - fair_visit (k>=2):          AND_i F pi & AND_i G(pi -> X(!pi W p(succ i)))
///  - sequenced_patrolling (k>=2): G F(p1 & F(p2 & ... F pk))
///  - ordered_patrolling (k>=2):  sequenced_patrolling & AND_{i<k} (!p(i+1) U pi)
///                                & AND_i G(p(succ i) -> X(!p(succ i) U pi))
///  - strictly_ordered_patrolling (k>=2): ordered_patrolling & AND_{i<k} G(pi -> X(!pi U p(i+1)))
///                                (for k = 2 the extra conjunct is already in ordered_patrolling,
///                                so both patterns give the same formula)
///  - fair_patrolling (k>=2):     AND_i G F pi & AND_i G(pi -> X(!pi W p(succ i)))
///  - instantaneous_reaction:     G(a -> b)
///  - bound_reaction:             G(a <-> b)
enum class pattern : std::uint8_t {
  visit,
  sequenced_visit,
  ordered_visit,
  strictly_ordered_visit,
  patrolling,
  past_avoidance,
  future_avoidance,
  global_avoidance,
  upper_restricted_avoidance,
  lower_restricted_avoidance,
  exact_restricted_avoidance,
  delayed_reaction,
  prompt_reaction,
  bound_delay,
  wait,
  // Menghi et al.'s robotic patterns that the paper filtered out.
  fair_visit,
  sequenced_patrolling,
  ordered_patrolling,
  strictly_ordered_patrolling,
  fair_patrolling,
  instantaneous_reaction,
  bound_reaction,
};

inline constexpr std::size_t num_patterns = 22;

/// Every pattern, in declaration order (the paper's 15 first).
std::span<const pattern> all_patterns() noexcept;

/// The dataset's name ("strictly_ordered_visit").
std::string_view pattern_name(pattern p) noexcept;

/// The pattern of a dataset name; nullopt for an unknown name.
std::optional<pattern> pattern_from_name(std::string_view name) noexcept;

/// True for the paper's 15 patterns (those the lifted dataset contains).
bool in_paper_dataset(pattern p) noexcept;

/// One-line English description of what the pattern asks for.
std::string_view pattern_description(pattern p) noexcept;

/// How a pattern takes its arguments.
enum class arity_kind : std::uint8_t {
  list,     ///< a list of k distinct propositions, min_props <= k; n is k
  pair,     ///< exactly two propositions (trigger, response); n is 2
  counted,  ///< one proposition and a visit count n >= 1 (the restricted avoidances)
};

struct pattern_arity {
  arity_kind kind = arity_kind::list;
  std::size_t min_props = 1;  ///< fewest propositions
  std::size_t max_props = 0;  ///< most propositions; 0 means unbounded
};

pattern_arity arity(pattern p) noexcept;

/// Why (`num_props` propositions, count `n`) are not valid arguments of `p`; nullopt when they
/// are. For list and pair patterns `n` must be 0 or equal to `num_props`; for counted ones
/// `num_props` must be 1 and `n` >= 1.
std::optional<std::string> check_arguments(pattern p, std::size_t num_props, int n);

/// A pattern instance in both syntaxes and as a formula. `lbt` is in the dataset's token order;
/// `infix` follows the same operand order (Spot's syntax); `parse_lbt(lbt) == f` and
/// `parse_infix(infix) == f`.
struct pattern_formula {
  std::string lbt;
  std::string infix;
  formula f;
};

/// Instantiates `p` with proposition names `props` (any non-empty names; quoted in the text
/// where the syntax needs it) and, for counted patterns, visit count `n`.
/// \throws std::invalid_argument when `check_arguments` fails or a name is empty.
pattern_formula instantiate(pattern p, std::span<const std::string> props, int n = 0);

/// As `instantiate`, but only the formula, from propositions given as formulas (any formulas
/// are accepted; atomic propositions give the pattern instance). Cheaper: no text is built.
/// \throws std::invalid_argument when `check_arguments` fails.
formula instantiate_formula(pattern p, std::span<const formula> props, int n = 0);

/// The i-th (0-based) placeholder letter of the catalogue: a b c d h j k l n o p q r s y z (the
/// dataset's letters, which avoid every LBT operator letter), then a1 b1 ... z1, a2, ...
std::string placeholder(std::size_t i);

/// One line of the catalogue.
struct catalogue_entry {
  pattern p;
  int n = 0;                       ///< the dataset's n: number of props, or the visit count
  std::vector<std::string> props;  ///< the placeholders used (one for counted patterns)
  pattern_formula formula;
};

/// Every (pattern, n) with n = 1..max_n where the pattern's arity allows it (pair patterns
/// appear once, with n = 2, whatever max_n is), pattern by pattern in declaration order, n
/// increasing; the Menghi patterns only when `include_menghi`. With max_n = 5 and no Menghi
/// patterns, these are the 48 (pattern, n) pairs of the dataset (47 distinct formulas).
/// \throws std::invalid_argument when max_n < 1.
std::vector<catalogue_entry> catalogue(int max_n = 5, bool include_menghi = false);

}  // namespace lang2ltl::ltl
