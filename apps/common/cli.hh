// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// What every subcommand shares: exit codes, the exception-to-exit-code wrapper, and small
/// helpers to read files and formulas given on the command line.

#include <functional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "lang2ltl/nlp/decode.hh"

namespace lang2ltl::apps {

/// Exit codes of every subcommand (documented in each --help).
enum exit_code : int {
  exit_ok = 0,        ///< success, or "yes"
  exit_negative = 1,  ///< a negative answer: not equivalent, no plan, nothing matched
  exit_error = 2,     ///< bad input or any other error; a one-line message on stderr
};

/// The text appended to every subcommand's --help.
inline constexpr std::string_view exit_codes_help =
    "Exit status: 0 success (or yes), 1 negative answer (not equivalent, no plan), 2 error.";

/// A user-facing failure: prints "lang2ltl: MESSAGE" and exits 2.
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs `body`, mapping every exception to a one-line message on stderr and exit code 2.
int protected_run(const std::function<int()>& body);

/// Reads a whole file (or standard input for "-"); throws usage_error naming the file.
std::string read_file_or_stdin(const std::string& path);

/// Where the project's source tree is (for shipped models and examples); overridable with
/// the LANG2LTL_HOME environment variable.
std::string project_home();

/// Adds the lifted translator's reading options to `app`, each writing its field of `decode`:
/// `--beam` (when `with_beam`), `--clause-margin`, `--likeliest program|language`,
/// `--channel-weight` and `--pattern-backoff on|off`.
void add_reading_options(CLI::App* app, nlp::decode_options& decode, bool with_beam = true);

/// Each subcommand registers itself on the root app and sets `run` to its body.
struct command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

}  // namespace lang2ltl::apps
