// SPDX-License-Identifier: MIT
// `lang2ltl train`: not implemented yet (see the open issues).
#include "commands.hh"

namespace lang2ltl::apps {

command add_train(CLI::App& root) {
  command c;
  c.app = root.add_subcommand("train", "(not implemented yet)");
  c.run = []() -> int { throw usage_error("train: not implemented yet"); };
  return c;
}

}  // namespace lang2ltl::apps
