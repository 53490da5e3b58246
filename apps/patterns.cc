// SPDX-License-Identifier: MIT
// `lang2ltl patterns`: prints the specification-pattern catalogue.
#include "lang2ltl/ltl/patterns.hh"

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hh"

namespace lang2ltl::apps {

namespace {

struct patterns_args {
  bool lbt = false;
  bool infix = false;
  bool json = false;
  bool all = false;
  int max_n = 5;
};

constexpr int max_max_n = 100;

std::string catalogue_help() {
  std::string out =
      "Prints the specification patterns of the Lang2LTL paper's table, one line per "
      "(pattern, n):\n  PATTERN<TAB>N<TAB>FORMULA\n"
      "over the placeholders a b c d h j k ... (the dataset's letters). N is the number of "
      "propositions, or the visit count for the restricted avoidances; two-proposition "
      "patterns appear once with N = 2. With the default --max-n 5 the LBT output is exactly "
      "the 48 (pattern, n) pairs and 47 distinct formulas of the lifted dataset.\n\nPatterns:\n";
  for (auto p : ltl::all_patterns()) {
    out += "  ";
    out += ltl::pattern_name(p);
    out += ": ";
    out += ltl::pattern_description(p);
    if (!ltl::in_paper_dataset(p))
      out += " [--all only]";
    out += '\n';
  }
  return out;
}

}  // namespace

command add_patterns(CLI::App& root) {
  command c;
  auto a = std::make_shared<patterns_args>();
  c.app =
      root.add_subcommand("patterns",
                          "Prints the specification-pattern catalogue: one line per (pattern, n), "
                          "PATTERN<TAB>N<TAB>FORMULA (LBT by default; --infix, --json, --all)");
  // The pattern list goes in a footer callback; main.cc sets the exit-code footer string.
  c.app->footer([] { return catalogue_help(); });
  auto* lbt = c.app->add_flag("--lbt", a->lbt, "formulas in LBT prefix syntax (the default)");
  auto* infix = c.app->add_flag("--infix", a->infix, "formulas in Spot's infix syntax");
  lbt->excludes(infix);
  c.app->add_flag("--json", a->json,
                  "a JSON array of {pattern, n, props, lbt, infix, in_paper_dataset}");
  c.app->add_flag("--all", a->all,
                  "also Menghi et al.'s seven patterns that the paper's dataset lacks "
                  "(fair_visit, sequenced/ordered/strictly_ordered/fair_patrolling, "
                  "instantaneous_reaction, bound_reaction)");
  c.app->add_option("--max-n", a->max_n,
                    "largest n for list patterns and visit counts (1.." + std::to_string(max_max_n)
                        + ", default 5)");
  c.run = [a]() -> int {
    if (a->max_n < 1 || a->max_n > max_max_n) {
      throw usage_error("patterns: --max-n must be between 1 and " + std::to_string(max_max_n));
    }
    const auto entries = ltl::catalogue(a->max_n, a->all);
    if (a->json) {
      auto out = nlohmann::json::array();
      for (const auto& e : entries) {
        out.push_back({{"pattern", std::string(ltl::pattern_name(e.p))},
                       {"n", e.n},
                       {"props", e.props},
                       {"lbt", e.formula.lbt},
                       {"infix", e.formula.infix},
                       {"in_paper_dataset", ltl::in_paper_dataset(e.p)}});
      }
      std::cout << out.dump(2) << '\n';
    } else {
      for (const auto& e : entries) {
        std::cout << ltl::pattern_name(e.p) << '\t' << e.n << '\t'
                  << (a->infix ? e.formula.infix : e.formula.lbt) << '\n';
      }
    }
    std::cout.flush();
    if (!std::cout)
      throw usage_error("patterns: write error on standard output");
    return exit_ok;
  };
  return c;
}

}  // namespace lang2ltl::apps
