// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The channel network (nlp stage): a network trained the other way round, lifted program ->
/// lifted command, that says how well a reading explains the command's words, log P(command |
/// program). The lifted translator adds it, weighted, to the log-probability of each reading its
/// search finished (noisy-channel reranking): the forward network reads "in order" or the
/// argument order of "right after" from the words, the channel network checks that the reading
/// would have produced them. Entry points: `is_channel_model`, `channel_model::log_likelihood`.

#include <cstdint>
#include <memory>
#include <span>

#include "lang2ltl/model/seq2seq.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/tokenizer.hh"
#include "lang2ltl/nlp/word_table.hh"

namespace lang2ltl::nlp {

/// True when `w` is a channel network (metadata `model` = lifted_channel).
bool is_channel_model(const model::weights& w);

/// Immutable after construction; `log_likelihood` is safe to call from several threads.
class channel_model {
 public:
  /// Checks the metadata (command and program vocabularies) and the tensors; throws
  /// error{kind::model} when `w` is not a channel network of this build's program tokens.
  explicit channel_model(std::shared_ptr<const model::weights> w);

  /// log P(cmd's tokens, then the end | program): the network reads `program` (program token
  /// ids, without <s> / </s>) and is fed the command's tokens one by one. Unknown words count
  /// as <unk> (or the nearest known word of the file's `oov_map`). A network trained with
  /// `reversed_lists` (metadata) reads the program with its falling place lists marked
  /// (`mark_reversed_lists`), as it was trained. A program token the network was trained before
  /// is left out of what it reads.
  float log_likelihood(const tokenized_command& cmd, std::span<const std::int32_t> program) const;

 private:
  std::shared_ptr<const model::weights> w_;
  model::seq2seq net_;
  word_table words_;
  std::int32_t bos_ = 0, eos_ = 0;  ///< the command side's <s> and </s>: after the words
  bool reversed_lists_ = false;
};

}  // namespace lang2ltl::nlp
