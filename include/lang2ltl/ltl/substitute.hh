// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Substitution (ltl stage): replace atomic propositions by formulas, e.g. to ground a lifted
/// formula ("F a" with a -> bank gives "F bank"). Entry point: `substitute`.

#include <string>
#include <unordered_map>

#include "lang2ltl/ltl/formula.hh"

namespace lang2ltl::ltl {

/// `f` with every proposition named in `by_name` replaced by its formula (simultaneously, so
/// a -> b, b -> a swaps them); other propositions stay. The builders' identities apply.
formula substitute(formula f, const std::unordered_map<std::string, formula>& by_name);

}  // namespace lang2ltl::ltl
