// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/rer.hh"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::nlp::rer {

namespace {

constexpr int k_o = 0, k_b = 1, k_i = 2, k_labels = 3;

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// Word shape: X x d for upper, lower, digit, other bytes kept; runs collapsed when `collapse`.
std::string shape(std::string_view w, bool collapse) {
  std::string s;
  char last = 0;
  int run = 0;
  for (unsigned char c : w) {
    char k = std::isupper(c) ? 'X' : std::islower(c) ? 'x' : std::isdigit(c) ? 'd' : (c >= 0x80 ? 'u' : static_cast<char>(c));
    if (k == last) {
      ++run;
      if (collapse ? run >= 2 : run >= 4) continue;
    } else {
      run = 0;
    }
    s += k;
    last = k;
  }
  return s;
}

struct hasher {
  static constexpr std::uint64_t basis = 1469598103934665603ULL, prime = 1099511628211ULL;
  static std::uint64_t of(std::string_view tmpl, std::string_view value) {
    std::uint64_t h = basis;
    for (unsigned char c : tmpl) h = (h ^ c) * prime;
    h = (h ^ 0x1f) * prime;
    for (unsigned char c : value) h = (h ^ c) * prime;
    // final avalanche
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    return h;
  }
};

/// The hashed features of every token, flattened with offsets.
struct feature_table {
  std::vector<std::uint32_t> ids;     ///< bucket indices
  std::vector<std::uint32_t> offsets; ///< token t: ids[offsets[t] .. offsets[t+1])
  std::vector<std::uint32_t> own;     ///< token t: its first own[t] features are identity ones
};

void extract(std::string_view text, std::span<const token> toks, unsigned bits,
             const word_class_table& classes, feature_table& ft) {
  const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
  const std::size_t n = toks.size();
  std::vector<std::string> raw(n), low(n), shp(n);
  for (std::size_t t = 0; t < n; ++t) {
    raw[t] = std::string(text.substr(toks[t].begin, toks[t].end - toks[t].begin));
    low[t] = lower(raw[t]);
    shp[t] = shape(raw[t], true);
  }
  auto word_at = [&](long t) -> std::string_view {
    if (t < 0) return "<s>";
    if (t >= static_cast<long>(n)) return "</s>";
    return low[t];
  };
  std::vector<std::string> cls(n), pos(n);
  for (std::size_t t = 0; t < n; ++t) {
    if (classes.empty()) break;
    auto it = classes.find(low[t]);
    if (it == classes.end()) {
      bool alpha = std::any_of(low[t].begin(), low[t].end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
      cls[t] = alpha ? "unk" : "sym";
      pos[t] = cls[t];
    } else {
      cls[t] = std::to_string(it->second.cluster);
      pos[t] = std::to_string(it->second.pos);
    }
  }
  auto cls_at = [&](long t) -> std::string_view {
    if (t < 0) return "<s>";
    if (t >= static_cast<long>(n)) return "</s>";
    return cls[t];
  };
  auto pos_at = [&](long t) -> std::string_view {
    if (t < 0) return "<s>";
    if (t >= static_cast<long>(n)) return "</s>";
    return pos[t];
  };
  auto shape_at = [&](long t) -> std::string_view {
    if (t < 0) return "<s>";
    if (t >= static_cast<long>(n)) return "</s>";
    return shp[t];
  };
  ft.ids.clear();
  ft.own.clear();
  ft.offsets.assign(1, 0);
  std::string buf;
  for (std::size_t t = 0; t < n; ++t) {
    auto add = [&](std::string_view tmpl, std::string_view v) {
      ft.ids.push_back(static_cast<std::uint32_t>(hasher::of(tmpl, v) & mask));
    };
    const std::string& w = low[t];
    const std::string& r = raw[t];
    const long i = static_cast<long>(t);
    // The token's own identity first (w, affixes, n-grams, word bigrams): training drops
    // these now and then so that shape, class and context features learn to carry names.
    add("w", w);
    for (std::size_t k = 1; k <= 4 && k <= w.size(); ++k) {
      add("pre", w.substr(0, k));
      add("suf", w.substr(w.size() - k));
    }
    buf = "^" + w + "$";
    if (w.size() >= 2)
      for (std::size_t k = 0; k + 3 <= buf.size(); ++k) add("c3", std::string_view(buf).substr(k, 3));
    buf = std::string(word_at(i - 1)) + "|" + w;
    add("w-1w", buf);
    buf = w + "|" + std::string(word_at(i + 1));
    add("ww+1", buf);
    ft.own.push_back(static_cast<std::uint32_t>(ft.ids.size() - ft.offsets.back()));
    add("bias", "");
    add("shape", shp[t]);
    add("lshape", shape(r, false));
    const bool cap = !r.empty() && std::isupper(static_cast<unsigned char>(r[0]));
    add("cap", cap ? (t == 0 ? "first" : "yes") : "no");
    add("len", std::to_string(std::min<std::size_t>(w.size(), 8)));
    add("w-1", word_at(i - 1));
    add("w-2", word_at(i - 2));
    add("w+1", word_at(i + 1));
    add("w+2", word_at(i + 2));
    add("s-1", shape_at(i - 1));
    add("s+1", shape_at(i + 1));
    buf = std::string(word_at(i - 2)) + "|" + std::string(word_at(i - 1));
    add("w-2w-1", buf);
    buf = std::string(word_at(i + 1)) + "|" + std::string(word_at(i + 2));
    add("w+1w+2", buf);
    buf = std::string(shape_at(i - 1)) + "|" + shp[t] + "|" + std::string(shape_at(i + 1));
    add("s-1ss+1", buf);
    buf = std::string(word_at(i - 1)) + "|" + shp[t];
    add("w-1s", buf);
    buf = shp[t] + "|" + std::string(word_at(i + 1));
    add("sw+1", buf);
    if (!classes.empty()) {
      add("cl", cls[t]);
      add("cl-1", cls_at(i - 1));
      add("cl+1", cls_at(i + 1));
      add("pos", pos[t]);
      add("pos-1", pos_at(i - 1));
      add("pos+1", pos_at(i + 1));
      buf = std::string(cls[t]) + "|" + std::string(cls_at(i + 1));
      add("clcl+1", buf);
      buf = std::string(cls_at(i - 1)) + "|" + std::string(cls[t]);
      add("cl-1cl", buf);
      buf = std::string(pos[t]) + "|" + shp[t] + "|" + std::string(pos_at(i + 1));
      add("posshape", buf);
    }
    ft.offsets.push_back(static_cast<std::uint32_t>(ft.ids.size()));
  }
}

/// Gold labels from byte spans; false when a span does not start and end at token boundaries.
bool gold_labels(std::span<const token> toks, std::span<const std::pair<std::size_t, std::size_t>> spans,
                 std::vector<int>& y) {
  y.assign(toks.size(), k_o);
  for (auto [b, e] : spans) {
    bool started = false, ended = false;
    for (std::size_t t = 0; t < toks.size(); ++t) {
      if (toks[t].begin == b) started = true;
      if (toks[t].end == e) ended = true;
      if (toks[t].begin >= b && toks[t].end <= e) y[t] = toks[t].begin == b ? k_b : k_i;
      else if (toks[t].begin < e && toks[t].end > b) return false;  // cuts a token
    }
    if (!started || !ended) return false;
  }
  return true;
}

/// Whether a token is a separator (, ; : ! ?), which no referring expression begins or ends
/// with ("St." keeps its period).
bool is_separator(std::string_view text, const token& t) {
  return t.end == t.begin + 1 &&
         std::string_view(",;:!?").find(text[t.begin]) != std::string_view::npos;
}

/// Whether the words from `k` on say that something is visited, up to four words on: a form of
/// "be" and a participle of going somewhere ("it is visited", "it should not be visited", "it
/// has been reached"), so that "it" before them is a place.
template <class Word>
bool is_passive_visit(const Word& word, std::size_t k) {
  static constexpr std::string_view be[] = {"is", "be", "been", "was", "gets", "get"};
  static constexpr std::string_view participle[] = {
      "visited", "reached", "entered", "seen", "observed", "passed", "avoided", "left",
      "explored", "approached", "found", "revisited"};
  for (std::size_t j = k; j < k + 4; ++j) {
    const std::string w = word(j);
    if (w.empty()) return false;
    if (std::find(std::begin(be), std::end(be), w) == std::end(be)) continue;
    const std::string next = word(j + 1);
    return std::find(std::begin(participle), std::end(participle), next) != std::end(participle);
  }
  return false;
}

}  // namespace

std::vector<token> tokenize(std::string_view text) {
  std::vector<token> out;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    while (i < n && is_space(text[i])) ++i;
    if (i >= n) break;
    std::size_t j = i;
    while (j < n && !is_space(text[j])) ++j;
    // [i, j) is a whitespace word: split off leading ( " and trailing punctuation.
    std::size_t a = i, b = j;
    while (a < b && (text[a] == '(' || text[a] == '"')) {
      out.push_back({a, a + 1});
      ++a;
    }
    std::vector<token> tail;
    while (b > a && std::string_view(",;:!?.)\"").find(text[b - 1]) != std::string_view::npos) {
      tail.push_back({b - 1, b});
      --b;
    }
    if (b > a) out.push_back({a, b});
    for (auto it = tail.rbegin(); it != tail.rend(); ++it) out.push_back(*it);
    i = j;
  }
  return out;
}

