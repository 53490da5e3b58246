// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The subcommands of `lang2ltl`; each lives in its own apps/<name>.cc.

#include "common/cli.hh"

namespace lang2ltl::apps {

command add_translate(CLI::App& root);
command add_plan(CLI::App& root);
command add_equiv(CLI::App& root);
command add_automaton(CLI::App& root);
command add_patterns(CLI::App& root);
command add_eval(CLI::App& root);
command add_data(CLI::App& root);
command add_train(CLI::App& root);
/// `train rer`, added under `train` by add_train.
command add_train_rer(CLI::App& train);
command add_serve(CLI::App& root);
command add_model(CLI::App& root);

}  // namespace lang2ltl::apps
