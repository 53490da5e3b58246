// SPDX-License-Identifier: MIT
// `lang2ltl equiv`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_equiv(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("equiv", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("equiv: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
