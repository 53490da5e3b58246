// SPDX-License-Identifier: MIT
#include "lang2ltl/data/lifted_dataset.hh"

#include <algorithm>
#include <array>
#include <cctype>
#include <numeric>
#include <set>

namespace lang2ltl::data {

namespace {

constexpr std::array<std::string_view, 5> k_letters{"a", "b", "c", "d", "h"};

/// One CSV record: its fields and the line it starts on.
struct csv_record {
  std::vector<std::string> fields;
  std::size_t line = 0;
  std::size_t offset = 0;
};

/// RFC-4180 reader; appends diagnostics for unterminated quotes and stray quote characters.
std::vector<csv_record> read_csv(std::string_view text, std::vector<diagnostic>& errors) {
  std::vector<csv_record> out;
  std::size_t i = 0, line = 1, line_start = 0;
  const std::size_t n = text.size();
  auto col = [&](std::size_t at) { return at - line_start; };
  while (i < n) {
    csv_record rec;
    rec.line = line;
    rec.offset = 0;
    std::string field;
    bool done = false;
    while (!done) {
      field.clear();
      if (i < n && text[i] == '"') {
        const std::size_t qline = line, qbegin = col(i);
        ++i;
        bool closed = false;
        while (i < n) {
          if (text[i] == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              field += '"';
              i += 2;
              continue;
            }
            ++i;
            closed = true;
            break;
          }
          if (text[i] == '\n') {
            ++line;
            line_start = i + 1;
          }
          field += text[i++];
        }
        if (!closed) {
          errors.push_back({{qbegin, qbegin + 1, qline}, "unterminated quoted field"});
          i = n;
        } else if (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          errors.push_back({{col(i), col(i) + 1, line}, "unexpected character after a quoted field"});
          while (i < n && text[i] != ',' && text[i] != '\n') ++i;
        }
      } else {
        while (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          if (text[i] == '"') {
            errors.push_back({{col(i), col(i) + 1, line}, "quote character inside an unquoted field"});
          }
          field += text[i++];
        }
      }
      rec.fields.push_back(field);
      if (i < n && text[i] == ',') {
        ++i;
        continue;
      }
      if (i < n && text[i] == '\r') ++i;
      if (i < n && text[i] == '\n') {
        ++i;
        ++line;
        line_start = i;
      }
      done = true;
    }
    // Skip blank lines (a single empty field).
    if (rec.fields.size() == 1 && rec.fields[0].empty()) continue;
    out.push_back(std::move(rec));
  }
  return out;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::span<const std::string_view> paper_letters() noexcept { return k_letters; }

bool is_restricted_avoidance(std::string_view pattern_type) noexcept {
  return pattern_type == "upper_restricted_avoidance" ||
         pattern_type == "lower_restricted_avoidance" ||
         pattern_type == "exact_restricted_avoidance";
}

bool parse_python_string_list(std::string_view s, std::vector<std::string>& out) {
  out.clear();
  std::size_t i = 0;
  auto skip = [&] {
    while (i < s.size() && is_space(s[i])) ++i;
  };
  skip();
  if (i >= s.size() || s[i] != '[') return false;
  ++i;
  skip();
  if (i < s.size() && s[i] == ']') {
    ++i;
    skip();
    return i == s.size();
  }
  while (true) {
    skip();
    if (i >= s.size() || (s[i] != '\'' && s[i] != '"')) return false;
    const char q = s[i++];
    std::string item;
    while (i < s.size() && s[i] != q) {
      if (s[i] == '\\' && i + 1 < s.size()) ++i;
      item += s[i++];
    }
    if (i >= s.size()) return false;
    ++i;
    out.push_back(std::move(item));
    skip();
    if (i < s.size() && s[i] == ',') {
      ++i;
      continue;
    }
    if (i < s.size() && s[i] == ']') {
      ++i;
      skip();
      return i == s.size();
    }
    return false;
  }
}

parsed<std::vector<lifted_example>> parse_lifted_csv(std::string_view csv_text) {
  parsed<std::vector<lifted_example>> result;
  auto records = read_csv(csv_text, result.errors);
  if (records.empty()) {
    result.errors.push_back({{0, 0, 1}, "empty CSV: expected a header line"});
    return result;
  }
  const auto& header = records.front().fields;
  int col_type = -1, col_props = -1, col_utt = -1, col_ltl = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "pattern_type") col_type = static_cast<int>(c);
    if (header[c] == "props") col_props = static_cast<int>(c);
    if (header[c] == "utterance") col_utt = static_cast<int>(c);
    if (header[c] == "ltl_formula" || header[c] == "ltl") col_ltl = static_cast<int>(c);
  }
  if (col_type < 0 || col_props < 0 || col_utt < 0 || col_ltl < 0) {
    result.errors.push_back(
        {{0, 0, 1}, "header must name the columns pattern_type, props, utterance, ltl_formula"});
    return result;
  }
  for (std::size_t r = 1; r < records.size(); ++r) {
    const auto& rec = records[r];
    const text_span at{rec.offset, rec.offset, rec.line};
    if (rec.fields.size() != header.size()) {
      result.errors.push_back({at, "expected " + std::to_string(header.size()) +
                                       " fields, found " + std::to_string(rec.fields.size())});
      continue;
    }
    lifted_example e;
    e.pattern_type = rec.fields[col_type];
    e.utterance = rec.fields[col_utt];
    e.ltl = rec.fields[col_ltl];
    e.csv_row = static_cast<int>(r - 1);
    if (!parse_python_string_list(rec.fields[col_props], e.props)) {
      result.errors.push_back({at, "props is not a list of quoted strings: " +
                                       rec.fields[col_props]});
      continue;
    }
    if (e.pattern_type.empty()) result.errors.push_back({at, "empty pattern_type"});
    if (e.ltl.empty()) result.errors.push_back({at, "empty ltl_formula"});
    result.value.push_back(std::move(e));
  }
  return result;
}