std::size_t tagger::num_weights() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(weights_.begin(), weights_.end(), [](float w) { return w != 0.f; }));
}

void tagger::scores(std::string_view text, std::span<const token> toks,
                    std::vector<float>& out) const {
  feature_table ft;
  extract(text, toks, hash_bits_, classes_, ft);
  out.assign(toks.size() * k_labels, 0.f);
  for (std::size_t t = 0; t < toks.size(); ++t)
    for (std::uint32_t k = ft.offsets[t]; k < ft.offsets[t + 1]; ++k) {
      const float* w = &weights_[std::size_t{ft.ids[k]} * k_labels];
      for (int y = 0; y < k_labels; ++y) out[t * k_labels + y] += w[y];
    }
}

std::vector<int> tagger::decode(std::span<const float> em, std::size_t n,
                                std::vector<float>* margins) const {
  constexpr float neg = -std::numeric_limits<float>::infinity();
  std::vector<int> y(n, k_o);
  if (n == 0) return y;
  std::vector<std::array<float, k_labels>> delta(n);
  std::vector<std::array<int, k_labels>> back(n);
  for (int l = 0; l < k_labels; ++l) delta[0][l] = l == k_i ? neg : trans_[3][l] + em[l];
  for (std::size_t t = 1; t < n; ++t)
    for (int l = 0; l < k_labels; ++l) {
      float best = neg;
      int arg = 0;
      for (int p = 0; p < k_labels; ++p) {
        if (l == k_i && p == k_o) continue;  // I only continues a span
        float s = delta[t - 1][p] + trans_[p][l];
        if (s > best) best = s, arg = p;
      }
      delta[t][l] = best + em[t * k_labels + l];
      back[t][l] = arg;
    }
  int l = static_cast<int>(std::max_element(delta[n - 1].begin(), delta[n - 1].end()) - delta[n - 1].begin());
  for (std::size_t t = n; t-- > 0;) {
    y[t] = l;
    if (t > 0) l = back[t][l];
  }
  if (margins) {
    // Max-marginal gap per token: the best path's score minus the best score of a path that
    // gives token t another label (forward Viterbi scores `delta` plus backward ones `beta`).
    std::vector<std::array<float, k_labels>> beta(n);
    beta[n - 1].fill(0.f);
    for (std::size_t t = n - 1; t-- > 0;)
      for (int l = 0; l < k_labels; ++l) {
        float best = neg;
        for (int q = 0; q < k_labels; ++q) {
          if (q == k_i && l == k_o) continue;
          best = std::max(best, trans_[l][q] + em[(t + 1) * k_labels + q] + beta[t + 1][q]);
        }
        beta[t][l] = best;
      }
    margins->assign(n, 0.f);
    for (std::size_t t = 0; t < n; ++t) {
      const float chosen = delta[t][y[t]] + beta[t][y[t]];
      float other = neg;
      for (int k = 0; k < k_labels; ++k)
        if (k != y[t]) other = std::max(other, delta[t][k] + beta[t][k]);
      (*margins)[t] = other == neg ? std::numeric_limits<float>::infinity() : chosen - other;
    }
  }
  return y;
}

