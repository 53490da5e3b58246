// SPDX-License-Identifier: MIT
// `lang2ltl plan`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_plan(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("plan", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("plan: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
