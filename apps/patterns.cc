// SPDX-License-Identifier: MIT
// `lang2ltl patterns`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_patterns(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("patterns", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("patterns: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
