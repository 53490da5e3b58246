// SPDX-License-Identifier: MIT
// `lang2ltl eval`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_eval(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("eval", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("eval: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
