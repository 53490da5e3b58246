// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The lifted translator (nlp stage): lifted English ("go to a then b but never c") -> lifted
/// LTL in LBT ("& F & a F b G ! c"), letters preserved. Tokenizer + seq2seq network + grammar-
/// constrained decoding + program expansion. Entry points: `load_lifted_translator`, then
/// `translate` / `translate_lifted` / `translate_batch`. Immutable and thread-safe once built.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lang2ltl/model/seq2seq.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/channel.hh"
#include "lang2ltl/nlp/decode.hh"
#include "lang2ltl/nlp/pattern_classifier.hh"
#include "lang2ltl/nlp/readings.hh"
#include "lang2ltl/nlp/tokenizer.hh"
#include "lang2ltl/nlp/word_table.hh"

namespace lang2ltl::nlp {

/// Another reading the search finished with: a lifted formula (LBT) and its log-probability.
using lifted_alternative = scored_formula;

/// One translation with what produced it.
struct lifted_translation {
  std::string ltl;                   ///< lifted formula, LBT
  std::vector<std::string> program;  ///< the decoded program (tokens)
  /// the program's (grammar-renormalized) log-probability; with the channel network on
  /// (`decode_options::channel_weight`), its score: that plus the weighted channel term
  float log_prob = 0;
  /// The other programs the beam finished, best first, one per formula text that differs from
  /// `ltl` and from the ones before (a text may still have the same language). Empty with
  /// greedy decoding. `log_prob - alternatives[0].log_prob` is the margin over the next formula
  /// text (the pipeline's `other_reading` skips texts of the same language); it is negative
  /// when `ltl` was taken for its meaning's summed probability (`decode_options::
  /// likeliest_language`) over a likelier single program of another meaning.
  std::vector<lifted_alternative> alternatives;
  /// Read clause by clause (nlp/clauses.hh, `decode_options::clause_margin`): the clauses, as
  /// they stand in the command, whose readings `ltl` conjoins; empty when the command was read
  /// whole. Then `log_prob` is the sum of the clauses' log-probabilities, `alternatives` is
  /// empty (the beam's other readings were of the whole sentence), `sentence_ltl` is the
  /// sentence's best reading, and `sentence_margin` how many nats less the sentence model gives
  /// `ltl`'s program (at most the margin unless a strong connective joins the clauses; negative
  /// when the search had missed it; +infinity when the sentence's grammar does not allow it).
  std::vector<std::string> clauses;
  std::string sentence_ltl;
  float sentence_margin = 0;
  /// The file's pattern classifier rescored the whole sentence's readings: the beam held a
  /// reading of a known pattern at a number of places no training program had
  /// (`pattern_classifier::backs_off`, `decode_options::pattern_backoff`); `log_prob` and the
  /// alternatives' include its log-probability of their patterns.
  bool backed_off = false;
};

class lifted_translator {
 public:
  /// Checks that `w` is a lifted-translator model (metadata, vocabularies, tensor shapes);
  /// throws error{kind::model} otherwise.
  explicit lifted_translator(std::shared_ptr<const model::weights> w);
  /// The same from weights the translator may take apart (an ensemble's members keep the
  /// tensors instead of copying them).
  explicit lifted_translator(model::weights&& w);

  lifted_translation translate(std::string_view command, const decode_options& options = {}) const;

  /// The formula only: the plain callable the evaluation harness uses.
  std::string translate_lifted(std::string_view command) const { return translate(command).ltl; }

  /// Translates every command on up to `threads` threads (0: hardware concurrency); results in
  /// input order.
  std::vector<lifted_translation> translate_batch(std::span<const std::string> commands,
                                                  unsigned threads = 0,
                                                  const decode_options& options = {}) const;
  /// `translate` of a few commands on the calling thread, their sentences encoded together
  /// (each recurrent weight row read once for up to four of them): every command gets the
  /// reading, scores and alternatives it gets alone. `translate_batch` hands each thread
  /// groups of `group_size`.
  std::vector<lifted_translation> translate_group(std::span<const std::string> commands,
                                                  const decode_options& options = {}) const;
  /// How many commands a batch's thread translates as one group (the encoder's block).
  static constexpr std::size_t group_size = 4;

  /// The (first member's) weights and source vocabulary.
  const model::weights& weights() const noexcept { return *members_.front().w; }
  const vocabulary& source_vocabulary() const noexcept { return members_.front().words.vocab; }
  /// Networks averaged at every decoding step (1 unless the file is an ensemble, metadata
  /// `ensemble` = K and members under `m0.` ... `m{K-1}.`; docs/formats/weights.md).
  std::size_t ensemble_size() const noexcept { return members_.size(); }
  /// Channel networks in the file (members of metadata `model` = lifted_channel), which rerank
  /// the finished readings (`decode_options::channel_weight`); not counted in `ensemble_size`.
  std::size_t channel_size() const noexcept { return channels_.size(); }
  /// Whether the file has a pattern classifier (a member of metadata `model` =
  /// pattern_classifier, nlp/pattern_classifier.hh); at most one.
  bool has_pattern_classifier() const noexcept { return classifier_.has_value(); }

