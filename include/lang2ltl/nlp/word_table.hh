// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A network's words (nlp stage): the vocabulary stored in a model file's metadata and its
/// baked-in map of unknown words to their nearest known word (metadata `oov_map`, made by
/// training/oov_map.hh). Shared by the lifted translator's networks and the channel network.
/// Entry point: `word_table::id`.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::nlp {

/// The lines of a metadata value.
std::vector<std::string> metadata_lines(const std::string& value);

/// Checks a network file's `program_vocab` against this build's program tokens (a network may
/// predate tokens appended since: it then never writes or reads them) and against the size in
/// metadata `size_key`; throws error{kind::model} otherwise.
void check_program_vocabulary(const model::weights& w, const std::string& size_key);

struct word_table {
  vocabulary vocab;
  /// Unknown word -> id of its nearest known word; consulted only when the vocabulary's own
  /// fallback gives <unk>.
  std::unordered_map<std::string, std::int32_t> oov;

  /// The vocabulary of metadata key `key` (checked to hold `size` tokens) and `w`'s oov_map;
  /// throws error{kind::model} on a bad table.
  static word_table read(const model::weights& w, const std::string& key, int size);

  std::int32_t id(const std::string& token) const;
};

}  // namespace lang2ltl::nlp
