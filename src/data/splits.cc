// SPDX-License-Identifier: MIT
#include "lang2ltl/data/splits.hh"

#include <charconv>
#include <map>
#include <stdexcept>
#include <algorithm>

#include <zlib.h>

namespace lang2ltl::data {

std::string gunzip(std::string_view gz) {
  std::string out;
  if (gz.empty()) report_input_error("gzip: empty input");
  z_stream zs{};
  // 15 + 32: zlib or gzip header, detected automatically.
  if (inflateInit2(&zs, 15 + 32) != Z_OK) report_input_error("gzip: cannot initialise zlib");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(gz.data()));
  zs.avail_in = static_cast<uInt>(gz.size());
  char buf[1 << 16];
  int rc = Z_OK;
  while (true) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof buf;
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      const std::string msg = zs.msg ? zs.msg : "corrupt data";
      inflateEnd(&zs);
      report_input_error("gzip: " + msg);
    }
    out.append(buf, sizeof buf - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      // Another gzip member follows.
      if (inflateReset(&zs) != Z_OK) {
        inflateEnd(&zs);
        report_input_error("gzip: cannot read the next member");
      }
      continue;
    }
    if (zs.avail_in == 0 && zs.avail_out != 0) {
      inflateEnd(&zs);
      report_input_error("gzip: truncated data");
    }
  }
  inflateEnd(&zs);
  return out;
}

namespace {

constexpr std::string_view k_columns[] = {"pattern_type", "nprops",        "prop_perm",
                                          "utterance",    "ltl",           "t5_tcd_output",
                                          "t5_tcd_correct", "csv_row"};

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    if (tab == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, tab - start));
    start = tab + 1;
  }
}

bool to_int(std::string_view s, int& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc{} && p == s.data() + s.size() && !s.empty();
}

}  // namespace

parsed<std::vector<split_row>> parse_split_tsv(std::string_view text) {
  parsed<std::vector<split_row>> result;
  std::size_t pos = 0, line_no = 0;
  bool header_seen = false;
  int col[8];
  std::size_t ncols = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    const std::size_t line_begin = pos;
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const auto fields = split_tabs(line);
    const text_span at{line_begin, line_begin + line.size(), line_no};
    if (!header_seen) {
      header_seen = true;
      ncols = fields.size();
      for (std::size_t k = 0; k < 8; ++k) {
        col[k] = -1;
        for (std::size_t c = 0; c < fields.size(); ++c) {
          if (fields[c] == k_columns[k]) col[k] = static_cast<int>(c);
        }
        if (col[k] < 0) {
          result.errors.push_back({at, "header lacks the column " + std::string(k_columns[k])});
        }
      }
      if (!result.ok()) return result;
      continue;
    }
    if (fields.size() != ncols) {
      result.errors.push_back({at, "expected " + std::to_string(ncols) + " tab-separated fields, found " +
                                       std::to_string(fields.size())});
      continue;
    }
    split_row r;
    r.pattern_type = fields[col[0]];
    r.prop_perm = fields[col[2]];
    r.utterance = fields[col[3]];
    r.ltl = fields[col[4]];
    r.t5_tcd_output = fields[col[5]];
    if (!to_int(fields[col[1]], r.nprops) || r.nprops < 0) {
      result.errors.push_back({at, "nprops is not a count: " + std::string(fields[col[1]])});
      continue;
    }
    if (!to_int(fields[col[7]], r.csv_row) || r.csv_row < 0) {
      result.errors.push_back({at, "csv_row is not a row number: " + std::string(fields[col[7]])});
      continue;
    }
    const auto correct = fields[col[6]];
    if (correct == "True" || correct == "true" || correct == "1") {
      r.t5_tcd_correct = true;
    } else if (correct == "False" || correct == "false" || correct == "0") {
      r.t5_tcd_correct = false;
    } else {
      result.errors.push_back({at, "t5_tcd_correct is not True/False: " + std::string(correct)});
      continue;
    }
    result.value.push_back(std::move(r));
  }
  if (!header_seen) result.errors.push_back({{0, 0, 1}, "empty TSV: expected a header line"});
  return result;
}

std::vector<std::string> split_names() {
  std::vector<std::string> out;
  for (const char* s : {"0", "1", "2", "42", "111"}) out.push_back(std::string("utt_0.2_") + s);
  for (int f = 0; f < 5; ++f) out.push_back("ltl_formula_9_42_fold" + std::to_string(f));
  for (int f = 0; f < 5; ++f) out.push_back("ltl_type_3_42_fold" + std::to_string(f));
  return out;
}

holdout holdout_of(std::string_view name) {
  if (name.starts_with("utt_")) return holdout::utterance;
  if (name.starts_with("ltl_formula_")) return holdout::formula;
  if (name.starts_with("ltl_type_")) return holdout::type;
  throw std::invalid_argument("unknown split name: " + std::string(name));
}

