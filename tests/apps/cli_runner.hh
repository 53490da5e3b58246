// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The CLI tests' one way to run the built `lang2ltl`: through the shell, so that a test can add
/// redirections, capturing standard output and the exit status.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace lang2ltl::test {

struct cli_result {
  int status = -1;  ///< exit status, -1 when the process did not exit normally
  std::string out;  ///< what it wrote to standard output (and stderr, if redirected there)
};

/// Runs `lang2ltl ARGS` with /bin/sh; ARGS may end with redirections such as "2>&1".
inline cli_result run_lang2ltl(const std::string& args) {
  const std::string cmd = std::string(L2L_BINARY_DIR) + "/lang2ltl " + args;
  cli_result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr)
    return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace lang2ltl::test