std::string tagger::labels(std::string_view command) const {
  auto toks = tokenize(command);
  std::string out(toks.size(), 'O');
  if (empty()) return out;
  std::vector<float> em;
  scores(command, toks, em);
  auto y = decode(em, toks.size(), nullptr);
  for (std::size_t t = 0; t < y.size(); ++t) out[t] = "OBI"[y[t]];
  return out;
}

std::vector<span> tagger::find(std::string_view command) const {
  std::vector<span> out;
  auto toks = tokenize(command);
  if (!empty() && !toks.empty()) {
    std::vector<float> em, margins;
    scores(command, toks, em);
    auto y = decode(em, toks.size(), &margins);
    for (std::size_t t = 0; t < y.size();) {
      if (y[t] != k_b) {
        ++t;
        continue;
      }
      std::size_t e = t + 1;
      while (e < y.size() && y[e] == k_i) ++e;
      const std::size_t next = e;
      // A separator is never part of a name: "locations: UPS" tagged from the colon is "UPS".
      std::size_t first = t;
      while (first < e && is_separator(command, toks[first])) ++first;
      while (e > first && is_separator(command, toks[e - 1])) --e;
      if (first == e) {
        t = next;
        continue;
      }
      span s;
      s.begin = toks[first].begin;
      s.end = toks[e - 1].end;
      s.text = std::string(command.substr(s.begin, s.end - s.begin));
      float m = std::numeric_limits<float>::infinity();
      for (std::size_t k = t; k < next; ++k) m = std::min(m, margins[k]);
      if (next < y.size()) m = std::min(m, margins[next]);  // the token after must really be outside
      s.confidence = m;
      if (m < 2.0f) {
        s.unsure = true;
        s.note = "low tagger margin";
      }
      out.push_back(std::move(s));
      t = next;
    }
  }
  resolve_pronouns(command, out);
  return out;
}

