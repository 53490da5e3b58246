// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Words of negation and avoidance in a command (nlp stage): "not", "never", "avoid", "stay
/// away", "forbidden", "except", ... A reading that only forbids places is what a misread
/// permission most often becomes ("you can go to a or b" read as the avoidance of both); the
/// pipeline checks such a reading against the command's own words (`says_negation`) and asks
/// for confirmation when the command has none.

#include <string_view>

namespace lang2ltl::nlp {

/// True when the command has a word that negates or forbids: a negation ("not", "never", "no",
/// "nowhere", "without", "n't", "cannot"), an avoidance ("avoid", "away", "skip", "bypass",
/// "evade", "steer clear", "keep out", "off limits"), a prohibition ("forbidden", "prohibited",
/// "banned", "barred", "restricted", "illegal") or an exception ("except", "but", "other
/// than"), in any inflection the stems cover. Case and punctuation do not matter.
bool says_negation(std::string_view command);

}  // namespace lang2ltl::nlp
