// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The lean forward pass of the lifted translator's network (model stage): a bidirectional GRU
/// encoder and a GRU decoder with Luong ("general") attention, over weights exported by the
/// libtorch trainer (training/). No libtorch here: Eigen kernels in the .cc only. Entry point:
/// `seq2seq::encode` then `seq2seq::step` per output token (`step_batch` for a beam's live
/// hypotheses together). The tensor table is in
/// docs/formats/weights.md and mirrored by training/lifted_model.hh.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "lang2ltl/model/weights.hh"

namespace lang2ltl::model {

/// Sizes of the network, read from the weights' metadata.
struct seq2seq_config {
  int vocab_in = 0;
  int vocab_out = 0;
  int emb = 0;         ///< embedding size (source and target)
  int enc_hidden = 0;  ///< per direction
  int enc_layers = 1;
  int dec_hidden = 0;
  int dec_layers = 1;
};

/// Reads the configuration from metadata keys vocab_in, vocab_out, emb, enc_hidden, enc_layers,
/// dec_hidden, dec_layers.
seq2seq_config read_seq2seq_config(const weights& w);

/// A source sentence after the encoder, as the decoder reads it. The attention memory M
/// (length x 2 enc_hidden) enters a step only through two products, so both are taken once per
/// sentence here instead of once per step: keys = M W_a (the "general" score is keys h) and
/// values = M C^T, with C the context half of the combine layer (its input C ctx = values^T p).
struct encoded_source {
  int length = 0;
  std::vector<float> keys;    ///< length x dec_hidden, row-major
  std::vector<float> values;  ///< length x dec_hidden, row-major
};

/// One hypothesis' decoder state (dec_layers x dec_hidden).
struct decoder_state {
  std::vector<float> h;
};

/// Immutable after construction; `encode` and `step` are safe to call from several threads.
class seq2seq {
 public:
  /// Checks every tensor's shape; throws error{kind::model} on a mismatch.
  explicit seq2seq(std::shared_ptr<const weights> w);

  const seq2seq_config& config() const noexcept { return cfg_; }

  /// Runs the encoder over source ids (at least one); returns the memory and sets `start` to
  /// the decoder's initial state.
  encoded_source encode(std::span<const std::int32_t> source, decoder_state& start) const;

  /// `encode` for several source sentences at once (of any lengths): their recurrences step
  /// together, so each recurrent weight row is read once for up to four sentences. Sets
  /// `starts[i]` for `sources[i]`; every sentence gets the bits `encode` would give it alone,
  /// whatever else is in the batch. Throws std::invalid_argument on an empty source, a bad
  /// token id or sizes that differ.
  std::vector<encoded_source> encode_batch(std::span<const std::span<const std::int32_t>> sources,
                                           std::span<decoder_state> starts) const;

  /// Feeds `token` to the decoder: updates `state` and writes vocab_out logits.
  void step(const encoded_source& src, decoder_state& state, std::int32_t token,
            std::span<float> logits) const;

  /// `step` for several hypotheses over the same source at once: feeds `tokens[i]` to
  /// `*states[i]` and writes its logits to row i of `logits` (states.size() x vocab_out,
  /// row-major). Each weight row is read once for up to four hypotheses instead of once per
  /// hypothesis; every hypothesis gets the bits `step` would give it alone, whatever else is
  /// in the batch. Throws std::invalid_argument on mismatched sizes or a bad token.
  void step_batch(const encoded_source& src, std::span<decoder_state* const> states,
                  std::span<const std::int32_t> tokens, std::span<float> logits) const;

 private:
  struct gru_layer {
    const float *w_ih, *w_hh, *b_ih, *b_hh;
    int in, hidden;
  };
  std::shared_ptr<const weights> w_;
  seq2seq_config cfg_;
  const float* emb_in_ = nullptr;
  const float* emb_out_ = nullptr;
  std::vector<gru_layer> enc_fwd_, enc_bwd_, dec_;
  const float *bridge_w_ = nullptr, *bridge_b_ = nullptr;
  const float *attn_w_ = nullptr;
  const float *comb_w_ = nullptr, *comb_b_ = nullptr;
  const float *out_w_ = nullptr, *out_b_ = nullptr;
  /// The first decoder layer's input gates for every target token, W_ih e(token) + b_ih
  /// (vocab_out x 3 dec_hidden): the decoder's input is always an embedding row.
  std::vector<float> token_gates_;
  /// The same for the encoder's first layer and source tokens, forward and backward.
  std::vector<float> source_gates_[2];
};

}  // namespace lang2ltl::model
