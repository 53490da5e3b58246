// SPDX-License-Identifier: MIT
// `lang2ltl automaton`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_automaton(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("automaton", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("automaton: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
