// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// HOA v1 output of TGBAs (automata stage), so that any HOA tool (Spot's autfilt, ...) can
/// check or draw our automata: `Acceptance: k Inf(0)&...&Inf(k-1)`, quoted AP names, edge
/// labels such as `[0&!1]`, transition-based marks `{0 1}`, state names as `State: 0 "..."`.

#include <iosfwd>
#include <string>

#include "lang2ltl/automata/tgba.hh"

namespace lang2ltl::automata {

void print_hoa(std::ostream& os, const tgba& a);
std::string to_hoa(const tgba& a);

}  // namespace lang2ltl::automata