std::string_view to_string(holdout h) noexcept {
  switch (h) {
    case holdout::utterance: return "utterance";
    case holdout::formula: return "formula";
    case holdout::type: return "type";
  }
  return "?";
}

std::vector<lifted_example> training_rows(std::span<const lifted_example> csv_rows,
                                          std::span<const split_row> test_rows,
                                          duplicates dups) {
  // Rows with the same utterance (token-normalised) and formula form one group.
  auto key = [](const lifted_example& e) {
    return substitute_tokens(e.utterance, {}) + '\t' + substitute_tokens(e.ltl, {});
  };
  std::map<std::string, std::vector<std::size_t>> groups;
  std::map<int, std::size_t> index_of_row;
  for (std::size_t i = 0; i < csv_rows.size(); ++i) {
    groups[key(csv_rows[i])].push_back(i);
    index_of_row[csv_rows[i].csv_row] = i;
  }
  std::map<int, std::size_t> named;  // csv_row -> test rows naming it
  for (const auto& r : test_rows) ++named[r.csv_row];
  std::vector<bool> removed(csv_rows.size(), false);
  std::map<std::string, std::size_t> copies_in_test;  // group key -> copies held by the test set
  for (const auto& [row, count] : named) {
    auto it = index_of_row.find(row);
    if (it == index_of_row.end()) continue;
    const auto& e = csv_rows[it->second];
    const std::set<std::string> distinct(e.props.begin(), e.props.end());
    const std::size_t per_copy =
        std::max<std::size_t>(1, letter_permutations(static_cast<int>(distinct.size())).size());
    removed[it->second] = true;
    copies_in_test[key(e)] += (count + per_copy - 1) / per_copy;
  }
  for (const auto& [k, copies] : copies_in_test) {
    const auto& members = groups[k];
    std::size_t have = 0;
    for (std::size_t i : members) have += removed[i] ? 1 : 0;
    for (std::size_t i : members) {
      if (dups == duplicates::drop_all || have < copies) {
        if (!removed[i]) {
          removed[i] = true;
          ++have;
        }
      }
    }
  }
  std::vector<lifted_example> out;
  for (std::size_t i = 0; i < csv_rows.size(); ++i) {
    if (!removed[i]) out.push_back(csv_rows[i]);
  }
  return out;
}

std::vector<lifted_example> training_set(std::span<const lifted_example> csv_rows,
                                         std::span<const split_row> test_rows, duplicates dups) {
  const auto rows = training_rows(csv_rows, test_rows, dups);
  return expand_permutations(rows);
}

bool held_out::excludes(std::string_view pattern_type, int n) const {
  const std::string t(pattern_type);
  return pattern_types.contains(t) || pattern_n.contains({t, n});
}

held_out held_out_by(std::span<const lifted_example> csv_rows,
                     std::span<const split_row> test_rows) {
  std::set<std::pair<std::string, int>> all_pairs, kept_pairs;
  std::set<std::string> all_types, kept_types;
  for (const auto& e : csv_rows) {
    all_pairs.insert({e.pattern_type, num_props(e)});
    all_types.insert(e.pattern_type);
  }
  for (const auto& e : training_rows(csv_rows, test_rows)) {
    kept_pairs.insert({e.pattern_type, num_props(e)});
    kept_types.insert(e.pattern_type);
  }
  held_out h;
  for (const auto& p : all_pairs) {
    if (!kept_pairs.contains(p)) h.pattern_n.insert(p);
  }
  for (const auto& t : all_types) {
    if (!kept_types.contains(t)) h.pattern_types.insert(t);
  }
  return h;
}

namespace {

// letter i of a b c d h -> prop_perm[i]
std::map<std::string, std::string, std::less<>> permutation_of(const split_row& row) {
  std::map<std::string, std::string, std::less<>> subst;
  const auto letters = paper_letters();
  std::size_t i = 0, start = 0;
  const std::string_view perm = row.prop_perm;
  while (start < perm.size() && i < letters.size()) {
    while (start < perm.size() && perm[start] == ' ') ++start;
    if (start >= perm.size()) break;
    std::size_t end = perm.find(' ', start);
    if (end == std::string_view::npos) end = perm.size();
    subst.emplace(std::string(letters[i]), std::string(perm.substr(start, end - start)));
    ++i;
    start = end;
  }
  return subst;
}

bool is_word_byte(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         c == '\'' || (static_cast<unsigned char>(c) & 0x80) != 0;
}

}  // namespace

std::string permuted_formula(const lifted_example& csv_row, const split_row& row) {
  return substitute_tokens(csv_row.ltl, permutation_of(row));
}

std::string permuted_utterance(const lifted_example& csv_row, const split_row& row) {
  const auto subst = permutation_of(row);
  const std::string_view text = csv_row.utterance;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (!is_word_byte(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && is_word_byte(text[j])) ++j;
    const auto word = text.substr(i, j - i);
    const auto it = subst.find(word);
    out += it == subst.end() ? word : std::string_view(it->second);
    i = j;
  }
  return out;
}

}  // namespace lang2ltl::data
