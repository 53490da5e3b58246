// SPDX-License-Identifier: MIT
#include "lang2ltl/model/seq2seq.hh"

// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 GEMM packing
// (_mm512_unpacklo_ps); the warning is located in Eigen's and GCC's own headers.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <cmath>
#include <string>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::model {

namespace {

using row_matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using cmat = Eigen::Map<const row_matrix>;
using cvec = Eigen::Map<const Eigen::VectorXf>;
using vec = Eigen::Map<Eigen::VectorXf>;
using strided_matrix = Eigen::Map<const row_matrix, 0, Eigen::OuterStride<>>;

// Columns [0, cols) of a row-major block whose rows are `stride` floats apart.
strided_matrix strided(const float* data, int rows, int cols, int stride) {
  return strided_matrix(data, rows, cols, Eigen::OuterStride<>(stride));
}

// h <- GRU(h, gi, gh) with torch's gate order r, z, n:
//   r = s(gi_r + gh_r), z = s(gi_z + gh_z), n = tanh(gi_n + r * gh_n), h' = (1 - z) n + z h
// Vectorized (Eigen's packet logistic and tanh). Eigen computes the elements before the
// destination's first aligned one with the scalar functions, so the result is evaluated into
// an Eigen-allocated (aligned) array: the same bits wherever the caller's `h` lies.
void gru_update(const float* gi, const float* gh, float* h, int H) {
  using carr = Eigen::Map<const Eigen::ArrayXf>;
  carr gi_r(gi, H), gi_z(gi + H, H), gi_n(gi + 2 * H, H);
  carr gh_r(gh, H), gh_z(gh + H, H), gh_n(gh + 2 * H, H);
  Eigen::Map<Eigen::ArrayXf> state(h, H);
  auto z = (gi_z + gh_z).logistic();
  Eigen::ArrayXf next = (1.0f - z) * (gi_n + (gi_r + gh_r).logistic() * gh_n).tanh() + z * state;
  state = next;
}

// The input gates W_ih e(t) + b_ih of a GRU layer fed embedding rows, for every token t.
std::vector<float> embedding_gates(const float* embedding, int vocab, int emb, const float* w_ih,
                                   const float* b_ih, int gates) {
  row_matrix g = cmat(embedding, vocab, emb) * cmat(w_ih, gates, emb).transpose();
  g.rowwise() += Eigen::Map<const Eigen::RowVectorXf>(b_ih, gates);
  return {g.data(), g.data() + g.size()};
}

}  // namespace

seq2seq_config read_seq2seq_config(const weights& w) {
  seq2seq_config c;
  c.vocab_in = w.meta_int("vocab_in");
  c.vocab_out = w.meta_int("vocab_out");
  c.emb = w.meta_int("emb");
  c.enc_hidden = w.meta_int("enc_hidden");
  c.enc_layers = w.meta_int("enc_layers");
  c.dec_hidden = w.meta_int("dec_hidden");
  c.dec_layers = w.meta_int("dec_layers");
  if (c.vocab_in < 2 || c.vocab_out < 3 || c.emb < 1 || c.enc_hidden < 1 || c.enc_layers < 1 ||
      c.dec_hidden < 1 || c.dec_layers < 1)
    throw error(error::kind::model, "weights: bad seq2seq configuration");
  return c;
}

seq2seq::seq2seq(std::shared_ptr<const weights> w) : w_(std::move(w)), cfg_(read_seq2seq_config(*w_)) {
  const auto& c = cfg_;
  using shape = std::vector<std::int64_t>;
  auto get = [&](const std::string& name, shape s) { return w_->at(name, s).data.data(); };
  emb_in_ = get("enc.embedding", {c.vocab_in, c.emb});
  emb_out_ = get("dec.embedding", {c.vocab_out, c.emb});
  const int H = c.enc_hidden, D = c.dec_hidden;
  for (int l = 0; l < c.enc_layers; ++l) {
    const int in = l == 0 ? c.emb : 2 * H;
    for (int dir = 0; dir < 2; ++dir) {
      std::string sfx = "_l" + std::to_string(l) + (dir ? "_reverse" : "");
      gru_layer g{get("enc.gru.weight_ih" + sfx, {3 * H, in}),
                  get("enc.gru.weight_hh" + sfx, {3 * H, H}),
                  get("enc.gru.bias_ih" + sfx, {3 * H}), get("enc.gru.bias_hh" + sfx, {3 * H}),
                  in, H};
      (dir ? enc_bwd_ : enc_fwd_).push_back(g);
    }
  }
  for (int l = 0; l < c.dec_layers; ++l) {
    const int in = l == 0 ? c.emb : D;
    std::string sfx = "_l" + std::to_string(l);
    dec_.push_back({get("dec.gru.weight_ih" + sfx, {3 * D, in}),
                    get("dec.gru.weight_hh" + sfx, {3 * D, D}), get("dec.gru.bias_ih" + sfx, {3 * D}),
                    get("dec.gru.bias_hh" + sfx, {3 * D}), in, D});
  }
  bridge_w_ = get("bridge.weight", {D, 2 * H});
  bridge_b_ = get("bridge.bias", {D});
  attn_w_ = get("attn.weight", {2 * H, D});
  comb_w_ = get("combine.weight", {D, D + 2 * H});
  comb_b_ = get("combine.bias", {D});
  out_w_ = get("out.weight", {c.vocab_out, D});
  out_b_ = get("out.bias", {c.vocab_out});
  token_gates_ = embedding_gates(emb_out_, c.vocab_out, c.emb, dec_[0].w_ih, dec_[0].b_ih, 3 * D);
  for (int dir = 0; dir < 2; ++dir) {
    const gru_layer& g = dir ? enc_bwd_[0] : enc_fwd_[0];
    source_gates_[dir] = embedding_gates(emb_in_, c.vocab_in, c.emb, g.w_ih, g.b_ih, 3 * H);
  }
}