void resolve_pronouns(std::string_view command, std::vector<span>& spans) {
  static constexpr std::string_view before[] = {
      "visit", "visited", "visiting", "visits", "leave", "left", "leaving", "reach", "reached",
      "reaching", "to", "at", "through", "avoid", "avoiding", "enter", "entered", "entering",
      "pass", "passing", "find", "found", "revisit", "revisiting", "from", "past", "into",
      "by", "near", "toward", "towards", "see", "hit", "approach", "exit", "exiting", "go",
      "touch", "stop", "stay", "in", "of", "onto", "around", "return", "returning", "again",
      "except"};
  auto toks = tokenize(command);
  auto word = [&](std::size_t k) {  // token k, lower case; empty past the end
    return k < toks.size() ? lower(command.substr(toks[k].begin, toks[k].end - toks[k].begin))
                           : std::string();
  };
  std::vector<span> added;
  for (std::size_t t = 1; t < toks.size(); ++t) {
    if (word(t) != "it") continue;
    bool inside = std::any_of(spans.begin(), spans.end(), [&](const span& s) {
      return toks[t].begin >= s.begin && toks[t].end <= s.end;
    });
    if (inside) continue;
    const std::string prev = word(t - 1);
    if (std::find(std::begin(before), std::end(before), prev) == std::end(before) &&
        !is_passive_visit(word, t + 1))
      continue;
    // "make it to", "do it": only when an expression precedes it.
    bool has_antecedent = std::any_of(spans.begin(), spans.end(), [&](const span& s) {
      return s.kind == span_kind::expression && s.end <= toks[t].begin;
    });
    if (!has_antecedent) continue;
    span p;
    p.begin = toks[t].begin;
    p.end = toks[t].end;
    p.text = std::string(command.substr(p.begin, p.end - p.begin));
    p.kind = span_kind::pronoun;
    p.confidence = 0;
    added.push_back(std::move(p));
  }
  if (!added.empty()) {
    spans.insert(spans.end(), added.begin(), added.end());
    std::stable_sort(spans.begin(), spans.end(),
                     [](const span& a, const span& b) { return a.begin < b.begin; });
  }
  for (std::size_t k = 0; k < spans.size(); ++k) {
    if (spans[k].kind != span_kind::pronoun) continue;
    spans[k].antecedent = -1;
    for (std::size_t j = k; j-- > 0;)
      if (spans[j].kind == span_kind::expression) {
        spans[k].antecedent = static_cast<int>(j);
        break;
      }
  }
}

