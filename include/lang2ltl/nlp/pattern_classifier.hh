// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The arity-free pattern classifier (nlp stage): which pattern of the catalogue a lifted
/// command asks for, from the n-grams of its words, with every list of two or more places read
/// as one word. It reads "never reach a , b , c or d" as it reads "never reach a or b", so it
/// does not tie a pattern to the numbers of places it was trained on, as the sequence networks
/// do. The lifted translator asks it only when its beam holds a reading of a known pattern at a
/// number of places no training program had (`backs_off`), and then adds its log-probability
/// of each reading's pattern to the reading's score. Multinomial logistic regression trained by
/// plain SGD, no libtorch. docs/training.md, "The arity-free pattern classifier".
/// Entry points: `train_pattern_classifier`, `pattern_classifier`.

#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "lang2ltl/model/weights.hh"

namespace lang2ltl::nlp {

/// The class of a program that is not one pattern instance (a composition, raw operators).
inline constexpr std::string_view other_pattern = "other";

/// The pattern and number of distinct places of a program (token strings) that is exactly one macro
/// (`visit @0 @1 ;`, `ordered_visit reversed @0 @1 ;`, `upper_restricted_avoidance @0 #1`);
/// nullopt for anything else. A sequenced, ordered or strictly ordered visit of one place is
/// the visit it means (`F p` all three).
std::optional<std::pair<std::string, int>> single_pattern(std::span<const std::string> program);

/// The classifier's words for a tokenized lifted command (`tokenized_command::tokens`): slots
/// become "@", counts "#", and a run of two or more slots joined by "and", "or" or "," becomes
/// "@list".
std::vector<std::string> arity_free_words(std::span<const std::string> tokens);

/// One training example: a command's tokens and its program's tokens.
struct pattern_example {
  std::vector<std::string> tokens;
  std::vector<std::string> program;
};

struct pattern_classifier_options {
  int epochs = 8;
  float learning_rate = 0.5f;  ///< of the first epoch
  float decay = 0.7f;          ///< the rate's factor after each epoch
  unsigned seed = 1;           ///< of the example order
};

/// Immutable after construction; `probabilities` is safe to call from several threads.
class pattern_classifier {
 public:
  /// From a model file's member (metadata `model` = pattern_classifier); throws
  /// error{kind::model} when `w` is not one or its tensor does not fit its metadata.
  explicit pattern_classifier(const model::weights& w);

  /// P(class | command) for each of `classes()`, from a command's tokens.
  std::vector<float> probabilities(std::span<const std::string> tokens) const;
  /// The pattern names it knows, `other_pattern` among them when it was trained on
  /// compositions, sorted.
  const std::vector<std::string>& classes() const noexcept { return classes_; }
  /// Index of `name` in `classes()`; -1 when it was not trained on it.
  int class_index(std::string_view name) const;
  /// Whether some training program was `pattern` with `places` places (`single_pattern`).
  bool trained_on(std::string_view pattern, int places) const;
  /// Whether the readings' programs call for the classifier: one of them is a known pattern
  /// (one of `classes()`) of place lists (trained with two numbers of places or more) at a
  /// number of places no training program had.
  bool backs_off(std::span<const std::vector<std::string>> programs) const;
  /// log P(the pattern of `program` | command) under `probs` (from `probabilities`); a program
  /// that is no single instance, or one of a pattern the classifier does not know, counts as
  /// `other_pattern` (or as 1e-9 without that class).
  float log_probability(std::span<const float> probs, std::span<const std::string> program) const;

  /// The model-file member that `pattern_classifier(w)` reads back (weights stored as float16).
  model::weights to_weights() const;

 private:
  friend pattern_classifier train_pattern_classifier(std::span<const pattern_example>,
                                                     const pattern_classifier_options&);
  pattern_classifier() = default;
  std::vector<std::string> classes_;
  std::vector<std::string> features_;  // in id order
  std::unordered_map<std::string, std::int32_t> feature_ids_;
  std::vector<float> weights_;  // [feature][class]
  std::set<std::pair<std::string, int>> support_;
};

/// True when `w` is a pattern classifier (metadata `model` = pattern_classifier).
bool is_pattern_classifier(const model::weights& w);

/// Trains a classifier on `examples` (deterministic for given options). Throws
/// std::invalid_argument when `examples` is empty.
pattern_classifier train_pattern_classifier(std::span<const pattern_example> examples,
                                            const pattern_classifier_options& options = {});

}  // namespace lang2ltl::nlp
