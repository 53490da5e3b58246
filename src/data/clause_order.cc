// SPDX-License-Identifier: MIT
#include "lang2ltl/data/clause_order.hh"

#include <algorithm>
#include <cctype>

#include "lang2ltl/data/lifted_dataset.hh"

namespace lang2ltl::data {

namespace {

bool is_mark(const std::string& t) {
  return t.size() == 1 && std::string_view(",.;:!?").find(t[0]) != std::string_view::npos;
}

bool is_placeholder(const std::string& t) {
  const auto letters = paper_letters();
  return std::find(letters.begin(), letters.end(), t) != letters.end();
}

// Longest first, so that "only after" is taken before "after".
const std::vector<std::vector<std::string>>& subordinators() {
  static const std::vector<std::vector<std::string>> list = {
      {"as", "soon", "as"}, {"as", "long", "as"}, {"only", "after"}, {"only", "if"},
      {"only", "when"},     {"every", "time"},    {"each", "time"},  {"any", "time"},
      {"whenever"},         {"once"},             {"if"},            {"when"},
      {"after"},            {"before"},           {"until"},         {"unless"},
      {"while"},            {"since"}};
  return list;
}

}  // namespace

std::vector<std::string> postpose_opening_clauses(std::span<const std::string> toks) {
  std::vector<std::string> out;
  bool moved = false;
  for (std::size_t begin = 0; begin < toks.size();) {
    std::size_t end = begin;  // the sentence is [begin, end); toks[end], if any, is its mark
    while (end < toks.size() && !(is_mark(toks[end]) && toks[end] != ",")) ++end;
    std::size_t lead = 0;  // the subordinator's length; 0: the sentence opens otherwise
    for (const auto& s : subordinators()) {
      if (begin + s.size() <= end && std::equal(s.begin(), s.end(), toks.begin() + begin)) {
        lead = s.size();
        break;
      }
    }
    std::size_t comma = end;  // the comma that ends the opening clause
    if (lead > 0) {
      for (std::size_t i = begin + lead + 1; i < end; ++i) {
        if (toks[i] != ",") continue;
        const bool list = i + 1 < end && (is_placeholder(toks[i + 1]) ||
                                          ((toks[i + 1] == "and" || toks[i + 1] == "or") &&
                                           i + 2 < end && is_placeholder(toks[i + 2])));
        if (!list) {
          comma = i;
          break;
        }
      }
    }
    std::size_t main = comma + 1;  // the main clause, without an opening "then"
    while (main < end && (is_mark(toks[main]) || toks[main] == "then")) ++main;
    // a main clause of several parts stays after its opening clause: "go to b next , and never
    // go to b otherwise whenever you reach a" would leave open what "whenever" governs
    const bool one_part = std::find(toks.begin() + static_cast<std::ptrdiff_t>(main),
                                    toks.begin() + static_cast<std::ptrdiff_t>(end),
                                    ",") == toks.begin() + static_cast<std::ptrdiff_t>(end);
    if (comma < end && main < end && one_part) {
      out.insert(out.end(), toks.begin() + static_cast<std::ptrdiff_t>(main),
                 toks.begin() + static_cast<std::ptrdiff_t>(end));
      out.insert(out.end(), toks.begin() + static_cast<std::ptrdiff_t>(begin),
                 toks.begin() + static_cast<std::ptrdiff_t>(comma));
      moved = true;
    } else {
      out.insert(out.end(), toks.begin() + static_cast<std::ptrdiff_t>(begin),
                 toks.begin() + static_cast<std::ptrdiff_t>(end));
    }
    if (end < toks.size()) out.push_back(toks[end]);
    begin = end + 1;
  }
  if (!moved) return {};
  return out;
}

std::string postposed_clauses(std::string_view punctuated) {
  std::vector<std::string> toks;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) toks.push_back(std::move(word));
    word.clear();
  };
  for (char ch : punctuated) {
    const auto u = static_cast<unsigned char>(ch);
    if (std::isalnum(u) || ch == '_' || ch == '\'' || u >= 0x80) {
      word += static_cast<char>(std::tolower(u));
    } else {
      flush();
      if (std::string_view(",.;:!?").find(ch) != std::string_view::npos) toks.emplace_back(1, ch);
    }
  }
  flush();
  std::string joined;
  for (const auto& t : postpose_opening_clauses(toks)) {
    if (is_mark(t)) continue;
    if (!joined.empty()) joined += ' ';
    joined += t;
  }
  return joined;
}

}  // namespace lang2ltl::data
