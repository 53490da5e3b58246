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
#include <algorithm>
#include <array>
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

// y(i, j) = W.row(j) . x.row(i) + b(j) for M rows of x (row-major, `cols` wide; y row-major,
// `rows` wide). Each weight row is read once for all M input rows. The 16 lanes of each
// accumulator are independent sums and M is a constant, so the compiler keeps them in vector
// registers.
template <int M>
void rows_times_weights_block(const float* w, const float* b, int rows, int cols, const float* x,
                              float* y) {
  constexpr int lanes = 16;
  using lane_array = Eigen::Array<float, lanes, 1>;
  using lanes_of = Eigen::Map<const lane_array, Eigen::Unaligned>;
  for (int j = 0; j < rows; ++j) {
    const float* wr = w + static_cast<std::ptrdiff_t>(j) * cols;
    std::array<lane_array, M> acc;
    for (auto& a : acc) a.setZero();
    int k = 0;
    for (; k + lanes <= cols; k += lanes) {
      const lane_array wk = lanes_of(wr + k);
      for (int i = 0; i < M; ++i) acc[i] += wk * lanes_of(x + i * cols + k);
    }
    for (int i = 0; i < M; ++i) {
      float sum = acc[i].sum();
      for (int r = k; r < cols; ++r) sum += wr[r] * x[i * cols + r];
      y[static_cast<std::ptrdiff_t>(i) * rows + j] = sum + (b != nullptr ? b[j] : 0.0f);
    }
  }
}

// The same for any number n of input rows, four at a time: a general matrix product does not
// pay for so few rows (it packs the whole weight matrix on every call).
void rows_times_weights(const float* w, const float* b, int rows, int cols, const float* x, int n,
                        float* y) {
  for (int i = 0; i < n;) {
    const float* xi = x + static_cast<std::ptrdiff_t>(i) * cols;
    float* yi = y + static_cast<std::ptrdiff_t>(i) * rows;
    switch (std::min(4, n - i)) {
      case 4: rows_times_weights_block<4>(w, b, rows, cols, xi, yi); i += 4; break;
      case 3: rows_times_weights_block<3>(w, b, rows, cols, xi, yi); i += 3; break;
      case 2: rows_times_weights_block<2>(w, b, rows, cols, xi, yi); i += 2; break;
      default: rows_times_weights_block<1>(w, b, rows, cols, xi, yi); i += 1; break;
    }
  }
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
  const std::span<const std::int32_t> one[] = {source};
  return std::move(encode_batch(one, std::span(&start, 1)).front());
}

std::vector<encoded_source> seq2seq::encode_batch(
    std::span<const std::span<const std::int32_t>> sources, std::span<decoder_state> starts) const {
  const auto& c = cfg_;
  const int H = c.enc_hidden;
  const auto n = sources.size();
  if (starts.size() != n) throw std::invalid_argument("seq2seq::encode_batch: sizes");
  int longest = 0;
  for (const auto& source : sources) {
    if (source.empty()) throw std::invalid_argument("seq2seq::encode: empty source");
    for (auto id : source)
      if (id < 0 || id >= c.vocab_in) throw std::invalid_argument("seq2seq::encode: bad token id");
    longest = std::max(longest, static_cast<int>(source.size()));
  }
  const auto length = [&](std::size_t i) { return static_cast<int>(sources[i].size()); };
  // per sentence: the layer's input, its output (T x 2H), the input gates (T x 3H) and the
  // last states of both directions
  std::vector<row_matrix> x(n), out(n), gi(n);
  std::vector<Eigen::VectorXf> last_fwd(n, Eigen::VectorXf(H)), last_bwd(n, Eigen::VectorXf(H));
  for (std::size_t i = 0; i < n; ++i) out[i].resize(length(i), 2 * H), gi[i].resize(length(i), 3 * H);
  // the states of the sentences still running at a step, contiguous for the product
  row_matrix h(static_cast<int>(n), H), gh(static_cast<int>(n), 3 * H);
  std::vector<std::size_t> running;
  running.reserve(n);
  for (int l = 0; l < c.enc_layers; ++l) {
    for (int dir = 0; dir < 2; ++dir) {
      const gru_layer& g = dir ? enc_bwd_[l] : enc_fwd_[l];
      for (std::size_t i = 0; i < n; ++i) {
        // input projections of all time steps: table rows for the first layer, one product above
        if (l == 0) {
          for (int t = 0; t < length(i); ++t)
            gi[i].row(t) = Eigen::Map<const Eigen::RowVectorXf>(
                source_gates_[dir].data() + static_cast<std::ptrdiff_t>(sources[i][t]) * 3 * H, 3 * H);
        } else {
          gi[i].noalias() = x[i] * cmat(g.w_ih, 3 * H, g.in).transpose();
          gi[i].rowwise() += Eigen::Map<const Eigen::RowVectorXf>(g.b_ih, 3 * H);
        }
      }
      h.setZero();
      for (int s = 0; s < longest; ++s) {
        // the sentences longer than s, in batch order; row k of h is running[k]'s state
        std::size_t k = 0;
        for (std::size_t i = 0; i < n; ++i)
          if (s < length(i)) {
            if (running.size() <= k) running.push_back(i);
            else if (running[k] != i) {  // sentence running[k] has ended: close up the rows
              running[k] = i;
              h.row(static_cast<int>(k)) = dir ? last_bwd[i].transpose() : last_fwd[i].transpose();
            }
            ++k;
          }
        running.resize(k);
        rows_times_weights(g.w_hh, g.b_hh, 3 * H, H, h.data(), static_cast<int>(k), gh.data());
        for (std::size_t r = 0; r < k; ++r) {
          const std::size_t i = running[r];
          const int t = dir ? length(i) - 1 - s : s;
          float* state = h.row(static_cast<int>(r)).data();
          gru_update(gi[i].row(t).data(), gh.row(static_cast<int>(r)).data(), state, H);
          out[i].block(t, dir * H, 1, H) = h.row(static_cast<int>(r));
          (dir ? last_bwd[i] : last_fwd[i]) = h.row(static_cast<int>(r)).transpose();
        }
      }
      running.clear();
    }
    for (std::size_t i = 0; i < n; ++i) x[i] = out[i];
  }
  const int D = c.dec_hidden;
  std::vector<encoded_source> encoded(n);
  for (std::size_t i = 0; i < n; ++i) {
    encoded_source& src = encoded[i];
    src.length = length(i);
    // (into aligned matrices first, like gru_update, so the bits do not depend on addresses)
    row_matrix keys = out[i] * cmat(attn_w_, 2 * H, D);
    row_matrix values = out[i] * strided(comb_w_ + D, D, 2 * H, D + 2 * H).transpose();
    src.keys.assign(keys.data(), keys.data() + keys.size());
    src.values.assign(values.data(), values.data() + values.size());
    // decoder start: tanh(bridge [h_fwd(T-1); h_bwd(0)]) for every decoder layer
    Eigen::VectorXf cat(2 * H);
    cat << last_fwd[i], last_bwd[i];
    Eigen::VectorXf h0 = (cmat(bridge_w_, D, 2 * H) * cat + cvec(bridge_b_, D)).array().tanh();
    starts[i].h.resize(static_cast<std::size_t>(c.dec_layers) * D);
    for (int l = 0; l < c.dec_layers; ++l) vec(starts[i].h.data() + l * D, D) = h0;
  }
  return encoded;
}

