// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/decode.hh"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {

namespace {

struct hypothesis {
  model::decoder_state state;
  program_grammar grammar;
  std::vector<std::int32_t> tokens;
  float log_prob = 0;
  std::int32_t last = program_bos;
};

// log-softmax of `logits` over the tokens `g` allows; others get -inf.
void allowed_log_probs(const program_grammar& g, std::vector<float>& logits) {
  float mx = -std::numeric_limits<float>::infinity();
  for (std::size_t t = 0; t < logits.size(); ++t) {
    if (!g.allows(static_cast<std::int32_t>(t))) logits[t] = -std::numeric_limits<float>::infinity();
    else mx = std::max(mx, logits[t]);
  }
  double z = 0;
  for (float l : logits)
    if (std::isfinite(l)) z += std::exp(static_cast<double>(l - mx));
  const float lz = mx + static_cast<float>(std::log(z));
  for (float& l : logits)
    if (std::isfinite(l)) l -= lz;
}

}  // namespace

decoded_program decode_program(const model::seq2seq& net, std::span<const std::int32_t> source,
                               int n_slots, int n_counts, const decode_options& o) {
  if (source.empty()) throw std::invalid_argument("decode_program: empty source");
  if (o.max_length < 2) throw std::invalid_argument("decode_program: max_length < 2");
  const int V = net.config().vocab_out;
  std::vector<float> logits(static_cast<std::size_t>(V));
  hypothesis start{{}, program_grammar(n_slots, n_counts, o.max_length), {}, 0, program_bos};
  auto src = net.encode(source, start.state);

  if (o.beam <= 1) {
    hypothesis& h = start;
    while (true) {
      net.step(src, h.state, h.last, logits);
      allowed_log_probs(h.grammar, logits);
      auto best = static_cast<std::int32_t>(std::max_element(logits.begin(), logits.end()) - logits.begin());
      h.grammar.push(best);
      h.log_prob += logits[static_cast<std::size_t>(best)];
      if (best == program_eos) break;
      h.tokens.push_back(best);
      h.last = best;
    }
    return {h.tokens, h.log_prob};
  }

  std::vector<hypothesis> alive{start};
  std::vector<decoded_program> done;
  const auto k = static_cast<std::size_t>(o.beam);
  struct cand {
    std::size_t from;
    std::int32_t tok;
    float lp;
  };
  while (!alive.empty()) {
    std::vector<cand> cands;
    for (std::size_t i = 0; i < alive.size(); ++i) {
      auto& h = alive[i];
      net.step(src, h.state, h.last, logits);
      allowed_log_probs(h.grammar, logits);
      for (int t = 0; t < V; ++t)
        if (std::isfinite(logits[static_cast<std::size_t>(t)]))
          cands.push_back({i, t, h.log_prob + logits[static_cast<std::size_t>(t)]});
    }
    std::sort(cands.begin(), cands.end(), [](const cand& a, const cand& b) { return a.lp > b.lp; });
    std::vector<hypothesis> next;
    for (const auto& c : cands) {
      if (next.size() + done.size() >= k && next.size() >= k) break;
      if (next.size() >= k) break;
      const auto& h = alive[c.from];
      if (c.tok == program_eos) {
        done.push_back({h.tokens, c.lp});
        continue;
      }
      hypothesis n = h;
      n.grammar.push(c.tok);
      n.tokens.push_back(c.tok);
      n.log_prob = c.lp;
      n.last = c.tok;
      next.push_back(std::move(n));
    }
    // stop once the best finished program beats every live one (log-probs only fall)
    float best_done = -std::numeric_limits<float>::infinity();
    for (const auto& d : done) best_done = std::max(best_done, d.log_prob);
    std::erase_if(next, [&](const hypothesis& h) { return h.log_prob < best_done; });
    if (done.size() >= k) {
      next.clear();
    }
    alive = std::move(next);
  }
  return *std::max_element(done.begin(), done.end(),
                           [](const auto& a, const auto& b) { return a.log_prob < b.log_prob; });
}

}  // namespace lang2ltl::nlp
