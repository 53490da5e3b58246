// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/tokenizer.hh"

#include <array>
#include <stdexcept>
#include <utility>

namespace lang2ltl::nlp {

namespace {

constexpr std::string_view letters_ = "abcdhjklnopqrsyz";

struct number_word {
  std::string_view word;
  int value;
};

constexpr std::array<number_word, 30> number_words_{{
    {"zero", 0},      {"one", 1},        {"two", 2},        {"three", 3},     {"four", 4},
    {"five", 5},      {"six", 6},        {"seven", 7},      {"eight", 8},     {"nine", 9},
    {"ten", 10},      {"eleven", 11},    {"twelve", 12},    {"thirteen", 13}, {"fourteen", 14},
    {"fifteen", 15},  {"sixteen", 16},   {"seventeen", 17}, {"eighteen", 18}, {"nineteen", 19},
    {"twenty", 20},   {"thirty", 30},    {"forty", 40},     {"fifty", 50},    {"sixty", 60},
    {"seventy", 70},  {"eighty", 80},    {"ninety", 90},    {"hundred", 100}, {"dozen", 12},
}};

bool is_alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'); }

// Lower-cased ASCII words; every other byte separates words. Apostrophes are dropped inside
// words after contractions are expanded ("don't" -> "do not").
std::vector<std::string> split_words(std::string_view text) {
  std::string low;
  low.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    // U+2018 / U+2019 (typographic apostrophes) -> '
    if (static_cast<unsigned char>(c) == 0xE2 && i + 2 < text.size() &&
        static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        (static_cast<unsigned char>(text[i + 2]) == 0x98 ||
         static_cast<unsigned char>(text[i + 2]) == 0x99)) {
      c = '\'';
      i += 2;
    }
    low.push_back(c);
  }
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (cur.empty()) return;
    while (!cur.empty() && cur.back() == '\'') cur.pop_back();
    if (cur.size() > 3 && cur.ends_with("n't")) {
      std::string stem = cur.substr(0, cur.size() - 3);
      if (stem == "ca") stem = "can";
      if (stem == "wo") stem = "will";
      if (stem == "sha") stem = "shall";
      out.push_back(stem);
      out.emplace_back("not");
    } else if (cur == "cannot") {
      out.emplace_back("can");
      out.emplace_back("not");
    } else if (auto pos = cur.rfind('\''); pos != std::string::npos) {
      std::string stem = cur.substr(0, pos);
      std::string tail = cur.substr(pos + 1);
      std::string clean;
      for (char c : stem)
        if (c != '\'') clean.push_back(c);
      if (!clean.empty()) out.push_back(clean);
      if (tail == "ll") out.emplace_back("will");
      else if (tail == "re") out.emplace_back("are");
      else if (tail == "ve") out.emplace_back("have");
      else if (tail == "m") out.emplace_back("am");
      else if (tail != "s" && tail != "d" && !tail.empty()) out.push_back(tail);
    } else {
      out.push_back(cur);
    }
    cur.clear();
  };
  auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  for (char c : low) {
    if (is_alnum(c)) {
      if (!cur.empty() && cur.back() != '\'' && is_digit(cur.back()) != is_digit(c)) flush();
      cur.push_back(c);
    } else if (c == '\'' && !cur.empty()) {
      cur.push_back(c);
    } else {
      flush();
    }
  }
  flush();
  return out;
}

}  // namespace

std::string_view placeholder_letters() noexcept { return letters_; }

bool is_placeholder(std::string_view word) noexcept {
  return word.size() == 1 && letters_.find(word[0]) != std::string_view::npos;
}

int number_value(std::string_view word) noexcept {
  if (word.empty()) return -1;
  bool digits = true;
  for (char c : word) digits = digits && c >= '0' && c <= '9';
  if (digits) {
    if (word.size() > 6) return -1;
    int v = 0;
    for (char c : word) v = v * 10 + (c - '0');
    return v;
  }
  for (const auto& nw : number_words_)
    if (nw.word == word) return nw.value;
  return -1;
}

tokenized_command tokenize_lifted(std::string_view command) {
  tokenized_command out;
  for (auto& w : split_words(command)) {
    if (is_placeholder(w)) {
      int slot = -1;
      for (std::size_t i = 0; i < out.letters.size(); ++i)
        if (out.letters[i] == w) slot = static_cast<int>(i);
      if (slot < 0 && out.letters.size() < static_cast<std::size_t>(max_slots)) {
        slot = static_cast<int>(out.letters.size());
        out.letters.push_back(w);
      }
      out.tokens.push_back(slot < 0 ? std::string("<unk>") : "@" + std::to_string(slot));
      continue;
    }
    int value = number_value(w);
    bool times_follows = false;
    if (value < 0 && (w == "twice" || w == "thrice")) {
      value = w == "twice" ? 2 : 3;
      times_follows = true;
    }
    if (value >= 0) {
      if (out.counts.size() < static_cast<std::size_t>(max_counts)) {
        out.counts.push_back(value);
        out.tokens.push_back("#" + std::to_string(out.counts.size()));
      } else {
        out.tokens.emplace_back("<unk>");
      }
      if (times_follows) out.tokens.emplace_back("times");
      continue;
    }
    out.tokens.push_back(std::move(w));
  }
  return out;
}

vocabulary::vocabulary() : vocabulary(std::vector<std::string>{"<pad>", "<unk>"}) {}

vocabulary::vocabulary(std::vector<std::string> tokens) {
  if (tokens.size() < 2 || tokens[0] != "<pad>" || tokens[1] != "<unk>")
    throw std::invalid_argument("vocabulary: the first tokens must be <pad> and <unk>");
  for (auto& t : tokens) add(t);
}

std::int32_t vocabulary::add(std::string_view token) {
  auto it = ids_.find(std::string(token));
  if (it != ids_.end()) return it->second;
  auto id = static_cast<std::int32_t>(tokens_.size());
  tokens_.emplace_back(token);
  ids_.emplace(std::string(token), id);
  return id;
}

std::int32_t vocabulary::exact_id(std::string_view token) const {
  auto it = ids_.find(std::string(token));
  return it == ids_.end() ? -1 : it->second;
}

std::int32_t vocabulary::id(std::string_view token) const {
  if (auto e = exact_id(token); e >= 0) return e;
  static constexpr std::array<std::string_view, 6> suffixes{"ing", "ed", "es", "s", "ly", "er"};
  for (auto suf : suffixes) {
    if (token.size() > suf.size() + 2 && token.ends_with(suf)) {
      auto stem = token.substr(0, token.size() - suf.size());
      if (auto e = exact_id(stem); e >= 0) return e;
      std::string with_e = std::string(stem) + "e";  // "leaving" -> "leave"
      if (auto e = exact_id(with_e); e >= 0) return e;
    }
  }
  return unk_id;
}

}  // namespace lang2ltl::nlp
