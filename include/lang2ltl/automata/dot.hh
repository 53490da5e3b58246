// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Graphviz output of TGBAs (automata stage): one node per state (named after its
/// obligations when known), edges labelled with their cube and acceptance marks.

#include <iosfwd>
#include <string>

#include "lang2ltl/automata/tgba.hh"

namespace lang2ltl::automata {

void print_dot(std::ostream& os, const tgba& a);
std::string to_dot(const tgba& a);

/// A cube as text over the automaton's proposition names: `a & !b`, or `1` for true.
std::string cube_to_string(const tgba& a, const cube& c);

}  // namespace lang2ltl::automata
