// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A compact WordNet lexicon (nlp stage) for grounding: lemmas (WordNet's morphology rules and
/// exception lists), parts of speech, synonyms (shared senses), hypernyms and derivations,
/// plus derivation rules WordNet lacks ("wooden" -> wood). Built once at setup by
/// scripts/setup-lexicon.sh into lexicon.txt; entry points `load_lexicon`, `lexicon::relatedness`.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::nlp {

/// Part-of-speech bits of a word (any of its base forms).
enum pos_bit : std::uint8_t { pos_noun = 1, pos_verb = 2, pos_adj = 4, pos_adv = 8 };

class lexicon {
 public:
  /// An empty lexicon: morphology rules only, no word is known.
  lexicon() = default;

  bool empty() const noexcept { return entries_.empty(); }
  std::size_t num_lemmas() const noexcept { return entries_.size(); }

  /// True when `word` (lower case; multi-word lemmas use '_') is a lemma.
  bool is_lemma(std::string_view word) const { return find(word) >= 0; }

  /// The lemmas `word` may be an inflection of (exceptions first, then suffix rules), the
  /// word itself first when it is a lemma; {word} when nothing is known.
  std::vector<std::string> base_forms(std::string_view word) const;

  /// The preferred base form (noun readings first).
  std::string lemma(std::string_view word) const;

  /// pos_bit mask of the word's base forms; 0 when unknown.
  std::uint8_t pos(std::string_view word) const;

  /// How related two lower-case words are, 0..1: 1 same lemma; 0.9 synonyms (a shared sense);
  /// 0.85 derivationally related (WordNet pointers or the built-in rules: wooden ~ wood,
  /// metallic ~ metal); 0.7 one is a direct hypernym of the other; 0 otherwise.
  double relatedness(std::string_view a, std::string_view b) const;

  /// Nouns a word derives from by the built-in rules ("wooden" -> "wood"), if lemmas.
  std::vector<std::string> rule_derivations(std::string_view word) const;

  /// Low-level access for callers that precompute (the grounder): ids of the lemmas
  /// `base_forms` finds (-1 free), and the sense / hypernym / derived-lemma lists of an id.
  std::vector<int> lemma_ids(std::string_view word) const;
  std::span<const std::uint32_t> senses(int id) const;
  std::span<const std::uint32_t> hypernyms(int id) const;
  std::span<const std::uint32_t> derived(int id) const;  ///< lemma ids
  int id_of(std::string_view lemma) const { return find(lemma); }

  friend parsed<lexicon> parse_lexicon(std::string_view text);

 private:
  struct entry {
    std::uint32_t senses = 0, hypers = 0, derived = 0, end = 0;  ///< ranges in pool_
    std::uint8_t pos = 0;
  };
  int find(std::string_view word) const;

  std::vector<std::string> words_;
  std::vector<entry> entries_;
  std::vector<std::uint32_t> pool_;
  struct text_hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept {
      return std::hash<std::string_view>{}(s);
    }
  };
  std::unordered_map<std::string, std::uint32_t, text_hash, std::equal_to<>> index_;
  std::unordered_map<std::string, std::vector<std::string>> exceptions_;
};

/// Reads lexicon.txt (see scripts/setup-lexicon.sh for the format); diagnostics name the line.
parsed<lexicon> parse_lexicon(std::string_view text);

/// Reads a lexicon file. \throws lang2ltl::error (io: unreadable; input: malformed).
lexicon load_lexicon(const std::string& path);

}  // namespace lang2ltl::nlp
