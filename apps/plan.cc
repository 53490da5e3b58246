// SPDX-License-Identifier: MIT
// `lang2ltl plan --map M --ltl F [--json] [--steps entering|raw]`: a shortest walk on the map's
// graph that satisfies F, or why there is none. Translating a COMMAND first is the pipeline's
// job and will be added here when the pipeline lands.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/ltl/print.hh"
#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/planning/plan.hh"

namespace lang2ltl::apps {
namespace {

struct plan_args {
  std::string map, ltl, command, steps = "entering";
  bool json = false, lbt = false, infix = false;
};

ltl::formula read_formula(const plan_args& a) {
  parsed<ltl::formula> p = a.lbt     ? ltl::parse_lbt(a.ltl)
                           : a.infix ? ltl::parse_infix(a.ltl)
                                     : ltl::parse_formula(a.ltl);
  if (!p.ok()) throw usage_error("--ltl: " + p.message());
  return p.value;
}

maps::semantic_map read_map(const std::string& path) {
  auto m = maps::parse_semantic_map(read_file_or_stdin(path));
  if (!m.ok()) throw usage_error(path + ": " + m.message());
  if (!m.value.has_graph()) throw usage_error(path + ": the map has no \"graph\" to plan on");
  return std::move(m.value);
}

nlohmann::json strings(const std::vector<std::string>& xs) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& x : xs) j.push_back(x);
  return j;
}

int run(const plan_args& a) {
  if (a.ltl.empty()) {
    if (!a.command.empty()) {
      throw usage_error(
          "plan: translating a command is not available yet; give the formula with --ltl");
    }
    throw usage_error("plan: give the formula with --ltl (see --help)");
  }
  if (a.lbt && a.infix) throw usage_error("plan: give --lbt or --infix, not both");
  planning::plan_options opt;
  if (a.steps == "raw") {
    opt.steps = planning::step_semantics::raw;
  } else if (a.steps != "entering") {
    throw usage_error("--steps: expected entering or raw, got \"" + a.steps + "\"");
  }
  const auto f = read_formula(a);
  const auto m = read_map(a.map);
  for (const auto& w : m.warnings()) std::cerr << "lang2ltl: " << a.map << ": warning: " << to_string(w) << "\n";
  const auto r = planning::plan(m, f, opt);

  if (a.json) {
    nlohmann::json props = nlohmann::json::object();
    for (auto ap : f.atomic_propositions()) {
      auto l = m.find_proposition(ap.ap_name());
      props[ap.ap_name()] = l ? nlohmann::json(m.landmarks()[*l].key) : nlohmann::json(nullptr);
    }
    nlohmann::json visits = nlohmann::json::array();
    for (const auto& v : r.visits) {
      visits.push_back({{"landmark", v.landmark}, {"proposition", v.proposition}, {"node", v.node},
                        {"position", v.position}, {"in_cycle", v.in_cycle}});
    }
    nlohmann::json conflict = nlohmann::json::array(), conflict_infix = nlohmann::json::array();
    for (auto c : r.conflict) {
      conflict.push_back(ltl::to_lbt(c));
      conflict_infix.push_back(ltl::to_infix(c));
    }
    nlohmann::json j{{"status", planning::to_string(r.outcome)},
                     {"ltl", ltl::to_lbt(f)},
                     {"infix", ltl::to_infix(f)},
                     {"propositions", props},
                     {"map", m.name()},
                     {"steps_semantics", a.steps},
                     {"prefix", strings(r.prefix)},
                     {"cycle", strings(r.cycle)},
                     {"visits", visits},
                     {"reason", r.reason},
                     {"cause", planning::to_string(r.why)},
                     {"conflict", conflict},
                     {"conflict_infix", conflict_infix},
                     {"conflict_minimal", r.conflict_minimal},
                     {"obstacles", strings(r.obstacles)},
                     {"missing_propositions", strings(r.missing_propositions)},
                     {"warnings", strings(r.warnings)}};
    if (r.ok()) {
      j["length"] = r.steps();
      j["optimal"] = r.optimal;
    }
    std::cout << j.dump() << "\n";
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
  c.app->add_option("COMMAND", args->command, "a command to translate first (not available yet)");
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