 private:
  struct member {
    std::shared_ptr<const model::weights> w;
    model::seq2seq net;
    word_table words;

    explicit member(std::shared_ptr<const model::weights> weights);
  };
  /// Sorts a file's members into decoding networks, channel networks and the pattern
  /// classifier, and checks them.
  void add_networks(std::vector<std::shared_ptr<const model::weights>> parts);
  /// Each member's source ids for `cmd`, and the members with them (the spans point into `ids`).
  std::vector<std::vector<std::int32_t>> source_ids(const tokenized_command& cmd) const;
  std::vector<ensemble_member> networks(const std::vector<std::vector<std::int32_t>>& ids) const;
  /// The ensemble's log-probability of `program` (token strings) for `cmd`, plus the channel
  /// term when `options` turn it on (`channel_weight`): a reading's score.
  /// `encoded`: the members' encoding of `cmd` (`encode`).
  float score(const tokenized_command& cmd, const encoded_sources& encoded,
              const std::vector<std::string>& program, const decode_options& options) const;
  /// Whether a channel network reranks the readings under `options` (one, and a weight).
  bool reranks(const decode_options& options) const noexcept {
    return !channels_.empty() && options.channel_weight != 0.0f;
  }
  /// The weight of the pattern classifier's log-probability in a reading's score: 1 where it
  /// backs off, else `options.pattern_weight` (0 without a classifier).
  float pattern_weight(bool backed_off, const decode_options& options) const noexcept {
    return !classifier_ ? 0.0f : backed_off ? 1.0f : options.pattern_weight;
  }
  /// `options.channel_weight` times the channel networks' mean log P(cmd | program); 0 unless
  /// `reranks(options)`.
  float channel_term(const tokenized_command& cmd, std::span<const std::int32_t> program,
                     const decode_options& options) const;
  /// `command`'s tokens; throws error{kind::limit} past 1024 tokens.
  static tokenized_command tokenize(std::string_view command);
  /// The members' encodings of commands (what each one's searches and scorings share), taken
  /// together (nlp::encode_sources of several commands: each recurrent weight row read once
  /// for up to four of them, every command with the bits it gets alone).
  std::vector<encoded_sources> encode_group(std::span<const tokenized_command> cmds) const;
  /// How a command splits into clauses (nlp/clauses.hh), known from its words before any
  /// reading: its parts at strong connectives when there are several ("A , and in addition
  /// B", `strong`), else its clauses; none when it is one clause. `clauses[i]`: part i's tokens.
  struct clause_split {
    bool strong = false;
    std::vector<std::string_view> parts;  ///< views into the command
    std::vector<tokenized_command> clauses;
  };
  static clause_split split_command(std::string_view command);
  /// `translate` of a command already tokenized (`cmd`), split (`split`) and encoded
  /// (`encoded`; `clause_encodings[i]` is `split.clauses[i]`'s).
  lifted_translation translate_encoded(std::string_view command, const tokenized_command& cmd,
                                       const encoded_sources& encoded, const clause_split& split,
                                       std::span<const encoded_sources> clause_encodings,
                                       const decode_options& options) const;
  /// `cmd` read as one sentence, from the members' encoding of it.
  lifted_translation translate_whole(const tokenized_command& cmd, const decode_options& options,
                                     const encoded_sources& encoded) const;
  /// The command read clause by clause (`split`, its clauses encoded as `clause_encodings`),
  /// when that reading differs from `whole` and either its parts are joined by a strong
  /// connective ("in addition") or the sentence model puts it within `options.clause_margin`
  /// nats of `whole`. `encoded`: the members' encoding of `cmd`, reused to score the clause
  /// reading.
  std::optional<lifted_translation> read_by_clauses(std::string_view command,
                                                    const tokenized_command& cmd,
                                                    const lifted_translation& whole,
                                                    const decode_options& options,
                                                    const encoded_sources& encoded,
                                                    const clause_split& split,
                                                    std::span<const encoded_sources> clause_encodings) const;
  /// The conjunction of `parts` (of the command `cmd`; `clauses[i]` is part i's tokens), part i
  /// read by `read(i)`, in `cmd`'s slot and count numbering; nullopt when a part's numbering
  /// does not carry over.
  std::optional<lifted_translation> conjoin(
      std::span<const std::string_view> parts, std::span<const tokenized_command> clauses,
      const tokenized_command& cmd, const std::function<lifted_translation(std::size_t)>& read) const;
  std::vector<member> members_;
  std::vector<channel_model> channels_;
  std::optional<pattern_classifier> classifier_;
};

/// Reads a model file (docs/formats/weights.md) and builds the translator. Throws
/// error{kind::io} when the file cannot be read, error{kind::model} when it is not a model.
lifted_translator load_lifted_translator(const std::string& path);

}  // namespace lang2ltl::nlp
