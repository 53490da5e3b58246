// SPDX-License-Identifier: MIT
// `lang2ltl plan --map M (--ltl F | "COMMAND") [--json] [--steps entering|raw]`: a shortest walk
// on the map's graph that satisfies F (or the command's grounded formula, translated by the
// pipeline first), or why there is none.
#include <optional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hh"
#include "common/pipeline_setup.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/pipeline/json.hh"
#include "lang2ltl/planning/plan.hh"

namespace lang2ltl::apps {
namespace {

struct plan_args {
  std::string map, ltl, command, steps = "entering";
  bool json = false, lbt = false, infix = false;
  model_choice models;
};

ltl::formula read_formula(const plan_args& a) {
  parsed<ltl::formula> p = a.lbt     ? ltl::parse_lbt(a.ltl)
                           : a.infix ? ltl::parse_infix(a.ltl)
                                     : ltl::parse_formula(a.ltl);
  if (!p.ok()) throw usage_error("--ltl: " + p.message());
  return p.value;
}

int run(const plan_args& a) {
  if (a.ltl.empty() == a.command.empty()) {
    throw usage_error("plan: give the formula with --ltl or a COMMAND to translate, not both");
  }
  if (a.lbt && a.infix) throw usage_error("plan: give --lbt or --infix, not both");
  planning::plan_options opt;
  if (a.steps == "raw") {
    opt.steps = planning::step_semantics::raw;
  } else if (a.steps != "entering") {
    throw usage_error("--steps: expected entering or raw, got \"" + a.steps + "\"");
  }
  auto m = read_semantic_map(a.map);
  if (!m.has_graph()) throw usage_error(a.map + ": the map has no \"graph\" to plan on");

  std::optional<pipeline::translation> t;
  std::optional<pipeline::prepared_map> prepared;
  ltl::formula f;
  if (!a.command.empty()) {
    auto parts = load_pipeline_components(a.models);
    prepared.emplace(std::move(m), parts->grounding);
    t = pipeline::pipeline(parts).translate(a.command, &*prepared);
    if (!t->formula) {
      if (a.json) {
        std::cout << pipeline::ungrounded_plan_json(*t) << "\n";
      } else {
        std::cout << "no plan: the command could not be grounded on this map\n";
        for (const auto& w : t->warnings) std::cout << "  warning: " << w << "\n";
      }
      return exit_negative;
    }
    f = *t->formula;
  } else {
    f = read_formula(a);
  }
  const maps::semantic_map& map = prepared ? prepared->map() : m;
  const auto r = planning::plan(map, f, opt);

  if (a.json) {
    std::cout << pipeline::plan_json(map, f, r, a.steps, t ? &*t : nullptr) << "\n";
  } else if (t) {
    std::cout << "ltl: " << ltl::to_infix(f) << "\n";
    if (!t->explanation.empty()) std::cout << "read-back: " << t->explanation << "\n";
    for (const auto& w : t->warnings) std::cout << "warning: " << w << "\n";
  }
  if (a.json) {
  } else if (r.ok()) {
    std::cout << "plan: " << r.steps() << " positions" << (r.optimal ? " (shortest)" : "")
              << "\n  walk:";
    for (const auto& v : r.prefix) std::cout << " " << v;
    std::cout << (r.cycle.size() == 1 ? "\n  then stay at:" : "\n  then repeat:");
    for (const auto& v : r.cycle) std::cout << " " << v;
    std::cout << "\n";
    if (!r.visits.empty()) {
      std::cout << "  visits:";
      for (std::size_t i = 0; i < r.visits.size(); ++i) {
        const auto& v = r.visits[i];
        std::cout << (i ? ", " : " ") << v.landmark << " (" << v.proposition << ") at "
                  << v.position << (v.in_cycle ? " [repeated]" : "");
      }
      std::cout << "\n";
    }
    for (const auto& w : r.warnings) std::cout << "  warning: " << w << "\n";
  } else {
    std::cout << "unsat: " << r.reason << "\n";
    if (!r.conflict.empty()) {
      std::cout << "  conflict" << (r.conflict_minimal ? " (smallest)" : "") << ":";
      for (std::size_t i = 0; i < r.conflict.size(); ++i) {
        std::cout << (i ? "; " : " ") << ltl::to_infix(r.conflict[i]);
      }
      std::cout << "\n";
    }
  }
  return r.ok() ? exit_ok : exit_negative;
}

}  // namespace

command add_plan(CLI::App& root) {
  command c;
  auto args = std::make_shared<plan_args>();
  c.app = root.add_subcommand(
      "plan",
      "Plan a walk on a semantic map's graph that satisfies an LTL formula: the shortest lasso "
      "(prefix, then a cycle repeated for ever; a one-node cycle means staying there), or the "
      "reason none exists (unsatisfiable formula, a proposition on no node, or the smallest "
      "set of conflicting top-level conjuncts on this map).");
  c.app->add_option("--map", args->map, "semantic map JSON file (DESIGN §3), '-' for stdin")
      ->required();
  c.app->add_option("--ltl", args->ltl,
                    "the formula, infix or LBT (auto-detected); propositions are the map's "
                    "proposition names (desk_a for \"desk A\")");
  c.app->add_option("COMMAND", args->command,
                    "a command to translate first (the pipeline of `translate --map`)");
  add_model_options(c.app, args->models);
  c.app->add_flag("--json", args->json, "machine-readable output");
  c.app->add_flag("--lbt", args->lbt, "read --ltl as LBT only");
  c.app->add_flag("--infix", args->infix, "read --ltl as infix only");
  c.app->add_option("--steps", args->steps,
                    "trace semantics: entering (default; the automaton steps when the label set "
                    "changes) or raw (every move or stay is a step)");
  c.run = [args]() -> int { return run(*args); };
  return c;
}

}  // namespace lang2ltl::apps
