// SPDX-License-Identifier: MIT
// `lang2ltl automaton`: the TGBA (or Büchi automaton) of an LTL formula.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hh"
#include "lang2ltl/automata/dot.hh"
#include "lang2ltl/automata/hoa.hh"
#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/parse.hh"

namespace lang2ltl::apps {

namespace {

struct automaton_args {
  std::string formula;
  bool hoa = false, dot = false, stats = false, json = false, ba = false;
  bool lbt = false, infix = false;
};

int run_automaton(const automaton_args& a) {
  if (a.json && (a.hoa || a.dot)) throw usage_error("automaton: --json goes with --stats only");
  auto r = a.lbt ? ltl::parse_lbt(a.formula)
           : a.infix ? ltl::parse_infix(a.formula)
                     : ltl::parse_formula(a.formula);
  if (!r) throw usage_error("cannot read formula '" + a.formula + "': " + r.message());
  automata::tgba t = automata::translate(r.value);
  if (a.ba) t = automata::degeneralize(t);
  if (a.stats || a.json) {
    if (a.json) {
      nlohmann::ordered_json j{{"states", t.num_states()},
                       {"edges", t.num_edges()},
                       {"acceptance_sets", t.num_acceptance_sets()}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "states: " << t.num_states() << "\nedges: " << t.num_edges()
                << "\nacceptance sets: " << t.num_acceptance_sets() << "\n";
    }
  } else if (a.dot) {
    automata::print_dot(std::cout, t);
  } else {
    automata::print_hoa(std::cout, t);
  }
  return exit_ok;
}

}  // namespace

command add_automaton(CLI::App& root) {
  command c;
  auto a = std::make_shared<automaton_args>();
  c.app = root.add_subcommand("automaton", "The automaton of an LTL formula (HOA, dot, stats)");
  c.app->description(
      "Translates an LTL formula (Spot infix, or LBT prefix if infix fails) into a\n"
      "transition-based generalized Buchi automaton and prints it as HOA v1 (default),\n"
      "Graphviz (--dot) or statistics (--stats; --json: {\"states\":..,\"edges\":..,\n"
      "\"acceptance_sets\":..}). --ba gives a state-based Buchi automaton instead.");
  c.app->add_option("formula", a->formula, "the LTL formula")->required();
  auto* hoa = c.app->add_flag("--hoa", a->hoa, "HOA v1 output (the default)");
  auto* dot = c.app->add_flag("--dot", a->dot, "Graphviz output");
  auto* stats = c.app->add_flag("--stats", a->stats, "states, edges and acceptance sets");
  hoa->excludes(dot);
  hoa->excludes(stats);
  dot->excludes(stats);
  c.app->add_flag("--json", a->json, "statistics as one JSON object");
  c.app->add_flag("--ba", a->ba, "degeneralize to a state-based Buchi automaton");
  auto* lbt = c.app->add_flag("--lbt", a->lbt, "read the formula in LBT prefix syntax");
  auto* infix = c.app->add_flag("--infix", a->infix, "read the formula in Spot's infix syntax");
  lbt->excludes(infix);
  c.run = [a]() -> int { return run_automaton(*a); };
  return c;
}

}  // namespace lang2ltl::apps
