// SPDX-License-Identifier: MIT
#include "lang2ltl/core/error.hh"

namespace lang2ltl {

std::string to_string(const diagnostic& d) {
  std::string out;
  if (d.where.line > 0) out += "line " + std::to_string(d.where.line) + ", ";
  out += "col " + std::to_string(d.where.begin + 1) + ": " + d.message;
  return out;
}

void report_input_error(const std::string& what) { throw error(error::kind::input, what); }
void report_io_error(const std::string& what) { throw error(error::kind::io, what); }
void report_limit_error(const std::string& what) { throw error(error::kind::limit, what); }

}  // namespace lang2ltl
