// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Printers for the LBT prefix and Spot infix syntaxes (ltl stage). Both are exact inverses
/// of the readers in parse.hh: `parse_lbt(to_lbt(f)) == f` and `parse_infix(to_infix(f)) == f`
/// (same ids). Entry points: `to_lbt`, `to_infix` and their stream versions.

#include <iosfwd>
#include <string>
#include <string_view>

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// LBT prefix form, tokens separated by one space (`& F a F b`). n-ary `&`/`|` are printed
/// right-nested binary (`& a & b c`), `R` as `V` (as Spot and LBT). Propositions that are not bare
/// LBT words (or are one-letter operators such as `t`, `e`, `U`) are double-quoted with `\`
/// escapes.
std::string to_lbt(formula f);
void print_lbt(std::ostream& os, formula f);

/// Spot's infix form, as `spot::print_psl` writes it: `1`/`0`, `!a`, `Fa`, `GFa`,
/// `a & !b`, `(a & b) U c`; every operand that has two or more operands of its own is
/// parenthesized, so U/R/W/M associativity never matters. Propositions that Spot's lexer
/// would misread (keywords, names starting with F/G/X, spaces, digits first, ...) are
/// double-quoted with `\` escapes.
std::string to_infix(formula f);
void print_infix(std::ostream& os, formula f);

/// Whether `name` can be printed unquoted in the LBT syntax.
bool is_bare_lbt_name(std::string_view name) noexcept;
/// Whether `name` can be printed unquoted in the infix syntax.
bool is_bare_infix_name(std::string_view name) noexcept;

}  // namespace lang2ltl::ltl
