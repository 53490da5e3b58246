// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The project's error vocabulary (core stage): `diagnostic` and `parsed<T>` for user text that
/// may be wrong (formulas, maps, datasets), and `error` for failures a caller cannot recover
/// from locally. Library code never prints and never exits; apps map these to exit codes.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lang2ltl {

/// A half-open byte range [begin, end) in some input text, plus an optional line (1-based) for
/// multi-line inputs such as files. `line == 0` means the input is a single line.
struct text_span {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t line = 0;
};

/// One problem found in user input, located in the input.
struct diagnostic {
  text_span where;
  std::string message;
};

/// Renders "col N: message" (or "line L, col N: message"), 1-based columns.
std::string to_string(const diagnostic& d);

/// The result of reading user text: a value when `ok()`, otherwise located diagnostics.
template <class T>
struct parsed {
  T value{};
  std::vector<diagnostic> errors;

  bool ok() const noexcept { return errors.empty(); }
  explicit operator bool() const noexcept { return ok(); }

  /// All diagnostics joined with "; ".
  std::string message() const {
    std::string out;
    for (const auto& d : errors) {
      if (!out.empty()) out += "; ";
      out += to_string(d);
    }
    return out;
  }
};

/// Environment, resource and unusable-input failures. One type, with a kind, so catch sites
/// stay simple (apps: exit 2; server: 4xx/5xx by kind).
class error : public std::runtime_error {
 public:
  enum class kind { input, model, io, limit, internal };

  error(kind k, const std::string& what) : std::runtime_error(what), kind_(k) {}
  kind which() const noexcept { return kind_; }

 private:
  kind kind_;
};

/// Throws `error{kind::input, ...}`; out of line so throw sites stay cold.
[[noreturn]] void report_input_error(const std::string& what);
/// Throws `error{kind::io, ...}`.
[[noreturn]] void report_io_error(const std::string& what);
/// Throws `error{kind::limit, ...}`.
[[noreturn]] void report_limit_error(const std::string& what);

}  // namespace lang2ltl
