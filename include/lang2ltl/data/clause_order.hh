// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Clause order of lifted commands: a sentence that opens with an adverbial clause ("as soon as
/// you get to a , you have to move to b") rewritten with that clause after the rest of its
/// sentence ("you have to move to b as soon as you get to a"). The meaning, and so the formula,
/// stays; the order in which the places are mentioned changes. The lifted translator's training
/// corpus and the synthetic grammar use it so that which place triggers and which reacts is
/// learned from the subordinator ("as soon as", "once", "after", ...), not from which place
/// comes first.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lang2ltl::data {

/// Tokens are words and the marks "," "." ";" ":" "!" "?". Each sentence (up to a mark other than
/// ",") that opens with a subordinator ("if", "once", "as soon as", "whenever", "when", "after",
/// "before", "until", "unless", "while", "only after", ...) and whose opening clause ends at a
/// comma followed by more words comes out as its main clause, then the opening clause; a "then"
/// that opened the main clause is dropped. A main clause with a comma of its own ("go to b next
/// , and never go to b otherwise") is left in place: put last, the opening clause would seem
/// to govern only its last part, or the main clause's first part would read as a separate
/// command. A comma followed by a placeholder letter, or by "and" / "or" and one, continues a
/// list inside the clause ("before visiting b , c , and d , visit a"). The marks are kept,
/// except the comma that ended the clause. Empty when no sentence opens so.
std::vector<std::string> postpose_opening_clauses(std::span<const std::string> tokens);

/// The same on text, such as a row of the dataset's punctuated CSV: words are runs of letters,
/// digits, apostrophes and underscores, lower-cased; other characters separate them. Returns the
/// rewritten words joined by single spaces, without punctuation (the plain CSV's style); empty
/// when no sentence opens with an adverbial clause.
std::string postposed_clauses(std::string_view punctuated);

}  // namespace lang2ltl::data