encoded_source seq2seq::encode(std::span<const std::int32_t> source, decoder_state& start) const {
  const auto& c = cfg_;
  const int T = static_cast<int>(source.size());
  if (T < 1) throw std::invalid_argument("seq2seq::encode: empty source");
  const int H = c.enc_hidden;
  for (auto id : source)
    if (id < 0 || id >= c.vocab_in) throw std::invalid_argument("seq2seq::encode: bad token id");
  row_matrix x, out(T, 2 * H), gi(T, 3 * H);
  Eigen::VectorXf last_fwd(H), last_bwd(H);
  for (int l = 0; l < c.enc_layers; ++l) {
    for (int dir = 0; dir < 2; ++dir) {
      const gru_layer& g = dir ? enc_bwd_[l] : enc_fwd_[l];
      // input projections of all time steps: table rows for the first layer, one product above
      if (l == 0) {
        for (int t = 0; t < T; ++t)
          gi.row(t) = Eigen::Map<const Eigen::RowVectorXf>(
              source_gates_[dir].data() + static_cast<std::ptrdiff_t>(source[t]) * 3 * H, 3 * H);
      } else {
        gi.noalias() = x * cmat(g.w_ih, 3 * H, g.in).transpose();
        gi.rowwise() += Eigen::Map<const Eigen::RowVectorXf>(g.b_ih, 3 * H);
      }
      Eigen::VectorXf h = Eigen::VectorXf::Zero(H), gh(3 * H);
      cmat whh(g.w_hh, 3 * H, H);
      cvec bhh(g.b_hh, 3 * H);
      for (int s = 0; s < T; ++s) {
        int t = dir ? T - 1 - s : s;
        gh.noalias() = whh * h;
        gh += bhh;
        gru_update(gi.row(t).data(), gh.data(), h.data(), H);
        out.block(t, dir * H, 1, H) = h.transpose();
      }
      (dir ? last_bwd : last_fwd) = h;
    }
    x = out;
  }
  const int D = c.dec_hidden;
  encoded_source src;
  src.length = T;
  // (into aligned matrices first, like gru_update, so the bits do not depend on addresses)
  row_matrix keys = out * cmat(attn_w_, 2 * H, D);
  row_matrix values = out * strided(comb_w_ + D, D, 2 * H, D + 2 * H).transpose();
  src.keys.assign(keys.data(), keys.data() + keys.size());
  src.values.assign(values.data(), values.data() + values.size());
  // decoder start: tanh(bridge [h_fwd(T-1); h_bwd(0)]) for every decoder layer
  Eigen::VectorXf cat(2 * H);
  cat << last_fwd, last_bwd;
  Eigen::VectorXf h0 = (cmat(bridge_w_, D, 2 * H) * cat + cvec(bridge_b_, D)).array().tanh();
  start.h.resize(static_cast<std::size_t>(c.dec_layers) * D);
  for (int l = 0; l < c.dec_layers; ++l) vec(start.h.data() + l * D, D) = h0;
  return src;
}

void seq2seq::step(const encoded_source& src, decoder_state& state, std::int32_t token,
                   std::span<float> logits) const {
  const auto& c = cfg_;
  const int D = c.dec_hidden, H2 = 2 * c.enc_hidden;
  if (token < 0 || token >= c.vocab_out) throw std::invalid_argument("seq2seq::step: bad token");
  if (static_cast<int>(logits.size()) != c.vocab_out)
    throw std::invalid_argument("seq2seq::step: logits size");
  Eigen::VectorXf x, gh(3 * D), gi;
  for (int l = 0; l < c.dec_layers; ++l) {
    const gru_layer& g = dec_[l];
    vec h(state.h.data() + l * D, D);
    const float* input_gates = token_gates_.data() + static_cast<std::ptrdiff_t>(token) * 3 * D;
    if (l > 0) {
      gi.noalias() = cmat(g.w_ih, 3 * D, g.in) * x;
      gi += cvec(g.b_ih, 3 * D);
      input_gates = gi.data();
    }
    gh.noalias() = cmat(g.w_hh, 3 * D, D) * h;
    gh += cvec(g.b_hh, 3 * D);
    gru_update(input_gates, gh.data(), h.data(), D);
    x = h;
  }
  // attention p = softmax(M W_a h) = softmax(keys h); combine: tanh(B h + C M^T p + b)
  cmat keys(src.keys.data(), src.length, D), values(src.values.data(), src.length, D);
  Eigen::VectorXf p = keys * x;
  p = (p.array() - p.maxCoeff()).exp();
  p /= p.sum();
  Eigen::VectorXf o = strided(comb_w_, D, D, D + H2) * x + cvec(comb_b_, D);
  o.noalias() += values.transpose() * p;
  o = o.array().tanh();
  vec(logits.data(), c.vocab_out).noalias() = cmat(out_w_, c.vocab_out, D) * o + cvec(out_b_, c.vocab_out);
}

}  // namespace lang2ltl::model
