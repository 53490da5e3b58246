// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Pattern recognition (ltl stage): which catalogue patterns, with which arguments, a formula
/// is an instance of, including top-level conjunctions and disjunctions of instances. The test
/// is syntactic: structural equality of canonical formulas after normalization (negation normal
/// form by default), against instantiations with the formula's own propositions. The
/// equivalence-based version belongs to the automata stage. Entry point: `recognize`.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/ltl/patterns.hh"

namespace lang2ltl::ltl {

/// One pattern instance: `instantiate_formula(p, props, n)` is (after normalization) the part
/// of the formula it covers.
struct pattern_instance {
  pattern p = pattern::visit;
  std::vector<formula> props;  ///< atomic propositions, in the pattern's argument order
  int n = 0;                   ///< the dataset's n: number of props, or the visit count

  friend bool operator==(const pattern_instance&, const pattern_instance&) = default;
};

/// "ordered_visit(a, b)", "lower_restricted_avoidance(a, n=2)".
std::string to_string(const pattern_instance& instance);

/// What `recognize` found.
struct recognition {
  enum class shape_kind : std::uint8_t {
    single,       ///< the whole formula is one instance (`parts.size() == 1`)
    conjunction,  ///< a top-level `&` of two or more instances ("and")
    disjunction,  ///< a top-level `|` of two or more instances ("or")
    unknown,      ///< some top-level operand is no instance (see `unmatched`)
  };
  shape_kind shape = shape_kind::unknown;
  /// The preferred reading. For `unknown`, the instances that were found for the rest.
  std::vector<pattern_instance> parts;
  /// Other readings just as good (same number of parts), best first, e.g. `F a` is both
  /// visit(a) and lower_restricted_avoidance(a, n=1).
  std::vector<std::vector<pattern_instance>> alternatives;
  /// Top-level operands (normalized) that no instance covers; empty unless `unknown`.
  std::vector<formula> unmatched;
  /// The search budget ran out: readings may be missing.
  bool truncated = false;
};

/// "single", "conjunction", "disjunction", "unknown".
std::string_view shape_name(recognition::shape_kind shape) noexcept;

struct recognize_options {
  /// Compare negation normal forms (`to_nnf`), so that `G(a -> F b)`, `G(!a | F b)` and
  /// `G !(a & G !b)` all read as delayed_reaction(a, b). Off: compare canonical shapes only.
  bool nnf = true;
  /// Also try Menghi et al.'s patterns that the paper's dataset lacks.
  bool include_menghi = true;
  /// At most this many `alternatives`.
  std::size_t max_alternatives = 16;
  /// Budget of the partition search (steps) and of the chain enumeration (candidate orders).
  std::size_t max_search_steps = 200000;
  std::size_t max_orders = 4096;
};

/// Recognizes `f`.
///
/// - Arguments are distinct atomic propositions; an instance uses all the propositions of the
///   part it covers. Argument order is recovered, so props may come in any order. Symmetric
///   patterns (visit, patrolling, global avoidance, bound reaction) list their props sorted
///   by name; cyclic ones (fair visit / patrolling) start at the smallest name.
/// - Conjunctions. Canonical flattening merges every top-level `&`, so `visit(a,b) &
///   global_avoidance(c)` is one `&` of {F a, F b, G !c}. The conjuncts are partitioned into
///   instances; the rule, in order: (1) fewest uncovered conjuncts, (2) fewest instances
///   (so every `F p` conjunct left over joins one visit, every `G F p` one patrolling, every
///   `G !p` one global avoidance), (3) larger instances first (part sizes in conjuncts,
///   sorted decreasingly, compared lexicographically), (4) fewest non-paper patterns, (5) the
///   smaller pattern enumerators. Ties after (2) are reported in `alternatives`.
/// - Disjunctions: each top-level disjunct must be one instance (a disjunct that is itself a
///   conjunction of several instances counts as unmatched); readings combine.
/// - A formula that is one instance as a whole is `single` even when it is an `&`.
recognition recognize(formula f, const recognize_options& options = {});

/// A reusable recognizer: `recognize` on many formulas with the same options, keeping the
/// per-pattern shape tables it builds (about 20 instantiations) between calls. Not
/// thread-safe; use one per thread.
class pattern_recognizer {
 public:
  explicit pattern_recognizer(const recognize_options& options = {});
  ~pattern_recognizer();
  pattern_recognizer(pattern_recognizer&&) noexcept;
  pattern_recognizer& operator=(pattern_recognizer&&) noexcept;

  /// Same result as the free `recognize(f, options)`.
  recognition recognize(formula f);

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

/// Every reading of `f` as exactly one pattern instance (empty when there is none), best
/// first: `F a` gives visit(a) and lower_restricted_avoidance(a, n=1).
std::vector<pattern_instance> recognize_single(formula f, const recognize_options& options = {});

}  // namespace lang2ltl::ltl