void seq2seq::step(const encoded_source& src, decoder_state& state, std::int32_t token,
                   std::span<float> logits) const {
  decoder_state* one = &state;
  step_batch(src, std::span(&one, 1), std::span(&token, 1), logits);
}

void seq2seq::step_batch(const encoded_source& src, std::span<decoder_state* const> states,
                         std::span<const std::int32_t> tokens, std::span<float> logits) const {
  const auto& c = cfg_;
  const int D = c.dec_hidden, H2 = 2 * c.enc_hidden;
  const auto n = static_cast<int>(states.size());
  if (tokens.size() != states.size()) throw std::invalid_argument("seq2seq::step_batch: sizes");
  if (logits.size() != states.size() * static_cast<std::size_t>(c.vocab_out))
    throw std::invalid_argument("seq2seq::step_batch: logits size");
  for (auto t : tokens)
    if (t < 0 || t >= c.vocab_out) throw std::invalid_argument("seq2seq::step_batch: bad token");
  if (n == 0) return;
  row_matrix x, h(n, D), gh(n, 3 * D), gi;
  for (int l = 0; l < c.dec_layers; ++l) {
    const gru_layer& g = dec_[l];
    for (int i = 0; i < n; ++i)
      h.row(i) = Eigen::Map<const Eigen::RowVectorXf>(states[i]->h.data() + l * D, D);
    rows_times_weights(g.w_hh, g.b_hh, 3 * D, D, h.data(), n, gh.data());
    if (l > 0) {
      gi.resize(n, 3 * D);
      rows_times_weights(g.w_ih, g.b_ih, 3 * D, g.in, x.data(), n, gi.data());
    }
    for (int i = 0; i < n; ++i) {
      const float* input_gates =
          l > 0 ? gi.row(i).data()
                : token_gates_.data() + static_cast<std::ptrdiff_t>(tokens[i]) * 3 * D;
      gru_update(input_gates, gh.row(i).data(), h.row(i).data(), D);
      Eigen::Map<Eigen::RowVectorXf>(states[i]->h.data() + l * D, D) = h.row(i);
    }
    x = h;
  }
  // attention p = softmax(M W_a h) = softmax(keys h); combine: tanh(B h + C M^T p + b).
  // Row by row, so that a hypothesis' logits do not depend on the others in the batch.
  cmat keys(src.keys.data(), src.length, D), values(src.values.data(), src.length, D);
  row_matrix o(n, D);
  Eigen::VectorXf p, hi, oi;
  for (int i = 0; i < n; ++i) {
    hi = x.row(i).transpose();
    p = keys * hi;
    p = (p.array() - p.maxCoeff()).exp();
    p /= p.sum();
    oi = strided(comb_w_, D, D, D + H2) * hi + cvec(comb_b_, D);
    oi.noalias() += values.transpose() * p;
    o.row(i) = oi.array().tanh().matrix().transpose();
  }
  rows_times_weights(out_w_, out_b_, c.vocab_out, D, o.data(), n, logits.data());
}

}  // namespace lang2ltl::model
