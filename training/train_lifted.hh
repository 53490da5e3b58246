// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Training the lifted translator with libtorch (training/; this header does not include
/// torch, so apps/train.cc can call it): `train_lifted` runs seeded, resumable training with a
/// progress bar and exports the weights in our format; `write_tiny_fixture` writes the parity
/// test's random model and libtorch's logits for it.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "lang2ltl/data/synthetic.hh"
#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::training {

struct train_options {
  std::string data_dir;          ///< the shared data folder (holding lang2ltl_lifted/)
  std::string split;             ///< empty: all human data (the default model)
  std::string out;               ///< the exported weights file
  std::string work_dir;          ///< checkpoints and logs
  bool resume = false;           ///< continue from work_dir's checkpoint
  /// Fine-tuning: a model file whose network member `init_member` (0-based, counting the
  /// lifted-translator networks only) the training starts from, with its shape, its words
  /// (a word new to it starts as its unknown-word-map neighbour's row, else as <unk>'s) and its
  /// program tokens; it must have been trained on `split`. Empty: a fresh network of the shape
  /// below.
  std::string init;
  int init_member = 0;
  /// More human rows (corpus_options::extra_csv).
  std::vector<std::string> extra_csv;
  int threads = 1;
  int epochs = 8;
  int batch = 64;
  float lr = 2e-3f;
  float word_dropout = 0.1f;     ///< words replaced by <unk> during training
  float dropout = 0.2f;
  std::uint64_t seed = 1;
  int emb = 128;
  int enc_hidden = 128;
  int enc_layers = 1;
  int dec_hidden = 128;
  int dec_layers = 1;
  int compositions = 1000;
  float short_parts = 0.0f;      ///< chance a composition part is a one-place human row
  float shared_places = 0.0f;    ///< chance its second part names a place of the first
  float either = 0.0f;           ///< chance a choice composition starts with "either"
  bool clause_lists = false;     ///< list-length variants of one-place-per-clause rows too
  bool period_lists = false;     ///< and of rows whose clauses each link two chained places
  bool postposed_clauses = false;  ///< rows opening with an adverbial clause also with it last
  /// Targets whose falling place lists are written rising behind nlp::reversed_token
  /// (nlp::mark_reversed_lists).
  bool reversed_lists = false;
  int human_repeat = 2;          ///< each human row appears this many times per epoch
  int synthetic = 10000;         ///< commands from data::synthesizer (held-out material excluded)
  float synthetic_composition_rate = 0.25f;  ///< share of those that are compositions
  /// chance a later composition part names only earlier places (data::synth_options)
  float synthetic_reused_places = static_cast<float>(data::synth_options{}.reused_places);
  /// choices as parts of grammar compositions and sequences (data::synth_options::choice_parts)
  float synthetic_choice_parts = 0.0f;
  /// sequences with a counted last step (data::synth_options::counted_steps)
  float synthetic_counted_steps = 0.0f;
  /// visits said with the robot staying there (data::synth_options::stays)
  float synthetic_stays = 0.0f;
  /// sequences that come back to a place (data::synth_options::revisits)
  float synthetic_revisits = 0.0f;
  /// orders and counts said after the places (data::synth_options::afterthoughts)
  float synthetic_afterthoughts = 0.0f;
  int min_type_examples = 120;   ///< upsample rare pattern types to this many examples per epoch
  /// Distinct human training sentences held out as a validation set (scored after every epoch,
  /// equivalence verdicts; never trained on). 0: none.
  int validation = 0;
  /// Pattern types held out as the validation set (corpus_options::validation_types).
  std::vector<std::string> validation_types;
  float label_smoothing = 0.0f;
  /// Pretrained vectors (nlp::embeddings, .cache/lexicon/vectors.bin) for the baked-in map of
  /// unknown words to their nearest known word (training/oov_map.hh); empty or absent: no map.
  std::string vectors;
  int oov_words = 30000;         ///< the vectors' most frequent words the map considers
  float oov_min_cosine = 0.6f;   ///< least cosine of a map entry
  nlp::target_style style = nlp::target_style::macro;
  /// Macro embeddings, output rows and biases made of their formulas' factors
  /// (macro_factors.hh), so that a macro no training target uses (a held-out type's) is scored
  /// from what it shares with the others: none, the factors' average, or their sum.
  enum class factoring : std::uint8_t { none, average, sum };
  factoring factored_output = factoring::none;
  /// A macro's operator factors ("has:G") are the raw operator tokens' own (`G`).
  bool operator_factors = false;
  /// Leave the program tokens that no training target uses out of the training loss (else
  /// every step teaches that a held-out type's macro never comes).
  bool open_untargeted = false;
  /// Added at export to the output bias of the macros no training target uses (calibrated
  /// stacking, macro_factors.hh `add_open_bias`; metadata `open_bias`). Needs open_untargeted.
  float open_bias = 0.0f;
  /// Train the channel network instead (nlp/channel.hh): the other way round, program ->
  /// command tokens, on the same corpus (same held-out material). The translator reranks its
  /// beam with it. Needs the plain output layer (no factoring, no open macros).
  bool channel = false;
  /// Export the network together with an arity-free pattern classifier
  /// (nlp/pattern_classifier.hh) trained on the same corpus, as one file of two members
  /// (`lang2ltl train lifted`'s default; `l2l-train lifted` with `classifier=1`). Not with
  /// `channel`.
  bool pattern_classifier = false;
  bool progress = true;          ///< the progress bar on `log`
};

/// Trains and exports; returns 0. Progress and a summary go to `log`. Throws lang2ltl::error
/// on unreadable data or checkpoints.
int train_lifted(const train_options& options, std::ostream& log);

/// Writes `dir`/tiny.l2lw (a tiny random model) and `dir`/logits.txt (libtorch's logits for a
/// few teacher-forced inputs) for tests/model/seq2seq_parity_test.cc.
void write_tiny_fixture(const std::string& dir, std::uint64_t seed = 7);

}  // namespace lang2ltl::training
