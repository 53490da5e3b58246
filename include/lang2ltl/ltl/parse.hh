// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Readers for the two LTL syntaxes of the field (ltl stage): Spot's LBT prefix syntax
/// (`& F a F b`, `G e a X b`, `U! b a`) and Spot's infix syntax (`F a & G !b`, `a U (b | c)`).
/// `parse_formula` dispatches like `spot::parse_formula`: infix first, LBT if infix fails.
/// All readers are reentrant, never print, and return located diagnostics (byte offsets).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// The two concrete syntaxes.
enum class syntax : std::uint8_t { infix, lbt };

/// Limits of the readers.
struct parse_options {
  /// Maximal depth of the formula read (`formula::depth()`, n-ary `&`/`|` flattened, so
  /// `a & b & c ...` has depth 2). Deeper inputs are rejected with a diagnostic, so that the
  /// recursive algorithms downstream (simplifier, translation) cannot overflow the stack.
  /// The readers themselves never recurse: redundant parentheses or a million `!` are fine.
  std::size_t max_depth = 2000;
};

/// LBT prefix syntax, as Spot's `--lbt-input` reader accepts it.
/// - Operators: `! & | ^ i e X F G U W M R V`, constants `t f`. Single-character tokens
///   `! & | ^` may touch their neighbours (`& U! b a F b`, `U! a! a`).
/// - Propositions: `[a-zA-Z._][a-zA-Z0-9._]*` other than the one-letter operators (so `tree`
///   is a proposition, `t` is true), or a double-quoted string with `\` escapes (`"desk a"`).
/// - `/* ... */` comments (nested) and white space are skipped.
/// Errors: invalid UTF-8, unknown characters, missing operands, trailing tokens, empty
/// quoted names, nesting deeper than `max_depth`.
parsed<formula> parse_lbt(std::string_view text);
parsed<formula> parse_lbt(std::string_view text, const parse_options& options);

/// Spot's infix LTL syntax, with Spot's lexer rules and precedences (loosest first):
/// `-> <->` (right assoc.) < `|` < `^`/`xor` < `&` < `*` < `U R V W M` (right assoc.)
/// < prefix `F G X !`.
/// - Spellings: `! ~ ¬`, `& && /\ ∧ ∩ *`, `| || \/ + ∨ ∪`, `^ xor ⊕`, `-> --> => → ⟶ ⇒ ⟹`,
///   `<-> <--> <=> ↔ ⇔`, `F <> ◇ ⋄ ♢`, `G [] □ ⬜ ◻`, `X () ○ ◯`, postfix `a=0` (= !a), `a=1`.
/// - Constants `1 0 true false` (case-insensitive). `t` and `f` are propositions here.
/// - Propositions: a bare word `[a-zA-Z_.][a-zA-Z0-9_.]*` not starting with `F G X` unless
///   followed by a digit (`GFa` = G(F(a)), `F1x` is a proposition), other than the keywords
///   (`xor`, `true`, `false`, one-letter `U R V W M S`); or a double-quoted string.
///   As in Spot's lexer, right after a proposition or `)` a word starting with `U R V W M`
///   is read as an operator (`a Ub` = a U b), but `aUb` at the start of a word is one
///   proposition.
/// - PSL/SERE constructs (`{...}`, `[*]`, `;`, `X[n]`, `S`, ...) are rejected as unsupported.
parsed<formula> parse_infix(std::string_view text);
parsed<formula> parse_infix(std::string_view text, const parse_options& options);

/// The result of `parse_any`: the formula (or diagnostics) and the syntax that was used.
struct dispatched_formula {
  parsed<formula> result;
  syntax used = syntax::infix;
};

/// Spot's dispatch: infix first; if infix fails, LBT; if both fail, the diagnostics of the
/// reader that got further into the text (infix on ties).
/// Quirk kept on purpose (Spot behaves the same): a text that is valid in both syntaxes is
/// read as infix, so `F t` is F(t) with `t` a proposition, not F(true); `X f` likewise.
dispatched_formula parse_any(std::string_view text, const parse_options& options = {});

/// `parse_any(text).result`.
parsed<formula> parse_formula(std::string_view text);
parsed<formula> parse_formula(std::string_view text, const parse_options& options);

}  // namespace lang2ltl::ltl
