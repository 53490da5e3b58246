// SPDX-License-Identifier: MIT
// `lang2ltl translate`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_translate(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("translate", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("translate: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
