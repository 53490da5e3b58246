// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Referring-expression grounding (nlp stage): scores every (expression, landmark) pair of a
/// semantic map from the landmark's name and attributes — lemma and WordNet matches, word
/// vectors for head nouns, character n-grams and compounds for spelling variants, rule-based
/// attribute agreement (colour, material, cuisine, street, ...) — and reports the best landmark
/// with its runner-up and margin, or "ambiguous" / "unknown". Entry points: `reg::grounder`,
/// `reg::cross_check` (map-aware refinement of RER spans).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/nlp/embeddings.hh"
#include "lang2ltl/nlp/lexicon.hh"
#include "lang2ltl/nlp/rer.hh"

namespace lang2ltl::nlp::reg {

/// One scored landmark.
struct candidate {
  std::uint32_t landmark = 0;  ///< index in the map
  std::string key;
  std::string proposition;
  double score = 0;
};

enum class outcome { grounded, ambiguous, unknown };

/// The grounding of one expression.
struct grounding {
  outcome result = outcome::unknown;
  candidate best;                     ///< meaningful unless the map has no landmark
  candidate runner_up;                ///< score 0 when the map has one landmark
  double margin = 0;                  ///< best.score - runner_up.score
  std::vector<candidate> ambiguous;   ///< outcome::ambiguous: every candidate within the margin
};

struct grounder_options {
  double min_score = 0.25;         ///< below: unknown
  double confident_score = 0.45;   ///< below this, only a clear margin grounds
  double clear_margin = 0.08;
  double ambiguity_margin = 0.03;  ///< best - runner-up below this: ambiguous
};

/// The grounding resources; both may be empty (lower accuracy; see `warnings`).
struct resources {
  std::shared_ptr<const lexicon> lex;
  std::shared_ptr<const embeddings> vectors;
};

/// Loads `dir`/lexicon.txt and `dir`/vectors.bin when present (scripts/setup-lexicon.sh);
/// missing files give empty resources and a warning each in `warnings`.
resources load_resources(const std::string& dir, std::vector<std::string>* warnings = nullptr);

class grounder {
 public:
  /// Indexes the map's landmarks (names, types and attributes); the map need not outlive it.
  grounder(const maps::semantic_map& map, resources res = {}, grounder_options options = {});
  ~grounder();
  grounder(grounder&&) noexcept;
  grounder& operator=(grounder&&) noexcept;

  /// Best landmark, runner-up, margin; ambiguous or unknown when so.
  grounding ground(std::string_view expression) const;
  grounding ground(const rer::span& s) const { return ground(s.text); }

  /// Every landmark, best first.
  std::vector<candidate> rank(std::string_view expression) const;

  /// Share (0..1, weighted) of the expression's content words that match some word of the map.
  double support(std::string_view expression) const;

  /// True when `word` names a type of `landmark` (its amenity, shop, place, ... value, or a
  /// synonym), not only a word of its name or attributes.
  bool names_type(std::string_view word, std::uint32_t landmark) const;
  /// True when the map has the word itself, a base form, a synonym through a frequent sense or
  /// a derivation of it (vector relatedness and spelling likeness do not count).
  bool knows(std::string_view word) const;

  /// The names of landmark i (key and alternative names from brand, short_name, ...).
  const std::vector<std::string>& names(std::uint32_t landmark) const;
  /// True when `text` (leading article ignored, case-insensitive) is a street of the map.
  bool is_street(std::string_view text) const;

  /// The same names as lower-case RER tokens (empty for names of stop words only).
  const std::vector<std::vector<std::string>>& name_tokens(std::uint32_t landmark) const;
  std::size_t num_landmarks() const noexcept;

  /// Problems with the resources (e.g. "no word vectors: ...").
  const std::vector<std::string>& warnings() const noexcept;

 private:
  struct index;
  std::unique_ptr<index> index_;
};

struct cross_check_options {
  /// Remove expressions that ground to nothing, whose best landmark scores below `drop_below`
  /// and that are made of task words only ("the way", "the following order"): tagger slips,
  /// not places. Any other unmatched expression stays, flagged unsure, so that the pipeline
  /// reports a place the map lacks instead of silently ignoring it.
  bool drop_unsupported = true;
  double drop_below = 0.15;
  /// Add landmark names the tagger missed, and widen spans that cover part of a name.
  bool use_names = true;
};

/// Checks RER spans against the map: a landmark name that overlaps spans widens them to the
/// name (or the name is added when no span covers it); "<expression> on <street of the map>"
/// split in two is joined; spans whose grounding is unknown are marked unsure (or dropped when
/// nothing matches at all); pronoun links are recomputed.
void cross_check(std::string_view command, std::vector<rer::span>& spans, const grounder& g,
                 const cross_check_options& options = {});

}  // namespace lang2ltl::nlp::reg
