// SPDX-License-Identifier: MIT
// `lang2ltl data`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_data(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("data", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("data: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
