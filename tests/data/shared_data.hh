// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The data tests' access to ../shared: reading a file whole, and the human lifted CSV parsed
/// once per test binary.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lang2ltl/data/lifted_dataset.hh"

namespace lang2ltl::data::test {

inline const std::string k_lifted = std::string(L2L_SHARED_DIR) + "/data/lang2ltl_lifted/";

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// symbolic_batch12_noperm.csv, parsed once.
inline const std::vector<lifted_example>& csv_rows() {
  static const std::vector<lifted_example> rows = [] {
    auto p = parse_lifted_csv(slurp(k_lifted + "symbolic_batch12_noperm.csv"));
    EXPECT_TRUE(p.ok()) << p.message();
    return p.value;
  }();
  return rows;
}

}  // namespace lang2ltl::data::test
