// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Type-constrained decoding of the lifted translator's programs (nlp stage): greedy or beam
/// search over `model::seq2seq`, where `program_grammar` masks every token that could not lead
/// to a complete program within the length bound, so only well-formed programs come out.
/// Entry point: `decode_program`.

#include <cstdint>
#include <span>
#include <vector>

#include "lang2ltl/model/seq2seq.hh"

namespace lang2ltl::nlp {

struct decode_options {
  int beam = 4;          ///< beam width, 1: greedy (4 beat greedy on the test sets, docs/training.md)
  int max_length = 96;   ///< most program tokens (bounds the formula's depth too)
  /// Only programs that use every slot the command offers (program_grammar's cover_slots).
  bool cover_slots = true;
  /// The lifted translator's, not the search's: a command of several clauses (nlp/clauses.hh)
  /// is also read clause by clause, and the clauses' conjunction is taken instead of the
  /// sentence's best reading when the sentence model gives it at most this many nats less
  /// (`lifted_translation::clauses`). The beam can lose such a reading early (its first token,
  /// the conjunction, scores low) although the whole program scores close to the best. Parts
  /// joined by a strong connective ("in addition", "moreover") are conjoined whatever the
  /// margin. 0: read every command whole. docs/training.md, "Reading clause by clause", has how
  /// 1 was chosen.
  float clause_margin = 1.0f;
  /// The lifted translator's too: take the reading whose meaning (language) the finished
  /// programs give the most probability, summed over the programs of that meaning, instead of
  /// the likeliest single program. Several programs can spell one formula (list orders, a
  /// conjunction's order), and the model's belief in a meaning is split among them.
  bool likeliest_language = true;
  /// The lifted translator's too, with a channel network in the model file (nlp/channel.hh):
  /// each finished reading is scored by its log-probability plus this times the channel's
  /// log P(command | program), and ranked by that score (noisy-channel reranking); the
  /// readings' `log_prob` are then these scores. 0: the search's own scores. 0.3 was chosen on
  /// validation sentences held out of both networks' training (docs/training.md, "Reranking
  /// with a channel network"). A file without a channel network is read as before.
  float channel_weight = 0.3f;
  /// The lifted translator's too, with a pattern classifier in the model file
  /// (nlp/pattern_classifier.hh): when the beam holds a reading of a known pattern at a number
  /// of places no training program had, each reading's score gains the classifier's
  /// log-probability of its pattern, and the readings are ranked by that. The networks tie a
  /// pattern to the numbers of places they saw it with; the classifier reads every place list
  /// alike. docs/training.md, "The arity-free pattern classifier".
  bool pattern_backoff = true;
  /// The lifted translator's too, with a pattern classifier in the model file: where it does
  /// not back off (`pattern_backoff`), each reading's score gains this times the classifier's
  /// log-probability of its pattern (0: the classifier is asked only to back off).
  float pattern_weight = 0.0f;
};

/// A decoded program (token ids without <s> / </s>) and its log-probability under the model
/// renormalized over the tokens the grammar allowed at each step.
struct decoded_program {
  std::vector<std::int32_t> tokens;
  float log_prob = 0;
};

/// Decodes one source sentence. `n_slots`/`n_counts`: the slot and count tokens its command
/// offers. Always returns a complete program.
/// \pre `source` is not empty; `options.max_length` >= 2.
decoded_program decode_program(const model::seq2seq& net, std::span<const std::int32_t> source,
                               int n_slots, int n_counts, const decode_options& options = {});

/// One member of an ensemble: a network and the source ids in its own vocabulary.
struct ensemble_member {
  const model::seq2seq* net = nullptr;
  std::span<const std::int32_t> source;
};

/// Decodes with an ensemble: at every step the members' grammar-renormalized log-probabilities
/// are averaged (a product of experts) and renormalized over the allowed tokens. With one
/// member this is `decode_program` above. All members must share the program vocabulary.
/// \pre `members` is not empty; every source is not empty; `options.max_length` >= 2.
decoded_program decode_program(std::span<const ensemble_member> members, int n_slots,
                               int n_counts, const decode_options& options = {});

/// Every member's encoding of its source (model::seq2seq::encode) and the decoder's start
/// state: what the searches and scorings of one command share, taken once (`encode_sources`).
struct encoded_sources {
  std::vector<model::encoded_source> memory;  ///< per member
  std::vector<model::decoder_state> start;    ///< per member
};
/// Encodes every member's source. \pre as `decode_programs`.
encoded_sources encode_sources(std::span<const ensemble_member> members);
/// `encode_sources` for several commands read by the same networks (`commands[c][m]` is
/// member m's source for command c, the same network m for every command): each network
/// encodes all the commands' sources together (model::seq2seq::encode_batch), and each command
/// gets the bits it gets alone. Throws std::invalid_argument when the commands' members differ.
std::vector<encoded_sources> encode_sources(
    std::span<const std::vector<ensemble_member>> commands);
/// Every program the search finished, best first: the beam's finished hypotheses (at most
/// `options.beam`, at least one), or the one greedy program. The first is `decode_program`'s.
/// Their log-probabilities tell how sure the model is: a runner-up close to the best means
/// the command reads two ways.
std::vector<decoded_program> decode_programs(std::span<const ensemble_member> members,
                                             int n_slots, int n_counts,
                                             const decode_options& options = {});

/// The log-probability the ensemble gives a program (token ids without <s> / </s>), the way
/// the search scores it: grammar-renormalized at each step. -infinity when the grammar does not
/// allow the program (ill-typed, too long, or not covering the offered slots).
/// \pre `members` is not empty; every source is not empty.
float score_program(std::span<const ensemble_member> members, int n_slots, int n_counts,
                    std::span<const std::int32_t> program, const decode_options& options = {});
/// `decode_programs` and `score_program` over sources already encoded (`encode_sources` of the
/// same members): the same results, without encoding again.
std::vector<decoded_program> decode_programs(std::span<const ensemble_member> members,
                                             const encoded_sources& encoded, int n_slots,
                                             int n_counts, const decode_options& options = {});
float score_program(std::span<const ensemble_member> members, const encoded_sources& encoded,
                    int n_slots, int n_counts, std::span<const std::int32_t> program,
                    const decode_options& options = {});

}  // namespace lang2ltl::nlp
