// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Referring-expression recognition (nlp stage): a learned BIO span tagger — an averaged
/// structured perceptron over hashed lexical, shape, affix, character n-gram and context
/// features, decoded with Viterbi — plus rule-based pronoun resolution ("leave it" -> the
/// earlier expression). Entry points: `rer::tagger::find`, `rer::train`, `rer::load_tagger`.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace lang2ltl::nlp::rer {

/// A token of a command: bytes [begin, end).
struct token {
  std::size_t begin = 0;
  std::size_t end = 0;
};

/// The tagger's tokenization: whitespace-separated words, with '"', '(' and ')' split off and
/// trailing , ; : ! ? . split off ("St." -> "St" "."), so that every referring expression the
/// generator writes starts and ends at a token boundary. Apostrophes, hyphens, '&' and '@'
/// stay inside words ("Dunkin'", "7-Eleven").
std::vector<token> tokenize(std::string_view text);

enum class span_kind { expression, pronoun };

/// A referring expression found in a command.
struct span {
  std::size_t begin = 0;   ///< byte offsets into the command
  std::size_t end = 0;
  std::string text;
  span_kind kind = span_kind::expression;
  int antecedent = -1;     ///< pronouns: index (in the same result) of the expression referred to
  double confidence = 0;   ///< smallest per-token score margin of the tagger (higher = surer)
  bool unsure = false;     ///< low tagger margin, or (after cross-checking) not in the map
  std::string note;        ///< why it is unsure
};

/// Gold data for training: a command and its expression spans (byte offsets; pronouns left out).
struct example {
  std::string text;
  std::vector<std::pair<std::size_t, std::size_t>> spans;
};

/// A word's class, baked into the tagger so that it generalizes to words the training data
/// never showed: a cluster of its word vector (1-based; 0 none) and its WordNet parts of
/// speech (pos_bit mask; bit 16 = the word has a vector at all).
struct word_class {
  std::uint16_t cluster = 0;
  std::uint8_t pos = 0;
};
using word_class_table = std::unordered_map<std::string, word_class>;

struct train_options {
  int epochs = 10;
  unsigned hash_bits = 20;   ///< 2^hash_bits feature buckets
  std::uint64_t seed = 1;    ///< example order shuffling
  double prune_below = 1e-3; ///< averaged weights smaller than this are dropped when saving
  /// Share of training tokens whose own-identity features (word, affixes, n-grams) are hidden
  /// in an update, so that context, shape and class features must also carry the decision.
  double identity_dropout = 0.3;
  /// Called after each epoch with (epoch, token error rate on the training data).
  std::function<void(int, double)> on_epoch;
  /// Optional word classes (see make_word_classes in rer_corpus.hh); stored in the weights.
  word_class_table classes;
};

struct train_report {
  std::size_t num_examples = 0;
  std::size_t num_tokens = 0;
  std::size_t num_misaligned = 0;  ///< examples skipped: a gold span cut a token
  std::vector<double> epoch_token_error;
};

/// The trained tagger: immutable, cheap to share between threads (find() is const).
class tagger {
 public:
  /// An untrained tagger finds nothing.
  tagger() = default;

  /// Expressions and resolved pronouns, in text order.
  std::vector<span> find(std::string_view command) const;

  /// Per-token BIO labels ('O', 'B', 'I') of `find`, for inspection.
  std::string labels(std::string_view command) const;

  bool empty() const noexcept { return weights_.empty(); }
  unsigned hash_bits() const noexcept { return hash_bits_; }
  std::size_t num_weights() const noexcept;  ///< non-zero weights

  std::size_t num_word_classes() const noexcept { return classes_.size(); }

  /// The weights file: "L2LRER02", u32 hash_bits, f32 transitions[4*3], u32 n, then n records
  /// (u32 bucket*3+label, f32 weight), then u32 m word classes (u8 length, bytes, u16
  /// cluster, u8 pos), little-endian.
  std::string serialize() const;
  /// Inverse of serialize(); \throws lang2ltl::error{kind::model} on a corrupt file.
  static tagger deserialize(std::string_view bytes);

  friend tagger train(std::span<const example>, const train_options&, train_report*);

 private:
  void scores(std::string_view text, std::span<const token> toks, std::vector<float>& out) const;
  std::vector<int> decode(std::span<const float> emissions, std::size_t n,
                          std::vector<float>* margins) const;

  unsigned hash_bits_ = 20;
  std::vector<float> weights_;  ///< dense, (2^hash_bits) * 3
  float trans_[4][3] = {};      ///< [previous label or start][label]
  word_class_table classes_;
};

/// Trains a tagger (averaged structured perceptron, Collins 2002) on gold examples.
tagger train(std::span<const example> examples, const train_options& options = {},
             train_report* report = nullptr);

/// Reads a weights file; \throws lang2ltl::error (io: unreadable; model: corrupt).
tagger load_tagger(const std::string& path);

/// Writes `t.serialize()` to `path`; \throws lang2ltl::error{kind::io}.
void save_tagger(const tagger& t, const std::string& path);

/// Adds pronoun spans ("it" after a verb or preposition, or before a passive of going somewhere:
/// "it is visited"; with an earlier expression) to `spans` (kept in text order) and links each to
/// the nearest preceding expression.
void resolve_pronouns(std::string_view command, std::vector<span>& spans);

/// Span-set accuracy helpers for evaluation: true when the expression spans of `found` are
/// exactly `gold` (as byte ranges, any order).
bool same_spans(std::span<const span> found, std::span<const std::pair<std::size_t, std::size_t>> gold);

}  // namespace lang2ltl::nlp::rer
