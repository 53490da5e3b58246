// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Planning on a semantic map (planning stage): translate the formula, search the product for
/// a shortest accepting lasso, and when there is none say why — the formula is unsatisfiable
/// by itself, a proposition it needs labels no node, or the map forbids it (the smallest set
/// of top-level conjuncts that cannot hold together here, with an obstacle where cheap).
/// Entry point: `plan`.

#include <cstdint>
#include <string>
#include <vector>

#include "lang2ltl/automata/translate.hh"
#include "lang2ltl/ltl/formula.hh"
#include "lang2ltl/maps/semantic_map.hh"
#include "lang2ltl/planning/product.hh"

namespace lang2ltl::planning {

struct plan_options {
  /// Trace semantics (DESIGN §3): entering (default) or raw steps.
  step_semantics steps = step_semantics::entering;
  /// See search_options.
  std::uint64_t max_cycle_work = std::uint64_t{1} << 22;
  std::uint64_t max_product_states = std::uint64_t{1} << 27;
  /// Explain a missing plan (off: `reason` is a one-line generic message).
  bool diagnose = true;
  /// At most this many conjunct subsets are checked when looking for the smallest conflict;
  /// beyond it the whole formula is the conflict and `conflict_minimal` is false.
  std::uint32_t max_conflict_checks = 128;
  automata::translate_options translation = {};
};

/// One visit of a landmark: a maximal run of consecutive walk positions at it.
struct landmark_visit {
  std::string landmark;     ///< landmark key ("desk A")
  std::string proposition;  ///< its proposition ("desk_a")
  std::string node;         ///< node id where the visit starts
  std::size_t position = 0; ///< walk position (0 = start) where it starts
  bool in_cycle = false;    ///< starts in the repeated part
};

struct plan_result {
  enum class status : std::uint8_t { plan, unsat };
  enum class cause : std::uint8_t {
    none,                   ///< a plan was found
    unsatisfiable_formula,  ///< no word at all satisfies the formula
    missing_proposition,    ///< it needs a proposition that labels no node
    map_conflict,           ///< satisfiable, but not by any walk on this map
  };

  status outcome = status::unsat;
  cause why = cause::none;

  /// The walk as node ids: `prefix`, then `cycle` for ever (a one-node cycle = stay there).
  std::vector<std::string> prefix, cycle;
  std::vector<std::uint32_t> prefix_nodes, cycle_nodes;  ///< the same, as node indices
  std::vector<landmark_visit> visits;
  /// |prefix| + |cycle| is the minimum over the product's lassos (see find_shortest_lasso).
  bool optimal = false;

  /// Why there is no plan, in one or two sentences.
  std::string reason;
  /// The smallest set of top-level conjuncts that fails together (unsat: as formulas;
  /// missing proposition: with the missing ones false; map conflict: on this map).
  std::vector<ltl::formula> conflict;
  bool conflict_minimal = false;
  /// Propositions of the formula that label no node (with or without a plan).
  std::vector<std::string> missing_propositions;
  /// Obstacle explanations ("every path from entrance to kitchen_counter passes doorway").
  std::vector<std::string> obstacles;
  /// Remarks that do not prevent the plan (e.g. a missing proposition that did not matter).
  std::vector<std::string> warnings;

  std::uint32_t automaton_states = 0;
  search_stats stats;

  bool ok() const noexcept { return outcome == status::plan; }
  std::size_t steps() const noexcept { return prefix.size() + cycle.size(); }
};

/// "plan" / "unsat".
const char* to_string(plan_result::status s) noexcept;
/// "none", "unsatisfiable_formula", "missing_proposition", "map_conflict".
const char* to_string(plan_result::cause c) noexcept;

/// Plans for `f` on `m`'s graph from its start node. Propositions of `f` are matched to the
/// map's proposition names (`maps::landmark::proposition`); one that names no placed landmark
/// is false everywhere. \throws lang2ltl::error kind input when the map has no graph, kind
/// limit when translation or the product exceeds its limits.
plan_result plan(const maps::semantic_map& m, ltl::formula f, const plan_options& options = {});

}  // namespace lang2ltl::planning
