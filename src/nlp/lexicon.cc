// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/lexicon.hh"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace lang2ltl::nlp {

namespace {

struct suffix_rule {
  std::string_view from, to;
};

// WordNet's morphology ("morphy") detachment rules, nouns, verbs, adjectives.
constexpr suffix_rule k_rules[] = {
    {"ses", "s"}, {"xes", "x"},  {"zes", "z"}, {"ches", "ch"}, {"shes", "sh"}, {"men", "man"},
    {"ies", "y"}, {"s", ""},     {"es", "e"},  {"es", ""},     {"ed", "e"},    {"ed", ""},
    {"ing", "e"}, {"ing", ""},   {"er", ""},   {"est", ""},    {"er", "e"},    {"est", "e"}};

// Adjective -> noun rules WordNet does not link ("wooden" -> wood, "metallic" -> metal).
constexpr suffix_rule k_derivation_rules[] = {
    {"en", ""},  {"ern", ""}, {"lic", ""},  {"ic", ""},   {"y", ""},   {"ny", ""},  {"al", ""},
    {"ish", ""}, {"ed", ""},  {"ful", ""},  {"ese", "a"}, {"an", "a"}, {"ian", "y"}, {"ese", ""}};

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i <= s.size()) {
    std::size_t j = s.find(sep, i);
    if (j == std::string_view::npos) j = s.size();
    out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

bool ends_with(std::string_view s, std::string_view suf) {
  return s.size() > suf.size() && s.substr(s.size() - suf.size()) == suf;
}

template <class T>
bool intersects(const std::uint32_t* a0, const std::uint32_t* a1, const T* b0, const T* b1) {
  for (const auto* p = a0; p != a1; ++p)
    for (const auto* q = b0; q != b1; ++q)
      if (*p == *q) return true;
  return false;
}

}  // namespace

int lexicon::find(std::string_view word) const {
  auto it = index_.find(word);
  return it == index_.end() ? -1 : static_cast<int>(it->second);
}

std::vector<std::string> lexicon::base_forms(std::string_view word) const {
  std::vector<std::string> out;
  auto add = [&](std::string s) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(std::move(s));
  };
  if (find(word) >= 0) add(std::string(word));
  if (auto it = exceptions_.find(std::string(word)); it != exceptions_.end())
    for (const auto& b : it->second)
      if (find(b) >= 0) add(b);
  for (const auto& r : k_rules)
    if (ends_with(word, r.from)) {
      std::string b = std::string(word.substr(0, word.size() - r.from.size())) + std::string(r.to);
      if (b.size() >= 2 && find(b) >= 0) add(b);
    }
  if (out.empty()) out.emplace_back(word);
  return out;
}

std::string lexicon::lemma(std::string_view word) const {
  auto forms = base_forms(word);
  for (const auto& f : forms) {
    int id = find(f);
    if (id >= 0 && (entries_[id].pos & pos_noun)) return f;
  }
  return forms.front();
}

std::uint8_t lexicon::pos(std::string_view word) const {
  std::uint8_t m = 0;
  for (const auto& f : base_forms(word)) {
    int id = find(f);
    if (id >= 0) m |= entries_[id].pos;
  }
  return m;
}

std::vector<std::string> lexicon::rule_derivations(std::string_view word) const {
  std::vector<std::string> out;
  for (const auto& r : k_derivation_rules)
    if (ends_with(word, r.from) && word.size() - r.from.size() >= 3) {
      std::string b = std::string(word.substr(0, word.size() - r.from.size())) + std::string(r.to);
      int id = find(b);
      if (id >= 0 && (entries_[id].pos & pos_noun) &&
          std::find(out.begin(), out.end(), b) == out.end())
        out.push_back(b);
    }
  return out;
}

double lexicon::relatedness(std::string_view a, std::string_view b) const {
  if (a == b) return 1.0;
  auto fa = base_forms(a), fb = base_forms(b);
  for (const auto& x : fa)
    if (std::find(fb.begin(), fb.end(), x) != fb.end()) return 1.0;
  if (empty()) return 0.0;
  std::vector<int> ia, ib;
  for (const auto& x : fa)
    if (int id = find(x); id >= 0) ia.push_back(id);
  for (const auto& x : fb)
    if (int id = find(x); id >= 0) ib.push_back(id);
  const std::uint32_t* p = pool_.data();
  for (int x : ia)
    for (int y : ib) {
      const entry &ex = entries_[x], &ey = entries_[y];
      if (intersects(p + ex.senses, p + ex.hypers, p + ey.senses, p + ey.hypers)) return 0.9;
    }
  double best = 0.0;
  for (int x : ia)
    for (int y : ib) {
      const entry &ex = entries_[x], &ey = entries_[y];
      for (std::uint32_t k = ex.derived; k < ex.end; ++k)
        if (pool_[k] == static_cast<std::uint32_t>(y)) best = std::max(best, 0.85);
      for (std::uint32_t k = ey.derived; k < ey.end; ++k)
        if (pool_[k] == static_cast<std::uint32_t>(x)) best = std::max(best, 0.85);
    }
  if (best > 0) return best;
  for (const auto& x : fa)
    for (const auto& d : rule_derivations(x))
      if (std::find(fb.begin(), fb.end(), d) != fb.end()) return 0.85;
  for (const auto& y : fb)
    for (const auto& d : rule_derivations(y))
      if (std::find(fa.begin(), fa.end(), d) != fa.end()) return 0.85;
  for (int x : ia)
    for (int y : ib) {
      const entry &ex = entries_[x], &ey = entries_[y];
      if (intersects(p + ex.senses, p + ex.hypers, p + ey.hypers, p + ey.derived) ||
          intersects(p + ey.senses, p + ey.hypers, p + ex.hypers, p + ex.derived))
        return 0.7;
    }
  return 0.0;
}

