// SPDX-License-Identifier: MIT
#include "oov_map.hh"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::training {

namespace {

bool is_word(const std::string& t) {
  if (t.size() < 2) return false;  // placeholders and single letters stay out
  return std::all_of(t.begin(), t.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

}  // namespace

std::vector<std::pair<std::string, std::string>> build_oov_map(const nlp::vocabulary& vocab,
                                                               const nlp::embeddings& vectors,
                                                               const oov_map_options& o) {
  std::vector<std::pair<std::string, std::string>> out;
  if (vectors.empty()) return out;
  const std::size_t dim = vectors.dim();
  // the known words that have vectors
  std::vector<std::string> known;
  std::vector<float> kv;
  std::vector<float> row(dim);
  for (const auto& t : vocab.tokens()) {
    if (!is_word(t)) continue;
    const int r = vectors.find(t);
    if (r < 0) continue;
    vectors.vector(r, row);
    known.push_back(t);
    kv.insert(kv.end(), row.begin(), row.end());
  }
  if (known.empty()) return out;
  const std::size_t n = std::min(o.max_words, vectors.num_words());
  for (std::size_t w = 0; w < n; ++w) {
    std::string word(vectors.word(static_cast<int>(w)));
    if (!is_word(word) || vocab.id(word) != nlp::vocabulary::unk_id) continue;
    vectors.vector(static_cast<int>(w), row);
    float best = -2;
    std::size_t arg = 0;
    for (std::size_t k = 0; k < known.size(); ++k) {
      const float* v = kv.data() + k * dim;
      float dot = 0;
      for (std::size_t d = 0; d < dim; ++d) dot += v[d] * row[d];
      if (dot > best) best = dot, arg = k;
    }
    if (best >= o.min_cosine) out.emplace_back(std::move(word), known[arg]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string format_oov_map(const std::vector<std::pair<std::string, std::string>>& map) {
  std::string s;
  for (const auto& [a, b] : map) s += a + "\t" + b + "\n";
  return s;
}

std::size_t add_oov_map(model::weights& w, const nlp::embeddings& vectors,
                        const oov_map_options& o) {
  std::vector<std::string> toks;
  std::istringstream in(w.meta_at("source_vocab"));
  for (std::string l; std::getline(in, l);) toks.push_back(l);
  const nlp::vocabulary vocab(toks);
  auto map = build_oov_map(vocab, vectors, o);
  w.meta["oov_map"] = format_oov_map(map);
  std::ostringstream cfg;
  cfg << o.max_words << " " << o.min_cosine;
  w.meta["oov_map_options"] = cfg.str();
  return map.size();
}

}  // namespace lang2ltl::training