bool same_spans(std::span<const span> found,
                std::span<const std::pair<std::size_t, std::size_t>> gold) {
  std::vector<std::pair<std::size_t, std::size_t>> a, b(gold.begin(), gold.end());
  for (const auto& s : found)
    if (s.kind == span_kind::expression) a.emplace_back(s.begin, s.end);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

tagger train(std::span<const example> examples, const train_options& options,
             train_report* report) {
  tagger tg;
  tg.hash_bits_ = options.hash_bits;
  tg.classes_ = options.classes;
  const std::size_t buckets = std::size_t{1} << options.hash_bits;
  std::vector<float> w(buckets * k_labels, 0.f), u(buckets * k_labels, 0.f);
  float tw[4][3] = {}, tu[4][3] = {};

  struct prepared {
    std::vector<token> toks;
    feature_table ft;
    std::vector<int> gold;
  };
  std::vector<prepared> data;
  data.reserve(examples.size());
  train_report rep;
  for (const auto& ex : examples) {
    prepared p;
    p.toks = tokenize(ex.text);
    if (p.toks.empty()) continue;
    if (!gold_labels(p.toks, ex.spans, p.gold)) {
      ++rep.num_misaligned;
      continue;
    }
    extract(ex.text, p.toks, options.hash_bits, options.classes, p.ft);
    rep.num_tokens += p.toks.size();
    data.push_back(std::move(p));
  }
  rep.num_examples = data.size();

  std::vector<std::size_t> order(data.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::uint64_t rng = options.seed * 0x9E3779B97F4A7C15ULL + 1;
  auto next = [&]() {
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
  };
  double c = 1;  // update counter for averaging
  std::vector<float> em;
  std::vector<std::uint32_t> first;
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[next() % k]);
    std::size_t errors = 0, total = 0;
    // The current (non-averaged) weights decode.
    tg.weights_.swap(w);
    std::memcpy(tg.trans_, tw, sizeof tw);
    for (std::size_t oi : order) {
      const prepared& p = data[oi];
      const std::size_t n = p.toks.size();
      em.assign(n * k_labels, 0.f);
      first.resize(n);
      for (std::size_t t = 0; t < n; ++t)
        first[t] = p.ft.offsets[t] +
                   ((next() % 1000) < static_cast<std::uint64_t>(options.identity_dropout * 1000) ? p.ft.own[t] : 0);
      for (std::size_t t = 0; t < n; ++t)
        for (std::uint32_t f = first[t]; f < p.ft.offsets[t + 1]; ++f) {
          const float* wt = &tg.weights_[std::size_t{p.ft.ids[f]} * k_labels];
          for (int y = 0; y < k_labels; ++y) em[t * k_labels + y] += wt[y];
        }
      auto y = tg.decode(em, n, nullptr);
      total += n;
      bool wrong = false;
      for (std::size_t t = 0; t < n; ++t) wrong |= y[t] != p.gold[t];
      if (wrong) {
        for (std::size_t t = 0; t < n; ++t) {
          if (y[t] != p.gold[t]) {
            ++errors;
            for (std::uint32_t f = first[t]; f < p.ft.offsets[t + 1]; ++f) {
              std::size_t base = std::size_t{p.ft.ids[f]} * k_labels;
              tg.weights_[base + p.gold[t]] += 1.f;
              u[base + p.gold[t]] += static_cast<float>(c);
              tg.weights_[base + y[t]] -= 1.f;
              u[base + y[t]] -= static_cast<float>(c);
            }
          }
          int gp = t ? p.gold[t - 1] : 3, yp = t ? y[t - 1] : 3;
          if (gp != yp || p.gold[t] != y[t]) {
            tg.trans_[gp][p.gold[t]] += 1.f;
            tu[gp][p.gold[t]] += static_cast<float>(c);
            tg.trans_[yp][y[t]] -= 1.f;
            tu[yp][y[t]] -= static_cast<float>(c);
          }
        }
      }
      c += 1;
    }
    tg.weights_.swap(w);
    std::memcpy(tw, tg.trans_, sizeof tw);
    double err = total ? static_cast<double>(errors) / static_cast<double>(total) : 0.0;
    rep.epoch_token_error.push_back(err);
    if (options.on_epoch) options.on_epoch(epoch + 1, err);
  }
  // Averaging: w_avg = w - u / c.
  const float inv = static_cast<float>(1.0 / c);
  for (std::size_t k = 0; k < w.size(); ++k) {
    float v = w[k] - u[k] * inv;
    w[k] = std::fabs(v) < options.prune_below ? 0.f : v;
  }
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 3; ++b) tg.trans_[a][b] = tw[a][b] - tu[a][b] * inv;
  tg.weights_ = std::move(w);
  if (report) *report = std::move(rep);
  return tg;
}

