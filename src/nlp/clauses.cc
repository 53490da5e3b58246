// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/clauses.hh"

#include <algorithm>
#include <cstddef>
#include <string>

#include "lang2ltl/nlp/tokenizer.hh"

namespace lang2ltl::nlp {

namespace {

struct word {
  std::size_t begin = 0, end = 0;  // byte offsets into the command
  std::string text;                // lower case; a punctuation word is the one character
  bool punct() const { return text == "," || text == ";" || text == "."; }
};

bool is_word_char(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '\'' || c >= 0x80;
}

std::vector<word> words_of(std::string_view s) {
  std::vector<word> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (is_word_char(c)) {
      word w{i, i, {}};
      while (i < s.size() && is_word_char(static_cast<unsigned char>(s[i]))) {
        char l = s[i];
        if (l >= 'A' && l <= 'Z') l = static_cast<char>(l - 'A' + 'a');
        w.text.push_back(l);
        ++i;
      }
      w.end = i;
      out.push_back(std::move(w));
    } else {
      if (c == ',' || c == ';' || c == '.') out.push_back({i, i + 1, std::string(1, s[i])});
      ++i;
    }
  }
  return out;
}

bool one_of(const std::string& w, std::initializer_list<std::string_view> set) {
  return std::find(set.begin(), set.end(), w) != set.end();
}

// Connectives that mark a clause boundary on their own, without punctuation before them: how
// many words of one start at `i`, 0 if none.
std::size_t strong_connective_at(const std::vector<word>& ws, std::size_t i) {
  if (i >= ws.size()) return 0;
  if (one_of(ws[i].text, {"additionally", "moreover", "furthermore"})) return 1;
  if (ws[i].text == "in" && i + 1 < ws.size() && ws[i + 1].text == "addition" &&
      !(i + 2 < ws.size() && ws[i + 2].text == "to"))
    return 2;
  return 0;
}

// Words that join two clauses ("and", "in addition"): how many start at `i`, 0 if none.
std::size_t connective_at(const std::vector<word>& ws, std::size_t i) {
  if (auto n = strong_connective_at(ws, i); n > 0) return n;
  return i < ws.size() && one_of(ws[i].text, {"and", "but", "also", "plus", "besides"}) ? 1 : 0;
}

// A run of connectives (and commas between them).
struct connective_run {
  std::size_t next = 0;  // the first word after it
  bool any = false;      // it holds a connective
  bool strong = false;   // it holds a strong one
};

connective_run skip_connectives(const std::vector<word>& ws, std::size_t i) {
  connective_run run;
  while (i < ws.size()) {
    if (auto n = connective_at(ws, i); n > 0) {
      run.strong = run.strong || strong_connective_at(ws, i) > 0;
      i += n;
      run.any = true;
    } else if (run.any && ws[i].text == ",") {
      ++i;
    } else {
      break;
    }
  }
  run.next = i;
  return run;
}

bool continues_a_sequence(const std::string& w) {
  return one_of(w, {"then", "finally", "after", "afterwards", "afterward", "later", "next",
                    "eventually", "followed", "following", "subsequently", "thereafter",
                    "before"});
}

bool has_word(const std::vector<word>& ws, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to; ++i)
    if (!ws[i].punct()) return true;
  return false;
}

}  // namespace

std::vector<clause_split> clause_splits(std::string_view command) {
  const auto ws = words_of(command);
  std::vector<clause_split> out;
  // A boundary: the left part is ws[0, left_end), the connective run starts at `run`.
  auto add = [&](std::size_t left_end, std::size_t run, bool needs_connective) {
    const auto connectives = skip_connectives(ws, run);
    const auto first = connectives.next;
    if (needs_connective && !connectives.any) return;
    if (first >= ws.size() || ws[first].punct() || continues_a_sequence(ws[first].text)) return;
    if (!has_word(ws, 0, left_end) || !has_word(ws, first, ws.size())) return;
    std::size_t last = left_end;  // the left part ends at its last word
    while (last > 0 && ws[last - 1].punct()) --last;
    clause_split s{command.substr(0, ws[last - 1].end), command.substr(ws[first].begin),
                   connectives.strong};
    const auto seen = std::find_if(out.begin(), out.end(), [&](const clause_split& o) {
      return o.left == s.left && o.right == s.right;
    });
    if (seen == out.end())
      out.push_back(s);
    else
      seen->strong = seen->strong || s.strong;
  };
  for (std::size_t i = 0; i < ws.size(); ++i) {
    if (ws[i].text == ";" || ws[i].text == ".") {
      add(i, i + 1, false);
    } else if (ws[i].text == ",") {
      add(i, i + 1, true);
    } else if (strong_connective_at(ws, i) > 0) {
      // "and in addition": the left part ends before the connectives that lead into this one
      std::size_t start = i;
      while (start > 0 && one_of(ws[start - 1].text, {"and", "but"})) --start;
      if (start > 0 && ws[start - 1].punct()) continue;  // the punctuation's boundary
      add(start, start, true);
    }
  }
  return out;
}

std::vector<std::string_view> split_clauses(std::string_view command, clause_boundaries which) {
  // [begin, end) byte ranges of the parts
  std::vector<std::pair<std::size_t, std::size_t>> parts;
  std::size_t begin = 0;
  for (const auto& s : clause_splits(command)) {
    if (which == clause_boundaries::strong && !s.strong) continue;
    const auto end = static_cast<std::size_t>(s.left.data() + s.left.size() - command.data());
    if (end <= begin) continue;
    parts.emplace_back(begin, end);
    begin = static_cast<std::size_t>(s.right.data() - command.data());
  }
  parts.emplace_back(begin, command.size());
  const auto names_a_place = [&](std::pair<std::size_t, std::size_t> r) {
    return !tokenize_lifted(command.substr(r.first, r.second - r.first)).letters.empty();
  };
  std::vector<std::pair<std::size_t, std::size_t>> joined;
  for (const auto& r : parts) {
    if (!joined.empty() && (!names_a_place(r) || !names_a_place(joined.back())))
      joined.back().second = r.second;
    else
      joined.push_back(r);
  }
  std::vector<std::string_view> out;
  for (const auto& r : joined) out.push_back(command.substr(r.first, r.second - r.first));
  return out;
}

}  // namespace lang2ltl::nlp
