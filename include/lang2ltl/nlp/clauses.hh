// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Clause boundaries of a lifted command (nlp stage): the places where one sentence joins
/// commands that each stand alone ("go to a , then b , and in addition never go to c"). The
/// lifted translator reads the parts between strong boundaries ("in addition", "moreover", ...)
/// each on its own and conjoins them; it reads such a part whole, and also clause by clause, and
/// takes the clauses' conjunction when the sentence model finds it nearly as likely as its own
/// best reading (`decode_options::clause_margin`). Entry points: `clause_splits`, `split_clauses`.

#include <string_view>
#include <vector>

namespace lang2ltl::nlp {

/// A sentence cut in two at a clause boundary. Both views point into the command.
struct clause_split {
  std::string_view left;   ///< the words before the boundary
  std::string_view right;  ///< the words after the boundary and its connective
  /// The connectives at the boundary include one that only ever adds a command ("in addition",
  /// "additionally", "moreover", "furthermore"): the parts are a conjunction, whatever they say.
  bool strong = false;
};

/// Which boundaries `split_clauses` cuts at.
enum class clause_boundaries {
  all,     ///< every boundary of `clause_splits`
  strong,  ///< only the strong ones (`clause_split::strong`)
};

/// Every clause boundary of `command`, left to right. A boundary is
///   - a ';' or '.' between words, or
///   - a ',' followed by a connective ("and", "but", "also", "plus", "in addition",
///     "additionally", "moreover", "furthermore", "besides", in any run, an optional comma after),
///   - or one of "in addition", "additionally", "moreover", "furthermore" anywhere, with the
///     "and" / "but" before it ("in addition to a" is a preposition, no connective);
/// but not one whose right part goes on with a sequence ("then", "finally", "after", "afterwards",
/// "afterward", "later", "next", "eventually", "followed", "following", "subsequently",
/// "thereafter", "before"): ", and then c" continues the clause before it.
/// A plain comma is no boundary either: it separates the items of a list ("a , b , and c" is one
/// boundary, before "c", whose right part names only c). Both parts are non-empty.
std::vector<clause_split> clause_splits(std::string_view command);

/// The command cut at every boundary of `clause_splits` (or every strong one), left to right,
/// without the connectives between the parts. A part that names no placeholder ("but at most #1
/// times") is no command of its own: it stays joined to the part before it (the first to the
/// one after it). One part, the whole command, when there is no boundary.
std::vector<std::string_view> split_clauses(std::string_view command,
                                            clause_boundaries which = clause_boundaries::all);

}  // namespace lang2ltl::nlp
