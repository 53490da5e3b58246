// SPDX-License-Identifier: MIT
// lang2ltl: the command-line entry point. Parses the subcommand and hands over to it.
#include <iostream>
#include <vector>

#include "commands.hh"

int main(int argc, char** argv) {
  using namespace lang2ltl::apps;
  CLI::App root{
      "lang2ltl: natural-language navigation commands to grounded LTL formulas and plans.\n"};
  root.require_subcommand(1);
  root.footer(std::string(exit_codes_help));
  root.set_version_flag("--version", "lang2ltl 0.1.0");
  std::vector<command> commands{add_translate(root), add_plan(root),   add_equiv(root),
                                add_automaton(root), add_patterns(root), add_eval(root),
                                add_data(root),      add_train(root),  add_serve(root),
                                add_model(root)};
  for (auto& c : commands) c.app->footer(std::string(exit_codes_help));
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "lang2ltl: " << e.what() << "\n";
    return exit_error;
  }
  for (auto& c : commands) {
    if (c.app->parsed()) return protected_run(c.run);
  }
  return exit_error;
}
