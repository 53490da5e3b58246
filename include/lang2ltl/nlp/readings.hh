// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Choosing among the readings the lifted translator's search finished (nlp stage): several
/// programs can spell one formula ("visit @0 @1" and "visit @1 @0"; a conjunction either way
/// round), so the model's belief in one meaning can be split among them and the likeliest
/// single program need not be the likeliest meaning. Entry point: `likeliest_language`.

#include <cstddef>
#include <span>
#include <string>

namespace lang2ltl::nlp {

/// A finished reading: a lifted formula (LBT) and its log-probability.
struct scored_formula {
  std::string ltl;
  float log_prob = 0;
};

/// The index of the first reading of the language (the meaning, by LTL equivalence) that
/// `readings` give the most probability, summed over its readings. `readings` are best first;
/// a tie keeps the earlier language, and 0 is returned without any check unless the readings
/// after the first together outweigh it. Formulas that do not parse, or are too large to
/// compare, count as languages of their own.
std::size_t likeliest_language(std::span<const scored_formula> readings);

}  // namespace lang2ltl::nlp
