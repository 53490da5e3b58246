// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The grounded-command generator (data stage): fills the placeholders of lifted commands with
/// referring expressions of distinct landmarks of a database — names and paraphrases built from
/// attributes ("Chinese restaurant on South King Street", "the brown wooden desk") — keeping
/// gold character spans and landmark keys, with pronouns referring back now and then. Seeded
/// and reproducible on every platform. Entry points: `grounded_generator`, `describe_landmark`.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/data/jsonl.hh"
#include "lang2ltl/data/lifted_dataset.hh"
#include "lang2ltl/maps/semantic_map.hh"

namespace lang2ltl::data {

/// One way of referring to a landmark.
struct referring_expression {
  std::string text;      ///< "the Chinese restaurant on Washington Street"
  bool is_name = false;  ///< the landmark's name (or brand / short name), possibly with "the"
};

/// What a landmark is, read from its attributes and key: the type noun ("restaurant",
/// "bus stop", "desk") and the descriptive facets the generator may use.
struct landmark_description {
  std::string type;                      ///< head noun phrase, lower case; may be empty
  std::vector<std::string> type_synonyms;  ///< other nouns for the same type ("sofa" for couch)
  std::string cuisine;                   ///< "Chinese", "pizza" (first of a ';' list), or empty
  bool cuisine_is_food = false;          ///< "pizza" (a food) rather than "Chinese" (a style)
  std::string street;                    ///< addr:street
  std::string color;                     ///< indoor "color"/"colour"
  std::string material;                  ///< indoor "material"
  std::string location;                  ///< indoor "location" ("kitchen")
  std::string door;                      ///< indoor "door" ("glass, grey")
  std::string decoration;                ///< indoor "decoration" ("painting"; "none" dropped)
  std::vector<std::string> alt_names;    ///< brand, short_name, name:en, ... different from key
  bool has_designator = false;           ///< key is "<type> <letter/number>" ("desk A")
};

/// Reads a landmark's description (OpenStreetMap tags or free indoor attributes).
landmark_description describe_landmark(const maps::landmark& l);

/// Every referring expression the generator may use for landmark `index` of `landmarks`:
/// the name forms, and each attribute description that no other landmark of the database also
/// fits (so the gold grounding stays unique).
std::vector<referring_expression> referring_expressions(std::span<const maps::landmark> landmarks,
                                                        std::size_t index);

struct grounded_options {
  std::uint64_t seed = 1;
  double name_probability = 0.5;        ///< pick a name form (else a description, if any)
  double pronoun_probability = 0.35;    ///< a safe repeated mention becomes "it"
  double lowercase_probability = 0.12;  ///< the expression is typed in lower case
  double capitalize_probability = 0.3;  ///< the command's first letter is upper-cased
};

/// A generated grounded command: the dataset record (text, grounded and lifted formula, spans
/// with placeholders, placeholder -> landmark key) and which spans are pronouns.
struct grounded_command {
  record rec;
  std::vector<bool> pronoun;  ///< pronoun[i]: rec.spans[i] is a pronoun referring back
};

/// Seeded generator over one landmark database. Not thread-safe (owns its random state).
class grounded_generator {
 public:
  /// \throws std::invalid_argument when `landmarks` is empty.
  grounded_generator(std::span<const maps::landmark> landmarks, grounded_options options = {});

  /// Grounds one lifted command: every whole word of `lifted.utterance` (trailing punctuation
  /// aside) that is one of `lifted.props` is a placeholder; distinct placeholders get distinct
  /// landmarks. `source` goes into the record. nullopt when the database has fewer landmarks
  /// than the command has placeholders, or the command has none.
  std::optional<grounded_command> ground(const lifted_example& lifted,
                                         std::string_view source = {});

  std::size_t num_landmarks() const noexcept { return landmarks_.size(); }

 private:
  std::uint64_t next();
  double uniform();
  std::size_t below(std::size_t n);

  std::vector<maps::landmark> landmarks_;
  std::vector<std::vector<referring_expression>> expressions_;
  grounded_options options_;
  std::uint64_t state_;
};

/// The grounded formula: the LBT tokens of `lifted_ltl` with each placeholder replaced by its
/// landmark key (double-quoted unless it is a plain lower-case word).
std::string ground_formula(std::string_view lifted_ltl,
                           const std::map<std::string, std::string>& groundings);

}  // namespace lang2ltl::data
