// SPDX-License-Identifier: MIT
// `lang2ltl serve`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_serve(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("serve", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("serve: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
