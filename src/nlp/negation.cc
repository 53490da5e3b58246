// SPDX-License-Identifier: MIT
// Words of negation and avoidance in a command: a fixed list of words and of stems.
#include "lang2ltl/nlp/negation.hh"

#include <array>
#include <cctype>
#include <string>

namespace lang2ltl::nlp {
namespace {

// Whole words ("t": "don't", "can't" and "mustn't" end in a word of their own).
constexpr std::array<std::string_view, 22> k_words = {
    "not",     "never",  "no",     "nor", "neither", "none",  "nowhere", "nothing",
    "without", "cannot", "away",   "out", "off",     "clear", "except",  "but",
    "other",   "bar",    "barred", "ban", "unless",  "t"};
// Beginnings of words ("avoid" covers avoids, avoiding, avoidance).
constexpr std::array<std::string_view, 18> k_stems = {
    "avoid",   "forbid",  "forbad",  "prohibit", "banned",   "restrict",
    "illegal", "skip",    "bypass",  "evad",     "shun",     "dodg",
    "exclud",  "refrain", "abstain", "steer",    "disallow", "prevent"};

}  // namespace

bool says_negation(std::string_view command) {
  std::string word;
  auto is_cue = [](const std::string& w) {
    for (auto x : k_words)
      if (w == x)
        return true;
    for (auto s : k_stems)
      if (w.starts_with(s))
        return true;
    return false;
  };
  for (std::size_t i = 0; i <= command.size(); ++i) {
    const unsigned char c = i < command.size() ? static_cast<unsigned char>(command[i]) : ' ';
    if (std::isalnum(c)) {
      word += static_cast<char>(std::tolower(c));
      continue;
    }
    if (!word.empty() && is_cue(word))
      return true;
    word.clear();
  }
  return false;
}

}  // namespace lang2ltl::nlp