std::vector<int> lexicon::lemma_ids(std::string_view word) const {
  std::vector<int> out;
  for (const auto& f : base_forms(word))
    if (int id = find(f); id >= 0) out.push_back(id);
  return out;
}

std::span<const std::uint32_t> lexicon::senses(int id) const {
  const entry& e = entries_.at(static_cast<std::size_t>(id));
  return {pool_.data() + e.senses, pool_.data() + e.hypers};
}

std::span<const std::uint32_t> lexicon::hypernyms(int id) const {
  const entry& e = entries_.at(static_cast<std::size_t>(id));
  return {pool_.data() + e.hypers, pool_.data() + e.derived};
}

std::span<const std::uint32_t> lexicon::derived(int id) const {
  const entry& e = entries_.at(static_cast<std::size_t>(id));
  return {pool_.data() + e.derived, pool_.data() + e.end};
}

parsed<lexicon> parse_lexicon(std::string_view text) {
  parsed<lexicon> out;
  lexicon& lx = out.value;
  struct raw {
    std::string_view senses, hypers, derived;
  };
  std::vector<raw> raws;
  std::size_t line_no = 0, i = 0;
  while (i < text.size()) {
    std::size_t j = text.find('\n', i);
    if (j == std::string_view::npos) j = text.size();
    std::string_view line = text.substr(i, j - i);
    i = j + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    auto f = split(line, ' ');
    if (f[0] == "e" && f.size() == 3) {
      lx.exceptions_[std::string(f[1])].emplace_back(f[2]);
    } else if (f[0] == "w" && f.size() == 5) {
      lx.index_.emplace(std::string(f[1]), static_cast<std::uint32_t>(lx.words_.size()));
      lx.words_.emplace_back(f[1]);
      raws.push_back({f[2], f[3], f[4]});
    } else {
      out.errors.push_back({{0, line.size(), line_no}, "malformed lexicon line"});
      if (out.errors.size() >= 20) return out;
    }
  }
  lx.entries_.resize(raws.size());
  auto ids = [&](std::string_view list, std::size_t ln, std::uint8_t* pos) {
    if (list == "-") return;
    for (auto x : split(list, ',')) {
      std::uint32_t v = 0;
      auto r = std::from_chars(x.data(), x.data() + x.size(), v);
      if (r.ec != std::errc() || r.ptr != x.data() + x.size()) {
        out.errors.push_back({{0, 0, ln}, "bad sense id '" + std::string(x) + "'"});
        return;
      }
      lx.pool_.push_back(v);
      if (pos) *pos |= static_cast<std::uint8_t>(1u << (v % 4));
    }
  };
  for (std::size_t k = 0; k < raws.size(); ++k) {
    auto& e = lx.entries_[k];
    e.senses = static_cast<std::uint32_t>(lx.pool_.size());
    ids(raws[k].senses, 0, &e.pos);
    e.hypers = static_cast<std::uint32_t>(lx.pool_.size());
    ids(raws[k].hypers, 0, nullptr);
    e.derived = static_cast<std::uint32_t>(lx.pool_.size());
    if (raws[k].derived != "-")
      for (auto w : split(raws[k].derived, ','))
        if (auto it = lx.index_.find(w); it != lx.index_.end()) lx.pool_.push_back(it->second);
    e.end = static_cast<std::uint32_t>(lx.pool_.size());
  }
  return out;
}

lexicon load_lexicon(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) report_io_error("cannot read lexicon '" + path + "' (run scripts/setup-lexicon.sh)");
  std::ostringstream ss;
  ss << in.rdbuf();
  auto p = parse_lexicon(ss.str());
  if (!p) report_input_error("lexicon '" + path + "': " + p.message());
  return std::move(p.value);
}

}  // namespace lang2ltl::nlp
