// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Helpers of the ltl tests: the L2L_TEST_SCALE factor, a small CSV/TSV reader and a gzip
/// line reader (zlib) for the shared dataset files. Test-only code.

#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lang2ltl::ltl::test {

/// Iteration count scaled by L2L_TEST_SCALE (default 1.0), at least 1.
inline std::size_t scaled(std::size_t n) {
  double scale = 1.0;
  if (const char* s = std::getenv("L2L_TEST_SCALE"))
    scale = std::atof(s);
  if (!(scale > 0))
    scale = 1.0;
  const auto k = static_cast<std::size_t>(static_cast<double>(n) * scale);
  return k == 0 ? 1 : k;
}

/// Splits RFC 4180-style records (quoted fields, doubled quotes, embedded separators).
inline std::vector<std::vector<std::string>> parse_records(const std::string& text, char sep) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field.push_back('"');
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field.push_back(c);
      }
      continue;
    }
    if (c == '"' && field.empty()) {
      quoted = true;
      any = true;
    } else if (c == sep) {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
        ++i;
      if (any || !field.empty()) {
        row.push_back(field);
        rows.push_back(row);
      }
      row.clear();
      field.clear();
      any = false;
    } else {
      field.push_back(c);
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string read_gz(const std::string& path) {
  gzFile g = gzopen(path.c_str(), "rb");
  if (g == nullptr)
    throw std::runtime_error("cannot open " + path);
  std::string out;
  char buf[1 << 16];
  int n;
  while ((n = gzread(g, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(g);
  if (n < 0)
    throw std::runtime_error("gzip error in " + path);
  return out;
}

/// The values of one named column (header row first).
inline std::vector<std::string> column(const std::vector<std::vector<std::string>>& rows,
                                       const std::string& name) {
  if (rows.empty())
    throw std::runtime_error("no rows");
  std::size_t k = 0;
  while (k < rows[0].size() && rows[0][k] != name) ++k;
  if (k == rows[0].size())
    throw std::runtime_error("no column " + name);
  std::vector<std::string> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (k >= rows[i].size())
      throw std::runtime_error("short row " + std::to_string(i));
    out.push_back(rows[i][k]);
  }
  return out;
}

inline std::string shared_dir() {
  return L2L_SHARED_DIR;
}

}  // namespace lang2ltl::ltl::test