std::string substitute_tokens(std::string_view text,
                              const std::map<std::string, std::string, std::less<>>& subst) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j])) ++j;
    const std::string_view tok = text.substr(i, j - i);
    if (!out.empty()) out += ' ';
    if (auto it = subst.find(tok); it != subst.end()) {
      out += it->second;
    } else {
      out += tok;
    }
    i = j;
  }
  return out;
}

std::vector<std::vector<std::string>> letter_permutations(int k) {
  std::vector<std::vector<std::string>> out;
  if (k < 0 || k > static_cast<int>(k_letters.size())) return out;
  // k-permutations of the 5 letters in lexicographic order of index tuples.
  std::vector<int> idx(static_cast<std::size_t>(k));
  std::vector<bool> used(k_letters.size(), false);
  auto rec = [&](auto&& self, int pos) -> void {
    if (pos == k) {
      std::vector<std::string> p;
      for (int x : idx) p.emplace_back(k_letters[static_cast<std::size_t>(x)]);
      out.push_back(std::move(p));
      return;
    }
    for (int x = 0; x < static_cast<int>(k_letters.size()); ++x) {
      if (used[static_cast<std::size_t>(x)]) continue;
      used[static_cast<std::size_t>(x)] = true;
      idx[static_cast<std::size_t>(pos)] = x;
      self(self, pos + 1);
      used[static_cast<std::size_t>(x)] = false;
    }
  };
  rec(rec, 0);
  return out;
}

std::vector<lifted_example> expand_permutations(std::span<const lifted_example> rows) {
  std::vector<lifted_example> out;
  for (const auto& row : rows) {
    std::set<std::string> distinct(row.props.begin(), row.props.end());
    const int k = static_cast<int>(distinct.size());
    // The letters the row uses are the first k of a b c d h; map the i-th one.
    for (const auto& perm : letter_permutations(k)) {
      std::map<std::string, std::string, std::less<>> subst;
      for (int i = 0; i < k; ++i) {
        subst.emplace(std::string(k_letters[static_cast<std::size_t>(i)]),
                      perm[static_cast<std::size_t>(i)]);
      }
      lifted_example e;
      e.pattern_type = row.pattern_type;
      e.csv_row = row.csv_row;
      e.utterance = substitute_tokens(row.utterance, subst);
      e.ltl = substitute_tokens(row.ltl, subst);
      e.props.reserve(row.props.size());
      for (const auto& p : row.props) {
        auto it = subst.find(p);
        e.props.push_back(it != subst.end() ? it->second : p);
      }
      out.push_back(std::move(e));
    }
  }
  return out;
}

}  // namespace lang2ltl::data
