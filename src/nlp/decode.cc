// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/decode.hh"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lang2ltl/nlp/program.hh"

namespace lang2ltl::nlp {

namespace {

struct hypothesis {
  std::vector<model::decoder_state> states;  // one per member
  program_grammar grammar;
  std::vector<std::int32_t> tokens;
  float log_prob = 0;
  std::int32_t last = program_bos;
};

// log-softmax of `logits` over the tokens `g` allows; others get -inf.
void allowed_log_probs(const program_grammar& g, std::span<float> logits) {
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

// The next-token log-probabilities of `h` (advancing its states): each member's renormalized
// log-probabilities, averaged, renormalized again (a no-op for one member).
void next_log_probs(std::span<const ensemble_member> members,
                    const std::vector<model::encoded_source>& srcs, hypothesis& h,
                    std::vector<float>& logits, std::vector<float>& scratch) {
  if (members.size() == 1) {
    members[0].net->step(srcs[0], h.states[0], h.last, logits);
    allowed_log_probs(h.grammar, logits);
    return;
  }
  std::fill(logits.begin(), logits.end(), 0.f);
  for (std::size_t m = 0; m < members.size(); ++m) {
    members[m].net->step(srcs[m], h.states[m], h.last, scratch);
    allowed_log_probs(h.grammar, scratch);
    for (std::size_t t = 0; t < logits.size(); ++t) logits[t] += scratch[t];
  }
  const float inv = 1.f / static_cast<float>(members.size());
  for (auto& l : logits) l *= inv;  // -inf stays -inf
  allowed_log_probs(h.grammar, logits);
}

// next_log_probs for every live hypothesis at once, alive[i]'s in row i of `rows` (V wide):
// each member steps all of them in one batch (seq2seq::step_batch).
void next_log_probs_batch(std::span<const ensemble_member> members,
                          const std::vector<model::encoded_source>& srcs,
                          std::vector<hypothesis>& alive, int V, std::vector<float>& rows,
                          std::vector<float>& scratch) {
  const std::size_t n = alive.size(), v = static_cast<std::size_t>(V);
  rows.assign(n * v, 0.f);
  scratch.resize(n * v);
  std::vector<model::decoder_state*> states(n);
  std::vector<std::int32_t> tokens(n);
  for (std::size_t i = 0; i < n; ++i) tokens[i] = alive[i].last;
  const bool one = members.size() == 1;
  for (std::size_t m = 0; m < members.size(); ++m) {
    for (std::size_t i = 0; i < n; ++i) states[i] = &alive[i].states[m];
    auto& out = one ? rows : scratch;
    members[m].net->step_batch(srcs[m], states, tokens, out);
    for (std::size_t i = 0; i < n; ++i) {
      const std::span<float> row(out.data() + i * v, v);
      allowed_log_probs(alive[i].grammar, row);
      if (!one)
        for (std::size_t t = 0; t < v; ++t) rows[i * v + t] += row[t];
    }
  }
  if (one) return;
  const float inv = 1.f / static_cast<float>(members.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<float> row(rows.data() + i * v, v);
    for (auto& l : row) l *= inv;  // -inf stays -inf
    allowed_log_probs(alive[i].grammar, row);
  }
}

}  // namespace

namespace {

// The search's start: the members checked, the program vocabulary size and the empty
// hypothesis over `encoded`. `who` names the caller in errors.
struct search_start {
  int vocab_out;
  hypothesis start;
};

void check_members(std::span<const ensemble_member> members, const std::string& who) {
  if (members.empty()) throw std::invalid_argument(who + ": no network");
  const int V = members[0].net->config().vocab_out;
  for (const auto& m : members) {
    if (m.source.empty()) throw std::invalid_argument(who + ": empty source");
    if (m.net->config().vocab_out != V)
      throw std::invalid_argument(who + ": members differ in program vocabulary");
  }
}

search_start start_search(std::span<const ensemble_member> members, const encoded_sources& encoded,
                          int n_slots, int n_counts, const decode_options& o,
                          const std::string& who) {
  check_members(members, who);
  if (encoded.memory.size() != members.size() || encoded.start.size() != members.size())
    throw std::invalid_argument(who + ": the encoding is not of these members");
  return {members[0].net->config().vocab_out,
          {encoded.start, program_grammar(n_slots, n_counts, o.max_length, o.cover_slots), {}, 0,
           program_bos}};
}

}  // namespace

encoded_sources encode_sources(std::span<const ensemble_member> members) {
  check_members(members, "encode_sources");
  encoded_sources e;
  e.memory.reserve(members.size());
  e.start.resize(members.size());
  for (std::size_t m = 0; m < members.size(); ++m)
    e.memory.push_back(members[m].net->encode(members[m].source, e.start[m]));
  return e;
}

std::vector<encoded_sources> encode_sources(
    std::span<const std::vector<ensemble_member>> commands) {
  std::vector<encoded_sources> e(commands.size());
  if (commands.empty()) return e;
  const auto& first = commands.front();
  for (const auto& c : commands) {
    check_members(c, "encode_sources");
    if (c.size() != first.size())
      throw std::invalid_argument("encode_sources: the commands' members differ");
    for (std::size_t m = 0; m < c.size(); ++m)
      if (c[m].net != first[m].net)
        throw std::invalid_argument("encode_sources: the commands' members differ");
  }
  std::vector<std::span<const std::int32_t>> sources(commands.size());
  std::vector<model::decoder_state> starts(commands.size());
  for (auto& x : e) x.memory.reserve(first.size()), x.start.reserve(first.size());
  for (std::size_t m = 0; m < first.size(); ++m) {
    for (std::size_t c = 0; c < commands.size(); ++c) sources[c] = commands[c][m].source;
    auto memory = first[m].net->encode_batch(sources, starts);
    for (std::size_t c = 0; c < commands.size(); ++c) {
      e[c].memory.push_back(std::move(memory[c]));
      e[c].start.push_back(std::move(starts[c]));
    }
  }
  return e;
}

decoded_program decode_program(const model::seq2seq& net, std::span<const std::int32_t> source,
                               int n_slots, int n_counts, const decode_options& o) {
  const ensemble_member one{&net, source};
  return decode_program(std::span(&one, 1), n_slots, n_counts, o);
}

decoded_program decode_program(std::span<const ensemble_member> members, int n_slots,
                               int n_counts, const decode_options& o) {
  return decode_programs(members, n_slots, n_counts, o).front();
}

std::vector<decoded_program> decode_programs(std::span<const ensemble_member> members,
                                             int n_slots, int n_counts, const decode_options& o) {
  check_members(members, "decode_program");
  return decode_programs(members, encode_sources(members), n_slots, n_counts, o);
}

std::vector<decoded_program> decode_programs(std::span<const ensemble_member> members,
                                             const encoded_sources& encoded, int n_slots,
                                             int n_counts, const decode_options& o) {
  if (o.max_length < 2) throw std::invalid_argument("decode_program: max_length < 2");
  auto [V, start] = start_search(members, encoded, n_slots, n_counts, o, "decode_program");
  const auto& srcs = encoded.memory;
  std::vector<float> logits(static_cast<std::size_t>(V)), scratch(static_cast<std::size_t>(V));

  if (o.beam <= 1) {
    hypothesis& h = start;
    while (true) {
      next_log_probs(members, srcs, h, logits, scratch);
      auto best = static_cast<std::int32_t>(std::max_element(logits.begin(), logits.end()) - logits.begin());
      h.grammar.push(best);
      h.log_prob += logits[static_cast<std::size_t>(best)];
      if (best == program_eos) break;
      h.tokens.push_back(best);
      h.last = best;
    }
    return {{h.tokens, h.log_prob}};
  }

  std::vector<hypothesis> alive{start};
  std::vector<decoded_program> done;
  const auto k = static_cast<std::size_t>(o.beam);
  struct cand {
    std::size_t from;
    std::int32_t tok;
    float lp;
  };
  std::vector<float> rows, row_scratch;
  while (!alive.empty()) {
    std::vector<cand> cands;
    next_log_probs_batch(members, srcs, alive, V, rows, row_scratch);
    for (std::size_t i = 0; i < alive.size(); ++i) {
      const float* lp = rows.data() + i * static_cast<std::size_t>(V);
      for (int t = 0; t < V; ++t)
        if (std::isfinite(lp[t])) cands.push_back({i, t, alive[i].log_prob + lp[t]});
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
  // best first; a stable sort keeps the earlier-finished of two equal scores first, as the
  // single best always did
  std::stable_sort(done.begin(), done.end(),
                   [](const auto& a, const auto& b) { return a.log_prob > b.log_prob; });
  return done;
}

float score_program(std::span<const ensemble_member> members, int n_slots, int n_counts,
                    std::span<const std::int32_t> program, const decode_options& o) {
  check_members(members, "score_program");
  return score_program(members, encode_sources(members), n_slots, n_counts, program, o);
}

float score_program(std::span<const ensemble_member> members, const encoded_sources& encoded,
                    int n_slots, int n_counts, std::span<const std::int32_t> program,
                    const decode_options& o) {
  auto [V, h] = start_search(members, encoded, n_slots, n_counts, o, "score_program");
  const auto& srcs = encoded.memory;
  std::vector<float> logits(static_cast<std::size_t>(V)), scratch(static_cast<std::size_t>(V));
  const float none = -std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i <= program.size(); ++i) {
    const std::int32_t tok = i < program.size() ? program[i] : program_eos;
    if (tok < 0 || tok >= V || !h.grammar.allows(tok)) return none;
    next_log_probs(members, srcs, h, logits, scratch);
    h.log_prob += logits[static_cast<std::size_t>(tok)];
    if (!std::isfinite(h.log_prob)) return none;
    h.grammar.push(tok);
    if (tok == program_eos) break;
    h.tokens.push_back(tok);
    h.last = tok;
  }
  return h.log_prob;
}

}  // namespace lang2ltl::nlp