namespace {

void put_u32(std::string& s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}

void put_f32(std::string& s, float f) {
  std::uint32_t v;
  std::memcpy(&v, &f, 4);
  put_u32(s, v);
}

std::uint32_t get_u32(std::string_view s, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= std::uint32_t{static_cast<unsigned char>(s[at + k])} << (8 * k);
  return v;
}

float get_f32(std::string_view s, std::size_t at) {
  std::uint32_t v = get_u32(s, at);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

constexpr std::string_view k_magic = "L2LRER02";

}  // namespace

std::string tagger::serialize() const {
  std::string s(k_magic);
  put_u32(s, hash_bits_);
  for (auto& row : trans_)
    for (float f : row) put_f32(s, f);
  std::uint32_t n = static_cast<std::uint32_t>(num_weights());
  put_u32(s, n);
  for (std::size_t k = 0; k < weights_.size(); ++k)
    if (weights_[k] != 0.f) {
      put_u32(s, static_cast<std::uint32_t>(k));
      put_f32(s, weights_[k]);
    }
  std::vector<std::pair<std::string_view, word_class>> cl;
  for (const auto& [w, c] : classes_)
    if (!w.empty() && w.size() < 256) cl.emplace_back(w, c);
  std::sort(cl.begin(), cl.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  put_u32(s, static_cast<std::uint32_t>(cl.size()));
  for (const auto& [w, c] : cl) {
    s += static_cast<char>(w.size());
    s += w;
    s += static_cast<char>(c.cluster & 0xff);
    s += static_cast<char>(c.cluster >> 8);
    s += static_cast<char>(c.pos);
  }
  return s;
}

tagger tagger::deserialize(std::string_view b) {
  auto bad = [](const std::string& why) -> void {
    throw lang2ltl::error(lang2ltl::error::kind::model, "rer weights: " + why);
  };
  const std::size_t head = k_magic.size() + 4 + 12 * 4 + 4;
  if (b.size() < head || b.substr(0, k_magic.size()) != k_magic) bad("not an L2LRER01 file");
  tagger t;
  std::size_t at = k_magic.size();
  t.hash_bits_ = get_u32(b, at);
  at += 4;
  if (t.hash_bits_ < 8 || t.hash_bits_ > 26) bad("bad hash_bits");
  for (auto& row : t.trans_)
    for (float& f : row) {
      f = get_f32(b, at);
      at += 4;
    }
  std::uint32_t n = get_u32(b, at);
  at += 4;
  if (b.size() < at + std::size_t{n} * 8 + 4) bad("truncated weight table");
  const std::size_t size = (std::size_t{1} << t.hash_bits_) * k_labels;
  t.weights_.assign(size, 0.f);
  for (std::uint32_t k = 0; k < n; ++k, at += 8) {
    std::uint32_t idx = get_u32(b, at);
    if (idx >= size) bad("weight index out of range");
    float v = get_f32(b, at + 4);
    if (!std::isfinite(v)) bad("non-finite weight");
    t.weights_[idx] = v;
  }
  std::uint32_t m = get_u32(b, at);
  at += 4;
  for (std::uint32_t k = 0; k < m; ++k) {
    if (at >= b.size()) bad("truncated word classes");
    std::size_t len = static_cast<unsigned char>(b[at++]);
    if (at + len + 3 > b.size()) bad("truncated word classes");
    word_class c;
    c.cluster = static_cast<std::uint16_t>(static_cast<unsigned char>(b[at + len]) |
                                           static_cast<unsigned char>(b[at + len + 1]) << 8);
    c.pos = static_cast<std::uint8_t>(b[at + len + 2]);
    t.classes_.emplace(std::string(b.substr(at, len)), c);
    at += len + 3;
  }
  if (at != b.size()) bad("trailing bytes");
  return t;
}

tagger load_tagger(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) report_io_error("cannot read RER weights '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return tagger::deserialize(ss.str());
}

void save_tagger(const tagger& t, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) report_io_error("cannot write RER weights '" + path + "'");
  std::string s = t.serialize();
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!out) report_io_error("error writing RER weights '" + path + "'");
}

}  // namespace lang2ltl::nlp::rer
