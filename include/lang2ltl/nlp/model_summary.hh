// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// What a lifted model file holds (nlp stage), for people and tools: its members (translator
/// networks, channel networks, the pattern classifier), their sizes, how their tensors are
/// stored, and the recipe each network was trained with, all read from the file's own metadata
/// (docs/formats/weights.md). Used by `lang2ltl model` and the server's GET /api/health.
/// Entry point: `describe_model`.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lang2ltl/model/weights.hh"

namespace lang2ltl::nlp {

/// One member of a model file.
struct member_summary {
  enum class kind : std::uint8_t { translator, channel, pattern_classifier };
  kind role = kind::translator;
  std::int64_t parameters = 0;
  std::string storage;  ///< "float32", "float16" or "mixed" (the tensors' storage in the file)
  /// The short metadata values (architecture, sizes, seed, epochs, split, corpus recipe,
  /// training time), by key, as the trainer wrote them.
  std::map<std::string, std::string> metadata;
  /// The number of lines of each multi-line metadata value (vocabularies, the unknown-word
  /// map, the classifier's classes, features and support), by key.
  std::map<std::string, std::size_t> tables;
};

/// "translator", "channel" or "pattern_classifier".
const char* to_string(member_summary::kind k) noexcept;

struct model_summary {
  std::string split;  ///< what the file was trained on: a split's name, or "all"
  std::vector<member_summary> members;  ///< in the file's order
  std::int64_t parameters = 0;          ///< of all members
  std::size_t translators = 0;
  std::size_t channels = 0;
  bool pattern_classifier = false;
};

/// Describes `w` (a single network or an ensemble file). Throws error{kind::model} when it is
/// not a lifted-translator model file (as `load_lifted_translator` would refuse it: a member of
/// an unknown kind, or no translator network).
model_summary describe_model(const model::weights& w);

}  // namespace lang2ltl::nlp
